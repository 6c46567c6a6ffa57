#include "controller/robot/servo_gains.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "controller/gains/servo_bounds.h"
#include "engine/robot/kinematic_tree.h"

namespace ukemi::fall {

ServoGainDraft DraftServoGains(const RobotDescription& robot,
                               const std::map<std::string, double>& posture,
                               const FallRobotDraft& roles, const StandingPosture& standing,
                               const ServoGainOptions& opt) {
  const KinematicTree t(robot, posture);
  const int n = static_cast<int>(t.size());
  std::map<std::string, double> leg_holding;
  for (const HoldingTorque& h : standing.holding) leg_holding[h.joint] = std::abs(h.torque);
  // The feet are the draft's (its left_foot and right_foot limbs); the soles their lowest point.
  double sole = std::numeric_limits<double>::infinity();
  std::vector<int> feet;
  for (const DraftLimb& l : roles.limbs)
    if (l.name == "left_foot" || l.name == "right_foot") {
      feet.push_back(robot.FindBody(l.frame));
      sole = std::min(sole, t.Lowest(feet.back()));
    }
  const auto stance = [&](int b) {
    for (int f : feet)
      if (t.IsAncestor(b, f)) return true;
    return false;
  };
  const double T = opt.period;
  ServoGainDraft out;
  std::map<int, size_t> index;  // body → gains entry
  for (int b = 0; b < n; ++b) {
    if (!t.Movable(b)) continue;
    const JointDescription& j = t.body(b).joint;
    const bool revolute = t.Revolute(b);
    DraftGain g;
    g.joint = j.name;
    g.armature = j.armature;
    // H_jj: the bodies beyond the joint moving about (or along) its axis, every other joint
    // locked, plus the motor's reflected inertia (docs/engine.md, joint armature).
    g.inertia = t.AxisInertia(b, true) + j.armature;
    g.bound_inertia =
        stance(b) ? std::max(g.inertia, t.AxisInertia(b, false) + j.armature) : g.inertia;
    if (auto it = leg_holding.find(j.name); it != leg_holding.end()) {
      g.holding = it->second;
    } else {
      // The weight of the bodies beyond the joint.
      Eigen::Vector3d moment = Eigen::Vector3d::Zero();
      double beyond = 0;
      for (int d = b; d < n; ++d) {
        if (!t.IsAncestor(b, d)) continue;
        const Eigen::Vector3d r = t.X_WB(d) * t.body(d).com - t.Origin(b);
        moment += r.cross(Eigen::Vector3d(0, 0, -t.body(d).mass * opt.gravity));
        beyond += t.body(d).mass;
      }
      g.holding = revolute ? std::abs(t.Axis(b).dot(moment))
                           : std::abs(t.Axis(b).z()) * beyond * opt.gravity;
    }
    const double effort = j.effort > 0 ? j.effort : 100.0;  // The engine's default (world.cc).
    const double k_load = g.holding / opt.sag, k_effort = effort / opt.full_effort_error;
    g.K = std::max(k_load, k_effort);
    g.rule = k_load > k_effort ? "load" : "effort";
    index[b] = out.gains.size();
    out.gains.push_back(g);
  }

  // The legs' series stiffness in pitch against gravity's toppling stiffness m·g·h.
  const double mass = robot.TotalMass();
  const double h = t.CenterOfMass().z() - sole;
  const double needed = opt.sway * mass * opt.gravity * h / std::max<size_t>(feet.size(), 1);
  for (int f : feet) {
    std::vector<size_t> pitch;
    double compliance = 0;
    for (int b = f; b >= 0; b = t.body(b).parent)
      if (index.count(b) && t.Revolute(b) && std::abs(t.Axis(b).y()) >= 0.7) {
        pitch.push_back(index[b]);
        compliance += 1.0 / out.gains[index[b]].K;
      }
    if (pitch.empty() || compliance <= 0) continue;
    const double series = 1.0 / compliance;
    if (series >= needed) continue;
    const double scale = needed / series;
    for (size_t i : pitch) {
      out.gains[i].K *= scale;
      out.gains[i].rule = "sway";
    }
    out.notes.push_back(fmt::format(
        "servo gains: {} leg's pitch joints ({}) stiffened x{:.3g}: in series {:.4g} N*m/rad, "
        "below {:g} x m*g*h / {} = {:.4g} (m = {:.1f} kg, h = {:.3f} m)",
        t.body(f).name, pitch.size(), scale, series, opt.sway, feet.size(), needed, mass, h));
  }

  int counts[4] = {0, 0, 0, 0};  // load, effort, sway, stability
  for (DraftGain& g : out.gains) {
    const double k_stable = gains::StablePdBounds(g.bound_inertia, T, opt.stability).K;
    if (g.K > k_stable) {
      const double wanted = g.K;
      g.K = k_stable;
      g.rule = "stability";
      if (g.holding / g.K > opt.sag)
        out.notes.push_back(fmt::format(
            "{}: K = {:.4g} (not {:.4g}) is what its inertia {:.3g} (armature {:.3g}) keeps stable "
            "sampled every {:g} ms; holding {:.3g} it sags {:.3f} standing, more than {:g}: give "
            "it armature (rotor_inertia.txt, the SRDF's <rotor_params>)",
            g.joint, g.K, wanted, g.bound_inertia, g.armature, 1e3 * T, g.holding, g.holding / g.K,
            opt.sag));
    }
    g.B = 2.0 * std::sqrt(g.K * g.inertia);  // Critical damping of the joint's own inertia.
    counts[g.rule == "load" ? 0 : g.rule == "effort" ? 1 : g.rule == "sway" ? 2 : 3]++;
  }
  out.notes.insert(out.notes.begin(),
                   fmt::format("servo gains: {} joints; K from the standing load (sag <= {:g}) "
                               "on {}, from the effort (full effort at {:g}) on {}, from the "
                               "legs' sway on {}, bounded by a PD sampled every {:g} ms on {}; "
                               "B critical on each joint's inertia with armature",
                               out.gains.size(), opt.sag, counts[0], opt.full_effort_error,
                               counts[1], counts[2], 1e3 * T, counts[3]));
  return out;
}

}  // namespace ukemi::fall
