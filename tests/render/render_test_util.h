// Helpers for the renderer tests: exact ray-cast references and image comparisons.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/geometry/intrinsics.h"

namespace ppc::testing {

// CV_8UC1 0/255 mask of the pixels whose centre ray hits the sphere (centre in the camera frame, mm).
cv::Mat RaycastSphereMask(
    const Intrinsics& k, int width, int height, const Eigen::Vector3d& centre_in_cam, double radius_mm);

// Intersection over union of two 0/non-0 masks of the same size.
double MaskIoU(const cv::Mat& a, const cv::Mat& b);

// Number of pixels where two images of the same size and type differ.
int CountDifferentPixels(const cv::Mat& a, const cv::Mat& b);

}  // namespace ppc::testing
