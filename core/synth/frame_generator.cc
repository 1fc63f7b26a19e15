#include "core/synth/frame_generator.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/geometry/so3.h"
#include "core/io/mesh.h"
#include "core/synth/compositor.h"
#include "core/synth/sensor.h"
#include "core/util/check.h"
#include "core/util/errors.h"
#include "core/util/logging.h"

namespace ppc {

namespace {

cv::Mat InstanceMask(const cv::Mat& instance, int id) { return instance == id; }

// Per-channel gains exp(N(0, sigma)) normalised to a mean of one (a light's or camera's colour cast).
Eigen::Vector3f ColourGains(Rng& rng, double sigma) {
  const double r = std::exp(Normal(rng, 0.0, sigma));  // drawn in this order: R, G, B
  const double g = std::exp(Normal(rng, 0.0, sigma));
  const double b = std::exp(Normal(rng, 0.0, sigma));
  const double mean = (r + g + b) / 3;
  return Eigen::Vector3f(static_cast<float>(r / mean), static_cast<float>(g / mean), static_cast<float>(b / mean));
}

// The Phong parameters of a frame; `background` (CV_8UC3) gives the environment's colour for
// shading.ambient_background_max. The rng is drawn from only for the knobs that are on.
PhongParams SamplePhong(const ShadingOptions& s, const cv::Mat& background, Rng& rng) {
  PhongParams p;
  p.ambient = static_cast<float>(Uniform(rng, s.ambient_min, s.ambient_max));
  p.diffuse = 1.0f - p.ambient;
  p.specular = static_cast<float>(Uniform(rng, s.specular_min, s.specular_max));
  p.specular_whiteness = static_cast<float>(Uniform(rng, s.whiteness_min, s.whiteness_max));
  p.shininess = static_cast<float>(Uniform(rng, s.shininess_min, s.shininess_max));
  const double l = s.light_offset_mm;
  p.light_in_cam = Eigen::Vector3d(Uniform(rng, -l, l), Uniform(rng, -l, l), Uniform(rng, -l, l)).cast<float>();
  // A point U(-h, h) per axis, drawn x, y, z in this order.
  const auto around = [&rng](double h) {
    Eigen::Vector3f v = Eigen::Vector3f::Zero();
    for (int c = 0; c < 3; ++c) v[c] = static_cast<float>(Uniform(rng, -h, h));
    return v;
  };
  if (s.light_colour_sigma > 0) p.light_colour = ColourGains(rng, s.light_colour_sigma);
  if (s.soft_light_mm > 0) {
    const double h = s.soft_light_mm / 2;
    const Eigen::Vector3f centre = p.light_in_cam, colour = p.light_colour / 4;
    p.light_in_cam = centre + around(h);
    p.light_colour = colour;
    for (int i = 0; i < 3; ++i) p.extra_lights.push_back({centre + around(h), colour});
  }
  const int extra = s.extra_lights_max > 0 ? UniformInt(rng, 0, s.extra_lights_max) : 0;
  for (int i = 0; i < extra; ++i) {
    PointLight light;
    light.position_in_cam = around(l);
    light.colour.setConstant(static_cast<float>(Uniform(rng, s.extra_light_min, s.extra_light_max)));
    if (s.light_colour_sigma > 0) light.colour = light.colour.cwiseProduct(ColourGains(rng, s.light_colour_sigma));
    p.extra_lights.push_back(light);
  }
  if (s.ambient_background_max > 0) {
    const cv::Scalar m = cv::mean(background);         // RGB order
    const double mean = (m[0] + m[1] + m[2]) / 3 + 1;  // + 1: a black photo gives a grey, not a NaN
    const double mix = Uniform(rng, 0.0, s.ambient_background_max);
    for (int c = 0; c < 3; ++c) p.ambient_colour[c] = static_cast<float>(1 - mix + mix * (m[c] + 1) / mean);
  }
  return p;
}

}  // namespace

FrameGenerator::FrameGenerator(const DatagenOptions& options,
                               const BopDataset& dataset,
                               const std::vector<int>& target_ids,
                               const BackgroundSource& backgrounds,
                               bool annotate_occluders,
                               const std::map<int, Mesh>* loaded)
    : options_(options), backgrounds_(backgrounds), annotate_occluders_(annotate_occluders) {
  options_.Check();
  renderer_ = std::make_unique<Renderer>(options_.renderer);
  gl_renderer_ = renderer_->gl_renderer();
  for (const auto& [obj_id, info] : dataset.models_info()) {
    const auto known = loaded ? loaded->find(obj_id) : std::map<int, Mesh>::const_iterator();
    const Mesh mesh = loaded && known != loaded->end() ? known->second : LoadMesh(dataset.ModelPath(obj_id));
    Model m;
    m.mesh_id = renderer_->AddMesh(mesh);
    meshes_.push_back(mesh);
    m.center_mm = info.min_mm + 0.5 * info.size_mm;
    const Eigen::Vector3f c = m.center_mm.cast<float>();
    m.radius_mm = (mesh.vertices.colwise() - c).colwise().norm().maxCoeff();
    m.diameter_mm = info.diameter_mm;
    models_[obj_id] = m;
    all_ids_.push_back(obj_id);
  }
  for (int id : target_ids) {
    if (!models_.count(id)) {
      throw IoError("--obj " + std::to_string(id) + " is not in " + dataset.root() +
                    "/models/models_info.json; check the dataset's object ids");
    }
    if (options_.placement.rotation != RotationSampling::kSplit) continue;
    auto& rotations = split_rotations_[id];
    for (int scene_id : dataset.SceneIds(options_.placement.rotation_split)) {
      for (const auto& [im_id, gts] : dataset.LoadScene(options_.placement.rotation_split, scene_id).gt) {
        for (const GtInstance& gt : gts) {
          if (gt.obj_id == id) rotations.push_back(gt.cam_from_model.rotation);
        }
      }
    }
    if (rotations.empty()) {
      throw IoError("placement.rotation is 'split' but split '" + options_.placement.rotation_split + "' of " +
                    dataset.root() + " has no pose of object " + std::to_string(id) +
                    "; use rotation: uniform or another rotation_split");
    }
  }
}

FrameGenerator::~FrameGenerator() = default;

Rigid3d FrameGenerator::PlaceAt(int obj_id, const Eigen::Matrix3d& rotation, double u, double v, double z) const {
  const Model& m = models_.at(obj_id);
  const Eigen::Vector3d center_in_cam = options_.camera.K().Backproject({u, v}, z);
  return Rigid3d(rotation, center_in_cam - rotation * m.center_mm);
}

Rigid3d FrameGenerator::SampleTargetPose(int obj_id, Rng& rng) const {
  const PlacementOptions& p = options_.placement;
  const CameraOptions& cam = options_.camera;
  Eigen::Matrix3d rotation;
  if (p.rotation == RotationSampling::kSplit) {
    const auto& list = split_rotations_.at(obj_id);
    rotation = list[UniformInt(rng, 0, static_cast<int>(list.size()) - 1)];
  } else {
    rotation = RandomRotation(rng);
  }
  const double radius = models_.at(obj_id).radius_mm;
  const double z = p.depth_max_diam > 0
                       ? Uniform(rng, p.depth_min_diam, p.depth_max_diam) * models_.at(obj_id).diameter_mm
                       : Uniform(rng, p.depth_min_mm, p.depth_max_mm);
  const double keep = 1.0 - 2.0 * p.max_outside_fraction;  // share of the radius kept inside
  auto coordinate = [&](double f, int size) {
    const double margin = keep * f * radius / z;
    return margin <= size - 1 - margin ? Uniform(rng, margin, size - 1 - margin) : 0.5 * (size - 1);
  };
  const double u = coordinate(cam.fx, cam.width);
  const double v = coordinate(cam.fy, cam.height);
  return PlaceAt(obj_id, rotation, u, v, z);
}

Rigid3d FrameGenerator::SampleOccluderPose(int obj_id, const Rigid3d& target, int target_id, Rng& rng) const {
  const OcclusionOptions& o = options_.occlusion;
  const Model& t = models_.at(target_id);
  const Eigen::Vector3d target_center = target * t.center_mm;
  const Eigen::Vector2d uv = options_.camera.K().Project(target_center);
  const double r_px = options_.camera.fx * t.radius_mm / target_center.z();
  const double min_z = models_.at(obj_id).radius_mm + 20.0;  // in front of the near plane (10 mm)
  const double z = std::max(min_z, target_center.z() * Uniform(rng, o.depth_factor_min, o.depth_factor_max));
  const double du = Uniform(rng, -1, 1) * o.offset_factor * r_px;
  const double dv = Uniform(rng, -1, 1) * o.offset_factor * r_px;
  return PlaceAt(obj_id, RandomRotation(rng), uv.x() + du, uv.y() + dv, z);
}

RenderRequest FrameGenerator::Request(const std::vector<RenderItem>& items, bool rgb) const {
  RenderRequest r;
  r.items = items;
  r.k = camera_.K();
  r.width = camera_.width;
  r.height = camera_.height;
  r.shading = Shading::kPhong;
  r.phong = phong_;
  r.want_rgb = rgb;
  r.want_depth = true;
  r.want_instance = true;
  return r;
}

bool FrameGenerator::PlaceOccluders(
    const std::vector<int>& targets, Frame* frame, std::vector<RenderItem>* items, Rng& rng, RenderOutput* out) {
  std::vector<int> candidates;
  for (int id : all_ids_) {
    if (std::find(targets.begin(), targets.end(), id) == targets.end()) candidates.push_back(id);
  }
  const size_t num_targets = targets.size();
  for (int attempt = 0; attempt < options_.occlusion.max_tries; ++attempt) {
    items->resize(num_targets);
    frame->objects.resize(num_targets);
    const int anchor = UniformInt(rng, 0, static_cast<int>(num_targets) - 1);
    for (int i = 0; i < options_.occlusion.count; ++i) {
      const int id = candidates[UniformInt(rng, 0, static_cast<int>(candidates.size()) - 1)];
      const Rigid3d pose = SampleOccluderPose(id, (*items)[anchor].cam_from_model, targets[anchor], rng);
      items->push_back({models_.at(id).mesh_id, pose, static_cast<int>(items->size()) + 1});
      FrameObject o;
      o.obj_id = id;
      o.cam_from_model = pose;
      frame->objects.push_back(o);
    }
    *out = renderer_->Render(Request(*items, true));
    bool ok = true;
    for (size_t i = 0; i < num_targets && ok; ++i) {
      ok = cv::countNonZero(InstanceMask(out->instance, static_cast<int>(i) + 1)) >= options_.occlusion.min_visible_px;
    }
    if (ok) return true;
  }
  return false;
}

bool FrameGenerator::TryPlace(const std::vector<int>& targets, Rng& rng, Frame* frame, RenderOutput* out) {
  std::vector<RenderItem> items;
  std::vector<RenderRequest> solo;
  frame->objects.clear();
  for (size_t i = 0; i < targets.size(); ++i) {
    FrameObject o;
    o.obj_id = targets[i];
    o.cam_from_model = SampleTargetPose(targets[i], rng);
    items.push_back({models_.at(targets[i]).mesh_id, o.cam_from_model, static_cast<int>(i) + 1});
    solo.push_back(Request({items.back()}, false));
    frame->objects.push_back(o);
  }
  if (frame->occluded) {
    if (!PlaceOccluders(targets, frame, &items, rng, out)) return false;
  } else {
    *out = renderer_->Render(Request(items, true));
  }
  // Full masks from each object rendered alone, visible masks against the frame's depth image.
  const size_t annotated = annotate_occluders_ ? items.size() : targets.size();
  for (size_t i = targets.size(); i < annotated; ++i) solo.push_back(Request({items[i]}, false));
  return Annotate(*out, renderer_->RenderBatch(solo), items, targets.size(), frame);
}

RendererOptions WideRendererOptions(const RendererOptions& base, const CameraOptions& camera) {
  RendererOptions o = base;
  o.max_width = std::max(base.max_width, 3 * camera.width);
  o.max_height = std::max(base.max_height, 3 * camera.height);
  o.atlas_max_pixels = std::max<int>(base.atlas_max_pixels, o.max_width * o.max_height);
  return o;
}

RenderRequest WideRequest(const RenderItem& item, const CameraOptions& camera) {
  RenderRequest r;
  r.items = {item};
  r.k = Intrinsics{camera.fx, camera.fy, camera.cx + camera.width, camera.cy + camera.height};
  r.width = 3 * camera.width;
  r.height = 3 * camera.height;
  r.want_rgb = false;
  r.want_depth = true;
  return r;
}

cv::Mat FrameGenerator::RenderTruncated(const RenderItem& item, FullSilhouette* full) {
  const CameraOptions& cam = camera_;
  if (!wide_renderer_ || cam.width > wide_camera_.width || cam.height > wide_camera_.height) {
    wide_camera_ = cam;
    wide_renderer_ = std::make_unique<Renderer>(WideRendererOptions(options_.renderer, cam));
    for (const Mesh& mesh : meshes_) wide_renderer_->AddMesh(mesh);
  }
  const cv::Mat large = wide_renderer_->Render(WideRequest(item, cam)).depth;
  full->mask = large > 0;
  full->offset_x = cam.width;
  full->offset_y = cam.height;
  return large(cv::Rect(cam.width, cam.height, cam.width, cam.height)).clone();
}

bool FrameGenerator::Annotate(const RenderOutput& scene,
                              const std::vector<RenderOutput>& alone,
                              const std::vector<RenderItem>& items,
                              size_t num_targets,
                              Frame* frame) {
  frame->depth_scale = options_.output.depth_scale;
  frame->depth = DepthToBop(scene.depth, frame->depth_scale, "frame of seed " + std::to_string(frame->seed));
  // The depth as the file stores it, so that the files and the numbers agree.
  const cv::Mat scene_mm = DepthFromBop(frame->depth, frame->depth_scale);
  bool ok = true;
  for (size_t i = 0; i < alone.size(); ++i) {
    FrameObject& o = frame->objects[i];
    // Objects cut by the image border: as calc_gt_info, the whole silhouette from a 3x canvas.
    FullSilhouette full;
    const bool truncated = TouchesBorder(alone[i].depth > 0);
    const cv::Mat model_mm = truncated ? RenderTruncated(items[i], &full) : alone[i].depth;
    GtAnnotation a = AnnotateInstance(model_mm, scene_mm, frame->k, truncated ? &full : nullptr);
    o.mask = a.mask;
    o.mask_visib = a.mask_visib;
    o.info = a.info;
    ok = ok && (i >= num_targets || o.info.px_count_visib >= options_.occlusion.min_visible_px);
  }
  return ok;
}

void FrameGenerator::Finish(const cv::Mat& render,
                            const cv::Mat& layer,
                            const cv::Mat& background,
                            const std::array<int, 4>& box,
                            Rng& rng,
                            Frame* frame) const {
  // The extent in pixels: a BOP box spans w + 1 columns and h + 1 rows (none for an empty box).
  const double object_sigma = Uniform(rng, options_.blur.object_sigma_min, options_.blur.object_sigma_max) *
                              (std::max(box[2], box[3]) + 1) / options_.blur.object_reference_px;
  frame->rgb = CompositeOverBackground(render, layer, background, object_sigma, options_.blur.border_sigma_px);
  ApplyHsvNoise(options_.hsv_noise, rng, &frame->rgb);
  ApplySensor(options_.sensor, rng, &frame->rgb);
}

Frame FrameGenerator::Generate(const std::vector<int>& targets, uint64_t seed) {
  PPC_CHECK(!targets.empty());
  Rng rng(seed);
  camera_ = options_.camera;
  Frame frame;
  frame.seed = seed;
  frame.k = options_.camera.K();
  frame.num_targets = static_cast<int>(targets.size());
  const cv::Mat background = backgrounds_.Sample(rng, options_.camera.width, options_.camera.height);
  phong_ = SamplePhong(options_.shading, background, rng);
  const bool can_occlude = options_.occlusion.count > 0 && all_ids_.size() > targets.size();
  frame.occluded = Bernoulli(rng, options_.occlusion.share) && can_occlude;
  frame.transparent_occluders =
      frame.occluded && !annotate_occluders_ && Bernoulli(rng, options_.occlusion.transparent_share);
  for (int attempt = 0; attempt < options_.placement.max_tries; ++attempt) {
    RenderOutput out;
    if (!TryPlace(targets, rng, &frame, &out)) continue;
    // Transparent occluders: only the targets are pasted, the occluded pixels keep the background.
    const cv::Mat layer = frame.transparent_occluders
                              ? (out.instance > 0) & (out.instance <= static_cast<int>(targets.size()))
                              : out.instance > 0;
    Finish(out.rgb, layer, background, frame.objects[0].info.bbox_obj, rng, &frame);
    return frame;
  }
  throw PlacementError("no placement of object(s) starting with " + std::to_string(targets[0]) +
                       " keeps every target at >= " + std::to_string(options_.occlusion.min_visible_px) +
                       " visible pixels after " + std::to_string(options_.placement.max_tries) +
                       " tries; widen placement.depth_* or lower occlusion.min_visible_px");
}

Frame FrameGenerator::GenerateFor(const FrameSpec& spec, uint64_t seed) {
  PPC_CHECK_GT(spec.width, 0);
  PPC_CHECK_GT(spec.height, 0);
  PPC_CHECK_MSG(spec.width <= options_.renderer.max_width && spec.height <= options_.renderer.max_height,
                "a " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                    " frame exceeds renderer.max_width/max_height; raise them in the config");
  camera_.width = spec.width, camera_.height = spec.height;
  camera_.fx = spec.k.fx, camera_.fy = spec.k.fy, camera_.cx = spec.k.cx, camera_.cy = spec.k.cy;
  Rng rng(seed);
  Frame frame;
  frame.seed = seed;
  frame.k = spec.k;
  frame.num_targets = static_cast<int>(spec.instances.size());
  const cv::Mat background = backgrounds_.Sample(rng, spec.width, spec.height);
  phong_ = SamplePhong(options_.shading, background, rng);
  std::vector<RenderItem> items;
  std::vector<RenderRequest> solo;
  for (const GtInstance& gt : spec.instances) {
    const auto model = models_.find(gt.obj_id);
    PPC_CHECK_MSG(model != models_.end(), "object " + std::to_string(gt.obj_id) + " has no model in the dataset");
    items.push_back({model->second.mesh_id, gt.cam_from_model, static_cast<int>(items.size()) + 1});
    solo.push_back(Request({items.back()}, false));
    FrameObject o;
    o.obj_id = gt.obj_id;
    o.cam_from_model = gt.cam_from_model;
    frame.objects.push_back(o);
  }
  const RenderOutput out = renderer_->Render(Request(items, true));
  const std::vector<RenderOutput> alone = solo.empty() ? std::vector<RenderOutput>() : renderer_->RenderBatch(solo);
  Annotate(out, alone, items, 0, &frame);  // no visibility floor: the split says what is there
  // The object blur scales with the first instance that has a box, as Generate's with its first target.
  std::array<int, 4> box{{-1, -1, -1, -1}};
  for (const FrameObject& o : frame.objects) {
    if (o.info.bbox_obj[2] >= 0) {
      box = o.info.bbox_obj;
      break;
    }
  }
  Finish(out.rgb, out.instance > 0, background, box, rng, &frame);
  return frame;
}

}  // namespace ppc
