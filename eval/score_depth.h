// The depth VSD needs (core/metrics/bop_recall.h DepthSource) from a BOP split: the test image's
// depth/{im_id:06d}.png (core/io/bop/depth.h) and depth renders of the models with the headless EGL
// renderer (core/render), in the frame's cam_K at the depth image's size.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <tuple>

#include "core/io/bop/dataset.h"
#include "core/metrics/bop_recall.h"
#include "core/render/renderer.h"

namespace ppc {

class RenderedDepthSource : public DepthSource {
 public:
  // `dump_dir` non-empty: every depth image handed out is also written there as a float32 .npy
  // (test_s{scene}_i{im}.npy, render_{n}.npy with index.csv: n, scene, im, obj, R, t), for
  // tools/check_bop_metrics.py.
  RenderedDepthSource(const BopDataset& dataset, const std::string& split, const std::string& dump_dir = "");
  ~RenderedDepthSource() override;

  cv::Mat TestDepth(int scene_id, int im_id) override;
  cv::Mat RenderDepth(int obj_id, const Rigid3d& cam_from_model, const Intrinsics& k, cv::Size size) override;
  // The renderer's GL_RENDERER string (empty before the first render).
  std::string gl_renderer() const;

  // Writes dump_dir/index.csv (atomic); call after scoring. No-op without a dump dir.
  void FinishDump() const;

 private:
  Renderer& RendererFor(cv::Size size);

  const BopDataset& dataset_;
  std::string split_;
  std::string dump_dir_;
  std::unique_ptr<Renderer> renderer_;
  cv::Size renderer_size_;
  std::map<int, int> mesh_ids_;  // obj_id -> renderer mesh id
  std::tuple<int, int> test_key_{-1, -1};
  cv::Mat test_depth_;
  int renders_ = 0;
  std::string index_;
};

// Whether every scene of `scene_ids` in the split has a depth/ folder; `missing` gets the first
// folder that does not.
bool SplitHasDepth(const BopDataset& dataset,
                   const std::string& split,
                   const std::set<int>& scene_ids,
                   std::string* missing);

// Writes a CV_32FC1 image as a little-endian float32 .npy (numpy format 1.0), atomically.
void WriteNpy(const cv::Mat& image, const std::string& path);

}  // namespace ppc
