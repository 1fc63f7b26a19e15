#include "train/sample_builder.h"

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

PatchOptions SamplePatchOptions(const CriticOptions& model, const SampleOptions& sample) {
  PatchOptions p;
  p.zoom_scale = sample.zoom_scale;
  p.patch_size = model.input_size;
  p.render_size = model.RenderSize();
  p.render_supersample = model.render_supersample;
  return p;
}

TrainingSample BuildSample(const Observation& observation,
                           const Proposal& proposal,
                           const SampleObject& object,
                           const SampleOptions& options,
                           const PatchOptions& patch,
                           Renderer& renderer) {
  const int input_size = patch.patch_size;
  PPC_CHECK_MSG(input_size % 16 == 0, "input size " << input_size);
  PPC_CHECK_EQ(patch.zoom_scale, options.zoom_scale);
  const Rigid3d& est = proposal.cam_from_model;
  const ZoomWindow window = ComputeZoomWindow(observation.k, est, object.diameter_mm, options.zoom_scale);
  TrainingSample s;
  s.proposal = proposal;
  PatchPair pair = std::move(
      MakePatches(renderer, object.mesh_id, object.diameter_mm, observation.rgb, observation.k, {est}, patch).front());
  s.obs = std::move(pair.observed);
  s.rend = std::move(pair.rendered);

  cv::Mat mask = WarpToPatch(observation.mask_visib, window, input_size, cv::INTER_NEAREST);
  cv::Mat mask_f;
  mask.convertTo(mask_f, CV_32F, 1.0 / 255.0);
  cv::resize(mask_f, s.seg, cv::Size(input_size / 16, input_size / 16), 0, 0, cv::INTER_AREA);

  double e = std::numeric_limits<double>::infinity();
  for (const Rigid3d& sym : object.symmetries) {
    e = std::min(e, PatchReprojectionErrorPx(observation.k, object.points_in_model, object.diameter_mm,
                                             options.zoom_scale, options.reference_patch, est,
                                             observation.cam_from_model * sym));
  }
  s.true_px = static_cast<float>(e);
  s.target_px = static_cast<float>(std::min(e, options.target_saturation_px));
  return s;
}

}  // namespace ppc
