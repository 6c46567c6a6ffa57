#include "engine/robot/mjcf_armature.h"

#include <tinyxml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "engine/common/error.h"
#include "engine/robot/xml_location.h"

namespace fs = std::filesystem;

namespace ukemi {
namespace {

struct Reader {
  std::string path, text;
  RobotDescription& robot;
  std::vector<Diagnostic> errors;
  /// Class → its joint armature (nullopt: the class does not set it, nor its ancestors).
  std::map<std::string, std::optional<double>> classes;
  int set = 0;

  SourceLocation At(const TiXmlElement* e, const std::string& token = {}) const {
    return XmlLocation(path, text, e, token);
  }
  void Error(const SourceLocation& loc, std::string message, std::string hint = {}) {
    errors.push_back(
        {Severity::kError, loc, std::move(message), std::move(hint), LineOf(text, loc.line)});
  }

  /// The armature attribute of `joint` (an MJCF <joint> element); nullopt when absent.
  std::optional<double> Armature(const TiXmlElement* joint) {
    const char* a = joint->Attribute("armature");
    if (!a) return std::nullopt;
    std::istringstream is(a);
    double v = 0;
    std::string rest;
    if (!(is >> v) || (is >> rest) || !std::isfinite(v) || v < 0) {
      Error(At(joint, std::string("\"") + a + "\""),
            "armature '" + std::string(a) + "' is not a number >= 0",
            "expected armature=\"0.1\" (kg*m^2, or kg for a slide joint)");
      return std::nullopt;
    }
    return v;
  }

  /// A <default> element of class `name` whose parent class gives `inherited`.
  void ReadDefault(const TiXmlElement* d, const std::string& name,
                   std::optional<double> inherited) {
    std::optional<double> armature = inherited;
    if (const TiXmlElement* j = d->FirstChildElement("joint"))
      if (const std::optional<double> a = Armature(j)) armature = a;
    if (classes.count(name)) Error(At(d), "default class '" + name + "' is defined twice");
    classes[name] = armature;
    for (const TiXmlElement* c = d->FirstChildElement("default"); c;
         c = c->NextSiblingElement("default")) {
      const char* cls = c->Attribute("class");
      if (!cls) {
        Error(At(c), "a nested <default> without a class", "expected <default class=\"NAME\">");
        continue;
      }
      ReadDefault(c, cls, armature);
    }
  }

  /// The class `e` names (its `class` attribute), else `active`; false if it names none known.
  bool ClassOf(const TiXmlElement* e, const char* attribute, std::string& active) {
    const char* cls = e->Attribute(attribute);
    if (!cls) return true;
    if (!classes.count(cls)) {
      std::string known;
      for (const auto& [k, v] : classes) known += (known.empty() ? "" : ", ") + k;
      Error(At(e, std::string("\"") + cls + "\""),
            "unknown default class '" + std::string(cls) + "'", "classes defined: " + known);
      return false;
    }
    active = cls;
    return true;
  }

  /// The bodies under `parent`, `active` the class their elements default to.
  void ReadBodies(const TiXmlElement* parent, std::string active) {
    for (const TiXmlElement* e = parent->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Value();
      if (tag == "body") {
        std::string child = active;
        if (ClassOf(e, "childclass", child)) ReadBodies(e, child);
      } else if (tag == "joint") {
        ReadJoint(e, active);
      }
    }
  }

  void ReadJoint(const TiXmlElement* j, std::string active) {
    const char* type = j->Attribute("type");
    if (type && std::string(type) == "free") return;
    const char* name = j->Attribute("name");
    if (!ClassOf(j, "class", active)) return;
    std::optional<double> armature = Armature(j);
    if (!j->Attribute("armature")) armature = classes[active];
    if (!name) return;  // An unnamed joint cannot be the URDF's.
    const int body = robot.FindJoint(name);
    if (body < 0) {
      if (std::any_of(robot.locked_mimics.begin(), robot.locked_mimics.end(),
                      [&](const LockedMimic& m) { return m.joint == name; }))
        return;
      Error(At(j, std::string("\"") + name + "\""),
            "unknown joint '" + std::string(name) + "' for robot '" + robot.name + "'",
            "the MJCF must be of the same robot: its joints named as the URDF's movable joints");
      return;
    }
    if (!armature) return;
    JointDescription& joint = robot.bodies[static_cast<size_t>(body)].joint;
    joint.armature = *armature;
    joint.armature_source = path;
    ++set;
  }
};

}  // namespace

int ApplyMjcfArmature(const std::string& path, RobotDescription& robot) {
  Reader r{path, {}, robot, {}, {}, 0};
  std::ifstream in(path, std::ios::binary);
  if (!fs::is_regular_file(path) || !in)
    throw InputError(SourceLocation{path}, "cannot open MJCF file '" + path + "'");
  std::ostringstream os;
  os << in.rdbuf();
  r.text = os.str();
  TiXmlDocument doc;
  doc.Parse(r.text.c_str());
  if (doc.Error()) {
    SourceLocation loc{path, std::max(1, doc.ErrorRow()), std::max(1, doc.ErrorCol()), 1};
    throw InputError(loc, std::string("malformed XML: ") + doc.ErrorDesc(), {},
                     LineOf(r.text, loc.line));
  }
  const TiXmlElement* root = doc.RootElement();
  if (!root || std::string(root->Value()) != "mujoco")
    throw InputError(root ? r.At(root) : SourceLocation{path},
                     "expected a <mujoco> root element (an MJCF file)", {},
                     root ? LineOf(r.text, root->Row()) : std::string());
  for (const TiXmlElement* inc = root->FirstChildElement("include"); inc;
       inc = inc->NextSiblingElement("include"))
    r.Error(r.At(inc), "<include> is not supported in an armature file",
            "give the MJCF file that holds the <default> classes and the <worldbody>");
  r.classes["main"] = std::nullopt;
  for (const TiXmlElement* d = root->FirstChildElement("default"); d;
       d = d->NextSiblingElement("default")) {
    // The top-level <default> is the class "main" (it may also be written class="main").
    r.classes.erase("main");
    const char* cls = d->Attribute("class");
    r.ReadDefault(d, cls ? cls : "main", std::nullopt);
  }
  if (!r.classes.count("main")) r.classes["main"] = std::nullopt;
  for (const TiXmlElement* w = root->FirstChildElement("worldbody"); w;
       w = w->NextSiblingElement("worldbody"))
    r.ReadBodies(w, "main");
  if (!r.errors.empty()) throw InputError(r.errors);
  return r.set;
}

}  // namespace ukemi
