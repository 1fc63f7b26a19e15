#include "core/io/bop/models_info.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/geometry/symmetry.h"
#include "core/io/bop/bop_json.h"
#include "core/util/check.h"
#include "core/util/errors.h"

namespace ppc {

using bop_internal::GetNumber;
using bop_internal::GetNumbers;
using bop_internal::ThrowFieldError;

Rigid3d ContinuousSymmetryTransform(const ContinuousSymmetry& symmetry, double angle_deg) {
  return RotationAboutAxis(symmetry.axis, symmetry.offset_mm, angle_deg);
}

std::vector<Rigid3d> ObjectInfo::SymmetryTransforms(double continuous_step_deg) const {
  PPC_CHECK_GT(continuous_step_deg, 0.0);
  PPC_CHECK_LE(continuous_step_deg, 360.0);
  std::vector<Rigid3d> set{Rigid3d()};
  set.insert(set.end(), symmetries_discrete.begin(), symmetries_discrete.end());
  const int count = static_cast<int>(std::ceil(360.0 / continuous_step_deg - 1e-9));
  for (const ContinuousSymmetry& c : symmetries_continuous) {
    std::vector<Rigid3d> next;
    next.reserve(set.size() * count);
    for (int k = 0; k < count; ++k) {
      const Rigid3d ck = ContinuousSymmetryTransform(c, 360.0 * k / count);
      for (const Rigid3d& s : set) next.push_back(ck * s);
    }
    set = std::move(next);
  }
  return set;
}

namespace {

Rigid3d ParseDiscrete(const nlohmann::json& sym, const std::string& file, const std::string& record) {
  const nlohmann::json holder = {{"symmetries_discrete", sym}};
  const std::vector<double> m = GetNumbers(holder, "symmetries_discrete", 16, file, record);
  Rigid3d s;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) s.rotation(r, c) = m[4 * r + c];
    s.translation(r) = m[4 * r + 3];
  }
  const bool last_row_ok = m[12] == 0 && m[13] == 0 && m[14] == 0 && std::abs(m[15] - 1) < 1e-9;
  if (!last_row_ok || !IsRotation(s.rotation)) {
    ThrowFieldError(file, record, "symmetries_discrete",
                    "not a rigid 4x4 transform (rotation part must be orthonormal with det +1, "
                    "last row 0 0 0 1)");
  }
  return s;
}

ContinuousSymmetry ParseContinuous(const nlohmann::json& sym, const std::string& file, const std::string& record) {
  const std::vector<double> a = GetNumbers(sym, "axis", 3, file, record);
  const std::vector<double> o = GetNumbers(sym, "offset", 3, file, record);
  ContinuousSymmetry c;
  c.axis = Eigen::Vector3d(a[0], a[1], a[2]);
  if (c.axis.norm() < 1e-12) ThrowFieldError(file, record, "axis", "zero-length axis");
  c.axis.normalize();
  c.offset_mm = Eigen::Vector3d(o[0], o[1], o[2]);
  return c;
}

ObjectInfo ParseObject(int obj_id, const nlohmann::json& j, const std::string& file) {
  const std::string record = "object " + std::to_string(obj_id);
  ObjectInfo info;
  info.obj_id = obj_id;
  info.diameter_mm = GetNumber(j, "diameter", file, record);
  if (info.diameter_mm <= 0) ThrowFieldError(file, record, "diameter", "must be positive");
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (j.contains(std::string("min_") + axes[i]))
      info.min_mm(i) = GetNumber(j, std::string("min_") + axes[i], file, record);
    if (j.contains(std::string("size_") + axes[i]))
      info.size_mm(i) = GetNumber(j, std::string("size_") + axes[i], file, record);
  }
  if (j.contains("symmetries_discrete")) {
    const auto& list = j["symmetries_discrete"];
    if (!list.is_array()) ThrowFieldError(file, record, "symmetries_discrete", "expected a list");
    for (size_t i = 0; i < list.size(); ++i) {
      info.symmetries_discrete.push_back(ParseDiscrete(list[i], file, record + ", symmetry " + std::to_string(i)));
    }
  }
  if (j.contains("symmetries_continuous")) {
    const auto& list = j["symmetries_continuous"];
    if (!list.is_array()) ThrowFieldError(file, record, "symmetries_continuous", "expected a list");
    for (size_t i = 0; i < list.size(); ++i) {
      info.symmetries_continuous.push_back(
          ParseContinuous(list[i], file, record + ", continuous symmetry " + std::to_string(i)));
    }
  }
  return info;
}

}  // namespace

ModelsInfo ReadModelsInfo(const std::string& path) {
  const nlohmann::json j =
      bop_internal::ReadJsonFile(path, "is --dataset a BOP dataset root with models/models_info.json?");
  if (!j.is_object()) throw IoError(path + ": expected a JSON object keyed by obj_id");
  ModelsInfo out;
  for (const auto& [key, value] : j.items()) {
    const int obj_id = bop_internal::ParseIdKey(key, path, "obj_id");
    out[obj_id] = ParseObject(obj_id, value, path);
  }
  if (out.empty()) throw IoError(path + ": no objects listed");
  return out;
}

void WriteModelsInfo(const ModelsInfo& info, const std::string& path) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [obj_id, o] : info) {
    nlohmann::json e = {{"diameter", o.diameter_mm}, {"min_x", o.min_mm.x()},   {"min_y", o.min_mm.y()},
                        {"min_z", o.min_mm.z()},     {"size_x", o.size_mm.x()}, {"size_y", o.size_mm.y()},
                        {"size_z", o.size_mm.z()}};
    if (!o.symmetries_discrete.empty()) {
      nlohmann::json list = nlohmann::json::array();
      for (const Rigid3d& s : o.symmetries_discrete) {
        std::vector<double> m(16, 0.0);
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c) m[4 * r + c] = s.rotation(r, c);
          m[4 * r + 3] = s.translation(r);
        }
        m[15] = 1.0;
        list.push_back(m);
      }
      e["symmetries_discrete"] = list;
    }
    if (!o.symmetries_continuous.empty()) {
      nlohmann::json list = nlohmann::json::array();
      for (const ContinuousSymmetry& c : o.symmetries_continuous) {
        list.push_back({{"axis", {c.axis.x(), c.axis.y(), c.axis.z()}},
                        {"offset", {c.offset_mm.x(), c.offset_mm.y(), c.offset_mm.z()}}});
      }
      e["symmetries_continuous"] = list;
    }
    j[std::to_string(obj_id)] = e;
  }
  bop_internal::WriteJsonAtomic(j, path);
}

}  // namespace ppc
