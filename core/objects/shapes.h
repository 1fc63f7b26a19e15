// Surface pieces of the procedural objects, added to a MeshBuilder in the part frame (the builder's
// transform places them). Conventions: z is the main axis; closed profiles and outlines are oriented
// so that faces are counter-clockwise seen from outside; every shape is centred on its symmetry
// centre, so the axis-aligned and z-axis symmetries of core/objects/symmetry.h apply unchanged.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/objects/mesh_builder.h"

namespace ppc::objects {

// A point (r, z) of a surface-of-revolution profile.
using Profile = std::vector<Eigen::Vector2d>;

// Revolves profile segments about z with `segments` steps over the full turn (angles 2 pi k /
// segments, k = 0 at +x). The segments are consecutive pieces of one profile running from the top
// of the axis to the bottom (clockwise in the (r right, z up) plane); each becomes its own panel, so
// the joints are sharp creases. Points on the axis (r = 0) close the surface there.
void AddLathe(MeshBuilder* builder, const std::vector<Profile>& segments, int segments_around);

// A closed profile loop (clockwise in (r, z), r > 0 everywhere) revolved about z: a torus-like ring.
void AddRingLoop(MeshBuilder* builder, const Profile& loop, int segments_around);

// A torus sector: the circle of radius `minor` centred at distance `major` from z, swept from angle
// 0 to `sweep_rad` about z, with flat caps at both ends. `minor_segments` around the tube,
// `sweep_segments` along the sweep. Precondition: 0 < minor < major, 0 < sweep_rad < 2 pi.
void AddTorusSector(
    MeshBuilder* builder, double major, double minor, double sweep_rad, int minor_segments, int sweep_segments);

// An axis-aligned box [-h, h] with `cells` subdivisions per unit of length (at least 1 per edge)
// on each face; every face is its own panel.
void AddBox(MeshBuilder* builder, const Eigen::Vector3d& half, double cells_per_unit);

// The superquadric x = a c(eta)^e1 c(w)^e2, y = b c(eta)^e1 s(w)^e2, z = c s(eta)^e1 (signed powers),
// eta from pi/2 (top) to -pi/2, w around z with `around` steps (a multiple of 4 keeps its symmetries).
void AddSuperquadric(
    MeshBuilder* builder, const Eigen::Vector3d& radii, double e1, double e2, double taper, int rows, int around);

// A closed 2D outline in the xy plane, counter-clockwise seen from +z, star-shaped about the origin.
struct Outline {
  std::vector<Eigen::Vector2d> points;
  bool sharp = false;  // corners at every `corner_every`-th point (polygons) vs a smooth curve
  int corner_every = 1;
};

// Extrudes `outline` from z = -half_height to +half_height with `rows` rings: the ring at height z
// is scaled by 1 + taper z / half_height and turned by twist_rad z / half_height about z. Caps are
// fans from the axis with `cap_rings` rings. Precondition: |taper| < 1.
void AddExtrusion(MeshBuilder* builder,
                  const Outline& outline,
                  double half_height,
                  double taper,
                  double twist_rad,
                  int rows,
                  int cap_rings);

// Vertical walls along `outline` from z_from to z_to: outward (away from the axis) when z_from >
// z_to, facing the axis otherwise. Sharp outlines get one flat panel per edge.
void AddOutlineWall(MeshBuilder* builder, const Outline& outline, double z_from, double z_to, int rows);

// A flat annulus between `inner` and `outer` (same number of points, matched by index, both
// counter-clockwise from +z) extruded from -half_height to +half_height: top and bottom strips,
// outer walls facing away from the axis, inner walls facing it (frames, washers, nuts, plate holes).
// `walls`: bit 1 outer walls, bit 2 inner walls.
void AddAnnulus(MeshBuilder* builder,
                const Outline& outer,
                const Outline& inner,
                double half_height,
                int strip_rings,
                int walls = 3);

// An icosphere subdivided `levels` times (shared vertices), each unit-sphere point p moved to
// radius(p) * p (radius > 0), then scaled per axis by `scale`.
void AddRadialBlob(MeshBuilder* builder,
                   int levels,
                   const std::function<double(const Eigen::Vector3d&)>& radius,
                   const Eigen::Vector3d& scale);

// Outlines: a regular polygon / star with `n` corners (first corner on +x), `points_per_edge`
// samples per edge; a square sampled at `count` rays at angles 2 pi (k + count / 8) / count (from a
// corner; `count` a multiple of 8); a circle at angles 2 pi (k + offset) / count.
Outline PolygonOutline(int n, double radius, double inner_ratio, int points_per_edge);
Outline SquareRayOutline(double half_side, int count);
Outline CircleOutline(double radius, int count, int offset = 0);

}  // namespace ppc::objects
