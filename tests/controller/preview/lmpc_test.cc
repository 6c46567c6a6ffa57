// The condensed LMPC (Appendix B, §4.3): Φ, Ψ, ζ against step-by-step simulation, the ZOH model
// of Eq. 4.27 against the continuous ODE, double integrators driven to rest against closed forms,
// bounds and polytope constraints, every backend, infeasible and invalid problems, and the CoM
// trajectory of Eq. 4.31.
#include "controller/preview/lmpc.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "tests/common/force_sets.h"
#include "tests/controller/qp/ipopt_reference.h"

namespace ukemi::preview {
namespace {

constexpr double kMass = 40;
constexpr double kT = 0.015;
constexpr int kN = 15;

Eigen::MatrixXd Random(int rows, int cols, std::mt19937& rng, double scale = 1) {
  std::normal_distribution<double> d(0, scale);
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) m(i, j) = d(rng);
  }
  return m;
}

// Step-by-step x_{k+1} = A x_k + B u_k + e; U is N × m (row k = u_k).
Eigen::MatrixXd Simulate(const PreviewSystem& s, const Eigen::MatrixXd& U) {
  Eigen::MatrixXd X(s.N, s.state_dim());
  Eigen::VectorXd x = s.x0;
  for (int k = 0; k < s.N; ++k) {
    x = s.A * x + s.B * U.row(k).transpose() + s.e;
    X.row(k) = x.transpose();
  }
  return X;
}

Eigen::VectorXd Flat(const Eigen::MatrixXd& rows) {
  const Eigen::MatrixXd t = rows.transpose();
  return Eigen::Map<const Eigen::VectorXd>(t.data(), t.size());
}

PreviewSystem DoubleIntegrator1d(double v0) {
  PreviewSystem s;
  s.A = Eigen::Matrix2d{{1, kT}, {0, 1}};
  s.B = Eigen::Vector2d(kT * kT / 2, kT) / kMass;
  s.e = Eigen::Vector2d::Zero();
  s.x0 = Eigen::Vector2d(0, v0);
  s.N = kN;
  return s;
}

// The minimum-energy control to rest at the initial position (Ψ_N U = −(Φ_N x0 + ζ_N − x_t),
// min ‖U‖) of the 1-D double integrator: the row space of Ψ_N is spanned by the affine sequences
// (T²/2 (2(N−k)−1), T)/M, so u_k = a + b k with
//   Σ u_k = −M v0 / T   (rest),   Σ (2N−1−2k) u_k = −2 M v0 N / T   (back at s0).
Eigen::VectorXd MinimumEnergyToRest(double v0) {
  double S1 = 0, S2 = 0;
  for (int k = 0; k < kN; ++k) {
    S1 += k;
    S2 += double(k) * k;
  }
  Eigen::Matrix2d L{{double(kN), S1}, {kN * (2.0 * kN - 1) - 2 * S1, (2.0 * kN - 1) * S1 - 2 * S2}};
  const Eigen::Vector2d r(-kMass * v0 / kT, -2 * kMass * v0 * kN / kT);
  const Eigen::Vector2d ab = L.partialPivLu().solve(r);
  Eigen::VectorXd u(kN);
  for (int k = 0; k < kN; ++k) u[k] = ab[0] + ab[1] * k;
  return u;
}

// The LMPC's optimum tends to the minimum-energy control as ω_x / ω_U → ∞; at ω_x = (1e6, 1e8),
// ω_U = 1e-6 it is ~1e-4 (relative) away, and larger ratios make H too ill-conditioned for a
// tighter check.
constexpr double kMinimumEnergyTol = 2e-4;

// Relative tolerance on U of a backend: the interior-point backend (alglib, IPM tolerance 1e-10
// as made by MakeQpSolver) stops ~1e-5 (relative) from the optimum on these problems, ~1e-4 on
// the ill-conditioned high-weight ones; the active-set backend agrees with Ipopt to 1e-6 N.
double Tolerance(const std::string& backend, bool ill_conditioned) {
  if (backend == "alglib") return ill_conditioned ? 5e-4 : 2e-5;
  return 1e-6;
}

TEST(Condense, MatchesStepByStepSimulation) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    PreviewSystem s;
    const int n = 4 + trial, m = 1 + trial % 3;
    s.A = Eigen::MatrixXd::Identity(n, n) + Random(n, n, rng, 0.1);
    s.B = Random(n, m, rng);
    s.e = Random(n, 1, rng);
    s.x0 = Random(n, 1, rng);
    s.N = 3 + 4 * trial;
    const Eigen::MatrixXd U = Random(s.N, m, rng, 10);
    const CondensedSystem c = Condense(s);
    ASSERT_EQ(c.Phi.rows(), n * s.N);
    ASSERT_EQ(c.Psi.cols(), m * s.N);
    const Eigen::VectorXd X = c.Phi * s.x0 + c.Psi * Flat(U) + c.zeta;
    const Eigen::VectorXd sim = Flat(Simulate(s, U));
    EXPECT_LE((X - sim).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, sim.cwiseAbs().maxCoeff()))
        << trial;
    // Φ_k = A^{k+1}: X = [x_1..x_N] (x_0 excluded).
    EXPECT_LE((c.Phi.topRows(n) - s.A).cwiseAbs().maxCoeff(), 0) << trial;
  }
  // The CoM model at its scale (forces ~500 N): absolute 1e-12.
  Eigen::Matrix<double, 6, 1> x0;
  x0 << 0.1, -0.2, 0.8, 1.0, 0.2, -0.5;
  const PreviewSystem s = CenterOfMassSystem(kMass, Eigen::Vector3d(0.1, 0, -4), kT, x0, kN);
  const Eigen::MatrixXd U = Random(kN, 3, rng, 500);
  const CondensedSystem c = Condense(s);
  const Eigen::VectorXd X = c.Phi * s.x0 + c.Psi * Flat(U) + c.zeta;
  EXPECT_LE((X - Flat(Simulate(s, U))).cwiseAbs().maxCoeff(), 1e-12);
}

// Eq. 4.27 is the exact ZOH discretization: RK4 (exact for the quadratic-in-time solution up to
// rounding) of ẋ = 𝒜x + ℬu + ℰ over one T with u, g_c constant.
TEST(CenterOfMassSystem, EqualsIntegratingTheContinuousOde) {
  const Eigen::Vector3d g_c(0.3, -0.2, -6.5);
  Eigen::Matrix<double, 6, 1> x0;
  x0 << 0.1, -0.2, 0.8, 1.0, 0.2, -0.5;
  const PreviewSystem s = CenterOfMassSystem(kMass, g_c, kT, x0, kN);
  const Eigen::Vector3d u(120, -40, 300);
  auto f = [&](const Eigen::Matrix<double, 6, 1>& x) {
    Eigen::Matrix<double, 6, 1> d;
    d << x.tail<3>(), u / kMass + g_c;
    return d;
  };
  Eigen::Matrix<double, 6, 1> x = x0;
  const int steps = 200;
  const double h = kT / steps;
  for (int i = 0; i < steps; ++i) {
    const auto k1 = f(x), k2 = f(x + h / 2 * k1), k3 = f(x + h / 2 * k2), k4 = f(x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const Eigen::VectorXd discrete = s.A * x0 + s.B * u + s.e;
  EXPECT_LE((discrete - x).cwiseAbs().maxCoeff(), 1e-12);
  // Same through the matrix exponential of the augmented (nilpotent) generator.
  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(10, 10);
  Z.topLeftCorner(6, 6).topRightCorner(3, 3).setIdentity();
  Z.block(3, 6, 3, 3) = Eigen::Matrix3d::Identity() / kMass;
  Z.block(3, 9, 3, 1) = g_c;
  Eigen::MatrixXd expo = Eigen::MatrixXd::Identity(10, 10), term = expo;
  for (int i = 1; i < 6; ++i) {
    term = term * Z * kT / i;
    expo += term;
  }
  EXPECT_LE((expo.topLeftCorner(6, 6) - s.A).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((expo.block(0, 6, 6, 3) - s.B).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((expo.block(0, 9, 6, 1) - s.e).cwiseAbs().maxCoeff(), 1e-15);
}

// Target cost only (plus the control cost): the unconstrained optimum is a linear least-squares
// problem, solved here by QR on [√W Ψ_N; √W_U I] U ≈ −[√W c; 0] with Ψ_N built from unit impulses
// (not from Condense); with ω_x ≫ ω_U it is the minimum-energy control to rest.
TEST(Lmpc, OneDimensionalDoubleIntegratorToRest) {
  const double v0 = 1.2;
  const PreviewSystem s = DoubleIntegrator1d(v0);
  for (const auto& [wp, wv, wu] : {std::tuple{1e2, 1e4, 1e-6}, std::tuple{1e6, 1e8, 1e-6}}) {
    Lmpc lmpc(s);
    lmpc.SetTargetCost(Eigen::Vector2d::Zero(), Eigen::Vector2d(wp, wv));
    lmpc.SetControlCost(Eigen::VectorXd::Constant(1, wu));
    // Independent least squares.
    Eigen::MatrixXd PsiN(2, kN);
    PreviewSystem zero = s;
    zero.x0.setZero();
    for (int j = 0; j < kN; ++j) {
      Eigen::MatrixXd U = Eigen::MatrixXd::Zero(kN, 1);
      U(j, 0) = 1;
      PsiN.col(j) = Simulate(zero, U).row(kN - 1).transpose();
    }
    const Eigen::VectorXd c = Simulate(s, Eigen::MatrixXd::Zero(kN, 1)).row(kN - 1).transpose();
    Eigen::MatrixXd Als(2 + kN, kN);
    Als << Eigen::Vector2d(std::sqrt(wp), std::sqrt(wv)).asDiagonal() * PsiN,
        std::sqrt(wu) * Eigen::MatrixXd::Identity(kN, kN);
    Eigen::VectorXd bls(2 + kN);
    bls << -Eigen::Vector2d(std::sqrt(wp), std::sqrt(wv)).cwiseProduct(c),
        Eigen::VectorXd::Zero(kN);
    const Eigen::VectorXd expected = Als.colPivHouseholderQr().solve(bls);
    for (const std::string& backend : qp::QpBackends()) {
      auto solver = qp::MakeQpSolver(backend);
      const LmpcResult r = lmpc.Solve(*solver);
      const double tol = Tolerance(backend, wv > 1e5);
      ASSERT_TRUE(r.ok()) << backend << " " << qp::ToString(r.status);
      ASSERT_EQ(r.U.rows(), kN);
      ASSERT_EQ(r.U.cols(), 1);
      EXPECT_LE((r.U.col(0) - expected).cwiseAbs().maxCoeff(),
                tol * std::max(1.0, expected.cwiseAbs().maxCoeff()))
          << backend << " wv " << wv;
      // Driven to rest (residual ~ ω_U effort / ω_v).
      EXPECT_LT(std::abs(r.X(kN - 1, 1)), wv > 1e5 ? 1e-6 : 1e-3) << backend;
      // X = simulation of U.
      EXPECT_LE((r.X - Simulate(s, r.U)).cwiseAbs().maxCoeff(), 1e-12) << backend;
      // The unconstrained optimum lies in the row space of Ψ_N: affine in k.
      for (int k = 1; k + 1 < kN; ++k) {
        EXPECT_NEAR(r.U(k + 1, 0) - 2 * r.U(k, 0) + r.U(k - 1, 0), 0,
                    tol * expected.cwiseAbs().maxCoeff())
            << backend << " k " << k;
      }
      if (wv > 1e5) {
        const Eigen::VectorXd me = MinimumEnergyToRest(v0);
        EXPECT_LE((r.U.col(0) - me).cwiseAbs().maxCoeff(),
                  std::max(kMinimumEnergyTol, Tolerance(backend, true)) * me.cwiseAbs().maxCoeff())
            << backend;
      }
    }
  }
}

// 3-D CoM model with a gravity share g_c: the minimum-energy control to rest is the 1-D one per
// axis plus −M g_c (E_c = B M g_c in Eq. 4.27).
TEST(Lmpc, ThreeDimensionalCenterOfMassToRest) {
  const Eigen::Vector3d g_c(0.5, 0, -4.9), v0(1.2, -0.4, -0.8), s0(0.05, 0.1, 0.7);
  Eigen::Matrix<double, 6, 1> x0;
  x0 << s0, v0;
  CenterOfMassWeights w;
  w.position = 1e6;
  w.velocity = 1e8;
  const Lmpc lmpc = MakeCenterOfMassLmpc(kMass, g_c, kT, x0, kN, {}, {}, w);
  for (const std::string& backend : qp::QpBackends()) {
    auto solver = qp::MakeQpSolver(backend);
    const LmpcResult r = lmpc.Solve(*solver);
    ASSERT_TRUE(r.ok()) << backend;
    for (int a = 0; a < 3; ++a) {
      const Eigen::VectorXd me =
          MinimumEnergyToRest(v0[a]) - Eigen::VectorXd::Constant(kN, kMass * g_c[a]);
      EXPECT_LE((r.U.col(a) - me).cwiseAbs().maxCoeff(),
                std::max(kMinimumEnergyTol, Tolerance(backend, true)) * me.cwiseAbs().maxCoeff())
          << backend << " axis " << a;
    }
    EXPECT_LE(r.X.row(kN - 1).tail(3).norm(), 1e-6) << backend;
    EXPECT_LE((r.X.row(kN - 1).head(3).transpose() - s0).norm(), 1e-4) << backend;
  }
  // Default weights: close to rest; the position (lower priority) drifts by less than a constant
  // deceleration would (|ṡ⁰| N T / 2 ≈ 0.17 m).
  const Lmpc defaults = MakeCenterOfMassLmpc(kMass, g_c, kT, x0, kN);
  auto solver = qp::MakeQpSolver(qp::QpBackends().front());
  const LmpcResult r = defaults.Solve(*solver);
  ASSERT_TRUE(r.ok());
  EXPECT_LE(r.X.row(kN - 1).tail(3).norm(), 1e-3);
  EXPECT_LE((r.X.row(kN - 1).head(3).transpose() - s0).norm(), 0.1);
}

// |u| ≤ 50 N cannot stop 40 kg at 1 m/s within 0.225 s (needs ~180 N): the bounds are active.
TEST(Lmpc, ControlBoundsRespectedWhenActive) {
  const double bound = 50;
  for (int variant = 0; variant < 2; ++variant) {
    Lmpc lmpc(DoubleIntegrator1d(1.0));
    lmpc.SetTargetCost(Eigen::Vector2d::Zero(), Eigen::Vector2d(1e2, 1e4));
    lmpc.SetControlCost(Eigen::VectorXd::Constant(1, 1e-6));
    if (variant == 0) {
      lmpc.SetControlBounds(Eigen::VectorXd::Constant(1, -bound),
                            Eigen::VectorXd::Constant(1, bound));
    } else {
      lmpc.AddControlConstraint(Eigen::Vector2d(1, -1), Eigen::Vector2d(bound, bound));
    }
    for (const std::string& backend : qp::QpBackends()) {
      auto solver = qp::MakeQpSolver(backend);
      const LmpcResult r = lmpc.Solve(*solver);
      ASSERT_TRUE(r.ok()) << backend;
      EXPECT_LE(r.U.cwiseAbs().maxCoeff(), bound + 1e-6) << backend << " " << variant;
      int active = 0;
      for (int k = 0; k < kN; ++k) active += std::abs(r.U(k, 0) + bound) < 1e-6;
      EXPECT_GE(active, kN / 2) << backend << " " << variant;
    }
  }
}

// 3-D, N = 15, a force polytope of 8 facets per step (120 rows) and state bounds.
Lmpc PolytopeLmpc() {
  Eigen::Matrix<double, 6, 1> x0;
  x0 << 0, 0, 0.8, 1.0, 0.3, -0.6;
  Eigen::MatrixXd G;
  Eigen::VectorXd h;
  test::Octahedron(300, G, h);  // |x| + |y| + |z − 300| ≤ 300.
  return MakeCenterOfMassLmpc(kMass, Eigen::Vector3d(0, 0, -9.81), kT, x0, kN, G, h);
}

TEST(Lmpc, PolytopeConstraintsAndBackendsAgree) {
  Lmpc lmpc = PolytopeLmpc();
  const qp::QpProblem p = lmpc.BuildProblem();
  EXPECT_EQ(p.C.rows(), 8 * kN);
  std::vector<LmpcResult> results;
  for (const std::string& backend : qp::QpBackends()) {
    auto solver = qp::MakeQpSolver(backend);
    results.push_back(lmpc.Solve(*solver));
    const LmpcResult& r = results.back();
    ASSERT_TRUE(r.ok()) << backend << " " << qp::ToString(r.status);
    EXPECT_LE(qp::ConstraintViolation(p, Flat(r.U)), 1e-6) << backend;
    EXPECT_GT(r.solve_time_ms, 0) << backend;
  }
  // Against Ipopt (an independent interior-point solver run to 1e-12).
  const qp::testing::IpoptReference ref = qp::testing::SolveWithIpopt(p);
  ASSERT_TRUE(ref.solved);
  const double scale = ref.x.cwiseAbs().maxCoeff();
  for (size_t i = 0; i < results.size(); ++i) {
    const std::string& backend = qp::QpBackends()[i];
    EXPECT_LE((Flat(results[i].U) - ref.x).cwiseAbs().maxCoeff(),
              backend == "alglib" ? Tolerance(backend, false) * scale : 1e-6)
        << backend << " max |U| " << scale;
    EXPECT_LE((results[i].U - results[0].U).cwiseAbs().maxCoeff(),
              Tolerance(backend, false) * scale)
        << backend;
  }
  // State bounds: keep ż ≥ −0.7 at every step (the free fall would exceed it).
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(6, -std::numeric_limits<double>::infinity());
  Eigen::VectorXd hi = -lo;
  lo[5] = -0.7;
  lmpc.SetStateBounds(lo, hi);
  EXPECT_EQ(lmpc.BuildProblem().C.rows(), 8 * kN + kN);
  for (const std::string& backend : qp::QpBackends()) {
    auto solver = qp::MakeQpSolver(backend);
    const LmpcResult r = lmpc.Solve(*solver);
    ASSERT_TRUE(r.ok()) << backend;
    EXPECT_GE(r.X.col(5).minCoeff(), -0.7 - 1e-6) << backend;
  }
}

TEST(Lmpc, TrajectoryCost) {
  // Trajectory cost only on the velocity, towards 0 at every step: the velocity decreases
  // monotonically and faster than with the target cost alone.
  Lmpc lmpc(DoubleIntegrator1d(1.0));
  lmpc.SetTrajectoryCost(Eigen::Vector2d::Zero(), Eigen::Vector2d(0, 1e4));
  lmpc.SetControlCost(Eigen::VectorXd::Constant(1, 1e-6));
  auto solver = qp::MakeQpSolver(qp::QpBackends().front());
  const LmpcResult r = lmpc.Solve(*solver);
  ASSERT_TRUE(r.ok());
  for (int k = 1; k < kN; ++k) EXPECT_LE(r.X(k, 1), r.X(k - 1, 1) + 1e-12);
  EXPECT_LT(r.X(0, 1), 0.9);
  // Stacked reference (nN entries) equal to the constant one gives the same U.
  Lmpc stacked(DoubleIntegrator1d(1.0));
  stacked.SetTrajectoryCost(Eigen::VectorXd::Zero(2 * kN), Eigen::Vector2d(0, 1e4));
  stacked.SetControlCost(Eigen::VectorXd::Constant(1, 1e-6));
  const LmpcResult s = stacked.Solve(*solver);
  ASSERT_TRUE(s.ok());
  EXPECT_LE((s.U - r.U).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Lmpc, InfeasibleConstraintsReturnAStatus) {
  Lmpc lmpc(DoubleIntegrator1d(1.0));
  lmpc.SetTargetCost(Eigen::Vector2d::Zero(), Eigen::Vector2d(1e2, 1e4));
  lmpc.SetControlCost(Eigen::VectorXd::Constant(1, 1e-6));
  lmpc.AddControlConstraint(Eigen::Vector2d(1, -1), Eigen::Vector2d(-1, -1));  // u ≤ −1, u ≥ 1.
  for (const std::string& backend : qp::QpBackends()) {
    auto solver = qp::MakeQpSolver(backend);
    const LmpcResult r = lmpc.Solve(*solver);
    EXPECT_EQ(r.status, qp::QpStatus::kInfeasible) << backend << " " << qp::ToString(r.status);
    EXPECT_TRUE(r.U.allFinite());
    EXPECT_TRUE(r.X.allFinite());
    EXPECT_EQ(r.U.rows(), kN);
  }
  // Inconsistent sizes and NaN: kInvalidProblem without a solve.
  Lmpc bad(DoubleIntegrator1d(1.0));
  bad.SetTargetCost(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  auto solver = qp::MakeQpSolver(qp::QpBackends().front());
  EXPECT_EQ(bad.Solve(*solver).status, qp::QpStatus::kInvalidProblem);
  PreviewSystem nan = DoubleIntegrator1d(std::nan(""));
  Lmpc with_nan(nan);
  with_nan.SetControlCost(Eigen::VectorXd::Constant(1, 1));
  const LmpcResult r = with_nan.Solve(*solver);
  EXPECT_EQ(r.status, qp::QpStatus::kInvalidProblem);
  EXPECT_TRUE(r.U.allFinite());
  // No control cost and a rank-deficient target cost: H singular, a status (not a crash).
  Lmpc singular(DoubleIntegrator1d(1.0));
  singular.SetTargetCost(Eigen::Vector2d::Zero(), Eigen::Vector2d(1, 1));
  const LmpcResult s = singular.Solve(*solver);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(s.U.allFinite());
}

// Eq. 4.31 against a hand integration (velocity Verlet on fine sub-steps, exact for a
// piecewise-constant acceleration) of two contacts' force plans.
TEST(CenterOfMassTrajectory, SampleMatchesHandIntegration) {
  Eigen::MatrixXd F1(kN, 3), F2(kN, 3);
  for (int k = 0; k < kN; ++k) {
    F1.row(k) << 10.0 * k, -5, 200 + 3.0 * k;
    F2.row(k) << -50, 2.0 * k, 150 - k * k;
  }
  const Eigen::Vector3d g(0, 0, -9.81), s0(0.1, 0, 0.8), sd0(1.0, -0.2, -0.5);
  const auto traj = CenterOfMassTrajectory::Combine(kMass, g, kT, s0, sd0, {F1, F2});
  ASSERT_FALSE(traj.empty());
  EXPECT_DOUBLE_EQ(traj.duration(), kN * kT);
  auto hand = [&](double t) {
    CenterOfMassTrajectory::State out;
    out.s = s0;
    out.sd = sd0;
    const int sub = 1000;
    const double h = kT / sub;
    double time = 0;
    for (int k = 0; k < kN && time < t - 1e-15; ++k) {
      const Eigen::Vector3d a = (F1.row(k) + F2.row(k)).transpose() / kMass + g;
      out.sdd = a;
      for (int i = 0; i < sub && time < t - 1e-15; ++i) {
        const double dt = std::min(h, t - time);
        out.s += out.sd * dt + 0.5 * a * dt * dt;
        out.sd += a * dt;
        time += dt;
      }
    }
    return out;
  };
  for (double t : {0.001, 0.005, 0.0075, 0.015, 0.02, 0.1, 0.1234, 0.2, 0.22}) {
    const auto got = traj.Sample(t);
    const auto want = hand(t);
    EXPECT_LE((got.s - want.s).norm(), 1e-12) << t;
    EXPECT_LE((got.sd - want.sd).norm(), 1e-11) << t;
    const int k = std::min(static_cast<int>(std::floor(t / kT)), kN - 1);
    const Eigen::Vector3d a = (F1.row(k) + F2.row(k)).transpose() / kMass + g;
    EXPECT_LE((got.sdd - a).norm(), 1e-12) << t;
  }
  // Every 5 ms control tick (3 per step, on and between the knots).
  for (int j = 0; 5e-3 * j <= kN * kT + 1e-12; ++j) {
    const double t = 5e-3 * j;
    const auto got = traj.Sample(t);
    const auto want = hand(t);
    EXPECT_LE((got.s - want.s).norm(), 1e-12) << t;
    EXPECT_LE((got.sd - want.sd).norm(), 1e-11) << t;
  }
  for (int k = 0; k <= kN; ++k) {
    EXPECT_LE((traj.Sample(k * kT).s - traj.positions().col(k)).norm(), 1e-12) << k;
  }
  // Clamped: before 0 → the initial state; past N T → the end state, last acceleration.
  const auto before = traj.Sample(-1);
  EXPECT_EQ(before.s, s0);
  EXPECT_EQ(before.sd, sd0);
  const auto end = traj.Sample(kN * kT), past = traj.Sample(10);
  const auto want = hand(kN * kT);
  EXPECT_LE((end.s - want.s).norm(), 1e-12);
  EXPECT_LE((end.sd - want.sd).norm(), 1e-11);
  EXPECT_EQ(past.s, end.s);
  EXPECT_EQ(past.sd, end.sd);
  EXPECT_EQ(past.sdd, end.sdd);
  // Inconsistent plans: an empty trajectory that holds the initial state.
  const auto bad =
      CenterOfMassTrajectory::Combine(kMass, g, kT, s0, sd0, {F1, Eigen::MatrixXd(3, 3)});
  EXPECT_TRUE(bad.empty());
  EXPECT_EQ(bad.Sample(0.1).s, s0);
  EXPECT_EQ(bad.Sample(0.1).sdd, g);
}

}  // namespace
}  // namespace ukemi::preview
