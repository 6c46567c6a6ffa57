#include "controller/gains/one_dof_nlp.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "controller/gains/one_dof.h"

namespace ukemi::gains {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Vec2 = std::array<double, 2>;  // (K, B)

bool HasUpperJointLimit(const GainProblem& p) { return p.z_max < 1e299; }

std::string Number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// A smooth problem in (K, B): minimize objective s.t. every constraint ≥ 0, lower ≤ x ≤ upper.
struct NlpDefinition {
  std::function<double(const Vec2&)> objective;
  std::function<Vec2(const Vec2&)> gradient;  ///< Empty: finite differences.
  /// Fills the margins; false where they are undefined or infinite (Ipopt then shortens its step).
  std::function<bool(const Vec2&, std::vector<double>&)> constraints;
  int num_constraints = 0;
  Vec2 lower{}, upper{};
};

/// Finite-difference step for coordinate j and whether the difference must be one-sided.
std::pair<double, bool> Step(const NlpDefinition& def, const Vec2& x, int j) {
  const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
  return {h, x[j] - h < def.lower[j]};
}

class TwoVariableNlp : public Ipopt::TNLP {
 public:
  TwoVariableNlp(const NlpDefinition& def, Vec2 start) : def_(def), start_(start) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = 2;
    m = def_.num_constraints;
    nnz_jac_g = 2 * m;
    nnz_h_lag = 0;  // limited-memory Hessian
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    for (int j = 0; j < 2; ++j) {
      x_l[j] = def_.lower[j];
      x_u[j] = def_.upper[j];
    }
    for (int i = 0; i < m; ++i) {
      g_l[i] = 0.0;
      g_u[i] = 2e19;  // above Ipopt's nlp_upper_bound_inf: no upper side
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    if (init_x) {
      x[0] = start_[0];
      x[1] = start_[1];
    }
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    obj_value = def_.objective({x[0], x[1]});
    return std::isfinite(obj_value);
  }

  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    const Vec2 at{x[0], x[1]};
    if (def_.gradient) {
      const Vec2 g = def_.gradient(at);
      grad_f[0] = g[0];
      grad_f[1] = g[1];
      return true;
    }
    const double f0 = def_.objective(at);
    for (int j = 0; j < 2; ++j) {
      const auto [h, one_sided] = Step(def_, at, j);
      Vec2 plus = at, minus = at;
      plus[j] += h;
      if (!one_sided) minus[j] -= h;
      const double fp = def_.objective(plus), fm = one_sided ? f0 : def_.objective(minus);
      grad_f[j] = (fp - fm) / (one_sided ? h : 2.0 * h);
      if (!std::isfinite(grad_f[j])) return false;
    }
    return true;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m,
              Ipopt::Number* g) override {
    std::vector<double> values(static_cast<size_t>(m));
    if (!def_.constraints({x[0], x[1]}, values)) return false;
    std::copy(values.begin(), values.end(), g);
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < 2; ++j) {
          iRow[2 * i + j] = i;
          jCol[2 * i + j] = j;
        }
      return true;
    }
    const Vec2 at{x[0], x[1]};
    std::vector<double> g0(static_cast<size_t>(m)), gp(g0.size()), gm(g0.size());
    if (!def_.constraints(at, g0)) return false;
    for (int j = 0; j < 2; ++j) {
      const auto [h, one_sided] = Step(def_, at, j);
      Vec2 plus = at, minus = at;
      plus[j] += h;
      minus[j] -= h;
      if (!def_.constraints(plus, gp)) return false;
      if (one_sided)
        gm = g0;
      else if (!def_.constraints(minus, gm))
        return false;
      for (int i = 0; i < m; ++i)
        values[2 * i + j] =
            (gp[static_cast<size_t>(i)] - gm[static_cast<size_t>(i)]) / (one_sided ? h : 2.0 * h);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_ = {x[0], x[1]};
    objective_ = obj_value;
  }

  Ipopt::SolverReturn status() const { return status_; }
  const Vec2& x() const { return x_; }

 private:
  const NlpDefinition& def_;
  Vec2 start_;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  Vec2 x_{kInf, kInf};
  double objective_ = kInf;
};

struct RunResult {
  Vec2 x{};
  bool converged = false;
  bool finished = false;  ///< finalize_solution was reached
};

/// One Ipopt run, silent (no banner, print_level 0, no ipopt.opt read from the working folder).
RunResult RunIpopt(const NlpDefinition& def, Vec2 start) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  std::istringstream no_options_file;
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetIntegerValue("print_level", 0);
  if (app->Initialize(no_options_file) != Ipopt::Solve_Succeeded)
    throw std::runtime_error("Ipopt could not be initialized");
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetNumericValue("tol", 1e-9);
  app->Options()->SetNumericValue("acceptable_tol", 1e-6);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-10);
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  app->Options()->SetIntegerValue("max_iter", 300);
  Ipopt::SmartPtr<TwoVariableNlp> nlp = new TwoVariableNlp(def, start);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  RunResult r;
  r.finished = nlp->status() != Ipopt::INTERNAL_ERROR || std::isfinite(nlp->x()[0]);
  r.x = nlp->x();
  r.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  return r;
}

/// Grid nodes of the box, row-major, deterministic.
std::vector<Vec2> GridNodes(const SearchBox& box, int n) {
  std::vector<Vec2> nodes;
  nodes.reserve(static_cast<size_t>((n + 1) * (n + 1)));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) nodes.push_back({box.k_max * i / n, box.b_max * j / n});
  return nodes;
}

/// Fixed starting points: fractions of the box.
std::vector<Vec2> FixedStarts(const SearchBox& box) {
  const std::array<Vec2, 5> fractions{
      {{0.5, 0.5}, {0.3, 0.9}, {0.8, 0.95}, {0.1, 0.5}, {0.6, 0.8}}};
  std::vector<Vec2> starts;
  for (const Vec2& f : fractions) starts.push_back({f[0] * box.k_max, f[1] * box.b_max});
  return starts;
}

Vec2 Bounds(const SearchBox& box) { return {1.01 * box.k_max, 1.01 * box.b_max}; }

/// Margins in a fixed order, for Ipopt: joint lower, [joint upper], force upper, force lower,
/// damping; `with_joint_lower` false drops the first (the diagnosis maximizes it instead).
bool MarginVector(const GainProblem& p, const Vec2& x, bool with_joint_lower,
                  std::vector<double>& out) {
  if (!(x[0] >= 0.0) || !(x[1] >= 0.0)) return false;
  const ConstraintMargins c = EvaluateConstraints(p, x[0], x[1]);
  size_t k = 0;
  if (with_joint_lower) out[k++] = c.joint_lower;
  if (HasUpperJointLimit(p)) out[k++] = c.joint_upper;
  out[k++] = c.force_upper;
  out[k++] = c.force_lower;
  out[k++] = c.damping;
  for (size_t i = 0; i < k; ++i)
    if (!std::isfinite(out[i])) return false;
  return true;
}

int NumMargins(const GainProblem& p, bool with_joint_lower) {
  return (with_joint_lower ? 1 : 0) + (HasUpperJointLimit(p) ? 1 : 0) + 3;
}

/// Diagnosis of an infeasible problem: which constraint cannot be met, given the others.
void Diagnose(const GainProblem& p, const SearchBox& box, GainSolution& out) {
  out.feasible = false;
  out.unmet = GainConstraint::kJointLimit;
  // The joint limit alone: z(0) = 0, and z goes below 0 at once (ż(0) = v0 < 0) or later (gravity
  // pulls it to z_eq = −m g / K < 0), so z_min < 0 is needed; as K, B → ∞ the excursion vanishes,
  // so z_min < 0 < z_max (z_max = 0 if v0 ≤ 0) also suffices.
  if (!(p.z_min < 0.0)) {
    out.reason = "the joint limit z >= " + Number(p.z_min) +
                 " m (Eq. 3.17) cannot be met for any K, B: z starts at 0 and always goes below "
                 "it";
    return;
  }
  if (p.z_max < 0.0 || (p.z_max == 0.0 && p.v0 > 0.0)) {
    out.reason = "the joint limit z <= " + Number(p.z_max) +
                 " m (Eq. 3.17) cannot be met for any K, B: z starts at 0" +
                 (p.v0 > 0.0 ? " moving up" : "");
    return;
  }
  // Joint and force limits together: every damped K > 0 ends at rest with f = m g; K = 0 lets the
  // mass sink past any limit and B = 0 oscillates about f = m g.
  const double weight = p.mass * p.gravity;
  if (weight > p.f_max) {
    out.unmet = GainConstraint::kForceLimit;
    out.reason = "the force limit |f| <= " + Number(p.f_max) +
                 " N (Eq. 3.18) cannot be met with the joint limit (Eq. 3.17): holding the mass "
                 "needs m g = " +
                 Number(weight) + " N";
    return;
  }
  // Otherwise: the highest lowest point the motion can have under Eq. 3.18–3.19.
  NlpDefinition def;
  def.objective = [&](const Vec2& x) {
    if (!(x[0] >= 0.0) || !(x[1] >= 0.0)) return kInf;
    return -EvaluateConstraints(p, x[0], x[1]).joint_lower;
  };
  def.num_constraints = NumMargins(p, false);
  def.constraints = [&](const Vec2& x, std::vector<double>& g) {
    return MarginVector(p, x, false, g);
  };
  def.lower = {0.0, 0.0};
  def.upper = Bounds(box);
  double best = -kInf;
  Vec2 best_x{0.0, 0.0};
  auto consider = [&](const Vec2& x) {
    if (!(x[0] >= 0.0) || !(x[1] >= 0.0)) return;
    const ConstraintMargins c = EvaluateConstraints(p, x[0], x[1]);
    const double others = std::min({c.joint_upper, c.force_upper, c.force_lower, c.damping});
    if (others >= -kFeasibilityTolerance && c.joint_lower > best) {
      best = c.joint_lower;
      best_x = x;
    }
  };
  for (const Vec2& x : GridNodes(box, 64)) consider(x);
  std::vector<Vec2> starts = FixedStarts(box);
  if (std::isfinite(best)) starts.insert(starts.begin(), best_x);
  for (const Vec2& s : starts) {
    ++out.starts;
    const RunResult r = RunIpopt(def, s);
    if (r.converged) ++out.converged;
    if (r.finished) consider(r.x);
  }
  out.best_stiffness = best_x[0];
  out.best_damping = best_x[1];
  out.best_min_position = best + p.z_min;
  out.reason = "the joint limit z >= " + Number(p.z_min) +
               " m (Eq. 3.17) cannot be met with the force limit |f| <= " + Number(p.f_max) +
               " N (Eq. 3.18) and over-damping B^2 >= 4mK (Eq. 3.19)";
  if (std::isfinite(best))
    out.reason +=
        ": the lowest point of the motion is at best z = " + Number(out.best_min_position) +
        " m (K = " + Number(best_x[0]) + " N/m, B = " + Number(best_x[1]) + " N*s/m)";
  // Would both limits hold if the system were allowed to oscillate (Eq. 3.19 dropped)?
  for (int i = 1; i <= 400 && !out.feasible_if_oscillating; ++i)
    for (int j = 1; j <= 120; ++j) {
      const double k = 10.0 * box.k_max * i / 400.0, b = box.b_max * j / 120.0;
      const ConstraintMargins c = EvaluateConstraints(p, k, b);
      if (std::min({c.joint_lower, c.joint_upper, c.force_upper, c.force_lower}) >= 0.0) {
        out.feasible_if_oscillating = true;
        out.oscillating_stiffness = k;
        out.oscillating_damping = b;
        break;
      }
    }
  if (out.feasible_if_oscillating)
    out.reason += "; allowing oscillation (without Eq. 3.19) both limits could be met, e.g. K = " +
                  Number(out.oscillating_stiffness) +
                  " N/m, B = " + Number(out.oscillating_damping) + " N*s/m";
}

}  // namespace

void ValidateGainProblem(const GainProblem& p) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  require(std::isfinite(p.mass) && p.mass > 0.0, "the mass must be positive and finite");
  require(std::isfinite(p.v0), "the impact velocity v0 must be finite");
  require(std::isfinite(p.z_min), "the joint limit z_min must be finite");
  require(!std::isnan(p.z_max) && p.z_max > p.z_min, "z_max must be above z_min");
  require(std::isfinite(p.f_max) && p.f_max > 0.0, "the force limit f_max must be positive");
  require(std::isfinite(p.gravity) && p.gravity >= 0.0, "gravity must be non-negative");
}

double ConstraintMargins::Worst() const {
  return std::min({joint_lower, joint_upper, force_upper, force_lower, damping});
}

ConstraintMargins EvaluateConstraints(const GainProblem& p, double stiffness, double damping) {
  const OneDofSystem s = SystemOf(p, stiffness, damping);
  const Extrema z = PositionExtrema(s), f = ForceExtrema(s);
  ConstraintMargins c;
  c.joint_lower = z.min.value - p.z_min;  // Eq. 3.17
  c.joint_upper = HasUpperJointLimit(p) ? p.z_max - z.max.value : kInf;
  c.force_upper = p.f_max - f.max.value;  // Eq. 3.18
  c.force_lower = f.min.value + p.f_max;
  c.damping = damping * damping - 4.0 * p.mass * stiffness;  // Eq. 3.19 (closure)
  return c;
}

bool IsFeasible(const GainProblem& p, double stiffness, double damping) {
  if (!(stiffness >= 0.0) || !(damping >= 0.0)) return false;
  return EvaluateConstraints(p, stiffness, damping).Worst() >= -kFeasibilityTolerance;
}

OneDofSystem SystemOf(const GainProblem& p, double stiffness, double damping) {
  OneDofSystem s;
  s.mass = p.mass;
  s.stiffness = stiffness;
  s.damping = damping;
  s.v0 = p.v0;
  s.gravity = p.gravity;
  return s;
}

SearchBox FeasibleBox(const GainProblem& p) {
  SearchBox box;
  if (p.v0 != 0.0) {
    box.b_max = p.f_max / std::abs(p.v0);  // Eq. 3.15 at t = 0 and Eq. 3.18
  } else {
    const double k_static = p.mass * std::max(p.gravity, 1.0) / std::abs(p.z_min);
    box.b_max = 100.0 * 2.0 * std::sqrt(p.mass * k_static);
  }
  box.k_max = box.b_max * box.b_max / (4.0 * p.mass);  // Eq. 3.19
  return box;
}

std::string Describe(GainConstraint c) {
  switch (c) {
    case GainConstraint::kJointLimit:
      return "joint limit (Eq. 3.17)";
    case GainConstraint::kForceLimit:
      return "force limit (Eq. 3.18)";
    case GainConstraint::kDamping:
      return "over-damping (Eq. 3.19)";
  }
  return "?";
}

GainSolution SolveGains(const GainProblem& p) {
  ValidateGainProblem(p);
  const SearchBox box = FeasibleBox(p);
  GainSolution out;

  NlpDefinition def;  // Eq. 3.20
  def.objective = [](const Vec2& x) { return x[0] * x[0] + x[1] * x[1]; };
  def.gradient = [](const Vec2& x) { return Vec2{2.0 * x[0], 2.0 * x[1]}; };
  def.num_constraints = NumMargins(p, true);
  def.constraints = [&](const Vec2& x, std::vector<double>& g) {
    return MarginVector(p, x, true, g);
  };
  def.lower = {0.0, 0.0};
  def.upper = Bounds(box);

  // Starting points: the best feasible nodes of a coarse grid (ordered by objective), then fixed
  // fractions of the box.
  std::vector<std::pair<double, Vec2>> feasible_nodes;
  for (const Vec2& x : GridNodes(box, 64))
    if (IsFeasible(p, x[0], x[1])) feasible_nodes.push_back({def.objective(x), x});
  std::stable_sort(feasible_nodes.begin(), feasible_nodes.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec2> starts;
  for (size_t i = 0; i < std::min<size_t>(3, feasible_nodes.size()); ++i)
    starts.push_back(feasible_nodes[i * (feasible_nodes.size() - 1) / 4].second);
  for (const Vec2& s : FixedStarts(box)) starts.push_back(s);

  double best = kInf;
  Vec2 best_x{0.0, 0.0};
  auto consider = [&](const Vec2& x) {
    if (IsFeasible(p, x[0], x[1]) && def.objective(x) < best) {
      best = def.objective(x);
      best_x = x;
    }
  };
  if (!feasible_nodes.empty()) consider(feasible_nodes.front().second);  // fallback
  for (const Vec2& s : starts) {
    ++out.starts;
    const RunResult r = RunIpopt(def, s);
    if (r.converged) ++out.converged;
    if (r.finished) consider(r.x);
  }
  if (!std::isfinite(best)) {
    Diagnose(p, box, out);
    return out;
  }
  out.feasible = true;
  out.stiffness = best_x[0];
  out.damping = best_x[1];
  out.objective = best;
  out.margins = EvaluateConstraints(p, best_x[0], best_x[1]);
  return out;
}

}  // namespace ukemi::gains
