#pragma once
// LoadScene with the language's own ParseOptions, for the `ukemi` tool (cli/scene_runner.cc):
// every ParseOptions field reaches the parser as given. Not installed.
#include <string>

#include "dsl/parse.h"
#include "ukemi/loaded_scene.h"

namespace ukemi {

/// LoadScene(path, ...) with `parse` used as is (no standard robot folders added).
LoadedScene LoadSceneWithParseOptions(const std::string& path, const ParseOptions& parse);

}  // namespace ukemi
