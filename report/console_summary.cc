#include "report/console_summary.h"

#include <unistd.h>

#include <cstdlib>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "report/format_value.h"
#include "report/text_table.h"

namespace ukemi {
namespace {

std::string Seconds(const std::optional<double>& t) { return FormatQuantity(t, "s"); }

}  // namespace

std::string FormatConsoleSummary(const RunReport& r, bool unicode) {
  std::string out = fmt::format("{} ({}, strategy {})\n", r.scenario, r.file, r.strategy);
  if (!r.input_error.empty()) return out + "  invalid input\n";
  TextTable table;
  for (const ExpectationResult& e : r.expectations) {
    const char* mark = e.passed ? (unicode ? "\u2713" : "PASS") : (unicode ? "\u2717" : "FAIL");
    table.AddRow({mark, e.text, FormatMeasured(e), FormatLimit(e), fmt::format("line {}", e.line)});
  }
  out += table.Format("  ");
  const Metrics& m = r.metrics;
  TextTable metrics;
  metrics.AddRow({"IMU peak", FormatQuantity(m.imu_peak_mps2, "m/s^2")});
  metrics.AddRow({"joint limit hits",
                  m.joints_at_limit.empty()
                      ? std::string("0")
                      : fmt::format("{} ({})", m.joint_limit_hits, fmt::join(m.joints_at_limit, ", "))});
  metrics.AddRow({"max torque ratio", FormatQuantity(m.max_torque_ratio, "")});
  metrics.AddRow({"first impact",
                  m.first_impact_s ? fmt::format("{} on {}", Seconds(m.first_impact_s),
                                                 fmt::join(m.first_impact_bodies, ", "))
                                   : std::string("-")});
  metrics.AddRow({"fall detected", Seconds(m.fall_detected_s)});
  metrics.AddRow({"at rest from", Seconds(m.rest_time_s)});
  if (!m.fall_type.empty()) metrics.AddRow({"fall type", m.fall_type});
  if (m.min_singularity_angle_deg)
    metrics.AddRow({"singularity angle", fmt::format("{:.3g} deg at the impact", *m.min_singularity_angle_deg)});
  for (const Metrics::Landing& l : m.landings)
    metrics.AddRow({"landing " + l.limb,
                    l.distance_m ? fmt::format("{} BIP ({:.2f}, {:.2f}, {:.2f}), landed {:.3f} m from it", l.surface,
                                               l.bip.x(), l.bip.y(), l.bip.z(), *l.distance_m)
                                 : fmt::format("{} BIP ({:.2f}, {:.2f}, {:.2f}), did not land", l.surface, l.bip.x(),
                                               l.bip.y(), l.bip.z())});
  if (m.control_tick_ms_median)
    metrics.AddRow({"controller tick", fmt::format("median {} ms, max {} ms (falling phase)",
                                                   FormatQuantity(m.control_tick_ms_median, ""),
                                                   FormatQuantity(m.control_tick_ms_max, ""))});
  if (!m.qp_backend.empty())
    metrics.AddRow({"QP", fmt::format("{} solves ({}), {} failed, median {} ms, max {} ms", m.qp_solves,
                                      m.qp_backend, m.qp_failures, FormatQuantity(m.qp_solve_ms_median, ""),
                                      FormatQuantity(m.qp_solve_ms_max, ""))});
  metrics.AddRow({"simulated", fmt::format("{:.4g} s in {:.3g} s wall ({}x real time)", r.sim_time_s,
                                           r.wall_time_s, FormatQuantity(m.realtime_factor, ""))});
  out += metrics.Format("  ");
  for (const std::string& note : r.notes) out += fmt::format("  note: {}\n", note);
  size_t failed = 0;
  for (const ExpectationResult& e : r.expectations) failed += e.passed ? 0 : 1;
  if (!r.complete)
    out += fmt::format("  INCOMPLETE: {}\n", r.failure.empty() ? "run stopped" : r.failure);
  else if (failed > 0)
    out += fmt::format("  FAILED: {} of {} expectations\n", failed, r.expectations.size());
  else
    out += fmt::format("  PASSED: {} expectations\n", r.expectations.size());
  return out;
}

bool StdoutIsUtf8Terminal() {
  if (!::isatty(STDOUT_FILENO)) return false;
  for (const char* var : {"LC_ALL", "LC_CTYPE", "LANG"}) {
    const char* value = std::getenv(var);
    if (value == nullptr || *value == '\0') continue;
    const std::string v(value);
    return v.find("UTF-8") != std::string::npos || v.find("utf8") != std::string::npos ||
           v.find("UTF8") != std::string::npos || v.find("utf-8") != std::string::npos;
  }
  return false;
}

}  // namespace ukemi
