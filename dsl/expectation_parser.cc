#include "dsl/expectation_parser.h"

#include <algorithm>

#include "dsl/expectation_grammar.h"
#include "dsl/suggest.h"
#include "dsl/value_parser.h"

namespace ukemi {

namespace {

using Piece = ExpectationPiece;

bool Matches(const Piece& p, const Token& t) {
  switch (p.kind) {
    case Piece::Kind::kWord:
      return t.kind == TokenKind::kWord && t.text == p.text;
    case Piece::Kind::kPunct:
      return t.kind == TokenKind::kPunct && t.text == p.text;
    case Piece::Kind::kLimit:
    case Piece::Kind::kLimit2:
      return t.kind == TokenKind::kNumber;
    case Piece::Kind::kBody:
      return t.kind == TokenKind::kWord || t.kind == TokenKind::kString;
    case Piece::Kind::kBodies:
      return t.IsPunct('{');
  }
  return false;
}

std::string Expected(const Piece& p) {
  switch (p.kind) {
    case Piece::Kind::kWord:
    case Piece::Kind::kPunct:
      return "'" + std::string(p.text) + "'";
    case Piece::Kind::kLimit:
    case Piece::Kind::kLimit2:
      return DescribeDimensions(p.dims);
    case Piece::Kind::kBody:
      return "a body name";
    case Piece::Kind::kBodies:
      return "a set of bodies like {R_foot, L_foot}";
  }
  return {};
}

}  // namespace

void ExpectationParser::SetText(const Token& first, ExpectNode& node) const {
  const Token& last = cursor_.previous();
  node.where = first.where;
  if (last.where.line == first.where.line && last.where.file == first.where.file &&
      last.where.column >= first.where.column)
    node.where.length = last.where.column + last.where.length - first.where.column;
  node.text = reporter_.sources().Text(node.where);
}

std::optional<ExpectNode> ExpectationParser::Parse(const Token& keyword) {
  const std::vector<ExpectationForm>& forms = ExpectationForms();
  std::vector<const ExpectationForm*> candidates;
  for (const ExpectationForm& f : forms) candidates.push_back(&f);
  const Token& first = cursor_.Peek();
  ExpectNode node;
  ValueParser values(cursor_, reporter_);
  for (size_t i = 0;; ++i) {
    const Token& t = cursor_.Peek();
    // Forms that end here are complete if the line ends too.
    const auto complete =
        std::find_if(candidates.begin(), candidates.end(),
                     [&](const ExpectationForm* f) { return f->pieces.size() == i; });
    std::vector<const ExpectationForm*> next;
    for (const ExpectationForm* f : candidates)
      if (f->pieces.size() > i && Matches(f->pieces[i], t)) next.push_back(f);
    if (next.empty()) {
      if (complete != candidates.end() && t.IsWord("for")) {
        // `for S1, S2`: the strategies this expectation applies to.
        cursor_.Next();
        for (;;) {
          const Token& name = cursor_.Peek();
          if (name.kind != TokenKind::kWord) {
            reporter_.Error(name.where, "expected a strategy name after 'for', got " + Describe(name));
            return std::nullopt;
          }
          node.strategies.push_back({name.text, name.where});
          cursor_.Next();
          if (!cursor_.Peek().IsPunct(',')) break;
          cursor_.Next();
        }
        if (!cursor_.Peek().AtLineEnd()) {
          reporter_.Error(cursor_.Peek().where,
                          "unexpected " + Describe(cursor_.Peek()) + " after the expectation's strategies");
          return std::nullopt;
        }
        node.kind = (*complete)->kind;
        break;
      }
      if (complete != candidates.end() && t.AtLineEnd()) {
        node.kind = (*complete)->kind;
        break;
      }
      if (t.kind == TokenKind::kInvalid) return std::nullopt;
      if (complete != candidates.end()) {
        reporter_.Error(t.where, "unexpected " + Describe(t) + " after the expectation");
        return std::nullopt;
      }
      if (i == 0) {
        std::vector<std::string> heads;
        for (const ExpectationForm& f : forms) heads.emplace_back(f.syntax);
        const std::string where_text = t.AtLineEnd() ? "nothing" : Describe(t);
        reporter_.Error(t.AtLineEnd() ? keyword.where : t.where,
                        t.AtLineEnd() ? "missing expectation after 'expect'"
                                      : "unknown expectation " + where_text,
                        "expectations: " + JoinNames(heads, "; "));
        return std::nullopt;
      }
      std::vector<std::string> options, words;
      for (const ExpectationForm* f : candidates) {
        const std::string e = Expected(f->pieces[i]);
        if (std::find(options.begin(), options.end(), e) == options.end()) options.push_back(e);
        if (f->pieces[i].kind == Piece::Kind::kWord) words.emplace_back(f->pieces[i].text);
      }
      std::string hint;
      if (t.kind == TokenKind::kWord) hint = NameHint(t.text, words, "", 0);
      reporter_.Error(t.where, "expected " + JoinNames(options, " or ") + ", got " + Describe(t),
                      hint);
      return std::nullopt;
    }
    candidates = std::move(next);
    const Piece& p = candidates.front()->pieces[i];
    if (p.kind == Piece::Kind::kWord || p.kind == Piece::Kind::kPunct) {
      cursor_.Next();
      continue;
    }
    std::optional<Value> v;
    if (p.kind == Piece::Kind::kLimit || p.kind == Piece::Kind::kLimit2) {
      v = values.ParseQuantity(p.dims);
    } else if (p.kind == Piece::Kind::kBody) {
      v = values.ParseName();
    } else {
      v = values.ParseNameSet();
    }
    if (!v) return std::nullopt;
    if (p.kind == Piece::Kind::kLimit)
      node.limit = std::move(v);
    else if (p.kind == Piece::Kind::kLimit2)
      node.limit2 = std::move(v);
    else if (p.kind == Piece::Kind::kBody)
      node.bodies.push_back({std::get<std::string>(v->data), v->where});
    else
      node.bodies = std::get<std::vector<NameValue>>(v->data);
  }
  SetText(first, node);
  return node;
}

}  // namespace ukemi
