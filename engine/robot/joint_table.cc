#include "engine/robot/joint_table.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/common/error.h"

namespace fs = std::filesystem;

namespace ukemi {

std::vector<JointTableRow> ReadJointTable(const std::string& path, const RobotDescription& robot,
                                          int min_values, int max_values,
                                          const std::string& expected,
                                          const std::vector<std::string>& ignored) {
  std::ifstream in(path, std::ios::binary);
  if (!fs::is_regular_file(path) || !in)
    throw InputError(SourceLocation{path}, "cannot open '" + path + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::vector<JointTableRow> rows;
  std::vector<Diagnostic> errors;
  std::istringstream lines(text);
  std::string line;
  for (int n = 1; std::getline(lines, line); ++n) {
    const std::string content = line.substr(0, line.find('#'));
    std::istringstream is(content);
    JointTableRow row;
    if (!(is >> row.joint)) continue;
    const int col = static_cast<int>(content.find(row.joint)) + 1;
    row.where = {path, n, col, static_cast<int>(row.joint.size())};
    std::string word;
    bool ok = true;
    while (is >> word) {
      try {
        size_t used = 0;
        row.values.push_back(std::stod(word, &used));
        ok = ok && used == word.size();
      } catch (const std::exception&) {
        ok = false;
      }
    }
    const int count = static_cast<int>(row.values.size());
    if (!ok || count < min_values || count > max_values) {
      errors.push_back({Severity::kError, row.where, "expected " + expected, {}, LineOf(text, n)});
      continue;
    }
    if (std::find(ignored.begin(), ignored.end(), row.joint) != ignored.end()) continue;
    if (robot.FindJoint(row.joint) < 0) {
      errors.push_back({Severity::kError, row.where,
                        "unknown joint '" + row.joint + "' for robot '" + robot.name + "'", {},
                        LineOf(text, n)});
      continue;
    }
    rows.push_back(std::move(row));
  }
  if (!errors.empty()) throw InputError(errors);
  return rows;
}

std::string ApplyRotorInertiaFile(RobotDescription& robot) {
  const fs::path here = fs::path(robot.urdf_path).parent_path();
  std::string file;
  for (const fs::path& dir : {here, here.parent_path()}) {
    std::error_code ec;
    if (fs::is_regular_file(dir / kRotorInertiaFile, ec)) {
      file = (dir / kRotorInertiaFile).string();
      break;
    }
  }
  if (file.empty()) return file;
  std::vector<std::string> mimics;
  for (const LockedMimic& m : robot.locked_mimics) mimics.push_back(m.joint);
  const std::vector<JointTableRow> rows =
      ReadJointTable(file, robot, 1, 2,
                     "'JOINT ARMATURE' (kg*m^2) or 'JOINT ROTOR_INERTIA GEAR_RATIO', "
                     "non-negative numbers",
                     mimics);
  std::vector<Diagnostic> errors;
  for (const JointTableRow& row : rows) {
    const bool non_negative =
        std::all_of(row.values.begin(), row.values.end(), [](double v) { return v >= 0; });
    if (!non_negative) {
      errors.push_back({Severity::kError, row.where, "armature values must be >= 0", {}, {}});
      continue;
    }
    const double armature =
        row.values.size() == 1 ? row.values[0] : row.values[0] * row.values[1] * row.values[1];
    JointDescription& joint = robot.bodies[static_cast<size_t>(robot.FindJoint(row.joint))].joint;
    joint.armature = armature;
    joint.armature_source = file;
  }
  if (!errors.empty()) throw InputError(errors);
  return file;
}

}  // namespace ukemi
