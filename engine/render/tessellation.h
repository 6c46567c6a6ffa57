#pragma once
// Primitive shapes as triangle meshes, centred on their geometry frame like URDF's: a box of
// full extents `size`, a sphere, a cylinder along z (from −length/2 to +length/2), and the cone
// and shaft used for contact-force arrows.
#include <Eigen/Core>

#include "engine/render/render_mesh.h"

namespace ukemi {

/// A box of full extents size (x, y, z) [m], flat-shaded (24 vertices).
RenderMesh MakeBoxMesh(const Eigen::Vector3d& size);
/// A UV sphere of `radius` [m] with `slices` around z and `stacks` from pole to pole.
RenderMesh MakeSphereMesh(double radius, int slices = 24, int stacks = 12);
/// A capped cylinder of `radius` along z, spanning z ∈ [z0, z1] [m].
RenderMesh MakeCylinderMesh(double radius, double z0, double z1, int slices = 24);
/// A cone with base radius `radius` at z0 and apex at z1 [m], with a base cap.
RenderMesh MakeConeMesh(double radius, double z0, double z1, int slices = 24);
/// A square of side `side` [m] in the z = 0 plane, normal +z, centred on the origin, split into
/// cells × cells quads (so that per-vertex quantities such as fog interpolate well).
RenderMesh MakeSquareMesh(double side, int cells = 1);

}  // namespace ukemi
