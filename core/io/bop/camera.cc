#include "core/io/bop/camera.h"

#include <cmath>

#include "core/io/bop/bop_json.h"
#include "core/util/errors.h"

namespace ppc {

DatasetCamera ReadDatasetCamera(const std::string& path) {
  const nlohmann::json j = bop_internal::ReadJsonFile(path, "is it the camera.json of a BOP dataset root?");
  if (!j.is_object()) throw IoError(path + ": expected a JSON object {cx, cy, depth_scale, fx, fy, height, width}");
  DatasetCamera c;
  c.k.fx = bop_internal::GetNumber(j, "fx", path, "");
  c.k.fy = bop_internal::GetNumber(j, "fy", path, "");
  c.k.cx = bop_internal::GetNumber(j, "cx", path, "");
  c.k.cy = bop_internal::GetNumber(j, "cy", path, "");
  c.width = bop_internal::GetInt(j, "width", path, "");
  c.height = bop_internal::GetInt(j, "height", path, "");
  if (j.contains("depth_scale")) c.depth_scale = bop_internal::GetNumber(j, "depth_scale", path, "");
  if (c.k.fx <= 0) bop_internal::ThrowFieldError(path, "", "fx", "must be positive");
  if (c.k.fy <= 0) bop_internal::ThrowFieldError(path, "", "fy", "must be positive");
  if (c.width <= 0) bop_internal::ThrowFieldError(path, "", "width", "must be positive");
  if (c.height <= 0) bop_internal::ThrowFieldError(path, "", "height", "must be positive");
  if (c.depth_scale <= 0) bop_internal::ThrowFieldError(path, "", "depth_scale", "must be positive");
  return c;
}

void WriteDatasetCamera(const DatasetCamera& c, const std::string& path) {
  const nlohmann::json j = {{"cx", c.k.cx},    {"cy", c.k.cy}, {"depth_scale", c.depth_scale},
                            {"fx", c.k.fx},    {"fy", c.k.fy}, {"height", c.height},
                            {"width", c.width}};
  bop_internal::WriteJsonAtomic(j, path);
}

bool SameIntrinsics(const DatasetCamera& a, const DatasetCamera& b) {
  const auto near = [](double x, double y) { return std::abs(x - y) <= 1e-9; };
  return near(a.k.fx, b.k.fx) && near(a.k.fy, b.k.fy) && near(a.k.cx, b.k.cx) && near(a.k.cy, b.k.cy) &&
         a.width == b.width && a.height == b.height;
}

}  // namespace ppc
