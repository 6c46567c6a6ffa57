#pragma once
// Where `ukemi` looks for robots (ParseOptions::search_dirs): the folders of $UKEMI_ROBOT_PATH
// (colon-separated) first, then <repo>/robots and <repo>/../shared/robots. <repo> is found from
// the executable (build/bin/ukemi → ../../) when that folder has a robots/ folder, otherwise it
// is the source tree the tool was built from (UKEMI_SOURCE_DIR).
#include <string>
#include <vector>

namespace ukemi {

/// The repository root the tool belongs to.
std::string RepoDir();

/// The robot search folders, in order, without duplicates.
std::vector<std::string> RobotSearchDirs();

}  // namespace ukemi
