// The landing-point selection rule (thesis §3.2.1) on hand-built scenes: a robot 1.2 m to the
// shoulders, pivot at the origin, falling along +x, shoulders at y = ±0.2.
#include "controller/landing/search.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "tests/controller/landing/fixtures.h"

namespace ukemi::landing {
namespace {

using testing::BoxFaces;
using testing::Ground;
using testing::Top;

ArmWorkspace BoxWorkspace(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 8; ++i) {
    p.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  }
  WorkspaceResult r = BuildArmWorkspace(p, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(r.ok()) << r.message;
  return r.workspace;
}

// Front half: x ∈ [0, 0.3], centroid (0.15, 0, 0): admissible offsets |dx| ≤ 0.15, |dy| ≤ 0.3.
const ArmWorkspace kCube = BoxWorkspace({-0.3, -0.3, -0.3}, {0.3, 0.3, 0.3});
const ArmWorkspace kHuge = BoxWorkspace({-2, -2, -2}, {2, 2, 2});
const double kTableMpipX = std::sqrt(1.2 * 1.2 - 0.7 * 0.7);  // Shoulder circle at z = 0.7.

LandingInput Input(const std::vector<PlanarSurface>& surfaces, const ArmWorkspace* ws) {
  LandingInput in;
  in.surfaces = surfaces;
  in.pivot = {0, 0, 0};
  in.left_shoulder = {0, 0.2, 1.2};
  in.right_shoulder = {0, -0.2, 1.2};
  in.fall_direction = {1, 0, 0};
  in.workspace = ws;
  return in;
}

TEST(SearchLanding, HighestAdmissibleWins) {
  const std::vector<PlanarSurface> s = {Ground(), Top({1.2, 0, 0.7}, 0.5, 0.5)};
  const LandingResult r = SearchLanding(Input(s, &kCube));
  ASSERT_TRUE(r.stick.valid);
  EXPECT_NEAR(r.stick.length, 1.2, 1e-12);
  for (const HandLanding* h : {&r.left, &r.right}) {
    ASSERT_TRUE(h->found);
    EXPECT_EQ(h->surface, 1);
    EXPECT_TRUE(h->admissible);
    EXPECT_EQ(h->num_candidates, 2);
    EXPECT_NEAR(h->mpip.x(), kTableMpipX, 1e-12);
    EXPECT_TRUE(h->bip.isApprox(h->mpip));
  }
  EXPECT_NEAR(r.left.mpip.y(), 0.2, 1e-12);
  EXPECT_NEAR(r.right.mpip.y(), -0.2, 1e-12);
}

TEST(SearchLanding, UnreachableHighBipLosesToAReachableLowOne) {
  // The table starts 0.175 m beyond the MPIP's x once shrunk: out of the cube's front half.
  const double x0 = kTableMpipX + 0.125;  // Edge; shrunk edge at +0.175.
  const std::vector<PlanarSurface> s = {Ground(), Top({x0 + 0.5, 0, 0.7}, 0.5, 0.5)};
  const LandingResult r = SearchLanding(Input(s, &kCube));
  ASSERT_TRUE(r.left.found);
  EXPECT_EQ(r.left.surface, 0);
  EXPECT_TRUE(r.left.admissible);
  EXPECT_TRUE(r.left.bip.isApprox(Eigen::Vector3d(1.2, 0.2, 0)));
  // A workspace large enough reaches the table.
  const LandingResult big = SearchLanding(Input(s, &kHuge));
  EXPECT_EQ(big.left.surface, 1);
  EXPECT_TRUE(big.left.admissible);
  EXPECT_NEAR(big.left.bip.x() - big.left.mpip.x(), 0.175, 1e-12);
}

TEST(SearchLanding, NoneAdmissibleTakesTheNearestBip) {
  // No ground: two tables, both out of reach; the nearer one wins although lower.
  const std::vector<PlanarSurface> s = {Top({kTableMpipX + 0.8, 0, 0.7}, 0.5, 0.5),
                                        Top({std::sqrt(1.44 - 0.25) + 0.7, 0, 0.5}, 0.5, 0.5)};
  const LandingResult r = SearchLanding(Input(s, &kCube));
  ASSERT_TRUE(r.left.found);
  EXPECT_FALSE(r.left.admissible);
  EXPECT_EQ(r.left.surface, 1);
  EXPECT_NEAR((r.left.bip - r.left.mpip).norm(), 0.25, 1e-12);
}

TEST(SearchLanding, NoWorkspaceMeansNearestRule) {
  const std::vector<PlanarSurface> s = {Top({kTableMpipX + 0.7, 0, 0.7}, 0.5, 0.5), Ground()};
  const LandingResult r = SearchLanding(Input(s, nullptr));
  EXPECT_EQ(r.left.surface, 1);
  EXPECT_FALSE(r.left.admissible);
}

TEST(SearchLanding, TorsoOrientationRotatesThePolyhedron) {
  // A workspace long along the torso's y only. The table's BIP is 0.3 m beyond the MPIP along
  // world x: out of reach with the torso facing +x, in reach once the torso is yawed 90°.
  const ArmWorkspace slab = BoxWorkspace({-0.1, -0.6, -0.1}, {0.1, 0.6, 0.1});
  const double x0 = kTableMpipX + 0.25;
  const std::vector<PlanarSurface> s = {Ground(), Top({x0 + 0.5, 0, 0.7}, 0.5, 0.5)};
  LandingInput in = Input(s, &slab);
  EXPECT_EQ(SearchLanding(in).left.surface, 0);
  in.R_W_torso =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const LandingResult r = SearchLanding(in);
  EXPECT_EQ(r.left.surface, 1);
  EXPECT_TRUE(r.left.admissible);
}

TEST(SearchLanding, BackFallUsesTheBackPolyhedron) {
  // Front half x ∈ [0, 0.5] (|dx| ≤ 0.25 admissible), back half x ∈ [−0.05, 0] (|dx| ≤ 0.025).
  const ArmWorkspace ws = BoxWorkspace({-0.05, -0.5, -0.5}, {0.5, 0.5, 0.5});
  const double x0 = kTableMpipX + 0.05;  // Shrunk edge 0.1 beyond the MPIP.
  const std::vector<PlanarSurface> s = {Ground(), Top({x0 + 0.5, 0, 0.7}, 0.5, 0.5)};
  LandingInput in = Input(s, &ws);
  EXPECT_EQ(SearchLanding(in).left.surface, 1);
  in.side = FallSide::kBack;
  EXPECT_EQ(SearchLanding(in).left.surface, 0);
}

TEST(SearchLanding, TiesGoToTheLowerSurfaceIndex) {
  const PlanarSurface t = Top({1.2, 0, 0.7}, 0.5, 0.5);
  const std::vector<PlanarSurface> s = {Ground(), t, t};
  EXPECT_EQ(SearchLanding(Input(s, &kCube)).left.surface, 1);
  // Nearest rule ties too.
  const PlanarSurface far = Top({kTableMpipX + 1.0, 0, 0.7}, 0.5, 0.5);
  const std::vector<PlanarSurface> f = {far, far};
  EXPECT_EQ(SearchLanding(Input(f, &kCube)).left.surface, 0);
}

TEST(SearchLanding, EachHandUsesItsOwnShoulder) {
  // A table under the left shoulder's circle only (y ∈ [0.1, 0.5]): the right shoulder's MPIP on
  // its plane is 0.35 m from the shrunk edge, out of the cube's reach.
  const std::vector<PlanarSurface> s = {Ground(), Top({1.2, 0.3, 0.7}, 0.5, 0.2)};
  const LandingResult r = SearchLanding(Input(s, &kCube));
  EXPECT_EQ(r.left.surface, 1);
  EXPECT_EQ(r.right.surface, 0);
  EXPECT_TRUE(r.right.bip.isApprox(Eigen::Vector3d(1.2, -0.2, 0)));
}

TEST(SearchLanding, SeparateRightWorkspace) {
  const std::vector<PlanarSurface> s = {Ground(), Top({1.2, 0.3, 0.7}, 0.5, 0.2)};
  LandingInput in = Input(s, &kCube);
  in.right_workspace = &kHuge;
  EXPECT_EQ(SearchLanding(in).right.surface, 1);
}

TEST(SearchLanding, BoxFacesTopBeatsItsFrontFace) {
  // Box x ∈ [0.8, 1.2], top at 0.8: the circle meets the front face's plane first (above the
  // box) and then the top; both admissible, the top is higher.
  std::vector<PlanarSurface> s = {Ground()};
  for (const auto& f : BoxFaces({1.0, 0, 0}, 0.2, 0.5, 0.4)) s.push_back(f);
  LandingInput in = Input(s, &kCube);
  in.keep_candidates = true;
  const LandingResult r = SearchLanding(in);
  ASSERT_EQ(r.left.num_candidates, 3);  // Ground, top, the −x face.
  ASSERT_EQ(r.left.candidates.size(), 3u);
  EXPECT_EQ(r.left.surface, 1);
  EXPECT_NEAR(r.left.bip.z(), 0.8, 1e-12);
  const LandingCandidate& face = r.left.candidates[2];
  EXPECT_EQ(face.surface, 3);  // BoxFaces order: top, +x, −x, +y, −y.
  EXPECT_LT(face.angle, r.left.candidates[1].angle);
  EXPECT_TRUE(face.bip.isApprox(Eigen::Vector3d(0.8, 0.2, 0.75)));
  EXPECT_TRUE(face.admissible);
}

TEST(SearchLanding, InvalidStickOrNoSurfaceFindsNothing) {
  const std::vector<PlanarSurface> s = {Ground()};
  LandingInput in = Input(s, &kCube);
  in.fall_direction = {0, 0, 1};
  const LandingResult r = SearchLanding(in);
  EXPECT_FALSE(r.stick.valid);
  EXPECT_FALSE(r.left.found);
  EXPECT_FALSE(r.right.found);
  const std::vector<PlanarSurface> none;
  EXPECT_FALSE(SearchLanding(Input(none, &kCube)).left.found);
}

TEST(SearchLanding, RecomputedFromTheCurrentPoints) {
  // Same scene, the robot already tilted 30° toward the fall: the stick follows.
  const std::vector<PlanarSurface> s = {Ground()};
  LandingInput in = Input(s, &kCube);
  const double a = std::numbers::pi / 6;
  in.left_shoulder = {1.2 * std::sin(a), 0.2, 1.2 * std::cos(a)};
  in.right_shoulder = {1.2 * std::sin(a), -0.2, 1.2 * std::cos(a)};
  const LandingResult r = SearchLanding(in);
  EXPECT_NEAR(r.stick.tilt, a, 1e-12);
  EXPECT_NEAR(r.left.angle, std::numbers::pi / 2 - a, 1e-12);
  EXPECT_TRUE(r.left.mpip.isApprox(Eigen::Vector3d(1.2, 0.2, 0), 1e-12));
}

TEST(SearchLanding, PrecomputedSafePolygonsGiveTheSameResult) {
  std::vector<PlanarSurface> s = {Ground(), Top({1.2, 0.3, 0.7}, 0.5, 0.2),
                                  Top({1.0, -0.2, 0.3}, 0.02, 0.02)};
  for (const auto& f : BoxFaces({1.6, 0.4, 0}, 0.3, 0.3, 0.5)) s.push_back(f);
  LandingInput in = Input(s, &kCube);
  const LandingResult a = SearchLanding(in);
  const auto safe = SafePolygons(s, in.edge_margin);
  ASSERT_EQ(safe.size(), s.size());
  EXPECT_TRUE(safe[0].empty());   // Unbounded.
  EXPECT_EQ(safe[2].size(), 1u);  // Too small: its centroid.
  in.safe_polygons = safe;
  const LandingResult b = SearchLanding(in);
  for (const auto& [x, y] : {std::pair{&a.left, &b.left}, std::pair{&a.right, &b.right}}) {
    EXPECT_EQ(x->surface, y->surface);
    EXPECT_EQ(x->num_candidates, y->num_candidates);
    EXPECT_TRUE(x->bip.isApprox(y->bip));
  }
}

TEST(SelectCandidate, RuleOnRawCandidates) {
  EXPECT_EQ(SelectCandidate({}), -1);
  std::vector<LandingCandidate> c(3);
  c[0].height = 1.0;
  c[0].distance = 0.3;
  c[1].height = 0.5;
  c[1].distance = 0.1;
  c[2].height = 0.7;
  c[2].distance = 0.2;
  EXPECT_EQ(SelectCandidate(c), 1);  // None admissible: nearest.
  c[1].admissible = c[2].admissible = true;
  EXPECT_EQ(SelectCandidate(c), 2);  // Highest admissible.
  c[1].height = 0.7;
  EXPECT_EQ(SelectCandidate(c), 1);  // Tie: lower index.
}

// A 0.4 × 0.6 safe polygon, u forward, v to the body's left (counter-clockwise).
std::vector<Eigen::Vector2d> SafeRectangle() {
  return {{-0.2, -0.3}, {0.2, -0.3}, {0.2, 0.3}, {-0.2, 0.3}};
}

TEST(SeparateHands, MovesCloseBipsApartEquallyAcrossTheBody) {
  Eigen::Vector2d left(0.1, 0.02), right(0.05, -0.02);
  ASSERT_TRUE(SeparateHands(SafeRectangle(), {0, 2}, 0.2, left, right));
  EXPECT_TRUE(left.isApprox(Eigen::Vector2d(0.1, 0.1)));  // Along the lateral axis only.
  EXPECT_TRUE(right.isApprox(Eigen::Vector2d(0.05, -0.1)));
}

TEST(SeparateHands, AHandAtTheEdgeOrLandedLeavesTheShiftToTheOther) {
  Eigen::Vector2d left(0, 0.29), right(0, 0.25);
  ASSERT_TRUE(SeparateHands(SafeRectangle(), {0, 1}, 0.2, left, right));
  EXPECT_TRUE(left.isApprox(Eigen::Vector2d(0, 0.3)));
  EXPECT_TRUE(right.isApprox(Eigen::Vector2d(0, 0.1)));
  left = {0, 0.0};
  right = {0, -0.05};
  ASSERT_TRUE(SeparateHands(SafeRectangle(), {0, 1}, 0.2, left, right, false, true));
  EXPECT_TRUE(left.isApprox(Eigen::Vector2d(0, 0.15)));
  EXPECT_TRUE(right.isApprox(Eigen::Vector2d(0, -0.05)));
}

TEST(SeparateHands, CrossedHandsAreUncrossed) {
  Eigen::Vector2d left(0, -0.05), right(0, 0.05);  // The left hand right of the right one.
  ASSERT_TRUE(SeparateHands(SafeRectangle(), {0, 1}, 0.2, left, right));
  EXPECT_NEAR((left - right).y(), 0.2, 1e-12);
  EXPECT_NEAR(left.y() + right.y(), 0.0, 1e-12);
}

TEST(SeparateHands, ANarrowSurfaceGivesWhatItHas) {
  Eigen::Vector2d left(0, 0.0), right(0, 0.0);
  const std::vector<Eigen::Vector2d> narrow = {
      {-0.2, -0.05}, {0.2, -0.05}, {0.2, 0.05}, {-0.2, 0.05}};
  ASSERT_TRUE(SeparateHands(narrow, {0, 1}, 0.2, left, right));
  EXPECT_TRUE(left.isApprox(Eigen::Vector2d(0, 0.05)));
  EXPECT_TRUE(right.isApprox(Eigen::Vector2d(0, -0.05)));
}

TEST(SeparateHands, FarEnoughUnboundedOrNoAxisChangesNothing) {
  Eigen::Vector2d left(0, 0.15), right(0, -0.1);
  EXPECT_FALSE(SeparateHands(SafeRectangle(), {0, 1}, 0.2, left, right));
  left = right = Eigen::Vector2d(0.1, 0);
  EXPECT_FALSE(SeparateHands({}, {0, 1}, 0.2, left, right));  // The ground: each its own MPIP.
  EXPECT_FALSE(SeparateHands(SafeRectangle(), {0, 0}, 0.2, left, right));
  EXPECT_FALSE(SeparateHands({{0.1, 0}}, {0, 1}, 0.2, left, right));  // A point: no room.
  EXPECT_TRUE(left.isApprox(Eigen::Vector2d(0.1, 0)));
  EXPECT_TRUE(right.isApprox(Eigen::Vector2d(0.1, 0)));
}

}  // namespace
}  // namespace ukemi::landing
