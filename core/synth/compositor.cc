#include "core/synth/compositor.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/util/check.h"

namespace ppc {
namespace {

cv::Mat Blur(const cv::Mat& m, double sigma) {
  if (sigma <= 0) return m.clone();
  cv::Mat out;
  cv::GaussianBlur(m, out, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  return out;
}

// Premultiplied blur: the colours of `rgb` inside `alpha` blurred without pulling in outside pixels.
cv::Mat BlurInside(const cv::Mat& rgb, const cv::Mat& alpha, double sigma) {
  if (sigma <= 0) return rgb.clone();
  cv::Mat alpha3, num, den;
  cv::merge(std::vector<cv::Mat>(3, alpha), alpha3);
  num = Blur(rgb.mul(alpha3), sigma);
  den = Blur(alpha3, sigma);
  cv::Mat out = rgb.clone();
  const cv::Mat inside = alpha3 > 0.0f;
  cv::Mat ratio = num / cv::max(den, 1e-6f);
  ratio.copyTo(out, inside);
  return out;
}

}  // namespace

cv::Mat CompositeOverBackground(const cv::Mat& render,
                                const cv::Mat& layer,
                                const cv::Mat& background,
                                double object_sigma_px,
                                double border_sigma_px) {
  PPC_CHECK_EQ(render.type(), CV_8UC3);
  PPC_CHECK_EQ(layer.type(), CV_8UC1);
  PPC_CHECK_EQ(background.type(), CV_8UC3);
  PPC_CHECK(render.size() == layer.size() && render.size() == background.size());
  cv::Mat rgb, bg, alpha;
  render.convertTo(rgb, CV_32FC3);
  background.convertTo(bg, CV_32FC3);
  layer.convertTo(alpha, CV_32FC1, 1.0 / 255.0);
  rgb = BlurInside(rgb, alpha, object_sigma_px);
  // Border blend: out = blur(alpha * obj) + (1 - blur(alpha)) * bg, i.e. a soft alpha whose colour
  // near the border is the object's own (premultiplied), never the black render background.
  cv::Mat alpha3;
  cv::merge(std::vector<cv::Mat>(3, alpha), alpha3);
  const cv::Mat fg = Blur(rgb.mul(alpha3), border_sigma_px);
  const cv::Mat soft = Blur(alpha3, border_sigma_px);
  cv::Mat out = fg + bg.mul(cv::Scalar::all(1.0) - soft);
  cv::Mat out8;
  out.convertTo(out8, CV_8UC3);
  return out8;
}

void ApplyHsvNoise(const HsvNoiseOptions& options, Rng& rng, cv::Mat* rgb) {
  if (!options.enabled) return;
  PPC_CHECK_EQ(rgb->type(), CV_8UC3);
  cv::Mat f, hsv;
  rgb->convertTo(f, CV_32FC3, 1.0 / 255.0);
  cv::cvtColor(f, hsv, cv::COLOR_RGB2HSV);  // H in [0, 360), S, V in [0, 1]
  const float dh = static_cast<float>(Normal(rng, 0.0, options.hue_sigma_deg));
  const float gs = static_cast<float>(1.0 + Normal(rng, 0.0, options.saturation_sigma));
  const float gv = static_cast<float>(1.0 + Normal(rng, 0.0, options.value_sigma));
  const float pixel = static_cast<float>(options.pixel_sigma / 255.0);
  for (int y = 0; y < hsv.rows; ++y) {
    auto* p = hsv.ptr<cv::Vec3f>(y);
    for (int x = 0; x < hsv.cols; ++x) {
      float h = std::fmod(p[x][0] + dh, 360.0f);
      p[x][0] = h < 0 ? h + 360.0f : h;
      p[x][1] = std::min(1.0f, std::max(0.0f, p[x][1] * gs));
      const float n = pixel > 0 ? pixel * static_cast<float>(Normal(rng, 0.0, 1.0)) : 0.0f;
      p[x][2] = std::min(1.0f, std::max(0.0f, p[x][2] * gv + n));
    }
  }
  cv::cvtColor(hsv, f, cv::COLOR_HSV2RGB);
  f.convertTo(*rgb, CV_8UC3, 255.0);
}

}  // namespace ppc
