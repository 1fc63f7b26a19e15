#include "train/proposal_sampler.h"

#include <cmath>

#include "core/geometry/so3.h"

namespace ppc {

Proposal SampleProposal(const Rigid3d& gt, double diameter_mm, const ProposalOptions& options, Rng& rng) {
  PPC_CHECK_GT(diameter_mm, 0.0);
  Proposal p;
  p.cam_from_model = gt;
  const double u = Uniform(rng, 0.0, 1.0);
  if (u < options.rotation_share) {
    Eigen::Vector3d axis(Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1));
    while (axis.norm() < 1e-9) axis = Eigen::Vector3d(Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1));
    p.kind = ProposalKind::kRotation;
    p.magnitude = Normal(rng, 0.0, options.rotation_sigma_deg);
    // Rotation about an axis through the object centre: R' = exp(w) R, t unchanged.
    p.cam_from_model.rotation = ExpSO3(axis.normalized() * DegToRad(p.magnitude)) * gt.rotation;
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
