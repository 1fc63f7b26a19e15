#include "core/objects/mesh_builder.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/util/check.h"

namespace ppc::objects {

void MeshBuilder::AddGrid(int ni, int nj, bool wrap_i, bool wrap_j, const GridPoint& point) {
  PPC_CHECK_GE(ni, 2);
  PPC_CHECK_GE(nj, 2);
  const int base = NumVertices();
  std::vector<Eigen::Vector3d> p(static_cast<size_t>(ni) * nj);
  for (int i = 0; i < ni; ++i)
    for (int j = 0; j < nj; ++j) p[i * nj + j] = model_from_part_ * point(i, j);
  auto at = [&](int i, int j) -> const Eigen::Vector3d& {
    if (wrap_i) i = (i + ni) % ni;
    if (wrap_j) j = (j + nj) % nj;
    return p[std::clamp(i, 0, ni - 1) * nj + std::clamp(j, 0, nj - 1)];
  };
  // Face normals accumulated per vertex, the fallback where the grid's differences degenerate.
  std::vector<Eigen::Vector3d> face_sum(p.size(), Eigen::Vector3d::Zero());
  const double scale = (at(ni - 1, nj - 1) - at(0, 0)).norm() + (at(ni / 2, nj / 2) - at(0, 0)).norm() + 1e-30;
  auto add_face = [&](int a, int b, int c) {
    const Eigen::Vector3d n = (p[b] - p[a]).cross(p[c] - p[a]);
    if (n.norm() <= 1e-12 * scale * scale) return;
    faces_.emplace_back(base + a, base + b, base + c);
    face_sum[a] += n;
    face_sum[b] += n;
    face_sum[c] += n;
  };
  const int qi = wrap_i ? ni : ni - 1, qj = wrap_j ? nj : nj - 1;
  for (int i = 0; i < qi; ++i)
    for (int j = 0; j < qj; ++j) {
      const int i1 = (i + 1) % ni, j1 = (j + 1) % nj;
      add_face(i * nj + j, i1 * nj + j, i1 * nj + j1);
      add_face(i * nj + j, i1 * nj + j1, i * nj + j1);
    }
  for (int i = 0; i < ni; ++i)
    for (int j = 0; j < nj; ++j) {
      const Eigen::Vector3d du = at(i + 1, j) - at(i - 1, j);
      const Eigen::Vector3d dv = at(i, j + 1) - at(i, j - 1);
      Eigen::Vector3d n = du.cross(dv);
      const Eigen::Vector3d& f = face_sum[i * nj + j];
      // Differences across a pole or a crease disagree with the faces: use the faces there.
      if (n.norm() <= 1e-8 * du.norm() * dv.norm() || n.dot(f) <= 0.5 * n.norm() * f.norm()) n = f;
      vertices_.push_back(p[i * nj + j]);
      normals_.push_back(n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ());
      parts_.push_back(part_);
    }
}

void MeshBuilder::AddTriangles(const std::vector<Eigen::Vector3d>& vertices,
                               const std::vector<Eigen::Vector3i>& faces) {
  const int base = NumVertices();
  std::vector<Eigen::Vector3d> sum(vertices.size(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> placed(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) placed[i] = model_from_part_ * vertices[i];
  for (const Eigen::Vector3i& f : faces) {
    const Eigen::Vector3d n = (placed[f(1)] - placed[f(0)]).cross(placed[f(2)] - placed[f(0)]);
    for (int k = 0; k < 3; ++k) sum[f(k)] += n;
    faces_.push_back(f.array() + base);
  }
  for (size_t i = 0; i < vertices.size(); ++i) {
    vertices_.push_back(placed[i]);
    normals_.push_back(sum[i].norm() > 0 ? Eigen::Vector3d(sum[i].normalized()) : Eigen::Vector3d::UnitZ());
    parts_.push_back(part_);
  }
}

Mesh MeshBuilder::Build(std::vector<int>* parts) const {
  Mesh mesh;
  const int n = NumVertices();
  mesh.vertices.resize(3, n);
  mesh.normals.resize(3, n);
  mesh.colors = Eigen::Matrix3Xf::Constant(3, n, 0.5f);
  mesh.faces.resize(3, static_cast<int>(faces_.size()));
  for (int i = 0; i < n; ++i) {
    mesh.vertices.col(i) = vertices_[i].cast<float>();
    mesh.normals.col(i) = normals_[i].cast<float>();
  }
  for (size_t f = 0; f < faces_.size(); ++f) mesh.faces.col(static_cast<int>(f)) = faces_[f];
  if (parts) *parts = parts_;
  return mesh;
}

void QuantizeColors(Mesh* mesh) {
  for (int i = 0; i < mesh->NumVertices(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float u = std::round(std::clamp(mesh->colors(c, i), 0.f, 1.f) * 255.f);
      mesh->colors(c, i) = u / 255.f;
    }
}

}  // namespace ppc::objects
