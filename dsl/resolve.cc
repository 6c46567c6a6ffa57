#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "dsl/parse.h"
#include "dsl/robot_names.h"
#include "dsl/suggest.h"
#include "engine/common/error.h"
#include "engine/robot/joint_table.h"
#include "engine/robot/mjcf_armature.h"
#include "engine/robot/srdf.h"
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

/// Line `n` of the file at `path` ("" when it cannot be read), for a diagnostic's caret.
std::string FileLine(const std::string& path, int n) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return LineOf(text.str(), n);
}

/// Where a joint's initial position is written: a row of the posture file or a `joint` value.
struct PostureSource {
  SourceLocation where;
  std::string source_line;
  bool from_posture_file = false;
};

std::string JointValue(const JointDescription& j, double x) {
  char buf[48];
  if (j.type == JointType::kPrismatic)
    std::snprintf(buf, sizeof buf, "%g m", x);
  else
    std::snprintf(buf, sizeof buf, "%g deg", x * 180 / std::numbers::pi);
  return buf;
}

std::string SiValue(const JointDescription& j, double x) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.9g %s", x, j.type == JointType::kPrismatic ? "m" : "rad");
  return buf;
}

/// Reports every joint whose initial position lies outside its URDF limits (a joint that starts
/// in its mechanical stop is thrown out of it by the stop's contact, or, far outside, makes the
/// integrator crawl), at the line that sets it.
void CheckPostureLimits(const Scenario& scenario, const RobotDescription& robot,
                        const std::map<std::string, double>& posture,
                        const std::map<std::string, PostureSource>& sources,
                        DiagnosticList& diags) {
  constexpr double kTolerance = 1e-9;  // Rounding of a posture file written near a limit.
  for (const auto& [name, q] : posture) {
    const int b = robot.FindJoint(name);
    const auto source = sources.find(name);
    if (b < 0 || source == sources.end()) continue;  // Unknown joints are reported elsewhere.
    const JointDescription& j = robot.bodies[static_cast<size_t>(b)].joint;
    if (!j.has_limits) continue;
    const auto ref = scenario.joint_override_refs.find(name);
    if (ref != scenario.joint_override_refs.end() &&
        (ref->second.kind == RobotNameRef::Kind::kPrismaticJoint) !=
            (j.type == JointType::kPrismatic))
      continue;  // Given a value of the wrong kind: CheckRobotNames reports it.
    if (std::isfinite(q) && q >= j.lower - kTolerance && q <= j.upper + kTolerance) continue;
    const PostureSource& at = source->second;
    diags.Error(at.where,
                "joint '" + name + "' starts at " + JointValue(j, q) + ", outside its limits [" +
                    JointValue(j, j.lower) + ", " + JointValue(j, j.upper) + "]",
                "the URDF limits " + name + " to [" + SiValue(j, j.lower) + ", " +
                    SiValue(j, j.upper) + "]; start it within them (a joint that starts " +
                    "beyond its stop is thrown back by the stop)",
                at.source_line);
    if (at.from_posture_file && scenario.posture)
      diags.Add({Severity::kNote,
                 scenario.posture->where,
                 "posture '" + scenario.posture->name + "' is chosen here",
                 {},
                 scenario.posture->source_line});
  }
}

/// A warning per moving body whose inertia `repair inertia` changed, at its link.
void ReportInertiaRepairs(const RobotDescription& robot, DiagnosticList& diags) {
  for (const InertiaRepair& r : robot.inertia_repairs) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "(%.4g, %.4g, %.4g) -> (%.4g, %.4g, %.4g) kg*m^2, largest change %.3g kg*m^2",
                  r.before(0), r.before(1), r.before(2), r.after(0), r.after(1), r.after(2),
                  r.max_change);
    diags.Add(
        {Severity::kWarning,
         r.where,
         "repair inertia: link '" + r.link + "' (" + r.reason + "): principal moments " + text,
         {},
         FileLine(r.where.file, r.where.line)});
  }
}

/// Armature from the robot's SRDF (<rotor_params>, for the joints rotor_inertia.txt does not
/// give) and from the MJCF of `armature from` (over both); the note that the robot has no
/// rotor_inertia.txt goes when one of them gave some.
void ApplyArmatureFiles(const Scenario& scenario, RobotDescription& robot, DiagnosticList& diags) {
  const RobotSpec& spec = scenario.world.robot;
  int set = 0;
  try {
    const std::string srdf =
        !scenario.posture_srdf.empty() ? scenario.posture_srdf : FindRobotSrdf(robot);
    if (!srdf.empty()) set += ApplySrdfRotorParams(srdf, robot);
  } catch (const InputError& e) {
    Merge(e, diags);
  }
  if (!spec.armature_file.empty()) {
    try {
      set += ApplyMjcfArmature(spec.armature_file, robot);
    } catch (const InputError& e) {
      Merge(e, diags);
    }
  }
  if (set > 0)
    std::erase_if(robot.warnings, [](const Diagnostic& d) {
      return d.severity == Severity::kNote &&
             d.message.rfind(std::string("no ") + kRotorInertiaFile, 0) == 0;
    });
}

}  // namespace

std::optional<RobotDescription> ResolveScenario(Scenario& scenario, DiagnosticList& diags) {
  RobotSpec& spec = scenario.world.robot;
  RobotDescription robot;
  try {
    UrdfOptions options;
    options.repair_inertia = spec.repair_inertia;
    robot = LoadUrdf(spec.urdf_path, options);
  } catch (const InputError& e) {
    Merge(e, diags);
    return std::nullopt;
  } catch (const std::exception& e) {
    diags.Error(spec.where, std::string("cannot load robot: ") + e.what());
    return std::nullopt;
  }
  const int before = diags.error_count();
  ReportInertiaRepairs(robot, diags);
  ApplyArmatureFiles(scenario, robot, diags);
  std::map<std::string, double> posture;
  std::map<std::string, PostureSource> sources;
  if (scenario.posture && !scenario.posture_srdf.empty()) {
    try {
      for (const SrdfJointValue& v :
           ReadSrdfGroupState(scenario.posture_srdf, scenario.posture->name, robot,
                              scenario.posture->where, scenario.posture->source_line)) {
        posture[v.joint] = v.value;
        sources[v.joint] = {v.where, v.source_line, true};
      }
    } catch (const InputError& e) {
      Merge(e, diags);
    }
  } else if (scenario.posture) {
    const std::string file = !scenario.posture_file.empty()
                                 ? scenario.posture_file
                                 : FindPosture(*scenario.posture, spec.urdf_path, diags);
    if (!file.empty()) {
      try {
        // LoadPosture's rows, with where each is written.
        for (const JointTableRow& row :
             ReadJointTable(file, robot, 1, 1, "'JOINT VALUE' (radians or metres)")) {
          posture[row.joint] = row.values[0];
          sources[row.joint] = {row.where, FileLine(file, row.where.line), true};
        }
      } catch (const InputError& e) {
        Merge(e, diags);
      }
    }
  }
  for (const auto& [joint, q] : scenario.joint_overrides) {
    posture[joint] = q;
    if (const auto ref = scenario.joint_override_refs.find(joint);
        ref != scenario.joint_override_refs.end())
      sources[joint] = {ref->second.where, ref->second.source_line, false};
  }
  spec.posture = posture;
  CheckRobotNames(scenario, robot, diags);
  CheckPostureLimits(scenario, robot, posture, sources, diags);
  if (diags.error_count() > before) return std::nullopt;
  return robot;
}

}  // namespace ukemi
