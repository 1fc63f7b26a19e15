// Builds a triangle mesh panel by panel for the procedural objects (core/objects). Every panel owns
// its vertices, so the crease between two panels stays sharp; inside a panel vertices are shared and
// the surface is smooth. Units are whatever the caller uses (the generators work in a unit frame and
// scale at the end); faces are counter-clockwise seen from outside (core/io/mesh.h).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/geometry/rigid3.h"
#include "core/io/mesh.h"

namespace ppc::objects {

class MeshBuilder {
 public:
  // point(i, j) of a grid surface; i in [0, ni), j in [0, nj).
  using GridPoint = std::function<Eigen::Vector3d(int i, int j)>;

  // Placement applied to every point added from now on (the part's model_from_part), and the part
  // id given to the vertices (colour patterns colour by part; parts of one role share an id).
  void SetTransform(const Rigid3d& model_from_part) { model_from_part_ = model_from_part; }
  void SetPart(int part) { part_ = part; }

  // A grid of ni x nj points, quads (i, j), (i+1, j), (i+1, j+1), (i, j+1) split in two triangles.
  // `wrap_i` / `wrap_j` close the grid in that direction (row ni-1 joins row 0). Outward is
  // (P(i+1, j) - P(i, j)) x (P(i, j+1) - P(i, j)). Triangles of zero area (poles, axis points) are
  // dropped. Vertex normals: central differences of the grid (tessellation-independent on smooth
  // surfaces), area-weighted face normals where those degenerate. Precondition: ni, nj >= 2.
  void AddGrid(int ni, int nj, bool wrap_i, bool wrap_j, const GridPoint& point);

  // An indexed triangle list (counter-clockwise from outside) with area-weighted vertex normals.
  void AddTriangles(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Eigen::Vector3i>& faces);

  // The mesh so far; colours mid grey (colour patterns set them). `parts` gets each vertex's part id.
  Mesh Build(std::vector<int>* parts) const;
  int NumVertices() const { return static_cast<int>(vertices_.size()); }

 private:
  Rigid3d model_from_part_;
  int part_ = 0;
  std::vector<Eigen::Vector3d> vertices_, normals_;
  std::vector<int> parts_;
  std::vector<Eigen::Vector3i> faces_;
};

// Vertices, normals and colours of `mesh` rounded to what a binary PLY holds (float positions and
// normals, colours k / 255), so that the mesh in memory equals the mesh written and read back.
void QuantizeColors(Mesh* mesh);

}  // namespace ppc::objects
