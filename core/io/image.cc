#include "core/io/image.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/util/errors.h"
#include "core/util/fs.h"

namespace ppc {
namespace {

cv::Mat ToBgrForWriting(const cv::Mat& image) {
  if (image.channels() != 3) return image;
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

cv::Mat ToRgb(const cv::Mat& decoded) {
  cv::Mat rgb;
  if (decoded.channels() == 1) {
    cv::cvtColor(decoded, rgb, cv::COLOR_GRAY2RGB);
  } else if (decoded.channels() == 4) {
    cv::cvtColor(decoded, rgb, cv::COLOR_BGRA2RGB);
  } else {
    cv::cvtColor(decoded, rgb, cv::COLOR_BGR2RGB);
  }
  return rgb;
}

}  // namespace

cv::Mat ReadImageRgb(const std::string& path) {
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw IoError("cannot read image " + path + "; does it exist and is it PNG/JPEG?");
  return ToRgb(bgr);
}

cv::Mat ReadImageGray(const std::string& path) {
  const cv::Mat img = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (img.empty()) throw IoError("cannot read image " + path + "; does it exist and is it PNG?");
  if (img.channels() != 1) throw IoError("image " + path + " should have one channel, has " +
                                         std::to_string(img.channels()));
  return img;
}

std::vector<unsigned char> EncodeImage(const cv::Mat& image, const std::string& ext, int jpeg_quality) {
  std::vector<unsigned char> bytes;
  std::vector<int> params;
  if (ext == ".jpg" || ext == ".jpeg") params = {cv::IMWRITE_JPEG_QUALITY, jpeg_quality};
  if (ext == ".png") params = {cv::IMWRITE_PNG_COMPRESSION, 3};
  if (!cv::imencode(ext, ToBgrForWriting(image), bytes, params)) {
    throw IoError("cannot encode image as " + ext);
  }
  return bytes;
}

void WriteImage(const cv::Mat& image, const std::string& path, int jpeg_quality) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? ".png" : path.substr(dot);
  const std::vector<unsigned char> bytes = EncodeImage(image, ext, jpeg_quality);
  WriteFileAtomic(path, std::string(bytes.begin(), bytes.end()));
}

cv::Mat DecodeImageRgb(const std::vector<unsigned char>& bytes, const std::string& what) {
  const cv::Mat bgr = cv::imdecode(bytes, cv::IMREAD_COLOR);
  if (bgr.empty()) throw IoError("cannot decode image " + what + " (" + std::to_string(bytes.size()) + " bytes)");
  return ToRgb(bgr);
}

cv::Mat DecodeImageGray(const std::vector<unsigned char>& bytes, const std::string& what) {
  const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  if (img.empty() || img.channels() != 1) {
    throw IoError("cannot decode single-channel image " + what);
  }
  return img;
}

}  // namespace ppc
