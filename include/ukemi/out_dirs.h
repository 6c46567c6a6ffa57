#pragma once
// Where the outputs of a run go when the caller names no folder, the way `ukemi run`,
// `compare` and `sweep` choose them (docs/outputs.md): results/<slug of the scenario name>/.
#include <string>
#include <vector>

#include "ukemi/loaded_scene.h"

namespace ukemi {

/// A folder-safe name: lowercase ASCII letters and digits, every other run of characters one
/// '_', no leading or trailing '_'; "scenario" when nothing is left.
/// "Front fall (200 N)" → "front_fall_200_n".
std::string Slugify(const std::string& name);

/// "results/<Slugify(scenario_name)>": the default output folder of a scenario.
std::string DefaultOutDir(const std::string& scenario_name);

/// The output folder of each scene of `ukemi run SCENE... [--out DIR]`: `out` itself for a
/// single scene when given; otherwise (DIR or "results")/<slug>, the slugs made unique with
/// _2, _3, ... in order. Invalid scenes (no scenario) get "" and use up no slug.
std::vector<std::string> SceneOutDirs(const std::vector<LoadedScene>& scenes,
                                      const std::string& out);

}  // namespace ukemi
