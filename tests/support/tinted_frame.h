// A frame of one object for the colour-matching tests (critic.colour_match, sample.colour_match):
// the object rendered by ppc's renderer over a flat grey backdrop, and the same frame with a camera's
// colour cast (a per-channel gain and a raised black level).
#pragma once

#include <opencv2/core.hpp>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"
#include "core/render/renderer.h"

namespace ppc::testing {

struct ObjectFrame {
  cv::Mat rgb;         // CV_8UC3: the rendering inside the silhouette, grey (90) outside
  cv::Mat silhouette;  // CV_8UC1, 255 where the object is
};

// `mesh_id` of `renderer` at `pose`, width x height, depth range 0.5-1.5 x the pose's depth.
ObjectFrame RenderOnGrey(
    Renderer& renderer, int mesh_id, const Rigid3d& pose, const Intrinsics& k, int width, int height);

// x * gain + black per channel, saturating to 8 bits.
cv::Mat Tint(const cv::Mat& rgb, const cv::Scalar& gain, const cv::Scalar& black);

}  // namespace ppc::testing
