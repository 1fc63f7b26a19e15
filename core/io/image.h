// Image files. In memory every colour image in ppc is CV_8UC3 in RGB order (not OpenCV's BGR);
// these functions convert at the file boundary. Masks are CV_8UC1 (0 or 255).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace ppc {

// Reads an RGB image (grey images are expanded); IoError naming the path if unreadable.
cv::Mat ReadImageRgb(const std::string& path);
// Reads a single-channel 8- or 16-bit image unchanged (masks, depth).
cv::Mat ReadImageGray(const std::string& path);
// Writes an RGB (CV_8UC3) or single-channel (8- or 16-bit) image; format from the extension
// (`jpeg_quality` for .jpg); atomic.
void WriteImage(const cv::Mat& image, const std::string& path, int jpeg_quality = 95);

// Encodes to bytes (".png" or ".jpg"; `jpeg_quality` for JPEG) and decodes back to RGB/gray.
std::vector<unsigned char> EncodeImage(const cv::Mat& image, const std::string& ext, int jpeg_quality = 95);
cv::Mat DecodeImageRgb(const std::vector<unsigned char>& bytes, const std::string& what);
cv::Mat DecodeImageGray(const std::vector<unsigned char>& bytes, const std::string& what);

}  // namespace ppc
