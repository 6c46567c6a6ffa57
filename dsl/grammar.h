#pragma once
// The statements of the scenario language as data: each statement's keyword, its positional
// argument, its clauses (`words value`), which clauses it needs, and the `--set` key of each
// clause. The parser, the `--set` overrides, the checker and docs/scenario-language.md all follow
// this table, so a clause's syntax and its `--set` key cannot drift apart.
#include <string_view>
#include <vector>

#include "dsl/units.h"

namespace ukemi {

enum class StatementKind {
  kScenario,
  kInclude,
  kRobot,
  kJoint,
  kDrop,
  kGround,
  kBox,
  kTable,
  kPlane,
  kWall,
  kMattress,
  kPush,
  kImpulse,
  kController,
  kSimulate,
  kCamera,
  kVideo,
  kSnapshot,
  kExpect,
  kVary,  ///< `vary KEY ...`: a sweep dimension (dsl/vary_parser.h), not a setting.
};

enum class ValueType {
  kFlag,        ///< No value: `follow`, `none`.
  kNumber,      ///< A plain number: 0.8
  kInteger,     ///< 15
  kQuantity,    ///< A number and a unit of one of `dims`: 0.2 s
  kVector,      ///< (x, y, z) UNIT, min..max components; no unit when dims == 0.
  kAngleOrRpy,  ///< 30 deg (a yaw) or (r, p, y) deg
  kName,        ///< A word or a quoted string: a body, a joint, a task, a frame.
  kChoice,      ///< One word of `choices`.
  kString,      ///< A quoted string: a path, the scenario's name.
  kSwitch,      ///< on | off
  kDetect,      ///< tilt > 15 deg | com > 0.05 m
  kWeight,      ///< TASK 10
  kGains,       ///< K 400 B 20
  kResolution,  ///< 1280x720
  kPosture,     ///< half_sitting | "FILE.srdf" GROUP_STATE
};

enum class Range { kAny, kPositive, kNonNegative, kNonZero };

struct ValueSpec {
  ValueType type = ValueType::kFlag;
  Dimensions dims = 0;
  int min_components = 3, max_components = 3;
  Range range = Range::kAny;
  std::vector<std::string_view> choices;  ///< kChoice
  std::string_view what;                  ///< Names the value in messages: "the push duration".
};

struct ClauseSpec {
  std::string_view words;  ///< As written, space-separated: "max step". Empty: positional.
  std::string_view key;    ///< Property key and `--set` key: "max_step".
  ValueSpec value;
  std::string_view syntax;                  ///< For messages and docs: "max step 1 ms".
  bool repeatable = false;                  ///< May appear several times (weight).
  std::vector<std::string_view> word_list;  ///< `words` split at spaces (Grammar() fills it).
};

struct StatementSpec {
  StatementKind kind;
  std::string_view keyword;
  bool singular = false;  ///< One per scenario: a later one overrides the properties it sets.
  bool has_positional = false;
  bool positional_required = false;
  ClauseSpec positional;  ///< The argument right after the keyword (name, path, body...).
  std::vector<ClauseSpec> clauses;
  std::vector<std::string_view> required;  ///< Keys that must be given.
  std::string_view syntax;                 ///< One line, for hints.
};

/// Every statement, in documentation order.
const std::vector<StatementSpec>& Grammar();
/// The statement with this keyword; nullptr if none.
const StatementSpec* FindStatement(std::string_view keyword);
const StatementSpec& SpecOf(StatementKind kind);
/// The clause (or the positional argument) with this key; nullptr if none.
const ClauseSpec* FindClause(const StatementSpec& spec, std::string_view key);
/// "max step" → {"max", "step"}.
std::vector<std::string_view> SplitWords(std::string_view words);
/// Whether `word` is a keyword anywhere in the language (statement, clause or expectation word).
bool IsKeyword(std::string_view word);

}  // namespace ukemi
