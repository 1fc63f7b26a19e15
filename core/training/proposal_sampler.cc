#include "core/training/proposal_sampler.h"

#include <cmath>

#include "core/geometry/so3.h"

namespace ppc {

namespace {

// Rotation about the centre, lateral offset and depth scale together, all scaled by one factor.
Proposal JointProposal(const Rigid3d& gt, double diameter_mm, const ProposalOptions& o, Rng& rng) {
  Proposal p;
  p.kind = ProposalKind::kJoint;
  p.magnitude = o.joint_log_min > 0 ? std::exp(Uniform(rng, std::log(o.joint_log_min), 0.0)) : Uniform(rng, 0.0, 1.0);
  const double angle = Normal(rng, 0.0, o.joint_rotation_sigma_deg * p.magnitude);
  p.cam_from_model.rotation = ExpSO3(RandomUnitVector(rng) * DegToRad(angle)) * gt.rotation;
  const double sigma = o.joint_lateral_sigma_diam * diameter_mm * p.magnitude;
  const Eigen::Vector3d offset(Normal(rng, 0.0, sigma), Normal(rng, 0.0, sigma), 0.0);
  p.cam_from_model.translation =
      (gt.translation + offset) * std::exp(Normal(rng, 0.0, o.joint_depth_log_sigma * p.magnitude));
  return p;
}

}  // namespace

Proposal SampleProposal(const Rigid3d& gt, double diameter_mm, const ProposalOptions& options, Rng& rng) {
  PPC_CHECK_GT(diameter_mm, 0.0);
  Proposal p;
  p.cam_from_model = gt;
  double u = Uniform(rng, 0.0, 1.0);
  if (options.joint_share > 0) {
    if (u < options.joint_share) return JointProposal(gt, diameter_mm, options, rng);
    u = (u - options.joint_share) / (1.0 - options.joint_share);
  }
  if (u < options.rotation_share) {
    const Eigen::Vector3d axis = RandomUnitVector(rng);
    p.kind = ProposalKind::kRotation;
    p.magnitude = Normal(rng, 0.0, options.rotation_sigma_deg);
    // Rotation about an axis through the object centre: R' = exp(w) R, t unchanged.
    p.cam_from_model.rotation = ExpSO3(axis * DegToRad(p.magnitude)) * gt.rotation;
  } else if (u < options.rotation_share + options.lateral_share) {
    const double sigma = options.lateral_sigma_diam * diameter_mm;
    const Eigen::Vector3d offset(Normal(rng, 0.0, sigma), Normal(rng, 0.0, sigma), 0.0);
    p.kind = ProposalKind::kLateral;
    p.magnitude = offset.norm();
    p.cam_from_model.translation += offset;
  } else {
    p.kind = ProposalKind::kDepth;
    p.magnitude = Normal(rng, 0.0, options.depth_log_sigma);
    p.cam_from_model.translation *= std::exp(p.magnitude);
  }
  return p;
}

}  // namespace ppc
