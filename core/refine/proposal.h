// Preparing a pose proposal for refinement: the status of a proposal that cannot be refined,
// the negative-depth correction of the paper's appendix ("Negative Depth Correction of Pose
// Proposals") and the symmetric twin of a proposal for symmetric objects.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"
#include "core/geometry/symmetry.h"

namespace ppc {

enum class RefineStatus {
  kOk,            // refined
  kNonFinite,     // the proposal holds NaN/inf: passed through unchanged
  kOutsideImage,  // the object does not project into the image: passed through unchanged
  kFailed,        // the error function threw or returned non-finite values: passed through
};

// "ok", "non_finite", "outside_image", "failed".
const char* RefineStatusName(RefineStatus status);

// t -> -t, R -> Rz(180 deg) R: a pose in front of the camera whose projection equals that of
// `cam_from_model` on the plane through the object centre parallel to the image plane.
Rigid3d CorrectNegativeDepth(const Rigid3d& cam_from_model);

// kOk if the proposal is finite, its centre lies in front of the camera (z > 1 mm) and its zoom
// window (side `zoom_scale` x projected diameter) overlaps the width x height image.
RefineStatus CheckProposal(
    const Rigid3d& cam_from_model, const Intrinsics& k, int width, int height, double diameter_mm, double zoom_scale);

// The twin used for a symmetric object: the first discrete symmetry if there is one, else
// 180 degrees about the first continuous axis; nullopt for an asymmetric object.
// @param discrete          model_from_model symmetries, identity excluded (models_info)
// @param continuous_axes   unit axes of the continuous symmetries, with their offsets (mm)
std::optional<Rigid3d> SymmetricTwin(const std::vector<Rigid3d>& discrete,
                                     const std::vector<Eigen::Vector3d>& continuous_axes,
                                     const std::vector<Eigen::Vector3d>& continuous_offsets_mm);

}  // namespace ppc
