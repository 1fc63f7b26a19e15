#include "core/refine/proposal.h"

#include "core/geometry/so3.h"
#include "core/util/check.h"

namespace ppc {

const char* RefineStatusName(RefineStatus status) {
  switch (status) {
    case RefineStatus::kOk:
      return "ok";
    case RefineStatus::kNonFinite:
      return "non_finite";
    case RefineStatus::kOutsideImage:
      return "outside_image";
    case RefineStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

Rigid3d CorrectNegativeDepth(const Rigid3d& cam_from_model) {
  const Eigen::Matrix3d rz180 = Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
  return {rz180 * cam_from_model.rotation, -cam_from_model.translation};
}

RefineStatus CheckProposal(
    const Rigid3d& cam_from_model, const Intrinsics& k, int width, int height, double diameter_mm, double zoom_scale) {
  if (!cam_from_model.AllFinite()) return RefineStatus::kNonFinite;
  const Eigen::Vector3d& t = cam_from_model.translation;
  if (t.z() <= 1.0) return RefineStatus::kOutsideImage;
  const Eigen::Vector2d c = k.Project(t);
  const double half = 0.5 * zoom_scale * diameter_mm * 0.5 * (k.fx + k.fy) / t.z();
  if (!c.allFinite() || !std::isfinite(half)) return RefineStatus::kNonFinite;
  const bool overlaps =
      c.x() + half > -0.5 && c.x() - half < width - 0.5 && c.y() + half > -0.5 && c.y() - half < height - 0.5;
  return overlaps ? RefineStatus::kOk : RefineStatus::kOutsideImage;
}

std::optional<Rigid3d> SymmetricTwin(const std::vector<Rigid3d>& discrete,
                                     const std::vector<Eigen::Vector3d>& continuous_axes,
                                     const std::vector<Eigen::Vector3d>& continuous_offsets_mm) {
  if (!discrete.empty()) return discrete.front();
  if (continuous_axes.empty()) return std::nullopt;
  PPC_CHECK_EQ(continuous_axes.size(), continuous_offsets_mm.size());
  return RotationAboutAxis(continuous_axes.front(), continuous_offsets_mm.front(), 180.0);
}

}  // namespace ppc
