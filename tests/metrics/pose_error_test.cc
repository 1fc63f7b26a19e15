#include "core/metrics/pose_error.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <ctime>
#include <limits>

#include "core/geometry/so3.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

// Points on an ellipsoid surface (a model-like 2D manifold), mm.
Eigen::Matrix3Xd SurfacePoints(Rng& rng, int n) {
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = RandomUnitVector(rng);
    p.col(i) = Eigen::Vector3d(60 * d.x(), 40 * d.y(), 25 * d.z());
  }
  return p;
}

double BruteForceAddS(const Eigen::Matrix3Xd& pts, const Rigid3d& est, const Rigid3d& gt) {
  const Eigen::Matrix3Xd pe = Transform(est, pts), pg = Transform(gt, pts);
  double sum = 0;
  for (Eigen::Index i = 0; i < pg.cols(); ++i) sum += (pe.colwise() - pg.col(i)).colwise().norm().minCoeff();
  return sum / pts.cols();
}

Rigid3d Perturbed(Rng& rng, const Rigid3d& gt, double rot_deg, double trans_mm) {
  const Eigen::Vector3d axis = RandomUnitVector(rng);
  const Eigen::Vector3d dt(Normal(rng, 0, trans_mm), Normal(rng, 0, trans_mm), Normal(rng, 0, trans_mm));
  return Rigid3d(ExpSO3(axis * DegToRad(rot_deg)) * gt.rotation, gt.translation + dt);
}

TEST_CASE("KdTree.MatchesBruteForce", "[metrics]") {
  Rng rng = testing::SeededRng("KdTree.MatchesBruteForce");
  const Eigen::Matrix3Xd pts = SurfacePoints(rng, 3000);
  const PointKdTree tree(pts);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d q(Normal(rng, 0, 50), Normal(rng, 0, 50), Normal(rng, 0, 50));
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < pts.cols(); ++j) {
      const double dx = q.x() - pts(0, j), dy = q.y() - pts(1, j), dz = q.z() - pts(2, j);
      best = std::min(best, dx * dx + dy * dy + dz * dz);
    }
    CHECK(tree.NearestSquaredDistance(q, std::numeric_limits<double>::infinity()) == best);
  }
}

TEST_CASE("PoseError.AddKnownValues", "[metrics]") {
  Eigen::Matrix3Xd pts(3, 2);
  pts << 10, -10, 0, 0, 0, 0;
  const Rigid3d gt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 500));
  CHECK(AddError(pts, Rigid3d(gt.rotation, gt.translation + Eigen::Vector3d(3, 4, 0)), gt) == Approx(5.0));
  // 180 deg about z swaps the two points: ADD = 20 mm, ADD-S = 0.
  const Rigid3d flip(ExpSO3(Eigen::Vector3d(0, 0, M_PI)), gt.translation);
  CHECK(AddError(pts, flip, gt) == Approx(20.0));
  const PointKdTree tree(pts);
  CHECK(AddSError(tree, pts, flip, gt) == Approx(0.0).margin(1e-9));
}

TEST_CASE("PoseError.AddSMatchesBruteForceAndBoundsAdd", "[metrics]") {
  Rng rng = testing::SeededRng("PoseError.AddSMatchesBruteForceAndBoundsAdd");
  const Eigen::Matrix3Xd pts = SurfacePoints(rng, 800);
  const PointKdTree tree(pts);
  for (int i = 0; i < 30; ++i) {
    const Rigid3d gt(RandomRotation(rng), Eigen::Vector3d(0, 0, 700));
    const Rigid3d est = Perturbed(rng, gt, Uniform(rng, 0, 40), Uniform(rng, 0, 20));
    const double adds = AddSError(tree, pts, est, gt);
    CHECK(adds == Approx(BruteForceAddS(pts, est, gt)).epsilon(1e-12));
    CHECK(adds <= AddError(pts, est, gt) + 1e-9);
  }
}

TEST_CASE("PoseError.SymmetricVariants", "[metrics]") {
  Rng rng = testing::SeededRng("PoseError.SymmetricVariants");
  const Eigen::Matrix3Xd pts = SurfacePoints(rng, 200);
  const Intrinsics k{600, 600, 320, 240};
  const Rigid3d gt(RandomRotation(rng), Eigen::Vector3d(20, -10, 600));
  const Rigid3d sym(ExpSO3(Eigen::Vector3d(0, 0, M_PI)), Eigen::Vector3d::Zero());
  const std::vector<Rigid3d> set = {Rigid3d(), sym};
  const Rigid3d twin = gt * sym;  // the symmetric twin of the ground truth
  CHECK(ReprojError(k, pts, twin, gt) > 50.0);
  CHECK(ReprojSError(k, pts, set, twin, gt) == Approx(0.0).margin(1e-9));
  CHECK_FALSE(DegMmCheck({Rigid3d()}, twin, gt, 5, 50).pass);
  CHECK(DegMmCheck(set, twin, gt, 5, 50).pass);
  // 5cm/5deg-s needs one symmetry passing both limits: 4 deg off the identity branch but 60 mm away.
  const Rigid3d est(ExpSO3(Eigen::Vector3d(0, 0, DegToRad(4))) * gt.rotation,
                    gt.translation + Eigen::Vector3d(60, 0, 0));
  const DegMmVerdict v = DegMmCheck(set, est, gt, 5, 50);
  CHECK_FALSE(v.pass);
  CHECK(v.score == Approx(60.0 / 50.0));
  const DegMmError e = RotTransError(est, gt);
  CHECK(e.rot_deg == Approx(4.0));
  CHECK(e.trans_mm == Approx(60.0));
}

// The brief's budget: 1,000 ADD-S evaluations of a 10K-vertex model in < 5 s on one core
// (CPU time, so other processes on the machine matter less). Estimates 0-10 deg and ~9 mm off:
// mean ADD-S ~ 4 mm, i.e. ~0.035 d, around the 0.1 d decision region.
// Hidden ([.]): speed is reported by `ppc_eval bench --sections score`, not asserted in tests.
// Run by hand with: metrics_pose_error_test "[perf]" -s
TEST_CASE("PoseError.AddSTiming", "[.][metrics][perf]") {
  Rng rng = testing::SeededRng("PoseError.AddSTiming");
  const Eigen::Matrix3Xd pts = SurfacePoints(rng, 10000);
  const std::clock_t start = std::clock();
  const PointKdTree tree(pts);
  double sum = 0;
  for (int i = 0; i < 1000; ++i) {
    const Rigid3d gt(RandomRotation(rng), Eigen::Vector3d(0, 0, 800));
    sum += AddSError(tree, pts, Perturbed(rng, gt, Uniform(rng, 0, 10), 5.0), gt);
  }
  const double cpu_s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  WARN("ADD-S: 1000 estimates x 10000 vertices (tree build included): " << cpu_s << " s CPU");
  CHECK(sum > 0);
}

}  // namespace
}  // namespace ppc
