// Image files. In memory every colour image in ppc is CV_8UC3 in RGB order (not OpenCV's BGR);
// these functions convert at the file boundary. Masks are CV_8UC1 (0 or 255).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace ppc {

// Images larger than this are refused before anything is decoded (a header can claim any size).
constexpr int kMaxImageSide = 32768;            // px, width or height
constexpr int64_t kMaxImagePixels = 1LL << 28;  // width x height

// Reads an RGB image (grey images are expanded); IoError naming the path if it is missing, a
// directory, truncated (a PNG without its IEND chunk, a JPEG without its end-of-image marker after
// the scan), larger than the limits above, or cannot be decoded.
cv::Mat ReadImageRgb(const std::string& path);
// Reads a single-channel 8- or 16-bit image unchanged (masks, depth); the same checks.
cv::Mat ReadImageGray(const std::string& path);

// The width and height that a PNG or JPEG file's header gives, read without decoding; IoError as
// ReadImageRgb (also for other formats: ppc's images are PNG or JPEG).
cv::Size ReadImageFileSize(const std::string& path);

// IoError "PATH: image is W x H px, expected EW x EH (WHY)" unless `image` is `expected`.
void CheckImageSize(const cv::Mat& image, cv::Size expected, const std::string& path, const std::string& why);
// Writes an RGB (CV_8UC3) or single-channel (8- or 16-bit) image; format from the extension
// (`jpeg_quality` for .jpg); atomic.
void WriteImage(const cv::Mat& image, const std::string& path, int jpeg_quality = 95);

// Encodes to bytes (".png" or ".jpg"; `jpeg_quality` for JPEG) and decodes back to RGB/gray.
std::vector<unsigned char> EncodeImage(const cv::Mat& image, const std::string& ext, int jpeg_quality = 95);
cv::Mat DecodeImageRgb(const std::vector<unsigned char>& bytes, const std::string& what);
cv::Mat DecodeImageGray(const std::vector<unsigned char>& bytes, const std::string& what);

}  // namespace ppc
