#include "dsl/overrides.h"

#include <algorithm>

#include "dsl/lexer.h"
#include "dsl/suggest.h"
#include "dsl/token_cursor.h"
#include "dsl/value_parser.h"

namespace ukemi {

namespace {

std::string OneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

std::string Plural(std::string_view keyword, size_t n) {
  std::string word(keyword);
  if (n != 1) word += (word.back() == 's' || word.back() == 'x' || word.back() == 'h') ? "es" : "s";
  return std::to_string(n) + " " + word;
}

bool IsSurface(StatementKind k) {
  return k == StatementKind::kBox || k == StatementKind::kTable || k == StatementKind::kPlane ||
         k == StatementKind::kWall || k == StatementKind::kMattress;
}

bool Settable(const StatementSpec& s) {
  return s.kind != StatementKind::kExpect && s.kind != StatementKind::kInclude &&
         s.kind != StatementKind::kVary;
}

std::vector<std::string> Keys(const StatementSpec& spec) {
  std::vector<std::string> keys;
  if (spec.has_positional && spec.kind != StatementKind::kJoint && !IsSurface(spec.kind))
    keys.emplace_back(spec.positional.key);
  for (const ClauseSpec& c : spec.clauses)
    if (c.value.type != ValueType::kFlag &&
        std::find(keys.begin(), keys.end(), c.key) == keys.end())
      keys.emplace_back(c.key);
  return keys;
}

}  // namespace

void OverrideApplier::Apply(const std::vector<std::pair<std::string, std::string>>& overrides) {
  if (overrides.empty()) return;
  std::string text;
  for (const auto& [key, value] : overrides) text += OneLine(key) + "=" + OneLine(value) + "\n";
  reporter_.sources().Add(kFile, text);
  int line = 0;
  for (const auto& [key, value] : overrides) ApplyOne(++line, OneLine(key), OneLine(value));
}

std::optional<Value> OverrideApplier::ParseValue(const ClauseSpec& clause, int line,
                                                 int value_column, const std::string& value,
                                                 const std::string& key) {
  if (clause.value.type == ValueType::kString && (value.empty() || value[0] != '"')) {
    // A path or a name given bare on the command line: take it as written.
    const size_t b = value.find_first_not_of(" \t");
    const size_t e = value.find_last_not_of(" \t");
    const std::string raw = b == std::string::npos ? "" : value.substr(b, e - b + 1);
    SourceLocation where{kFile, line,
                         value_column + static_cast<int>(b == std::string::npos ? 0 : b),
                         std::max(1, static_cast<int>(raw.size()))};
    if (raw.empty()) {
      reporter_.Error(where, "expected a value for '" + key + "', got nothing");
      return std::nullopt;
    }
    return Value{raw, where};
  }
  const std::string padded = std::string(static_cast<size_t>(value_column - 1), ' ') + value;
  TokenCursor cursor(Lexer(padded, kFile, reporter_, line).Tokenize());
  if (cursor.LineHasInvalid()) return std::nullopt;
  return ValueParser(cursor, reporter_).ParseToLineEnd(clause.value, key);
}

Statement* OverrideApplier::FindTarget(const StatementSpec& spec, const Segment& selector) {
  std::vector<Statement*> all;
  for (Statement& s : ast_.statements)
    if (s.kind == spec.kind) all.push_back(&s);
  const bool index =
      !selector.text.empty() && std::all_of(selector.text.begin(), selector.text.end(),
                                            [](char c) { return c >= '0' && c <= '9'; });
  if (index) {
    const size_t n = selector.text.size() < 9 ? std::stoul(selector.text) : 0;
    if (n >= 1 && n <= all.size()) return all[n - 1];
    reporter_.Error(selector.where, "no " + std::string(spec.keyword) + " " + selector.text +
                                        ": the scenario has " + Plural(spec.keyword, all.size()));
    return nullptr;
  }
  std::vector<std::string> names;
  for (Statement* s : all) {
    const std::string* name = s->Get<std::string>("name");
    if (!name) continue;
    if (*name == selector.text) return s;
    names.push_back(*name);
  }
  reporter_.Error(selector.where,
                  "no " + std::string(spec.keyword) + " named '" + selector.text + "'",
                  NameHint(selector.text, names, std::string(spec.keyword) + " names"));
  return nullptr;
}

std::optional<OverrideApplier::Target> OverrideApplier::Resolve(
    const std::string& key, const SourceLocation& where, const std::vector<std::string>& extra) {
  std::vector<Segment> segs;
  for (size_t start = 0;;) {
    const size_t dot = key.find('.', start);
    const size_t end = dot == std::string::npos ? key.size() : dot;
    segs.push_back({key.substr(start, end - start),
                    SourceLocation{where.file, where.line, where.column + static_cast<int>(start),
                                   std::max(1, static_cast<int>(end - start))}});
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  const SourceLocation whole{where.file, where.line, where.column,
                             std::max(1, static_cast<int>(key.size()))};
  if (segs.size() == 1 && (segs[0].text == "duration" || segs[0].text == "strategy")) {
    const Segment alias = segs[0];
    segs = {{segs[0].text == "duration" ? "simulate" : "controller", whole}, alias};
  }
  const StatementSpec* spec = FindStatement(segs[0].text);
  if (!spec || !Settable(*spec)) {
    std::vector<std::string> names;
    for (const StatementSpec& s : Grammar())
      if (Settable(s)) names.emplace_back(s.keyword);
    reporter_.Error(segs[0].where, "unknown statement '" + segs[0].text + "'",
                    SuggestOrList(segs[0].text, names, "statements"));
    return std::nullopt;
  }
  const std::string keyword(spec->keyword);
  const bool joint = spec->kind == StatementKind::kJoint;
  const size_t want = spec->singular ? 2 : 3;
  if (joint ? (segs.size() < 2 || segs.size() > 3) : segs.size() != want) {
    const std::string shape = spec->singular ? keyword + ".PROPERTY"
                              : joint        ? "joint.NAME or joint.NAME.PROPERTY"
                              : IsSurface(spec->kind)
                                  ? keyword + ".NAME.PROPERTY or " + keyword + ".N.PROPERTY"
                                  : keyword + ".N.PROPERTY (N counts from 1)";
    reporter_.Error(whole, "expected a key like '" + shape + "', got '" + key + "'");
    return std::nullopt;
  }
  Target target;
  target.spec = spec;
  target.property = joint && segs.size() == 2 ? "angle" : segs.back().text;
  target.clause = FindClause(*spec, target.property);
  std::vector<std::string> keys = Keys(*spec);
  const bool is_extra = !spec->singular && !joint &&
                        std::find(extra.begin(), extra.end(), target.property) != extra.end();
  if (!spec->singular && !joint) keys.insert(keys.end(), extra.begin(), extra.end());
  if (is_extra) {
    target.clause = nullptr;
  } else if (!target.clause || std::find(keys.begin(), keys.end(), target.property) == keys.end()) {
    reporter_.Error(segs.back().where,
                    "unknown property '" + target.property + "' for '" + keyword + "'",
                    SuggestOrList(target.property, keys, "'" + keyword + "' has"));
    return std::nullopt;
  }
  if (joint) {
    target.joint = segs[1].text;
    target.joint_where = segs[1].where;
  } else if (!spec->singular && !(target.statement = FindTarget(*spec, segs[1]))) {
    return std::nullopt;
  }
  return target;
}

void OverrideApplier::ApplyOne(int line, const std::string& key, const std::string& value) {
  const SourceLocation whole{kFile, line, 1, std::max(1, static_cast<int>(key.size()))};
  const std::optional<Target> t = Resolve(key, whole);
  if (!t) return;
  Statement* target = t->statement;
  Statement fresh;
  if (!target) {
    fresh.kind = t->spec->kind;
    fresh.where = whole;
    if (!t->joint.empty())
      fresh.props.push_back({"name", t->joint_where, Value{t->joint, t->joint_where}});
    target = &fresh;
  }
  const ClauseSpec* clause = t->clause;
  std::optional<Value> v = ParseValue(*clause, line, static_cast<int>(key.size()) + 2, value, key);
  if (!v) return;
  if (Property* p = target->Find(clause->key); p && target != &fresh) {
    p->value = std::move(*v);
    p->key_where = whole;
  } else {
    target->props.push_back({clause->key, whole, std::move(*v)});
  }
  if (target == &fresh) ast_.statements.push_back(std::move(fresh));
}

}  // namespace ukemi
