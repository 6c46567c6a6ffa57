#include "ukemi/robot_init.h"

#include <fmt/format.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <system_error>

#include "controller/robot/fall_robot_draft.h"
#include "controller/robot/servo_gains.h"
#include "controller/robot/standing_posture.h"
#include "engine/robot/kinematic_tree.h"
#include "engine/robot/srdf.h"
#include "engine/robot/urdf_loader.h"
#include "report/atomic_write.h"

namespace ukemi {

namespace fs = std::filesystem;

namespace {

/// `path` as a scene in `dir` names it: relative to `dir`, unless that climbs out of it and one
/// of the search folders holds it (a scene's paths are resolved against those too).
std::string PathFrom(const fs::path& dir, const fs::path& path,
                     const std::vector<std::string>& search_dirs) {
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(path, ec);
  const fs::path rel = fs::relative(target, fs::weakly_canonical(dir, ec), ec);
  auto climbs = [](const fs::path& p) { return p.empty() || *p.begin() == ".."; };
  if (!climbs(rel)) return rel.generic_string();
  for (const std::string& s : search_dirs) {
    const fs::path in = fs::relative(target, fs::weakly_canonical(s, ec), ec);
    if (!ec && !climbs(in)) return in.generic_string();
  }
  return rel.empty() ? target.generic_string() : rel.generic_string();
}

std::string Number(double x) { return fmt::format("{:.6g}", x == 0 ? 0.0 : x); }

/// To the millimetre (a push's point), without a negative zero.
std::string Millimetres(double x) { return Number(std::round(1000 * x) / 1000); }

/// The bodies a first contact of this fall may be on: the chains of the limbs named.
std::string ContactSet(const RobotDescription& robot, const fall::FallRobotDraft& d,
                       const std::vector<std::string>& limbs) {
  std::vector<std::string> bodies;
  for (const fall::DraftLimb& l : d.limbs) {
    if (std::find(limbs.begin(), limbs.end(), l.name) == limbs.end()) continue;
    for (const std::string& b : l.chain) {
      // Only bodies with collision geometry touch anything (`first contact on` refuses others).
      const int index = robot.FindBody(b);
      if (index < 0 || robot.bodies[static_cast<size_t>(index)].collisions.empty()) continue;
      if (std::find(bodies.begin(), bodies.end(), b) == bodies.end()) bodies.push_back(b);
    }
  }
  std::string s = "{";
  for (size_t i = 0; i < bodies.size(); ++i) s += (i ? ", " : "") + bodies[i];
  return s + "}";
}

struct FallScene {
  const char* file;
  const char* what;
  Eigen::Vector3d direction;         ///< Of the push, in the world (the robot faces +x).
  std::vector<std::string> landing;  ///< The limbs whose chains may touch first.
};

}  // namespace

RobotInitResult InitRobot(const RobotInitOptions& o) {
  RobotInitResult result;
  try {
    UrdfOptions urdf_options;
    urdf_options.repair_inertia = o.repair_inertia;
    RobotDescription robot = LoadUrdf(o.urdf, urdf_options);
    for (const InertiaRepair& r : robot.inertia_repairs)
      result.notes.push_back(
          fmt::format("repair inertia: link '{}' ({}): changed by {:.3g} kg*m^2 at most", r.link,
                      r.reason, r.max_change));
    const std::string found_srdf = FindRobotSrdf(robot);
    const std::string srdf = !o.srdf.empty() ? o.srdf : found_srdf;
    // An SRDF a scene would not find by itself: its armature goes into robot.fall.
    std::error_code same_ec;
    const bool srdf_explicit =
        !o.srdf.empty() && (found_srdf.empty() || !fs::equivalent(found_srdf, o.srdf, same_ec));
    if (!srdf.empty()) ApplySrdfRotorParams(srdf, robot);
    // Where each joint's armature came from.
    std::map<std::string, int> sources;
    int movable = 0;
    std::vector<std::string> without;
    for (const BodyDescription& b : robot.bodies) {
      if (b.joint.type != JointType::kRevolute && b.joint.type != JointType::kContinuous &&
          b.joint.type != JointType::kPrismatic)
        continue;
      ++movable;
      if (b.joint.armature > 0)
        ++sources[b.joint.armature_source];
      else
        without.push_back(b.joint.name);
    }
    std::string from;
    for (const auto& [file, count] : sources)
      from += fmt::format("{}{} from {}", from.empty() ? "" : ", ", count, file);
    std::string none;
    for (const std::string& j : without) none += (none.empty() ? "" : ", ") + j;
    result.notes.push_back(
        sources.empty()
            ? fmt::format("armature: none of the {} joints has any (no rotor_inertia.txt beside "
                          "the URDF, no SRDF <rotor_params>): each servo moves its links' own "
                          "inertia alone",
                          movable)
            : fmt::format("armature: {} of {} joints ({}){}", movable - without.size(), movable,
                          from, without.empty() ? "" : "; none for " + none));

    const std::map<std::string, double> zero;  // The robot as published: every joint at 0.
    fall::FallRobotDraft draft = fall::DraftFallRobot(robot, zero);
    const fall::StandingPosture standing = fall::SolveStandingPosture(robot, zero, draft);
    fall::DraftCapsules(robot, standing.q, draft);
    fall::ServoGainOptions gain_options;
    gain_options.period = o.period_s;
    const fall::ServoGainDraft gains =
        fall::DraftServoGains(robot, standing.q, draft, standing, gain_options);
    result.notes.insert(result.notes.end(), draft.notes.begin(), draft.notes.end());
    result.notes.insert(result.notes.end(), standing.notes.begin(), standing.notes.end());
    result.notes.insert(result.notes.end(), gains.notes.begin(), gains.notes.end());

    const fs::path out = o.out_dir.empty() ? fs::path(o.urdf).parent_path() : fs::path(o.out_dir);
    const std::string urdf_path = PathFrom(out, o.urdf, o.search_dirs);
    const KinematicTree tree(robot, standing.q);
    const double mass = robot.TotalMass();
    double sole = std::numeric_limits<double>::infinity();
    for (const fall::DraftLimb& l : draft.limbs)
      if (l.name == "left_foot" || l.name == "right_foot")
        sole = std::min(sole, tree.Lowest(robot.FindBody(l.frame)));
    const double com_height = tree.CenterOfMass().z() - sole;

    std::map<std::string, std::string> files;  // name → content
    files["fall_controller.txt"] = fall::FallRobotText(draft, robot.name);

    std::string posture = fmt::format(
        "# The standing posture of {}, drafted by `ukemi robot init` (docs/robots.md \"The "
        "standing\n# posture\"): soles level and coplanar, the CoM over the middle of the soles, "
        "knees bent.\n",
        robot.name);
    for (const std::string& n : standing.notes) posture += "# " + n + "\n";
    for (const BodyDescription& b : robot.bodies)
      if (auto it = standing.q.find(b.joint.name); it != standing.q.end())
        posture += b.joint.name + " " + Number(it->second) + "\n";
    files["standing.txt"] = posture;

    std::string r = fmt::format(
        "# {} ({:.1f} kg) as `ukemi robot init` drafted it (docs/robots.md \"Bring your own "
        "robot\").\n# The scenes include this file first.\n",
        robot.name, mass);
    r += fmt::format(
        "robot \"{}\" posture \"standing.txt\" fall controller \"fall_controller.txt\"{}\n",
        urdf_path, o.repair_inertia ? " repair inertia" : "");
    r += "ground friction 0.8\n";
    r += fmt::format(
        "# Servo gains from the robot (docs/robots.md \"Servo gains from the robot\"): K is the\n"
        "# stiffest of: the standing load within {:g} rad; the full effort at {:g} rad; for each\n"
        "# leg's pitch joints, {:g} x m*g*h / 2 in series; at most {:g} I/T^2 (T = {:g} ms).\n"
        "# B is critical on the joint's own inertia with armature.\n",
        gain_options.sag, gain_options.full_effort_error, gain_options.sway, gain_options.stability,
        1e3 * o.period_s);
    for (const fall::DraftGain& g : gains.gains)
      r += fmt::format("joint {} gains K {} B {}\n", g.joint, Number(g.K), Number(g.B));
    if (srdf_explicit) {
      r += fmt::format(
          "# Armature from {} (<rotor_params>), which a scene does not find by itself.\n", srdf);
      for (const BodyDescription& b : robot.bodies)
        if (b.joint.armature > 0 && b.joint.armature_source.rfind(srdf, 0) == 0)
          r += fmt::format("joint {} armature {} {}\n", b.joint.name, Number(b.joint.armature),
                           b.joint.type == JointType::kPrismatic ? "kg" : "kg*m^2");
    }
    files["robot.fall"] = r;

    files["stand.fall"] = fmt::format(
        "# {} standing 5 s on the servos alone (drafted by `ukemi robot init`).\n"
        "include \"robot.fall\"\n"
        "scenario \"{} standing\"\n"
        "controller none\n"
        "simulate 5 s\n"
        "expect no joint limit hit\n"
        "expect torques within limits\n"
        "expect at rest by 1 s\n"
        "expect com height > {:.2f} m at end\n",
        robot.name, robot.name, std::floor(100 * 0.97 * com_height) / 100);

    // The pushes of the reference scenes (200 N for 0.2 s on hrp4like's 39 kg), scaled to the
    // mass, at the upper body's centre of mass (the torso and what it carries).
    const int torso = robot.FindBody(draft.torso);
    Eigen::Vector3d upper = Eigen::Vector3d::Zero();
    double upper_mass = 0;
    for (int b = 0; b < static_cast<int>(tree.size()); ++b)
      if (tree.IsAncestor(torso, b)) {
        upper += tree.body(b).mass * (tree.X_WB(b) * tree.body(b).com);
        upper_mass += tree.body(b).mass;
      }
    const Eigen::Vector3d at =
        tree.X_WB(torso).R.transpose() * (upper / upper_mass - tree.X_WB(torso).p);
    const double force = std::round(200.0 * mass / 39.0);
    const std::vector<FallScene> falls = {
        {"front_fall.fall",
         "front fall after a push in the back",
         Eigen::Vector3d::UnitX(),
         {"left_hand", "right_hand", "left_knee", "right_knee"}},
        {"back_fall.fall",
         "back fall after a push on the chest",
         -Eigen::Vector3d::UnitX(),
         {"left_hand", "right_hand"}},
        {"side_fall.fall",
         "side fall after a push on the left",
         -Eigen::Vector3d::UnitY(),
         {"right_hand", "right_knee"}},
    };
    for (const FallScene& f : falls) {
      const Eigen::Vector3d F = force * f.direction;
      std::string s = fmt::format(
          "# {}: {} ({} N = 200 N x {:.1f} kg / 39 kg, for 0.2 s; drafted by `ukemi robot init`).\n"
          "include \"robot.fall\"\n"
          "scenario \"{} {}\"\n"
          "controller stiff detect tilt > 15 deg limits brake on contacts relax on gains monotone "
          "on gains servo on\n"
          "push {} at ({}, {}, {}) m force ({}, {}, {}) N at 0.5 s for 0.2 s\n"
          "simulate 3 s\n"
          "expect fall detected within 1.5 s for stiff\n"
          "expect first contact on {} for stiff\n"
          "expect no joint limit hit for stiff\n",
          robot.name, f.what, force, mass, robot.name, f.what, draft.torso, Millimetres(at.x()),
          Millimetres(at.y()), Millimetres(at.z()), Number(F.x()), Number(F.y()), Number(F.z()),
          ContactSet(robot, draft, f.landing));
      files[f.file] = s;
    }

    // Nothing is written over a file that exists, unless asked.
    std::vector<std::string> existing;
    for (const auto& [name, content] : files)
      if (std::error_code ec; fs::exists(out / name, ec)) existing.push_back((out / name).string());
    if (!existing.empty() && !o.force) {
      std::string list;
      for (const std::string& e : existing) list += "\n  " + e;
      result.code = ExitCode::kInvalidInput;
      result.error = "these files exist and were left as they are (--force replaces them):" + list;
      return result;
    }
    const char* order[] = {"fall_controller.txt", "standing.txt",   "robot.fall",    "stand.fall",
                           "front_fall.fall",     "back_fall.fall", "side_fall.fall"};
    // All or nothing: every file is written into a folder beside them first, then each is
    // renamed into place (a rename within one file system does not run out of space).
    const fs::path stage = TemporaryPathFor((out / ".robot-init").string());
    try {
      for (const char* name : order) WriteFileAtomically((stage / name).string(), files[name]);
      for (const char* name : order) {
        fs::rename(stage / name, out / name);
        result.files.push_back((out / name).string());
      }
    } catch (const std::exception& e) {
      result.code = ExitCode::kRuntimeFailure;
      result.error = e.what();
    }
    std::error_code ec;
    fs::remove_all(stage, ec);
    return result;
  } catch (const InputError& e) {
    result.code = ExitCode::kInvalidInput;
    result.error = e.Format();
  } catch (const std::exception& e) {
    result.code = ExitCode::kInvalidInput;
    result.error = fmt::format("{}: cannot draft the robot's files: {}", o.urdf, e.what());
  }
  return result;
}

}  // namespace ukemi
