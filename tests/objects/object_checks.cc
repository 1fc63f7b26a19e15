#include "tests/objects/object_checks.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace ppc::testing {

int UnmatchedUnder(const Mesh& mesh, const Rigid3d& s, double tol_mm, double* max_nearest) {
  const int n = mesh.NumVertices();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return mesh.vertices(0, a) < mesh.vertices(0, b); });
  std::vector<double> xs(n);
  for (int k = 0; k < n; ++k) xs[k] = mesh.vertices(0, order[k]);
  int unmatched = 0;
  *max_nearest = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d q = s * mesh.vertices.col(i).cast<double>();
    const Eigen::Vector3d nq = s.rotation * mesh.normals.col(i).cast<double>();
    // Nearest: widen the x window until it cannot hold anything nearer.
    double nearest = std::numeric_limits<double>::infinity();
    bool matched = false;
    for (double w = tol_mm;; w *= 4) {
      const auto lo = std::lower_bound(xs.begin(), xs.end(), q.x() - w) - xs.begin();
      const auto hi = std::upper_bound(xs.begin(), xs.end(), q.x() + w) - xs.begin();
      for (auto k = lo; k < hi; ++k) {
        const int j = order[k];
        const double d = (mesh.vertices.col(j).cast<double>() - q).norm();
        nearest = std::min(nearest, d);
        if (d <= tol_mm && mesh.colors.col(j) == mesh.colors.col(i) &&
            mesh.normals.col(j).cast<double>().dot(nq) > 0.99)
          matched = true;
      }
      if (nearest <= w || (lo == 0 && hi == n)) break;
    }
    unmatched += !matched;
    *max_nearest = std::max(*max_nearest, nearest);
  }
  return unmatched;
}

std::string MeshProblems(const Mesh& mesh) {
  const int n = mesh.NumVertices();
  Eigen::Matrix3Xd face_sum = Eigen::Matrix3Xd::Zero(3, n);
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    for (int k = 0; k < 3; ++k)
      if (mesh.faces(k, f) < 0 || mesh.faces(k, f) >= n) return "face " + std::to_string(f) + " indexes outside";
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)).cast<double>();
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f)).cast<double>();
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f)).cast<double>();
    const Eigen::Vector3d nf = (b - a).cross(c - a);
    if (nf.norm() == 0) return "face " + std::to_string(f) + " has zero area";
    for (int k = 0; k < 3; ++k) face_sum.col(mesh.faces(k, f)) += nf;
  }
  for (int i = 0; i < n; ++i) {
    const double len = mesh.normals.col(i).cast<double>().norm();
    if (std::abs(len - 1) > 1e-4) return "vertex " + std::to_string(i) + " normal length " + std::to_string(len);
    if (face_sum.col(i).norm() > 0 && face_sum.col(i).dot(mesh.normals.col(i).cast<double>()) <= 0)
      return "vertex " + std::to_string(i) + " normal points against its faces";
  }
  return "";
}

}  // namespace ppc::testing
