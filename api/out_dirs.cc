#include "ukemi/out_dirs.h"

#include <filesystem>
#include <set>

#include "report/slug.h"

namespace ukemi {

// Slugify is declared by both headers and defined once, in report/slug.cc.

std::string DefaultOutDir(const std::string& scenario_name) {
  return (std::filesystem::path("results") / Slugify(scenario_name)).string();
}

std::vector<std::string> SceneOutDirs(const std::vector<LoadedScene>& scenes,
                                      const std::string& out) {
  std::vector<std::string> dirs(scenes.size());
  std::set<std::string> used;
  for (size_t i = 0; i < scenes.size(); ++i) {
    if (!scenes[i].scenario) continue;
    const std::string base = Slugify(scenes[i].scenario->name);
    std::string slug = base;
    for (int k = 2; used.count(slug) != 0; ++k) slug = base + "_" + std::to_string(k);
    used.insert(slug);
    if (scenes.size() == 1 && !out.empty())
      dirs[i] = out;
    else
      dirs[i] = (std::filesystem::path(out.empty() ? "results" : out) / slug).string();
  }
  return dirs;
}

}  // namespace ukemi
