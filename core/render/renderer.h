// Offscreen OpenGL renderer of triangle meshes under OpenCV-convention poses, into RGB, depth (mm)
// and instance-id buffers, with the two shadings of the paper:
//  - kLambertian (the proposal renderings, sec. 3): colour = albedo * max(0, n.l), l the unit vector
//    from the surface point toward the camera centre (light at the camera), black background. The
//    centre pixel of a sphere facing the camera therefore shows exactly the albedo.
//  - kPhong (the synthetic observations, appendix): colour = ambient * albedo
//    + diffuse * albedo * max(0, n.l) + specular * mix(albedo, white, specular_whiteness)
//    * max(0, r.v)^shininess, l toward `light_in_cam`, v toward the camera centre, r = reflect(-l, n).
// Colour handling: vertex colours are the albedo and are used as they are (no gamma, no sRGB
// conversion): the 8-bit output is round(255 * clamp(colour, 0, 1)). Both sides of a triangle are
// drawn; normals are interpolated per vertex and renormalised per fragment.
// Pixel convention: OpenCV's (pixel centres at integers, row 0 at the top), so a renderer with the
// intrinsics of a patch (PatchIntrinsics, core/geometry/zoom_in.h) renders that patch directly.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"
#include "core/io/mesh.h"

namespace ppc {

enum class Shading { kLambertian, kPhong };

// A further point light of the Phong shading: its diffuse and specular terms, times `colour`, add to
// the primary light's.
struct PointLight {
  Eigen::Vector3f position_in_cam = Eigen::Vector3f::Zero();  // mm, OpenCV camera frame
  Eigen::Vector3f colour = Eigen::Vector3f::Ones();           // RGB intensity (1: the primary's)
};
inline constexpr int kMaxExtraLights = 7;

// The synthetic-observation shading (paper appendix); weights are used as given (the caller decides
// whether ambient + diffuse sums to one). The paper's shading is one white light and a white
// ambient; the wider randomisation (issue 12) tints them and adds up to kMaxExtraLights lights:
// colour = ambient * ambient_colour * albedo + sum over lights of colour_l * (diffuse * albedo
// * max(0, n.l_l) + specular * spec_colour * max(0, r_l.v)^shininess).
struct PhongParams {
  float ambient = 0.75f;                                     // weight of the ambient term (times albedo)
  float diffuse = 0.25f;                                     // weight of the diffuse term (times albedo * max(0, n.l))
  float specular = 0.3f;                                     // weight of the specular term
  float specular_whiteness = 0.2f;                           // 0: specular colour = albedo, 1: white
  float shininess = 8.0f;                                    // Phong exponent
  Eigen::Vector3f light_in_cam = Eigen::Vector3f::Zero();    // light position, mm, OpenCV camera frame
  Eigen::Vector3f light_colour = Eigen::Vector3f::Ones();    // the primary light's RGB intensity
  Eigen::Vector3f ambient_colour = Eigen::Vector3f::Ones();  // tint of the ambient term
  std::vector<PointLight> extra_lights;                      // at most kMaxExtraLights
  // True when anything beyond the paper's one white light is set (the shader's extended path).
  bool Extended() const {
    return !extra_lights.empty() || light_colour != Eigen::Vector3f::Ones() ||
           ambient_colour != Eigen::Vector3f::Ones();
  }
};

// One mesh instance: the mesh (an id from Renderer::AddMesh) under pose `cam_from_model` (mm).
struct RenderItem {
  int mesh_id = 0;
  Rigid3d cam_from_model;
  int instance_id = 1;  // written to the instance buffer; 1..65535
};

// What to render: items, camera and outputs. width x height must not exceed RendererOptions' maxima.
struct RenderRequest {
  std::vector<RenderItem> items;
  Intrinsics k;                            // render directly in these intrinsics (e.g. a patch's K)
  int width = 0, height = 0;               // pixels
  float near_mm = 10.f, far_mm = 10000.f;  // clipping planes, camera z in mm
  Shading shading = Shading::kLambertian;
  PhongParams phong;  // used with Shading::kPhong
  bool want_rgb = true, want_depth = false, want_instance = false;
};

// Outputs in OpenCV order (row 0 at the top); a Mat is empty when it was not asked for.
struct RenderOutput {
  cv::Mat rgb;       // CV_8UC3, RGB order, black background
  cv::Mat depth;     // CV_32FC1, camera z in mm of the visible surface, 0 where empty
  cv::Mat instance;  // CV_16UC1, instance_id of the visible item, 0 where empty
};

struct RendererOptions {
  bool require_gpu = false;  // throw RenderError if only a software rasteriser is available
  int max_width = 1024;      // largest request width, pixels
  int max_height = 1024;     // largest request height, pixels
  // RenderBatch packs requests of a batch side by side and on top of each other into one
  // framebuffer of at most atlas_max_pixels pixels (>= max_width * max_height) and reads it back once.
  int atlas_max_pixels = 1024 * 1024;
  // Rasteriser threads of Mesa's software renderer (llvmpipe's LP_NUM_THREADS), applied when the
  // environment does not set it and before the process's first context opens; 0: Mesa's default
  // (one per core). 1 leaves the other core to the critic on a 2-core machine. No effect on GPUs.
  int software_threads = 0;
  // Skip triangles facing away from the camera for the meshes where that cannot change an image:
  // closed (every edge in two faces, once in each direction) and wound outward (positive signed
  // volume), checked in AddMesh; other meshes are drawn with both sides. (Silhouette pixels where
  // a back face tied a front face in the depth test can differ.) Half the triangles
  // to rasterise (on llvmpipe 64-px patches: ~1.7 -> ~1 ms per render).
  bool cull_back_faces = false;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("require_gpu", require_gpu);
    v("max_width", max_width);
    v("max_height", max_height);
    v("atlas_max_pixels", atlas_max_pixels);
    v("software_threads", software_threads);
    v("cull_back_faces", cull_back_faces);
  }
};

// Owns one EglContext, the uploaded meshes and the framebuffer. Not thread-safe: use one Renderer per
// thread. Each call makes the context current in the calling thread and releases it on return, so a
// Renderer may be created in one thread and used in another; Renderers in different threads run
// concurrently.
class Renderer {
 public:
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads a mesh once (vertices mm, normals, colours = albedo) and returns its id (0, 1, ...).
  // Precondition: at least one face; colours and normals have one column per vertex.
  int AddMesh(const Mesh& mesh);
  int NumMeshes() const;
  // Whether mesh `mesh_id` is drawn with back faces culled (cull_back_faces and closed + outward).
  bool CullsBackFaces(int mesh_id) const;

  // Renders one request. Throws std::invalid_argument on a bad request (unknown mesh id, size out of
  // range, near >= far, instance_id out of 1..65535), RenderError on a GL failure.
  RenderOutput Render(const RenderRequest& request);
  // Renders many requests with one framebuffer set-up and as few read-backs as the atlas allows
  // (see RendererOptions::atlas_max_pixels); outputs in request order. Each equals Render(request) up
  // to float rounding of the atlas offset: instance ids/colours may differ at a few edge pixels, depth
  // by ~1e-4 mm (tests/render/renderer_batch_test.cc). Results do not depend on threads or history.
  std::vector<RenderOutput> RenderBatch(const std::vector<RenderRequest>& requests);

  // GL_RENDERER string of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string gl_renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The GL clip-space matrix for OpenCV intrinsics: it maps a point in the OpenCV camera frame
// (x right, y down, z forward, mm) to clip coordinates, with w_clip = z. The OpenCV -> GL axis flip
// (y down -> y up, z forward -> -z) is folded in here and nowhere else:
//   P = P_gl * diag(1, -1, -1, 1), where P_gl is the usual right-handed GL projection of the frustum.
// Pixel centre u (OpenCV, integer centres) maps to x_ndc = 2 (u + 0.5) / width - 1 and row v (row 0 at
// the top) to y_ndc = 1 - 2 (v + 0.5) / height, i.e. GL window row height - 1 - v; depth z = near
// maps to z_ndc = -1 and z = far to +1.
// @param k        intrinsics (fx, fy, cx, cy in pixels)
// @param width    image width, pixels
// @param height   image height, pixels
// @param near_mm  near clipping plane, camera z in mm (> 0)
// @param far_mm   far clipping plane, camera z in mm (> near_mm)
Eigen::Matrix4f ProjectionFromIntrinsics(const Intrinsics& k, int width, int height, float near_mm, float far_mm);

}  // namespace ppc
