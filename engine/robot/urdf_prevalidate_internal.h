#pragma once
// Internal to engine/robot's URDF loader: what the TinyXML pass knows of the file (its text,
// the errors found, where each link's mass and inertia are written) and the checks it makes
// before urdfdom reads the file (urdf_prevalidate.cc): joint types and limits, parent and child
// links, masses, inertias that cannot be read, meshes and packages, each error at its position.
#include <tinyxml.h>

#include <map>
#include <string>
#include <vector>

#include "engine/common/diagnostic.h"
#include "engine/robot/xml_location.h"

namespace ukemi {

struct UrdfContext {
  std::string path;
  std::string text;
  std::vector<Diagnostic> errors;
  /// Each link's <inertia> element (else its <mass>, else the <link>), for a moving body's error.
  std::map<std::string, SourceLocation> inertia_at;
  std::map<std::string, SourceLocation> mass_at;  ///< Each link's <mass> value (else <inertial>).

  SourceLocation At(const TiXmlNode* node, const std::string& token = {}) const {
    return XmlLocation(path, text, node, token);
  }
  void Error(const SourceLocation& loc, std::string message, std::string hint = {}) {
    errors.push_back(Diagnostic{Severity::kError, loc, std::move(message), std::move(hint),
                                LineOf(text, loc.line)});
  }
};

/// Checks what urdfdom does not, or does without a position: joint types, a joint's parent or
/// child link, <limit>s, masses, inertias that cannot be read, meshes and packages (one error
/// per missing package). Fills ctx.errors, ctx.mass_at and ctx.inertia_at.
void PrevalidateUrdf(const TiXmlElement* robot, UrdfContext& ctx);

}  // namespace ukemi
