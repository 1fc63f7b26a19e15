// The zoom-in operator Z_theta of the paper (sec. 3, Part I): a square window centred on the
// projection of the object centre t, of side `scale` x the projected object diameter, warped
// bilinearly into an N x N patch (zero outside the frame). All pixel coordinates are OpenCV's
// (pixel centres at integers).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"

namespace ppc {

struct ZoomWindow {
  Eigen::Vector2d center_px = Eigen::Vector2d::Zero();  // projection of the object centre
  double side_px = 0.0;                                 // window side in image pixels

  // Maps image pixels to patch pixels of an N x N patch: u' = a u + b (same a for both axes).
  double Scale(int patch_size) const { return patch_size / side_px; }
  Eigen::Vector2d ToPatch(const Eigen::Vector2d& uv, int patch_size) const;
  Eigen::Vector2d FromPatch(const Eigen::Vector2d& uv_patch, int patch_size) const;
  // 2 x 3 affine matrix image -> patch, as cv::warpAffine takes it.
  cv::Mat AffineToPatch(int patch_size) const;
};

// The window for an object of diameter `diameter_mm` at pose `cam_from_model`.
// Throws std::invalid_argument if the object centre is not in front of the camera (z <= 0).
// @param k             camera intrinsics of the full image
// @param cam_from_model pose, translation in mm
// @param diameter_mm   object diameter (models_info)
// @param scale         window side / projected diameter (paper: 1.2)
ZoomWindow ComputeZoomWindow(const Intrinsics& k, const Rigid3d& cam_from_model, double diameter_mm, double scale);

// Intrinsics of the N x N patch: the camera whose image is exactly the warped patch, so a
// renderer with these intrinsics renders the patch directly.
Intrinsics PatchIntrinsics(const Intrinsics& k, const ZoomWindow& window, int patch_size);

// Bilinear warp of `image` (any type/channels) into the N x N patch; pixels outside the image are 0.
// Use cv::INTER_NEAREST for masks and instance ids.
cv::Mat WarpToPatch(const cv::Mat& image,
                    const ZoomWindow& window,
                    int patch_size,
                    int interpolation = cv::INTER_LINEAR);

}  // namespace ppc
