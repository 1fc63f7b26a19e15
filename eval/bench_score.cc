// `ppc_eval bench --sections score`: the speed of ADD-S scoring (issue: 1,000 estimates of a
// 10K-vertex model in under 5 s on one core). The model is the surface of an ellipsoid (10,000
// points, 120 x 80 x 50 mm); the estimates are 0-10 deg and ~9 mm off a random ground truth, the
// range in which ADD-S decisions are made. One thread; the k-d tree build is included.
#include <ctime>

#include "core/geometry/so3.h"
#include "core/metrics/pose_error.h"
#include "eval/bench_sections.h"

namespace ppc {

nlohmann::json BenchScore(BenchContext& ctx) {
  const int num_points = ctx.options.quick ? 2000 : 10000;
  const int num_estimates = ctx.options.quick ? 200 : 1000;
  Rng rng(DeriveSeed(7, 2));
  Eigen::Matrix3Xd points(3, num_points);
  for (int i = 0; i < num_points; ++i) {
    const Eigen::Vector3d d = RandomUnitVector(rng);
    points.col(i) = Eigen::Vector3d(60 * d.x(), 40 * d.y(), 25 * d.z());
  }
  std::vector<std::pair<Rigid3d, Rigid3d>> poses;
  for (int i = 0; i < num_estimates; ++i) {
    const Rigid3d gt(RandomRotation(rng), Eigen::Vector3d(0, 0, 800));
    const Eigen::Vector3d axis = RandomUnitVector(rng);
    const Rigid3d est(ExpSO3(axis * DegToRad(Uniform(rng, 0, 10))) * gt.rotation,
                      gt.translation + Eigen::Vector3d(Normal(rng, 0, 5), Normal(rng, 0, 5), Normal(rng, 0, 5)));
    poses.emplace_back(est, gt);
  }
  const std::clock_t start = std::clock();
  const PointKdTree tree(points);
  double sum = 0.0;
  for (const auto& [est, gt] : poses) sum += AddSError(tree, points, est, gt);
  const double cpu_s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  nlohmann::json out;
  out["score_adds_points"] = num_points;
  out["score_adds_estimates"] = num_estimates;
  out["score_adds_cpu_s"] = cpu_s;
  out["score_adds_mean_mm"] = sum / num_estimates;
  return out;
}

}  // namespace ppc
