// MakePatches' supersampling against a high-resolution reference: area-averaging k x k samples
// approximates the exact pixel coverage of the silhouette, plain rendering is off by whole pixels.
#include "core/refine/patches.h"

#include <opencv2/imgproc.hpp>

#include "core/geometry/so3.h"
#include "core/render/primitive_meshes.h"

#include <catch2/catch.hpp>

namespace ppc {
namespace {

// Mean absolute difference of two CV_8UC3 images, grey levels.
double MeanAbsDiff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  const cv::Scalar m = cv::mean(d);
  return (m[0] + m[1] + m[2]) / 3.0;
}

TEST_CASE("MakePatches.SupersamplingApproachesTheAreaAverage", "[refine]") {
  RendererOptions ro;
  ro.max_width = ro.max_height = 512;
  Renderer renderer(ro);
  const int mesh = renderer.AddMesh(MakeGeodesicSphere(16, 50.0, Eigen::Vector3f(0.9f, 0.8f, 0.7f)));
  const cv::Mat rgb(240, 320, CV_8UC3, cv::Scalar(30, 60, 90));
  const Intrinsics k{500, 500, 160, 120};
  // A sphere off the optical axis and a slightly turned one: silhouettes cut pixels anywhere.
  const std::vector<Rigid3d> poses = {Rigid3d(ExpSO3(Eigen::Vector3d(0.1, 0.2, 0.3)), Eigen::Vector3d(13, -7, 640)),
                                      Rigid3d(ExpSO3(Eigen::Vector3d(-0.3, 0.1, 0.0)), Eigen::Vector3d(-21, 9, 590))};
  PatchGeometry reference;
  reference.input_size = reference.render_size = 512;
  const std::vector<PatchPair> fine = MakePatches(renderer, mesh, 100.0, rgb, k, poses, reference);
  PatchGeometry plain;
  plain.input_size = plain.render_size = 32;
  PatchGeometry super = plain;
  super.render_supersample = 4;
  const std::vector<PatchPair> a = MakePatches(renderer, mesh, 100.0, rgb, k, poses, plain);
  const std::vector<PatchPair> b = MakePatches(renderer, mesh, 100.0, rgb, k, poses, super);
  for (size_t i = 0; i < poses.size(); ++i) {
    cv::Mat truth;
    cv::resize(fine[i].rendered, truth, cv::Size(32, 32), 0, 0, cv::INTER_AREA);
    const double e_plain = MeanAbsDiff(a[i].rendered, truth), e_super = MeanAbsDiff(b[i].rendered, truth);
    INFO("pose " << i << ": plain " << e_plain << ", x4 " << e_super << " grey levels off the 16x area average");
    CHECK(e_super < 0.35 * e_plain);
    CHECK(e_super < 2.0);
    // The observed patch does not depend on how the proposal is rendered.
    CHECK(MeanAbsDiff(a[i].observed, b[i].observed) == 0.0);
  }
}

}  // namespace
}  // namespace ppc
