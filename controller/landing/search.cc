#include "controller/landing/search.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ukemi::landing {

namespace {

constexpr double kTieTol = 1e-9;

// The surfaces' safe polygons: given, or computed on first use and shared by both hands.
class SafePolygonCache {
 public:
  explicit SafePolygonCache(const LandingInput& in)
      : in_(in), given_(in.safe_polygons.size() == in.surfaces.size()) {
    if (!given_) {
      own_.resize(in.surfaces.size());
      done_.assign(in.surfaces.size(), 0);
    }
  }
  const std::vector<Eigen::Vector2d>& Get(std::size_t i) {
    if (given_) return in_.safe_polygons[i];
    if (!done_[i]) {
      own_[i] = SafePolygon(in_.surfaces[i], in_.edge_margin);
      done_[i] = 1;
    }
    return own_[i];
  }

 private:
  const LandingInput& in_;
  bool given_;
  std::vector<std::vector<Eigen::Vector2d>> own_;
  std::vector<char> done_;
};

std::vector<LandingCandidate> Candidates(const LandingInput& input, const StickModel& stick,
                                         const ShoulderCircle& circle, const Polyhedron* polyhedron,
                                         SafePolygonCache& safe) {
  std::vector<LandingCandidate> out;
  if (!circle.valid) return out;
  const Eigen::Matrix3d R_T_W = input.R_W_torso.transpose();
  for (std::size_t i = 0; i < input.surfaces.size(); ++i) {
    const PlanarSurface& s = input.surfaces[i];
    const std::optional<Mpip> m = FindMpip(circle, s);  // §3.2.1 MPIP.
    if (!m) continue;
    LandingCandidate c;
    c.surface = static_cast<int>(i);
    c.mpip = m->point;
    c.angle = m->angle;
    c.bip = BestImpactPointInSafePolygon(s, safe.Get(i), c.mpip);  // §3.2.1 BIP.
    c.distance = (c.bip - c.mpip).norm();
    c.height = c.bip.dot(stick.up);
    if (polyhedron) {
      // §3.2.1: the polyhedron's centroid on the MPIP, torso orientation; the MPIP–BIP segment
      // inside it. In the torso frame the MPIP end is the centroid itself, inside a convex
      // polyhedron by construction, so ContainsSegment reduces to the BIP end.
      const Eigen::Vector3d bip_T = polyhedron->centroid + R_T_W * (c.bip - c.mpip);
      c.admissible = polyhedron->Contains(bip_T, input.containment_tolerance);
    }
    out.push_back(c);
  }
  return out;
}

const Polyhedron* PickPolyhedron(const ArmWorkspace* ws, FallSide side) {
  if (!ws) return nullptr;
  const Polyhedron& p = side == FallSide::kFront ? ws->front : ws->back;
  return p.empty() ? nullptr : &p;
}

HandLanding Solve(const LandingInput& input, const StickModel& stick,
                  const Eigen::Vector3d& shoulder, const Polyhedron* polyhedron,
                  SafePolygonCache& safe) {
  HandLanding h;
  h.circle = ShoulderTrajectory(stick, shoulder);
  std::vector<LandingCandidate> c = Candidates(input, stick, h.circle, polyhedron, safe);
  h.num_candidates = static_cast<int>(c.size());
  const int best = SelectCandidate(c);
  if (best >= 0) {
    const LandingCandidate& w = c[static_cast<std::size_t>(best)];
    h.found = true;
    h.surface = w.surface;
    h.mpip = w.mpip;
    h.bip = w.bip;
    h.admissible = w.admissible;
    h.angle = w.angle;
  }
  if (input.keep_candidates) h.candidates = std::move(c);
  return h;
}

// How far p, inside the convex polygon, can move along the unit d before leaving it.
double MaxShift(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p,
                const Eigen::Vector2d& d) {
  if (polygon.size() < 3) return 0.0;  // A point (the centroid of a small surface): no room.
  const double orientation = SignedArea2(polygon) >= 0 ? 1.0 : -1.0;
  double t = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d e = polygon[(i + 1) % polygon.size()] - polygon[i];
    const Eigen::Vector2d outward = orientation * Eigen::Vector2d(e.y(), -e.x());
    const double rate = d.dot(outward);
    if (rate <= 1e-12) continue;
    t = std::min(t, std::max(0.0, -(p - polygon[i]).dot(outward) / rate));
  }
  return t;
}

}  // namespace

bool SeparateHands(const std::vector<Eigen::Vector2d>& safe_polygon, Eigen::Vector2d lateral,
                   double apart, Eigen::Vector2d& left, Eigen::Vector2d& right, bool left_fixed,
                   bool right_fixed) {
  if (safe_polygon.empty() || lateral.norm() < 1e-9) return false;
  lateral.normalize();
  const double need = apart - (left - right).dot(lateral);
  if (need <= 0) return false;
  const double room_left = left_fixed ? 0.0 : MaxShift(safe_polygon, left, lateral);
  const double room_right = right_fixed ? 0.0 : MaxShift(safe_polygon, right, -lateral);
  // Equal shifts, the least total displacement; a hand at the edge leaves the rest to the other.
  double shift_left = std::min(need / 2, room_left);
  const double shift_right = std::min(need - shift_left, room_right);
  shift_left = std::min(need - shift_right, room_left);
  left += shift_left * lateral;
  right -= shift_right * lateral;
  return shift_left > 0 || shift_right > 0;
}

std::vector<std::vector<Eigen::Vector2d>> SafePolygons(std::span<const PlanarSurface> surfaces,
                                                       double edge_margin) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  out.reserve(surfaces.size());
  for (const PlanarSurface& s : surfaces) out.push_back(SafePolygon(s, edge_margin));
  return out;
}

std::vector<LandingCandidate> HandCandidates(const LandingInput& input, const StickModel& stick,
                                             const ShoulderCircle& circle,
                                             const Polyhedron* polyhedron) {
  SafePolygonCache safe(input);
  return Candidates(input, stick, circle, polyhedron, safe);
}

int SelectCandidate(const std::vector<LandingCandidate>& candidates) {
  // §3.2.1: the highest admissible BIP; if none, the BIP nearest its MPIP. Candidates are in
  // surface order and a later one must beat the best by more than kTieTol: ties → lower index.
  int best = -1;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const LandingCandidate& c = candidates[i];
    if (!c.admissible) continue;
    if (best < 0 || c.height > candidates[static_cast<std::size_t>(best)].height + kTieTol) {
      best = static_cast<int>(i);
    }
  }
  if (best >= 0) return best;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const LandingCandidate& c = candidates[i];
    if (best < 0 || c.distance < candidates[static_cast<std::size_t>(best)].distance - kTieTol) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

LandingResult SearchLanding(const LandingInput& input) {
  LandingResult r;
  // §3.2.1 stick model, recomputed from the current points.
  r.stick = MakeStickModel(input.pivot, input.left_shoulder, input.right_shoulder,
                           input.fall_direction, input.gravity);
  const ArmWorkspace* right_ws = input.right_workspace ? input.right_workspace : input.workspace;
  SafePolygonCache safe(input);
  r.left =
      Solve(input, r.stick, input.left_shoulder, PickPolyhedron(input.workspace, input.side), safe);
  r.right = Solve(input, r.stick, input.right_shoulder, PickPolyhedron(right_ws, input.side), safe);
  return r;
}

}  // namespace ukemi::landing
