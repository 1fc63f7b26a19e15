// BOP's ground-truth annotations of one rendered instance, by the rules of the BOP toolkit
// (bop_toolkit scripts/calc_gt_info.py, bop_toolkit_lib/visibility.py, misc.calc_2d_bbox), and
// BOP's 16-bit depth images (inout.save_depth / load_depth).
//  - Boxes: [x, y, w, h] with x, y the smallest and w = max - min, h = max - min of the pixel
//    coordinates (calc_2d_bbox; a one-pixel mask has w = h = 0); [-1, -1, -1, -1] when the instance
//    has no visible pixel (calc_gt_info sets both boxes only when px_count_visib > 0).
//  - Visibility ("bop19" mode of estimate_visib_mask_gt, tolerance delta = 15 mm): a pixel of the
//    model's silhouette is visible where the scene has no depth or where
//    dist_model - dist_scene <= delta, dist being the distance from the camera centre,
//    z * sqrt(1 + ((u - cx) / fx)^2 + ((v - cy) / fy)^2) (misc.depth_im_to_dist_im_fast).
//  - Depth images: uint16, value = round(depth_mm / depth_scale), 0 where there is no depth.
//  - Truncated objects: px_count_all, bbox_obj and visib_fract count the whole silhouette, also
//    outside the image (calc_gt_info renders on a canvas of 3x the image size, the image in its
//    middle; bbox_obj is not clipped), given as a FullSilhouette.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <string>

#include "core/geometry/intrinsics.h"
#include "core/io/bop/depth.h"  // DepthToBop / DepthFromBop, used with these rules
#include "core/io/bop/scene.h"

namespace ppc {

// Visibility tolerance of calc_gt_info (p["delta"]), mm.
inline constexpr double kBopVisibDeltaMm = 15.0;
// A ground-truth instance is a test target only if at least this share of it is visible
// (bop_toolkit's enumerate_test_targets.py, min_visib_fract; the same 0.1 as BOP 19's scoring).
inline constexpr double kBopTargetMinVisibFract = 0.1;

// The BOP box of the non-zero pixels of a CV_8UC1 mask; -1s if it has none.
std::array<int, 4> BopBox(const cv::Mat& mask);

// What calc_gt_info computes for one instance, and the masks it implies.
struct GtAnnotation {
  GtInfo info;
  cv::Mat mask;        // CV_8UC1 0/255: the model's silhouette (model depth > 0)
  cv::Mat mask_visib;  // CV_8UC1 0/255: its visible pixels by the rule above
};

// The silhouette of an instance on a larger canvas: image pixel (u, v) is mask pixel
// (u + offset_x, v + offset_y).
struct FullSilhouette {
  cv::Mat mask;  // CV_8UC1, non-zero on the silhouette
  int offset_x = 0, offset_y = 0;
};

// True if a non-zero pixel of the CV_8UC1 mask lies on the image border (the object may be truncated).
bool TouchesBorder(const cv::Mat& mask);

// Annotates one instance. `model_depth_mm`: CV_32FC1 depth of the model alone in its pose (0 where
// empty); `scene_depth_mm`: CV_32FC1 depth of the whole frame (0 where empty), same size.
// @param model_depth_mm  the instance rendered alone, camera z in mm
// @param scene_depth_mm  the scene as the depth image stores it (DepthFromBop of the file), mm
// @param k               intrinsics of both images
// @param full            the whole silhouette of a truncated object, or nullptr (model depth > 0 is all)
// @param delta_mm        visibility tolerance (kBopVisibDeltaMm)
GtAnnotation AnnotateInstance(const cv::Mat& model_depth_mm,
                              const cv::Mat& scene_depth_mm,
                              const Intrinsics& k,
                              const FullSilhouette* full = nullptr,
                              double delta_mm = kBopVisibDeltaMm);

}  // namespace ppc
