#include "core/synth/sensor.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/util/check.h"

namespace ppc {

void SensorOptions::Check() const {
  PPC_CHECK_MSG(0.0 <= blur_share && blur_share <= 1.0, "sensor.blur_share: 0..1");
  PPC_CHECK_MSG(0.0 <= blur_sigma_min_px && blur_sigma_min_px <= blur_sigma_max_px && blur_sigma_max_px <= 20.0,
                "sensor.blur_sigma_min_px / blur_sigma_max_px: 0 <= min <= max <= 20");
  PPC_CHECK_MSG(0.0 <= motion_share && motion_share <= 1.0, "sensor.motion_share: 0..1");
  PPC_CHECK_MSG(1.0 <= motion_min_px && motion_min_px <= motion_max_px && motion_max_px <= 64.0,
                "sensor.motion_min_px / motion_max_px: 1 <= min <= max <= 64");
  PPC_CHECK_MSG(0.0 <= white_balance_sigma && white_balance_sigma <= 1.0, "sensor.white_balance_sigma: 0..1");
  PPC_CHECK_MSG(0.0 <= read_noise_max && read_noise_max <= 64.0, "sensor.read_noise_max: 0..64 (0..255 scale)");
  PPC_CHECK_MSG(0.0 <= shot_noise_max && shot_noise_max <= 16.0, "sensor.shot_noise_max: 0..16");
  PPC_CHECK_MSG(0.1 <= gamma_min && gamma_min <= gamma_max && gamma_max <= 10.0,
                "sensor.gamma_min / gamma_max: 0.1 <= min <= max <= 10");
  PPC_CHECK_MSG(0.0 <= contrast_max && contrast_max <= 1.0, "sensor.contrast_max: 0..1 (keeps the curve monotonic)");
  PPC_CHECK_MSG(0.0 <= jpeg_share && jpeg_share <= 1.0, "sensor.jpeg_share: 0..1");
  PPC_CHECK_MSG(1 <= jpeg_quality_min && jpeg_quality_min <= jpeg_quality_max && jpeg_quality_max <= 100,
                "sensor.jpeg_quality_min / jpeg_quality_max: 1 <= min <= max <= 100");
}

cv::Mat MotionKernel(double length_px, double angle_rad) {
  const int half = static_cast<int>(std::ceil(length_px / 2));
  const int size = 2 * half + 1;
  cv::Mat k = cv::Mat::zeros(size, size, CV_32F);
  // Samples along the segment, bilinearly splatted, so any angle and length gives a smooth streak.
  const int steps = std::max(2, static_cast<int>(std::ceil(4 * length_px)));
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  for (int i = 0; i < steps; ++i) {
    const double t = (static_cast<double>(i) / (steps - 1) - 0.5) * (length_px - 1);
    const double x = half + t * c, y = half + t * s;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const int xx = x0 + dx, yy = y0 + dy;
        if (xx < 0 || yy < 0 || xx >= size || yy >= size) continue;
        k.at<float>(yy, xx) += static_cast<float>((dx ? fx : 1 - fx) * (dy ? fy : 1 - fy));
      }
  }
  return k / cv::sum(k)[0];
}

void ApplySensor(const SensorOptions& o, Rng& rng, cv::Mat* rgb) {
  if (!o.enabled()) return;
  PPC_CHECK_EQ(rgb->type(), CV_8UC3);
  cv::Mat f;
  rgb->convertTo(f, CV_32FC3, 1.0 / 255.0);
  if (o.blur_share > 0 && Bernoulli(rng, o.blur_share)) {
    if (Bernoulli(rng, o.motion_share)) {
      const double length = Uniform(rng, o.motion_min_px, o.motion_max_px);
      const double angle = Uniform(rng, 0.0, M_PI);
      cv::filter2D(f, f, -1, MotionKernel(length, angle), cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    } else {
      const double sigma = Uniform(rng, o.blur_sigma_min_px, o.blur_sigma_max_px);
      if (sigma > 0) cv::GaussianBlur(f, f, cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT);
    }
  }
  if (o.white_balance_sigma > 0) {
    double g[3], mean = 0;
    for (double& x : g) mean += (x = std::exp(Normal(rng, 0.0, o.white_balance_sigma))) / 3;
    f = f.mul(cv::Scalar(g[0] / mean, g[1] / mean, g[2] / mean));
  }
  if (o.read_noise_max > 0 || o.shot_noise_max > 0) {
    const double read = o.read_noise_max > 0 ? Uniform(rng, 0.0, o.read_noise_max) / 255.0 : 0.0;
    const double shot = o.shot_noise_max > 0 ? Uniform(rng, 0.0, o.shot_noise_max) / 255.0 : 0.0;
    PixelNormals normal(rng());  // one seed drawn here: the per-pixel draws do not shift what follows
    const float read2 = static_cast<float>(read * read), shot_f = static_cast<float>(shot);
    for (int y = 0; y < f.rows; ++y) {
      float* p = f.ptr<float>(y);
      for (int x = 0; x < 3 * f.cols; ++x) {
        const float v = std::max(0.0f, p[x]);
        p[x] = v + std::sqrt(read2 + shot_f * v) * normal.Next();
      }
    }
  }
  const bool tone = o.gamma_min != 1.0 || o.gamma_max != 1.0 || o.contrast_max > 0;
  if (tone) {
    const double gamma = Uniform(rng, o.gamma_min, o.gamma_max);
    const double contrast = o.contrast_max > 0 ? Uniform(rng, -o.contrast_max, o.contrast_max) : 0.0;
    // A 4096-entry table over [0, 1]: the curve is smooth, the table's step below an 8-bit level.
    constexpr int kTable = 4096;
    std::vector<float> table(kTable + 1);
    for (int i = 0; i <= kTable; ++i) {
      const double v = std::pow(static_cast<double>(i) / kTable, gamma);
      table[i] = static_cast<float>((1 - contrast) * v + contrast * v * v * (3 - 2 * v));
    }
    for (int y = 0; y < f.rows; ++y) {
      auto* p = f.ptr<float>(y);
      for (int x = 0; x < 3 * f.cols; ++x) {
        const float v = std::min(1.0f, std::max(0.0f, p[x])) * kTable;
        const int i = std::min(kTable - 1, static_cast<int>(v));
        p[x] = table[i] + (v - i) * (table[i + 1] - table[i]);
      }
    }
  }
  f.convertTo(*rgb, CV_8UC3, 255.0);  // rounds and saturates
  if (o.jpeg_share > 0 && Bernoulli(rng, o.jpeg_share)) {
    const int quality = UniformInt(rng, o.jpeg_quality_min, o.jpeg_quality_max);
    std::vector<unsigned char> bytes;
    cv::Mat bgr;
    cv::cvtColor(*rgb, bgr, cv::COLOR_RGB2BGR);
    PPC_CHECK(cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, quality}));
    cv::cvtColor(cv::imdecode(bytes, cv::IMREAD_COLOR), *rgb, cv::COLOR_BGR2RGB);
  }
}

}  // namespace ppc
