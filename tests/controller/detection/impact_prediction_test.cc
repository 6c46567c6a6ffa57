#include "controller/detection/impact_prediction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ukemi::detection {
namespace {

using V3 = Eigen::Vector3d;
constexpr double kG = 9.81;
const V3 kGravity(0, 0, -kG);

PlanarSurface Ground() {
  PlanarSurface s;
  s.name = "ground";
  return s;
}

// Top face of a box [x0, x1] × [y0, y1] at height z.
PlanarSurface BoxTop(double x0, double x1, double y0, double y1, double z) {
  PlanarSurface s;
  s.name = "box/top";
  s.origin = V3(x0, y0, z);
  s.polygon = {{0, 0}, {x1 - x0, 0}, {x1 - x0, y1 - y0}, {0, y1 - y0}};
  return s;
}

LimbState Limb(const std::string& name, const V3& p, const V3& v = V3::Zero()) {
  LimbState l;
  l.name = name;
  l.p_W = p;
  l.v_W = v;
  return l;
}

TEST(ImpactPrediction, BallisticDropReachesGroundAtSqrt2hOverG) {
  for (double h : {0.05, 0.5, 1.0, 3.0}) {
    ImpactPredictor pred({Ground()}, {.horizon = 10.0});
    const ImpactPrediction& p = pred.Update(0.0, kGravity, {Limb("hand", V3(0.3, -0.2, h))});
    ASSERT_EQ(p.limbs.size(), 1u);
    EXPECT_EQ(p.limbs[0].source, AccelerationSource::kGravity);  // no history yet
    EXPECT_NEAR(p.limbs[0].time_to_impact, std::sqrt(2 * h / kG), 1e-9) << h;
    EXPECT_EQ(p.limbs[0].surface, 0);
    EXPECT_TRUE(p.limbs[0].point_W.isApprox(V3(0.3, -0.2, 0), 1e-9));
    EXPECT_EQ(p.earliest, 0);
    EXPECT_NEAR(p.time_to_impact(), std::sqrt(2 * h / kG), 1e-9);
  }
}

TEST(ImpactPrediction, ContactRadiusAndTouchingNow) {
  ImpactPredictor pred({Ground()}, {.contact_radius = 0.05});
  // Centre at 0.25 m: contact when it is at 0.05 m, after falling 0.2 m.
  EXPECT_NEAR(pred.Update(0, kGravity, {Limb("knee", V3(0, 0, 0.25))}).limbs[0].time_to_impact,
              std::sqrt(2 * 0.2 / kG), 1e-9);
  // A per-limb radius overrides the parameter.
  LimbState l = Limb("foot", V3(0, 0, 0.25));
  l.radius = 0.25;
  EXPECT_EQ(pred.Update(0.1, kGravity, {l}).limbs[0].time_to_impact, 0.0);
  EXPECT_TRUE(pred.last().limbs[0].touching);
  EXPECT_EQ(pred.last().earliest, -1);
  // Slightly penetrating: touching now.
  EXPECT_EQ(pred.Update(0.2, kGravity, {Limb("toe", V3(0, 0, 0.04))}).limbs[0].time_to_impact, 0.0);
}

TEST(ImpactPrediction, TouchingLimbsAreNotUpcomingImpacts) {
  ImpactPredictor pred({Ground()}, {.contact_radius = 0.02});
  LimbState support = Limb("left_foot", V3(0, 0.1, 0.5));  // caller: in contact
  support.in_contact = true;
  const ImpactPrediction& p =
      pred.Update(0.0, kGravity,
                  {support, Limb("right_foot", V3(0, -0.1, 0.015)), Limb("hand", V3(0.3, 0, 0.6))});
  ASSERT_EQ(p.limbs.size(), 3u);
  EXPECT_TRUE(p.limbs[0].touching);
  EXPECT_EQ(p.limbs[0].time_to_impact, 0.0);
  EXPECT_EQ(p.limbs[0].surface, -1);
  EXPECT_TRUE(p.limbs[0].point_W.isApprox(V3(0, 0.1, 0.5)));
  EXPECT_TRUE(p.limbs[1].touching);  // within the radius of the ground
  EXPECT_EQ(p.limbs[1].surface, 0);
  EXPECT_FALSE(p.limbs[2].touching);
  EXPECT_EQ(p.earliest, 2);  // the hand, not the feet
  EXPECT_NEAR(p.time_to_impact(), std::sqrt(2 * 0.58 / kG), 1e-9);
  EXPECT_FALSE(p.ImpactWithin(0.015));
}

TEST(ImpactPrediction, MovingAwayNeverImpacts) {
  ImpactPredictor pred({Ground()});
  // No acceleration, moving up.
  LimbState l = Limb("hand", V3(0, 0, 0.5), V3(0.3, 0, 1.0));
  l.a_W = V3::Zero();
  ImpactPrediction p = pred.Update(0, kGravity, {l});
  EXPECT_EQ(p.limbs[0].source, AccelerationSource::kGiven);
  EXPECT_TRUE(std::isinf(p.limbs[0].time_to_impact));
  EXPECT_EQ(p.limbs[0].surface, -1);
  EXPECT_TRUE(p.limbs[0].point_W.hasNaN());
  EXPECT_EQ(p.earliest, -1);
  EXPECT_FALSE(p.ImpactWithin(1.0));
  // Ballistic but thrown up fast: comes back after 4 s, beyond the 1.5 s horizon.
  p = pred.Update(0.0, kGravity, {Limb("ball", V3(0, 0, 0.5), V3(0, 0, 20.0))});
  EXPECT_TRUE(std::isinf(p.time_to_impact()));
  // Moving horizontally with no acceleration: never.
  LimbState h = Limb("slide", V3(0, 0, 0.5), V3(1, 0, 0));
  h.a_W = V3::Zero();
  EXPECT_TRUE(std::isinf(pred.Update(0.0, kGravity, {h}).time_to_impact()));
}

TEST(ImpactPrediction, BoxTopOrGroundBesideIt) {
  const std::vector<PlanarSurface> surfaces{Ground(), BoxTop(0.5, 1.0, -0.5, 0.5, 0.4)};
  ImpactPredictor pred(surfaces);
  // Above the top: lands on it after falling 0.6 m.
  ImpactPrediction p = pred.Update(0, kGravity, {Limb("hand", V3(0.7, 0.1, 1.0))});
  EXPECT_EQ(p.limbs[0].surface, 1);
  EXPECT_NEAR(p.limbs[0].time_to_impact, std::sqrt(2 * 0.6 / kG), 1e-9);
  EXPECT_TRUE(p.limbs[0].point_W.isApprox(V3(0.7, 0.1, 0.4), 1e-9));
  // Beside it: misses the top, hits the ground after 1 m.
  p = pred.Update(0.0, kGravity, {Limb("knee", V3(0.3, 0.1, 1.0))});
  EXPECT_EQ(p.limbs[0].surface, 0);
  EXPECT_NEAR(p.limbs[0].time_to_impact, std::sqrt(2 * 1.0 / kG), 1e-9);
  // Moving towards the box top from beside: crosses z = 0.4 over the polygon.
  LimbState l = Limb("elbow", V3(0.3, 0, 0.6), V3(1.0, 0, -0.5));
  l.a_W = V3::Zero();
  p = pred.Update(0.0, kGravity, {l});
  EXPECT_EQ(p.limbs[0].surface, 1);
  EXPECT_NEAR(p.limbs[0].time_to_impact, 0.4, 1e-12);
  EXPECT_TRUE(p.limbs[0].point_W.isApprox(V3(0.7, 0, 0.4), 1e-12));
  // Under the top's plane inside its polygon (under a table): ignores it, reaches the ground.
  p = pred.Update(0.0, kGravity, {Limb("hand", V3(0.7, 0, 0.2))});
  EXPECT_EQ(p.limbs[0].surface, 0);
  EXPECT_NEAR(p.limbs[0].time_to_impact, std::sqrt(2 * 0.2 / kG), 1e-9);
}

TEST(ImpactPrediction, EarliestOverLimbs) {
  ImpactPredictor pred({Ground()});
  const ImpactPrediction& p =
      pred.Update(0.0, kGravity,
                  {Limb("left_hand", V3(0, 0.2, 0.9)), Limb("right_knee", V3(0, -0.1, 0.3)),
                   Limb("head", V3(0, 0, 1.5))});
  ASSERT_EQ(p.limbs.size(), 3u);
  EXPECT_EQ(p.earliest, 1);
  EXPECT_EQ(p.limbs[1].name, "right_knee");
  EXPECT_NEAR(p.time_to_impact(), std::sqrt(2 * 0.3 / kG), 1e-9);
  EXPECT_TRUE(p.ImpactWithin(0.3));
  EXPECT_FALSE(p.ImpactWithin(0.2));
}

TEST(ImpactPrediction, WallSide) {
  // A wall at x = 1 facing −x, 2 m wide and 1 m high: a point flying at it.
  PlanarSurface wall;
  wall.name = "wall/side";
  wall.origin = V3(1, -1, 0);
  wall.normal = V3(-1, 0, 0);
  wall.u = V3(0, -1, 0);
  wall.v = V3(0, 0, 1);  // u × v = (−1, 0, 0)
  wall.polygon = {{-2, 0}, {0, 0}, {0, 1}, {-2, 1}};
  ImpactPredictor pred({Ground(), wall});
  LimbState l = Limb("hand", V3(0.5, 0, 1.0), V3(2.0, 0, 0));
  const ImpactPrediction& p = pred.Update(0.0, kGravity, {l});
  EXPECT_EQ(p.limbs[0].surface, 1);
  EXPECT_NEAR(p.limbs[0].time_to_impact, 0.25, 1e-12);
  EXPECT_NEAR(p.limbs[0].point_W.z(), 1.0 - 0.5 * kG * 0.0625, 1e-12);
}

TEST(ImpactPrediction, EstimatedAccelerationConvergesOnUniformAcceleration) {
  ImpactPredictorParams params;
  params.filter_time_constant = 0.01;
  ImpactPredictor pred({Ground()}, params);
  const double dt = 0.005;
  const V3 a1(0, 0, -3.0);      // first phase
  const V3 a2(1.0, 0.5, -6.0);  // then uniformly accelerated with a2
  V3 p(0, 0, 2.0), v(0, 0, 0);
  EXPECT_FALSE(pred.EstimatedAcceleration("hand").has_value());
  ImpactPrediction out;
  for (int k = 0; k < 10; ++k) {
    out = pred.Update(k * dt, kGravity, {Limb("hand", p, v)});
    p += v * dt + 0.5 * a1 * dt * dt;
    v += a1 * dt;
  }
  EXPECT_EQ(out.limbs[0].source, AccelerationSource::kEstimated);
  EXPECT_TRUE(pred.EstimatedAcceleration("hand")->isApprox(a1, 1e-9));
  double err_prev = 1e9;
  for (int k = 10; k < 60; ++k) {
    out = pred.Update(k * dt, kGravity, {Limb("hand", p, v)});
    const double err = (*pred.EstimatedAcceleration("hand") - a2).norm();
    if (k > 10) {
      EXPECT_LE(err, err_prev + 1e-12);  // monotone convergence
    }
    err_prev = err;
    p += v * dt + 0.5 * a2 * dt * dt;
    v += a2 * dt;
  }
  EXPECT_LT(err_prev, 1e-6);
  // The prediction uses it: time to reach z = 0 with a2.
  const double c = p.z(), b = v.z(), a = 0.5 * a2.z();
  out = pred.Update(60 * dt, kGravity, {Limb("hand", p, v)});
  const double expected = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
  EXPECT_NEAR(out.limbs[0].time_to_impact, expected, 1e-6);
}

TEST(ImpactPrediction, NoisyVelocitiesAreLowPassed) {
  ImpactPredictor pred({Ground()});
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1e-3);  // 1 mm/s velocity noise
  const double dt = 0.005;
  const V3 a(0, 0, -kG);
  V3 v(0.2, 0, 0);
  V3 prev = v;
  double sq_filtered = 0, sq_raw = 0;
  for (int k = 0; k < 400; ++k) {
    const V3 measured = v + V3(noise(rng), noise(rng), noise(rng));
    pred.Update(k * dt, kGravity, {Limb("knee", V3(0, 0, 1), measured)});
    if (k >= 50) {
      sq_filtered += (*pred.EstimatedAcceleration("knee") - a).squaredNorm();
      sq_raw += ((measured - prev) / dt - a).squaredNorm();
    }
    prev = measured;
    v += a * dt;
  }
  // The low-pass (τ = 10 ms at 5 ms ticks) divides the finite-difference noise by > 2.
  EXPECT_LT(std::sqrt(sq_filtered), 0.5 * std::sqrt(sq_raw));
}

TEST(ImpactPrediction, HistoryRestartsOnGapAndEstimationCanBeOff) {
  ImpactPredictor pred({Ground()});
  pred.Update(0.0, kGravity, {Limb("hand", V3(0, 0, 1), V3::Zero())});
  pred.Update(0.005, kGravity, {Limb("hand", V3(0, 0, 1), V3(0, 0, -0.05))});
  EXPECT_TRUE(pred.EstimatedAcceleration("hand")->isApprox(V3(0, 0, -10), 1e-9));
  // Same tick again: no change.
  pred.Update(0.005, kGravity, {Limb("hand", V3(0, 0, 1), V3(0, 0, -5))});
  EXPECT_TRUE(pred.EstimatedAcceleration("hand")->isApprox(V3(0, 0, -10), 1e-9));
  // A 1 s gap restarts: ballistic again.
  const ImpactPrediction& p = pred.Update(1.005, kGravity, {Limb("hand", V3(0, 0, 1))});
  EXPECT_EQ(p.limbs[0].source, AccelerationSource::kGravity);
  EXPECT_FALSE(pred.EstimatedAcceleration("hand").has_value());
  pred.Reset();
  EXPECT_FALSE(pred.EstimatedAcceleration("hand").has_value());

  ImpactPredictor off({Ground()}, {.estimate_acceleration = false});
  off.Update(0.0, kGravity, {Limb("hand", V3(0, 0, 1), V3::Zero())});
  const ImpactPrediction& q =
      off.Update(0.005, kGravity, {Limb("hand", V3(0, 0, 1), V3(0, 0, -1))});
  EXPECT_EQ(q.limbs[0].source, AccelerationSource::kGravity);
}

TEST(ImpactPrediction, InsidePolygon) {
  const PlanarSurface top = BoxTop(0, 1, 0, 1, 0.5);
  EXPECT_TRUE(ImpactPredictor::InsidePolygon(top, {0.5, 0.5}));
  EXPECT_TRUE(ImpactPredictor::InsidePolygon(top, {1.0, 0.5}));  // on the edge
  EXPECT_FALSE(ImpactPredictor::InsidePolygon(top, {1.01, 0.5}));
  EXPECT_TRUE(ImpactPredictor::InsidePolygon(Ground(), {100, -100}));
}

}  // namespace
}  // namespace ukemi::detection
