// Training pose proposals from the ground truth (paper appendix A.3): with probability 30 % a
// rotation about a random axis through the object centre, angle ~ N(0, 45 deg); 30 % a lateral
// (camera x, y) translation ~ N(0, 0.1 d); 40 % a relative depth change, t scaled by exp(N(0, 0.05))
// (ARCHITECTURE.md reads the paper's "log 0.05" as a 5 % log-normal spread; scaling the whole of t
// keeps the centre's projection, so the perturbation is purely in depth).
#pragma once

#include "core/geometry/rigid3.h"
#include "core/training/proposal_kind.h"
#include "core/training/train_options.h"
#include "core/util/rng.h"

namespace ppc {

struct Proposal {
  Rigid3d cam_from_model;  // the perturbed pose, mm
  ProposalKind kind = ProposalKind::kDepth;
  double magnitude = 0.0;  // rotation: signed angle in degrees; lateral: |offset| mm; depth: log scale;
                           // joint: the common scale factor in [0, 1)
};

// Draws one proposal around `gt` (cam_from_model, mm) for an object of diameter `diameter_mm`.
Proposal SampleProposal(const Rigid3d& gt, double diameter_mm, const ProposalOptions& options, Rng& rng);

}  // namespace ppc
