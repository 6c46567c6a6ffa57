#pragma once
// The syntax tree of a scenario: a flat list of statements (includes already spliced in), each
// a keyword and its properties. Every node carries where it was written. Values are in SI.
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "dsl/grammar.h"
#include "dsl/units.h"
#include "dsl/vary_node.h"
#include "dsl/scenario.h"
#include "engine/common/diagnostic.h"

namespace ukemi {

struct Quantity {
  double si = 0;
  Dimension dim = Dimension::kNone;
};

struct VectorValue {
  std::vector<double> si;  ///< 2 to 4 components.
  Dimension dim = Dimension::kNone;
};

struct DetectValue {
  std::string rule;  ///< "tilt" | "com"
  Quantity threshold;
};

struct WeightValue {
  std::string task;
  double weight = 0;
};

struct GainsValue {
  double K = 0, B = 0;
};

struct Resolution {
  int width = 0, height = 0;
};

struct NameValue {
  std::string name;
  SourceLocation where;
};

/// `posture NAME` (a posture file found beside the URDF), `posture "FILE.txt"` (a posture file
/// by path) or `posture "FILE.srdf" STATE` (an SRDF group state).
struct PostureValue {
  std::string file;  ///< `posture "FILE.txt"`: the path as written (resolved by the reader).
  std::string srdf;  ///< The SRDF path as written ("" for a posture file).
  SourceLocation srdf_where;
  NameValue name;  ///< The posture or the group state.
};

/// monostate: a flag; double: a plain number or an integer; std::string: a name, a choice or a
/// string; bool: on | off.
using ValueData =
    std::variant<std::monostate, double, Quantity, VectorValue, std::string, bool, DetectValue,
                 WeightValue, GainsValue, Resolution, std::vector<NameValue>, PostureValue>;

struct Value {
  ValueData data;
  SourceLocation where;  ///< The whole value, unit included.
};

struct Property {
  std::string_view key;      ///< ClauseSpec::key
  SourceLocation key_where;  ///< The clause's first word (the value, for a positional).
  Value value;
};

/// An `expect` line.
struct ExpectNode {
  ExpectationKind kind = ExpectationKind::kNoJointLimitHit;
  std::string text;      ///< As written after `expect`.
  SourceLocation where;  ///< Of `text`.
  std::optional<Value> limit, limit2;
  std::vector<NameValue> bodies;
  /// `... for S1, S2`: the strategies the expectation applies to (empty: every strategy).
  std::vector<NameValue> strategies;
};

struct Statement {
  StatementKind kind = StatementKind::kScenario;
  SourceLocation where;  ///< The keyword.
  std::vector<Property> props;
  bool broken = false;  ///< A syntax error cut it short (its other checks are skipped).
  std::optional<ExpectNode> expect;
  std::optional<VaryNode> vary;  ///< kVary

  const Property* Find(std::string_view key) const {
    for (const Property& p : props)
      if (p.key == key) return &p;
    return nullptr;
  }
  Property* Find(std::string_view key) {
    for (Property& p : props)
      if (p.key == key) return &p;
    return nullptr;
  }
  template <typename T>
  const T* Get(std::string_view key) const {
    const Property* p = Find(key);
    return p ? std::get_if<T>(&p->value.data) : nullptr;
  }
};

struct Ast {
  std::vector<Statement> statements;
  std::string main_file;  ///< Name of the main file in locations.
  int syntax_errors = 0;
};

}  // namespace ukemi
