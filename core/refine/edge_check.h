// A check of a refinement that does not ask the critic (issue 12 part 4). A critic fooled by images
// its training renderer did not make lowers its own estimate while it walks a good proposal away,
// so its estimate cannot say when that happens. Image edges can: under the right pose the object's
// silhouette contour lies on edges of the observed image, whatever renderer or camera made it. The
// refined pose is kept unless its contour lies farther from the image's edges than the proposal's.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"
#include "core/refine/edge_check_options.h"
#include "core/render/renderer.h"

namespace ppc {

// For each of `poses`: the mean distance, in patch pixels, from the silhouette contour of mesh
// `mesh_id` (uploaded to `renderer`) to the nearest Canny edge of the observed frame `rgb`
// (CV_8UC3, camera `k`), all in the zoom window of `window_pose`, so that the poses are compared in
// one window (its edges found once, the silhouettes rendered in one batch); each contour pixel's
// distance is capped at options.max_distance_px. With options.orientation_bins B > 0 only edges
// whose gradient runs the contour's normal direction (within 1.5 bins of 180/B deg) count for a contour
// pixel (directional chamfer matching). Infinity for a silhouette empty in the window.
std::vector<double> ContourEdgeDistances(Renderer& renderer,
                                         int mesh_id,
                                         const cv::Mat& rgb,
                                         const Intrinsics& k,
                                         double diameter_mm,
                                         const Rigid3d& window_pose,
                                         const std::vector<Rigid3d>& poses,
                                         const EdgeCheckOptions& options);

}  // namespace ppc
