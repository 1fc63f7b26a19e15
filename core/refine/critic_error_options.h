// The options of the learned objective (critic.* in configs/eval/*.yaml), apart from the critic
// itself (core/refine/critic_error.h) so that configs can be read and checked without torch.
#pragma once

#include <string>
#include <vector>

#include "core/geometry/patch_geometry.h"  // IsColourMatchMode
#include "core/util/device_choice.h"

namespace ppc {

// A test-view count critic.test_views accepts: 1, 2, 4 or 8.
inline bool IsTestViewCount(int views) { return views == 1 || views == 2 || views == 4 || views == 8; }

// A view v (0-7) of a patch pair: both images turned by v % 4 quarter turns about the centre,
// mirrored when v >= 4. The views of critic.test_views = n: 1 {0}; 2 {0, 2} (as is, turned 180
// degrees); 4 the quarter turns {0, 1, 2, 3}; 8 all.
inline std::vector<int> TestViews(int n) {
  if (n == 2) return {0, 2};
  std::vector<int> v;
  for (int i = 0; i < n; ++i) v.push_back(i);
  return v;
}

// The views an objective of n test views did not average (view_check, eval/refine_checks.h): the
// other quarter turns; for n = 4, which has them all, their mirror images (another object, so only
// for critics trained on many); none for n = 8.
inline std::vector<int> HeldOutViews(int n) {
  if (n == 1) return {1, 2, 3};
  if (n == 2) return {1, 3};
  if (n == 4) return {4, 5, 6, 7};
  return {};
}

// How a trained critic is run. What it is fed (zoom, sizes, supersampling) is its checkpoint's
// contract (core/geometry/patch_geometry.h), not an option here.
struct CriticErrorOptions {
  // > 0: render at this side instead of the checkpoint's render size (an experiment that breaks the
  // critic's contract; a `warning:` line says so). 0: the checkpoint's.
  int render_size = 0;
  int max_batch = 64;                         // candidates per forward pass (larger batches are split)
  DeviceChoice device = DeviceChoice::kAuto;  // cpu, cuda or auto (CUDA when available)
  // Overlap patch making (warps + rendering) with the critic: the candidates of one EvaluateMany
  // call are cut into chunks of at least `pipeline_min_chunk`, and the patches of chunk c+1 are made
  // on a second thread while the critic runs on chunk c. Same estimates up to the float rounding
  // of a different batch split.
  bool pipeline = true;
  int pipeline_min_chunk = 7;
  int intra_op_threads = 1;  // torch CPU threads (0: torch's default); 1 leaves a core to the renderer
  // Test-time views: each estimate is the mean of the critic's estimates of the same patch pair
  // turned about its centre (both images alike, which keeps every reprojection distance): 1 = as
  // is; 2 = and turned 180 degrees; 4 = the four quarter turns; 8 = those and their mirror images.
  // A turn is another camera roll of the same object (in the training distribution); a mirror
  // image is another object, for critics trained on many. Costs that many forward passes.
  int test_views = 1;
  // Not in the paper: before refinement, the observed frame's colours are mapped per channel so
  // that, inside the proposal's rendered silhouette, they have the rendering's statistics (the
  // mapping is made once, at the proposal, and kept for every candidate, so the objective stays a
  // function of the pose alone). "off"; "gain": x * mean_r / mean_o (white balance and exposure);
  // "affine": (x - mean_o) * sd_r / sd_o + mean_r (also a raised black level and contrast). Gains
  // are clamped to [1/2, 2]. "auto": what the critic was trained with (its checkpoint's
  // sample.colour_match; "off" for a critic trained without). Images unlike the critic's training
  // frames in colour (a tinted room, another camera's tone curve) are brought nearer to what it saw.
  std::string colour_match = "auto";
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("render_size", render_size);
    v("max_batch", max_batch);
    v("device", device);
    v("pipeline", pipeline);
    v("pipeline_min_chunk", pipeline_min_chunk);
    v("intra_op_threads", intra_op_threads);
    v("test_views", test_views);
    v("colour_match", colour_match);
  }
};

}  // namespace ppc
