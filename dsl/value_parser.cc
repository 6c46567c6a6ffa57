#include "dsl/value_parser.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "dsl/suggest.h"

namespace ukemi {

namespace {

std::string ComponentLabels(int min, int max) {
  if (min == 2 && max == 2) return "(x, y)";
  if (min == 2 && max == 3) return "(x, y[, z])";
  if (min == 3 && max == 4) return "(r, g, b[, a])";
  return "(x, y, z)";
}

std::vector<std::string> Strings(const std::vector<std::string_view>& v) {
  return {v.begin(), v.end()};
}

bool IsName(const Token& t) { return t.kind == TokenKind::kWord || t.kind == TokenKind::kString; }

}  // namespace

bool ValueParser::CanStart(const ValueSpec& spec, const Token& t) {
  switch (spec.type) {
    case ValueType::kFlag:
      return true;
    case ValueType::kNumber:
    case ValueType::kInteger:
    case ValueType::kQuantity:
    case ValueType::kResolution:
      return t.kind == TokenKind::kNumber;
    case ValueType::kVector:
      return t.IsPunct('(');
    case ValueType::kAngleOrRpy:
      return t.IsPunct('(') || t.kind == TokenKind::kNumber;
    case ValueType::kName:
    case ValueType::kPosture:
      return IsName(t);
    case ValueType::kString:
      return t.kind == TokenKind::kString;
    case ValueType::kChoice:
    case ValueType::kSwitch:
    case ValueType::kDetect:
    case ValueType::kWeight:
    case ValueType::kGains:
      return t.kind == TokenKind::kWord;
  }
  return false;
}

SourceLocation ValueParser::SpanFrom(const Token& first) const {
  SourceLocation where = first.where;
  const Token& last = cursor_.previous();
  if (last.where.file == first.where.file && last.where.line == first.where.line &&
      last.where.column >= first.where.column)
    where.length = last.where.column + last.where.length - first.where.column;
  return where;
}

void ValueParser::Expected(const Token& got, const std::string& what, std::string hint) {
  if (got.kind == TokenKind::kInvalid) return;
  reporter_.Error(got.where, "expected " + what + ", got " + Describe(got), std::move(hint));
}

std::optional<Value> ValueParser::ParseToLineEnd(const ValueSpec& spec, const std::string& key) {
  std::optional<Value> v = Parse(spec);
  if (!v) return std::nullopt;
  if (!cursor_.AtLineEnd()) {
    reporter_.Error(cursor_.Peek().where,
                    "unexpected " + Describe(cursor_.Peek()) + " after the value of '" + key + "'");
    return std::nullopt;
  }
  return v;
}

std::optional<Value> ValueParser::Parse(const ValueSpec& spec) {
  switch (spec.type) {
    case ValueType::kFlag:
      return Value{std::monostate{}, cursor_.previous().where};
    case ValueType::kNumber:
    case ValueType::kInteger:
      return ParseNumber(spec);
    case ValueType::kQuantity:
      return ParseQuantity(spec.dims);
    case ValueType::kVector:
      return ParseVector(spec);
    case ValueType::kAngleOrRpy: {
      if (cursor_.Peek().IsPunct('(')) {
        ValueSpec v = spec;
        v.type = ValueType::kVector;
        return ParseVector(v);
      }
      return ParseQuantity(spec.dims);
    }
    case ValueType::kName:
      return ParseName();
    case ValueType::kChoice:
      return ParseChoice(spec);
    case ValueType::kString:
      return ParseString();
    case ValueType::kSwitch:
      return ParseSwitch();
    case ValueType::kDetect:
      return ParseDetect();
    case ValueType::kWeight:
      return ParseWeight();
    case ValueType::kGains:
      return ParseGains();
    case ValueType::kResolution:
      return ParseResolution();
    case ValueType::kPosture:
      return ParsePosture();
  }
  return std::nullopt;
}

std::optional<Quantity> ValueParser::ParseUnit(Dimensions dims, const SourceLocation& value) {
  const Token& t = cursor_.Peek();
  const std::string expected = DescribeDimensions(dims);
  if (t.kind == TokenKind::kWord) {
    if (const Unit* u = FindUnit(t.text)) {
      if (dims & Dim(u->dimension)) {
        cursor_.Next();
        return Quantity{u->to_si, u->dimension};
      }
      reporter_.Error(t.where, "expected " + expected + ", got '" + t.text + "'",
                      "'" + t.text + "' is " + std::string(DimensionName(u->dimension)));
      return std::nullopt;
    }
    if (!IsKeyword(t.text)) {
      std::vector<std::string> accepted;
      for (const Unit& u : Units())
        if (dims & Dim(u.dimension)) accepted.emplace_back(u.name);
      const std::string s = Suggest(t.text, accepted);
      reporter_.Error(t.where, "expected " + expected + ", got '" + t.text + "'",
                      s.empty() ? "" : "did you mean '" + s + "'?");
      return std::nullopt;
    }
  }
  if (t.kind == TokenKind::kInvalid) return std::nullopt;
  reporter_.Error(
      value, "missing unit after '" + reporter_.sources().Text(value) + "': expected " + expected);
  return std::nullopt;
}

bool ValueParser::RejectUnit(std::string_view what) {
  const Token& t = cursor_.Peek();
  if (t.kind != TokenKind::kWord || !FindUnit(t.text) || IsKeyword(t.text)) return false;
  reporter_.Error(t.where, std::string(what) + " takes no unit, got '" + t.text + "'");
  return true;
}

std::optional<Value> ValueParser::ParseNumber(const ValueSpec& spec) {
  const Token& t = cursor_.Peek();
  const bool integer = spec.type == ValueType::kInteger;
  if (t.kind != TokenKind::kNumber || (integer && !t.integral)) {
    Expected(t, integer ? "an integer" : "a number");
    return std::nullopt;
  }
  cursor_.Next();
  if (integer && std::fabs(t.number) > 1e9) {
    reporter_.Error(t.where, "integer '" + t.text + "' is too large");
    return std::nullopt;
  }
  if (RejectUnit(spec.what)) return std::nullopt;
  return Value{t.number, t.where};
}

std::optional<Value> ValueParser::ParseQuantity(Dimensions dims) {
  const Token& t = cursor_.Peek();
  if (t.kind != TokenKind::kNumber) {
    Expected(t, DescribeDimensions(dims));
    return std::nullopt;
  }
  cursor_.Next();
  // A plain number where `dims` allows one; a unit after it must still be of `dims`.
  const Token& next = cursor_.Peek();
  if ((dims & Dim(Dimension::kNone)) && !(next.kind == TokenKind::kWord && FindUnit(next.text)))
    return Value{Quantity{t.number, Dimension::kNone}, t.where};
  const std::optional<Quantity> unit = ParseUnit(dims, t.where);
  if (!unit) return std::nullopt;
  return Value{Quantity{t.number * unit->si, unit->dim}, SpanFrom(t)};
}

std::optional<Value> ValueParser::ParseVector(const ValueSpec& spec) {
  const Token& open = cursor_.Peek();
  const std::string labels = ComponentLabels(spec.min_components, spec.max_components);
  if (!open.IsPunct('(')) {
    Expected(open, "a vector " + labels);
    return std::nullopt;
  }
  cursor_.Next();
  VectorValue v;
  while (true) {
    const Token& c = cursor_.Peek();
    if (c.kind != TokenKind::kNumber) {
      Expected(c, "a number");
      return std::nullopt;
    }
    cursor_.Next();
    v.si.push_back(c.number);
    const Token& sep = cursor_.Peek();
    if (sep.IsPunct(')')) break;
    if (sep.IsPunct(',')) {
      cursor_.Next();
      continue;
    }
    const bool unit = sep.kind == TokenKind::kWord && FindUnit(sep.text);
    Expected(sep, "',' or ')'",
             unit ? "write the unit once, after the ')': " + labels + " " + sep.text : "");
    return std::nullopt;
  }
  cursor_.Next();
  const SourceLocation span = SpanFrom(open);
  const int n = static_cast<int>(v.si.size());
  if (n < spec.min_components || n > spec.max_components) {
    const std::string count =
        spec.min_components == spec.max_components
            ? std::to_string(spec.min_components)
            : std::to_string(spec.min_components) + " or " + std::to_string(spec.max_components);
    reporter_.Error(span,
                    "expected " + count + " components " + labels + ", got " + std::to_string(n));
    return std::nullopt;
  }
  if (spec.dims == 0) {
    if (RejectUnit(spec.what)) return std::nullopt;
    return Value{v, span};
  }
  const std::optional<Quantity> unit = ParseUnit(spec.dims, span);
  if (!unit) return std::nullopt;
  for (double& x : v.si) x *= unit->si;
  v.dim = unit->dim;
  return Value{v, SpanFrom(open)};
}

std::optional<Value> ValueParser::ParseName() {
  const Token& t = cursor_.Peek();
  if (!IsName(t)) {
    Expected(t, "a name");
    return std::nullopt;
  }
  cursor_.Next();
  return Value{t.kind == TokenKind::kString ? t.value : t.text, t.where};
}

std::optional<Value> ValueParser::ParseNameSet() {
  const Token& open = cursor_.Peek();
  if (!open.IsPunct('{')) {
    Expected(open, "'{' to start a set of bodies like {R_foot, L_foot}");
    return std::nullopt;
  }
  cursor_.Next();
  std::vector<NameValue> names;
  while (true) {
    const Token& t = cursor_.Peek();
    if (!IsName(t)) {
      Expected(t, "a body name");
      return std::nullopt;
    }
    cursor_.Next();
    names.push_back({t.kind == TokenKind::kString ? t.value : t.text, t.where});
    const Token& sep = cursor_.Peek();
    if (sep.IsPunct('}')) break;
    if (!sep.IsPunct(',')) {
      Expected(sep, "',' or '}'");
      return std::nullopt;
    }
    cursor_.Next();
  }
  cursor_.Next();
  return Value{std::move(names), SpanFrom(open)};
}

std::optional<Value> ValueParser::ParseChoice(const ValueSpec& spec) {
  const Token& t = cursor_.Peek();
  std::string list;
  for (std::string_view c : spec.choices) list += (list.empty() ? "" : ", ") + std::string(c);
  if (t.kind != TokenKind::kWord) {
    Expected(t, "one of " + list);
    return std::nullopt;
  }
  if (std::find(spec.choices.begin(), spec.choices.end(), t.text) == spec.choices.end()) {
    reporter_.Error(t.where, "unknown " + std::string(spec.what) + " '" + t.text + "'",
                    NameHint(t.text, Strings(spec.choices), std::string(spec.what) + "s"));
    return std::nullopt;
  }
  cursor_.Next();
  return Value{t.text, t.where};
}

std::optional<Value> ValueParser::ParsePosture() {
  const Token& first = cursor_.Peek();
  std::optional<Value> name = ParseName();
  if (!name) return std::nullopt;
  const std::string text = std::get<std::string>(name->data);
  auto ends_with = [&](const std::string& suffix) {
    if (first.kind != TokenKind::kString || text.size() <= suffix.size()) return false;
    std::string ext = text.substr(text.size() - suffix.size());
    for (char& c : ext) c = static_cast<char>(std::tolower(c));
    return ext == suffix;
  };
  const bool srdf = ends_with(".srdf");
  PostureValue posture;
  posture.name = NameValue{text, name->where};
  if (ends_with(".txt")) posture.file = text;  // `posture "FILE.txt"`: a posture file by path.
  if (!srdf) return Value{std::move(posture), name->where};
  const Token& state = cursor_.Peek();
  if (!IsName(state)) {
    Expected(state, "the name of one of the SRDF's group states after \"" + text + "\"",
             "posture \"" + text + "\" half_sitting");
    return std::nullopt;
  }
  cursor_.Next();
  const std::string state_name = state.kind == TokenKind::kString ? state.value : state.text;
  posture.srdf = text;
  posture.srdf_where = name->where;
  posture.name = NameValue{state_name, state.where};
  return Value{std::move(posture), SpanFrom(first)};
}

std::optional<Value> ValueParser::ParseString() {
  const Token& t = cursor_.Peek();
  if (t.kind != TokenKind::kString) {
    Expected(t, "a quoted string",
             t.kind == TokenKind::kWord ? "write it in quotes: \"" + t.text + "\"" : "");
    return std::nullopt;
  }
  cursor_.Next();
  return Value{t.value, t.where};
}

std::optional<Value> ValueParser::ParseSwitch() {
  const Token& t = cursor_.Peek();
  if (!t.IsWord("on") && !t.IsWord("off")) {
    Expected(t, "'on' or 'off'");
    return std::nullopt;
  }
  cursor_.Next();
  return Value{t.text == "on", t.where};
}

std::optional<Value> ValueParser::ParseDetect() {
  // tilt > ANGLE | com > LENGTH | capture > LENGTH | freefall [< ACCELERATION]
  static const std::vector<std::string> kRules = {"tilt", "com", "capture", "freefall"};
  const Token& rule = cursor_.Peek();
  if (rule.kind != TokenKind::kWord) {
    Expected(rule, "a detection rule (tilt, com, capture, freefall)");
    return std::nullopt;
  }
  if (std::find(kRules.begin(), kRules.end(), rule.text) == kRules.end()) {
    reporter_.Error(rule.where, "unknown detection rule '" + rule.text + "'",
                    NameHint(rule.text, kRules, "detection rules"));
    return std::nullopt;
  }
  cursor_.Next();
  const bool freefall = rule.text == "freefall";
  const char op = freefall ? '<' : '>';
  if (!cursor_.Peek().IsPunct(op)) {
    if (freefall) {
      // The default threshold: specific force below 0.3 g (docs/controller.md).
      DetectValue d{rule.text, Quantity{0.3 * 9.81, Dimension::kAcceleration}};
      return Value{d, SpanFrom(rule)};
    }
    Expected(cursor_.Peek(), std::string("'") + op + "' after '" + rule.text + "'");
    return std::nullopt;
  }
  cursor_.Next();
  const Dimensions dims = rule.text == "tilt"     ? Dim(Dimension::kAngle)
                          : freefall              ? Dim(Dimension::kAcceleration)
                                                  : Dim(Dimension::kLength);
  std::optional<Value> threshold = ParseQuantity(dims);
  if (!threshold) return std::nullopt;
  DetectValue d{rule.text, std::get<Quantity>(threshold->data)};
  return Value{d, SpanFrom(rule)};
}

std::optional<Value> ValueParser::ParseWeight() {
  const Token& task = cursor_.Peek();
  std::optional<Value> name = ParseName();
  if (!name) return std::nullopt;
  const Token& w = cursor_.Peek();
  if (w.kind != TokenKind::kNumber) {
    Expected(w, "a weight (a number) after the task name");
    return std::nullopt;
  }
  cursor_.Next();
  if (RejectUnit("a task weight")) return std::nullopt;
  return Value{WeightValue{std::get<std::string>(name->data), w.number}, SpanFrom(task)};
}

bool ValueParser::ExpectNumber(const char* what, double& out) {
  const Token& t = cursor_.Peek();
  if (t.kind != TokenKind::kNumber) {
    Expected(t, std::string("a number after '") + what + "'");
    return false;
  }
  cursor_.Next();
  out = t.number;
  return true;
}

std::optional<Value> ValueParser::ParseGains() {
  const Token& first = cursor_.Peek();
  GainsValue g;
  if (!first.IsWord("K")) {
    Expected(first, "'K'", "write gains as: gains K 400 B 20");
    return std::nullopt;
  }
  cursor_.Next();
  if (!ExpectNumber("K", g.K)) return std::nullopt;
  if (!cursor_.Peek().IsWord("B")) {
    Expected(cursor_.Peek(), "'B'", "write gains as: gains K 400 B 20");
    return std::nullopt;
  }
  cursor_.Next();
  if (!ExpectNumber("B", g.B)) return std::nullopt;
  if (RejectUnit("a gain")) return std::nullopt;
  return Value{g, SpanFrom(first)};
}

std::optional<Value> ValueParser::ParseResolution() {
  const Token& w = cursor_.Peek();
  const char* what = "a video size like 1280x720";
  if (w.kind != TokenKind::kNumber || !w.integral) {
    Expected(w, what);
    return std::nullopt;
  }
  cursor_.Next();
  const Token& x = cursor_.Peek();
  double height = 0;
  auto digits = [](std::string_view s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (x.kind == TokenKind::kWord && x.text.size() > 1 && x.text[0] == 'x' &&
      digits(std::string_view(x.text).substr(1)) && x.text.size() < 12) {
    cursor_.Next();
    height = std::stod(x.text.substr(1));
  } else if (x.IsWord("x") && cursor_.Peek(1).kind == TokenKind::kNumber &&
             cursor_.Peek(1).integral) {
    cursor_.Next();
    height = cursor_.Next().number;
  } else {
    Expected(x, "'x' and the height, as in 1280x720");
    return std::nullopt;
  }
  const SourceLocation span = SpanFrom(w);
  if (std::fabs(w.number) > 1e5 || height > 1e5) {
    reporter_.Error(span, "video size '" + reporter_.sources().Text(span) + "' is too large");
    return std::nullopt;
  }
  return Value{Resolution{static_cast<int>(w.number), static_cast<int>(height)}, span};
}

}  // namespace ukemi
