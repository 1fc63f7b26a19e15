#include "core/metrics/kd_tree.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/util/check.h"

namespace ppc {
namespace {
constexpr int kLeafSize = 64;
}  // namespace

PointKdTree::PointKdTree(const Eigen::Matrix3Xd& points) {
  PPC_CHECK_GT(points.cols(), 0);
  points_ = points;
  std::vector<int> order(points.cols());
  std::iota(order.begin(), order.end(), 0);
  nodes_.reserve(2 * points.cols() / kLeafSize + 2);
  Build(order, 0, static_cast<int>(order.size()), 0);
  Eigen::Matrix3Xd sorted(3, points.cols());
  for (size_t i = 0; i < order.size(); ++i) sorted.col(i) = points.col(order[i]);
  points_ = std::move(sorted);
}

int PointKdTree::Build(std::vector<int>& order, int begin, int end, int depth) {
  const int id = static_cast<int>(nodes_.size());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (int i = begin; i < end; ++i) {
    lo = lo.cwiseMin(points_.col(order[i]));
    hi = hi.cwiseMax(points_.col(order[i]));
  }
  nodes_.push_back(Node{begin, end, -1, -1, {lo.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), hi.z()}});
  if (end - begin <= kLeafSize) return id;
  // Split the widest extent at the median.
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                   [&](int a, int b) { return points_(axis, a) < points_(axis, b); });
  const int left = Build(order, begin, mid, depth + 1);
  const int right = Build(order, mid, end, depth + 1);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

double PointKdTree::BoxDistanceSq(const Node& node, const Eigen::Vector3d& q) const {
  double d = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double out = std::max(0.0, std::max(node.lo[a] - q(a), q(a) - node.hi[a]));  // branch-free
    d += out * out;
  }
  return d;
}

double PointKdTree::NearestSquaredDistance(const Eigen::Vector3d& query, double upper_bound_sq, int* index) const {
  // Depth-first search, nearer child first. Pruning uses the distance to each node's tight
  // bounding box, which for points on a surface (models) is far tighter than splitting planes.
  double best = upper_bound_sq;
  struct Pending {
    int node;
    double box_dist_sq;
  };
  Pending stack[128];
  int top = 0;
  stack[top++] = {0, BoxDistanceSq(nodes_[0], query)};
  const double* data = points_.data();
  while (top > 0) {
    const Pending p = stack[--top];
    if (p.box_dist_sq > best) continue;
    const Node& node = nodes_[p.node];
    if (node.left < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        const double dx = query.x() - data[3 * i];
        const double dy = query.y() - data[3 * i + 1];
        const double dz = query.z() - data[3 * i + 2];
        const double d = dx * dx + dy * dy + dz * dz;
        if (d < best) {
          best = d;
          if (index) *index = i;
        }
      }
      continue;
    }
    Pending a = {node.left, BoxDistanceSq(nodes_[node.left], query)};
    Pending b = {node.right, BoxDistanceSq(nodes_[node.right], query)};
    if (a.box_dist_sq < b.box_dist_sq) std::swap(a, b);  // b is the nearer: pushed last, popped first
    if (a.box_dist_sq <= best) stack[top++] = a;
    if (b.box_dist_sq <= best) stack[top++] = b;
  }
  return best;
}

}  // namespace ppc
