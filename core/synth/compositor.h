// Compositing of rendered objects over a background (paper appendix): a Gaussian blur of the whole
// object (Hinterstoisser et al. 2018), then a blurred border that blends object and background
// (Dwibedi et al. 2017), and optional HSV noise over the observed image.
#pragma once

#include <opencv2/core.hpp>

#include "core/synth/datagen_options.h"
#include "core/util/rng.h"

namespace ppc {

// Pastes the rendered pixels selected by `layer` over `background`.
// @param render         CV_8UC3 RGB render (black where empty)
// @param layer          CV_8UC1 0/255: the pixels that show rendered objects
// @param background     CV_8UC3 RGB, same size
// @param object_sigma_px sigma of the blur inside the layer (colours do not bleed in from outside); 0: none
// @param border_sigma_px sigma of the alpha blur at the layer border; 0: hard edges
// @return CV_8UC3 RGB observation
cv::Mat CompositeOverBackground(const cv::Mat& render,
                                const cv::Mat& layer,
                                const cv::Mat& background,
                                double object_sigma_px,
                                double border_sigma_px);

// Adds HSV noise to `rgb` in place: hue shifted by N(0, hue_sigma_deg), saturation and value scaled
// by 1 + N(0, sigma), per-pixel value noise N(0, pixel_sigma). No-op unless options.enabled.
void ApplyHsvNoise(const HsvNoiseOptions& options, Rng& rng, cv::Mat* rgb);

}  // namespace ppc
