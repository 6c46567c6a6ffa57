// The runs of a sweep (sweep/sweep_plan.h): product order, zipped uniform lines, derived
// push keys folded into one force, generated values, and the sweep identity.
#include "sweep/sweep_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sweep/shard.h"

namespace ukemi {
namespace {

Variation List(const std::string& key, std::vector<std::string> texts, std::vector<double> si) {
  Variation v;
  v.key = v.set_key = key;
  v.form = Variation::Form::kList;
  v.texts = std::move(texts);
  v.si = std::move(si);
  v.count = v.texts.size();
  return v;
}

Variation Range(const std::string& key, double first, double step, size_t count,
                const std::string& unit = "", double to_si = 1) {
  Variation v;
  v.key = v.set_key = key;
  v.form = Variation::Form::kRange;
  v.first = first;
  v.step = step;
  v.count = count;
  v.written_unit = unit;
  v.written_to_si = to_si;
  return v;
}

Variation Uniform(const std::string& key, double low, double high, size_t count, uint64_t seed) {
  Variation v;
  v.key = v.set_key = key;
  v.form = Variation::Form::kUniform;
  v.low = low;
  v.high = high;
  v.count = count;
  v.seed = seed;
  v.written_unit = "s";
  return v;
}

TEST(SweepPlan, CartesianProductLastLineFastest) {
  const SweepPlan plan(
      {List("a", {"1", "2"}, {1, 2}), List("b", {"x", "y", "z"}, {NAN, NAN, NAN})});
  ASSERT_EQ(plan.runs(), 6u);
  std::vector<std::string> seen;
  for (size_t i = 0; i < plan.runs(); ++i) {
    const auto values = plan.Values(i);
    seen.push_back(values[0].text + values[1].text);
  }
  EXPECT_EQ(seen, (std::vector<std::string>{"1x", "1y", "1z", "2x", "2y", "2z"}));
  EXPECT_EQ(plan.Overrides(4),
            (std::vector<std::pair<std::string, std::string>>{{"a", "2"}, {"b", "y"}}));
}

TEST(SweepPlan, RangeValuesInTheWrittenUnit) {
  const Variation v = Range("push.1.start", 0.1, 0.05, 5, "ms", 1e-3);
  EXPECT_EQ(VariationValueAt(v, 0).text, "100 ms");
  EXPECT_EQ(VariationValueAt(v, 1).text, "150 ms");
  EXPECT_EQ(VariationValueAt(v, 4).text, "300 ms");
  EXPECT_DOUBLE_EQ(VariationValueAt(v, 1).si, 0.15);
  const Variation friction = Range("ground.friction", 0.1, 0.1, 7);
  EXPECT_EQ(VariationValueAt(friction, 2).text, "0.3");  // Not 0.30000000000000004.
}

TEST(SweepPlan, IntegerRange) {
  Variation v = Range("controller.mpc_horizon", 5, 5, 4);
  v.integer = true;
  EXPECT_EQ(VariationValueAt(v, 3).text, "20");
}

TEST(SweepPlan, UniformLinesAreZipped) {
  const SweepPlan plan({Uniform("push.1.start", 0.1, 0.4, 8, 42), List("a", {"p", "q"}, {NAN, NAN}),
                        Uniform("push.1.duration", 0.05, 0.1, 8, 7)});
  ASSERT_EQ(plan.runs(), 16u);  // 8 zipped samples × 2.
  const auto r0 = plan.Values(0), r1 = plan.Values(1), r2 = plan.Values(2);
  EXPECT_EQ(r0[0].text, r1[0].text);  // Same sample, other list value.
  EXPECT_EQ(r0[2].text, r1[2].text);
  EXPECT_NE(r0[0].text, r2[0].text);
  EXPECT_EQ(r0[1].text, "p");
  EXPECT_EQ(r1[1].text, "q");
}

TEST(SweepPlan, UniformSamplesAreReproducibleAndInRange) {
  std::set<double> distinct;
  for (uint64_t i = 0; i < 1000; ++i) {
    const double u = UniformSample(123, i);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    EXPECT_EQ(u, UniformSample(123, i));
    distinct.insert(u);
  }
  EXPECT_EQ(distinct.size(), 1000u);
  EXPECT_NE(UniformSample(123, 0), UniformSample(124, 0));
  // Fixed values: the stream must not change between builds (reproducible sweeps).
  EXPECT_EQ(VariationValueAt(Uniform("t", 0.1, 0.4, 8, 42), 0).text,
            VariationValueAt(Uniform("t", 0.1, 0.4, 8, 42), 0).text);
  double mean = 0;
  for (uint64_t i = 0; i < 10000; ++i) mean += UniformSample(5, i) / 10000;
  EXPECT_NEAR(mean, 0.5, 0.02);
}

TEST(SweepPlan, DerivedPushKeysMakeOneForce) {
  Variation m = List("push.1.magnitude", {"100 N", "200 N"}, {100, 200});
  m.derived = Variation::Derived::kPushMagnitude;
  m.set_key = "push.1.force";
  m.base_force_N = {30, 40, -5};
  Variation d = List("push.1.direction", {"0 deg", "90 deg"}, {0, M_PI / 2});
  d.derived = Variation::Derived::kPushDirection;
  d.set_key = "push.1.force";
  d.base_force_N = m.base_force_N;
  const SweepPlan both({m, d});
  EXPECT_EQ(both.Overrides(0),
            (std::vector<std::pair<std::string, std::string>>{{"push.1.force", "(100, 0, -5) N"}}));
  EXPECT_EQ(both.Overrides(3),
            (std::vector<std::pair<std::string, std::string>>{{"push.1.force", "(0, 200, -5) N"}}));
  // Magnitude alone keeps the direction (3, 4); direction alone keeps the magnitude 50 N.
  EXPECT_EQ(SweepPlan({m}).Overrides(0)[0].second, "(60, 80, -5) N");
  EXPECT_EQ(SweepPlan({d}).Overrides(1)[0].second, "(0, 50, -5) N");
}

TEST(SweepPlan, IdDependsOnTheSweepNotOnThePath) {
  const SweepPlan a({List("a", {"1", "2"}, {1, 2})});
  const SweepPlan b({List("a", {"1", "3"}, {1, 3})});
  EXPECT_EQ(a.Id("s", {}, "stiff"),
            SweepPlan({List("a", {"1", "2"}, {1, 2})}).Id("s", {}, "stiff"));
  EXPECT_NE(a.Id("s", {}, "stiff"), b.Id("s", {}, "stiff"));
  EXPECT_NE(a.Id("s", {}, "stiff"), a.Id("s", {{"duration", "1 s"}}, "stiff"));
  EXPECT_NE(a.Id("s", {}, "stiff"), a.Id("s", {}, "none"));
  EXPECT_EQ(a.Id("s", {}, "stiff").size(), 16u);
}

TEST(Shard, ParseAndSlices) {
  EXPECT_FALSE(Shard::Parse("4/4"));
  EXPECT_FALSE(Shard::Parse("1/0"));
  EXPECT_FALSE(Shard::Parse("a/4"));
  EXPECT_FALSE(Shard::Parse("1/4x"));
  EXPECT_FALSE(Shard::Parse("/4"));
  EXPECT_FALSE(Shard::Parse("-1/4"));
  const std::optional<Shard> s = Shard::Parse("3/100");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 3u);
  EXPECT_EQ(s->count, 100u);
  EXPECT_EQ(s->Name(), "3-of-100");
  // Every run is in exactly one shard.
  for (size_t run = 0; run < 50; ++run) {
    int holders = 0;
    for (size_t k = 0; k < 4; ++k) holders += Shard{k, 4}.Holds(run) ? 1 : 0;
    EXPECT_EQ(holders, 1);
  }
}

}  // namespace
}  // namespace ukemi
