#pragma once
// The scenario's surfaces as the planar surfaces the landing search and the impact predictor
// use (thesis §3.2.1 step 2, "the available planar surfaces", here known from the scenario):
// the ground (unbounded), a plane (unbounded), each face of a box, table or mattress except the
// bottom (top and four sides, each a rectangle).
#include <vector>

#include "controller/landing/surface.h"
#include "engine/world/world_spec.h"

namespace ukemi::fall {

std::vector<PlanarSurface> PlanarSurfaces(const std::vector<SurfaceSpec>& surfaces);

/// The supporting ground under a point: the highest surface below it whose normal is within
/// 30° of up (the ground when nothing else). Index into `surfaces`, −1 if none.
int SupportSurface(const std::vector<PlanarSurface>& surfaces, const Eigen::Vector3d& p_W);

/// A landing on the ground rather than on an obstacle: the surface's normal `n` is within 30°
/// of `up` and the landing point is less than `max_height` above the ground that supported the
/// robot (`ground_origin`, a point of it): the ground, a mattress; not a box, a table, a wall.
bool GroundLanding(const Eigen::Vector3d& n, const Eigen::Vector3d& point,
                   const Eigen::Vector3d& ground_origin, const Eigen::Vector3d& up,
                   double max_height);

/// A surface one lands on from above: its normal `n` is within 30° of `up` (the ground, a box's
/// or a table's top; not a wall, not a box's side).
bool FacesUp(const Eigen::Vector3d& n, const Eigen::Vector3d& up);

/// The surface's in-plane axes u, v as the rows of a 2 × 3 matrix (a task "in the surface
/// frame", x/y only, §3.2.2).
Eigen::MatrixXd InPlaneAxes(const PlanarSurface& s);

}  // namespace ukemi::fall
