// One synthetic frame (paper appendix "Rendering Synthetic Training Data"): target objects under
// sampled poses, Phong-shaded with random light and material weights, optional occluders in
// front (resampled until every target keeps min_visible_px visible pixels, in some frames shown as
// background), composited over a background with object and border blur, optional HSV noise.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/rigid3.h"
#include "core/io/backgrounds.h"
#include "core/io/bop/dataset.h"
#include "core/io/bop/gt_info.h"
#include "core/io/mesh.h"
#include "core/render/renderer.h"
#include "core/synth/datagen_options.h"

namespace ppc {

// One object of a frame with its annotation (BOP scene_gt / scene_gt_info semantics, computed by
// BOP's calc_gt_info rules: core/io/bop/gt_info.h).
struct FrameObject {
  int obj_id = 0;
  Rigid3d cam_from_model;  // mm, OpenCV camera
  cv::Mat mask;            // CV_8UC1 0/255: full silhouette (the object rendered alone)
  cv::Mat mask_visib;      // CV_8UC1 0/255: its visible pixels against the frame's depth image
  GtInfo info;             // BOP boxes (w = max - min), pixel counts, visib_fract
};

struct Frame {
  cv::Mat rgb;                       // CV_8UC3 RGB observation
  cv::Mat depth;                     // CV_16UC1 BOP depth image of the whole frame: mm / depth_scale, 0 = empty
  double depth_scale = 1.0;          // output.depth_scale
  Intrinsics k;                      // its camera
  std::vector<FrameObject> objects;  // the targets first, then the occluders
  int num_targets = 0;
  bool occluded = false;               // occluders were rendered
  bool transparent_occluders = false;  // their pixels show the background (no masks then)
  uint64_t seed = 0;
};

// A frame given in full: its camera, its size and the instances in it (BOP scene_gt order), as a
// BOP split's image describes them.
struct FrameSpec {
  Intrinsics k;                       // cam_K, pixels
  int width = 0, height = 0;          // image size, pixels
  std::vector<GtInstance> instances;  // obj_id and cam_from_model (mm) of every object
};

// The renderer options for BOP's 3x canvas of a `camera` frame: `base` with max sizes 3 W x 3 H.
RendererOptions WideRendererOptions(const RendererOptions& base, const CameraOptions& camera);
// The request that renders `item` alone on that canvas (K shifted by W, H; depth only).
RenderRequest WideRequest(const RenderItem& item, const CameraOptions& camera);

class FrameGenerator {
 public:
  // Loads the models of every object in `dataset` (occluder candidates) and, for rotation "split",
  // the training rotations of `target_ids`. Calls options.Check().
  // @param annotate_occluders  compute occluders' masks and never make them transparent (BOP splits)
  // @param loaded  meshes the caller has already read, by obj_id (a training pool's): used instead
  //                of reading those models again; the others are read from the dataset
  FrameGenerator(const DatagenOptions& options,
                 const BopDataset& dataset,
                 const std::vector<int>& target_ids,
                 const BackgroundSource& backgrounds,
                 bool annotate_occluders,
                 const std::map<int, Mesh>* loaded = nullptr);
  ~FrameGenerator();

  // The frame drawn from `seed` with the objects `targets` (ids among target_ids; deterministic).
  // Throws PlacementError (core/util/errors.h) if no placement keeps every target visible within the tries.
  Frame Generate(const std::vector<int>& targets, uint64_t seed);

  // The frame `spec` describes, rendered with the randomisation drawn from `seed` (background,
  // light and material, object blur, border blend, HSV noise) and no occluders: the instances are
  // the scene. Every instance is annotated, in spec order, however little of it is visible (boxes
  // -1 when nothing is). Deterministic. Throws std::invalid_argument for an obj_id without a model
  // or a size above renderer.max_width / max_height.
  Frame GenerateFor(const FrameSpec& spec, uint64_t seed);

  const std::string& gl_renderer() const { return gl_renderer_; }

 private:
  struct Model {
    int mesh_id = 0;
    Eigen::Vector3d center_mm;  // bounding-box centre
    double radius_mm = 0.0;     // largest vertex distance from the centre
    double diameter_mm = 0.0;   // models_info
  };
  Rigid3d SampleTargetPose(int obj_id, Rng& rng) const;
  Rigid3d SampleOccluderPose(int obj_id, const Rigid3d& target, int target_id, Rng& rng) const;
  Rigid3d PlaceAt(int obj_id, const Eigen::Matrix3d& rotation, double u, double v, double z) const;
  // A request on camera_ (the frame in progress).
  RenderRequest Request(const std::vector<RenderItem>& items, bool rgb) const;
  // One placement attempt (poses, occluders, renders, masks); false if a target stays hidden.
  bool TryPlace(const std::vector<int>& targets, Rng& rng, Frame* frame, RenderOutput* out);
  // The frame's depth image from the scene render and every annotated object's masks and GtInfo
  // from its render alone (`items`: the frame's items, `alone`: the first alone.size() rendered
  // alone); false if a target keeps fewer than min_visible_px visible pixels.
  bool Annotate(const RenderOutput& scene,
                const std::vector<RenderOutput>& alone,
                const std::vector<RenderItem>& items,
                size_t num_targets,
                Frame* frame);
  // An object touching the image border rendered alone on BOP's 3x canvas (calc_gt_info): its
  // depth inside the image and its whole silhouette.
  cv::Mat RenderTruncated(const RenderItem& item, FullSilhouette* full);
  // The observation: `render` over `background` where `layer` is set, the object blur scaled by the
  // BOP box `box` (px), the border blend and HSV noise (draws from `rng`); into frame->rgb.
  void Finish(const cv::Mat& render,
              const cv::Mat& layer,
              const cv::Mat& background,
              const std::array<int, 4>& box,
              Rng& rng,
              Frame* frame) const;
  bool PlaceOccluders(
      const std::vector<int>& targets, Frame* frame, std::vector<RenderItem>* items, Rng& rng, RenderOutput* out);

  DatagenOptions options_;
  BackgroundSource backgrounds_;
  bool annotate_occluders_;
  std::unique_ptr<Renderer> renderer_;
  CameraOptions camera_;                     // the camera of the frame in progress
  std::unique_ptr<Renderer> wide_renderer_;  // for RenderTruncated, made on first use
  CameraOptions wide_camera_;                // the largest camera wide_renderer_ was made for
  std::vector<Mesh> meshes_;                 // by mesh id, for wide_renderer_
  std::map<int, Model> models_;
  std::vector<int> all_ids_;
  std::map<int, std::vector<Eigen::Matrix3d>> split_rotations_;
  PhongParams phong_;
  std::string gl_renderer_;
};

}  // namespace ppc
