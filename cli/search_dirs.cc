#include "cli/search_dirs.h"

#include "ukemi/data_dirs.h"

#ifndef UKEMI_SOURCE_DIR
#define UKEMI_SOURCE_DIR "."
#endif

namespace ukemi {

std::string RepoDir() {
  const std::vector<std::string> dirs = DataDirs();
  return dirs.empty() ? std::string(UKEMI_SOURCE_DIR) : dirs.front();
}

std::vector<std::string> RobotSearchDirs() { return StandardRobotDirs(); }

}  // namespace ukemi
