#pragma once
// Where `ukemi` looks for robots (ParseOptions::search_dirs): ukemi::StandardRobotDirs()
// (include/ukemi/data_dirs.h): the folders of $UKEMI_ROBOT_PATH, then DIR/robots and
// DIR/../shared/robots for each data folder (installed PREFIX/share/ukemi next to the
// executable, the build tree's repository, the source tree the tool was built from).
#include <string>
#include <vector>

namespace ukemi {

/// The first data folder (holding robots/ and scenes/) the tool finds.
std::string RepoDir();

/// The robot search folders, in order, without duplicates.
std::vector<std::string> RobotSearchDirs();

}  // namespace ukemi
