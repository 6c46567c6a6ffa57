#pragma once
// URDF file references: `package://NAME/rest` resolves to the folder whose package.xml says
// <name>NAME</name> (or a folder named NAME), searched upward from the URDF; `file://` paths are
// absolute; anything else is relative to the URDF's folder (docs/engine.md).
#include <optional>
#include <string>
#include <vector>

namespace ukemi {

/// Where `package://NAME/` points for a URDF at `urdf_path`: `dir` is the package's folder, or
/// nullopt when none was found; `searched` lists the folders looked in (the URDF's and each one
/// above it), nearest first.
struct PackageLookup {
  std::optional<std::string> dir;
  std::vector<std::string> searched;
};
PackageLookup FindPackage(const std::string& package, const std::string& urdf_path);

/// The package a `package://NAME/...` URI names ("" for any other URI).
std::string PackageOf(const std::string& uri);

/// The file `uri` names, for a reference found in the URDF at `urdf_path`. Never fails: a
/// package that cannot be found resolves beside the URDF, where the caller's existence check
/// reports it.
std::string ResolveUri(const std::string& uri, const std::string& urdf_path);

}  // namespace ukemi
