// Configuration of ppc_datagen (configs/datagen/*.yaml), paper appendix "Rendering Synthetic
// Training Data" and ARCHITECTURE.md "Defaults": every randomisation range is a key here.
#pragma once

#include <string>

#include "core/geometry/intrinsics.h"
#include "core/render/renderer.h"
#include "core/synth/sensor.h"
#include "core/util/enum_names.h"

namespace ppc {

// Frame size and camera (default: 640 x 480 with the LINEMOD intrinsics).
struct CameraOptions {
  int width = 640, height = 480;                                        // pixels
  double fx = 572.4114, fy = 573.57043, cx = 325.2611, cy = 242.04899;  // pixels
  Intrinsics K() const { return {fx, fy, cx, cy}; }
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("width", width);
    v("height", height);
    v("fx", fx);
    v("fy", fy);
    v("cx", cx);
    v("cy", cy);
  }
};

// How the target's rotation is drawn: uniform over SO(3), or split: among the rotations of the
// object's ground-truth poses in the dataset split `rotation_split` (the training pose distribution).
enum class RotationSampling { kUniform, kSplit };

inline const EnumNameTable<RotationSampling>& EnumNames(RotationSampling) {
  static const EnumNameTable<RotationSampling> names = {{RotationSampling::kUniform, "uniform"},
                                                        {RotationSampling::kSplit, "split"}};
  return names;
}

// Where the target goes.
struct PlacementOptions {
  RotationSampling rotation = RotationSampling::kUniform;
  std::string rotation_split = "train";
  double depth_min_mm = 600.0, depth_max_mm = 1200.0;  // camera z of the model's bounding-box centre
  // > 0: z is instead U(depth_min_diam, depth_max_diam) times the object's diameter, so objects of
  // any size (a pool from 40 to 400 mm) cover the same range of image sizes (f * diameter / z px).
  double depth_min_diam = 0.0, depth_max_diam = 0.0;
  // Share of the bounding circle's radius that may lie outside the frame: 0 keeps the object fully
  // inside, 0.5 lets its centre reach the frame border.
  double max_outside_fraction = 0.0;
  int max_tries = 50;  // pose draws before giving up on a frame
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("rotation", rotation);
    v("rotation_split", rotation_split);
    v("depth_min_mm", depth_min_mm);
    v("depth_max_mm", depth_max_mm);
    v("depth_min_diam", depth_min_diam);
    v("depth_max_diam", depth_max_diam);
    v("max_outside_fraction", max_outside_fraction);
    v("max_tries", max_tries);
  }
};

// Phong parameter ranges (authors' values): ambient U(0.5, 1), diffuse = 1 - ambient, specular
// U(0, 1), whiteness U(0, 0.5), shininess U(1, 32); the light uniform in a box around the camera.
struct ShadingOptions {
  double ambient_min = 0.5, ambient_max = 1.0;
  double specular_min = 0.0, specular_max = 1.0;
  double whiteness_min = 0.0, whiteness_max = 0.5;
  double shininess_min = 1.0, shininess_max = 32.0;
  double light_offset_mm = 1000.0;  // half side of the light box centred on the camera, mm
  // The wider lighting (issue 12 part 3; all off by default, the paper's one white light):
  // U{0..extra_lights_max} further lights in the same box, each of intensity U(extra_light_min,
  // extra_light_max) times the primary's; with soft_light_mm > 0 the primary is an area-like light
  // of four quarter-intensity points jittered U(-s/2, s/2) per axis around its position (three of
  // the kMaxExtraLights = 7 slots, so at most 4 further lights then); every light's colour gets
  // per-channel gains exp(N(0, light_colour_sigma)) normalised to a mean of one; the ambient colour
  // is white mixed with the background's mean colour (normalised likewise) by U(0,
  // ambient_background_max), the environment's light.
  int extra_lights_max = 0;
  double extra_light_min = 0.2, extra_light_max = 0.6;
  double soft_light_mm = 0.0;
  double light_colour_sigma = 0.0;
  double ambient_background_max = 0.0;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("ambient_min", ambient_min);
    v("ambient_max", ambient_max);
    v("specular_min", specular_min);
    v("specular_max", specular_max);
    v("whiteness_min", whiteness_min);
    v("whiteness_max", whiteness_max);
    v("shininess_min", shininess_min);
    v("shininess_max", shininess_max);
    v("light_offset_mm", light_offset_mm);
    v("extra_lights_max", extra_lights_max);
    v("extra_light_min", extra_light_min);
    v("extra_light_max", extra_light_max);
    v("soft_light_mm", soft_light_mm);
    v("light_colour_sigma", light_colour_sigma);
    v("ambient_background_max", ambient_background_max);
  }
};

// Occluders: in `share` of the frames `count` other objects of the dataset in front of the target,
// resampled until every target keeps `min_visible_px`; in `transparent_share` of the occluded
// frames their pixels show the background (paper: 50 %, 2, 200 px, 50 %).
struct OcclusionOptions {
  double share = 0.5;
  int count = 2;
  int min_visible_px = 200;
  double transparent_share = 0.5;
  double depth_factor_min = 0.6, depth_factor_max = 0.9;  // occluder z / target z
  double offset_factor = 1.0;  // lateral offset from the target centre, times its radius in px
  int max_tries = 30;          // occluder draws per target pose
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("share", share);
    v("count", count);
    v("min_visible_px", min_visible_px);
    v("transparent_share", transparent_share);
    v("depth_factor_min", depth_factor_min);
    v("depth_factor_max", depth_factor_max);
    v("offset_factor", offset_factor);
    v("max_tries", max_tries);
  }
};

// Blending: a Gaussian blur of the whole object with sigma U(min, max) * extent / reference_px
// (extent: the larger side of the target's box, px), then the border blended with sigma border_px.
struct BlurOptions {
  double border_sigma_px = 1.0;
  double object_sigma_min = 0.2, object_sigma_max = 0.5;
  double object_reference_px = 100.0;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("border_sigma_px", border_sigma_px);
    v("object_sigma_min", object_sigma_min);
    v("object_sigma_max", object_sigma_max);
    v("object_reference_px", object_reference_px);
  }
};

// HSV noise on the whole observed image (paper: for synthetic-only training): per-image hue shift,
// saturation and value gains ~ N(0, sigma), plus per-pixel value noise (0..255 scale).
struct HsvNoiseOptions {
  bool enabled = false;
  double hue_sigma_deg = 4.0;
  double saturation_sigma = 0.1;
  double value_sigma = 0.1;
  double pixel_sigma = 3.0;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("enabled", enabled);
    v("hue_sigma_deg", hue_sigma_deg);
    v("saturation_sigma", saturation_sigma);
    v("value_sigma", value_sigma);
    v("pixel_sigma", pixel_sigma);
  }
};

// What is written. hdf5: `frames` per target object in shards of `frames_per_shard`; bop: `frames`
// in all, one scene per shard, `targets_per_frame` of the --obj objects per frame. `depth_scale`:
// the depth images store mm / depth_scale in 16 bits (0.1: 0.1 mm steps up to 6.5 m);
// the visibility masks of both formats are computed against that stored depth.
struct OutputOptions {
  int frames = 1000;
  int frames_per_shard = 250;
  std::string rgb_format = ".jpg";  // ".jpg" or ".png"
  int jpeg_quality = 95;
  int targets_per_frame = 1;
  double depth_scale = 0.1;          // mm per depth-image unit (BOP's depth_scale)
  std::string background_image_set;  // VOC image set name or list file; empty: all photos
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("frames", frames);
    v("frames_per_shard", frames_per_shard);
    v("rgb_format", rgb_format);
    v("jpeg_quality", jpeg_quality);
    v("targets_per_frame", targets_per_frame);
    v("depth_scale", depth_scale);
    v("background_image_set", background_image_set);
  }
};

struct DatagenOptions {
  CameraOptions camera;
  PlacementOptions placement;
  ShadingOptions shading;
  OcclusionOptions occlusion;
  BlurOptions blur;
  HsvNoiseOptions hsv_noise;
  SensorOptions sensor;
  OutputOptions output;
  RendererOptions renderer;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("camera", camera);
    v("placement", placement);
    v("shading", shading);
    v("occlusion", occlusion);
    v("blur", blur);
    v("hsv_noise", hsv_noise);
    v("sensor", sensor);
    v("output", output);
    v("renderer", renderer);
  }
};

}  // namespace ppc
