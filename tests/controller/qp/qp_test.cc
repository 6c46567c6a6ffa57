// Every backend on the same fixtures, checked against Ipopt; the active-set backend's warm start
// (the dump format: qp_io_test.cc).
#include "controller/qp/qp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

#include "controller/qp/goldfarb_idnani.h"
#include "controller/qp/qp_io.h"
#include "tests/controller/qp/ipopt_reference.h"
#include "tests/controller/qp/qp_fixtures.h"

namespace ukemi::qp {
namespace {

using testing::Fixture;

struct Case {
  std::string name;
  std::string path;  // A dumped problem in tests/controller/qp/data, else empty.
};

std::vector<Case> AllCases() {
  std::vector<Case> cases;
  for (const Fixture& f : testing::BuiltinFixtures()) cases.push_back({f.name, ""});
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(UKEMI_QP_TEST_DATA_DIR, ec)) {
    if (entry.path().extension() == ".qp") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    std::string name = "file_" + file.stem().string();
    for (char& c : name) {
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    cases.push_back({name, file.string()});
  }
  return cases;
}

// The fixture (built-in or read from its file), with its expected status; for a file the
// expectation is Ipopt's verdict.
struct Loaded {
  QpProblem problem;
  std::optional<QpStatus> expected;  // nullopt: from Ipopt.
  std::string error;
};

Loaded Load(const Case& c) {
  Loaded out;
  if (c.path.empty()) {
    for (Fixture& f : testing::BuiltinFixtures()) {
      if (f.name == c.name) {
        out.problem = std::move(f.problem);
        out.expected = f.expected;
      }
    }
    return out;
  }
  std::string error;
  auto p = ReadQpProblem(c.path, &error);
  if (!p) {
    out.error = error;
    return out;
  }
  out.problem = std::move(*p);
  return out;
}

// Ipopt once per fixture.
const testing::IpoptReference& Reference(const std::string& name, const QpProblem& p) {
  static std::mutex mutex;
  static std::map<std::string, testing::IpoptReference> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, testing::SolveWithIpopt(p)).first;
  return it->second;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class BackendFixtureTest : public ::testing::TestWithParam<std::tuple<std::string, Case>> {};

/// The largest finite |side| of the problem's rows and bounds.
double SideScale(const QpProblem& p) {
  double m = 0;
  for (const Eigen::VectorXd* v : {&p.b_eq, &p.c_lower, &p.c_upper, &p.x_lower, &p.x_upper})
    for (double x : *v)
      if (std::isfinite(x)) m = std::max(m, std::abs(x));
  return m;
}

TEST_P(BackendFixtureTest, AgreesWithIpopt) {
  const auto& [backend, c] = GetParam();
  const Loaded loaded = Load(c);
  ASSERT_TRUE(loaded.error.empty()) << loaded.error;
  const QpProblem& p = loaded.problem;
  auto solver = MakeQpSolver(backend);
  ASSERT_NE(solver, nullptr);
  const QpResult result = solver->Solve(p);
  if (result.ok()) {
    ASSERT_EQ(result.x.size(), p.num_variables());
    EXPECT_TRUE(result.x.allFinite());
  }
  const bool well_posed = loaded.expected ? *loaded.expected == QpStatus::kOptimal ||
                                                *loaded.expected == QpStatus::kInfeasible
                                          : true;
  if (!well_posed) {
    EXPECT_EQ(result.status, *loaded.expected) << ToString(result.status);
    return;
  }
  const testing::IpoptReference& ref = Reference(c.name, p);
  const QpStatus expected = loaded.expected
                                ? *loaded.expected
                                : (ref.solved ? QpStatus::kOptimal : QpStatus::kInfeasible);
  ASSERT_EQ(result.status, expected)
      << "got " << ToString(result.status) << ", Ipopt status " << ref.status;
  if (expected == QpStatus::kInfeasible) {
    EXPECT_FALSE(ref.solved) << "Ipopt solved a problem expected infeasible";
    return;
  }
  ASSERT_TRUE(ref.solved) << "Ipopt status " << ref.status;
  EXPECT_LE(ConstraintViolation(p, ref.x), 1e-6);
  const double violation = ConstraintViolation(p, result.x);
  EXPECT_LE(violation, 1e-6);
  if (backend == "goldfarb_idnani") {
    // Tighter than the others, relative to the problem's scale (its tolerances are relative:
    // GoldfarbIdnaniSolver::Options; the FDQP's sides are ~400 N).
    EXPECT_LE(violation, 1e-8 * std::max(1.0, SideScale(p)));
  }
  const double objective = 0.5 * result.x.dot(p.H * result.x) + p.g.dot(result.x);
  EXPECT_NEAR(result.objective, objective, 1e-9 * std::max(1.0, std::abs(objective)));
  EXPECT_NEAR(result.objective, ref.objective, 1e-6 * std::max(1.0, std::abs(ref.objective)))
      << "Ipopt " << ref.objective << " (status " << ref.status << ")";
  EXPECT_GE(result.solve_time_ms, 0);
}

std::string CaseName(const ::testing::TestParamInfo<BackendFixtureTest::ParamType>& info) {
  return std::get<0>(info.param) + "_" + std::get<1>(info.param).name;
}

INSTANTIATE_TEST_SUITE_P(All, BackendFixtureTest,
                         ::testing::Combine(::testing::ValuesIn(QpBackends()),
                                            ::testing::ValuesIn(AllCases())),
                         CaseName);

TEST(QpInterfaceTest, NamesAndFactory) {
  ASSERT_FALSE(QpBackends().empty());
  EXPECT_EQ(QpBackends().front(), "goldfarb_idnani");
  for (const std::string& name : QpBackends()) {
    auto solver = MakeQpSolver(name);
    ASSERT_NE(solver, nullptr) << name;
    EXPECT_EQ(solver->name(), name);
  }
  EXPECT_EQ(MakeQpSolver("no_such_backend"), nullptr);
  EXPECT_STREQ(ToString(QpStatus::kOptimal), "optimal");
  EXPECT_STREQ(ToString(QpStatus::kInfeasible), "infeasible");
  EXPECT_STREQ(ToString(QpStatus::kMaxIterations), "max_iterations");
  EXPECT_STREQ(ToString(QpStatus::kNumericalError), "numerical_error");
  EXPECT_STREQ(ToString(QpStatus::kInvalidProblem), "invalid_problem");
}

TEST(QpInterfaceTest, ConstraintViolation) {
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(2, 2);
  p.g = Eigen::VectorXd::Zero(2);
  p.A_eq = Eigen::RowVector2d(1, 1);
  p.b_eq = Eigen::VectorXd::Constant(1, 1);
  p.C = Eigen::RowVector2d(1, -1);
  p.c_lower = Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity());
  p.c_upper = Eigen::VectorXd::Constant(1, 0);
  p.x_lower = Eigen::Vector2d(0, 0);
  EXPECT_DOUBLE_EQ(ConstraintViolation(p, Eigen::Vector2d(0.5, 0.5)), 0);
  EXPECT_DOUBLE_EQ(ConstraintViolation(p, Eigen::Vector2d(1, 0.5)), 0.5);        // Equality, row.
  EXPECT_DOUBLE_EQ(ConstraintViolation(p, Eigen::Vector2d(-0.25, 1.25)), 0.25);  // Bound.
  EXPECT_TRUE(std::isinf(ConstraintViolation(p, Eigen::Vector3d(0, 0, 0))));
}

TEST(QpInterfaceTest, EqualitiesAsCost) {
  // x0 = 1 and x0 = 2 (contradictory) beside x1 = 3: infeasible. With the first two as the cost
  // w(x0 − 1)² + w(x0 − 2)² beside ½|x|², x0 + 2w(x0 − 1) + 2w(x0 − 2) = 0: x0 = 6w / (1 + 4w)
  // (toward 1.5 as w grows), x1 = 3 (the kept equality).
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(2, 2);
  p.g = Eigen::VectorXd::Zero(2);
  p.A_eq.resize(3, 2);
  p.A_eq << 1, 0, 1, 0, 0, 1;
  p.b_eq = Eigen::Vector3d(1, 2, 3);
  const double w = 10;
  const QpProblem relaxed = WithEqualitiesAsCost(p, 0, 2, w);
  ASSERT_EQ(relaxed.A_eq.rows(), 1);
  EXPECT_EQ(relaxed.A_eq.row(0), Eigen::RowVector2d(0, 1));
  EXPECT_EQ(relaxed.b_eq(0), 3);
  // The cost differs from the original's by w‖A_r x − b_r‖² minus its constant w‖b_r‖².
  const Eigen::Vector2d x(0.3, -0.7);
  const auto cost = [&](const QpProblem& q) { return 0.5 * x.dot(q.H * x) + q.g.dot(x); };
  const double wish = w * ((x(0) - 1) * (x(0) - 1) + (x(0) - 2) * (x(0) - 2));
  EXPECT_NEAR(cost(relaxed) - cost(p), wish - w * (1 + 4), 1e-12);
  for (const std::string& name : QpBackends()) {
    EXPECT_FALSE(MakeQpSolver(name)->Solve(p).ok()) << name;
    const QpResult r = MakeQpSolver(name)->Solve(relaxed);
    ASSERT_TRUE(r.ok()) << name << " " << ToString(r.status);
    EXPECT_NEAR(r.x[0], 6 * w / (1 + 4 * w), 1e-6) << name;
    EXPECT_NEAR(r.x[1], 3, 1e-6) << name;
    // SolveRelaxing does the same when the backend finds p infeasible, and nothing without a
    // weight.
    bool relaxed = false;
    const QpResult rs = SolveRelaxing(*MakeQpSolver(name), p, {0, 2, w, 0}, &relaxed);
    EXPECT_TRUE(relaxed && rs.ok()) << name;
    EXPECT_NEAR(rs.x[0], 6 * w / (1 + 4 * w), 1e-6) << name;
    EXPECT_FALSE(SolveRelaxing(*MakeQpSolver(name), p, {0, 2, 0, 0}, &relaxed).ok()) << name;
    EXPECT_FALSE(relaxed) << name;
  }
  // Every row, or none; rows outside A_eq throw.
  EXPECT_EQ(WithEqualitiesAsCost(p, 0, 3, w).A_eq.rows(), 0);
  EXPECT_EQ(WithEqualitiesAsCost(p, 3, 0, w).A_eq.rows(), 3);
  EXPECT_THROW(WithEqualitiesAsCost(p, 2, 2, w), std::invalid_argument);
  EXPECT_THROW(WithEqualitiesAsCost(p, -1, 1, w), std::invalid_argument);
}

TEST(GoldfarbIdnaniTest, SmallKnownSolution) {
  // min ½|x|² s.t. x0 + x1 ≥ 1, x1 ≤ 0.25: x = (0.75, 0.25).
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(2, 2);
  p.g = Eigen::VectorXd::Zero(2);
  p.A_eq.resize(0, 2);
  p.C = Eigen::RowVector2d(1, 1);
  p.c_lower = Eigen::VectorXd::Constant(1, 1);
  p.c_upper = Eigen::VectorXd::Constant(1, std::numeric_limits<double>::infinity());
  p.x_upper = Eigen::Vector2d(std::numeric_limits<double>::infinity(), 0.25);
  for (const std::string& name : QpBackends()) {
    const QpResult r = MakeQpSolver(name)->Solve(p);
    ASSERT_TRUE(r.ok()) << name << " " << ToString(r.status);
    EXPECT_NEAR(r.x[0], 0.75, 1e-7) << name;
    EXPECT_NEAR(r.x[1], 0.25, 1e-7) << name;
  }
}

// Many small random problems of varied shapes, some rows duplicated, against Ipopt.
TEST(QpSweepTest, RandomShapesAgreeWithIpopt) {
  for (uint64_t seed = 100; seed < 140; ++seed) {
    const int n = 4 + static_cast<int>(seed * 7 % 37);
    testing::RandomShape shape{n, static_cast<int>(seed % 5) % std::max(1, n / 3),
                               static_cast<int>(seed * 3 % 50), seed % 3 != 0, seed % 2 == 0};
    if (seed % 4 == 1) shape = {n, shape.m_eq, shape.m_in, shape.bounds, true, 0, 0.3, 3.0, 0.3};
    QpProblem p = testing::RandomProblem(shape, seed);
    if (seed % 5 == 0 && p.C.rows() > 2) {  // A duplicated row.
      p.C.conservativeResize(p.C.rows() + 1, n);
      p.C.row(p.C.rows() - 1) = p.C.row(0);
      p.c_lower.conservativeResize(p.C.rows());
      p.c_upper.conservativeResize(p.C.rows());
      p.c_lower[p.C.rows() - 1] = p.c_lower[0];
      p.c_upper[p.C.rows() - 1] = p.c_upper[0];
    }
    const testing::IpoptReference ref = testing::SolveWithIpopt(p);
    ASSERT_TRUE(ref.solved) << "seed " << seed;
    for (const std::string& backend : QpBackends()) {
      const QpResult r = MakeQpSolver(backend)->Solve(p);
      ASSERT_TRUE(r.ok()) << backend << " seed " << seed << " " << ToString(r.status);
      EXPECT_LE(ConstraintViolation(p, r.x), backend == "goldfarb_idnani" ? 1e-8 : 1e-6)
          << backend << " seed " << seed;
      EXPECT_NEAR(r.objective, ref.objective, 1e-6 * std::max(1.0, std::abs(ref.objective)))
          << backend << " seed " << seed << " n " << n;
    }
  }
}

// H = blockdiag(H11, D), D diagonal (the adaptive QP's K, B and λ columns): the solver factors
// H11 alone. Random problems of 40 variables with a dense block of 0 (H diagonal), 1, 7, 25 and
// 39 rows, against Ipopt; and a non-positive entry of D is an invalid problem, not a factorization of
// the dense block alone.
TEST(GoldfarbIdnaniTest, BlockDiagonalHessiansAgreeWithIpopt) {
  for (int dense : {0, 1, 7, 25, 39}) {
    QpProblem p = testing::RandomProblem({40, 8, 30, true, true, 0, 0.3, 3.0, 0.3}, 7 + dense);
    const Eigen::VectorXd diagonal = p.H.diagonal();
    p.H.bottomRows(40 - dense).setZero();
    p.H.rightCols(40 - dense).setZero();
    p.H.diagonal().tail(40 - dense) = diagonal.tail(40 - dense);
    const testing::IpoptReference ref = testing::SolveWithIpopt(p);
    ASSERT_TRUE(ref.solved) << dense;
    GoldfarbIdnaniSolver solver;
    const QpResult r = solver.Solve(p);
    ASSERT_TRUE(r.ok()) << dense << " " << ToString(r.status);
    EXPECT_LE(ConstraintViolation(p, r.x), 1e-8) << dense;
    EXPECT_NEAR(r.objective, ref.objective, 1e-6 * std::max(1.0, std::abs(ref.objective)))
        << dense;
    p.H(39, 39) = 0;
    EXPECT_EQ(solver.Solve(p).status, QpStatus::kInvalidProblem) << dense;
    p.H(39, 39) = -1;
    EXPECT_EQ(solver.Solve(p).status, QpStatus::kInvalidProblem) << dense;
  }
}

TEST(GoldfarbIdnaniTest, GivensAndHouseholderAdditionsAgree) {
  GoldfarbIdnaniSolver::Options givens_options;
  givens_options.householder_add = false;
  for (const Fixture& f : testing::BuiltinFixtures()) {
    GoldfarbIdnaniSolver householder, givens(givens_options);
    const QpResult a = householder.Solve(f.problem);
    const QpResult b = givens.Solve(f.problem);
    EXPECT_EQ(a.status, b.status) << f.name;
    if (a.ok() && b.ok()) {
      EXPECT_LE((a.x - b.x).cwiseAbs().maxCoeff(), 1e-8) << f.name;
      EXPECT_LE(ConstraintViolation(f.problem, b.x), 1e-8) << f.name;
    }
  }
}

TEST(GoldfarbIdnaniTest, MaxIterations) {
  GoldfarbIdnaniSolver::Options options;
  options.max_iterations = 30;  // The 20 equalities are always added; then the cap applies.
  GoldfarbIdnaniSolver solver(options);
  const QpResult r = solver.Solve(testing::RandomProblem({90, 20, 62, true, true}, 1));
  EXPECT_EQ(r.status, QpStatus::kMaxIterations);
  EXPECT_LE(r.iterations, 30);
}

TEST(GoldfarbIdnaniTest, WarmStartMatchesColdWithFewerIterations) {
  for (uint64_t seed : {1, 2, 3, 4}) {
    // Seeds 1–3: the tight stress shape; 4: the typical one (few active rows).
    const QpProblem base = testing::RandomProblem(
        seed == 4 ? testing::RandomShape::Typical() : testing::RandomShape{}, seed);
    GoldfarbIdnaniSolver warm;
    GoldfarbIdnaniSolver::Options cold_options;
    cold_options.warm_start = false;
    cold_options.reuse_factorization = false;
    GoldfarbIdnaniSolver cold(cold_options);
    long warm_iterations = 0, cold_iterations = 0;
    int warm_started = 0;
    const int steps = 40;
    for (int k = 0; k < steps; ++k) {
      const QpProblem p = testing::Perturbed(base, 1e-3 * k, 100 + seed);
      const QpResult w = warm.Solve(p);
      const QpResult c = cold.Solve(p);
      ASSERT_TRUE(w.ok()) << k << " " << ToString(w.status);
      ASSERT_TRUE(c.ok()) << k << " " << ToString(c.status);
      EXPECT_LE((w.x - c.x).cwiseAbs().maxCoeff(), 1e-9) << "seed " << seed << " step " << k;
      warm_iterations += w.iterations;
      cold_iterations += c.iterations;
      warm_started += warm.last_solve_warm_started();
      if (warm.last_solve_warm_started()) {
        // A released constraint costs a drop and, if it is needed after all, an addition.
        EXPECT_LE(w.iterations, c.iterations + 2) << "seed " << seed << " step " << k;
      }
    }
    EXPECT_GE(warm_started, steps - 5) << "seed " << seed;
    // Where cold solves never drop a constraint (the typical shape), both add the same set.
    if (seed == 4) {
      EXPECT_LE(warm_iterations, cold_iterations + cold_iterations / 50) << "seed " << seed;
    } else {
      EXPECT_LT(warm_iterations, cold_iterations) << "seed " << seed;
    }
    std::printf("seed %llu: iterations warm %ld, cold %ld (%d of %d warm started)\n",
                static_cast<unsigned long long>(seed), warm_iterations, cold_iterations,
                warm_started, steps);
  }
}

// The warm start when H changes too (no reuse of the factorization), and the reuse alone.
TEST(GoldfarbIdnaniTest, WarmStartWithChangingHAndReuseAlone) {
  const QpProblem base = testing::RandomProblem({90, 20, 62, true, true}, 5);
  GoldfarbIdnaniSolver warm;
  GoldfarbIdnaniSolver::Options reuse_options;
  reuse_options.warm_start = false;
  GoldfarbIdnaniSolver reuse_only(reuse_options);
  GoldfarbIdnaniSolver::Options cold_options = reuse_options;
  cold_options.reuse_factorization = false;
  GoldfarbIdnaniSolver cold(cold_options);
  for (int k = 0; k < 20; ++k) {
    const bool change_h = k % 2 == 0;
    const QpProblem p = testing::Perturbed(base, 1e-3 * k, 200, change_h);
    const QpResult w = warm.Solve(p), r = reuse_only.Solve(p), c = cold.Solve(p);
    ASSERT_TRUE(w.ok() && r.ok() && c.ok()) << k;
    EXPECT_LE((w.x - c.x).cwiseAbs().maxCoeff(), 1e-9) << k;
    EXPECT_LE((r.x - c.x).cwiseAbs().maxCoeff(), 1e-9) << k;
    EXPECT_LE(ConstraintViolation(p, w.x), 1e-8) << k;
  }
}

TEST(GoldfarbIdnaniTest, WarmStartFallsBackAfterLargeChange) {
  GoldfarbIdnaniSolver solver;
  const QpProblem a = testing::RandomProblem({90, 20, 62, true, true}, 1);
  QpProblem b = testing::RandomProblem({90, 20, 62, true, true}, 1);
  b.g = -b.g;  // The active set changes a lot.
  ASSERT_TRUE(solver.Solve(a).ok());
  const QpResult r = solver.Solve(b);
  ASSERT_TRUE(r.ok());
  GoldfarbIdnaniSolver fresh;
  const QpResult reference = fresh.Solve(b);
  EXPECT_LE((r.x - reference.x).cwiseAbs().maxCoeff(), 1e-9);
  // A different shape: no warm start.
  ASSERT_TRUE(solver.Solve(testing::RandomProblem({30, 5, 30, true, true}, 2)).ok());
  EXPECT_FALSE(solver.last_solve_warm_started());
}

}  // namespace
}  // namespace ukemi::qp
