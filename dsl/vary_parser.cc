#include "dsl/vary_parser.h"

namespace ukemi {

namespace {

bool IsStop(const Token& t, std::string_view stop) {
  if (stop == "..") return t.kind == TokenKind::kPunct && t.text == "..";
  return t.IsWord(stop);
}

}  // namespace

bool VaryParser::Collect(std::vector<Token>& out, std::string_view stop, std::string_view after) {
  const Token& first = cursor_.Peek();
  while (!cursor_.AtLineEnd() && (stop.empty() || !IsStop(cursor_.Peek(), stop)))
    out.push_back(cursor_.Next());
  if (out.empty()) {
    reporter_.Error(first.where, "missing the value after '" + std::string(after) + "'",
                    std::string("syntax: ") + kSyntax);
    return false;
  }
  if (stop.empty()) return true;
  if (cursor_.AtLineEnd()) {
    reporter_.Error(cursor_.Peek().where,
                    "expected '" + std::string(stop) + "' after the value of '" +
                        std::string(after) + "', got " + Describe(cursor_.Peek()),
                    std::string("syntax: ") + kSyntax);
    return false;
  }
  cursor_.Next();
  return true;
}

bool VaryParser::ParseList(VaryNode& node) {
  const Token& open = cursor_.Peek();
  if (!open.IsPunct('{')) {
    reporter_.Error(open.where, "expected '{' after 'in', got " + Describe(open),
                    "list the values: vary " + node.key + " in {v1, v2, ...}");
    return false;
  }
  cursor_.Next();
  std::vector<Token> value;
  int depth = 0;
  while (true) {
    const Token& t = cursor_.Peek();
    if (t.AtLineEnd()) {
      reporter_.Error(t.where, "expected '}' to close the list, got " + Describe(t));
      return false;
    }
    const bool end = depth == 0 && (t.IsPunct(',') || t.IsPunct('}'));
    if (!end) {
      if (t.IsPunct('(')) ++depth;
      if (t.IsPunct(')')) --depth;
      value.push_back(cursor_.Next());
      continue;
    }
    if (value.empty()) {
      if (t.IsPunct('}') && node.values.empty())
        reporter_.Error(t.where, "empty list: 'vary " + node.key + " in {...}' needs a value");
      else
        reporter_.Error(t.where, "missing a value before '" + t.text + "'");
      return false;
    }
    node.values.push_back(std::move(value));
    value.clear();
    cursor_.Next();
    if (t.IsPunct('}')) break;
  }
  if (!cursor_.AtLineEnd()) {
    reporter_.Error(cursor_.Peek().where,
                    "unexpected " + Describe(cursor_.Peek()) + " after the list of values");
    return false;
  }
  return true;
}

std::optional<VaryNode> VaryParser::Parse() {
  VaryNode node;
  const Token& key = cursor_.Peek();
  if (key.kind != TokenKind::kWord) {
    if (key.kind == TokenKind::kInvalid) return std::nullopt;
    reporter_.Error(key.where,
                    key.AtLineEnd() ? "missing the key after 'vary'"
                                    : "expected a key such as 'push.1.start', got " + Describe(key),
                    std::string("syntax: ") + kSyntax);
    return std::nullopt;
  }
  cursor_.Next();
  node.key = key.text;
  node.key_where = key.where;
  const Token& form = cursor_.Peek();
  node.form_where = form.where;
  if (form.IsWord("from")) {
    node.form = VaryNode::Form::kRange;
    cursor_.Next();
    node.values.resize(3);
    if (!Collect(node.values[0], "to", "from") || !Collect(node.values[1], "step", "to") ||
        !Collect(node.values[2], "", "step"))
      return std::nullopt;
    return node;
  }
  if (form.IsWord("in")) {
    node.form = VaryNode::Form::kList;
    cursor_.Next();
    if (!ParseList(node)) return std::nullopt;
    return node;
  }
  if (form.IsWord("uniform")) {
    node.form = VaryNode::Form::kUniform;
    cursor_.Next();
    node.values.resize(4);
    if (!Collect(node.values[0], "..", "uniform") || !Collect(node.values[1], "samples", "..") ||
        !Collect(node.values[2], "seed", "samples") || !Collect(node.values[3], "", "seed"))
      return std::nullopt;
    return node;
  }
  if (form.kind == TokenKind::kInvalid) return std::nullopt;
  reporter_.Error(
      form.where,
      "expected 'from', 'in' or 'uniform' after '" + node.key + "', got " + Describe(form),
      std::string("syntax: ") + kSyntax);
  return std::nullopt;
}

}  // namespace ukemi
