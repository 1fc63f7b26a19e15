// BOP depth images: depth/{im_id:06d}.png in a scene folder, single-channel uint16, depth in mm =
// value * depth_scale (scene_camera.json, CameraInfo::depth_scale); 0 marks a pixel without depth.
// Read by the VSD metric (core/metrics/bop_errors.h), written by ppc_datagen --format bop; the
// conversions are bop_toolkit's save_depth / load_depth.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace ppc {

// <scene_dir>/depth/{im_id:06d}.png, no check.
std::string DepthPath(const std::string& scene_dir, int im_id);

// Reads a BOP depth PNG as CV_32FC1 depth in mm (value * depth_scale; 0 = no depth). IoError naming
// the file for a missing or unreadable file, or an image that is not single-channel 16-bit.
// Precondition: depth_scale > 0 and finite.
cv::Mat ReadDepthMm(const std::string& path, double depth_scale);

// CV_32FC1 depth in mm -> CV_16UC1 BOP depth image (round(depth / depth_scale)). Throws
// std::runtime_error naming `what` and the largest depth if a value does not fit 16 bits.
cv::Mat DepthToBop(const cv::Mat& depth_mm, double depth_scale, const std::string& what);
// CV_16UC1 BOP depth image -> CV_32FC1 depth in mm, as load_depth(...) * depth_scale in float32.
cv::Mat DepthFromBop(const cv::Mat& depth_png, double depth_scale);

}  // namespace ppc
