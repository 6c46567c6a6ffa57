#include "ukemi/gains1d.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <stdexcept>

#include "controller/gains/one_dof.h"
#include "controller/gains/one_dof_nlp.h"
#include "plot/plot.h"

namespace ukemi {

namespace {

/// Fig. 3.7: the K–B plane, shaded where each constraint is violated, the critical-damping
/// curve B = 2√(mK) (Eq. 3.19's boundary), the joint and force limits' boundaries as the edges of
/// their regions, and the optimum when there is one.
plot::Plot KbPlane(const gains::GainProblem& p, const gains::GainSolution& s) {
  const gains::SearchBox box = gains::FeasibleBox(p);
  plot::Plot fig;
  fig.width = 800;
  fig.height = 600;
  fig.title = fmt::format("gains1d: m = {:g} kg, v0 = {:g} m/s, zmin = {:g} m, fmax = {:g} N",
                          p.mass, p.v0, p.z_min, p.f_max);
  fig.x = {"K [N/m]", 0.0, 1.4 * box.k_max};
  fig.y = {"B [N*s/m]", 0.0, 2.0 * box.b_max};
  // The regions share one evaluation per pixel (Render tests every region at a pixel in turn).
  struct Cache {
    double k = std::nan(""), b = std::nan("");
    gains::ConstraintMargins m;
  };
  auto cache = std::make_shared<Cache>();
  auto margins = [cache, p](double k, double b) -> const gains::ConstraintMargins& {
    if (k != cache->k || b != cache->b) {
      cache->k = k;
      cache->b = b;
      cache->m = gains::EvaluateConstraints(p, std::max(k, 0.0), std::max(b, 0.0));
    }
    return cache->m;
  };
  const double tol = -gains::kFeasibilityTolerance;
  fig.regions.push_back({"joint limit violated (Eq. 3.17)",
                         [margins, tol](double k, double b) {
                           const auto& m = margins(k, b);
                           return std::min(m.joint_lower, m.joint_upper) < tol;
                         },
                         Rgb{255, 140, 30}, 0.45});
  fig.regions.push_back({"force limit violated (Eq. 3.18)",
                         [margins, tol](double k, double b) {
                           const auto& m = margins(k, b);
                           return std::min(m.force_upper, m.force_lower) < tol;
                         },
                         Rgb{40, 170, 70}, 0.40});
  fig.regions.push_back({"oscillating, B^2 < 4mK (Eq. 3.19)",
                         [margins, tol](double k, double b) { return margins(k, b).damping < tol; },
                         Rgb{50, 100, 230}, 0.30});
  plot::Series critical;
  critical.name = "B = 2 sqrt(mK)";
  critical.color = {20, 50, 170};
  for (int i = 0; i <= 400; ++i) {
    const double k = fig.x.max * i / 400.0;
    critical.x.push_back(k);
    critical.y.push_back(2.0 * std::sqrt(p.mass * k));
  }
  fig.series.push_back(critical);
  const auto marker = [&fig](std::string name, double k, double b, Rgb color) {
    plot::Series m;
    m.name = std::move(name);
    m.x = {k};
    m.y = {b};
    m.color = color;
    m.style = plot::Series::Style::kMarkers;
    m.thickness = 9;
    fig.series.push_back(std::move(m));
  };
  if (s.feasible) {
    marker(fmt::format("optimum K = {:.4g}, B = {:.4g}", s.stiffness, s.damping), s.stiffness,
           s.damping, {220, 0, 0});
  } else if (s.unmet == gains::GainConstraint::kJointLimit && s.best_stiffness > 0.0) {
    // Where the motion stays highest under Eq. 3.18-3.19.
    marker(fmt::format("best: lowest z = {:.3g} m", s.best_min_position), s.best_stiffness,
           s.best_damping, {90, 90, 90});
  }
  return fig;
}

/// K, B and the motion they give (the lowest position, the largest force, the damping margin).
std::string FormatSolution(const gains::GainProblem& p, const gains::GainSolution& s) {
  const gains::OneDofSystem sys = gains::SystemOf(p, s.stiffness, s.damping);
  const gains::Extrema z = gains::PositionExtrema(sys), f = gains::ForceExtrema(sys);
  auto at = [](double t) {
    return std::isinf(t) ? std::string("t -> inf") : fmt::format("t = {:.4g} s", t);
  };
  std::string out;
  out += fmt::format("K = {:.6g} N/m\n", s.stiffness);
  out += fmt::format("B = {:.6g} N*s/m\n", s.damping);
  out += fmt::format("lowest position  z = {:.6g} m at {} (limit {:g} m, Eq. 3.17)\n", z.min.value,
                     at(z.min.time), p.z_min);
  out += fmt::format("largest force    |f| = {:.6g} N at {} (limit {:g} N, Eq. 3.18)\n",
                     std::max(f.max.value, -f.min.value),
                     at(f.max.value >= -f.min.value ? f.max.time : f.min.time), p.f_max);
  out += fmt::format("damping          B^2 - 4mK = {:.6g} N^2*s^2/m^2 (Eq. 3.19)\n",
                     s.margins.damping);
  return out;
}

}  // namespace

Gains1dResult SolveGains1d(const Gains1dProblem& problem) {
  Gains1dResult result;
  gains::GainProblem p;
  p.mass = problem.mass_kg;
  p.v0 = problem.v0_mps;
  p.z_min = problem.z_min_m;
  p.z_max = problem.z_max_m;
  p.f_max = problem.f_max_N;
  try {
    gains::ValidateGainProblem(p);
  } catch (const std::invalid_argument& e) {
    result.code = ExitCode::kInvalidInput;
    result.error = e.what();
    return result;
  }
  gains::GainSolution s;
  try {
    s = gains::SolveGains(p);
  } catch (const std::exception& e) {
    result.code = ExitCode::kRuntimeFailure;
    result.error = e.what();
    return result;
  }
  result.feasible = s.feasible;
  result.stiffness_N_per_m = s.stiffness;
  result.damping_Ns_per_m = s.damping;
  result.report =
      s.feasible ? FormatSolution(p, s) : fmt::format("no feasible (K, B): {}\n", s.reason);
  result.code = s.feasible ? ExitCode::kOk : ExitCode::kExpectationFailed;
  if (!problem.plot_path.empty()) {
    try {
      plot::WritePng(problem.plot_path, KbPlane(p, s));
      result.plot_written = problem.plot_path;
    } catch (const std::exception& e) {
      result.code = ExitCode::kRuntimeFailure;
      result.error = "cannot write " + problem.plot_path + ": " + e.what();
    }
  }
  return result;
}

}  // namespace ukemi
