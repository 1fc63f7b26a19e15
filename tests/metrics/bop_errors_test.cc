#include "core/metrics/bop_errors.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "core/geometry/so3.h"

namespace ppc {
namespace {

// The 8 corners of a cube of half-size h (mm).
Eigen::Matrix3Xd Cube(double h) {
  Eigen::Matrix3Xd p(3, 8);
  for (int i = 0; i < 8; ++i) p.col(i) << (i & 1 ? h : -h), (i & 2 ? h : -h), (i & 4 ? h : -h);
  return p;
}

const Rigid3d kGt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 1000));

TEST_CASE("Mssd.CubeTranslatedByD", "[metrics]") {
  const Eigen::Vector3d d(3, -4, 12);  // |d| = 13
  const Rigid3d est(kGt.rotation, kGt.translation + d);
  CHECK(MssdError(Cube(50), {Rigid3d()}, est, kGt) == Approx(13.0).epsilon(1e-12));
}

TEST_CASE("Mssd.SymmetryRemovesTheQuarterTurn", "[metrics]") {
  const Rigid3d quarter(ExpSO3(Eigen::Vector3d(0, 0, M_PI / 2)), Eigen::Vector3d::Zero());
  const Rigid3d est = kGt * quarter;
  // Without the symmetry a corner (x, y) moves to (-y, x): sqrt(2 (x^2 + y^2)) = 100 mm for h = 50.
  CHECK(MssdError(Cube(50), {Rigid3d()}, est, kGt) == Approx(100.0).epsilon(1e-12));
  ObjectInfo info;
  info.symmetries_discrete = {quarter};
  CHECK(MssdError(Cube(50), BopSymmetryTransforms(info), est, kGt) == Approx(0.0).margin(1e-9));
}

TEST_CASE("Mspd.LateralShiftIsLargestAtTheNearestPoints", "[metrics]") {
  const Intrinsics k{600, 580, 320, 240};
  const Rigid3d est(kGt.rotation, kGt.translation + Eigen::Vector3d(7, 0, 0));
  // u = fx (x + 7) / z + cx vs fx x / z + cx: shift fx 7 / z, largest at z = 1000 - 50.
  CHECK(MspdError(k, Cube(50), {Rigid3d()}, est, kGt) == Approx(600.0 * 7.0 / 950.0).epsilon(1e-12));
}

TEST_CASE("BopSymmetryTransforms.SamplesAsBop", "[metrics]") {
  ObjectInfo info;
  CHECK(BopSymmetryTransforms(info).size() == 1);
  info.symmetries_discrete = {Rigid3d(ExpSO3(Eigen::Vector3d(M_PI, 0, 0)), Eigen::Vector3d(0, 0, 0))};
  CHECK(BopSymmetryTransforms(info).size() == 2);
  info.symmetries_continuous = {{Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, 0, 5)}};
  const std::vector<Rigid3d> syms = BopSymmetryTransforms(info);
  REQUIRE(syms.size() == 2 * 315);  // ceil(pi / 0.01) = 315 samples, identity included
  CHECK(syms[0].rotation.isApprox(Eigen::Matrix3d::Identity()));
  CHECK(RotationAngleDeg(syms[1].rotation) == Approx(360.0 / 315));
  // Every sample fixes the axis point (0, 0, 5) of the continuous symmetry.
  for (size_t i = 0; i < 315; ++i)
    CHECK((syms[i] * Eigen::Vector3d(0, 0, 5) - Eigen::Vector3d(0, 0, 5)).norm() < 1e-12);
}

// A depth map of `size` with constant depth z in the block [x0, x0 + w) x [y0, y0 + h), 0 elsewhere
// (or `background`).
cv::Mat Block(int x0, int y0, int w, int h, float z, float background = 0.f) {
  cv::Mat d(60, 80, CV_32FC1, cv::Scalar(background));
  d(cv::Rect(x0, y0, w, h)).setTo(z);
  return d;
}

const Intrinsics kK{100, 100, 40, 30};

TEST_CASE("Vsd.DepthOffsetCountsWhenAboveTau", "[metrics]") {
  // Same silhouette, estimate 10 mm deeper: |D_gt - D_est| / 100 = 0.1 * sqrt(1 + x^2 + y^2) >= 0.1.
  const cv::Mat gt = Block(20, 10, 20, 20, 1000);
  const cv::Mat est = Block(20, 10, 20, 20, 1010);
  const VsdCounts c = ComputeVsdCounts(gt, est, gt, kK, 15, 100);
  CHECK(c.union_count == 400);
  CHECK(c.complement_count == 0);
  const std::vector<double> e = VsdErrors(c, {0.05, 0.1, 0.2});
  CHECK(e == std::vector<double>{1.0, 1.0, 0.0});
}

TEST_CASE("Vsd.HalfOverlapGivesTwoThirds", "[metrics]") {
  // Test: the object block A before a background at 2 m; the estimate B is A shifted by 10 px at the
  // same depth, so V_gt = A, V_est = B (in front of the background), |A & B| = 200, |A | B| = 600.
  const cv::Mat test = Block(20, 10, 20, 20, 1000, 2000);
  const cv::Mat gt = Block(20, 10, 20, 20, 1000);
  const cv::Mat est = Block(30, 10, 20, 20, 1000);
  const VsdCounts c = ComputeVsdCounts(test, est, gt, kK, 15, 100);
  CHECK(c.union_count == 600);
  CHECK(c.complement_count == 400);
  for (double e : VsdErrors(c, {0.05, 0.5})) CHECK(e == Approx(400.0 / 600.0));
}

TEST_CASE("Vsd.OccludedAndMissingDepth", "[metrics]") {
  // The estimate B lies 100 mm behind the background where it leaves A: not visible there (delta
  // 15 mm) except where the test has no depth (bop19: visible); in A & B it is visible via V_gt.
  cv::Mat test = Block(20, 10, 20, 20, 1000, 2000);
  test(cv::Rect(40, 10, 5, 20)).setTo(0.f);  // no depth in 100 pixels of B \ A
  const cv::Mat gt = Block(20, 10, 20, 20, 1000);
  const cv::Mat est = Block(30, 10, 20, 20, 2100);
  const VsdCounts c = ComputeVsdCounts(test, est, gt, kK, 15, 100);
  CHECK(c.union_count == 400 + 100);
  CHECK(c.complement_count == 200 + 100);
  for (double e : VsdErrors(c, {0.5})) CHECK(e == Approx(1.0));  // A & B: 1.1 m apart, all costly
  const cv::Mat empty = Block(0, 0, 1, 1, 0);
  CHECK(VsdErrors(ComputeVsdCounts(test, empty, empty, kK, 15, 100), {0.1}) == std::vector<double>{1.0});
}

TEST_CASE("Vsd.SymmetricObjectAtItsTwinHasZeroError", "[metrics]") {
  // Depth renders do not see a symmetry: an estimate equal to the twin renders the same depth.
  const cv::Mat gt = Block(20, 10, 20, 20, 1000);
  const VsdCounts c = ComputeVsdCounts(gt, gt.clone(), gt, kK, 15, 100);
  CHECK(VsdErrors(c, {0.05}) == std::vector<double>{0.0});
}

TEST_CASE("DepthToDistance.Nominal", "[metrics]") {
  const cv::Mat d = Block(0, 0, 80, 60, 1000);
  const cv::Mat dist = DepthToDistance(d, kK);
  CHECK(dist.at<double>(30, 40) == Approx(1000.0));
  CHECK(dist.at<double>(0, 0) == Approx(1000.0 * std::sqrt(1 + 0.16 + 0.09)));
}

}  // namespace
}  // namespace ppc
