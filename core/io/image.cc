#include "core/io/image.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>

#include "core/io/image_header.h"
#include "core/util/errors.h"
#include "core/util/fs.h"

namespace ppc {
namespace {

// The header's size of a PNG or JPEG (image_header.h), checked against the limits.
cv::Size CheckedHeaderSize(const std::string& bytes, const std::string& path) {
  const ImageHeader h = ParseImageHeader(bytes, path);
  if (h.width > kMaxImageSide || h.height > kMaxImageSide ||
      static_cast<int64_t>(h.width) * h.height > kMaxImagePixels) {
    throw IoError(path + ": the " + h.format + " header gives " + std::to_string(h.width) + " x " +
                  std::to_string(h.height) + " px, more than ppc reads (at most " + std::to_string(kMaxImageSide) +
                  " px a side and " + std::to_string(kMaxImagePixels) + " pixels)");
  }
  return {h.width, h.height};
}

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

// The file's bytes after the header checks of CheckedHeaderSize.
std::string ReadImageBytes(const std::string& path) {
  if (!std::filesystem::exists(path)) throw IoError("cannot read image " + path + "; the file does not exist");
  CheckInputFile(path, "an image (PNG or JPEG)");
  std::string bytes = ReadFile(path);
  CheckedHeaderSize(bytes, path);
  return bytes;
}

}  // namespace

cv::Mat ReadImageRgb(const std::string& path) {
  const std::string bytes = ReadImageBytes(path);
  const cv::Mat bgr = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())),
                                   cv::IMREAD_COLOR);
  if (bgr.empty()) throw IoError("cannot decode image " + path + "; is it a complete PNG/JPEG file?");
  return ToRgb(bgr);
}

cv::Mat ReadImageGray(const std::string& path) {
  const std::string bytes = ReadImageBytes(path);
  const cv::Mat img = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())),
                                   cv::IMREAD_UNCHANGED);
  if (img.empty()) throw IoError("cannot decode image " + path + "; is it a complete PNG file?");
  if (img.channels() != 1)
    throw IoError("image " + path + " should have one channel, has " + std::to_string(img.channels()));
  return img;
}

cv::Size ReadImageFileSize(const std::string& path) {
  CheckInputFile(path, "an image (PNG or JPEG)");
  return CheckedHeaderSize(ReadFile(path), path);
}

void CheckImageSize(const cv::Mat& image, cv::Size expected, const std::string& path, const std::string& why) {
  if (image.size() == expected) return;
  throw IoError(path + ": image is " + std::to_string(image.cols) + " x " + std::to_string(image.rows) +
                " px, expected " + std::to_string(expected.width) + " x " + std::to_string(expected.height) + " (" +
                why + ")");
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
  CheckedHeaderSize(std::string(bytes.begin(), bytes.end()), what);
  const cv::Mat bgr = cv::imdecode(bytes, cv::IMREAD_COLOR);
  if (bgr.empty()) throw IoError("cannot decode image " + what + " (" + std::to_string(bytes.size()) + " bytes)");
  return ToRgb(bgr);
}

cv::Mat DecodeImageGray(const std::vector<unsigned char>& bytes, const std::string& what) {
  CheckedHeaderSize(std::string(bytes.begin(), bytes.end()), what);
  const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  if (img.empty() || img.channels() != 1) {
    throw IoError("cannot decode single-channel image " + what);
  }
  return img;
}

}  // namespace ppc
