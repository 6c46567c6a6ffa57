// docs/scenario-language.md documents every statement, clause, `--set` key, expectation, unit
// and material preset of the language (the tables in dsl/ are the source of truth).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "dsl/expectation_grammar.h"
#include "dsl/grammar.h"
#include "dsl/materials.h"
#include "dsl/units.h"

namespace ukemi {
namespace {

std::string Doc() {
  std::ifstream in(UKEMI_SOURCE_DIR "/docs/scenario-language.md");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

bool IsSurface(StatementKind k) {
  return k == StatementKind::kBox || k == StatementKind::kTable || k == StatementKind::kPlane ||
         k == StatementKind::kWall || k == StatementKind::kMattress;
}

bool IsMaterialKey(std::string_view key) {
  return key == "material" || key == "friction" || key == "static_friction" ||
         key == "dynamic_friction" || key == "viscous_friction" || key == "stiffness" ||
         key == "dissipation";
}

TEST(Docs, EveryStatementAndClause) {
  const std::string doc = Doc();
  ASSERT_FALSE(doc.empty());
  for (const StatementSpec& s : Grammar()) {
    EXPECT_NE(doc.find("### `" + std::string(s.keyword) + "`"), std::string::npos) << s.keyword;
    for (const ClauseSpec& c : s.clauses)
      EXPECT_NE(doc.find(std::string(c.words)), std::string::npos) << s.keyword << " " << c.words;
  }
}

TEST(Docs, EverySetKey) {
  const std::string doc = Doc();
  for (const StatementSpec& s : Grammar()) {
    if (s.kind == StatementKind::kExpect || s.kind == StatementKind::kInclude) continue;
    const std::string kw(s.keyword);
    std::vector<const ClauseSpec*> clauses;
    if (s.has_positional) clauses.push_back(&s.positional);
    for (const ClauseSpec& c : s.clauses) clauses.push_back(&c);
    const size_t row = doc.find("| `" + kw + ".N\\|NAME.");
    const std::string surface_row =
        row == std::string::npos ? "" : doc.substr(row, doc.find('\n', row) - row);
    for (const ClauseSpec* c : clauses) {
      const std::string key(c->key);
      if (c->value.type == ValueType::kFlag ||
          (c->key == "name" && s.kind != StatementKind::kScenario))
        continue;
      SCOPED_TRACE(kw + " " + key);
      if (IsSurface(s.kind)) {
        EXPECT_FALSE(surface_row.empty());
        EXPECT_TRUE(surface_row.find("." + key) != std::string::npos ||
                    (IsMaterialKey(key) && surface_row.find("material keys") != std::string::npos));
      } else if (s.singular) {
        EXPECT_NE(doc.find("`" + kw + "." + key + "`"), std::string::npos);
      } else if (s.kind == StatementKind::kJoint) {
        EXPECT_NE(doc.find("`joint.NAME." + key + "`"), std::string::npos);
      } else {
        EXPECT_NE(doc.find("`" + kw + ".N." + key + "`"), std::string::npos);
      }
    }
  }
}

TEST(Docs, EveryExpectationUnitAndPreset) {
  const std::string doc = Doc();
  for (const ExpectationForm& f : ExpectationForms())
    EXPECT_NE(doc.find("`" + std::string(f.syntax) + "`"), std::string::npos) << f.syntax;
  for (const Unit& u : Units())
    EXPECT_NE(doc.find("`" + std::string(u.name) + "`"), std::string::npos) << u.name;
  for (const MaterialPreset& p : MaterialPresets())
    EXPECT_NE(doc.find("| `" + std::string(p.name) + "` |"), std::string::npos) << p.name;
}

}  // namespace
}  // namespace ukemi
