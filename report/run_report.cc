#include "report/run_report.h"

#include <algorithm>

#include "expect/evaluate_expectations.h"

namespace ukemi {

bool RunReport::passed() const { return complete && input_error.empty() && AllPassed(expectations); }

RobotReport MakeRobotReport(const RobotDescription& robot, const RobotSpec& spec) {
  RobotReport out;
  out.inertia_repairs = robot.inertia_repairs;
  for (const BodyDescription& b : robot.bodies) {
    if (b.joint.type == JointType::kFree || b.joint.type == JointType::kWeld) continue;
    RobotReport::JointArmature j{b.joint.name, b.joint.armature, b.joint.armature_source};
    if (const auto over = spec.armature.find(b.joint.name); over != spec.armature.end()) {
      j.armature = over->second;
      j.source = "scenario";
    }
    if (j.source.empty()) j.armature = 0;
    out.armature.push_back(std::move(j));
  }
  return out;
}

std::vector<std::string> RobotReport::JointsWithoutArmature() const {
  std::vector<std::string> none;
  for (const JointArmature& j : armature)
    if (j.source.empty()) none.push_back(j.joint);
  return none;
}

std::string RobotReport::ArmatureLine() const {
  std::vector<std::pair<std::string, int>> sources;  // In order of first use.
  for (const JointArmature& j : armature) {
    if (j.source.empty()) continue;
    // The file's name (and what in it), not its folder.
    std::string shown = j.source == "scenario" ? "the scenario's joint lines" : j.source;
    const size_t slash = shown.rfind('/', shown.find(' '));
    if (j.source != "scenario" && slash != std::string::npos) shown = shown.substr(slash + 1);
    auto it = std::find_if(sources.begin(), sources.end(),
                           [&](const auto& s) { return s.first == shown; });
    if (it == sources.end())
      sources.emplace_back(shown, 1);
    else
      ++it->second;
  }
  const std::string total = std::to_string(armature.size());
  std::string line = "armature:";
  for (size_t i = 0; i < sources.size(); ++i)
    line += (i ? ", " : " ") + std::to_string(sources[i].second) + " of " + total +
            " joints from " + sources[i].first;
  const std::vector<std::string> none = JointsWithoutArmature();
  if (!none.empty()) {
    line += std::string(sources.empty() ? " " : "; ") + "none for " + std::to_string(none.size()) +
            " of " + total + ":";
    for (size_t i = 0; i < none.size(); ++i) line += (i ? ", " : " ") + none[i];
  }
  return line;
}

}  // namespace ukemi
