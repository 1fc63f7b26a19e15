// The two inputs of the critic for candidate poses (paper sec. 3, Part I), by the critic's
// contract (core/geometry/patch_geometry.h): for each pose its own zoom window (ComputeZoomWindow,
// scale 1.2), the observed patch Z_theta I_obs = WarpToPatch(image,
// window, S) (bilinear), and the Lambertian rendering (light at the camera, black background) in
// PatchIntrinsics at the render size (S/2 in the paper) bilinearly resized to S. All renderings of
// one call go through ONE Renderer::RenderBatch. Training samples (train/sample_builder.h) are made
// by the same function, so the critic sees at refinement exactly what it was trained on.
// Not in the paper: render_supersample k > 1 renders at k x the render size and area-averages k x k
// blocks down to it (supersampling anti-aliasing): the silhouette then moves continuously with the
// pose instead of in whole-pixel steps, which at small render sizes (64 px: 1 px = 8 px of the
// 512 reference patch) hides small errors, above all depth (scale) errors.
#pragma once

#include <opencv2/core.hpp>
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

}  // namespace ppc
