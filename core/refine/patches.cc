#include "core/refine/patches.h"

#include <opencv2/imgproc.hpp>

#include "core/geometry/zoom_in.h"
#include "core/util/check.h"

namespace ppc {

void PatchOptions::Check() const {
  PPC_CHECK_GT(zoom_scale, 0.0);
  PPC_CHECK_GT(patch_size, 0);
  PPC_CHECK_GT(render_size, 0);
  PPC_CHECK_LE(render_size, patch_size);
  PPC_CHECK_LE(patch_size, 4096);
  PPC_CHECK_GE(render_supersample, 1);
  PPC_CHECK_LE(render_supersample, 8);
}

std::vector<PatchPair> MakePatches(Renderer& renderer,
                                   int mesh_id,
                                   double diameter_mm,
                                   const cv::Mat& rgb,
                                   const Intrinsics& k,
                                   const std::vector<Rigid3d>& poses,
                                   const PatchOptions& options) {
  options.Check();
  PPC_CHECK_EQ(rgb.type(), CV_8UC3);
  std::vector<PatchPair> pairs(poses.size());
  std::vector<RenderRequest> requests(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    const ZoomWindow window = ComputeZoomWindow(k, poses[i], diameter_mm, options.zoom_scale);
    pairs[i].observed = WarpToPatch(rgb, window, options.patch_size);
    RenderRequest& r = requests[i];
    r.items = {RenderItem{mesh_id, poses[i], 1}};
    const int side = options.render_size * options.render_supersample;
    r.k = PatchIntrinsics(k, window, side);
    r.width = r.height = side;
    // The object spans ~1/1.2 of the window: clip planes around its centre depth.
    r.near_mm = static_cast<float>(std::max(1.0, poses[i].translation.z() - diameter_mm));
    r.far_mm = static_cast<float>(poses[i].translation.z() + diameter_mm);
    r.shading = Shading::kLambertian;
  }
  std::vector<RenderOutput> outputs = renderer.RenderBatch(requests);
  for (size_t i = 0; i < poses.size(); ++i) {
    cv::Mat rendered = outputs[i].rgb;
    if (options.render_supersample > 1) {
      // Box filter over k x k blocks: pixel centres stay aligned (u_hi + 0.5 = k (u + 0.5)).
      cv::resize(rendered, rendered, cv::Size(options.render_size, options.render_size), 0, 0, cv::INTER_AREA);
    }
    if (options.render_size == options.patch_size) {
      pairs[i].rendered = rendered;
    } else {
      cv::resize(rendered, pairs[i].rendered, cv::Size(options.patch_size, options.patch_size), 0, 0, cv::INTER_LINEAR);
    }
  }
  return pairs;
}

}  // namespace ppc
