#include "engine/robot/srdf.h"

#include <tinyxml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/common/error.h"
#include "engine/robot/xml_location.h"

namespace fs = std::filesystem;

namespace ukemi {
namespace {

/// The SRDF's text and XML; throws InputError for a missing file or malformed XML.
struct SrdfFile {
  std::string path, text;
  TiXmlDocument doc;

  explicit SrdfFile(const std::string& p) : path(p) {
    std::ifstream in(path, std::ios::binary);
    if (!fs::is_regular_file(path) || !in)
      throw InputError(SourceLocation{path}, "cannot open SRDF file '" + path + "'");
    std::ostringstream os;
    os << in.rdbuf();
    text = os.str();
    doc.Parse(text.c_str());
    if (doc.Error()) {
      SourceLocation loc{path, std::max(1, doc.ErrorRow()), std::max(1, doc.ErrorCol()), 1};
      throw InputError(loc, std::string("malformed XML: ") + doc.ErrorDesc(), {},
                       LineOf(text, loc.line));
    }
    if (!root() || std::string(root()->Value()) != "robot")
      throw InputError(SourceLocation{path}, "expected a <robot> root element in the SRDF");
  }
  const TiXmlElement* root() const { return doc.RootElement(); }
  /// Where `e` is, on `token` of its line when it is there.
  SourceLocation At(const TiXmlElement* e, const std::string& token = {}) const {
    return XmlLocation(path, text, e, token);
  }
  Diagnostic Error(const SourceLocation& loc, std::string message, std::string hint = {}) const {
    return {Severity::kError, loc, std::move(message), std::move(hint), LineOf(text, loc.line)};
  }
};

std::vector<double> Numbers(const char* text, bool& ok) {
  std::vector<double> out;
  ok = text != nullptr;
  if (!ok) return out;
  std::istringstream is(text);
  std::string word;
  while (is >> word) {
    try {
      size_t used = 0;
      out.push_back(std::stod(word, &used));
      ok = ok && used == word.size() && std::isfinite(out.back());
    } catch (const std::exception&) {
      ok = false;
    }
  }
  return out;
}

bool IsLockedMimic(const RobotDescription& robot, const std::string& joint) {
  return std::any_of(robot.locked_mimics.begin(), robot.locked_mimics.end(),
                     [&](const LockedMimic& m) { return m.joint == joint; });
}

}  // namespace

std::vector<SrdfJointValue> ReadSrdfGroupState(const std::string& path, const std::string& state,
                                               const RobotDescription& robot,
                                               const SourceLocation& state_where,
                                               const std::string& state_line) {
  const SrdfFile srdf(path);
  std::vector<std::string> states;
  const TiXmlElement* found = nullptr;
  for (const TiXmlElement* g = srdf.root()->FirstChildElement("group_state"); g;
       g = g->NextSiblingElement("group_state")) {
    const char* name = g->Attribute("name");
    if (!name) continue;
    states.emplace_back(name);
    if (!found && state == name) found = g;
  }
  if (!found) {
    std::string list;
    for (const std::string& s : states) list += (list.empty() ? "" : ", ") + s;
    throw InputError(state_where, "SRDF '" + path + "' has no group state '" + state + "'",
                     states.empty() ? "the file has no <group_state>" : "its group states: " + list,
                     state_line);
  }
  std::vector<SrdfJointValue> out;
  std::vector<Diagnostic> errors;
  for (const TiXmlElement* j = found->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    if (!name) {
      errors.push_back(srdf.Error(srdf.At(j), "<joint> without a name"));
      continue;
    }
    bool ok = false;
    const std::vector<double> values = Numbers(j->Attribute("value"), ok);
    const int body = robot.FindJoint(name);
    if (body < 0) {
      if (ok && values.size() == 7) continue;  // The free-flyer: the scenario places the base.
      if (IsLockedMimic(robot, name)) continue;
      errors.push_back(
          srdf.Error(srdf.At(j, std::string("\"") + name + "\""),
                     "unknown joint '" + std::string(name) + "' for robot '" + robot.name + "'",
                     "a group state's joints are the URDF's movable joints"));
      continue;
    }
    if (!ok || values.size() != 1) {
      errors.push_back(srdf.Error(
          srdf.At(j),
          "joint '" + std::string(name) + "': expected value=\"Q\", one number (rad or m)"));
      continue;
    }
    const SourceLocation where = srdf.At(j, std::string("\"") + name + "\"");
    out.push_back({name, values[0], where, LineOf(srdf.text, where.line)});
  }
  if (!errors.empty()) throw InputError(errors);
  return out;
}

std::string FindRobotSrdf(const RobotDescription& robot) {
  const fs::path here = fs::path(robot.urdf_path).parent_path();
  for (const fs::path& dir : {here, here.parent_path(), here.parent_path() / "srdf"}) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (fs::directory_iterator it(dir, ec); !ec && it != fs::directory_iterator();
         it.increment(ec))
      if (it->path().extension() == ".srdf") files.push_back(it->path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      TiXmlDocument doc;
      if (!doc.LoadFile(f.string().c_str()) || !doc.RootElement()) continue;
      const char* name = doc.RootElement()->Attribute("name");
      if (name && robot.name == name) return f.lexically_normal().string();
    }
  }
  return "";
}

int ApplySrdfRotorParams(const std::string& path, RobotDescription& robot) {
  const SrdfFile srdf(path);
  const TiXmlElement* params = srdf.root()->FirstChildElement("rotor_params");
  if (!params) return 0;
  std::vector<Diagnostic> errors;
  int set = 0;
  for (const TiXmlElement* j = params->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const int body = name ? robot.FindJoint(name) : -1;
    if (body < 0) {
      if (name && IsLockedMimic(robot, name)) continue;
      errors.push_back(srdf.Error(
          name ? srdf.At(j, std::string("\"") + name + "\"") : srdf.At(j),
          name ? "unknown joint '" + std::string(name) + "' for robot '" + robot.name + "'"
               : std::string("<joint> without a name"),
          "rotor_params name the URDF's movable joints"));
      continue;
    }
    bool ok_mass = false, ok_ratio = false;
    const std::vector<double> mass = Numbers(j->Attribute("mass"), ok_mass);
    const std::vector<double> ratio = Numbers(j->Attribute("gear_ratio"), ok_ratio);
    if (!ok_mass || !ok_ratio || mass.size() != 1 || ratio.size() != 1 || mass[0] < 0) {
      errors.push_back(srdf.Error(srdf.At(j), "joint '" + std::string(name) +
                                                  "': expected mass=\"J\" (rotor inertia, kg*m^2, "
                                                  ">= 0) and gear_ratio=\"N\""));
      continue;
    }
    JointDescription& joint = robot.bodies[static_cast<size_t>(body)].joint;
    if (!joint.armature_source.empty()) continue;  // rotor_inertia.txt gave it.
    joint.armature = mass[0] * ratio[0] * ratio[0];
    joint.armature_source = path + " <rotor_params>";
    ++set;
  }
  if (!errors.empty()) throw InputError(errors);
  return set;
}

}  // namespace ukemi
