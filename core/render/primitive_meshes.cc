#include "core/render/primitive_meshes.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <vector>

#include "core/util/check.h"

namespace ppc {
namespace {

// The 12 icosahedron vertices (unit) and 20 faces, counter-clockwise seen from outside.
void Icosahedron(std::vector<Eigen::Vector3d>* vertices, std::vector<std::array<int, 3>>* faces) {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  *vertices = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
               {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  for (Eigen::Vector3d& v : *vertices) v.normalize();
  *faces = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
            {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
}

}  // namespace

Mesh MakeGeodesicSphere(int frequency, double radius_mm, const Eigen::Vector3f& albedo) {
  PPC_CHECK_GE(frequency, 1);
  PPC_CHECK_GT(radius_mm, 0.0);
  std::vector<Eigen::Vector3d> ico;
  std::vector<std::array<int, 3>> ico_faces;
  Icosahedron(&ico, &ico_faces);
  const int n = frequency;
  const int per_face_vertices = (n + 1) * (n + 2) / 2;
  Mesh mesh;
  mesh.vertices.resize(3, 20 * per_face_vertices);
  mesh.normals.resize(3, 20 * per_face_vertices);
  mesh.colors.resize(3, 20 * per_face_vertices);
  mesh.faces.resize(3, 20 * n * n);
  int next_vertex = 0, next_face = 0;
  for (const auto& f : ico_faces) {
    const int base = next_vertex;
    // Row i (0..n) has n - i + 1 vertices; vertex (i, j) = a + i/n (c - a) + j/n (b - a).
    auto index = [&](int i, int j) { return base + i * (n + 1) - i * (i - 1) / 2 + j; };
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n - i; ++j) {
        const Eigen::Vector3d p =
            (ico[f[0]] + (ico[f[2]] - ico[f[0]]) * i / double(n) + (ico[f[1]] - ico[f[0]]) * j / double(n))
                .normalized();
        mesh.vertices.col(next_vertex) = (radius_mm * p).cast<float>();
        mesh.normals.col(next_vertex) = p.cast<float>();
        mesh.colors.col(next_vertex) =
            albedo.minCoeff() < 0 ? Eigen::Vector3f((0.5 + 0.5 * p.array()).cast<float>()) : albedo;
        ++next_vertex;
      }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n - i; ++j) {
        // a->b is j, a->c is i; (a, b, c) is counter-clockwise, so is (i,j), (i,j+1), (i+1,j).
        mesh.faces.col(next_face++) = Eigen::Vector3i(index(i, j), index(i, j + 1), index(i + 1, j));
        if (j + 1 <= n - i - 1)
          mesh.faces.col(next_face++) = Eigen::Vector3i(index(i, j + 1), index(i + 1, j + 1), index(i + 1, j));
      }
  }
  PPC_CHECK_EQ(next_face, 20 * n * n);
  return mesh;
}

Mesh MakeSquare(double half_size_mm, const Eigen::Vector3f& albedo) {
  PPC_CHECK_GT(half_size_mm, 0.0);
  const float h = static_cast<float>(half_size_mm);
  Mesh mesh;
  mesh.vertices.resize(3, 4);
  mesh.vertices << -h, h, h, -h, -h, -h, h, h, 0, 0, 0, 0;
  mesh.normals = Eigen::Matrix3Xf::Zero(3, 4);
  mesh.normals.row(2).setConstant(-1.f);
  mesh.colors = albedo.replicate(1, 4);
  mesh.faces.resize(3, 2);
  mesh.faces << 0, 0, 2, 3, 1, 2;
  return mesh;
}

}  // namespace ppc
