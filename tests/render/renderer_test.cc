#include "core/render/renderer.h"

#include <catch2/catch.hpp>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "core/geometry/so3.h"
#include "core/io/mesh.h"
#include "core/render/egl_context.h"
#include "core/render/primitive_meshes.h"
#include "tests/render/render_test_util.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

const Intrinsics kCam{572.4, 573.6, 325.3, 242.0};

RenderRequest MakeRequest(const std::vector<RenderItem>& items, int w = 640, int h = 480) {
  RenderRequest r;
  r.items = items;
  r.k = kCam;
  r.width = w;
  r.height = h;
  r.want_rgb = r.want_depth = r.want_instance = true;
  return r;
}

Renderer& SharedRenderer() {
  static Renderer renderer;
  return renderer;
}

TEST_CASE("Renderer.SphereSilhouetteMatchesProjection", "[render]") {
  Renderer& renderer = SharedRenderer();
  INFO("GL_RENDERER " << renderer.gl_renderer());
  const double radius = 60.0;
  const Mesh sphere = MakeGeodesicSphere(16, radius);  // 5120 triangles
  REQUIRE(sphere.NumFaces() >= 5000);
  const int id = renderer.AddMesh(sphere);
  Rng rng = testing::SeededRng("Renderer.SphereSilhouetteMatchesProjection");
  for (int trial = 0; trial < 3; ++trial) {
    const Rigid3d pose(RandomRotation(rng),
                       Eigen::Vector3d(Uniform(rng, -80, 80), Uniform(rng, -60, 60), Uniform(rng, 500, 900)));
    const RenderOutput out = renderer.Render(MakeRequest({{id, pose, 7}}));
    const cv::Mat silhouette = out.instance == 7;
    REQUIRE(cv::countNonZero(out.instance != 0) == cv::countNonZero(silhouette));
    // Against the exact sphere's silhouette (the mesh is inscribed, so slightly smaller)...
    const cv::Mat exact = testing::RaycastSphereMask(kCam, 640, 480, pose.translation, radius);
    CHECK(testing::MaskIoU(silhouette, exact) >= 0.98);
    // ...and against the rasterised convex hull of the projected vertices.
    const Eigen::Matrix2Xd uv = ProjectPoints(kCam, Transform(pose, sphere.vertices.cast<double>()));
    std::vector<cv::Point2f> points;
    for (int i = 0; i < uv.cols(); ++i) points.emplace_back(float(uv(0, i)), float(uv(1, i)));
    std::vector<cv::Point2f> hull;
    cv::convexHull(points, hull);
    cv::Mat hull_mask(480, 640, CV_8UC1, cv::Scalar(0));  // pixel centres inside the hull, as GL rasterises
    for (int v = 0; v < 480; ++v)
      for (int u = 0; u < 640; ++u)
        if (cv::pointPolygonTest(hull, cv::Point2f(float(u), float(v)), false) > 0) hull_mask.at<uint8_t>(v, u) = 255;
    CHECK(testing::MaskIoU(silhouette, hull_mask) >= 0.98);
    // Depth inside the silhouette lies on the sphere's front half.
    double min_z = 0, max_z = 0;
    cv::minMaxLoc(out.depth, &min_z, &max_z, nullptr, nullptr, silhouette);
    CHECK(min_z >= pose.translation.z() - radius - 1e-3);
    CHECK(max_z <= pose.translation.z() + 1e-3);
    CHECK(cv::countNonZero(out.depth) == cv::countNonZero(silhouette));
  }
}

TEST_CASE("Renderer.DepthOfFrontoParallelPlane", "[render]") {
  Renderer& renderer = SharedRenderer();
  const int id = renderer.AddMesh(MakeSquare(100.0));
  for (const double z : {350.0, 777.7, 2500.0}) {
    const Rigid3d pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, z));
    RenderRequest request = MakeRequest({{id, pose, 1}}, 64, 48);
    request.k = Intrinsics{300, 300, 31.5, 23.5};  // optical axis through the centre of the image
    const RenderOutput out = renderer.Render(request);
    REQUIRE(out.depth.type() == CV_32FC1);
    CHECK(out.depth.at<float>(24, 32) == Approx(z).epsilon(1e-6));
    CHECK(out.depth.at<float>(23, 31) == Approx(z).epsilon(1e-6));
    // A tilted plane: depth along each pixel ray equals the ray-plane intersection.
    const Rigid3d tilted(ExpSO3(Eigen::Vector3d(0.4, 0, 0)), pose.translation);
    request.items = {{id, tilted, 1}};
    const RenderOutput tilted_out = renderer.Render(request);
    const Eigen::Vector3d normal = tilted.rotation.col(2);
    for (const auto& [u, v] : std::vector<std::pair<int, int>>{{32, 24}, {29, 27}, {35, 21}}) {
      const Eigen::Vector3d ray = request.k.Backproject(Eigen::Vector2d(u, v), 1.0);
      const double expected = normal.dot(tilted.translation) / normal.dot(ray);
      CHECK(tilted_out.depth.at<float>(v, u) == Approx(expected).epsilon(1e-5));
    }
  }
  // Nothing in view: all buffers empty.
  RenderRequest empty = MakeRequest({{id, Rigid3d(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, -500)), 1}});
  const RenderOutput none = renderer.Render(empty);
  CHECK(cv::countNonZero(none.depth) == 0);
  CHECK(cv::countNonZero(none.instance) == 0);
  CHECK(cv::countNonZero(none.rgb.reshape(1)) == 0);
}

// Expected instance id by ray casting two squares (facing the camera), exact away from edges.
uint16_t ExpectedInstance(const Eigen::Vector2d& uv,
                          double half_size,
                          const Eigen::Vector3d& occluder,
                          const Eigen::Vector3d& target) {
  const Eigen::Vector3d ray = kCam.Backproject(uv, 1.0);
  for (const auto& [centre, id] : {std::pair(occluder, 2), std::pair(target, 1)}) {
    const Eigen::Vector3d hit = ray * centre.z();
    if (std::abs(hit.x() - centre.x()) < half_size && std::abs(hit.y() - centre.y()) < half_size)
      return static_cast<uint16_t>(id);
  }
  return 0;
}

TEST_CASE("Renderer.OccluderHidesTargetInInstanceBuffer", "[render]") {
  Renderer& renderer = SharedRenderer();
  const double half = 50.0;
  const int id = renderer.AddMesh(MakeSquare(half));
  const Eigen::Vector3d target(13.1, -7.3, 900.0), occluder(41.7, 22.9, 500.0);  // edges off pixel centres
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  // The occluder is listed last so the depth test, not the draw order, decides.
  const RenderOutput out =
      renderer.Render(MakeRequest({{id, Rigid3d(identity, occluder), 2}, {id, Rigid3d(identity, target), 1}}));
  const RenderOutput reversed =
      renderer.Render(MakeRequest({{id, Rigid3d(identity, target), 1}, {id, Rigid3d(identity, occluder), 2}}));
  int mismatches = 0, occluded = 0;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const uint16_t expected = ExpectedInstance(Eigen::Vector2d(u, v), half, occluder, target);
      mismatches += out.instance.at<uint16_t>(v, u) != expected;
      occluded += expected == 2 && ExpectedInstance(Eigen::Vector2d(u, v), half, {1e9, 0, 500.0}, target) == 1;
    }
  CHECK(mismatches == 0);
  CHECK(occluded > 1000);  // the occluder really covers part of the target
  CHECK(testing::CountDifferentPixels(out.instance, reversed.instance) == 0);
  CHECK(testing::CountDifferentPixels(out.depth, reversed.depth) == 0);
}

TEST_CASE("Renderer.LambertianSphereCentreShowsAlbedo", "[render]") {
  Renderer& renderer = SharedRenderer();
  const Eigen::Vector3f albedo(0.6f, 0.3f, 0.9f);
  const int id = renderer.AddMesh(MakeGeodesicSphere(16, 50.0, albedo));
  RenderRequest request =
      MakeRequest({{id, Rigid3d(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 500)), 1}}, 129, 129);
  request.k = Intrinsics{600, 600, 64, 64};
  const RenderOutput out = renderer.Render(request);
  const cv::Vec3b centre = out.rgb.at<cv::Vec3b>(64, 64);
  for (int c = 0; c < 3; ++c) CHECK(std::abs(centre[c] - 255.0 * albedo[c]) <= 1.0);  // RGB order
  CHECK(out.rgb.at<cv::Vec3b>(0, 0) == cv::Vec3b(0, 0, 0));                           // black background
  // Shading falls off toward the limb (n.l -> 0).
  const int edge_u = 64 + static_cast<int>(0.95 * 600 * 50 / std::sqrt(500.0 * 500 - 50 * 50));
  CHECK(out.rgb.at<cv::Vec3b>(64, edge_u)[0] < centre[0] * 0.6);
  // Phong with the light at the camera and no specular: albedo * (ambient + diffuse) at the centre.
  request.shading = Shading::kPhong;
  request.phong.ambient = 0.5f;
  request.phong.diffuse = 0.3f;
  request.phong.specular = 0.0f;
  const cv::Vec3b phong = renderer.Render(request).rgb.at<cv::Vec3b>(64, 64);
  for (int c = 0; c < 3; ++c) CHECK(std::abs(phong[c] - 255.0 * 0.8 * albedo[c]) <= 1.0);
  // A white specular highlight brightens the centre toward white.
  request.phong.specular = 0.5f;
  request.phong.specular_whiteness = 1.0f;
  const cv::Vec3b shiny = renderer.Render(request).rgb.at<cv::Vec3b>(64, 64);
  for (int c = 0; c < 3; ++c) CHECK(std::abs(shiny[c] - std::min(255.0, 255.0 * (0.8 * albedo[c] + 0.5))) <= 1.0);
}

// The wider lighting (PhongParams::Extended): at the centre of a sphere facing the camera, with the
// lights at the camera, every term is known in closed form.
TEST_CASE("Renderer.TintedAndExtraLightsAddUp", "[render]") {
  Renderer& renderer = SharedRenderer();
  const Eigen::Vector3f albedo(0.5f, 0.4f, 0.3f);
  const int id = renderer.AddMesh(MakeGeodesicSphere(16, 50.0, albedo));
  RenderRequest request =
      MakeRequest({{id, Rigid3d(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 500)), 1}}, 129, 129);
  request.k = Intrinsics{600, 600, 64, 64};
  request.shading = Shading::kPhong;
  request.phong.ambient = 0.4f;
  request.phong.diffuse = 0.3f;
  request.phong.specular = 0.0f;
  const auto centre = [&] { return renderer.Render(request).rgb.at<cv::Vec3b>(64, 64); };
  const cv::Vec3b plain = centre();
  // White tints and no extra light: the extended path gives the paper's colours.
  request.phong.ambient_colour = Eigen::Vector3f(1, 1, 1.000001f);
  REQUIRE(request.phong.Extended());
  const cv::Vec3b same = centre();
  for (int c = 0; c < 3; ++c) CHECK(std::abs(same[c] - plain[c]) <= 1);
  // Ambient tinted red only, the light green only: R = ambient, G = diffuse, B = nothing.
  request.phong.ambient_colour = Eigen::Vector3f(1, 0, 0);
  request.phong.light_colour = Eigen::Vector3f(0, 1, 0);
  const cv::Vec3b tinted = centre();
  CHECK(std::abs(tinted[0] - 255.0 * 0.4 * albedo[0]) <= 1.0);
  CHECK(std::abs(tinted[1] - 255.0 * 0.3 * albedo[1]) <= 1.0);
  CHECK(tinted[2] == 0);
  // Two further lights at the camera of intensities 0.5 and 1 (blue): their diffuse terms add.
  request.phong.extra_lights = {{Eigen::Vector3f::Zero(), Eigen::Vector3f(0.5f, 0.5f, 0.5f)},
                                {Eigen::Vector3f::Zero(), Eigen::Vector3f(0, 0, 1)}};
  const cv::Vec3b more = centre();
  CHECK(std::abs(more[0] - 255.0 * (0.4 + 0.5 * 0.3) * albedo[0]) <= 1.0);
  CHECK(std::abs(more[1] - 255.0 * (0.3 + 0.5 * 0.3) * albedo[1]) <= 1.0);
  CHECK(std::abs(more[2] - 255.0 * (0.5 * 0.3 + 0.3) * albedo[2]) <= 1.0);
  // A light behind the object adds nothing to the side facing the camera.
  request.phong.extra_lights = {{Eigen::Vector3f(0, 0, 5000), Eigen::Vector3f::Ones()}};
  const cv::Vec3b behind = centre();
  for (int c = 0; c < 3; ++c) CHECK(behind[c] == tinted[c]);
  request.phong.extra_lights.assign(kMaxExtraLights + 1, PointLight());
  CHECK_THROWS(renderer.Render(request));
}

TEST_CASE("Renderer.Deterministic", "[render]") {
  Renderer& renderer = SharedRenderer();
  const int id = renderer.AddMesh(MakeGeodesicSphere(20, 70.0, Eigen::Vector3f(-1, -1, -1)));
  Rng rng = testing::SeededRng("Renderer.Deterministic");
  RenderRequest request = MakeRequest({{id, Rigid3d(RandomRotation(rng), Eigen::Vector3d(10, 5, 600)), 1},
                                       {id, Rigid3d(RandomRotation(rng), Eigen::Vector3d(-60, 20, 750)), 2}});
  request.shading = Shading::kPhong;
  request.phong.light_in_cam = Eigen::Vector3f(300, -200, 0);
  const RenderOutput a = renderer.Render(request);
  const RenderOutput b = renderer.Render(request);
  for (const auto& [x, y] : {std::pair(a.rgb, b.rgb), std::pair(a.depth, b.depth), std::pair(a.instance, b.instance)}) {
    REQUIRE(x.size() == y.size());
    CHECK(std::memcmp(x.data, y.data, x.total() * x.elemSize()) == 0);
  }
  CHECK(cv::countNonZero(a.instance == 2) > 1000);
}

TEST_CASE("Renderer.BackFaceCullingKeepsClosedMeshImages", "[render]") {
  // Demo objects 1, 3, 4 are closed and wound outward: culling their back faces changes no byte.
  RendererOptions cull;
  cull.cull_back_faces = true;
  Renderer culled(cull);
  Renderer& plain = SharedRenderer();
  Rng rng = testing::SeededRng("Renderer.BackFaceCulling");
  for (int obj = 1; obj <= 4; ++obj) {
    const Mesh mesh =
        LoadMesh(testing::SourceDir() + "/tools/demo_assets/models/obj_00000" + std::to_string(obj) + ".ply");
    const int a = plain.AddMesh(mesh), b = culled.AddMesh(mesh);
    for (int i = 0; i < 4; ++i) {
      INFO("object " << obj << ", pose " << i);
      const Rigid3d pose(RandomRotation(rng), Eigen::Vector3d(Uniform(rng, -30, 30), Uniform(rng, -30, 30), 600));
      const RenderOutput x = plain.Render(MakeRequest({{a, pose, 1}}));
      const RenderOutput y = culled.Render(MakeRequest({{b, pose, 1}}));
      CHECK(cv::countNonZero(x.instance) > 100);
      CHECK(culled.CullsBackFaces(b) == (obj != 2));  // the box: six grids with seams by index
      CHECK_FALSE(plain.CullsBackFaces(a));
      CHECK(cv::norm(x.rgb, y.rgb, cv::NORM_INF) == 0);
      CHECK(cv::norm(x.depth, y.depth, cv::NORM_INF) == 0);
    }
  }
  // Object 3 wound inward (culling would show its far side) or with a face removed (open) is drawn
  // two-sided: the same image as without the option.
  const Mesh duck = LoadMesh(testing::SourceDir() + "/tools/demo_assets/models/obj_000003.ply");
  Mesh inward = duck;
  inward.faces.row(1).swap(inward.faces.row(2));
  Mesh open = duck;
  open.faces.conservativeResize(3, open.faces.cols() - 1);
  const Rigid3d at(RandomRotation(rng), Eigen::Vector3d(0, 0, 600));
  for (const Mesh* m : {&inward, &open}) {
    const int id = culled.AddMesh(*m), ref = plain.AddMesh(*m);
    CHECK_FALSE(culled.CullsBackFaces(id));
    const RenderOutput x = plain.Render(MakeRequest({{ref, at, 1}})), y = culled.Render(MakeRequest({{id, at, 1}}));
    CHECK(cv::norm(x.depth, y.depth, cv::NORM_INF) == 0);
  }
}

TEST_CASE("Renderer.RejectsBadRequests", "[render]") {
  Renderer& renderer = SharedRenderer();
  RenderRequest request = MakeRequest({{renderer.NumMeshes() + 5, Rigid3d(), 1}});
  REQUIRE_THROWS_WITH(renderer.Render(request), Catch::Contains("mesh_id"));
  request = MakeRequest({}, 2000, 100);
  REQUIRE_THROWS_WITH(renderer.Render(request), Catch::Contains("max_width"));
  RendererOptions options;
  options.atlas_max_pixels = 10;
  REQUIRE_THROWS_WITH(options.Check(), Catch::Contains("atlas_max_pixels"));
}

TEST_CASE("Renderer.RequireGpuFailsOnSoftwareRenderer", "[render]") {
  const bool software = IsSoftwareRenderer(SharedRenderer().gl_renderer());
  RendererOptions options;
  options.require_gpu = true;
  if (software) {
    REQUIRE_THROWS_WITH(Renderer(options), Catch::Contains("software rasteriser") && Catch::Contains("require_gpu"));
  } else {
    REQUIRE_NOTHROW(Renderer(options));
  }
  CHECK(IsSoftwareRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  CHECK_FALSE(IsSoftwareRenderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
}

}  // namespace
}  // namespace ppc
