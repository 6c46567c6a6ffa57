#include "tests/controller/qp/qp_fixtures.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

namespace ukemi::qp::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::MatrixXd Gaussian(std::mt19937_64& rng, int rows, int cols) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) m(i, j) = normal(rng);
  }
  return m;
}

Eigen::VectorXd Uniform(std::mt19937_64& rng, int size, double lo, double hi) {
  std::uniform_real_distribution<double> uniform(lo, hi);
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v[i] = uniform(rng);
  return v;
}

Eigen::MatrixXd SpdMatrix(std::mt19937_64& rng, int n) {
  const Eigen::MatrixXd b = Gaussian(rng, n, n);
  Eigen::MatrixXd h = b.transpose() * b / n + 0.05 * Eigen::MatrixXd::Identity(n, n);
  return 0.5 * (h + h.transpose());
}

// Appends rows to C with their sides.
void AppendRows(QpProblem* p, const Eigen::MatrixXd& rows, const Eigen::VectorXd& lo,
                const Eigen::VectorXd& up) {
  const Eigen::Index m = p->C.rows(), k = rows.rows();
  p->C.conservativeResize(m + k, p->num_variables());
  p->C.bottomRows(k) = rows;
  p->c_lower.conservativeResize(m + k);
  p->c_upper.conservativeResize(m + k);
  p->c_lower.tail(k) = lo;
  p->c_upper.tail(k) = up;
}

void AppendEqualities(QpProblem* p, const Eigen::MatrixXd& rows, const Eigen::VectorXd& b) {
  const Eigen::Index m = p->A_eq.rows(), k = rows.rows();
  p->A_eq.conservativeResize(m + k, p->num_variables());
  p->A_eq.bottomRows(k) = rows;
  p->b_eq.conservativeResize(m + k);
  p->b_eq.tail(k) = b;
}

QpProblem Empty(int n) {
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(n, n);
  p.g = Eigen::VectorXd::Zero(n);
  p.A_eq.resize(0, n);
  p.C.resize(0, n);
  return p;
}

// Many constraints active at a known optimum x*, some with zero multipliers, more active
// constraints than the free dimension (primal degenerate).
QpProblem ManyActive(uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int n = 40, m_eq = 5, m_in = 60;
  QpProblem p;
  p.H = SpdMatrix(rng, n);
  const Eigen::VectorXd x_star = Uniform(rng, n, -1, 1);
  p.A_eq = Gaussian(rng, m_eq, n);
  p.b_eq = p.A_eq * x_star;
  p.C = Gaussian(rng, m_in, n);
  const Eigen::VectorXd cx = p.C * x_star;
  p.c_lower = cx - Uniform(rng, m_in, 0.1, 1);
  p.c_upper = cx + Uniform(rng, m_in, 0.1, 1);
  Eigen::VectorXd gradient_of_constraints = Eigen::VectorXd::Zero(n);  // Σ λ a.
  for (int i = 0; i < 30; ++i) {
    const double lambda = i < 20 ? 1 + i % 3 : 0.0;
    if (i % 2 == 0) {
      p.c_lower[i] = cx[i];
      gradient_of_constraints += lambda * p.C.row(i).transpose();
    } else {
      p.c_upper[i] = cx[i];
      gradient_of_constraints -= lambda * p.C.row(i).transpose();
    }
  }
  p.x_lower = x_star.array() - 2;
  p.x_upper = x_star.array() + 2;
  for (int j = 0; j < 10; ++j) {
    p.x_lower[j] = x_star[j];
    if (j < 5) gradient_of_constraints[j] += 0.5;
  }
  const Eigen::VectorXd mu = Gaussian(rng, m_eq, 1);
  // Stationarity: H x* + g = Σ λ a + A_eqᵀ μ.
  p.g = -p.H * x_star + gradient_of_constraints + p.A_eq.transpose() * mu;
  return p;
}

}  // namespace

QpProblem RandomProblem(const RandomShape& s, uint64_t seed) {
  std::mt19937_64 rng(seed);
  QpProblem p;
  p.H = SpdMatrix(rng, s.n);
  const Eigen::VectorXd x_feasible = Uniform(rng, s.n, -1, 1);
  p.g = s.gradient_scale * Gaussian(rng, s.n, 1);
  if (s.center_offset > 0) p.g = -p.H * (x_feasible + s.center_offset * Gaussian(rng, s.n, 1));
  p.A_eq = Gaussian(rng, s.m_eq, s.n);
  p.b_eq = p.A_eq * x_feasible;
  p.C = Gaussian(rng, s.m_in, s.n);
  const Eigen::VectorXd cx = p.C * x_feasible;
  p.c_lower = cx - Uniform(rng, s.m_in, s.side_min, s.side_max);
  p.c_upper = cx + Uniform(rng, s.m_in, s.side_min, s.side_max);
  if (!s.two_sided) {
    for (int i = 0; i < s.m_in; ++i) (i % 2 ? p.c_lower[i] : p.c_upper[i]) = i % 2 ? -kInf : kInf;
  } else {
    // A few one-sided rows even so.
    for (int i = 0; i < s.m_in; i += 7) p.c_upper[i] = kInf;
  }
  if (s.bounds) {
    p.x_lower = x_feasible - Uniform(rng, s.n, 2 * s.side_min, s.side_max / 1.5);
    p.x_upper = x_feasible + Uniform(rng, s.n, 2 * s.side_min, s.side_max / 1.5);
    for (int j = 0; j < s.n; j += 11) p.x_upper[j] = kInf;
  }
  return p;
}

QpProblem Perturbed(const QpProblem& base, double step, uint64_t seed, bool change_h) {
  std::mt19937_64 rng(seed);
  QpProblem p = base;
  const int n = base.num_variables();
  if (change_h) {
    const Eigen::MatrixXd s = Gaussian(rng, n, n) / n;
    p.H += step * (s + s.transpose());
  }
  p.g += step * Gaussian(rng, n, 1);
  // Move the sides along C δ so that the problem stays feasible.
  const Eigen::VectorXd dx = step * Gaussian(rng, n, 1);
  if (p.A_eq.rows()) p.b_eq += p.A_eq * dx;
  if (p.C.rows()) {
    const Eigen::VectorXd cdx = p.C * dx;
    p.c_lower += cdx;  // ±inf stay.
    p.c_upper += cdx;
  }
  if (p.x_lower.size()) p.x_lower += dx;
  if (p.x_upper.size()) p.x_upper += dx;
  return p;
}

std::vector<Fixture> BuiltinFixtures() {
  std::vector<Fixture> f;
  const auto ok = QpStatus::kOptimal;
  // Random feasible problems of several sizes, the controller's shape among them.
  for (uint64_t seed : {1, 2, 3}) {
    const std::string s = std::to_string(seed);
    f.push_back({"random_small_" + s, RandomProblem({10, 2, 8, true, true}, seed), ok});
    f.push_back({"random_medium_" + s, RandomProblem({30, 5, 30, true, true}, seed), ok});
    f.push_back({"random_controller_" + s, RandomProblem({90, 20, 62, true, true}, seed), ok});
  }
  f.push_back({"random_one_sided", RandomProblem({60, 10, 62, false, false}, 7), ok});
  f.push_back({"random_101", RandomProblem({101, 22, 62, true, true}, 8), ok});

  // Degenerate: duplicated and scaled rows, redundant equalities, zero-width rows.
  {
    QpProblem p = RandomProblem({30, 5, 30, true, true}, 11);
    const QpProblem base = p;
    AppendRows(&p, base.C.topRows(10), base.c_lower.head(10), base.c_upper.head(10));
    AppendRows(&p, 2 * base.C.middleRows(10, 5), 2 * base.c_lower.segment(10, 5),
               2 * base.c_upper.segment(10, 5));
    AppendEqualities(&p, base.A_eq.topRows(2), base.b_eq.head(2));
    AppendEqualities(&p, base.A_eq.row(0) + base.A_eq.row(1),
                     Eigen::VectorXd::Constant(1, base.b_eq[0] + base.b_eq[1]));
    // Bounds repeated as rows of C.
    Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(3, p.num_variables());
    for (int j = 0; j < 3; ++j) unit(j, 2 * j) = 1;
    AppendRows(&p, unit, Eigen::Vector3d(p.x_lower[0], p.x_lower[2], p.x_lower[4]),
               Eigen::Vector3d(p.x_upper[0], p.x_upper[2], p.x_upper[4]));
    f.push_back({"degenerate_duplicated", p, ok});
  }
  {
    QpProblem p = RandomProblem({30, 5, 30, true, true}, 12);
    std::mt19937_64 rng(12);
    const Eigen::VectorXd x_feasible = p.A_eq.colPivHouseholderQr().solve(p.b_eq);
    // Rows through a point satisfying the equalities, of zero width.
    for (int i = 0; i < 4; ++i) {
      const double v = p.C.row(i).dot(x_feasible);
      p.c_lower[i] = p.c_upper[i] = v;
    }
    // Relax the remaining rows and the bounds around that point so the problem stays feasible.
    for (int i = 4; i < p.C.rows(); ++i) {
      const double v = p.C.row(i).dot(x_feasible);
      p.c_lower[i] = std::min(p.c_lower[i], v - 0.1);
      p.c_upper[i] = std::max(p.c_upper[i], v + 0.1);
    }
    p.x_lower = p.x_lower.array().min(x_feasible.array() - 0.1).matrix();
    p.x_upper = p.x_upper.array().max(x_feasible.array() + 0.1).matrix();
    p.x_lower[3] = p.x_upper[3] = x_feasible[3];  // A fixed variable.
    // The same zero-width row twice.
    AppendRows(&p, p.C.row(0), p.c_lower.head(1), p.c_upper.head(1));
    f.push_back({"degenerate_zero_width", p, ok});
  }
  f.push_back({"degenerate_many_active", ManyActive(13), ok});
  {
    // Inequality rows in the span of the equalities, holding with equality at every feasible
    // point (they are dependent on the active set whenever they are violated by round-off).
    QpProblem p = RandomProblem({30, 5, 30, true, true}, 14);
    const Eigen::MatrixXd sum = p.A_eq.row(0) + p.A_eq.row(1);
    AppendRows(&p, sum, Eigen::VectorXd::Constant(1, p.b_eq[0] + p.b_eq[1]),
               Eigen::VectorXd::Constant(1, kInf));
    AppendRows(&p, p.A_eq.row(2), Eigen::VectorXd::Constant(1, -kInf), p.b_eq.segment(2, 1));
    f.push_back({"degenerate_rows_in_equality_span", p, ok});
    QpProblem q = RandomProblem({30, 5, 30, true, true}, 15);
    AppendRows(&q, 2 * q.A_eq.row(0), Eigen::VectorXd::Constant(1, 2 * q.b_eq[0] + 0.5),
               Eigen::VectorXd::Constant(1, kInf));
    f.push_back({"infeasible_row_against_equality", q, QpStatus::kInfeasible});
  }

  // Structure-only problems.
  {
    QpProblem p = RandomProblem({40, 12, 0, false, true}, 21);
    f.push_back({"equality_only", p, ok});
    QpProblem b = RandomProblem({40, 0, 0, true, true}, 22);
    f.push_back({"bound_only", b, ok});
    QpProblem u = RandomProblem({40, 0, 0, false, true}, 23);
    f.push_back({"unconstrained", u, ok});
  }

  // Infeasible.
  {
    QpProblem p = RandomProblem({20, 3, 10, true, true}, 31);
    const Eigen::MatrixXd a = p.C.row(0);
    AppendRows(&p, a, Eigen::VectorXd::Constant(1, 5), Eigen::VectorXd::Constant(1, kInf));
    AppendRows(&p, 2 * a, Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Constant(1, 8));
    f.push_back({"infeasible_rows", p, QpStatus::kInfeasible});
  }
  {
    QpProblem p = Empty(5);
    p.x_lower = Eigen::VectorXd::Zero(5);
    p.x_upper = Eigen::VectorXd::Ones(5);
    Eigen::MatrixXd row = Eigen::MatrixXd::Zero(1, 5);
    row(0, 0) = row(0, 1) = 1;
    AppendRows(&p, row, Eigen::VectorXd::Constant(1, 3), Eigen::VectorXd::Constant(1, kInf));
    f.push_back({"infeasible_bounds", p, QpStatus::kInfeasible});
  }
  {
    QpProblem p = Empty(4);
    Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(2, 4);
    rows << 1, 1, 0, 0, 2, 2, 0, 0;
    AppendEqualities(&p, rows, Eigen::Vector2d(1, 3));
    f.push_back({"infeasible_equalities", p, QpStatus::kInfeasible});
  }

  // Invalid.
  {
    QpProblem p = RandomProblem({10, 2, 8, true, true}, 41);
    p.g.resize(9);
    f.push_back({"invalid_size_g", p, QpStatus::kInvalidProblem});
    QpProblem c = RandomProblem({10, 2, 8, true, true}, 42);
    c.c_upper.resize(7);
    f.push_back({"invalid_size_c", c, QpStatus::kInvalidProblem});
    QpProblem a = RandomProblem({10, 2, 8, true, true}, 43);
    a.A_eq.resize(2, 11);
    a.A_eq.setOnes();
    f.push_back({"invalid_size_a_eq", a, QpStatus::kInvalidProblem});
    QpProblem lo = RandomProblem({10, 2, 8, true, true}, 44);
    lo.x_lower[2] = lo.x_upper[2] + 1;
    f.push_back({"invalid_lower_above_upper", lo, QpStatus::kInvalidProblem});
  }
  {
    QpProblem p = RandomProblem({10, 2, 8, true, true}, 45);
    p.H(0, 0) = -1;
    f.push_back({"non_pd_indefinite", p, QpStatus::kInvalidProblem});
    QpProblem s = RandomProblem({10, 2, 8, true, true}, 46);
    const Eigen::MatrixXd b = s.H.topRows(6);
    s.H = b.transpose() * b;  // Rank 6 of 10.
    f.push_back({"non_pd_singular", s, QpStatus::kInvalidProblem});
  }
  {
    QpProblem p = RandomProblem({10, 2, 8, true, true}, 47);
    p.g[3] = std::nan("");
    f.push_back({"nan_g", p, QpStatus::kNumericalError});
    QpProblem c = RandomProblem({10, 2, 8, true, true}, 48);
    c.C(2, 2) = std::nan("");
    f.push_back({"nan_c", c, QpStatus::kNumericalError});
    QpProblem h = RandomProblem({10, 2, 8, true, true}, 49);
    h.H(1, 1) = std::nan("");
    f.push_back({"nan_h", h, QpStatus::kNumericalError});
    QpProblem b = RandomProblem({10, 2, 8, true, true}, 50);
    b.x_lower[4] = std::nan("");
    f.push_back({"nan_bound", b, QpStatus::kNumericalError});
    QpProblem i = RandomProblem({10, 2, 8, true, true}, 51);
    i.H(2, 3) = i.H(3, 2) = std::numeric_limits<double>::infinity();
    f.push_back({"inf_h", i, QpStatus::kNumericalError});
  }
  return f;
}

}  // namespace ukemi::qp::testing
