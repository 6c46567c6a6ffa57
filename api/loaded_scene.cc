#include "ukemi/loaded_scene.h"

#include <algorithm>
#include <exception>

#include "dsl/parse.h"
#include "engine/common/error.h"
#include "ukemi/data_dirs.h"

namespace ukemi {

namespace {

/// ParseOptions for `options`; a malformed `--set` becomes an error at its line of `--set`.
ParseOptions ToParseOptions(const LoadOptions& options, std::vector<Diagnostic>& errors) {
  ParseOptions parse;
  int line = 0;
  for (const std::string& set : options.sets) {
    ++line;
    const size_t eq = set.find('=');
    if (eq == std::string::npos || eq == 0) {
      Diagnostic d;
      d.where = SourceLocation{"--set", line, 1, std::max(1, static_cast<int>(set.size()))};
      d.message = "expected KEY=VALUE, got '" + set + "'";
      d.source_line = set;
      errors.push_back(std::move(d));
      continue;
    }
    parse.overrides.emplace_back(set.substr(0, eq), set.substr(eq + 1));
  }
  parse.strategy = options.strategy;
  parse.variations = options.variations;
  parse.max_runs = options.max_runs;
  parse.search_dirs = options.robot_dirs;
  if (options.standard_robot_dirs)
    for (const std::string& dir : StandardRobotDirs()) parse.search_dirs.push_back(dir);
  return parse;
}

template <typename ParseFn>
LoadedScene Load(const std::string& path, const ParseOptions& parse, double timeout_s,
                 std::vector<Diagnostic> errors, ParseFn parse_fn) {
  LoadedScene scene;
  scene.path = path;
  if (!errors.empty()) {
    scene.diagnostics = std::move(errors);
    return scene;
  }
  DiagnosticList diags;
  std::vector<Diagnostic> thrown;
  try {
    scene.scenario = parse_fn(parse, diags);
  } catch (const InputError& e) {
    scene.scenario.reset();
    thrown = e.diagnostics();
  } catch (const std::exception& e) {
    scene.scenario.reset();
    Diagnostic d;
    d.where.file = path;
    d.message = e.what();
    thrown.push_back(std::move(d));
  }
  scene.diagnostics = diags.items();
  scene.diagnostics.insert(scene.diagnostics.end(), thrown.begin(), thrown.end());
  if (scene.scenario && diags.has_errors()) scene.scenario.reset();
  if (scene.scenario) scene.scenario->timeout_s = timeout_s;
  if (!scene.scenario && scene.diagnostics.empty()) {
    Diagnostic d;
    d.where.file = path;
    d.message = "invalid scenario";
    scene.diagnostics.push_back(std::move(d));
  }
  return scene;
}

auto FromFile(const std::string& path) {
  return [&path](const ParseOptions& parse, DiagnosticList& diags) {
    return ParseScenarioFile(path, parse, diags);
  };
}

}  // namespace

std::string LoadedScene::FormatDiagnostics() const {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += FormatDiagnostic(d);
  return out;
}

LoadedScene LoadScene(const std::string& path, const LoadOptions& options) {
  std::vector<Diagnostic> errors;
  const ParseOptions parse = ToParseOptions(options, errors);
  return Load(path, parse, options.timeout_s, std::move(errors), FromFile(path));
}

LoadedScene LoadSceneText(const std::string& text, const std::string& name,
                          const LoadOptions& options) {
  std::vector<Diagnostic> errors;
  const ParseOptions parse = ToParseOptions(options, errors);
  return Load(name, parse, options.timeout_s, std::move(errors),
              [&text, &name](const ParseOptions& p, DiagnosticList& diags) {
                return ParseScenarioText(text, name, p, diags);
              });
}

}  // namespace ukemi
