// The two inputs of the critic for candidate poses (paper sec. 3, Part I), by the critic's
// contract (core/geometry/patch_geometry.h): for each pose its own zoom window (ComputeZoomWindow,
// scale 1.2), the observed patch Z_theta I_obs = WarpToPatch(image,
// window, S) (bilinear), and the Lambertian rendering (light at the camera, black background) in
// PatchIntrinsics at the render size (S/2 in the paper) bilinearly resized to S. All renderings of
// one call go through ONE Renderer::RenderBatch. Training samples (core/training/sample_builder.h) are made
// by the same function, so the critic sees at refinement exactly what it was trained on.
// Not in the paper: render_supersample k > 1 renders at k x the render size and area-averages k x k
// blocks down to it (supersampling anti-aliasing): the silhouette then moves continuously with the
// pose instead of in whole-pixel steps, which at small render sizes (64 px: 1 px = 8 px of the
// 512 reference patch) hides small errors, above all depth (scale) errors.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/geometry/patch_geometry.h"
#include "core/geometry/rigid3.h"
#include "core/render/renderer.h"

namespace ppc {

struct PatchPair {
  cv::Mat observed;  // S x S CV_8UC3 RGB, zero outside the frame
  cv::Mat rendered;  // S x S CV_8UC3 RGB, black background
};

// Patches of `poses` of the object uploaded as `mesh_id` in `renderer`.
// @param renderer     renderer holding the mesh (render size within its maxima)
// @param mesh_id      the object's mesh id in `renderer`
// @param diameter_mm  object diameter
// @param rgb          observed image, CV_8UC3 RGB
// @param k            its intrinsics
// @param poses        cam_from_model candidates (z > 0)
// @param patch        the critic's patch geometry
std::vector<PatchPair> MakePatches(Renderer& renderer,
                                   int mesh_id,
                                   double diameter_mm,
                                   const cv::Mat& rgb,
                                   const Intrinsics& k,
                                   const std::vector<Rigid3d>& poses,
                                   const PatchGeometry& patch);

// The colour matching of critic.colour_match (refinement) and sample.colour_match (training), not
// in the paper (IsColourMatchMode): `rgb` (the frame `pair.observed` was warped from) mapped per channel so that,
// inside the silhouette of `pair.rendered` (pixels brighter than the black background, observed inside the frame), the
// observed colours get the rendering's statistics: "gain" x * mean_r / mean_o (white balance, exposure), "affine" (x -
// mean_o) * sd_r / sd_o + mean_r (also a raised black level and contrast); gains clamped to [1/2, 2]. `rgb` itself for
// "off" or a silhouette under 64 pixels; else a new image (`rgb` unchanged).
cv::Mat MatchFrameColours(const cv::Mat& rgb, const PatchPair& pair, const std::string& mode);

}  // namespace ppc
