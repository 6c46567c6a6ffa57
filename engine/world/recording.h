#pragma once
// What a run recorded, sampled every SimulationSettings::record_period_s (and at the end):
// the time series behind timeseries.csv, the expectations and the metrics. Plain data.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/robot/robot_description.h"

namespace ukemi {

/// One contact of a joint with its mechanical stop (a "joint limit hit").
struct StopHit {
  std::string joint;
  double time_s = 0;   ///< First sample at which the joint was at or past the stop.
  double depth = 0;    ///< Largest penetration past the limit during this contact [rad or m].
  bool upper = false;  ///< Which stop.
};

/// One active contact between a robot body and a surface at one sample.
struct ContactSample {
  int contact_body = -1;  ///< Index in Recording::contact_bodies.
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();   ///< Contact point [m].
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ(); ///< Surface normal, toward the robot.
  double normal_force = 0;                             ///< [N]
};

/// The first time a body touched a surface.
struct FirstContact {
  std::string body;
  std::string surface;
  double time_s = 0;
  bool at_start = false;  ///< Already touching at t = 0 (e.g. the soles of a standing robot).
};

/// What the controller reports about its run (ControlHook::Finish): per-tick series, QP
/// statistics, events, and the landing choices and singularity angles of the fall controller.
struct ControllerLog {
  std::vector<std::string> series_names;  ///< Columns of `values`.
  std::vector<double> tick_t;             ///< Control tick times [s].
  std::vector<double> values;             ///< [tick * series_names.size() + k].
  struct Event {
    double time_s = 0;
    std::string what;
  };
  std::vector<Event> events;  ///< E.g. "qp infeasible (goldfarb_idnani): command kept".
  long long qp_solves = 0;
  long long qp_failures = 0;  ///< Solves that did not return an optimum (command kept).
  /// Infeasible solves that an optimum with the no-sliding rows as a cost replaced (not
  /// failures; `controller … contacts relax on`).
  long long qp_relaxed = 0;
  std::vector<double> qp_solve_ms;  ///< Every solve's time.
  std::vector<double> tick_ms;      ///< Wall time of each control tick of the falling phase.
  double total_tick_ms = 0;         ///< Wall time of all the controller's ticks.
  std::string qp_backend;
  /// Def. 1 / Eq. 2.1 at the impact: the smallest angle to a fall singularity [deg].
  std::optional<double> min_singularity_angle_deg;
  struct Landing {
    std::string limb, body, surface;  ///< E.g. "right_hand", "R_hand", "table/top".
    Eigen::Vector3d mpip = Eigen::Vector3d::Zero(), bip = Eigen::Vector3d::Zero();
    double chosen_at_s = 0;  ///< Last time the choice was updated (before that limb landed).
  };
  std::vector<Landing> landings;
  std::string fall_type;  ///< "front", "back", "side" at detection (empty: none detected).

  /// The column of a series, or -1.
  int Series(const std::string& name) const {
    for (size_t k = 0; k < series_names.size(); ++k)
      if (series_names[k] == name) return static_cast<int>(k);
    return -1;
  }
};

struct Recording {
  // Layout, fixed at the start of the run.
  std::vector<std::string> joint_names;    ///< Movable joints, generalized-coordinate order.
  std::vector<double> joint_effort;        ///< τ_max per joint, after effort scale (0: unlimited).
  std::vector<std::string> body_names;     ///< All bodies.
  std::vector<std::string> contact_bodies; ///< Bodies that carry collision spheres.

  // One entry per sample.
  std::vector<double> t;
  std::vector<std::string> phase;  ///< Controller phase name at that sample.
  std::vector<Pose> base;          ///< X_W(root body).
  std::vector<Eigen::Vector3d> com, com_velocity;           ///< p_WCom, v_WCom.
  std::vector<Eigen::Vector3d> linear_momentum, angular_momentum;  ///< About the CoM, world.
  std::vector<Eigen::Vector3d> imu_specific_force;  ///< In the IMU frame [m/s²] (≈ +9.81 z standing).
  std::vector<Eigen::Vector3d> imu_angular_velocity;  ///< In the IMU frame [rad/s].
  // Flattened per-sample rows: index [sample * joint_names.size() + j].
  std::vector<double> q, qd, tau, K, B;
  /// [sample * contact_bodies.size() + k]: total normal force on that body [N].
  std::vector<double> contact_normal_force;
  /// Active contacts: those of sample k are contacts[contacts_begin[k] .. contacts_begin[k+1]).
  std::vector<ContactSample> contacts;
  std::vector<size_t> contacts_begin;
  /// [sample * body_names.size() + b]: X_WB of every body (for plots and videos).
  std::vector<Pose> body_poses;

  // Events.
  std::vector<StopHit> stop_hits;
  std::vector<FirstContact> first_contacts;  ///< Ordered by time.

  ControllerLog controller;  ///< Empty when no controller ran.

  /// One-line notes for the report about how the world was modelled (e.g. armature ignored).
  std::vector<std::string> notes;

  // How the run ended.
  bool complete = false;     ///< Reached the requested duration.
  std::string failure;       ///< Why not (diverged, integrator failure, interrupted).
  double wall_time_s = 0;
  long long control_ticks = 0;
  long long integrator_steps = 0;

  size_t num_samples() const { return t.size(); }
  size_t nj() const { return joint_names.size(); }
  double Joint(const std::vector<double>& series, size_t sample, size_t j) const {
    return series[sample * nj() + j];
  }
};

}  // namespace ukemi
