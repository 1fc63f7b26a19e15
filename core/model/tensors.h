// The one conversion of the critic's patches (and per-cell maps) from OpenCV images to tensors,
// used by training, refinement and bench alike.
#pragma once

#include <torch/torch.h>

#include <opencv2/core.hpp>
#include <vector>

namespace ppc {

// N x 3 x S x S float RGB in [0, 1] (the critic's input) from N S x S CV_8UC3 RGB images.
torch::Tensor RgbToTensor(const std::vector<cv::Mat>& images);

// N x 1 x G x G float from N G x G CV_32FC1 maps (segmentation and mismatch targets).
torch::Tensor MapsToTensor(const std::vector<cv::Mat>& maps);

}  // namespace ppc
