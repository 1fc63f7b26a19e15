#include "core/synth/datagen_options.h"

#include "core/util/check.h"

namespace ppc {

void CameraOptions::Check() const {
  PPC_CHECK_GT(width, 0);
  PPC_CHECK_GT(height, 0);
  PPC_CHECK_LE(width, 16384);
  PPC_CHECK_LE(height, 16384);
  PPC_CHECK_GT(fx, 0.0);
  PPC_CHECK_GT(fy, 0.0);
}

void PlacementOptions::Check() const {
  PPC_CHECK_GT(depth_min_mm, 0.0);
  PPC_CHECK_LE(depth_min_mm, depth_max_mm);
  PPC_CHECK_MSG(
      (depth_min_diam == 0 && depth_max_diam == 0) || (0 < depth_min_diam && depth_min_diam <= depth_max_diam),
      "placement.depth_min_diam / depth_max_diam: both 0 (depth in mm) or 0 < min <= max");
  PPC_CHECK_GE(max_outside_fraction, 0.0);
  PPC_CHECK_LT(max_outside_fraction, 1.0);
  PPC_CHECK_GT(max_tries, 0);
}

void ShadingOptions::Check() const {
  PPC_CHECK(0.0 <= ambient_min && ambient_min <= ambient_max && ambient_max <= 1.0);
  PPC_CHECK(0.0 <= specular_min && specular_min <= specular_max);
  PPC_CHECK(0.0 <= whiteness_min && whiteness_min <= whiteness_max && whiteness_max <= 1.0);
  PPC_CHECK(0.0 < shininess_min && shininess_min <= shininess_max);
  PPC_CHECK_GE(light_offset_mm, 0.0);
  PPC_CHECK_MSG(
      0 <= extra_lights_max && extra_lights_max <= (soft_light_mm > 0 ? kMaxExtraLights - 3 : kMaxExtraLights),
      "shading.extra_lights_max: 0..7, 0..4 with shading.soft_light_mm > 0");
  PPC_CHECK_MSG(0.0 <= extra_light_min && extra_light_min <= extra_light_max && extra_light_max <= 4.0,
                "shading.extra_light_min / extra_light_max: 0 <= min <= max <= 4");
  PPC_CHECK_MSG(soft_light_mm >= 0.0, "shading.soft_light_mm: >= 0");
  PPC_CHECK_MSG(0.0 <= light_colour_sigma && light_colour_sigma <= 1.0, "shading.light_colour_sigma: 0..1");
  PPC_CHECK_MSG(0.0 <= ambient_background_max && ambient_background_max <= 1.0, "shading.ambient_background_max: 0..1");
}

void OcclusionOptions::Check() const {
  PPC_CHECK(0.0 <= share && share <= 1.0);
  PPC_CHECK_GE(count, 0);
  PPC_CHECK_LE(count, 4);  // kMaxShardOccluders
  PPC_CHECK_GE(min_visible_px, 1);
  PPC_CHECK(0.0 <= transparent_share && transparent_share <= 1.0);
  PPC_CHECK(0.0 < depth_factor_min && depth_factor_min <= depth_factor_max && depth_factor_max < 1.0);
  PPC_CHECK_GE(offset_factor, 0.0);
  PPC_CHECK_GT(max_tries, 0);
}

void BlurOptions::Check() const {
  PPC_CHECK_GE(border_sigma_px, 0.0);
  PPC_CHECK(0.0 <= object_sigma_min && object_sigma_min <= object_sigma_max);
  PPC_CHECK_GT(object_reference_px, 0.0);
}

void HsvNoiseOptions::Check() const {
  PPC_CHECK_GE(hue_sigma_deg, 0.0);
  PPC_CHECK_GE(saturation_sigma, 0.0);
  PPC_CHECK_GE(value_sigma, 0.0);
  PPC_CHECK_GE(pixel_sigma, 0.0);
}

void OutputOptions::Check() const {
  PPC_CHECK_GT(frames, 0);
  PPC_CHECK_LE(frames, 100000000);
  PPC_CHECK_GT(frames_per_shard, 0);
  PPC_CHECK_LE(frames_per_shard, 1000000);
  PPC_CHECK_MSG(rgb_format == ".jpg" || rgb_format == ".png", "output.rgb_format: .jpg or .png");
  PPC_CHECK(1 <= jpeg_quality && jpeg_quality <= 100);
  PPC_CHECK_GE(targets_per_frame, 1);
  PPC_CHECK_LE(targets_per_frame, 1000);
  PPC_CHECK_GT(depth_scale, 0.0);
}

void DatagenOptions::Check() const {
  camera.Check();
  placement.Check();
  shading.Check();
  occlusion.Check();
  blur.Check();
  hsv_noise.Check();
  sensor.Check();
  output.Check();
  renderer.Check();
  PPC_CHECK_LE(camera.width, renderer.max_width);
  PPC_CHECK_LE(camera.height, renderer.max_height);
}

}  // namespace ppc
