#include <filesystem>

#include "dsl/parse.h"
#include "dsl/robot_names.h"
#include "dsl/suggest.h"
#include "engine/common/error.h"
#include "engine/robot/joint_table.h"
#include "engine/robot/urdf_loader.h"

namespace ukemi {

namespace fs = std::filesystem;

namespace {

void Merge(const InputError& e, DiagnosticList& diags) {
  for (const Diagnostic& d : e.diagnostics()) diags.Add(d);
}

/// NAME.txt beside the URDF, else in its parent folder (JVRC-1 keeps its postures above urdf/).
std::string FindPosture(const RobotNameRef& ref, const std::string& urdf, DiagnosticList& diags) {
  const fs::path here = fs::path(urdf).parent_path();
  const std::vector<fs::path> dirs = {here, here.parent_path()};
  std::vector<std::string> found;
  for (const fs::path& dir : dirs) {
    // The actuator file (rotor_inertia.txt) and the fall controller's robot file
    // (fall_controller.txt) live beside the postures but are not ones.
    auto posture = [](const fs::path& p) {
      return p.filename() != kRotorInertiaFile && p.filename() != "fall_controller.txt";
    };
    const fs::path candidate = dir / (ref.name + ".txt");
    std::error_code ec;
    if (posture(candidate) && fs::is_regular_file(candidate, ec)) return candidate.string();
    fs::directory_iterator it(dir.empty() ? "." : dir, ec);
    for (; !ec && it != fs::directory_iterator(); it.increment(ec))
      if (it->path().extension() == ".txt" && posture(it->path())) found.push_back(it->path().stem().string());
  }
  diags.Error(ref.where,
              "cannot find posture '" + ref.name + "': no " + ref.name +
                  ".txt beside the robot's URDF or in its parent folder",
              NameHint(ref.name, found, "postures found"), ref.source_line);
  return "";
}

}  // namespace

std::optional<RobotDescription> ResolveScenario(Scenario& scenario, DiagnosticList& diags) {
  RobotSpec& spec = scenario.world.robot;
  RobotDescription robot;
  try {
    robot = LoadUrdf(spec.urdf_path);
  } catch (const InputError& e) {
    Merge(e, diags);
    return std::nullopt;
  } catch (const std::exception& e) {
    diags.Error(spec.where, std::string("cannot load robot: ") + e.what());
    return std::nullopt;
  }
  const int before = diags.error_count();
  std::map<std::string, double> posture;
  if (scenario.posture) {
    const std::string file = FindPosture(*scenario.posture, spec.urdf_path, diags);
    if (!file.empty()) {
      try {
        posture = LoadPosture(file, robot);
      } catch (const InputError& e) {
        Merge(e, diags);
      }
    }
  }
  for (const auto& [joint, q] : scenario.joint_overrides) posture[joint] = q;
  spec.posture = posture;
  CheckRobotNames(scenario, robot, diags);
  if (diags.error_count() > before) return std::nullopt;
  return robot;
}

}  // namespace ukemi
