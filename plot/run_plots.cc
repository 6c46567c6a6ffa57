#include "plot/run_plots.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>

#include "plot/plot.h"

namespace ukemi {
namespace {

namespace fs = std::filesystem;

/// Series colours (matplotlib's tab10 without its red, kept for the limits).
constexpr std::array<Rgb, 9> kPalette = {{{31, 119, 180},
                                          {255, 127, 14},
                                          {44, 160, 44},
                                          {148, 103, 189},
                                          {140, 86, 75},
                                          {227, 119, 194},
                                          {127, 127, 127},
                                          {188, 189, 34},
                                          {23, 190, 207}}};
constexpr Rgb kLimitColor{200, 0, 0};

Rgb PaletteColor(size_t k) { return kPalette[k % kPalette.size()]; }

/// Samples with a full joint row in `series`.
size_t JointSamples(const Recording& rec, const std::vector<double>& series) {
  const size_t nj = rec.nj();
  return nj == 0 ? 0 : std::min(rec.num_samples(), series.size() / nj);
}

plot::Series JointSeries(const Recording& rec, const std::vector<double>& series, size_t j,
                         const std::string& name, Rgb color) {
  plot::Series s;
  s.name = name;
  s.color = color;
  const size_t n = JointSamples(rec, series);
  s.x.assign(rec.t.begin(), rec.t.begin() + static_cast<long>(n));
  s.y.reserve(n);
  for (size_t k = 0; k < n; ++k) s.y.push_back(rec.Joint(series, k, j));
  return s;
}

/// A series of f(v) over the samples of a per-sample vector series.
template <typename F>
plot::Series VectorSeries(const Recording& rec, const std::vector<Eigen::Vector3d>& values,
                          const std::string& name, Rgb color, F f) {
  plot::Series s;
  s.name = name;
  s.color = color;
  const size_t n = std::min(rec.num_samples(), values.size());
  s.x.assign(rec.t.begin(), rec.t.begin() + static_cast<long>(n));
  s.y.reserve(n);
  for (size_t k = 0; k < n; ++k) s.y.push_back(f(values[k]));
  return s;
}

/// A controller series (ControllerLog) by name over its tick times; empty when absent.
plot::Series ControllerSeries(const Recording& rec, const std::string& column,
                              const std::string& name, Rgb color) {
  plot::Series s;
  s.name = name;
  s.color = color;
  const ControllerLog& log = rec.controller;
  const int k = log.Series(column);
  const size_t w = log.series_names.size();
  if (k < 0 || w == 0) return s;
  const size_t n = std::min(log.tick_t.size(), log.values.size() / w);
  s.x.assign(log.tick_t.begin(), log.tick_t.begin() + static_cast<long>(n));
  s.y.reserve(n);
  for (size_t i = 0; i < n; ++i) s.y.push_back(log.values[i * w + static_cast<size_t>(k)]);
  return s;
}

plot::Plot TimePlot(const std::string& title, const std::string& y_label) {
  plot::Plot p;
  p.width = kRunPlotWidth;
  p.height = kRunPlotHeight;
  p.title = title;
  p.x.label = "t [s]";
  p.y.label = y_label;
  return p;
}

const JointDescription* FindJointDescription(const RobotDescription* robot,
                                             const std::string& name) {
  if (robot == nullptr) return nullptr;
  const int body = robot->FindJoint(name);
  if (body < 0 || static_cast<size_t>(body) >= robot->bodies.size()) return nullptr;
  return &robot->bodies[static_cast<size_t>(body)].joint;
}

bool IsPrismatic(const JointDescription* d) {
  return d != nullptr && d->type == JointType::kPrismatic;
}

void AddPositionLimits(plot::Plot& p, const JointDescription* d) {
  if (d == nullptr || !d->has_limits) return;
  p.lines.push_back({"lower limit", d->lower, kLimitColor, true, 1});
  p.lines.push_back({"upper limit", d->upper, kLimitColor, true, 1});
}

std::optional<size_t> JointIndex(const Recording& rec, const std::string& name) {
  for (size_t j = 0; j < rec.joint_names.size(); ++j)
    if (rec.joint_names[j] == name) return j;
  return std::nullopt;
}

/// Writes `p` as dir/name and records the name.
void Write(const fs::path& dir, const std::string& name, const plot::Plot& p,
           std::vector<std::string>& written) {
  plot::WritePng((dir / name).string(), p);
  written.push_back(name);
}

}  // namespace

std::vector<size_t> LargestExcursionJoints(const Recording& recording, size_t n) {
  const size_t nj = recording.nj();
  const size_t samples = JointSamples(recording, recording.q);
  std::vector<double> excursion(nj, 0.0);
  for (size_t j = 0; j < nj; ++j) {
    double lo = 0, hi = 0;
    bool seen = false;
    for (size_t k = 0; k < samples; ++k) {
      const double q = recording.Joint(recording.q, k, j);
      if (!std::isfinite(q)) continue;  // A sample that is not a number moves nothing.
      lo = seen ? std::min(lo, q) : q;
      hi = seen ? std::max(hi, q) : q;
      seen = true;
    }
    excursion[j] = hi - lo;
  }
  std::vector<size_t> order(nj);
  for (size_t j = 0; j < nj; ++j) order[j] = j;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return excursion[a] > excursion[b]; });
  if (order.size() > n) order.resize(n);
  std::sort(order.begin(), order.end());
  return order;
}

std::vector<size_t> PlottedJoints(const Recording& recording, const JointRoles& roles) {
  if (!roles.known()) return LargestExcursionJoints(recording, kFallbackPlottedJoints);
  std::vector<size_t> joints;
  for (size_t j = 0; j < recording.joint_names.size(); ++j)
    if (std::find(roles.plotted.begin(), roles.plotted.end(), recording.joint_names[j]) !=
        roles.plotted.end())
      joints.push_back(j);
  return joints;
}

std::optional<size_t> KneeJoint(const Recording& recording, const JointRoles& roles) {
  for (int side : {1, 0})
    if (!roles.knee[side].empty())
      if (const std::optional<size_t> j = JointIndex(recording, roles.knee[side])) return j;
  return std::nullopt;
}

std::string FileNamePart(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  return out.empty() ? "_" : out;
}

std::vector<std::string> WriteRunPlots(const std::string& dir, const Recording& rec,
                                       const RobotDescription& robot, const JointRoles& roles) {
  const fs::path folder(dir);
  std::vector<std::string> written;

  plot::Plot imu = TimePlot("IMU specific force", "f [m/s^2]");
  imu.series.push_back(VectorSeries(rec, rec.imu_specific_force, "norm", PaletteColor(0),
                                    [](const Eigen::Vector3d& v) { return v.norm(); }));
  imu.series.push_back(VectorSeries(rec, rec.imu_specific_force, "z", PaletteColor(1),
                                    [](const Eigen::Vector3d& v) { return v.z(); }));
  Write(folder, "plot_imu.png", imu, written);

  plot::Plot com = TimePlot("CoM speed", "v [m/s]");
  com.series.push_back(VectorSeries(rec, rec.com_velocity, "CoM speed", PaletteColor(0),
                                    [](const Eigen::Vector3d& v) { return v.norm(); }));
  com.legend = false;
  Write(folder, "plot_com_speed.png", com, written);

  const std::vector<size_t> joints = PlottedJoints(rec, roles);
  for (size_t j : joints) {
    const std::string& name = rec.joint_names[j];
    const JointDescription* d = FindJointDescription(&robot, name);
    const bool prismatic = IsPrismatic(d);
    plot::Plot q = TimePlot(name + " position", prismatic ? "q [m]" : "q [rad]");
    AddPositionLimits(q, d);
    q.series.push_back(JointSeries(rec, rec.q, j, "q", PaletteColor(0)));
    Write(folder, "plot_q_" + FileNamePart(name) + ".png", q, written);

    plot::Plot tau = TimePlot(name + " torque", prismatic ? "f [N]" : "tau [N*m]");
    const double effort = j < rec.joint_effort.size() ? rec.joint_effort[j] : 0.0;
    if (effort > 0) {
      tau.lines.push_back({"-limit", -effort, kLimitColor, true, 1});
      tau.lines.push_back({"+limit", effort, kLimitColor, true, 1});
    }
    tau.series.push_back(JointSeries(rec, rec.tau, j, "tau", PaletteColor(0)));
    Write(folder, "plot_tau_" + FileNamePart(name) + ".png", tau, written);
  }

  plot::Plot k = TimePlot("Stiffness K", "K [N*m/rad]");
  plot::Plot b = TimePlot("Damping B", "B [N*m*s/rad]");
  for (size_t i = 0; i < joints.size(); ++i) {
    k.series.push_back(
        JointSeries(rec, rec.K, joints[i], rec.joint_names[joints[i]], PaletteColor(i)));
    b.series.push_back(
        JointSeries(rec, rec.B, joints[i], rec.joint_names[joints[i]], PaletteColor(i)));
  }
  Write(folder, "plot_K.png", k, written);
  Write(folder, "plot_B.png", b, written);

  // The gains' path in the K–B plane (thesis Fig. 3.12), one series per joint.
  plot::Plot kb;
  kb.title = "K-B trajectory";
  kb.x.label = "K [N*m/rad]";
  kb.y.label = "B [N*m*s/rad]";
  for (size_t i = 0; i < joints.size(); ++i) {
    plot::Series s =
        JointSeries(rec, rec.B, joints[i], rec.joint_names[joints[i]], PaletteColor(i));
    s.x = JointSeries(rec, rec.K, joints[i], "", PaletteColor(i)).y;
    kb.series.push_back(std::move(s));
  }
  Write(folder, "plot_KB.png", kb, written);

  // adaptive_mpc's preview (thesis Fig. 4.4–4.5): the linear momentum M ṡ and the gravity
  // force M g with their split per contact (M ṡ⁰_c, M g_c of the plan), one plot per axis.
  if (rec.controller.Series("momentum_x") >= 0) {
    const char* limbs[] = {"left_hand", "right_hand", "left_foot", "right_foot"};
    for (const char* what : {"momentum", "gravity"})
      for (const char* axis : {"x", "y", "z"}) {
        const bool momentum = std::string(what) == "momentum";
        plot::Plot p = TimePlot(
            std::string(momentum ? "Linear momentum" : "Gravity force") + " and its split, " + axis,
            momentum ? "p [N*s]" : "f [N]");
        p.series.push_back(ControllerSeries(rec, std::string(what) + "_" + axis,
                                            momentum ? "total" : "M g", Rgb{{0, 0, 0}}));
        for (size_t c = 0; c < 4; ++c)
          p.series.push_back(ControllerSeries(rec, std::string(what) + "_" + limbs[c] + "_" + axis,
                                              limbs[c], PaletteColor(c)));
        Write(folder, std::string("plot_") + what + "_" + axis + ".png", p, written);
      }
  }
  return written;
}

std::vector<std::string> WriteComparePlots(const std::string& dir,
                                           const std::vector<StrategyRecording>& runs) {
  const fs::path folder(dir);
  std::vector<std::string> written;

  // The knee angle of every run, with the limits of the first run that has that knee. Without
  // a knee in any run's roles, the joint that moved most in the first run stands in for it.
  const JointRoles none;
  bool any_knee = false;
  for (const StrategyRecording& run : runs)
    any_knee = any_knee || (run.recording != nullptr &&
                            KneeJoint(*run.recording, run.roles ? *run.roles : none).has_value());
  std::string stand_in;
  for (const StrategyRecording& run : runs) {
    if (any_knee || run.recording == nullptr) continue;
    const std::vector<size_t> most = LargestExcursionJoints(*run.recording, 1);
    if (!most.empty()) stand_in = run.recording->joint_names[most.front()];
    break;
  }
  plot::Plot knee = TimePlot("", "q [rad]");
  const JointDescription* knee_limits = nullptr;
  std::string knee_name;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].recording == nullptr) continue;
    const Recording& rec = *runs[i].recording;
    const std::optional<size_t> j = any_knee ? KneeJoint(rec, runs[i].roles ? *runs[i].roles : none)
                                             : JointIndex(rec, stand_in);
    if (!j) continue;
    if (knee_name.empty()) {
      knee_name = rec.joint_names[*j];
      knee_limits = FindJointDescription(runs[i].robot, knee_name);
    }
    knee.series.push_back(JointSeries(rec, rec.q, *j, runs[i].strategy, PaletteColor(i)));
  }
  if (!knee.series.empty()) {
    knee.title = knee_name + (any_knee ? " angle" : " angle (largest excursion; no knee known)");
    if (IsPrismatic(knee_limits)) knee.y.label = "q [m]";
    AddPositionLimits(knee, knee_limits);
    Write(folder, "plot_knee.png", knee, written);
  }

  plot::Plot imu_z = TimePlot("IMU specific force z", "f_z [m/s^2]");
  for (size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].recording == nullptr) continue;
    const Recording& rec = *runs[i].recording;
    imu_z.series.push_back(VectorSeries(rec, rec.imu_specific_force, runs[i].strategy,
                                        PaletteColor(i),
                                        [](const Eigen::Vector3d& v) { return v.z(); }));
  }
  if (!imu_z.series.empty()) Write(folder, "plot_imu_z.png", imu_z, written);

  // K, B, tau of the right leg's joints under `adaptive`.
  for (const StrategyRecording& run : runs) {
    if (run.strategy != "adaptive" || run.recording == nullptr) continue;
    const Recording& rec = *run.recording;
    std::vector<std::string> leg;
    if (run.roles != nullptr && run.roles->known()) {
      leg = run.roles->leg;
    } else {
      for (size_t j : LargestExcursionJoints(rec, 3)) leg.push_back(rec.joint_names[j]);
    }
    plot::Plot k = TimePlot("adaptive: stiffness K", "K [N*m/rad]");
    plot::Plot b = TimePlot("adaptive: damping B", "B [N*m*s/rad]");
    plot::Plot tau = TimePlot("adaptive: torque", "tau [N*m]");
    size_t color = 0;
    for (const std::string& name : leg) {
      const std::optional<size_t> j = JointIndex(rec, name);
      if (!j) continue;
      k.series.push_back(JointSeries(rec, rec.K, *j, name, PaletteColor(color)));
      b.series.push_back(JointSeries(rec, rec.B, *j, name, PaletteColor(color)));
      tau.series.push_back(JointSeries(rec, rec.tau, *j, name, PaletteColor(color)));
      const double effort = *j < rec.joint_effort.size() ? rec.joint_effort[*j] : 0.0;
      if (effort > 0) {
        // The limits in the joint's colour, unnamed (the legend lists the joint once).
        tau.lines.push_back({"", -effort, PaletteColor(color), true, 1});
        tau.lines.push_back({"", effort, PaletteColor(color), true, 1});
      }
      ++color;
    }
    if (k.series.empty()) break;
    Write(folder, "plot_adaptive_K.png", k, written);
    Write(folder, "plot_adaptive_B.png", b, written);
    Write(folder, "plot_adaptive_tau.png", tau, written);
    break;
  }
  return written;
}

}  // namespace ukemi
