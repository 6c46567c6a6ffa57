#pragma once
// Robot-side text tables keyed by joint name, one joint per line (`#` comments): posture files
// (`JOINT q`) and the actuator file rotor_inertia.txt (`JOINT armature` or
// `JOINT rotor_inertia gear_ratio`). Errors point at file:line:col with the source line.
#include <map>
#include <string>
#include <vector>

#include "engine/robot/robot_description.h"

namespace ukemi {

/// One row of a joint table: the joint and its 1 or 2 numbers.
struct JointTableRow {
  std::string joint;
  std::vector<double> values;
  SourceLocation where;  ///< The joint name's position.
};

/// Reads `path` as rows of `JOINT v1 [v2 ...]` with between `min_values` and `max_values`
/// numbers. Joints the robot does not have are errors unless `ignored` names them (locked mimic
/// joints, say). Throws InputError listing every bad line; `expected` describes a row.
std::vector<JointTableRow> ReadJointTable(const std::string& path, const RobotDescription& robot,
                                          int min_values, int max_values,
                                          const std::string& expected,
                                          const std::vector<std::string>& ignored = {});

/// The actuator file's name, looked up beside the URDF, then in its parent folder.
inline constexpr const char* kRotorInertiaFile = "rotor_inertia.txt";

/// Finds rotor_inertia.txt for `robot` (beside its URDF or one folder up) and sets each listed
/// joint's armature: `JOINT A` (A = N²J, kg·m² or kg) or `JOINT J N` (rotor inertia J and gear
/// ratio N). Lines for locked mimic joints are accepted and ignored. Returns the file used, or
/// "" when there is none (every armature then stays 0). Throws InputError for a bad file.
std::string ApplyRotorInertiaFile(RobotDescription& robot);

}  // namespace ukemi
