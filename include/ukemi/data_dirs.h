#pragma once
// Where ukemi finds its robots and scenes without being told: an installed tree
// (PREFIX/share/ukemi) or the source tree it was built from (docs/library.md).
#include <string>
#include <vector>

namespace ukemi {

/// Folders holding `robots/` and `scenes/`, in search order, each listed once and only if it
/// has a robots/ folder: $UKEMI_DATA_DIR; then EXE/../share/ukemi (EXE: the running program's
/// folder), and if that exists nothing else, so that an installed `ukemi` uses its own data;
/// otherwise EXE/../.. (a build tree's bin/) and the source tree this library was built from.
std::vector<std::string> DataDirs();

/// Robot search folders, in order, without duplicates: the folders of $UKEMI_ROBOT_PATH
/// (colon-separated), then DIR/robots for each of DataDirs(), then DIR/../shared/robots.
std::vector<std::string> StandardRobotDirs();

}  // namespace ukemi
