#include "eval/score_depth.h"

#include <fmt/format.h>
#include <filesystem>

#include "core/io/bop/depth.h"
#include "core/io/mesh.h"
#include "core/util/check.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/logging.h"

namespace ppc {

RenderedDepthSource::RenderedDepthSource(const BopDataset& dataset,
                                         const std::string& split,
                                         const std::string& dump_dir)
    : dataset_(dataset), split_(split), dump_dir_(dump_dir) {
  if (!dump_dir_.empty()) EnsureDirectory(dump_dir_);
}

RenderedDepthSource::~RenderedDepthSource() = default;

cv::Mat RenderedDepthSource::TestDepth(int scene_id, int im_id) {
  if (test_key_ != std::make_tuple(scene_id, im_id)) {
    const Scene& scene = dataset_.LoadScene(split_, scene_id);
    const double scale = scene.camera.at(im_id).depth_scale;
    test_depth_ = ReadDepthMm(dataset_.DepthPath(split_, scene_id, im_id), scale);
    test_key_ = {scene_id, im_id};
    if (!dump_dir_.empty()) WriteNpy(test_depth_, fmt::format("{}/test_s{}_i{}.npy", dump_dir_, scene_id, im_id));
  }
  return test_depth_;
}

Renderer& RenderedDepthSource::RendererFor(cv::Size size) {
  if (!renderer_ || size.width > renderer_size_.width || size.height > renderer_size_.height) {
    RendererOptions o;
    o.max_width = std::max(size.width, renderer_size_.width);
    o.max_height = std::max(size.height, renderer_size_.height);
    o.atlas_max_pixels = o.max_width * o.max_height;
    try {
      renderer_ = std::make_unique<Renderer>(o);
    } catch (const RenderError& e) {
      throw RenderError(std::string(e.what()) +
                        "; VSD needs the EGL renderer for its depth renders (--no-vsd skips VSD)");
    }
    renderer_size_ = {o.max_width, o.max_height};
    PPC_LOG_INFO("VSD depth renders: {} ({}x{})", renderer_->gl_renderer(), o.max_width, o.max_height);
    mesh_ids_.clear();
  }
  return *renderer_;
}

cv::Mat RenderedDepthSource::RenderDepth(int obj_id,
                                         const Rigid3d& cam_from_model,
                                         const Intrinsics& k,
                                         cv::Size size) {
  Renderer& renderer = RendererFor(size);
  if (!mesh_ids_.count(obj_id)) mesh_ids_[obj_id] = renderer.AddMesh(LoadMesh(dataset_.ModelPath(obj_id)));
  RenderRequest r;
  r.items = {RenderItem{mesh_ids_.at(obj_id), cam_from_model, 1}};
  r.k = k;
  r.width = size.width;
  r.height = size.height;
  r.near_mm = 1.0f;
  r.far_mm = 100000.0f;
  r.want_rgb = false;
  r.want_depth = true;
  cv::Mat depth = renderer.Render(r).depth;
  if (!dump_dir_.empty()) {
    const Eigen::Matrix3d& R = cam_from_model.rotation;
    const Eigen::Vector3d& t = cam_from_model.translation;
    index_ += fmt::format(
        "{},{},{},{},{:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g},"
        "{:.17g} {:.17g} {:.17g}\n",
        renders_, std::get<0>(test_key_), std::get<1>(test_key_), obj_id, R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1),
        R(1, 2), R(2, 0), R(2, 1), R(2, 2), t(0), t(1), t(2));
    WriteNpy(depth, fmt::format("{}/render_{}.npy", dump_dir_, renders_));
  }
  ++renders_;
  return depth;
}

std::string RenderedDepthSource::gl_renderer() const { return renderer_ ? renderer_->gl_renderer() : ""; }

void RenderedDepthSource::FinishDump() const {
  if (!dump_dir_.empty()) WriteFileAtomic(dump_dir_ + "/index.csv", "n,scene_id,im_id,obj_id,R,t\n" + index_);
}

bool SplitHasDepth(const BopDataset& dataset,
                   const std::string& split,
                   const std::set<int>& scene_ids,
                   std::string* missing) {
  for (int scene_id : scene_ids) {
    const std::string dir = dataset.SceneDir(split, scene_id) + "/depth";
    if (!std::filesystem::is_directory(dir)) {
      *missing = dir;
      return false;
    }
  }
  return true;
}

void WriteNpy(const cv::Mat& image, const std::string& path) {
  PPC_CHECK_EQ(image.type(), CV_32FC1);
  std::string header =
      fmt::format("{{'descr': '<f4', 'fortran_order': False, 'shape': ({}, {}), }}", image.rows, image.cols);
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string bytes = std::string("\x93NUMPY\x01\x00", 8);
  bytes += static_cast<char>(header.size() & 0xff);
  bytes += static_cast<char>(header.size() >> 8);
  bytes += header;
  const cv::Mat c = image.isContinuous() ? image : image.clone();
  bytes.append(reinterpret_cast<const char*>(c.data), c.total() * sizeof(float));
  WriteFileAtomic(path, bytes);
}

}  // namespace ppc
