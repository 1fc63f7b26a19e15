// GLSL sources of the renderer (internal to core/render). Inputs are in the OpenCV camera frame
// (x right, y down, z forward, mm); u_clip_from_cam (ProjectionFromIntrinsics) holds the only
// OpenCV -> GL axis flip. Outputs: location 0 colour (RGBA8), 1 camera z in mm (R32F), 2 instance id
// (R16UI). Shading formulas: see renderer.h.
#pragma once

namespace ppc::shaders {

inline constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 in_position;  // model frame, mm
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec3 in_albedo;
uniform mat4 u_cam_from_model;   // OpenCV camera frame
uniform mat4 u_clip_from_cam;    // ProjectionFromIntrinsics, includes the OpenCV -> GL flip
out vec3 v_point_in_cam;
out vec3 v_normal_in_cam;
out vec3 v_albedo;
void main() {
  vec4 point_in_cam = u_cam_from_model * vec4(in_position, 1.0);
  v_point_in_cam = point_in_cam.xyz;
  v_normal_in_cam = mat3(u_cam_from_model) * in_normal;
  v_albedo = in_albedo;
  gl_Position = u_clip_from_cam * point_in_cam;
}
)";

inline constexpr const char* kFragment = R"(#version 330 core
in vec3 v_point_in_cam;
in vec3 v_normal_in_cam;
in vec3 v_albedo;
uniform int u_phong;            // 0: Lambertian, light at the camera centre; 1: Phong
uniform vec4 u_phong_weights;   // ambient, diffuse, specular, specular whiteness
uniform float u_shininess;
uniform vec3 u_light_in_cam;    // mm
uniform int u_extended;         // 1: tinted lights and ambient, extra lights (PhongParams::Extended)
uniform vec3 u_light_colour;
uniform vec3 u_ambient_colour;
uniform int u_num_extra;
uniform vec3 u_extra_position[7];  // kMaxExtraLights
uniform vec3 u_extra_colour[7];
uniform uint u_instance;
layout(location = 0) out vec4 out_rgb;
layout(location = 1) out float out_z_mm;
layout(location = 2) out uint out_instance;
// Diffuse and specular terms of one light at `light` (mm).
vec3 Direct(vec3 light, vec3 n, vec3 to_camera, vec3 spec_colour) {
  vec3 to_light = normalize(light - v_point_in_cam);
  float n_dot_l = dot(n, to_light);
  float spec = n_dot_l > 0.0 ? pow(max(0.0, dot(reflect(-to_light, n), to_camera)), u_shininess) : 0.0;
  return v_albedo * (u_phong_weights.y * max(0.0, n_dot_l)) + u_phong_weights.z * spec * spec_colour;
}
void main() {
  vec3 to_camera = normalize(-v_point_in_cam);
  vec3 n = normalize(v_normal_in_cam);
  if (dot(n, to_camera) < 0.0) n = -n;  // two-sided: the visible side faces the camera
  vec3 colour;
  if (u_phong == 0) {
    colour = v_albedo * max(0.0, dot(n, to_camera));
  } else if (u_extended == 1) {
    vec3 spec_colour = mix(v_albedo, vec3(1.0), u_phong_weights.w);
    colour = v_albedo * u_phong_weights.x * u_ambient_colour +
             u_light_colour * Direct(u_light_in_cam, n, to_camera, spec_colour);
    for (int i = 0; i < u_num_extra; ++i)
      colour += u_extra_colour[i] * Direct(u_extra_position[i], n, to_camera, spec_colour);
  } else {  // the paper's one white light, kept as it was computed (same bytes)
    vec3 to_light = normalize(u_light_in_cam - v_point_in_cam);
    float n_dot_l = dot(n, to_light);
    float spec = n_dot_l > 0.0 ? pow(max(0.0, dot(reflect(-to_light, n), to_camera)), u_shininess) : 0.0;
    vec3 spec_colour = mix(v_albedo, vec3(1.0), u_phong_weights.w);
    colour = v_albedo * (u_phong_weights.x + u_phong_weights.y * max(0.0, n_dot_l)) +
             u_phong_weights.z * spec * spec_colour;
  }
  out_rgb = vec4(clamp(colour, 0.0, 1.0), 1.0);
  out_z_mm = v_point_in_cam.z;
  out_instance = u_instance;
}
)";

}  // namespace ppc::shaders
