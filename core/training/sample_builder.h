// One training sample (sec. 3 Parts I-II, appendix A.2): the observed patch by the PROPOSAL's
// zoom-in (S x S, bilinear), the proposal rendered Lambertian on black at S/2 directly in patch
// intrinsics and bilinearly upsampled to S (both by MakePatches, core/refine/patches.h, the function
// refinement uses), the target = eq. (1) in pixels of the reference patch
// (512) saturated at 50, and the segmentation target = the visible mask warped by the same window
// and area-averaged to the seg-head resolution S/16 (values in [0, 1]).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/geometry/zoom_in.h"
#include "core/io/object_bundle.h"
#include "core/model/critic_options.h"
#include "core/refine/patches.h"
#include "core/render/renderer.h"
#include "core/training/proposal_sampler.h"
#include "core/training/sample_sources.h"
#include "core/training/train_options.h"

namespace ppc {

struct TrainingSample {
  cv::Mat obs;          // CV_8UC3 RGB, S x S
  cv::Mat rend;         // CV_8UC3 RGB, S x S
  cv::Mat seg;          // CV_32FC1 in [0, 1], S/16 x S/16
  cv::Mat mismatch;     // CV_32FC1 in [0, 1], S/16 x S/16: share of each cell where the proposal's and
                        // the (closest symmetric) true silhouette differ; empty unless asked for
  float target_px = 0;  // saturated eq. (1) error, reference-patch pixels
  float true_px = 0;    // unsaturated eq. (1) error
  Proposal proposal;
  int object = 0;  // its object: the index into TrainingData::objects() (0 for one object)
  int group = -1;  // training samples of one observation share it (data.group_size > 1); -1 = none
};

// The object the samples are of.
struct SampleObject {
  Eigen::Matrix3Xd points_in_model;  // model points for eq. (1), mm
  double diameter_mm = 0;
  int mesh_id = 0;  // in the Renderer passed to BuildSample
  // model_from_model symmetry transforms, identity first; the target is the smallest eq. (1) error
  // over gt * S for S in these (just the identity: the plain error).
  std::vector<Rigid3d> symmetries{Rigid3d()};
};

// The sample object of `bundle` uploaded as `mesh_id`: options.model_points evenly subsampled
// vertices, the diameter, and with options.symmetric_target the bundle's symmetries.
SampleObject MakeSampleObject(const ObjectBundle& bundle, const SampleOptions& options, int mesh_id);

// Evenly subsampled mesh vertices (at most `max_points`), as a 3 x M matrix in mm.
Eigen::Matrix3Xd SubsampleVertices(const Eigen::Matrix3Xf& vertices, int max_points);

// Builds the sample for `observation` under `proposal` with the patches and target of the critic's
// contract `patch` (TrainOptions::Patches(); input size S a multiple of 16) and the saturation of
// `options`; with `with_mismatch` also TrainingSample::mismatch (model.mismatch_head).
TrainingSample BuildSample(const Observation& observation,
                           const Proposal& proposal,
                           const SampleObject& object,
                           const SampleOptions& options,
                           const PatchGeometry& patch,
                           Renderer& renderer,
                           bool with_mismatch = false);

// Per S/16 cell of the patch in `window` (S = patch_size), the share of pixels where exactly one of
// the silhouettes of `proposal` and `gt` is (unoccluded silhouettes, rendered at S).
cv::Mat SilhouetteMismatch(Renderer& renderer,
                           const SampleObject& object,
                           const Intrinsics& k,
                           const ZoomWindow& window,
                           int patch_size,
                           const Rigid3d& proposal,
                           const Rigid3d& gt);

}  // namespace ppc
