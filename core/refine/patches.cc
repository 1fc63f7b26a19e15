#include "core/refine/patches.h"

#include <opencv2/imgproc.hpp>

#include "core/geometry/zoom_in.h"
#include "core/util/check.h"

namespace ppc {

std::vector<PatchPair> MakePatches(Renderer& renderer,
                                   int mesh_id,
                                   double diameter_mm,
                                   const cv::Mat& rgb,
                                   const Intrinsics& k,
                                   const std::vector<Rigid3d>& poses,
                                   const PatchGeometry& patch) {
  patch.Check();
  PPC_CHECK_EQ(rgb.type(), CV_8UC3);
  std::vector<PatchPair> pairs(poses.size());
  std::vector<RenderRequest> requests(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    const ZoomWindow window = ComputeZoomWindow(k, poses[i], diameter_mm, patch.zoom_scale);
    pairs[i].observed = WarpToPatch(rgb, window, patch.input_size);
    RenderRequest& r = requests[i];
    r.items = {RenderItem{mesh_id, poses[i], 1}};
    const int side = patch.render_size * patch.render_supersample;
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
    if (patch.render_supersample > 1) {
      // Box filter over k x k blocks: pixel centres stay aligned (u_hi + 0.5 = k (u + 0.5)).
      cv::resize(rendered, rendered, cv::Size(patch.render_size, patch.render_size), 0, 0, cv::INTER_AREA);
    }
    if (patch.render_size == patch.input_size) {
      pairs[i].rendered = rendered;
    } else {
      cv::resize(rendered, pairs[i].rendered, cv::Size(patch.input_size, patch.input_size), 0, 0, cv::INTER_LINEAR);
    }
  }
  return pairs;
}

}  // namespace ppc
