#include "core/objects/measure.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace ppc::objects {

double FastDiameter(const Mesh& mesh) {
  const int n = mesh.NumVertices();
  if (n < 2) return 0.0;
  // ComputeDiameter visits the pairs (i, j), j > i, with i a multiple of `step`.
  const int step = std::max(1, n / 5000);
  const Eigen::Vector3d centroid = mesh.vertices.cast<double>().rowwise().mean();
  std::vector<double> dist(n);
  for (int i = 0; i < n; ++i) dist[i] = (mesh.vertices.col(i).cast<double>() - centroid).norm();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return dist[a] > dist[b] || (dist[a] == dist[b] && a < b); });
  double best = 0.0;  // squared, as ComputeDiameter keeps it
  // |p_a - p_b| <= dist_a + dist_b; the float difference may exceed that by rounding, hence the slack.
  const double slack = 1e-5 * (dist[order[0]] + 1e-30);
  for (int x = 0; x < n; ++x) {
    const int a = order[x];
    if (2 * dist[a] + slack < std::sqrt(best)) break;
    for (int y = x + 1; y < n; ++y) {
      const int b = order[y];
      if (dist[a] + dist[b] + slack < std::sqrt(best)) break;
      const int i = std::min(a, b), j = std::max(a, b);
      if (i % step != 0) continue;
      best = std::max(best, static_cast<double>((mesh.vertices.col(i) - mesh.vertices.col(j)).squaredNorm()));
    }
  }
  return std::sqrt(best);
}

double SignedVolume(const Mesh& mesh) {
  double six_v = 0.0;
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)).cast<double>();
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f)).cast<double>();
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f)).cast<double>();
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6.0;
}

void BoundingBox(const Mesh& mesh, Eigen::Vector3d* min_mm, Eigen::Vector3d* size_mm) {
  const Eigen::Vector3d lo = mesh.vertices.rowwise().minCoeff().cast<double>();
  const Eigen::Vector3d hi = mesh.vertices.rowwise().maxCoeff().cast<double>();
  *min_mm = lo;
  *size_mm = hi - lo;
}

}  // namespace ppc::objects
