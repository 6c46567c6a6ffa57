#include "dsl/vary_resolver.h"

#include <cmath>
#include <limits>
#include <map>

#include "dsl/checker.h"
#include "dsl/lexer.h"
#include "dsl/overrides.h"
#include "dsl/token_cursor.h"
#include "dsl/value_parser.h"
#include "dsl/vary_parser.h"

namespace ukemi {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ValueSpec Spec(ValueType type, Dimensions dims, Range range, std::string_view what) {
  ValueSpec v;
  v.type = type;
  v.dims = dims;
  v.range = range;
  v.what = what;
  return v;
}

bool IsNumeric(const ValueSpec& v) {
  return v.type == ValueType::kQuantity || v.type == ValueType::kNumber ||
         v.type == ValueType::kInteger;
}

double NumberOf(const Value& v) {
  if (const double* x = std::get_if<double>(&v.data)) return *x;
  if (const Quantity* q = std::get_if<Quantity>(&v.data)) return q->si;
  return kNaN;
}

std::string FormName(VaryNode::Form form) {
  return form == VaryNode::Form::kRange ? "from ... to ... step" : "uniform ... .. ...";
}

}  // namespace

std::vector<VaryNode> VaryResolver::CommandLineNodes() {
  std::vector<VaryNode> nodes;
  if (options_.variations.empty()) return nodes;
  std::string text;
  for (const std::string& v : options_.variations) {
    std::string line = v;
    for (char& c : line)
      if (c == '\n' || c == '\r') c = ' ';
    text += line + "\n";
  }
  const std::string& kept = reporter_.sources().Add(kFile, text);
  TokenCursor cursor(Lexer(kept, kFile, reporter_).VaryLines().Tokenize());
  for (size_t line = 0; line < options_.variations.size() && !cursor.AtEnd(); ++line) {
    if (!cursor.LineHasInvalid() && !cursor.AtLineEnd())
      if (std::optional<VaryNode> node = VaryParser(cursor, reporter_).Parse())
        nodes.push_back(std::move(*node));
    cursor.SkipLine();
  }
  return nodes;
}

std::optional<Value> VaryResolver::ParseValue(const std::vector<Token>& tokens,
                                              const ValueSpec& spec, const std::string& key) {
  std::vector<Token> line = tokens;
  Token end;
  end.kind = TokenKind::kNewline;
  end.where = tokens.back().where;
  end.where.column += end.where.length;
  end.where.length = 1;
  line.push_back(end);
  end.kind = TokenKind::kEnd;
  line.push_back(end);
  TokenCursor cursor(std::move(line));
  return ValueParser(cursor, reporter_).ParseToLineEnd(spec, key);
}

std::optional<Variation> VaryResolver::ResolveOne(const VaryNode& node) {
  const bool push_key = node.key.rfind("push.", 0) == 0;
  std::optional<OverrideApplier::Target> target =
      OverrideApplier(ast_, reporter_)
          .Resolve(node.key, node.key_where,
                   push_key ? std::vector<std::string>{"magnitude", "direction"}
                            : std::vector<std::string>{});
  if (!target) return std::nullopt;
  Variation out;
  out.key = node.key;
  out.set_key = node.key;
  out.where = node.key_where;
  ValueSpec spec;
  if (target->clause) {
    spec = target->clause->value;
  } else {
    const bool magnitude = target->property == "magnitude";
    out.derived =
        magnitude ? Variation::Derived::kPushMagnitude : Variation::Derived::kPushDirection;
    out.set_key = node.key.substr(0, node.key.rfind('.')) + ".force";
    out.push = std::stoi(node.key.substr(5, node.key.rfind('.') - 5));
    const VectorValue* force = target->statement->Get<VectorValue>("force");
    if (!force || force->si.size() != 3) return std::nullopt;  // The push is reported already.
    out.base_force_N = {force->si[0], force->si[1], force->si[2]};
    spec = magnitude ? Spec(ValueType::kQuantity, Dim(Dimension::kForce), Range::kNonNegative,
                            "the push magnitude")
                     : Spec(ValueType::kQuantity, Dim(Dimension::kAngle), Range::kAny,
                            "the push direction");
  }
  if (node.form != VaryNode::Form::kList && !IsNumeric(spec)) {
    reporter_.Error(
        node.form_where,
        "'" + FormName(node.form) + "' needs a number, and '" + node.key + "' is not one",
        "list its values: vary " + node.key + " in {v1, v2, ...}");
    return std::nullopt;
  }
  Checker checker(ast_, reporter_);
  std::vector<Value> values;
  for (size_t i = 0; i < node.values.size(); ++i) {
    ValueSpec s = spec;
    if (node.form == VaryNode::Form::kUniform && i >= 2)
      s = i == 2 ? Spec(ValueType::kInteger, 0, Range::kPositive, "the number of samples")
                 : Spec(ValueType::kInteger, 0, Range::kNonNegative, "the seed");
    std::optional<Value> v = ParseValue(node.values[i], s, node.key);
    if (!v) return std::nullopt;
    const bool step = node.form == VaryNode::Form::kRange && i == 2;
    if (!step) {
      const int before = reporter_.errors();
      checker.CheckRange(*v, s.range, s.what);
      if (reporter_.errors() > before) return std::nullopt;
    }
    values.push_back(std::move(*v));
  }
  if (const Quantity* q = std::get_if<Quantity>(&values[0].data)) {
    out.unit = std::string(SiUnit(q->dim));
    const Token& last = node.values[0].back();
    if (const Unit* u = last.kind == TokenKind::kWord ? FindUnit(last.text) : nullptr) {
      out.written_unit = std::string(u->name);
      out.written_to_si = u->to_si;
    }
  }
  out.integer = spec.type == ValueType::kInteger;
  switch (node.form) {
    case VaryNode::Form::kList:
      out.form = Variation::Form::kList;
      for (const Value& v : values) {
        out.texts.push_back(reporter_.sources().Text(v.where));
        out.si.push_back(NumberOf(v));
      }
      out.count = values.size();
      break;
    case VaryNode::Form::kRange: {
      out.form = Variation::Form::kRange;
      out.first = NumberOf(values[0]);
      const double last = NumberOf(values[1]);
      out.step = NumberOf(values[2]);
      const std::string step_text = reporter_.sources().Text(values[2].where);
      if (out.step == 0) {
        reporter_.Error(values[2].where, "the step must not be zero, got '" + step_text + "'");
        return std::nullopt;
      }
      if ((last - out.first) * out.step < 0) {
        reporter_.Error(
            values[2].where,
            "the step has the wrong sign: from " + reporter_.sources().Text(values[0].where) +
                " to " + reporter_.sources().Text(values[1].where) + " needs a " +
                (out.step < 0 ? "positive" : "negative") + " step, got '" + step_text + "'");
        return std::nullopt;
      }
      const double steps = std::floor((last - out.first) / out.step * (1 + 1e-12) + 1e-9);
      if (!(steps < 1e12)) {
        reporter_.Error(values[2].where, "the step '" + step_text + "' makes too many values");
        return std::nullopt;
      }
      out.count = static_cast<size_t>(steps) + 1;
      break;
    }
    case VaryNode::Form::kUniform: {
      out.form = Variation::Form::kUniform;
      out.low = NumberOf(values[0]);
      out.high = NumberOf(values[1]);
      if (!(out.high > out.low)) {
        reporter_.Error(values[1].where, "empty range: the upper bound '" +
                                             reporter_.sources().Text(values[1].where) +
                                             "' must be above the lower bound '" +
                                             reporter_.sources().Text(values[0].where) + "'");
        return std::nullopt;
      }
      const double samples = NumberOf(values[2]);
      if (!(samples < 1e12)) {
        reporter_.Error(values[2].where, "too many samples");
        return std::nullopt;
      }
      out.count = static_cast<size_t>(samples);
      out.seed = static_cast<std::uint64_t>(NumberOf(values[3]));
      break;
    }
  }
  return out;
}

void VaryResolver::CheckCounts(const std::vector<Variation>& variations) {
  // Uniform lines are zipped (one dimension); the others multiply.
  const Variation* first_uniform = nullptr;
  double runs = 1;
  for (const Variation& v : variations) {
    if (v.form == Variation::Form::kUniform) {
      if (first_uniform) {
        if (v.count != first_uniform->count)
          reporter_.Error(v.where,
                          "uniform lines are zipped by sample index and need the same number of "
                          "samples: " +
                              std::to_string(v.count) + " here, " +
                              std::to_string(first_uniform->count) + " at line " +
                              std::to_string(first_uniform->where.line),
                          "give every uniform line the same 'samples'");
        continue;
      }
      first_uniform = &v;
    }
    const double before = runs;
    runs *= static_cast<double>(v.count);
    if (runs > static_cast<double>(options_.max_runs) &&
        before <= static_cast<double>(options_.max_runs)) {
      char count[32];
      std::snprintf(count, sizeof count, "%.0f", runs);
      reporter_.Error(v.where,
                      std::string("the sweep has ") + count + " runs, more than the limit of " +
                          std::to_string(options_.max_runs),
                      std::string("use fewer values, or allow it with --max-runs ") + count);
    }
  }
}

std::vector<Variation> VaryResolver::Resolve() {
  std::vector<VaryNode> nodes;
  for (const Statement& s : ast_.statements)
    if (s.kind == StatementKind::kVary && s.vary) nodes.push_back(*s.vary);
  for (VaryNode& n : CommandLineNodes()) nodes.push_back(std::move(n));
  std::vector<Variation> variations;
  std::map<std::string, SourceLocation> seen;
  for (const VaryNode& node : nodes) {
    if (auto it = seen.find(node.key); it != seen.end()) {
      reporter_.Error(node.key_where, "'" + node.key + "' is varied twice");
      reporter_.Note(it->second, "first varied here");
      continue;
    }
    seen.emplace(node.key, node.key_where);
    if (std::optional<Variation> v = ResolveOne(node)) variations.push_back(std::move(*v));
  }
  CheckCounts(variations);
  return variations;
}

}  // namespace ukemi
