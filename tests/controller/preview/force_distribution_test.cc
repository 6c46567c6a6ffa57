// The FDQP (§4.2, Eq. 4.16–4.25): a mirror-symmetric 4-contact case, the wall set-up of §4.4,
// infeasible gravity, no momentum, k = 0, invalid input, every backend and the Ipopt reference;
// then FDQP → per-contact LMPC → CoM trajectory (Eq. 4.31).
#include "controller/preview/force_distribution.h"

#include <gtest/gtest.h>

#include <random>
#include <tuple>

#include "controller/preview/lmpc.h"
#include "controller/qp/goldfarb_idnani.h"
#include "tests/common/force_sets.h"
#include "tests/controller/qp/ipopt_reference.h"

namespace ukemi::preview {
namespace {

using test::BoxPoints;

constexpr double kMass = 40;
const Eigen::Vector3d kGravity(0, 0, -9.81);
const Eigen::Matrix3d kMirror = Eigen::Vector3d(1, -1, 1).asDiagonal();  // y → −y.

// The 8 corners of the box.
Eigen::Matrix3Xd BoxCorners(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Eigen::Matrix3Xd v(3, 8);
  for (int i = 0; i < 8; ++i) {
    v.col(i) << (i & 1 ? hi : lo)[0], (i & 2 ? hi : lo)[1], (i & 4 ? hi : lo)[2];
  }
  return v;
}

FdqpInput SymmetricInput(int foot_vertices = 16, int hand_vertices = 12, uint64_t seed = 3) {
  std::mt19937 rng(seed);
  FdqpInput in;
  in.mass = kMass;
  in.gravity = kGravity;
  in.velocity = Eigen::Vector3d(1.0, 0, -0.5);
  const Eigen::Matrix3Xd rf =
      BoxPoints({-150, -120, 0}, {150, 180, 800}, foot_vertices, rng);  // Asymmetric in y.
  const Eigen::Matrix3Xd rh = BoxPoints({-400, -60, -100}, {50, 90, 100}, hand_vertices, rng);
  in.contacts = {{"lh", kMirror * rh}, {"rh", rh}, {"lf", kMirror * rf}, {"rf", rf}};
  return in;
}

// The split is consistent with Eq. 4.9: Σ g_c = g, Σ ṡ⁰_c = ṡ⁰, and f = polytope combination.
void ExpectConsistent(const FdqpInput& in, const FdqpResult& r, double tol, const char* what) {
  Eigen::Vector3d g = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  for (size_t c = 0; c < r.contacts.size(); ++c) {
    const ContactShare& s = r.contacts[c];
    g += s.gravity;
    v += s.velocity;
    EXPECT_LE((s.gravity_force + kMass * s.gravity).norm(), 1e-9) << what;
    EXPECT_GE(s.alpha_g.minCoeff(), -1e-9) << what;
    EXPECT_GE(s.alpha_a.minCoeff(), -1e-9) << what;
    EXPECT_LE(s.alpha_g.sum() + s.alpha_a.sum(), 1 + 1e-9) << what;  // Eq. 4.19.
    EXPECT_EQ(s.name, in.contacts[c].name);
  }
  EXPECT_LE((g - in.gravity).norm(), tol) << what;
  EXPECT_LE((v - in.velocity).norm(), tol) << what;
}

TEST(Fdqp, SymmetricFourContactsSplitSymmetrically) {
  const FdqpInput in = SymmetricInput();
  for (const std::string& backend : qp::QpBackends()) {
    auto solver = qp::MakeQpSolver(backend);
    const FdqpResult r = SolveFdqp(in, {}, *solver);
    ASSERT_TRUE(r.ok()) << backend << " " << qp::ToString(r.status);
    ASSERT_EQ(r.contacts.size(), 4u);
    EXPECT_TRUE(r.momentum_split);
    EXPECT_GT(r.k, 1) << backend;
    ExpectConsistent(in, r, 1e-8, backend.c_str());
    const ContactShare &lh = r.contacts[0], &rh = r.contacts[1], &lf = r.contacts[2],
                       &rf = r.contacts[3];
    EXPECT_LE((lf.gravity - kMirror * rf.gravity).norm(), 1e-6) << backend;
    EXPECT_LE((lh.gravity - kMirror * rh.gravity).norm(), 1e-6) << backend;
    EXPECT_LE((lf.velocity - kMirror * rf.velocity).norm(), 1e-6) << backend;
    EXPECT_LE((lh.velocity - kMirror * rh.velocity).norm(), 1e-6) << backend;
    EXPECT_LE((lf.alpha_g - rf.alpha_g).cwiseAbs().maxCoeff(), 1e-6) << backend;
    EXPECT_LE((lf.alpha_a - rf.alpha_a).cwiseAbs().maxCoeff(), 1e-6) << backend;
    EXPECT_LE((lh.alpha_a - rh.alpha_a).cwiseAbs().maxCoeff(), 1e-6) << backend;
  }
}

// §4.4, Fig. 4.5: feet strong in z, hands strong along the wall normal (−x, the wall pushes the
// robot back), weak in z; the robot moves towards the wall. The feet take the vertical gravity,
// the hands most of the momentum along x.
TEST(Fdqp, WallGivesVerticalGravityToTheFeet) {
  FdqpInput in;
  in.mass = kMass;
  in.gravity = kGravity;
  in.velocity = Eigen::Vector3d(1.0, 0, -0.3);
  const Eigen::Matrix3Xd foot = BoxCorners({-100, -100, 0}, {100, 100, 1000});
  const Eigen::Matrix3Xd hand = BoxCorners({-600, -50, -20}, {0, 50, 20});
  in.contacts = {{"lh", hand}, {"rh", hand}, {"lf", foot}, {"rf", foot}};
  for (const std::string& backend : qp::QpBackends()) {
    auto solver = qp::MakeQpSolver(backend);
    const FdqpResult r = SolveFdqp(in, {}, *solver);
    ASSERT_TRUE(r.ok()) << backend;
    ExpectConsistent(in, r, 1e-8, backend.c_str());
    const double feet_z = r.contacts[2].gravity.z() + r.contacts[3].gravity.z();
    const double hands_z = r.contacts[0].gravity.z() + r.contacts[1].gravity.z();
    EXPECT_GE(feet_z / kGravity.z(), 0.99) << backend << " hands " << hands_z;
    const double hands_x = r.contacts[0].momentum_force.x() + r.contacts[1].momentum_force.x();
    const double total_x = -r.k * kMass * in.velocity.x();
    EXPECT_GE(hands_x / total_x, 0.8) << backend;
    // k is limited by the x capacity: 2 × 600 (hands) + 2 × 100 (feet) ≥ k M ṡ⁰_x.
    EXPECT_LE(r.k * kMass * in.velocity.x(), 1400 + 1e-6) << backend;
    EXPECT_GE(r.k * kMass * in.velocity.x(), 1000) << backend;
  }
}

// The feet and hands together cannot hold 40 kg (at most 2 × 100 + 2 × 20 N upwards).
TEST(Fdqp, InfeasibleGravityReturnsAStatus) {
  FdqpInput in;
  in.mass = kMass;
  in.velocity = Eigen::Vector3d(1.0, 0, -0.3);
  const Eigen::Matrix3Xd foot = BoxCorners({-100, -100, 0}, {100, 100, 100});
  const Eigen::Matrix3Xd hand = BoxCorners({-600, -50, -20}, {0, 50, 20});
  in.contacts = {{"lh", hand}, {"rh", hand}, {"lf", foot}, {"rf", foot}};
  for (const std::string& backend : qp::QpBackends()) {
    auto solver = qp::MakeQpSolver(backend);
    const FdqpResult r = SolveFdqp(in, {}, *solver);
    EXPECT_EQ(r.status, qp::QpStatus::kInfeasible) << backend << " " << qp::ToString(r.status);
    ASSERT_EQ(r.contacts.size(), 4u);
    EXPECT_EQ(r.k, 0);
    for (const ContactShare& s : r.contacts) {
      EXPECT_TRUE(s.gravity.allFinite() && s.velocity.allFinite());
      EXPECT_TRUE(s.alpha_g.allFinite() && s.alpha_a.allFinite());
    }
  }
}

// The same contacts with Eq. 4.17 as a cost (gravity_relax_weight): the four polytopes push up
// with 2 × 100 + 2 × 20 = 240 N at most, short of M g = 392 N; the relaxed FDQP gives gravity all
// of it, in both forms.
TEST(Fdqp, RelaxedGravityCarriesWhatThePolytopesCan) {
  const Eigen::Vector3d foot_lo(-100, -100, 0), foot_hi(100, 100, 100);
  const Eigen::Vector3d hand_lo(-600, -50, -20), hand_hi(0, 50, 20);
  FdqpInput in;
  in.mass = kMass;
  in.velocity = Eigen::Vector3d(1.0, 0, -0.3);
  const Eigen::Matrix3Xd foot = BoxCorners(foot_lo, foot_hi), hand = BoxCorners(hand_lo, hand_hi);
  in.contacts = {{"lh", hand}, {"rh", hand}, {"lf", foot}, {"rf", foot}};
  FdqpHalfspaceInput hin;
  hin.mass = in.mass;
  hin.gravity = in.gravity;
  hin.velocity = in.velocity;
  for (const auto& [name, lo, hi] : {std::tuple{"lh", hand_lo, hand_hi},
                                     {"rh", hand_lo, hand_hi},
                                     {"lf", foot_lo, foot_hi},
                                     {"rf", foot_lo, foot_hi}}) {
    ContactHalfspaces c;
    c.name = name;
    c.G.resize(6, 3);
    c.G << Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity();
    c.h.resize(6);
    c.h << hi, -lo;
    hin.contacts.push_back(c);
  }
  FdqpSettings s;
  s.gravity_relax_weight = 1;
  for (const std::string& backend : qp::QpBackends()) {
    for (const bool halfspaces : {false, true}) {
      auto solver = qp::MakeQpSolver(backend);
      const FdqpResult r =
          halfspaces ? SolveFdqpHalfspaces(hin, s, *solver) : SolveFdqp(in, s, *solver);
      const std::string what = backend + (halfspaces ? " halfspaces" : " vertices");
      ASSERT_TRUE(r.ok()) << what << " " << qp::ToString(r.status);
      EXPECT_TRUE(r.gravity_relaxed) << what;
      double up = 0;
      for (const ContactShare& c : r.contacts) up += c.gravity_force.z();
      EXPECT_NEAR(up, 240, 1) << what;
      const FdqpResult thesis =
          halfspaces ? SolveFdqpHalfspaces(hin, {}, *solver) : SolveFdqp(in, {}, *solver);
      EXPECT_EQ(thesis.status, qp::QpStatus::kInfeasible) << what;
      EXPECT_FALSE(thesis.gravity_relaxed) << what;
    }
  }
}

TEST(Fdqp, NoMomentumToAbsorb) {
  FdqpInput in = SymmetricInput();
  in.velocity.setZero();
  FdqpLayout layout;
  const qp::QpProblem p = BuildFdqp(in, {}, &layout);
  EXPECT_FALSE(layout.with_momentum);
  EXPECT_EQ(p.num_variables(), layout.vertices);
  for (const std::string& backend : qp::QpBackends()) {
    auto solver = qp::MakeQpSolver(backend);
    const FdqpResult r = SolveFdqp(in, {}, *solver);
    ASSERT_TRUE(r.ok()) << backend;
    EXPECT_FALSE(r.momentum_split);
    EXPECT_EQ(r.k, 0);
    ExpectConsistent(in, r, 1e-8, backend.c_str());
    for (const ContactShare& s : r.contacts) {
      EXPECT_EQ(s.velocity, Eigen::Vector3d::Zero());
      EXPECT_EQ(s.alpha_a.norm(), 0);
    }
  }
}

// No vertex has a positive x: nothing can push back a robot moving along −x, so k = 0.
TEST(Fdqp, PolytopesCannotTakeMomentum) {
  FdqpInput in;
  in.mass = kMass;
  in.velocity = Eigen::Vector3d(-1.0, 0, 0);
  const Eigen::Matrix3Xd foot = BoxCorners({-100, -100, 0}, {0, 100, 800});
  in.contacts = {{"lf", foot}, {"rf", foot}};
  for (const std::string& backend : qp::QpBackends()) {
    auto solver = qp::MakeQpSolver(backend);
    const FdqpResult r = SolveFdqp(in, {}, *solver);
    ASSERT_TRUE(r.ok()) << backend;
    EXPECT_LT(r.k, 1e-3) << backend;
    EXPECT_FALSE(r.momentum_split) << backend << " k " << r.k;
    ExpectConsistent(in, r, 1e-8, backend.c_str());
    EXPECT_LE((r.contacts[0].velocity - in.velocity / 2).norm(), 1e-12);
  }
}

TEST(Fdqp, InvalidInput) {
  auto solver = qp::MakeQpSolver(qp::QpBackends().front());
  FdqpInput none;
  none.mass = kMass;
  EXPECT_EQ(SolveFdqp(none, {}, *solver).status, qp::QpStatus::kInvalidProblem);
  FdqpInput massless = SymmetricInput();
  massless.mass = 0;
  const FdqpResult r = SolveFdqp(massless, {}, *solver);
  EXPECT_EQ(r.status, qp::QpStatus::kInvalidProblem);
  EXPECT_EQ(r.contacts.size(), 4u);
  FdqpInput empty_contact = SymmetricInput();
  empty_contact.contacts[1].vertices.resize(3, 0);
  EXPECT_EQ(SolveFdqp(empty_contact, {}, *solver).status, qp::QpStatus::kInvalidProblem);
  FdqpInput nan = SymmetricInput();
  nan.contacts[2].vertices(0, 0) = std::nan("");
  EXPECT_EQ(SolveFdqp(nan, {}, *solver).status, qp::QpStatus::kInvalidProblem);
}

// A fall on the feet and one hand: the (rh, lh) pair is ignored.
TEST(Fdqp, MissingPairIsIgnored) {
  FdqpInput in = SymmetricInput();
  in.contacts.erase(in.contacts.begin());  // No "lh".
  auto solver = qp::MakeQpSolver(qp::QpBackends().front());
  const FdqpResult r = SolveFdqp(in, {}, *solver);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.contacts.size(), 3u);
  ExpectConsistent(in, r, 1e-8, "3 contacts");
}

TEST(Fdqp, BackendsAndIpoptAgree) {
  for (uint64_t seed : {3u, 11u, 29u}) {
    FdqpInput in = SymmetricInput(16, 12, seed);
    in.velocity = Eigen::Vector3d(0.8, 0.3, -0.6);  // Not symmetric.
    FdqpLayout layout;
    bool valid = false;
    const qp::QpProblem p = BuildFdqp(in, {}, &layout, &valid);
    ASSERT_TRUE(valid);
    const qp::testing::IpoptReference ref = qp::testing::SolveWithIpopt(p);
    ASSERT_TRUE(ref.solved) << ref.status;
    const FdqpResult expected = ReadFdqpSolution(in, {}, layout, ref.x);
    for (const std::string& backend : qp::QpBackends()) {
      auto solver = qp::MakeQpSolver(backend);
      const FdqpResult r = SolveFdqp(in, {}, *solver);
      ASSERT_TRUE(r.ok()) << backend;
      ExpectConsistent(in, r, 1e-8, backend.c_str());
      EXPECT_NEAR(r.k, expected.k, 1e-6 * std::max(1.0, expected.k)) << backend << " " << seed;
      for (size_t c = 0; c < r.contacts.size(); ++c) {
        EXPECT_LE((r.contacts[c].gravity - expected.contacts[c].gravity).norm(), 1e-6)
            << backend << " " << seed << " " << c;
        EXPECT_LE((r.contacts[c].velocity - expected.contacts[c].velocity).norm(), 1e-6)
            << backend << " " << seed << " " << c;
      }
    }
  }
}

TEST(Fdqp, DegenerateDistributionsSolveWithTheActiveSetBackend) {
  // Two vertices per contact: the optimum sits at a vertex of a low-dimensional feasible set
  // with many α ≥ 0 active and dependent. Before GoldfarbIdnaniSolver::Options::
  // degenerate_tolerance existed, round-off there made the active-set method call such problems
  // infeasible (Ipopt and alglib solved them; so did the wall_push scene's FDQPs). Since the
  // solver factors a block-diagonal H by blocks, fewer of them fail without it: the first of
  // these seeds that does is 261 (it was among the first 40 before).
  int solved_by_ipopt = 0, failed_without = 0;
  for (uint64_t seed = 0; seed < 300; ++seed) {
    const FdqpInput in = SymmetricInput(2, 2, seed);
    FdqpLayout layout;
    bool valid = false;
    const qp::QpProblem p = BuildFdqp(in, {}, &layout, &valid);
    ASSERT_TRUE(valid);
    const qp::testing::IpoptReference ref = qp::testing::SolveWithIpopt(p);
    if (!ref.solved) continue;
    ++solved_by_ipopt;
    qp::GoldfarbIdnaniSolver::Options strict;
    strict.degenerate_tolerance = 0;
    qp::GoldfarbIdnaniSolver without(strict);
    if (!without.Solve(p).ok()) ++failed_without;
    qp::GoldfarbIdnaniSolver solver;
    const FdqpResult r = SolveFdqp(in, {}, solver);
    ASSERT_TRUE(r.ok()) << "seed " << seed << ": " << qp::ToString(r.status);
    const FdqpResult expected = ReadFdqpSolution(in, {}, layout, ref.x);
    // The optimum is flat there (only the 1e-6 regularization makes it unique): compare the
    // objective and k, and the split's consistency, not the split itself.
    EXPECT_NEAR(r.objective, ref.objective, 1e-6 * std::max(1.0, std::abs(ref.objective))) << seed;
    EXPECT_NEAR(r.k, expected.k, 1e-5 * std::max(1.0, expected.k)) << seed;
    ExpectConsistent(in, r, 1e-7, "degenerate");
  }
  EXPECT_GT(solved_by_ipopt, 10);
  EXPECT_GT(failed_without, 0) << "no degenerate case left: the test no longer tests the fix";
}

// FDQP → one LMPC per contact from (s⁰, ṡ⁰_c) with g_c (Eq. 4.26–4.29), box polytopes as control
// bounds → Eq. 4.31. As Σ g_c = g and Σ ṡ⁰_c = ṡ⁰, the combined CoM is the sum of the virtual
// ones: ṡ_k = Σ_c ṡ_{c,k}, s_k − s⁰ = Σ_c (s_{c,k} − s⁰).
TEST(Preview, FdqpThenLmpcThenCenterOfMassTrajectory) {
  FdqpInput in;
  in.mass = kMass;
  in.velocity = Eigen::Vector3d(1.0, 0, -0.3);
  const Eigen::Vector3d foot_lo(-100, -100, 0), foot_hi(100, 100, 1000);
  const Eigen::Vector3d hand_lo(-600, -50, -20), hand_hi(0, 50, 20);
  in.contacts = {{"lh", BoxCorners(hand_lo, hand_hi)},
                 {"rh", BoxCorners(hand_lo, hand_hi)},
                 {"lf", BoxCorners(foot_lo, foot_hi)},
                 {"rf", BoxCorners(foot_lo, foot_hi)}};
  auto solver = qp::MakeQpSolver(qp::QpBackends().front());
  const FdqpResult split = SolveFdqp(in, {}, *solver);
  ASSERT_TRUE(split.ok());
  const Eigen::Vector3d s0(0, 0, 0.75);
  const double T = 0.015;
  const int N = 15;
  std::vector<Eigen::MatrixXd> forces;
  std::vector<LmpcResult> results;
  for (size_t c = 0; c < in.contacts.size(); ++c) {
    Eigen::Matrix<double, 6, 1> x0;
    x0 << s0, split.contacts[c].velocity;
    Lmpc lmpc = MakeCenterOfMassLmpc(kMass, split.contacts[c].gravity, T, x0, N);
    lmpc.SetControlBounds(c < 2 ? hand_lo : foot_lo, c < 2 ? hand_hi : foot_hi);
    results.push_back(lmpc.Solve(*solver));
    ASSERT_TRUE(results.back().ok()) << c;
    forces.push_back(results.back().U);
  }
  const auto traj = CenterOfMassTrajectory::Combine(kMass, in.gravity, T, s0, in.velocity, forces);
  ASSERT_EQ(traj.steps(), N);
  for (int k = 0; k < N; ++k) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero(), ds = Eigen::Vector3d::Zero();
    for (const LmpcResult& r : results) {
      v += r.X.row(k).tail(3).transpose();
      ds += r.X.row(k).head(3).transpose() - s0;
    }
    EXPECT_LE((traj.velocities().col(k + 1) - v).norm(), 1e-8) << k;
    EXPECT_LE((traj.positions().col(k + 1) - s0 - ds).norm(), 1e-8) << k;
  }
  // The momentum is absorbed over N T = 0.225 s (1.04 m/s → a few mm/s).
  EXPECT_LT(traj.Sample(traj.duration()).sd.norm(), 0.05);
}

}  // namespace
}  // namespace ukemi::preview
