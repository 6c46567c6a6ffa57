// Units: SI conversions and how expected dimensions are named in messages.
#include "dsl/units.h"

#include <gtest/gtest.h>

#include <numbers>

#include "dsl/suggest.h"

namespace ukemi {
namespace {

double Si(std::string_view unit) { return FindUnit(unit)->to_si; }

TEST(Units, ToSi) {
  EXPECT_EQ(Si("mm"), 1e-3);
  EXPECT_EQ(Si("cm"), 1e-2);
  EXPECT_EQ(Si("m"), 1);
  EXPECT_EQ(Si("ms"), 1e-3);
  EXPECT_EQ(Si("s"), 1);
  EXPECT_EQ(Si("deg"), std::numbers::pi / 180);
  EXPECT_EQ(Si("rad"), 1);
  EXPECT_EQ(Si("N"), 1);
  EXPECT_EQ(Si("N*m"), 1);
  EXPECT_EQ(Si("N/m"), 1);
  EXPECT_EQ(Si("Pa"), 1);
  EXPECT_EQ(Si("kPa"), 1e3);
  EXPECT_EQ(Si("MPa"), 1e6);
  EXPECT_EQ(Si("kg"), 1);
  EXPECT_EQ(Si("g"), 9.80665);
  EXPECT_EQ(Si("m/s^2"), 1);
  EXPECT_EQ(Si("m/s"), 1);
  EXPECT_EQ(Si("rad/s"), 1);
  EXPECT_EQ(Si("deg/s"), std::numbers::pi / 180);
  EXPECT_EQ(Si("Hz"), 1);
  EXPECT_EQ(Si("fps"), 1);
  EXPECT_EQ(Si("s/m"), 1);
  EXPECT_EQ(Si("%"), 0.01);
  EXPECT_EQ(FindUnit("sec"), nullptr);
  EXPECT_EQ(FindUnit("G"), nullptr);
}

TEST(Units, Dimensions) {
  EXPECT_EQ(FindUnit("g")->dimension, Dimension::kAcceleration);
  EXPECT_EQ(FindUnit("N/m")->dimension, Dimension::kLinearStiffness);
  EXPECT_EQ(FindUnit("kPa")->dimension, Dimension::kPressure);
  EXPECT_EQ(FindUnit("%")->dimension, Dimension::kFraction);
}

TEST(Units, Describe) {
  EXPECT_EQ(DescribeDimensions(Dim(Dimension::kDuration)), "a duration (ms, s)");
  EXPECT_EQ(DescribeDimensions(Dim(Dimension::kAngle) | Dim(Dimension::kLength)),
            "a length or an angle (mm, cm, m, deg, rad)");
  EXPECT_EQ(DescribeDimensions(Dim(Dimension::kPressure) | Dim(Dimension::kLinearStiffness)),
            "a stiffness (Pa, kPa, MPa, N/m)");
  EXPECT_EQ(DescribeDimensions(Dim(Dimension::kAcceleration)), "an acceleration (g, m/s^2)");
  EXPECT_EQ(SiUnit(Dimension::kAcceleration), "m/s^2");
  EXPECT_EQ(DescribeDimensions(Dim(Dimension::kFraction)), "a percentage (%)");
  EXPECT_EQ(SiUnit(Dimension::kFraction), "");  // Stored as a fraction: 1 % is 0.01.
  EXPECT_EQ(DescribeDimensions(Dim(Dimension::kNone)), "a plain number");
}

TEST(Suggest, EditDistance) {
  EXPECT_EQ(EditDistance("fricton", "friction"), 1);
  EXPECT_EQ(EditDistance("tilt", "tlit"), 1);
  EXPECT_EQ(EditDistance("R_KNEE_P", "r_knee_p"), 0);
  EXPECT_EQ(EditDistance("", "abc"), 3);
}

TEST(Suggest, OnlyCloseCandidates) {
  EXPECT_EQ(Suggest("stif", {"none", "stiff"}), "stiff");
  EXPECT_EQ(Suggest("torsoo", {"waist", "torso", "head"}), "torso");
  EXPECT_EQ(Suggest("banana", {"none", "stiff"}), "");
  EXPECT_EQ(NameHint("stif", {"none", "stiff"}, "known"),
            "did you mean 'stiff'? known: none, stiff");
  EXPECT_EQ(SuggestOrList("x", {"a", "bb"}, "choices"), "choices: a, bb");
}

}  // namespace
}  // namespace ukemi
