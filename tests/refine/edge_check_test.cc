// The edge check of refined poses (core/refine/edge_check.h): under the true pose the silhouette
// contour of a real object lies on the edges of a Phong observation of it over a textured
// background, and a pose a few degrees or millimetres off lies farther from them.
#include "core/refine/edge_check.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "core/geometry/so3.h"
#include "core/io/mesh.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

// Demo object 1 in a renderer, seen by a 640 x 480 camera.
struct Scene {
  Renderer renderer;
  Mesh mesh = LoadMesh(testing::SourceDir() + "/tools/demo_assets/models/obj_000001.ply");
  int id = renderer.AddMesh(mesh);
  double diameter = mesh.ComputeDiameter();
  Intrinsics k{572.4, 573.6, 320, 240};

  double Distance(const cv::Mat& rgb, const Rigid3d& window_pose, const Rigid3d& pose, const EdgeCheckOptions& o) {
    return ContourEdgeDistances(renderer, id, rgb, k, diameter, window_pose, {pose}, o).at(0);
  }
};

TEST_CASE("EdgeCheck.ContourFitsTheEdgesAtTheTruePose", "[refine]") {
  Scene scene;
  Renderer& renderer = scene.renderer;
  const int id = scene.id;
  const Intrinsics k = scene.k;
  Rng rng = testing::SeededRng("EdgeCheck.ContourFitsTheEdgesAtTheTruePose");
  const Rigid3d truth(RandomRotation(rng), Eigen::Vector3d(10, -5, 700));
  // The observation: Phong render pasted over a smooth background with a few soft blobs.
  RenderRequest r;
  r.items = {{id, truth, 1}};
  r.k = k;
  r.width = 640;
  r.height = 480;
  r.shading = Shading::kPhong;
  r.phong.light_in_cam = Eigen::Vector3f(300, -300, 0);
  r.want_instance = true;
  const RenderOutput out = renderer.Render(r);
  cv::Mat observed(480, 640, CV_8UC3);
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x)
      observed.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(90 + x / 16), static_cast<uchar>(110 + y / 12), 100);
  cv::GaussianBlur(observed, observed, cv::Size(0, 0), 3);
  out.rgb.copyTo(observed, out.instance > 0);
  EdgeCheckOptions o;
  for (int bins : {0, 8}) {  // any edge, and edges running the contour's direction only
    o.orientation_bins = bins;
    const double at_truth = scene.Distance(observed, truth, truth, o);
    CHECK(at_truth < 1.5);
    for (const Rigid3d& off : {Rigid3d(ExpSO3(Eigen::Vector3d(0.1, 0, 0)) * truth.rotation, truth.translation),
                               Rigid3d(truth.rotation, truth.translation + Eigen::Vector3d(8, 0, 0)),
                               Rigid3d(truth.rotation, truth.translation * 1.06)}) {
      const double d = scene.Distance(observed, truth, off, o);
      INFO("bins " << bins << " truth " << at_truth << " off " << d);
      CHECK(d > at_truth + o.tolerance_px);
    }
  }
  o.orientation_bins = 0;
  // A pose whose silhouette leaves the window entirely has no contour there.
  const Rigid3d away(truth.rotation, truth.translation + Eigen::Vector3d(2000, 0, 0));
  CHECK(std::isinf(scene.Distance(observed, truth, away, o)));
  o.canny_low = 0;
  CHECK_THROWS_WITH(o.Check(), Catch::Contains("edge_check.canny_low"));
  o = EdgeCheckOptions();
  o.orientation_bins = 2;
  CHECK_THROWS_WITH(o.Check(), Catch::Contains("edge_check.orientation_bins"));
}

// Texture edges that cross the contour are near every contour pixel, so they fit it as well as the
// object's own border does for the undirected distance; the directional one counts only the edges
// that run along the contour, so that the contour's upper and lower sides find none.
TEST_CASE("EdgeCheck.DirectionalIgnoresEdgesAcrossTheContour", "[refine]") {
  Scene scene;
  const Rigid3d pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 700));
  cv::Mat stripes(480, 640, CV_8UC3);  // vertical stripes 3 px apart: edges with horizontal gradients only
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x)
      stripes.at<cv::Vec3b>(y, x) = (x / 3) % 2 ? cv::Vec3b(200, 200, 200) : cv::Vec3b(40, 40, 40);
  EdgeCheckOptions o;
  const double any = scene.Distance(stripes, pose, pose, o);
  o.orientation_bins = 8;
  const double along = scene.Distance(stripes, pose, pose, o);
  INFO("undirected " << any << " directional " << along);
  CHECK(any < 2.5);
  CHECK(along > any + 3);
  // Horizontal stripes instead: the same, seen from the contour's left and right sides.
  cv::Mat rotated;
  cv::transpose(stripes(cv::Rect(80, 0, 480, 480)), rotated);
  cv::Mat wide(480, 640, CV_8UC3, cv::Scalar(120, 120, 120));
  rotated.copyTo(wide(cv::Rect(80, 0, 480, 480)));
  CHECK(scene.Distance(wide, pose, pose, o) > any + 3);
}

}  // namespace
}  // namespace ppc
