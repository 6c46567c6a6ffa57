#pragma once
// The fall controller's settings: one part per stage, each declared in the stage's header, and
// what every stage shares. The defaults are the thesis's where it gives one; docs/controller.md
// says where the others were chosen (Parameters and where they were chosen).
#include <Eigen/Core>
#include <string>

#include "controller/fall/compliance_stage.h"
#include "controller/fall/detection_stage.h"
#include "controller/fall/impact_stage.h"
#include "controller/fall/preview_stage.h"
#include "controller/fall/reshaping_stage.h"
#include "controller/fall/rest_stage.h"

namespace ukemi::fall {

struct FallControllerConfig {
  DetectionConfig detection;
  ReshapingConfig reshaping;
  ImpactConfig impact;
  ComplianceConfig compliance;
  PreviewConfig preview;  ///< adaptive_mpc only.
  RestConfig rest;
  // Shared by the stages.
  std::string qp_backend = "goldfarb_idnani";  ///< The whole-body, adaptive and preview QPs'.
  double period_s = 0.005;                     ///< The control period, the QPs' Δt [s].
  double friction = 0.6;                 ///< μ of the contact model in the QPs (conservative).
  std::string qp_dump_dir;               ///< Dump every 10th QP here (fixtures); empty: none.
  Eigen::Vector3d gravity{0, 0, -9.81};  ///< The scenario's [m/s²].
  /// The whole-body QPs brake before the joint limits (wbc::WbcSettings::braking; not the
  /// thesis's, `limits brake on`).
  bool limit_braking = false;
  /// > 0: a whole-body or adaptive QP that its no-sliding rows (Eq. 3.22) make infeasible is
  /// solved again with them as a cost of this weight [s⁴/m²] (not the thesis's, `contacts relax
  /// on`: kNoSlipRelaxWeight); 0: the failed QP keeps the previous command.
  double no_slip_relax_weight = 0;
};

/// The weight `contacts relax on` gives the no-sliding rows: 100× the largest task weight of the
/// phases (the rest posture's 100), so that the contacts stop sliding as far as the torques allow
/// before any task is served [s⁴/m²].
inline constexpr double kNoSlipRelaxWeight = 1e4;

}  // namespace ukemi::fall
