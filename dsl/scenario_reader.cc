#include "dsl/scenario_reader.h"

#include <algorithm>
#include <filesystem>

#include "dsl/builder.h"
#include "dsl/checker.h"
#include "dsl/lexer.h"
#include "dsl/overrides.h"
#include "dsl/parser.h"
#include "dsl/suggest.h"
#include "dsl/vary_resolver.h"

namespace ukemi {

namespace fs = std::filesystem;

std::optional<Scenario> ScenarioReader::ReadFile(const std::string& path) {
  std::string error;
  std::optional<std::string> text = loader_.Read(path, error);
  if (!text) {
    reporter_.Error(SourceLocation{path, 0, 0, 1}, "cannot read scenario: " + error);
    return std::nullopt;
  }
  return ReadText(*text, path);
}

std::optional<Scenario> ScenarioReader::ReadText(const std::string& text, const std::string& file) {
  ast_.main_file = file;
  ParseInto(file, text, 0);
  const int syntax_errors = reporter_.errors();
  OverrideApplier(ast_, reporter_).Apply(options_.overrides);
  ApplyStrategyOption();
  variations_ = VaryResolver(ast_, reporter_, options_).Resolve();
  ResolveUrdfs();
  Checker(ast_, reporter_).Check(syntax_errors == 0);
  return Finish(file);
}

void ScenarioReader::ParseInto(const std::string& name, const std::string& text, int depth) {
  stack_.push_back(loader_.Identity(name));
  names_.push_back(name);
  const std::string& kept = sources_.Add(name, text);
  std::vector<Statement> statements =
      Parser(Lexer(kept, name, reporter_).Tokenize(), reporter_).ParseFile();
  for (Statement& s : statements) {
    if (reporter_.saturated()) break;
    if (s.kind == StatementKind::kInclude) {
      Include(s, name, depth);
    } else {
      ast_.statements.push_back(std::move(s));
    }
  }
  stack_.pop_back();
  names_.pop_back();
}

std::string ScenarioReader::Resolve(const std::string& relative, const std::string& from,
                                    std::vector<std::string>& tried) const {
  const fs::path rel(relative);
  if (rel.is_absolute()) {
    tried.push_back(rel.parent_path().string());
    return loader_.Exists(relative) ? rel.lexically_normal().string() : "";
  }
  std::vector<fs::path> dirs = {fs::path(from).parent_path()};
  for (const std::string& d : options_.search_dirs) dirs.emplace_back(d);
  for (const fs::path& dir : dirs) {
    const fs::path candidate = (dir / rel).lexically_normal();
    tried.push_back(dir.empty() ? "." : dir.lexically_normal().string());
    if (loader_.Exists(candidate.string())) return candidate.string();
  }
  return "";
}

void ScenarioReader::Include(const Statement& s, const std::string& from, int depth) {
  const Property* p = s.Find("path");
  if (!p) return;
  const std::string& relative = std::get<std::string>(p->value.data);
  std::vector<std::string> tried;
  const std::string path = Resolve(relative, from, tried);
  if (path.empty()) {
    reporter_.Error(p->value.where, "cannot find include file '" + relative + "'",
                    "looked in: " + JoinNames(tried));
    return;
  }
  const std::string identity = loader_.Identity(path);
  const auto cycle = std::find(stack_.begin(), stack_.end(), identity);
  if (cycle != stack_.end()) {
    std::string chain;
    for (auto it = cycle; it != stack_.end(); ++it)
      chain += names_[static_cast<size_t>(it - stack_.begin())] + " -> ";
    reporter_.Error(p->value.where, "include cycle: " + chain + path);
    return;
  }
  if (depth + 1 > kMaxIncludeDepth) {
    reporter_.Error(p->value.where,
                    "includes nested more than " + std::to_string(kMaxIncludeDepth) + " deep");
    return;
  }
  std::string error;
  std::optional<std::string> text = loader_.Read(path, error);
  if (!text) {
    reporter_.Error(p->value.where, "cannot read include file '" + path + "': " + error);
    return;
  }
  ParseInto(path, *text, depth + 1);
}

void ScenarioReader::ApplyStrategyOption() {
  if (!options_.strategy) return;
  const std::string file = "--strategy";
  sources_.Add(file, *options_.strategy);
  const SourceLocation where{file, 1, 1, std::max(1, static_cast<int>(options_.strategy->size()))};
  Statement s;
  s.kind = StatementKind::kController;
  s.where = where;
  s.props.push_back({"strategy", where, Value{*options_.strategy, where}});
  ast_.statements.push_back(std::move(s));
}

void ScenarioReader::ResolveUrdfs() {
  for (Statement& s : ast_.statements) {
    if (s.kind != StatementKind::kRobot) continue;
    // The URDF, the MJCF of `armature from`, the SRDF of `posture "F.srdf" STATE`, the file of
    // `posture "F.txt"` and of `fall controller "F"`: relative to the scenario file, else to
    // each search folder.
    auto resolve = [&](std::string& path, const SourceLocation& where, const char* what) {
      std::vector<std::string> tried;
      const std::string from = where.file.rfind("--", 0) == 0 ? "" : where.file;
      const std::string resolved = Resolve(path, from, tried);
      if (resolved.empty()) {
        reporter_.Error(where, std::string("cannot find ") + what + " '" + path + "'",
                        "looked in: " + JoinNames(tried));
        return;
      }
      path = resolved;
    };
    if (Property* p = s.Find("urdf"))
      resolve(std::get<std::string>(p->value.data), p->value.where, "robot file");
    if (Property* p = s.Find("armature_from"))
      resolve(std::get<std::string>(p->value.data), p->value.where, "MJCF file");
    if (Property* p = s.Find("posture"))
      if (PostureValue* v = std::get_if<PostureValue>(&p->value.data)) {
        if (!v->srdf.empty()) resolve(v->srdf, v->srdf_where, "SRDF file");
        if (!v->file.empty()) resolve(v->file, v->name.where, "posture file");
      }
    if (Property* p = s.Find("fall_controller"))
      resolve(std::get<std::string>(p->value.data), p->value.where, "fall-controller file");
  }
}

std::optional<Scenario> ScenarioReader::Finish(const std::string& file) {
  Scenario scenario = ScenarioBuilder(ast_, reporter_).Build(file);
  scenario.variations = std::move(variations_);
  reporter_.Flush();
  if (reporter_.errors() > 0) return std::nullopt;
  return scenario;
}

}  // namespace ukemi
