// Procedural meshes for tests and benchmarks (mm, model frame, centred at the origin).
#pragma once

#include <Eigen/Core>

#include "core/io/mesh.h"

namespace ppc {

// Geodesic sphere: each face of an icosahedron split into frequency^2 triangles, vertices pushed onto
// the sphere; 20 * frequency^2 faces (16 -> 5120, 50 -> 50000). Normals are radial; colours are
// `albedo`, or 0.5 + 0.5 * normal when `albedo` has a negative entry (a smooth colour gradient).
// Vertices along the icosahedron's edges are duplicated (same position and normal), which does not
// change the rendering. Precondition: frequency >= 1, radius_mm > 0.
Mesh MakeGeodesicSphere(int frequency,
                        double radius_mm,
                        const Eigen::Vector3f& albedo = Eigen::Vector3f::Constant(0.5f));

// Square in the z = 0 plane, [-half_size, half_size]^2, as two triangles facing -z (toward a camera on
// the negative z side looking along +z), uniform `albedo`.
Mesh MakeSquare(double half_size_mm, const Eigen::Vector3f& albedo = Eigen::Vector3f::Constant(0.5f));

}  // namespace ppc
