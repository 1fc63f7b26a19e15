#include "core/model/tensors.h"

#include <cstring>

#include "core/util/check.h"

namespace ppc {

torch::Tensor RgbToTensor(const std::vector<cv::Mat>& images) {
  PPC_CHECK(!images.empty());
  const int s = images[0].rows;
  torch::Tensor t = torch::empty({static_cast<int64_t>(images.size()), s, s, 3}, torch::kUInt8);
  for (size_t i = 0; i < images.size(); ++i) {
    const cv::Mat& m = images[i];
    PPC_CHECK_MSG(m.rows == s && m.cols == s && m.type() == CV_8UC3, "image " << i << ": " << m.cols << " x " << m.rows
                                                                              << " type " << m.type() << ", expected "
                                                                              << s << " x " << s << " CV_8UC3");
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    std::memcpy(t[static_cast<int64_t>(i)].data_ptr(), c.data, static_cast<size_t>(s) * s * 3);
  }
  return t.permute({0, 3, 1, 2}).to(torch::kFloat32).div_(255.0);
}

torch::Tensor MapsToTensor(const std::vector<cv::Mat>& maps) {
  PPC_CHECK(!maps.empty());
  const int g = maps[0].rows;
  torch::Tensor t = torch::empty({static_cast<int64_t>(maps.size()), 1, g, g}, torch::kFloat32);
  for (size_t i = 0; i < maps.size(); ++i) {
    const cv::Mat& src = maps[i];
    PPC_CHECK(src.rows == g && src.cols == g && src.type() == CV_32FC1);
    const cv::Mat m = src.isContinuous() ? src : src.clone();
    std::memcpy(t[static_cast<int64_t>(i)].data_ptr(), m.data, static_cast<size_t>(g) * g * sizeof(float));
  }
  return t;
}

}  // namespace ppc
