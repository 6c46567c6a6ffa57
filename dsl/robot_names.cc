#include "dsl/robot_names.h"

#include <algorithm>

#include "dsl/suggest.h"

namespace ukemi {

namespace {

using Kind = RobotNameRef::Kind;

void Add(std::vector<std::string>& v, const std::string& s) {
  if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
}

std::vector<std::string> BodyNames(const RobotDescription& robot, bool frames) {
  std::vector<std::string> names;
  for (const BodyDescription& b : robot.bodies) {
    Add(names, b.name);
    for (const std::string& m : b.merged_links) Add(names, m);
  }
  if (frames)
    for (const NamedFrame& f : robot.frames) Add(names, f.name);
  return names;
}

/// The bodies that carry collision geometry (the only ones that touch anything), in body order.
std::vector<std::string> ContactBodyNames(const RobotDescription& robot) {
  std::vector<std::string> names;
  for (const BodyDescription& b : robot.bodies)
    if (!b.collisions.empty()) Add(names, b.name);
  return names;
}

const JointDescription* AnyJoint(const RobotDescription& robot, const std::string& name) {
  for (const BodyDescription& b : robot.bodies)
    if (b.joint.name == name) return &b.joint;
  return nullptr;
}

void Report(DiagnosticList& diags, const RobotNameRef& ref, std::string message, std::string hint) {
  diags.Error(ref.where, std::move(message), std::move(hint), ref.source_line);
}

}  // namespace

bool CheckRobotNames(const Scenario& scenario, const RobotDescription& robot,
                     DiagnosticList& diags) {
  const int before = diags.error_count();
  const std::string who = "robot '" + robot.name + "' has no ";
  for (const RobotNameRef& ref : scenario.robot_names) {
    switch (ref.kind) {
      case Kind::kBody:
        if (robot.FindBody(ref.name) < 0)
          Report(diags, ref, who + "body '" + ref.name + "'",
                 NameHint(ref.name, BodyNames(robot, false), "bodies"));
        break;
      case Kind::kContactBody: {
        const int body = robot.FindBody(ref.name);
        if (body < 0) {
          Report(diags, ref, who + "body '" + ref.name + "'",
                 NameHint(ref.name, BodyNames(robot, false), "bodies"));
        } else if (robot.bodies[static_cast<size_t>(body)].collisions.empty()) {
          const std::vector<std::string> touching = ContactBodyNames(robot);
          const std::string& owner = robot.bodies[static_cast<size_t>(body)].name;
          Report(diags, ref,
                 "body '" + ref.name + "'" +
                     (owner != ref.name ? " (merged into '" + owner + "')" : "") + " of robot '" +
                     robot.name +
                     "' has no collision geometry: it never touches anything, so it has no "
                     "contacts to measure",
                 touching.empty() ? "robot '" + robot.name + "' has no collision geometry at all"
                                  : "bodies with collision geometry: " + JoinNames(touching));
        }
        break;
      }
      case Kind::kBodyOrFrame:
        if (robot.FindBody(ref.name) < 0 && !robot.FindFrame(ref.name))
          Report(diags, ref, who + "body or frame '" + ref.name + "'",
                 NameHint(ref.name, BodyNames(robot, true), "bodies and frames"));
        break;
      case Kind::kFrame:
        if (!robot.FindFrame(ref.name)) {
          std::vector<std::string> frames;
          for (const NamedFrame& f : robot.frames) Add(frames, f.name);
          Report(diags, ref, who + "frame '" + ref.name + "'",
                 NameHint(ref.name, frames, "frames"));
        }
        break;
      case Kind::kJoint:
      case Kind::kRevoluteJoint:
      case Kind::kPrismaticJoint: {
        const int body = robot.FindJoint(ref.name);
        if (body < 0) {
          if (AnyJoint(robot, ref.name)) {
            Report(diags, ref,
                   "joint '" + ref.name + "' of robot '" + robot.name +
                       "' is fixed: it has no position, velocity or gains",
                   "");
          } else {
            Report(diags, ref, who + "joint '" + ref.name + "'",
                   NameHint(ref.name, robot.JointNames(), "joints"));
          }
          break;
        }
        const bool prismatic =
            robot.bodies[static_cast<size_t>(body)].joint.type == JointType::kPrismatic;
        if (ref.kind == Kind::kRevoluteJoint && prismatic)
          Report(diags, ref,
                 "joint '" + ref.name +
                     "' is prismatic: give it a length (mm, cm, m)"
                     " or a velocity (m/s)",
                 "");
        if (ref.kind == Kind::kPrismaticJoint && !prismatic)
          Report(diags, ref,
                 "joint '" + ref.name +
                     "' is revolute: give it an angle (deg, rad)"
                     " or an angular velocity (rad/s, deg/s)",
                 "");
        break;
      }
      case Kind::kPosture:
        break;
    }
  }
  return diags.error_count() == before;
}

}  // namespace ukemi
