#pragma once
// The landing-point search of the fall controller, one call per control tick (thesis §3.2.1):
// stick model → shoulders' circles → MPIP on each surface's plane → BIP on each surface →
// selection with the arm-workspace polyhedron placed on the MPIP.
//
// Selection (§3.2.1): "Placing the centroid on the MPIP, the BIP is selected if the segment of
// line between the MPIP and the BIP is inside the given polyhedron. In case more than one BIP
// satisfies the condition, then the highest BIP (highest vertical coordinate) is chosen [...].
// In case none of the points are inside the polyhedron, the BIP having the minimum distance to
// its respective MPIP is chosen." Choices the thesis leaves open, made here:
//  - each hand only considers its own shoulder's circle;
//  - the polyhedron (torso frame) is placed with the torso's current orientation R_W_torso and
//    translated so that its centroid is on the MPIP: p_W = MPIP + R_W_torso (p_T − centroid);
//  - "highest" is the largest coordinate along −gravity; ties (within 1e-9 m) and distance ties
//    go to the lower surface index, so the result is deterministic;
//  - no workspace (null or its polyhedron empty) → nothing is admissible → the nearest rule.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "controller/landing/impact.h"
#include "controller/landing/stick.h"
#include "controller/landing/surface.h"
#include "controller/landing/workspace.h"

namespace ukemi::landing {

enum class FallSide { kFront, kBack };  ///< Which half-polyhedron the hands aim with.

struct LandingInput {
  std::span<const PlanarSurface> surfaces;          ///< Not owned; must outlive the call.
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();  ///< Contact point, or FeetPivot().
  Eigen::Vector3d left_shoulder = Eigen::Vector3d::Zero();
  Eigen::Vector3d right_shoulder = Eigen::Vector3d::Zero();
  Eigen::Vector3d fall_direction = Eigen::Vector3d::UnitX();  ///< d^f (Eq. 2.2).
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  Eigen::Matrix3d R_W_torso = Eigen::Matrix3d::Identity();  ///< Torso orientation in world.
  FallSide side = FallSide::kFront;
  const ArmWorkspace* workspace = nullptr;        ///< Left arm's (and the right's if no other).
  const ArmWorkspace* right_workspace = nullptr;  ///< Right arm's; null → `workspace`.
  double edge_margin = kDefaultEdgeMargin;        ///< BIP distance to the surface edges [m].
  /// Optional: SafePolygons(surfaces, edge_margin), computed once for a static scene (one per
  /// surface, same order). Empty: computed in the call, for the surfaces met only.
  std::span<const std::vector<Eigen::Vector2d>> safe_polygons;
  double containment_tolerance = 1e-9;  ///< For the polyhedron test [m].
  bool keep_candidates = false;         ///< Fill HandLanding::candidates.
};

struct LandingCandidate {
  int surface = -1;  ///< Index into LandingInput::surfaces.
  Eigen::Vector3d mpip = Eigen::Vector3d::Zero();
  Eigen::Vector3d bip = Eigen::Vector3d::Zero();
  double angle = 0.0;       ///< Rotation of the shoulder to the MPIP [rad].
  double distance = 0.0;    ///< |MPIP − BIP| [m].
  double height = 0.0;      ///< BIP · (−gravity / |gravity|) [m].
  bool admissible = false;  ///< MPIP–BIP segment inside the placed polyhedron (§3.2.1).
};

struct HandLanding {
  bool found = false;  ///< Some surface's plane is met by the shoulder's circle.
  int surface = -1;
  Eigen::Vector3d mpip = Eigen::Vector3d::Zero();
  Eigen::Vector3d bip = Eigen::Vector3d::Zero();
  bool admissible = false;  ///< Chosen by the inside-polyhedron rule, not the fallback.
  double angle = 0.0;
  int num_candidates = 0;
  std::vector<LandingCandidate> candidates;  ///< All of them, if keep_candidates.
  ShoulderCircle circle;                     ///< The shoulder's trajectory.
};

struct LandingResult {
  StickModel stick;
  HandLanding left, right;
};

/// The selection of §3.2.1 for one hand, over already computed candidates (exposed for tests):
/// the index into `candidates` of the winner, −1 if empty.
int SelectCandidate(const std::vector<LandingCandidate>& candidates);

/// SafePolygon of each surface (impact.h), for LandingInput::safe_polygons.
std::vector<std::vector<Eigen::Vector2d>> SafePolygons(std::span<const PlanarSurface> surfaces,
                                                       double edge_margin = kDefaultEdgeMargin);

/// All candidates of one shoulder (§3.2.1 MPIP, BIP and the admissibility test), in surface
/// order. `polyhedron`: the half (front/back) of the hand's workspace, torso frame; null → none
/// admissible. Uses input.safe_polygons when given.
std::vector<LandingCandidate> HandCandidates(const LandingInput& input, const StickModel& stick,
                                             const ShoulderCircle& circle,
                                             const Polyhedron* polyhedron);

/// Two hands on one bounded surface (not in the thesis, which gives each hand the BIP nearest
/// its own MPIP): their BIPs, (u, v) coordinates of the surface, moved apart along `lateral`
/// (the body's left, in the surface's plane) until their distance along it is at least `apart`,
/// each inside `safe_polygon`, by equal shifts unless one of them meets the polygon's edge,
/// the other then moving the rest; a `fixed` hand (one that has landed) does not move. Returns
/// false, the BIPs unchanged, when they already are that far apart, the polygon is unbounded
/// (empty) or `lateral` is zero; a polygon too narrow for `apart` leaves them as far apart as
/// it allows.
bool SeparateHands(const std::vector<Eigen::Vector2d>& safe_polygon, Eigen::Vector2d lateral,
                   double apart, Eigen::Vector2d& left, Eigen::Vector2d& right,
                   bool left_fixed = false, bool right_fixed = false);

/// One tick of the landing-point search (§3.2.1).
LandingResult SearchLanding(const LandingInput& input);

}  // namespace ukemi::landing
