#include "ukemi/data_dirs.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#ifndef UKEMI_SOURCE_DIR
#define UKEMI_SOURCE_DIR "."
#endif

namespace ukemi {
namespace fs = std::filesystem;

namespace {

void AddUnique(std::vector<std::string>& dirs, const fs::path& dir) {
  const std::string s = dir.lexically_normal().string();
  if (!s.empty() && std::find(dirs.begin(), dirs.end(), s) == dirs.end()) dirs.push_back(s);
}

bool HasRobots(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "robots", ec);
}

}  // namespace

std::vector<std::string> DataDirs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("UKEMI_DATA_DIR"); env && HasRobots(env)) AddUnique(dirs, env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path bin = ec ? fs::path() : exe.parent_path();
  const fs::path installed = bin.parent_path() / "share" / "ukemi";
  if (!bin.empty() && HasRobots(installed)) {
    // An installed program uses its own data only, never the tree it was built from.
    AddUnique(dirs, installed);
    return dirs;
  }
  if (!bin.empty() && HasRobots(bin.parent_path().parent_path()))
    AddUnique(dirs, bin.parent_path().parent_path());
  if (HasRobots(UKEMI_SOURCE_DIR)) AddUnique(dirs, UKEMI_SOURCE_DIR);
  return dirs;
}

std::vector<std::string> StandardRobotDirs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("UKEMI_ROBOT_PATH")) {
    std::stringstream ss(env);
    for (std::string dir; std::getline(ss, dir, ':');)
      if (!dir.empty()) AddUnique(dirs, dir);
  }
  const std::vector<std::string> data = DataDirs();
  for (const std::string& d : data) AddUnique(dirs, fs::path(d) / "robots");
  for (const std::string& d : data)
    AddUnique(dirs, fs::path(d).parent_path() / "shared" / "robots");
  return dirs;
}

}  // namespace ukemi
