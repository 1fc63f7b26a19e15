#include "core/objects/symmetry.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace ppc::objects {

std::vector<Rigid3d> AxisRotations() {
  std::vector<Rigid3d> out;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
      for (int row = 0; row < 3; ++row) r(row, p[row]) = (signs >> row) & 1 ? -1.0 : 1.0;
      if (r.determinant() < 0 || r.isIdentity()) continue;
      out.push_back({r, Eigen::Vector3d::Zero()});
    }
  return out;
}

std::vector<Rigid3d> DihedralRotations(int n) {
  std::vector<Rigid3d> out;
  for (int k = 1; k < n; ++k)
    out.push_back(
        {Eigen::AngleAxisd(2.0 * M_PI * k / n, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d::Zero()});
  for (int k = 0; k < n; ++k) {
    const double a = M_PI * k / n;
    out.push_back({Eigen::AngleAxisd(M_PI, Eigen::Vector3d(std::cos(a), std::sin(a), 0)).toRotationMatrix(),
                   Eigen::Vector3d::Zero()});
  }
  return out;
}

namespace {

struct CellKey {
  long long x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  size_t operator()(const CellKey& k) const {
    return static_cast<size_t>(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
  }
};

using Grid = std::unordered_map<CellKey, std::vector<int>, CellHash>;

CellKey KeyOf(const Eigen::Vector3d& p, double cell) {
  return CellKey{static_cast<long long>(std::floor(p.x() / cell)), static_cast<long long>(std::floor(p.y() / cell)),
                 static_cast<long long>(std::floor(p.z() / cell))};
}

Grid BuildGrid(const Mesh& mesh, double cell) {
  Grid grid;
  for (int i = 0; i < mesh.NumVertices(); ++i) grid[KeyOf(mesh.vertices.col(i).cast<double>(), cell)].push_back(i);
  return grid;
}

// `stop_early`: return at the first unmatched vertex (max_distance_mm is then partial).
SymmetryCheck Check(const Mesh& mesh, const Grid& grid, const Rigid3d& s, double tol_mm, bool stop_early) {
  const double cell = 2.0 * tol_mm;
  SymmetryCheck out;
  for (int i = 0; i < mesh.NumVertices(); ++i) {
    const Eigen::Vector3d q = s * mesh.vertices.col(i).cast<double>();
    const Eigen::Vector3d nq = s.rotation * mesh.normals.col(i).cast<double>();
    const CellKey c = KeyOf(q, cell);
    double nearest = std::numeric_limits<double>::infinity();
    bool matched = false;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({c.x + dx, c.y + dy, c.z + dz});
          if (it == grid.end()) continue;
          for (const int j : it->second) {
            const double d = (mesh.vertices.col(j).cast<double>() - q).norm();
            nearest = std::min(nearest, d);
            matched = matched || (d <= tol_mm && mesh.colors.col(j) == mesh.colors.col(i) &&
                                  mesh.normals.col(j).cast<double>().dot(nq) > 0.99);
          }
        }
    if (!matched) {
      ++out.unmatched;
      if (stop_early) return out;
    }
    out.max_distance_mm = std::max(out.max_distance_mm, nearest);
  }
  return out;
}

}  // namespace

SymmetryCheck CheckSymmetry(const Mesh& mesh, const Rigid3d& s, double tol_mm) {
  return Check(mesh, BuildGrid(mesh, 2.0 * tol_mm), s, tol_mm, false);
}

std::vector<Rigid3d> KeepSymmetries(const Mesh& mesh, const std::vector<Rigid3d>& candidates, double tol_mm) {
  const Grid grid = BuildGrid(mesh, 2.0 * tol_mm);
  std::vector<Rigid3d> kept;
  for (const Rigid3d& s : candidates) {
    bool duplicate = false;
    for (const Rigid3d& k : kept) duplicate = duplicate || (k.rotation - s.rotation).norm() < 1e-9;
    if (duplicate) continue;
    if (Check(mesh, grid, s, tol_mm, true).unmatched == 0) kept.push_back(s);
  }
  return kept;
}

bool IsRotationAboutZ(const Rigid3d& s) {
  return s.translation.norm() < 1e-12 && std::abs(s.rotation(2, 2) - 1.0) < 1e-9 && !s.rotation.isIdentity(1e-12);
}

}  // namespace ppc::objects
