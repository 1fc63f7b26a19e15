#include "core/training/proposal_sampler.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/geometry/reprojection.h"
#include "core/geometry/so3.h"
#include "core/geometry/zoom_in.h"
#include "core/training/val_metrics.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

TEST_CASE("ProposalSampler.SharesAndSpreads", "[train]") {
  Rng rng = testing::SeededRng("ProposalSampler.SharesAndSpreads");
  const Rigid3d gt(RandomRotation(rng), Eigen::Vector3d(30, -20, 900));
  const double d = 150;
  const int n = 20000;
  int counts[3] = {0, 0, 0};
  double angle2 = 0, lateral2 = 0, log2 = 0;
  for (int i = 0; i < n; ++i) {
    const Proposal p = SampleProposal(gt, d, ProposalOptions{}, rng);
    const Eigen::Vector3d dt = p.cam_from_model.translation - gt.translation;
    const double angle = RotationAngleDeg(p.cam_from_model.rotation * gt.rotation.transpose());
    switch (p.kind) {
      case ProposalKind::kRotation:
        ++counts[0];
        angle2 += p.magnitude * p.magnitude;
        CHECK(dt.norm() < 1e-9);  // about the object centre
        CHECK(angle ==
              Approx(std::min(std::abs(std::fmod(p.magnitude, 360.0)), 360 - std::abs(std::fmod(p.magnitude, 360.0))))
                  .margin(1e-4));
        break;
      case ProposalKind::kLateral:
        ++counts[1];
        lateral2 += dt.x() * dt.x() + dt.y() * dt.y();
        CHECK(dt.z() == 0.0);
        CHECK((p.cam_from_model.rotation - gt.rotation).norm() < 1e-12);
        break;
      case ProposalKind::kDepth:
        ++counts[2];
        log2 += std::pow(std::log(p.cam_from_model.translation.z() / gt.translation.z()), 2);
        // Depth only: the centre's direction is kept.
        CHECK(p.cam_from_model.translation.normalized().dot(gt.translation.normalized()) == Approx(1.0));
        break;
      case ProposalKind::kJoint:
        FAIL("joint_share = 0 (the paper) drew a joint proposal");
        break;
    }
  }
  CHECK(counts[0] / double(n) == Approx(0.3).margin(0.015));
  CHECK(counts[1] / double(n) == Approx(0.3).margin(0.015));
  CHECK(counts[2] / double(n) == Approx(0.4).margin(0.015));
  CHECK(std::sqrt(angle2 / counts[0]) == Approx(45.0).epsilon(0.03));
  CHECK(std::sqrt(lateral2 / (2 * counts[1])) == Approx(0.1 * d).epsilon(0.03));
  CHECK(std::sqrt(log2 / counts[2]) == Approx(0.05).epsilon(0.03));
}

TEST_CASE("ProposalSampler.JointMixture", "[train]") {
  Rng rng = testing::SeededRng("ProposalSampler.JointMixture");
  const Rigid3d gt(RandomRotation(rng), Eigen::Vector3d(30, -20, 900));
  ProposalOptions o;
  o.joint_share = 0.4;
  const int n = 20000;
  int joint = 0, rotation = 0;
  double max_angle = 0, angle2 = 0;
  for (int i = 0; i < n; ++i) {
    const Proposal p = SampleProposal(gt, 150, o, rng);
    if (p.kind == ProposalKind::kRotation) ++rotation;
    if (p.kind != ProposalKind::kJoint) continue;
    ++joint;
    CHECK(p.magnitude >= 0.0);
    CHECK(p.magnitude < 1.0);
    // Every parameter moves at once, by at most a few sigmas of the joint scale.
    const double angle = RotationAngleDeg(p.cam_from_model.rotation * gt.rotation.transpose());
    max_angle = std::max(max_angle, angle);
    angle2 += angle * angle;
    CHECK(angle > 0.0);
    CHECK(p.cam_from_model.translation.z() != gt.translation.z());
    CHECK(p.cam_from_model.translation.x() != gt.translation.x());
  }
  CHECK(joint / double(n) == Approx(0.4).margin(0.015));
  CHECK(rotation / double(n) == Approx(0.6 * 0.3).margin(0.015));  // the paper's shares of the rest
  CHECK(max_angle < 6 * o.joint_rotation_sigma_deg);
  // angle = |N(0, sigma u)| about a random axis, u ~ U(0, 1): E[angle^2] = sigma^2 / 3.
  CHECK(std::sqrt(angle2 / joint) == Approx(o.joint_rotation_sigma_deg / std::sqrt(3.0)).epsilon(0.05));
}

TEST_CASE("ProposalSampler.LogUniformJointFactor", "[train]") {
  Rng rng = testing::SeededRng("ProposalSampler.LogUniformJointFactor");
  const Rigid3d gt(RandomRotation(rng), Eigen::Vector3d(30, -20, 900));
  ProposalOptions o;
  o.joint_share = 0.9;
  o.joint_log_min = 0.01;
  int joint = 0, below_tenth = 0;
  double angle2 = 0;
  for (int i = 0; i < 20000; ++i) {
    const Proposal p = SampleProposal(gt, 150, o, rng);
    if (p.kind != ProposalKind::kJoint) continue;
    ++joint;
    CHECK(p.magnitude >= 0.01);
    CHECK(p.magnitude < 1.0);
    if (p.magnitude < 0.1) ++below_tenth;
    const double angle = RotationAngleDeg(p.cam_from_model.rotation * gt.rotation.transpose());
    angle2 += angle * angle;
  }
  // log-uniform on [0.01, 1): P(u < 0.1) = log(10) / log(100) = 1/2; E[u^2] = (1 - 1e-4) / (2 ln 100).
  CHECK(below_tenth / double(joint) == Approx(0.5).margin(0.015));
  CHECK(std::sqrt(angle2 / joint) ==
        Approx(o.joint_rotation_sigma_deg * std::sqrt((1 - 1e-4) / (2 * std::log(100.0)))).epsilon(0.05));
}

TEST_CASE("TrainTarget.HandComputedLateralShift", "[train]") {
  // A pure lateral shift dx at depth z moves every point by fx' dx / z' patch pixels... for points
  // at the centre's depth. A one-point "model" at the origin gives the closed form exactly:
  // the patch of side 1.2 d f / z maps to 512 px, so the error is dx f / z * 512 / (1.2 d f / z)
  // = 512 dx / (1.2 d), whatever f and z.
  const Intrinsics k{600, 600, 320, 240};
  const Eigen::Matrix3Xd origin = Eigen::Matrix3Xd::Zero(3, 1);
  const Rigid3d gt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 800));
  const Rigid3d est(Eigen::Matrix3d::Identity(), Eigen::Vector3d(12, 0, 800));
  const double e = PatchReprojectionErrorPx(k, origin, 100.0, 1.2, 512, est, gt);
  CHECK(e == Approx(512.0 * 12 / (1.2 * 100)));  // 51.2 px, saturated to 50 in training
}

ValPrediction Prediction(double truth, double predicted, ProposalKind kind, int group = -1) {
  ValPrediction p;
  p.kind = kind;
  p.true_px = truth;
  p.predicted_px = predicted;
  p.group = group;
  return p;
}

TEST_CASE("ValMetrics.SpearmanKnownValues", "[train]") {
  CHECK(SpearmanRho({1, 2, 3, 4}, {10, 20, 30, 40}) == Approx(1.0));
  CHECK(SpearmanRho({1, 2, 3, 4}, {4, 3, 2, 1}) == Approx(-1.0));
  CHECK(SpearmanRho({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}) == Approx(0.8));  // 1 - 6*4/(5*24)
  CHECK(SpearmanRho({1, 1, 2}, {1, 2, 3}) == Approx(0.8660254));        // ties: mean ranks
  const ValMetrics m = ComputeValMetrics({1, 5, 30}, {2, 5, 50}, {2, 5, 80});
  CHECK(m.mae_px == Approx((1 + 0 + 20) / 3.0));
  CHECK(m.count_near == 2);
  CHECK(m.spearman_near == Approx(1.0));
}

TEST_CASE("ValMetrics.NearSpearmanByKind", "[train]") {
  // Depth samples ranked backwards, joint ones in order; the far joint (40 px) and the lone
  // rotation sample near (one sample: rho 0) do not change either kind's rank correlation.
  const auto s = [](ProposalKind k, double truth, double predicted) { return Prediction(truth, predicted, k); };
  const std::vector<ValPrediction> v = {s(ProposalKind::kDepth, 2, 9),  s(ProposalKind::kDepth, 4, 7),
                                        s(ProposalKind::kDepth, 6, 5),  s(ProposalKind::kJoint, 1, 2),
                                        s(ProposalKind::kJoint, 5, 3),  s(ProposalKind::kJoint, 9, 8),
                                        s(ProposalKind::kJoint, 40, 1), s(ProposalKind::kRotation, 3, 3)};
  const auto by_kind = NearSpearmanByKind(v, 10.0);
  REQUIRE(by_kind.size() == 3);  // no lateral sample: no entry
  CHECK(by_kind.at(ProposalKind::kDepth).spearman == Approx(-1.0));
  CHECK(by_kind.at(ProposalKind::kDepth).count == 3);
  CHECK(by_kind.at(ProposalKind::kJoint).spearman == Approx(1.0));
  CHECK(by_kind.at(ProposalKind::kJoint).count == 3);
  CHECK(by_kind.at(ProposalKind::kRotation).spearman == 0.0);
  CHECK(by_kind.at(ProposalKind::kRotation).count == 1);
  CHECK(NearSpearmanByKind(v, 5.5).at(ProposalKind::kJoint).spearman == Approx(1.0));  // 1 and 5 px only
}

TEST_CASE("ValMetrics.FrameRanking", "[train]") {
  const auto s = [](int group, double truth, double predicted) {
    return Prediction(truth, predicted, ProposalKind::kDepth, group);
  };
  // Frame 0 in order (rho 1), frame 1 backwards (rho -1), frame 2 one pose (no rho), frame 3 equal
  // truths (no rho); ungrouped samples are left out. Near pairs (< 10 px, apart > 1 px): frame 0
  // (2, 5) right, (2, 30) and (5, 30) too far; frame 1 (1, 4) wrong, (1, 8) wrong, (4, 8) wrong;
  // frame 3's pair is 0 px apart. A tie in the estimate counts half: frame 4's (3, 6) at 7 px both.
  const std::vector<ValPrediction> v = {s(0, 2, 1), s(0, 5, 3),  s(0, 30, 9), s(1, 1, 9), s(1, 4, 8),
                                        s(1, 8, 7), s(2, 3, 1),  s(3, 6, 1),  s(3, 6, 2), s(4, 3, 7),
                                        s(4, 6, 7), s(-1, 1, 5), s(-1, 2, 4)};
  const FrameRanking r = ComputeFrameRanking(v, 10.0, 1.0);
  CHECK(r.frames == 3);                                // frames 0, 1 and 4
  CHECK(r.spearman == Approx((1.0 - 1.0 + 0.0) / 3));  // frame 4: constant estimate, rho 0
  CHECK(r.pairs_near == 5);
  CHECK(r.pair_order_near == Approx((1 + 0 + 0 + 0 + 0.5) / 5.0));
  CHECK(ComputeFrameRanking({s(-1, 1, 2), s(-1, 3, 4)}).frames == 0);
}

}  // namespace
}  // namespace ppc
