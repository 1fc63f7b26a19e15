// Symmetry transforms of an object (BOP models_info.json: model_from_model, mm) and the one check
// that a 3x3 matrix read from a file is a rotation.
#pragma once

#include <Eigen/Core>

#include "core/geometry/rigid3.h"

namespace ppc {

// |R R^T - I| (Frobenius) above which a matrix read from a file is not a rotation: text files
// (BOP's scene_gt.json, results CSVs, models_info.json) print R with a few digits only.
constexpr double kRotationTolerance = 1e-3;

// True if `m` is a rotation within kRotationTolerance (orthonormal, det +1); `ortho_error`
// (optional) receives |m m^T - I|.
bool IsRotation(const Eigen::Matrix3d& m, double* ortho_error = nullptr);

// The model_from_model rotation by `angle_deg` about the line through `offset_mm` along `axis`
// (not necessarily unit): R = AngleAxis(angle, axis / |axis|), t = offset - R offset.
Rigid3d RotationAboutAxis(const Eigen::Vector3d& axis, const Eigen::Vector3d& offset_mm, double angle_deg);

}  // namespace ppc
