#include "train/curves.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/io/image.h"
#include "core/util/check.h"
#include "core/util/fs.h"

namespace ppc {
namespace {

struct Series {
  std::vector<double> y;
  cv::Scalar colour;
  std::string label;
};

std::string Format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

// One panel: axes box at `area`, x = epochs, y from the data range (or [lo, hi] if given).
void DrawPanel(cv::Mat& img,
               const cv::Rect& area,
               const std::vector<int>& x,
               const std::vector<Series>& series,
               const std::string& y_label,
               double lo,
               double hi) {
  if (lo >= hi) {
    lo = 1e300;
    hi = -1e300;
    for (const auto& s : series)
      for (double v : s.y) lo = std::min(lo, v), hi = std::max(hi, v);
    if (hi - lo < 1e-9) hi = lo + 1.0;
    lo -= 0.05 * (hi - lo);
    hi += 0.05 * (hi - lo);
  }
  const int x0 = x.front(), x1 = std::max(x.back(), x0 + 1);
  const auto px = [&](int e) { return area.x + (e - x0) * area.width / (x1 - x0); };
  const auto py = [&](double v) { return area.y + area.height - static_cast<int>((v - lo) / (hi - lo) * area.height); };
  const cv::Scalar black(0, 0, 0), grey(200, 200, 200);
  for (int t = 0; t <= 4; ++t) {
    const double v = lo + (hi - lo) * t / 4.0;
    cv::line(img, {area.x, py(v)}, {area.x + area.width, py(v)}, grey, 1);
    cv::putText(img, Format(v), {area.x - 55, py(v) + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1, cv::LINE_AA);
  }
  for (int t = 0; t <= 4; ++t) {
    const int e = x0 + (x1 - x0) * t / 4;
    cv::putText(img, std::to_string(e), {px(e) - 5, area.y + area.height + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1,
                cv::LINE_AA);
  }
  cv::rectangle(img, area, black, 1);
  cv::putText(img, "epoch", {area.x + area.width / 2 - 20, area.y + area.height + 38}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
              black, 1, cv::LINE_AA);
  cv::putText(img, y_label, {area.x, area.y - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  for (size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    for (size_t i = 0; i < s.y.size(); ++i) {
      const cv::Point p(px(x[i]), py(s.y[i]));
      cv::circle(img, p, 2, s.colour, cv::FILLED, cv::LINE_AA);
      if (i > 0) cv::line(img, {px(x[i - 1]), py(s.y[i - 1])}, p, s.colour, 2, cv::LINE_AA);
    }
    const cv::Point legend(area.x + 10, area.y + 18 + 18 * static_cast<int>(k));
    cv::line(img, legend, legend + cv::Point(20, 0), s.colour, 2);
    cv::putText(img, s.label, legend + cv::Point(26, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
  }
}

}  // namespace

void WriteTrainingCurves(const std::vector<EpochRecord>& records, const std::string& path) {
  PPC_CHECK(!records.empty());
  cv::Mat img(420, 1000, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<int> x;
  Series loss{{}, {200, 60, 40}, "train loss x100"}, mae{{}, {40, 120, 220}, "val MAE / 10 px"};
  Series rho{{}, {40, 160, 40}, "val Spearman"}, rho_near{{}, {160, 40, 160}, "val Spearman (<10 px)"};
  for (const EpochRecord& r : records) {
    x.push_back(r.epoch);
    loss.y.push_back(100.0 * r.train_loss);
    mae.y.push_back(r.val_mae_px / 10.0);
    rho.y.push_back(r.val_spearman);
    rho_near.y.push_back(r.val_spearman_near);
  }
  DrawPanel(img, cv::Rect(70, 40, 400, 320), x, {loss, mae}, "loss and MAE", 0, 0);
  DrawPanel(img, cv::Rect(570, 40, 400, 320), x, {rho, rho_near}, "rank correlation", -0.2, 1.0);
  std::vector<unsigned char> bytes = EncodeImage(img, ".png");
  WriteFileAtomic(path, std::string(bytes.begin(), bytes.end()));
}

void WriteValScatter(const std::vector<ValPrediction>& predictions, const std::string& title, const std::string& path) {
  constexpr double kMax = 60.0;
  const cv::Rect area(70, 50, 440, 440);
  cv::Mat img(560, 700, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto px = [&](double v) { return area.x + static_cast<int>(std::clamp(v, 0.0, kMax) / kMax * area.width); };
  const auto py = [&](double v) {
    return area.y + area.height - static_cast<int>(std::clamp(v, 0.0, kMax) / kMax * area.height);
  };
  const cv::Scalar black(0, 0, 0), grey(200, 200, 200);
  for (int t = 0; t <= 6; ++t) {
    const double v = 10.0 * t;
    cv::line(img, {area.x, py(v)}, {area.x + area.width, py(v)}, grey, 1);
    cv::line(img, {px(v), area.y}, {px(v), area.y + area.height}, grey, 1);
    cv::putText(img, Format(v), {area.x - 30, py(v) + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1, cv::LINE_AA);
    cv::putText(img, Format(v), {px(v) - 8, area.y + area.height + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1,
                cv::LINE_AA);
  }
  cv::line(img, {px(0), py(0)}, {px(kMax), py(kMax)}, {120, 120, 120}, 1, cv::LINE_AA);
  cv::line(img, {px(10), area.y}, {px(10), area.y + area.height}, {220, 40, 40}, 1, cv::LINE_AA);  // RGB
  cv::rectangle(img, area, black, 1);
  cv::putText(img, "true eq. (1) error, px (clipped at 60; red line: the 10 px near range)",
              {area.x, area.y + area.height + 40}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
  cv::putText(img, "predicted, px", {area.x, area.y - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  cv::putText(img, title, {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.42, black, 1, cv::LINE_AA);
  const std::vector<std::pair<std::string, cv::Scalar>> kinds = {
      {"rotation", {200, 60, 40}}, {"lateral", {40, 160, 40}}, {"depth", {40, 120, 220}}, {"joint", {160, 40, 160}}};
  for (size_t k = 0; k < kinds.size(); ++k) {
    int n = 0;
    for (const ValPrediction& p : predictions) {
      if (p.kind != kinds[k].first) continue;
      cv::circle(img, {px(p.true_px), py(p.predicted_px)}, 2, kinds[k].second, cv::FILLED, cv::LINE_AA);
      ++n;
    }
    const cv::Point legend(area.x + area.width + 20, area.y + 20 + 20 * static_cast<int>(k));
    cv::circle(img, legend, 4, kinds[k].second, cv::FILLED, cv::LINE_AA);
    cv::putText(img, kinds[k].first + " (" + std::to_string(n) + ")", legend + cv::Point(10, 5),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
  }
  std::vector<unsigned char> bytes = EncodeImage(img, ".png");
  WriteFileAtomic(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace ppc
