// The camera between the scene and the stored image, randomised per frame (issue 12 part 3: the
// synthetic observations looked like no real camera's): optics blur (defocus or motion), white
// balance, shot and read noise, a tone curve (gamma and contrast) and JPEG compression, applied in
// that order to the composited frame after the paper's HSV noise. Every knob is off by default
// (the paper's observations); a frame draws from its generator only for the knobs that are on, so
// turning one on leaves every other random choice of a config as it was.
#pragma once

#include <opencv2/core.hpp>

#include "core/util/rng.h"

namespace ppc {

struct SensorOptions {
  // Optics: in blur_share of the frames a whole-image blur, a motion streak (motion_share of the
  // blurred frames: a line of U(motion_min_px, motion_max_px) pixels at a uniform angle) or else a
  // defocus (Gaussian, sigma U(blur_sigma_min_px, blur_sigma_max_px)).
  double blur_share = 0.0;
  double blur_sigma_min_px = 0.5, blur_sigma_max_px = 1.5;
  double motion_share = 0.5;
  double motion_min_px = 3.0, motion_max_px = 9.0;
  // White balance: per-channel gains exp(N(0, white_balance_sigma)), normalised to a mean of one.
  double white_balance_sigma = 0.0;
  // Noise on the 0..255 scale: read noise sigma U(0, read_noise_max), shot noise of variance
  // k * value with k U(0, shot_noise_max) (photon noise grows with the signal).
  double read_noise_max = 0.0;
  double shot_noise_max = 0.0;
  // Tone curve: value^gamma, gamma U(gamma_min, gamma_max), then a contrast S-curve
  // (1 - c) v + c (3 v^2 - 2 v^3) with c U(-contrast_max, contrast_max) (negative: flatter).
  double gamma_min = 1.0, gamma_max = 1.0;
  double contrast_max = 0.0;
  // In jpeg_share of the frames a JPEG round trip at quality U{jpeg_quality_min..jpeg_quality_max}.
  double jpeg_share = 0.0;
  int jpeg_quality_min = 30, jpeg_quality_max = 90;

  bool enabled() const {
    return blur_share > 0 || white_balance_sigma > 0 || read_noise_max > 0 || shot_noise_max > 0 || gamma_min != 1.0 ||
           gamma_max != 1.0 || contrast_max > 0 || jpeg_share > 0;
  }
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("blur_share", blur_share);
    v("blur_sigma_min_px", blur_sigma_min_px);
    v("blur_sigma_max_px", blur_sigma_max_px);
    v("motion_share", motion_share);
    v("motion_min_px", motion_min_px);
    v("motion_max_px", motion_max_px);
    v("white_balance_sigma", white_balance_sigma);
    v("read_noise_max", read_noise_max);
    v("shot_noise_max", shot_noise_max);
    v("gamma_min", gamma_min);
    v("gamma_max", gamma_max);
    v("contrast_max", contrast_max);
    v("jpeg_share", jpeg_share);
    v("jpeg_quality_min", jpeg_quality_min);
    v("jpeg_quality_max", jpeg_quality_max);
  }
};

// Applies the camera of `options` to an 8-bit RGB frame in place, drawing from `rng` only for the
// knobs that are on.
void ApplySensor(const SensorOptions& options, Rng& rng, cv::Mat* rgb);

// The normalised line kernel of a motion streak `length_px` long at `angle_rad` (odd size, sums to 1).
cv::Mat MotionKernel(double length_px, double angle_rad);

}  // namespace ppc
