#include "dsl/parser.h"

#include <algorithm>

#include "dsl/expectation_parser.h"
#include "dsl/suggest.h"
#include "dsl/vary_parser.h"

namespace ukemi {

namespace {

std::string Quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

}  // namespace

std::vector<Statement> Parser::ParseFile() {
  std::vector<Statement> out;
  while (!cursor_.AtEnd() && !reporter_.saturated()) {
    if (cursor_.Peek().kind == TokenKind::kNewline) {
      cursor_.Next();
      continue;
    }
    if (cursor_.LineHasInvalid()) {  // The lexer has said what is wrong with this line.
      cursor_.SkipLine();
      continue;
    }
    std::optional<Statement> s = ParseStatement();
    if (s) out.push_back(std::move(*s));
    cursor_.SkipLine();
  }
  return out;
}

std::optional<Statement> Parser::ParseStatement() {
  const Token& keyword = cursor_.Next();
  if (keyword.kind != TokenKind::kWord) {
    reporter_.Error(keyword.where, "expected a statement, got " + Describe(keyword));
    return std::nullopt;
  }
  const StatementSpec* spec = FindStatement(keyword.text);
  if (!spec) {
    std::vector<std::string> names;
    for (const StatementSpec& s : Grammar()) names.emplace_back(s.keyword);
    reporter_.Error(keyword.where, "unknown statement '" + keyword.text + "'",
                    SuggestOrList(keyword.text, names, "statements"));
    return std::nullopt;
  }
  Statement s;
  s.kind = spec->kind;
  s.where = keyword.where;
  if (spec->kind == StatementKind::kExpect) {
    std::optional<ExpectNode> node = ExpectationParser(cursor_, reporter_).Parse(keyword);
    if (!node) return std::nullopt;
    s.expect = std::move(node);
    return s;
  }
  if (spec->kind == StatementKind::kVary) {
    std::optional<VaryNode> node = VaryParser(cursor_, reporter_).Parse();
    if (!node) return std::nullopt;
    s.vary = std::move(node);
    return s;
  }
  if (spec->has_positional && !ParsePositional(*spec, keyword, s)) {
    s.broken = true;
    return s;
  }
  while (!cursor_.AtLineEnd()) {
    if (!ParseClause(*spec, s)) {
      s.broken = true;
      break;
    }
  }
  return s;
}

bool Parser::ParsePositional(const StatementSpec& spec, const Token& keyword, Statement& s) {
  const Token& t = cursor_.Peek();
  const bool clause_next = t.AtLineEnd() || IsClauseStart(spec);
  if (!spec.positional_required && clause_next) return true;
  if (!spec.positional_required && !ValueParser::CanStart(spec.positional.value, t)) {
    // `simulate fast`: a word that is no near miss of a clause is a bad positional value.
    std::vector<std::string> words;
    for (const ClauseSpec& c : spec.clauses) words.emplace_back(c.words);
    if (t.kind != TokenKind::kWord || !Suggest(t.text, words).empty()) return true;
  }
  if (spec.positional_required && clause_next && t.kind != TokenKind::kString) {
    reporter_.Error(
        t.where,
        "missing " + std::string(spec.positional.value.what) + " after '" + keyword.text + "'",
        "syntax: " + std::string(spec.syntax));
    return false;
  }
  return ParseClauseValue(spec.positional, t.where, s);
}

bool Parser::ParseClauseValue(const ClauseSpec& clause, const SourceLocation& key_where,
                              Statement& s) {
  std::optional<Value> v = values_.Parse(clause.value);
  if (!v) return false;
  s.props.push_back(Property{clause.key, key_where, std::move(*v)});
  return true;
}

const ClauseSpec* Parser::MatchClause(const StatementSpec& spec, size_t& word_count) const {
  const ClauseSpec* best = nullptr;
  size_t best_words = 0;
  bool best_fits = false;
  for (const ClauseSpec& c : spec.clauses) {
    const std::vector<std::string_view>& words = c.word_list;
    bool match = true;
    for (size_t i = 0; i < words.size() && match; ++i) {
      const Token& t = cursor_.Peek(i);
      match = (t.kind == TokenKind::kWord || t.kind == TokenKind::kPunct) && t.text == words[i];
    }
    if (!match) continue;
    // Between `at (x, y, z) m` and `at 1 s`: the one whose value can start here, else the
    // scalar one (so that `at fast` asks for a duration).
    const bool fits = ValueParser::CanStart(c.value, cursor_.Peek(words.size()));
    const bool scalar = c.value.type != ValueType::kVector;
    const bool better =
        fits != best_fits ? fits : scalar && best && best->value.type == ValueType::kVector;
    if (!best || words.size() > best_words || (words.size() == best_words && better)) {
      best = &c;
      best_words = words.size();
      best_fits = fits;
    }
  }
  word_count = best_words;
  return best;
}

bool Parser::IsClauseStart(const StatementSpec& spec) const {
  size_t n = 0;
  return MatchClause(spec, n) != nullptr;
}

void Parser::ReportUnknownClause(const StatementSpec& spec, const Token& t) {
  const std::string syntax = "syntax: " + std::string(spec.syntax);
  if (t.kind != TokenKind::kWord) {
    if (t.kind == TokenKind::kInvalid) return;
    reporter_.Error(
        t.where, "expected a property of '" + std::string(spec.keyword) + "', got " + Describe(t),
        syntax);
    return;
  }
  // The first word of a several-word clause, then a wrong word: `max stp 1 ms`.
  std::vector<std::string> seconds;
  for (const ClauseSpec& c : spec.clauses) {
    const std::vector<std::string_view>& words = c.word_list;
    if (words.size() > 1 && words[0] == t.text) seconds.emplace_back(words[1]);
  }
  const Token& next = cursor_.Peek(1);
  if (!seconds.empty() && next.kind != TokenKind::kInvalid) {
    std::string expected;
    for (const std::string& w : seconds) expected += (expected.empty() ? "" : " or ") + Quoted(w);
    reporter_.Error(next.where,
                    "expected " + expected + " after '" + t.text + "', got " + Describe(next),
                    next.kind == TokenKind::kWord ? NameHint(next.text, seconds, "", 0) : "");
    return;
  }
  std::vector<std::string> names;
  for (const ClauseSpec& c : spec.clauses)
    if (std::find(names.begin(), names.end(), c.words) == names.end()) names.emplace_back(c.words);
  reporter_.Error(t.where,
                  "unknown property '" + t.text + "' for '" + std::string(spec.keyword) + "'",
                  SuggestOrList(t.text, names, "'" + std::string(spec.keyword) + "' takes"));
}

bool Parser::ParseClause(const StatementSpec& spec, Statement& s) {
  size_t words = 0;
  const ClauseSpec* clause = MatchClause(spec, words);
  const Token& first = cursor_.Peek();
  if (!clause) {
    ReportUnknownClause(spec, first);
    return false;
  }
  const SourceLocation key_where = first.where;
  for (size_t i = 0; i < words; ++i) cursor_.Next();
  if (!clause->repeatable) {
    if (const Property* earlier = s.Find(clause->key)) {
      reporter_.Error(key_where, "duplicate property '" + std::string(clause->words) + "'");
      reporter_.Note(earlier->key_where, "first given here");
      return false;
    }
  }
  return ParseClauseValue(*clause, key_where, s);
}

}  // namespace ukemi
