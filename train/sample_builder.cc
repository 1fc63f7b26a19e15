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

TrainingSample BuildSample(const Observation& observation,
                           const Proposal& proposal,
                           const SampleObject& object,
                           const SampleOptions& options,
                           int input_size,
                           int render_size,
                           Renderer& renderer) {
  PPC_CHECK_MSG(input_size % 16 == 0, "input size " << input_size);
  const Rigid3d& est = proposal.cam_from_model;
  const ZoomWindow window = ComputeZoomWindow(observation.k, est, object.diameter_mm, options.zoom_scale);
  TrainingSample s;
  s.proposal = proposal;
  s.obs = WarpToPatch(observation.rgb, window, input_size, cv::INTER_LINEAR);

  RenderRequest request;
  PPC_CHECK_MSG(render_size > 0 && render_size <= input_size, "render size " << render_size);
  request.items.push_back({object.mesh_id, est, 1});
  request.k = PatchIntrinsics(observation.k, window, render_size);
  request.width = request.height = render_size;
  request.shading = Shading::kLambertian;
  if (render_size == input_size) {
    s.rend = renderer.Render(request).rgb;
  } else {
    cv::resize(renderer.Render(request).rgb, s.rend, cv::Size(input_size, input_size), 0, 0, cv::INTER_LINEAR);
  }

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
