#pragma once
// World::Run as an object: one run of a built World, from its initial state to the end of the
// scenario, a divergence or an interrupt. Its state (integrator, clocks, the recording being
// filled, stop and first-contact bookkeeping, the interpolation buffers) is held as members,
// and each step of the loop is a named method. Private to engine/ (includes Simbody).
#include <Simbody.h>

#include <chrono>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "engine/world/world_impl_internal.h"

namespace ukemi {

class RunLoop {
 public:
  /// `world` must outlive the loop; `hook` may be null (servos hold the initial commands);
  /// `progress` (may be empty) is called about every 50 ms of simulated time and stops the run
  /// by returning false.
  RunLoop(World::Impl& world, ControlHook* hook, const std::function<bool(double)>& progress);

  /// Runs to the end (or the first failure) and returns the recording. Call once.
  Recording Run();

 private:
  // Set-up, before the first step.
  void StartRecording();
  void StartIntegrator();
  void CollectTimelineEvents();
  void MarkBodiesTouchingAtStart();

  // The loop: each pass handles what is due at the integrator's current time, then steps to
  // the next record time or hard stop. Returns false when the run is over.
  bool Pass();
  /// Control ticks due at `t`; true when a hook changed the commands.
  bool RunDueTicks(double t);
  /// Impulses due at `t`; true when one was applied (it reinitializes the integrator).
  bool ApplyDueImpulses(double t);
  void RestartAtTimelineEvent(double t);
  /// The next time no integrator step may cross: a hook's tick, a timeline event, the end.
  double HardStop(double t) const;
  void StepToNextRecord(double hard_stop);

  // What happens at a tick, a sample and a step.
  void Tick(const SimTK::State& s);
  void Sample(const SimTK::State& s);
  void CheckStep(const SimTK::State& s);
  void CheckJointStops(const SimTK::State& s);
  void CheckFirstContacts(const SimTK::State& s);
  void ApplyImpulse(SimTK::State& s, const ImpulseSpec& impulse);
  /// Per contact body, the summed normal force [N]; appends each contact point when `points`.
  void ContactForces(const SimTK::State& s, std::vector<double>& per_body,
                     std::vector<ContactSample>* points);

  // Divergence: a reason when the state is non-finite or a body moves faster than 100 m/s.
  std::string Diverged(const SimTK::State& s) const;
  /// Diverged(s), or else the fastest body and its speed (after an integrator failure).
  std::string DivergedHint(const SimTK::State& s) const;

  // Samples inside a step: cubic Hermite between the last step's end and the current state.
  void RememberStep(const SimTK::State& s);
  const SimTK::State& Interpolated(const SimTK::State& s, double t);

  void Finish();
  /// Throws RuntimeFailure once the run has taken more wall time than sim_.wall_timeout_s.
  void CheckWatchdog(double t) const;
  /// Wall time since the run started [s].
  double WallSeconds() const;

  static constexpr double kEps = 1e-9;  ///< Time comparisons [s].

  World::Impl& w_;
  ControlHook* hook_;
  const std::function<bool(double)>& progress_;
  const SimulationSettings& sim_;
  const size_t nj_;
  const SimTK::Vec3 g_W_;
  const std::chrono::steady_clock::time_point wall_start_;

  Recording rec_;
  std::unique_ptr<SimTK::Integrator> integ_;
  std::set<double> events_;  ///< Times at which the timeline changes the dynamics.
  double next_record_ = 0, next_control_ = 0, next_progress_ = 0;
  long long record_index_ = 0, control_index_ = 0;

  std::vector<int> stop_episode_;  ///< Per joint: index in stop_hits of the open contact, or -1.
  std::vector<bool> touched_;      ///< Per contact body: already had its first contact.
  size_t untouched_ = 0;

  std::vector<SphereContact> found_;  ///< Reused: no allocation per sample.
  std::vector<double> per_body_;      ///< Reused by Sample and Tick.

  // Where the wall time goes, for the watchdog's message [s].
  double tick_wall_s_ = 0, sample_wall_s_ = 0;

  SimTK::State scratch_;  ///< The interpolated state of a sample inside a step.
  double t_prev_ = 0;
  SimTK::Vector y_prev_, ydot_prev_, y_interp_;
};

}  // namespace ukemi
