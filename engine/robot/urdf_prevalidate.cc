// The TinyXML pass of the URDF loader (urdf_prevalidate_internal.h): what urdfdom accepts
// silently or rejects without a position, reported at the offending text.
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "engine/robot/package_uri.h"
#include "engine/robot/urdf_prevalidate_internal.h"

namespace fs = std::filesystem;

namespace ukemi {
namespace {

bool ParseDoubles(const char* text, int n, double* out) {
  if (text == nullptr) return false;
  std::istringstream is(text);
  for (int i = 0; i < n; ++i)
    if (!(is >> out[i]) || !std::isfinite(out[i])) return false;
  std::string rest;
  return !(is >> rest);
}

/// "base, thigh, shin": the file's link names for a hint, at most eight.
std::string LinkList(const std::vector<std::string>& links) {
  std::string out;
  for (size_t i = 0; i < links.size() && i < 8; ++i) out += (i ? ", " : "") + links[i];
  if (links.size() > 8) out += ", ... (" + std::to_string(links.size()) + " links)";
  return out;
}

/// What urdfdom rejects with a message but no position: a joint's parent or child link that is
/// missing or not a <link> of the file, a revolute or prismatic joint without <limit>, a limit
/// without effort or velocity, or with a value that is not a number.
void PrevalidateJoints(const TiXmlElement* robot, UrdfContext& ctx) {
  std::vector<std::string> links;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l;
       l = l->NextSiblingElement("link"))
    if (l->Attribute("name")) links.emplace_back(l->Attribute("name"));
  const std::set<std::string> known(links.begin(), links.end());
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const std::string name = j->Attribute("name") ? j->Attribute("name") : "?";
    for (const char* end : {"parent", "child"}) {
      const TiXmlElement* e = j->FirstChildElement(end);
      const char* link = e ? e->Attribute("link") : nullptr;
      if (link == nullptr) {
        ctx.Error(ctx.At(e ? e : j), "joint '" + name + "' has no " + end + " link",
                  std::string("expected <") + end + " link=\"LINK\"/> inside <joint>");
      } else if (!known.count(link)) {
        ctx.Error(ctx.At(e, std::string("\"") + link + "\""),
                  "joint '" + name + "': " + end + " link '" + link + "' does not exist",
                  links.empty() ? std::string("the file has no <link> elements")
                                : "expected one of the file's links: " + LinkList(links));
      }
    }
    const char* type = j->Attribute("type");
    const bool revolute = type && std::string(type) == "revolute";
    const bool prismatic = type && std::string(type) == "prismatic";
    const TiXmlElement* limit = j->FirstChildElement("limit");
    const std::string example =
        prismatic
            ? "<limit lower=\"-0.1\" upper=\"0.1\" effort=\"100\" velocity=\"0.5\"/> (m, N, m/s)"
            : "<limit lower=\"-1.57\" upper=\"1.57\" effort=\"50\" velocity=\"5\"/> (rad, N*m, "
              "rad/s)";
    if (limit == nullptr) {
      if (revolute || prismatic)
        ctx.Error(ctx.At(j, "<joint"), std::string(type) + " joint '" + name + "' has no <limit>",
                  "expected " + example + " inside <joint>");
      continue;
    }
    for (const char* key : {"lower", "upper", "effort", "velocity"}) {
      const char* value = limit->Attribute(key);
      const bool required = std::string(key) == "effort" || std::string(key) == "velocity";
      double v = 0;
      if (value == nullptr && required)
        ctx.Error(ctx.At(limit), "joint '" + name + "': <limit> has no " + key,
                  "expected " + example);
      else if (value != nullptr && !ParseDoubles(value, 1, &v))
        ctx.Error(ctx.At(limit, std::string("\"") + value + "\""),
                  "joint '" + name + "': limit " + key + " '" + value + "' is not a number",
                  "expected " + example);
    }
  }
}

/// A package that `package://` URIs name: where it was found (or where it was looked for), the
/// first reference and how many meshes use it.
struct PackageUse {
  PackageLookup lookup;
  SourceLocation where;
  int meshes = 0;
};

/// The meshes of link `l`: a missing file is an error at it; a `package://` whose package is
/// not found is counted in `packages` and reported once (ReportMissingPackages).
void CheckMeshes(const TiXmlElement* l, const std::string& name, UrdfContext& ctx,
                 std::map<std::string, PackageUse>& missing_packages) {
  for (const char* kind : {"visual", "collision"}) {
    for (const TiXmlElement* g = l->FirstChildElement(kind); g; g = g->NextSiblingElement(kind)) {
      const TiXmlElement* geom = g->FirstChildElement("geometry");
      if (geom == nullptr) continue;
      if (const TiXmlElement* mesh = geom->FirstChildElement("mesh")) {
        const char* file = mesh->Attribute("filename");
        if (file == nullptr) {
          ctx.Error(ctx.At(mesh), "link '" + name + "': <mesh> without filename");
          continue;
        }
        const std::string package = PackageOf(file);
        if (!package.empty()) {
          auto [it, first] = missing_packages.try_emplace(package);
          if (first) {
            it->second.lookup = FindPackage(package, ctx.path);
            it->second.where = ctx.At(mesh, file);
          }
          if (!it->second.lookup.dir) {
            ++it->second.meshes;
            continue;  // Reported once for the package, below.
          }
        }
        const std::string resolved = ResolveUri(file, ctx.path);
        if (!fs::is_regular_file(resolved))
          ctx.Error(ctx.At(mesh, file),
                    "link '" + name + "': mesh file '" + file + "' not found (resolved to '" +
                        resolved + "')",
                    "package://NAME/... resolves to the folder whose package.xml names NAME, "
                    "searched upward from the URDF");
      }
    }
  }
}

/// One error per package that `package://` URIs name and that was not found.
void ReportMissingPackages(const std::map<std::string, PackageUse>& missing_packages,
                           UrdfContext& ctx) {
  for (const auto& [package, use] : missing_packages) {
    if (use.lookup.dir) continue;
    std::string places;
    for (const std::string& dir : use.lookup.searched) places += (places.empty() ? "" : ", ") + dir;
    ctx.Error(use.where,
              "package '" + package + "' not found (" + std::to_string(use.meshes) +
                  (use.meshes == 1 ? " mesh refers" : " meshes refer") + " to it)",
              "looked for a package.xml with <name>" + package + "</name>, a folder named '" +
                  package + "' or a subfolder '" + package + "' in: " + places);
  }
}

/// Checks what urdfdom does not: joint types, masses, meshes and packages. Positions for all.
}  // namespace

void PrevalidateUrdf(const TiXmlElement* robot, UrdfContext& ctx) {
  std::map<std::string, PackageUse> missing_packages;
  static const std::set<std::string> kJointTypes = {"revolute", "continuous", "prismatic",
                                                    "fixed",    "floating",   "planar"};
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const char* type = j->Attribute("type");
    const std::string name = j->Attribute("name") ? j->Attribute("name") : "?";
    if (type == nullptr) {
      ctx.Error(ctx.At(j), "joint '" + name + "' has no type",
                "expected type=\"revolute\", \"continuous\", \"prismatic\" or \"fixed\"");
    } else if (!kJointTypes.count(type)) {
      ctx.Error(ctx.At(j, std::string("\"") + type + "\""),
                "unknown joint type '" + std::string(type) + "' for joint '" + name + "'",
                "expected revolute, continuous, prismatic or fixed");
    } else if (std::string(type) == "floating" || std::string(type) == "planar") {
      ctx.Error(ctx.At(j, type),
                "joint type '" + std::string(type) + "' (joint '" + name + "') is not supported",
                "only the root link floats; use revolute, continuous, prismatic or fixed");
    }
  }
  PrevalidateJoints(robot, ctx);
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l;
       l = l->NextSiblingElement("link")) {
    const std::string name = l->Attribute("name") ? l->Attribute("name") : "?";
    if (const TiXmlElement* in = l->FirstChildElement("inertial")) {
      const TiXmlElement* mass = in->FirstChildElement("mass");
      double m = 0;
      if (mass == nullptr || !ParseDoubles(mass->Attribute("value"), 1, &m)) {
        ctx.Error(ctx.At(mass ? mass : in), "link '" + name + "': missing or unreadable mass",
                  "expected <mass value=\"KG\"/> with a positive number");
      } else if (m < 0) {
        const char* v = mass->Attribute("value");
        ctx.Error(ctx.At(mass, v), "link '" + name + "' has a non-positive mass (" + v + " kg)",
                  "masses must be > 0; remove <inertial> for a massless frame");
      }
      // Whether the inertia is possible is checked on the moving bodies, after fixed joints are
      // merged (ValidateMovingBodies): a massless frame or a part whose inertia only adds up
      // with its parent's is valid URDF.
      ctx.inertia_at[name] = ctx.At(mass ? mass : in);
      ctx.mass_at[name] = mass && mass->Attribute("value") ? ctx.At(mass, mass->Attribute("value"))
                                                           : ctx.At(mass ? mass : in);
      if (const TiXmlElement* ie = in->FirstChildElement("inertia")) {
        const char* keys[] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
        double v[6];
        bool ok = true;
        for (int k = 0; k < 6; ++k) ok = ok && ParseDoubles(ie->Attribute(keys[k]), 1, &v[k]);
        if (!ok)
          ctx.Error(ctx.At(ie), "link '" + name + "': unreadable inertia",
                    "expected ixx, ixy, ixz, iyy, iyz, izz as numbers");
        ctx.inertia_at[name] = ctx.At(ie);
      }
    }
    CheckMeshes(l, name, ctx, missing_packages);
  }
  ReportMissingPackages(missing_packages, ctx);
}

}  // namespace ukemi
