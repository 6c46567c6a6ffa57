// `include`: relative to the including file, else the search folders; later statements override
// earlier singular ones; errors inside an included file point into it; missing files, cycles
// and runaway nesting are errors at the include.
#include <gtest/gtest.h>

#include "tests/dsl/dsl_test_util.h"

namespace ukemi {
namespace {

using dsl_test::TempDir;

std::optional<Scenario> Read(const std::string& path, DiagnosticList& diags,
                             ParseOptions options = dsl_test::Options()) {
  return ParseScenarioFile(path, options, diags);
}

TEST(Include, SplicesTheFileAndLaterStatementsOverride) {
  TempDir dir;
  dir.Write("common/base.fall",
            "robot \"hrp4like/hrp4like.urdf\" posture half_sitting\nsimulate 3 s accuracy 1e-5\n"
            "ground friction 0.5\nbox crate size (1, 1, 1) m at (3, 0) m\n");
  const std::string scene =
      dir.Write("scene.fall", "include \"common/base.fall\"\nsimulate 1 s\nground height 0.1 m\n");
  DiagnosticList diags;
  const auto s = Read(scene, diags);
  ASSERT_TRUE(s) << diags.Format();
  EXPECT_EQ(s->world.sim.duration_s, 1.0);
  EXPECT_EQ(s->world.sim.accuracy, 1e-5);
  EXPECT_EQ(s->world.surfaces[0].material.static_friction, 0.5);
  EXPECT_EQ(s->world.surfaces[0].height, 0.1);
  EXPECT_EQ(s->world.surfaces[1].where.file, dir.path() + "/common/base.fall");
  EXPECT_EQ(s->world.surfaces[1].where.line, 4);
  // A box `at (x, y)` stands on the final ground, even when the ground is set after it.
}

TEST(Include, FoundThroughTheSearchDirs) {
  TempDir dir;
  dir.Write("lib/shared.fall", "simulate 2 s\n");
  const std::string scene =
      dir.Write("scenes/a.fall", "robot \"hrp4like/hrp4like.urdf\"\ninclude \"shared.fall\"\n");
  ParseOptions o = dsl_test::Options();
  o.search_dirs.push_back(dir.path() + "/lib");
  DiagnosticList diags;
  const auto s = Read(scene, diags, o);
  ASSERT_TRUE(s) << diags.Format();
  EXPECT_EQ(s->world.sim.duration_s, 2.0);
}

TEST(Include, ErrorInsideAnIncludedFileIsReportedThere) {
  TempDir dir;
  dir.Write("inc.fall", "# header\nsimulate 3 m\n");
  const std::string scene =
      dir.Write("a.fall", "robot \"hrp4like/hrp4like.urdf\"\ninclude \"inc.fall\"\n");
  DiagnosticList diags;
  EXPECT_FALSE(Read(scene, diags));
  EXPECT_EQ(diags.Format(), dir.path() +
                                "/inc.fall:2:12: error: expected a duration (ms, s), "
                                "got 'm'\n  simulate 3 m\n             ^\n"
                                "  hint: 'm' is a length\n");
}

TEST(Include, MissingFile) {
  TempDir dir;
  const std::string scene =
      dir.Write("a.fall", "robot \"hrp4like/hrp4like.urdf\"\ninclude \"nope.fall\"\n");
  DiagnosticList diags;
  EXPECT_FALSE(Read(scene, diags));
  EXPECT_EQ(diags.Format(), scene +
                                ":2:9: error: cannot find include file 'nope.fall'\n"
                                "  include \"nope.fall\"\n          ^~~~~~~~~~~\n"
                                "  hint: looked in: " +
                                dir.path() + ", " + dsl_test::kRobots + ", " +
                                dsl_test::kSharedRobots + "\n");
}

TEST(Include, Cycle) {
  TempDir dir;
  const std::string a =
      dir.Write("a.fall", "robot \"hrp4like/hrp4like.urdf\"\ninclude \"b.fall\"\n");
  dir.Write("b.fall", "simulate 1 s\ninclude \"a.fall\"\n");
  DiagnosticList diags;
  EXPECT_FALSE(Read(a, diags));
  EXPECT_EQ(diags.Format(), dir.path() + "/b.fall:2:9: error: include cycle: " + a + " -> " +
                                dir.path() + "/b.fall -> " + a +
                                "\n  include \"a.fall\"\n"
                                "          ^~~~~~~~\n");
}

TEST(Include, SelfInclude) {
  TempDir dir;
  const std::string a = dir.Write("a.fall", "include \"a.fall\"\n");
  DiagnosticList diags;
  EXPECT_FALSE(Read(a, diags));
  EXPECT_EQ(diags.Format(), a + ":1:9: error: include cycle: " + a + " -> " + a +
                                "\n  include \"a.fall\"\n          ^~~~~~~~\n");
}

TEST(Include, NestingIsBounded) {
  TempDir dir;
  for (int i = 0; i < 20; ++i)
    dir.Write("f" + std::to_string(i) + ".fall",
              "include \"f" + std::to_string(i + 1) + ".fall\"\n");
  dir.Write("f20.fall", "simulate 1 s\n");
  DiagnosticList diags;
  EXPECT_FALSE(Read(dir.path() + "/f0.fall", diags));
  ASSERT_EQ(diags.error_count(), 1) << diags.Format();
  EXPECT_EQ(diags.items()[0].message, "includes nested more than 16 deep");
  EXPECT_EQ(diags.items()[0].where.file, dir.path() + "/f16.fall");
}

TEST(Include, NotARegularFile) {
  TempDir dir;
  const std::string a = dir.Write("a.fall", "include \"/dev/null\"\n");
  DiagnosticList diags;
  EXPECT_FALSE(Read(a, diags));
  EXPECT_EQ(diags.items().at(0).message, "cannot find include file '/dev/null'");
}

TEST(Include, TheSameFileTwiceIsNoCycle) {
  TempDir dir;
  dir.Write("c.fall", "ground friction 0.7\n");
  const std::string a = dir.Write(
      "a.fall", "robot \"hrp4like/hrp4like.urdf\"\ninclude \"c.fall\"\ninclude \"c.fall\"\n");
  DiagnosticList diags;
  EXPECT_TRUE(Read(a, diags)) << diags.Format();
}

TEST(Include, MissingScenarioFile) {
  DiagnosticList diags;
  EXPECT_FALSE(Read("/nonexistent/x.fall", diags));
  EXPECT_EQ(diags.Format(), "/nonexistent/x.fall: error: cannot read scenario: no such file\n");
}

}  // namespace
}  // namespace ukemi
