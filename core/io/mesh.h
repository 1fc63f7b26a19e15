// Triangle meshes loaded through assimp (PLY binary/ascii with vertex colours and normals, OBJ, ...).
// Vertices in model coordinates, millimetres (BOP models). Colours are linear RGB in [0, 1]: the
// albedo for rendering; a mesh without colours gets mid grey.
#pragma once

#include <Eigen/Core>
#include <string>

namespace ppc {

struct Mesh {
  Eigen::Matrix3Xf vertices;  // mm, model frame
  Eigen::Matrix3Xf normals;   // unit, per vertex (computed from faces if the file has none)
  Eigen::Matrix3Xf colors;    // RGB in [0, 1], per vertex
  Eigen::Matrix3Xi faces;     // vertex indices, counter-clockwise seen from outside

  int NumVertices() const { return static_cast<int>(vertices.cols()); }
  int NumFaces() const { return static_cast<int>(faces.cols()); }
  // Largest distance between two vertices (exact, O(N^2) above 5K vertices sampled); mm.
  double ComputeDiameter() const;
  // Recomputes area-weighted vertex normals from the faces.
  void ComputeNormals();
};

// The most entries (vertices, faces) a PLY header may declare per element: 64 M, far above BOP's
// models (at most a few 100 k vertices) and below what a header can make assimp allocate.
constexpr long long kMaxPlyElements = 1LL << 26;

// Loads a mesh; IoError naming the path if it is missing or a directory, cannot be read, has a
// malformed PLY header (unknown format, keyword or type; an element count that is not a
// non-negative integer or above kMaxPlyElements), is truncated, or has no triangles.
// `scale` multiplies the vertices (1 for BOP models, which are already in mm).
Mesh LoadMesh(const std::string& path, float scale = 1.0f);

// Writes a binary little-endian PLY with vertex normals, uchar colours and triangle faces (the BOP
// model layout), atomically.
void WritePly(const Mesh& mesh, const std::string& path);

}  // namespace ppc
