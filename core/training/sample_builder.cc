#include "core/training/sample_builder.h"

#include <algorithm>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "core/geometry/reprojection.h"
#include "core/geometry/zoom_in.h"

namespace ppc {

Eigen::Matrix3Xd SubsampleVertices(const Eigen::Matrix3Xf& vertices, int max_points) {
  PPC_CHECK_GT(vertices.cols(), 0);
  const int n = static_cast<int>(vertices.cols());
  const int m = std::min(n, max_points);
  Eigen::Matrix3Xd out(3, m);
  for (int i = 0; i < m; ++i) out.col(i) = vertices.col(static_cast<long>(i) * n / m).cast<double>();
  return out;
}

SampleObject MakeSampleObject(const ObjectBundle& bundle, const SampleOptions& options, int mesh_id) {
  SampleObject o;
  o.points_in_model = SubsampleVertices(bundle.mesh.vertices, options.model_points);
  o.diameter_mm = bundle.diameter_mm;
  o.mesh_id = mesh_id;
  if (options.symmetric_target && bundle.symmetric()) o.symmetries = bundle.symmetries;
  return o;
}

cv::Mat SilhouetteMismatch(Renderer& renderer,
                           const SampleObject& object,
                           const Intrinsics& k,
                           const ZoomWindow& window,
                           int patch_size,
                           const Rigid3d& proposal,
                           const Rigid3d& gt) {
  std::vector<RenderRequest> requests(2);
  const double z_min = std::min(proposal.translation.z(), gt.translation.z());
  const double z_max = std::max(proposal.translation.z(), gt.translation.z());
  for (int i = 0; i < 2; ++i) {
    RenderRequest& r = requests[static_cast<size_t>(i)];
    r.items = {RenderItem{object.mesh_id, i == 0 ? proposal : gt, 1}};
    r.k = PatchIntrinsics(k, window, patch_size);
    r.width = r.height = patch_size;
    r.near_mm = static_cast<float>(std::max(1.0, z_min - object.diameter_mm));
    r.far_mm = static_cast<float>(z_max + object.diameter_mm);
    r.want_rgb = false;
    r.want_instance = true;
  }
  const std::vector<RenderOutput> out = renderer.RenderBatch(requests);
  cv::Mat differ;
  cv::compare(out[0].instance > 0, out[1].instance > 0, differ, cv::CMP_NE);
  cv::Mat differ_f, share;
  differ.convertTo(differ_f, CV_32F, 1.0 / 255.0);
  cv::resize(differ_f, share, cv::Size(patch_size / 16, patch_size / 16), 0, 0, cv::INTER_AREA);
  return share;
}

TrainingSample BuildSample(const Observation& observation,
                           const Proposal& proposal,
                           const SampleObject& object,
                           const SampleOptions& options,
                           const PatchGeometry& patch,
                           Renderer& renderer,
                           bool with_mismatch) {
  const int input_size = patch.input_size;
  PPC_CHECK_MSG(input_size % 16 == 0, "input size " << input_size);
  const Rigid3d& est = proposal.cam_from_model;
  const ZoomWindow window = ComputeZoomWindow(observation.k, est, object.diameter_mm, patch.zoom_scale);
  TrainingSample s;
  s.proposal = proposal;
  PatchPair pair = std::move(
      MakePatches(renderer, object.mesh_id, object.diameter_mm, observation.rgb, observation.k, {est}, patch).front());
  if (options.colour_match != "off")  // as refinement sees it (critic.colour_match), mapped at the proposal
    pair.observed = WarpToPatch(MatchFrameColours(observation.rgb, pair, options.colour_match), window, input_size);
  s.obs = std::move(pair.observed);
  s.rend = std::move(pair.rendered);

  cv::Mat mask = WarpToPatch(observation.mask_visib, window, input_size, cv::INTER_NEAREST);
  cv::Mat mask_f;
  mask.convertTo(mask_f, CV_32F, 1.0 / 255.0);
  cv::resize(mask_f, s.seg, cv::Size(input_size / 16, input_size / 16), 0, 0, cv::INTER_AREA);

  double e = std::numeric_limits<double>::infinity();
  Rigid3d closest_gt = observation.cam_from_model;
  for (const Rigid3d& sym : object.symmetries) {
    const Rigid3d gt = observation.cam_from_model * sym;
    const double e_sym = PatchReprojectionErrorPx(observation.k, object.points_in_model, object.diameter_mm,
                                                  patch.zoom_scale, patch.reference_size, est, gt);
    if (e_sym < e) {
      e = e_sym;
      closest_gt = gt;
    }
  }
  s.true_px = static_cast<float>(e);
  s.target_px = static_cast<float>(std::min(e, options.target_saturation_px));
  if (with_mismatch)
    s.mismatch = SilhouetteMismatch(renderer, object, observation.k, window, input_size, est, closest_gt);
  return s;
}

}  // namespace ppc
