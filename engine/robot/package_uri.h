#pragma once
// URDF file references: `package://NAME/rest` resolves to the folder whose package.xml says
// <name>NAME</name> (or a folder named NAME), searched upward from the URDF; `file://` paths are
// absolute; anything else is relative to the URDF's folder (docs/engine.md).
#include <string>

namespace ukemi {

/// The file `uri` names, for a reference found in the URDF at `urdf_path`. Never fails: a
/// package that cannot be found resolves beside the URDF, where the caller's existence check
/// reports it.
std::string ResolveUri(const std::string& uri, const std::string& urdf_path);

}  // namespace ukemi
