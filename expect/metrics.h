#pragma once
// Scalar summaries of a recorded run (DESIGN.md §3 "metrics"), in SI units. A value that does not
// apply to the run (no samples, no impact, not computed by this strategy) is nullopt → JSON null.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/world/recording.h"

namespace ukemi {

struct Metrics {
  std::optional<double> imu_peak_mps2;    ///< Peak ‖imu_specific_force‖ [m/s²].
  std::optional<double> imu_peak_z_mps2;  ///< Peak |imu_specific_force.z| [m/s²].
  int joint_limit_hits = 0;               ///< Distinct joints that reached a mechanical stop.
  std::vector<std::string> joints_at_limit;  ///< Their names, in order of first hit.
  std::optional<double> fall_detected_s;  ///< First sample whose phase is "falling" [s].
  std::optional<double> first_impact_s;   ///< First contact of a body not touching at t = 0 [s].
  /// Bodies whose first contact lies within one record period of first_impact_s.
  std::vector<std::string> first_impact_bodies;
  /// Peak total normal contact force on the first-impact bodies over the run (the largest of
  /// them) [N]: "the arm is not crushed" of a side fall.
  std::optional<double> first_impact_peak_force_n;
  /// The last impact [s]: the latest sample time, more than one record period after
  /// first_impact_s, at which a contact body touches a surface after touching none at the samples
  /// of the MetricOptions::impact_quiet_s before it (nor at the previous sample); first_impact_s
  /// when there is none; nullopt without an impact.
  std::optional<double> last_impact_s;
  /// The CoM's highest height over the samples from last_impact_s on minus its height at the
  /// first of them [m]; 0 when it never rises, nullopt without an impact.
  std::optional<double> com_rise_after_last_impact_m;
  std::optional<double> max_torque_ratio;  ///< max |τ|/τ_max over limited joints and samples [-].
  /// How far the compliance let the joints give after the first impact: max over joints and
  /// samples after it of |q(t) − q(t_impact)| [rad], and that joint.
  std::optional<double> max_joint_excursion_rad;
  std::string max_excursion_joint;
  /// Gain chatter after the first impact (issue "Safe falls on every humanoid"): per joint whose
  /// K changed after it, the total variation of K over those samples divided by its range
  /// (max − min) [-]: 1 for a monotone rise or fall, 2 for a rise and a return, far more for K
  /// jumping between its bounds from tick to tick. The largest over joints, and that joint;
  /// nullopt when no joint's K changed (stiff, none, zero) or without an impact.
  std::optional<double> k_chatter;
  std::string k_chatter_joint;
  std::optional<double> final_com_speed_mps;  ///< ‖v_WCom‖ at the last sample [m/s].
  /// First time at or after the first impact (t = 0 without impact) from which ‖v_WCom‖ stays
  /// below MetricOptions::rest_speed_mps until the end [s].
  std::optional<double> rest_time_s;
  /// Smallest angle to a fall singularity at the impact (Def. 1, Eq. 2.1; fall controller) [deg].
  std::optional<double> min_singularity_angle_deg;
  long long control_ticks = 0;
  long long qp_solves = 0;
  long long qp_failures = 0;                 ///< Solves that returned no optimum (command kept).
  long long qp_relaxed = 0;  ///< Infeasible solves answered with the no-sliding rows as a cost.
  std::optional<double> qp_solve_ms_median;  ///< Over the run's QP solves [ms].
  std::optional<double> qp_solve_ms_max;     ///< [ms]
  std::string qp_backend;                    ///< Empty: no QP ran.
  std::optional<double> control_tick_ms_median;  ///< Falling-phase controller ticks [ms].
  std::optional<double> control_tick_ms_max;
  std::optional<double> controller_time_s;  ///< All the controller's ticks [s] (wall clock).
  std::string fall_type;                     ///< "front", "back", ... (fall controller).
  /// Where the landing search aimed each hand and where it landed (§3.2.1).
  struct Landing {
    std::string limb, body, surface;
    Eigen::Vector3d bip = Eigen::Vector3d::Zero();
    double chosen_s = 0;  ///< When the search last chose `bip` (before the hand landed).
    std::optional<Eigen::Vector3d> landed;  ///< First contact of `body` after the detection.
    std::optional<double> landed_s;
    std::string landed_surface;           ///< The surface that contact touched.
    std::optional<double> distance_m;     ///< |landed − BIP| [m].
  };
  std::vector<Landing> landings;
  std::optional<double> realtime_factor;     ///< Simulated time / wall-clock time [-].
};

struct MetricOptions {
  /// Recorder period [s] used to group simultaneous first contacts; 0: inferred from the
  /// recording's first two samples.
  double record_period_s = 0;
  double rest_speed_mps = 0.01;  ///< "At rest" threshold on the CoM speed [m/s] (1 cm/s).
  /// A contact starts an impact when its body touched nothing during this long before [s].
  double impact_quiet_s = 0.05;
  std::string falling_phase = "falling";  ///< Phase name that marks a detected fall.
};

/// Computes every metric of `recording` (see Metrics for each definition).
Metrics ComputeMetrics(const Recording& recording, const MetricOptions& options = {});

/// Simulated time covered by the recording: its last sample time, 0 when empty [s].
double SimulatedTime(const Recording& recording);

}  // namespace ukemi
