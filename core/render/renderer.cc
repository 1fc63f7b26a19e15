#include "core/render/renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>

#include "core/render/egl_context.h"
#include "core/render/gl_objects.h"
#include "core/render/shaders.h"
#include "core/util/check.h"
#include "core/util/errors.h"
#include "core/util/logging.h"

namespace ppc {
namespace {

struct GpuMesh {
  gl::Object vao, vertices, indices;
  GLsizei index_count = 0;
  bool cull = false;  // back faces culled (closed, outward-wound mesh and cull_back_faces)
};

// Closed (each directed edge once, its reverse once) and wound outward (positive signed volume).
bool ClosedAndOutward(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> edges;
  double volume6 = 0.0;
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    const int v[3] = {mesh.faces(0, f), mesh.faces(1, f), mesh.faces(2, f)};
    for (int k = 0; k < 3; ++k) {
      if (++edges[{v[k], v[(k + 1) % 3]}] > 1) return false;
    }
    const Eigen::Vector3d a = mesh.vertices.col(v[0]).cast<double>(), b = mesh.vertices.col(v[1]).cast<double>(),
                          c = mesh.vertices.col(v[2]).cast<double>();
    volume6 += a.dot(b.cross(c));
  }
  for (const auto& [edge, count] : edges) {
    if (!edges.count({edge.second, edge.first})) return false;
  }
  return volume6 > 0.0;
}

// Where a request lands in the atlas framebuffer: lower-left corner in GL window coordinates.
struct Placement {
  int x = 0, y = 0;
};

// A run of consecutive requests [begin, end) drawn into one atlas of width x height and read back once.
struct Chunk {
  size_t begin = 0, end = 0;
  int width = 0, height = 0;
  bool rgb = false, depth = false, instance = false;
  std::vector<Placement> places;
};

// Shelf packing: requests left to right in rows no wider than `row_limit`, rows stacked upward; a new
// chunk starts when the atlas would exceed `max_pixels` or `max_side`. Each chunk holds >= 1 request.
std::vector<Chunk> PackChunks(const std::vector<RenderRequest>& requests, int max_pixels, int max_side) {
  int widest = 0;
  for (const RenderRequest& r : requests) widest = std::max(widest, r.width);
  const int row_limit = std::max(widest, std::min(max_side, static_cast<int>(std::sqrt(double(max_pixels)))));
  std::vector<Chunk> chunks;
  Chunk chunk;
  int x = 0, row_y = 0, row_h = 0;
  for (size_t i = 0; i < requests.size(); ++i) {
    const RenderRequest& r = requests[i];
    if (x > 0 && x + r.width > row_limit) {  // next row
      row_y += row_h;
      x = 0;
      row_h = 0;
    }
    const int top = std::max(row_y + r.height, chunk.height);
    const bool full = top > max_side || static_cast<int64_t>(row_limit) * top > max_pixels;
    if (full && !chunk.places.empty()) {
      chunk.end = i;
      chunks.push_back(chunk);
      chunk = Chunk();
      chunk.begin = i;
      x = row_y = row_h = 0;
    }
    chunk.places.push_back({x, row_y});
    chunk.width = std::max(chunk.width, x + r.width);
    chunk.height = std::max(chunk.height, row_y + r.height);
    chunk.rgb |= r.want_rgb;
    chunk.depth |= r.want_depth;
    chunk.instance |= r.want_instance;
    x += r.width;
    row_h = std::max(row_h, r.height);
  }
  chunk.end = requests.size();
  if (!chunk.places.empty()) chunks.push_back(chunk);
  return chunks;
}

Eigen::Matrix4f PoseMatrix(const Rigid3d& cam_from_model) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = cam_from_model.rotation;
  m.topRightCorner<3, 1>() = cam_from_model.translation;
  return m.cast<float>();
}

// The request's region of a bottom-up atlas read-back, as an OpenCV (top-down) image of its own.
cv::Mat ExtractFlipped(const cv::Mat& atlas, const Placement& place, int width, int height) {
  cv::Mat out;
  cv::flip(atlas(cv::Rect(place.x, place.y, width, height)), out, 0);
  return out;
}

}  // namespace

void RendererOptions::Check() const {
  PPC_CHECK_GT(max_width, 0);
  PPC_CHECK_GT(max_height, 0);
  // Resource limits, checked before a framebuffer is allocated (GL's own limit is often 16384).
  PPC_CHECK_LE(max_width, 16384);
  PPC_CHECK_LE(max_height, 16384);
  PPC_CHECK_LE(static_cast<int64_t>(atlas_max_pixels), int64_t{1} << 28);
  PPC_CHECK_GE(static_cast<int64_t>(atlas_max_pixels), static_cast<int64_t>(max_width) * max_height);
  PPC_CHECK_GE(software_threads, 0);
}

struct Renderer::Impl {
  RendererOptions options;
  EglContext context;  // declared first: destroyed last, after the GL objects below
  gl::Object program;
  GLint loc_cam_from_model = -1, loc_clip_from_cam = -1, loc_phong = -1, loc_weights = -1, loc_shininess = -1,
        loc_light = -1, loc_instance = -1, loc_extended = -1, loc_light_colour = -1, loc_ambient_colour = -1,
        loc_num_extra = -1, loc_extra_position = -1, loc_extra_colour = -1;
  std::vector<GpuMesh> meshes;
  gl::Object fbo, rb_rgb, rb_z, rb_instance, rb_depth;
  int fbo_width = 0, fbo_height = 0;
  GLint max_renderbuffer_size = 0;

  explicit Impl(const RendererOptions& o) : options(o), context(EglContextOptions{o.require_gpu}) {}
  ~Impl() {
    try {
      context.MakeCurrent();
    } catch (const RenderError& e) {
      PPC_LOG_ERROR("Renderer destroyed while its context is current in another thread: {}", e.what());
    }
  }
  void Setup();
  void EnsureFramebuffer(int width, int height);
  void ValidateRequest(const RenderRequest& r) const;
  void DrawRequest(const RenderRequest& r, const Placement& place);
  void RenderChunk(const std::vector<RenderRequest>& requests, const Chunk& chunk, std::vector<RenderOutput>* outputs);
};

// Makes the context current for the duration of a public call, and releases it on return so the
// Renderer may move between threads.
class ScopedCurrent {
 public:
  explicit ScopedCurrent(EglContext& context) : context_(context) { context_.MakeCurrent(); }
  ~ScopedCurrent() {
    try {
      context_.ReleaseCurrent();
    } catch (const RenderError& e) {
      PPC_LOG_ERROR("{}", e.what());
    }
  }

 private:
  EglContext& context_;
};

void Renderer::Impl::Setup() {
  program = gl::MakeProgram(shaders::kVertex, shaders::kFragment);
  const GLuint p = program.id();
  loc_cam_from_model = glGetUniformLocation(p, "u_cam_from_model");
  loc_clip_from_cam = glGetUniformLocation(p, "u_clip_from_cam");
  loc_phong = glGetUniformLocation(p, "u_phong");
  loc_weights = glGetUniformLocation(p, "u_phong_weights");
  loc_shininess = glGetUniformLocation(p, "u_shininess");
  loc_light = glGetUniformLocation(p, "u_light_in_cam");
  loc_instance = glGetUniformLocation(p, "u_instance");
  loc_extended = glGetUniformLocation(p, "u_extended");
  loc_light_colour = glGetUniformLocation(p, "u_light_colour");
  loc_ambient_colour = glGetUniformLocation(p, "u_ambient_colour");
  loc_num_extra = glGetUniformLocation(p, "u_num_extra");
  loc_extra_position = glGetUniformLocation(p, "u_extra_position");
  loc_extra_colour = glGetUniformLocation(p, "u_extra_colour");
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer_size);
  PPC_CHECK_LE(std::max(options.max_width, options.max_height), max_renderbuffer_size);
  fbo = gl::MakeFramebuffer();
  rb_rgb = gl::MakeRenderbuffer();
  rb_z = gl::MakeRenderbuffer();
  rb_instance = gl::MakeRenderbuffer();
  rb_depth = gl::MakeRenderbuffer();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // per mesh in DrawRequest
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);  // determinism: no ordered dither on the 8-bit conversion
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl::CheckGlError("Renderer setup");
}

// Grows (never shrinks) the framebuffer to at least width x height.
void Renderer::Impl::EnsureFramebuffer(int width, int height) {
  if (width <= fbo_width && height <= fbo_height) return;
  // The new size is recorded only once storage for it exists: a failed allocation must not leave a
  // renderer that believes it has a framebuffer it does not have.
  const int new_width = std::max(width, fbo_width), new_height = std::max(height, fbo_height);
  const std::pair<gl::Object*, GLenum> buffers[] = {
      {&rb_rgb, GL_RGBA8}, {&rb_z, GL_R32F}, {&rb_instance, GL_R16UI}, {&rb_depth, GL_DEPTH_COMPONENT32F}};
  for (const auto& [rb, format] : buffers) {
    glBindRenderbuffer(GL_RENDERBUFFER, rb->id());
    glRenderbufferStorage(GL_RENDERBUFFER, format, new_width, new_height);
  }
  gl::CheckGlError("framebuffer storage of " + std::to_string(new_width) + " x " + std::to_string(new_height));
  fbo_width = new_width;
  fbo_height = new_height;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_rgb.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, rb_z.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_RENDERBUFFER, rb_instance.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb_depth.id());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("framebuffer " + std::to_string(fbo_width) + "x" + std::to_string(fbo_height) +
                      " is incomplete (status " + std::to_string(status) + "); lower max_width/height");
  gl::CheckGlError("EnsureFramebuffer");
}

void Renderer::Impl::ValidateRequest(const RenderRequest& r) const {
  PPC_CHECK_GT(r.width, 0);
  PPC_CHECK_GT(r.height, 0);
  PPC_CHECK_LE(r.width, options.max_width);
  PPC_CHECK_LE(r.height, options.max_height);
  PPC_CHECK_GT(r.near_mm, 0.f);
  PPC_CHECK_GT(r.far_mm, r.near_mm);
  PPC_CHECK_LE(static_cast<int>(r.phong.extra_lights.size()), kMaxExtraLights);
  for (const RenderItem& item : r.items) {
    PPC_CHECK_GE(item.mesh_id, 0);
    PPC_CHECK_LT(item.mesh_id, static_cast<int>(meshes.size()));
    PPC_CHECK_GE(item.instance_id, 1);
    PPC_CHECK_LE(item.instance_id, 65535);
    PPC_CHECK_MSG(item.cam_from_model.AllFinite(), "pose of mesh " << item.mesh_id << " is not finite");
  }
}

void Renderer::Impl::DrawRequest(const RenderRequest& r, const Placement& place) {
  glViewport(place.x, place.y, r.width, r.height);
  glScissor(place.x, place.y, r.width, r.height);
  const Eigen::Matrix4f clip_from_cam = ProjectionFromIntrinsics(r.k, r.width, r.height, r.near_mm, r.far_mm);
  glUniformMatrix4fv(loc_clip_from_cam, 1, GL_FALSE, clip_from_cam.data());
  glUniform1i(loc_phong, r.shading == Shading::kPhong ? 1 : 0);
  const PhongParams& ph = r.phong;
  glUniform4f(loc_weights, ph.ambient, ph.diffuse, ph.specular, ph.specular_whiteness);
  glUniform1f(loc_shininess, ph.shininess);
  glUniform3f(loc_light, ph.light_in_cam.x(), ph.light_in_cam.y(), ph.light_in_cam.z());
  const bool extended = r.shading == Shading::kPhong && ph.Extended();
  glUniform1i(loc_extended, extended ? 1 : 0);
  if (extended) {
    glUniform3fv(loc_light_colour, 1, ph.light_colour.data());
    glUniform3fv(loc_ambient_colour, 1, ph.ambient_colour.data());
    const int n = static_cast<int>(ph.extra_lights.size());
    glUniform1i(loc_num_extra, n);
    std::vector<float> position(3 * kMaxExtraLights, 0.f), colour(3 * kMaxExtraLights, 0.f);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) {
        position[3 * i + c] = ph.extra_lights[i].position_in_cam[c];
        colour[3 * i + c] = ph.extra_lights[i].colour[c];
      }
    glUniform3fv(loc_extra_position, kMaxExtraLights, position.data());
    glUniform3fv(loc_extra_colour, kMaxExtraLights, colour.data());
  }
  for (const RenderItem& item : r.items) {
    const GpuMesh& mesh = meshes[item.mesh_id];
    const Eigen::Matrix4f cam_from_model = PoseMatrix(item.cam_from_model);
    glUniformMatrix4fv(loc_cam_from_model, 1, GL_FALSE, cam_from_model.data());
    glUniform1ui(loc_instance, static_cast<GLuint>(item.instance_id));
    if (mesh.cull) {
      glEnable(GL_CULL_FACE);
    } else {
      glDisable(GL_CULL_FACE);
    }
    glBindVertexArray(mesh.vao.id());
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  }
}

void Renderer::Impl::RenderChunk(const std::vector<RenderRequest>& requests,
                                 const Chunk& chunk,
                                 std::vector<RenderOutput>* outputs) {
  EnsureFramebuffer(chunk.width, chunk.height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
  const GLenum all[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(3, all);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, chunk.width, chunk.height);
  const GLfloat zero_f[4] = {0, 0, 0, 0};
  const GLuint zero_u[4] = {0, 0, 0, 0};
  const GLfloat far_depth = 1.0f;
  glClearBufferfv(GL_COLOR, 0, zero_f);
  glClearBufferfv(GL_COLOR, 1, zero_f);
  glClearBufferuiv(GL_COLOR, 2, zero_u);
  glClearBufferfv(GL_DEPTH, 0, &far_depth);
  // Draw buffers are set once per chunk (the union of what its requests want): changing framebuffer
  // state between requests makes llvmpipe flush and re-process the whole atlas each time.
  const GLenum draw[] = {chunk.rgb ? GLenum(GL_COLOR_ATTACHMENT0) : GLenum(GL_NONE),
                         chunk.depth ? GLenum(GL_COLOR_ATTACHMENT1) : GLenum(GL_NONE),
                         chunk.instance ? GLenum(GL_COLOR_ATTACHMENT2) : GLenum(GL_NONE)};
  glDrawBuffers(3, draw);
  glUseProgram(program.id());
  for (size_t i = chunk.begin; i < chunk.end; ++i) DrawRequest(requests[i], chunk.places[i - chunk.begin]);
  gl::CheckGlError("RenderBatch draw");
  // One read-back per attachment for the whole chunk, then each request's region flipped to row 0 at
  // the top (GL rows grow upward, OpenCV rows downward).
  struct Target {
    bool wanted;
    GLenum attachment, format, type;
    int cv_type;
    cv::Mat RenderOutput::*field;
    bool RenderRequest::*want;
  };
  const Target targets[] = {
      {chunk.rgb, GL_COLOR_ATTACHMENT0, GL_RGB, GL_UNSIGNED_BYTE, CV_8UC3, &RenderOutput::rgb,
       &RenderRequest::want_rgb},
      {chunk.depth, GL_COLOR_ATTACHMENT1, GL_RED, GL_FLOAT, CV_32FC1, &RenderOutput::depth, &RenderRequest::want_depth},
      {chunk.instance, GL_COLOR_ATTACHMENT2, GL_RED_INTEGER, GL_UNSIGNED_SHORT, CV_16UC1, &RenderOutput::instance,
       &RenderRequest::want_instance}};
  cv::Mat atlas;
  for (const Target& t : targets) {
    if (!t.wanted) continue;
    atlas.create(chunk.height, chunk.width, t.cv_type);
    glReadBuffer(t.attachment);
    glReadPixels(0, 0, chunk.width, chunk.height, t.format, t.type, atlas.data);
    for (size_t i = chunk.begin; i < chunk.end; ++i) {
      const RenderRequest& r = requests[i];
      if (r.*t.want) (*outputs)[i].*t.field = ExtractFlipped(atlas, chunk.places[i - chunk.begin], r.width, r.height);
    }
  }
  glDisable(GL_SCISSOR_TEST);
  gl::CheckGlError("RenderBatch read-back");
}

Renderer::Renderer(const RendererOptions& options) {
  options.Check();
  // llvmpipe reads LP_NUM_THREADS once, when the process's shared display is initialised by the
  // first renderer, so only the first renderer's value can take effect. Setting it once, before any
  // renderer exists, also keeps setenv away from threads already inside Mesa (getenv is not safe
  // against a concurrent setenv).
  static std::once_flag software_threads_once;
  std::call_once(software_threads_once, [&options] {
    if (options.software_threads > 0 && std::getenv("LP_NUM_THREADS") == nullptr)
      setenv("LP_NUM_THREADS", std::to_string(options.software_threads).c_str(), 0);
  });
  impl_ = std::make_unique<Impl>(options);
  ScopedCurrent current(impl_->context);
  impl_->Setup();
}

Renderer::~Renderer() = default;

int Renderer::AddMesh(const Mesh& mesh) {
  const int n = mesh.NumVertices();
  PPC_CHECK_GT(mesh.NumFaces(), 0);
  PPC_CHECK_EQ(mesh.normals.cols(), n);
  PPC_CHECK_EQ(mesh.colors.cols(), n);
  PPC_CHECK_MSG(mesh.faces.size() == 0 || (mesh.faces.minCoeff() >= 0 && mesh.faces.maxCoeff() < n),
                "mesh face indices out of range 0.." << n - 1);
  std::vector<float> interleaved(static_cast<size_t>(n) * 9);
  for (int i = 0; i < n; ++i) {
    float* v = &interleaved[static_cast<size_t>(i) * 9];
    for (int c = 0; c < 3; ++c) {
      v[c] = mesh.vertices(c, i);
      v[3 + c] = mesh.normals(c, i);
      v[6 + c] = mesh.colors(c, i);
    }
  }
  const Eigen::Matrix<uint32_t, 3, Eigen::Dynamic> indices = mesh.faces.cast<uint32_t>();
  ScopedCurrent current(impl_->context);
  GpuMesh gpu{gl::MakeVertexArray(), gl::MakeBuffer(), gl::MakeBuffer(), static_cast<GLsizei>(indices.size()),
              impl_->options.cull_back_faces && ClosedAndOutward(mesh)};
  glBindVertexArray(gpu.vao.id());
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vertices.id());
  glBufferData(GL_ARRAY_BUFFER, interleaved.size() * sizeof(float), interleaved.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices.id());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(uint32_t), indices.data(), GL_STATIC_DRAW);
  for (GLuint attribute = 0; attribute < 3; ++attribute) {
    glEnableVertexAttribArray(attribute);
    glVertexAttribPointer(attribute, 3, GL_FLOAT, GL_FALSE, 9 * sizeof(float),
                          reinterpret_cast<const void*>(attribute * 3 * sizeof(float)));
  }
  glBindVertexArray(0);
  gl::CheckGlError("AddMesh");
  impl_->meshes.push_back(std::move(gpu));
  return static_cast<int>(impl_->meshes.size()) - 1;
}

int Renderer::NumMeshes() const { return static_cast<int>(impl_->meshes.size()); }

bool Renderer::CullsBackFaces(int mesh_id) const {
  PPC_CHECK_GE(mesh_id, 0);
  PPC_CHECK_LT(mesh_id, NumMeshes());
  return impl_->meshes[static_cast<size_t>(mesh_id)].cull;
}

RenderOutput Renderer::Render(const RenderRequest& request) { return RenderBatch({request}).front(); }

std::vector<RenderOutput> Renderer::RenderBatch(const std::vector<RenderRequest>& requests) {
  for (const RenderRequest& r : requests) impl_->ValidateRequest(r);
  std::vector<RenderOutput> outputs(requests.size());
  if (requests.empty()) return outputs;
  ScopedCurrent current(impl_->context);
  const int max_side = impl_->max_renderbuffer_size;
  for (const Chunk& chunk : PackChunks(requests, impl_->options.atlas_max_pixels, max_side))
    impl_->RenderChunk(requests, chunk, &outputs);
  return outputs;
}

std::string Renderer::gl_renderer() const { return impl_->context.gl_renderer(); }

}  // namespace ppc
