#include "dsl/cli/search_dirs.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#ifndef UKEMI_SOURCE_DIR
#define UKEMI_SOURCE_DIR "."
#endif

namespace ukemi {
namespace fs = std::filesystem;

std::string RepoDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path repo = exe.parent_path().parent_path().parent_path();
    if (fs::is_directory(repo / "robots", ec)) return repo.lexically_normal().string();
  }
  return fs::path(UKEMI_SOURCE_DIR).lexically_normal().string();
}

std::vector<std::string> RobotSearchDirs() {
  std::vector<std::string> dirs;
  auto add = [&dirs](const std::string& dir) {
    if (!dir.empty() && std::find(dirs.begin(), dirs.end(), dir) == dirs.end()) dirs.push_back(dir);
  };
  if (const char* env = std::getenv("UKEMI_ROBOT_PATH")) {
    std::stringstream ss(env);
    for (std::string dir; std::getline(ss, dir, ':');) add(dir);
  }
  const fs::path repo(RepoDir());
  add((repo / "robots").string());
  add((repo.parent_path() / "shared" / "robots").lexically_normal().string());
  return dirs;
}

}  // namespace ukemi
