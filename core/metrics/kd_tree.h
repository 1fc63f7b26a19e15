// Exact nearest-neighbour search over a fixed 3D point set (a k-d tree with leaf buckets), for the
// closest-point term of ADD-S. Distances are computed in double exactly as a brute-force search
// would compute them ((q - p).squaredNorm() summed x, y, z), so results equal brute force bit for bit.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ppc {

class PointKdTree {
 public:
  // Builds the tree over the columns of `points` (3 x N, any frame; copied). Precondition: N >= 1.
  explicit PointKdTree(const Eigen::Matrix3Xd& points);

  // Squared distance from `query` to its nearest point. `upper_bound_sq` is a known upper bound on
  // that distance (e.g. the squared distance to any one point, computed as dx*dx + dy*dy + dz*dz)
  // that speeds the search; pass infinity if none. If `index` is non-null it receives the column
  // of points() of the nearest point found below the bound (unchanged if none is).
  double NearestSquaredDistance(const Eigen::Vector3d& query, double upper_bound_sq, int* index = nullptr) const;

  int size() const { return static_cast<int>(points_.cols()); }
  // The points in tree order (a permutation of the input; neighbours in it are near in space).
  const Eigen::Matrix3Xd& points() const { return points_; }

 private:
  struct Node {
    int begin, end;       // point range [begin, end) in points_
    int left, right;      // children (-1 for a leaf)
    double lo[3], hi[3];  // tight bounding box of the node's points
  };
  double BoxDistanceSq(const Node& node, const Eigen::Vector3d& q) const;
  int Build(std::vector<int>& order, int begin, int end, int depth);

  Eigen::Matrix3Xd points_;
  std::vector<Node> nodes_;
};

}  // namespace ppc
