#include "tests/controller/qp/ipopt_reference.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <limits>
#include <vector>

namespace ukemi::qp::testing {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt's "infinite" bound (nlp_lower_bound_inf / nlp_upper_bound_inf default to ∓1e19).
constexpr double kIpoptInf = 2e19;

double Clip(double v) {
  if (v == std::numeric_limits<double>::infinity()) return kIpoptInf;
  if (v == -std::numeric_limits<double>::infinity()) return -kIpoptInf;
  return v;
}

// min ½xᵀHx + gᵀx, g(x) = [A_eq; C] x with bounds [b_eq, b_eq] and [c_lower, c_upper].
class QpNlp : public Ipopt::TNLP {
 public:
  QpNlp(const QpProblem& p, IpoptReference* out) : p_(p), out_(out) {
    // All rows with their sides; an exact copy of an earlier row (same sides) is left out:
    // Ipopt 3.11 stalls at "acceptable" on duplicated equality rows (a rank-deficient
    // Jacobian), and a copy changes neither the feasible set nor the optimum.
    const Eigen::Index m_eq = p.A_eq.rows(), rows = m_eq + p.C.rows();
    std::vector<Eigen::Index> kept;
    const auto row = [&](Eigen::Index i) -> Eigen::RowVectorXd {
      return i < m_eq ? Eigen::RowVectorXd(p.A_eq.row(i)) : Eigen::RowVectorXd(p.C.row(i - m_eq));
    };
    const auto lower = [&](Eigen::Index i) { return i < m_eq ? p.b_eq[i] : p.c_lower[i - m_eq]; };
    const auto upper = [&](Eigen::Index i) { return i < m_eq ? p.b_eq[i] : p.c_upper[i - m_eq]; };
    for (Eigen::Index i = 0; i < rows; ++i) {
      bool duplicate = false;
      for (Eigen::Index k : kept) {
        duplicate = duplicate || (row(k) == row(i) && lower(k) == lower(i) && upper(k) == upper(i));
      }
      if (!duplicate) kept.push_back(i);
    }
    a_.resize(static_cast<Eigen::Index>(kept.size()), p.num_variables());
    g_l_.resize(a_.rows());
    g_u_.resize(a_.rows());
    for (Eigen::Index k = 0; k < a_.rows(); ++k) {
      a_.row(k) = row(kept[k]);
      g_l_[k] = Clip(lower(kept[k]));
      g_u_[k] = Clip(upper(kept[k]));
    }
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = static_cast<Index>(p_.num_variables());
    m = static_cast<Index>(a_.rows());
    nnz_jac_g = m * n;
    nnz_h_lag = n * (n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index j = 0; j < n; ++j) {
      x_l[j] = p_.x_lower.size() ? Clip(p_.x_lower[j]) : -kIpoptInf;
      x_u[j] = p_.x_upper.size() ? Clip(p_.x_upper[j]) : kIpoptInf;
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = g_l_[i];
      g_u[i] = g_u_[i];
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    if (init_x) {
      for (Index j = 0; j < n; ++j) x[j] = 0;
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    obj_value = 0.5 * v.dot(p_.H * v) + p_.g.dot(v);
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    Eigen::Map<Eigen::VectorXd>(grad_f, n) = p_.H * v + p_.g;
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    if (m == 0) return true;
    Eigen::Map<Eigen::VectorXd>(g, m) = a_ * Eigen::Map<const Eigen::VectorXd>(x, n);
    return true;
  }

  bool eval_jac_g(Index n, const Number*, bool, Index m, Index, Index* i_row, Index* j_col,
                  Number* values) override {
    Index k = 0;
    for (Index i = 0; i < m; ++i) {
      for (Index j = 0; j < n; ++j, ++k) {
        if (values) {
          values[k] = a_(i, j);
        } else {
          i_row[k] = i;
          j_col[k] = j;
        }
      }
    }
    return true;
  }

  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* i_row, Index* j_col, Number* values) override {
    Index k = 0;
    for (Index i = 0; i < n; ++i) {
      for (Index j = 0; j <= i; ++j, ++k) {
        if (values) {
          values[k] = obj_factor * p_.H(i, j);
        } else {
          i_row[k] = i;
          j_col[k] = j;
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    out_->x = Eigen::Map<const Eigen::VectorXd>(x, n);
    out_->objective = obj_value;
  }

 private:
  const QpProblem& p_;
  IpoptReference* out_;
  Eigen::MatrixXd a_;
  Eigen::VectorXd g_l_, g_u_;
};

}  // namespace

IpoptReference SolveWithIpopt(const QpProblem& problem) {
  IpoptReference out;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");  // No banner.
  app->Options()->SetNumericValue("tol", 1e-12);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-11);
  app->Options()->SetNumericValue("dual_inf_tol", 1e-10);
  app->Options()->SetNumericValue("compl_inf_tol", 1e-11);
  app->Options()->SetNumericValue("bound_relax_factor", 0);
  app->Options()->SetStringValue("honor_original_bounds", "yes");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetIntegerValue("max_iter", 3000);
  if (app->Initialize() != Ipopt::Solve_Succeeded) return out;
  Ipopt::SmartPtr<Ipopt::TNLP> nlp = new QpNlp(problem, &out);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  out.status = static_cast<int>(status);
  out.solved = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  return out;
}

}  // namespace ukemi::qp::testing
