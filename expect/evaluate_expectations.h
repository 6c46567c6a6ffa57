#pragma once
// Checks a scenario's expectations (DESIGN.md §4) against the run it recorded.
#include <vector>

#include "expect/expectation_result.h"
#include "expect/metrics.h"
#include "dsl/scenario.h"
#include "engine/robot/robot_description.h"
#include "engine/world/recording.h"

namespace ukemi {

/// Torque ratios up to 1 + kTorqueRatioTolerance pass `torques within limits`: saturated servos
/// sit exactly at their limit.
inline constexpr double kTorqueRatioTolerance = 1e-9;

/// Evaluates every expectation of `scenario`, in file order, with metrics computed from
/// `recording` (record period from scenario.world.sim). Body names written in the scenario may
/// be links merged into a body: when `robot` is given they are mapped to the body that carries
/// them (RobotDescription::FindBody) before being compared with the recording's body names.
std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario,
                                                    const Recording& recording,
                                                    const RobotDescription* robot = nullptr);

/// The same with metrics already computed by ComputeMetrics(recording, ...).
std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario,
                                                    const Recording& recording,
                                                    const Metrics& metrics,
                                                    const RobotDescription* robot = nullptr);

/// Metric options matching a scenario's settings (record period).
MetricOptions MetricOptionsFor(const Scenario& scenario);

/// Whether every result passed (true for an empty list).
bool AllPassed(const std::vector<ExpectationResult>& results);

}  // namespace ukemi
