// BOP models/models_info.json: per object its diameter, bounding box and symmetries.
// Format (BOP toolkit): {"1": {"diameter": d, "min_x": .., "min_y": .., "min_z": .., "size_x": ..,
// "size_y": .., "size_z": .., "symmetries_discrete": [[16 numbers, row-major 4x4, t in mm], ...],
// "symmetries_continuous": [{"axis": [x, y, z], "offset": [x, y, z] (mm)}, ...]}, ...}.
// Symmetry transforms are model_from_model: a symmetric twin of cam_from_model is
// cam_from_model * S (the paper's -s metrics, section 4.2).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "core/geometry/rigid3.h"

namespace ppc {

// Rotation by any angle about `axis` (unit) through the point `offset_mm` (model frame).
struct ContinuousSymmetry {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d offset_mm = Eigen::Vector3d::Zero();
};

struct ObjectInfo {
  int obj_id = 0;
  double diameter_mm = 0.0;
  Eigen::Vector3d min_mm = Eigen::Vector3d::Zero();   // bounding box corner (min_x, min_y, min_z)
  Eigen::Vector3d size_mm = Eigen::Vector3d::Zero();  // bounding box extents (size_x, ...)
  std::vector<Rigid3d> symmetries_discrete;           // model_from_model, identity NOT included
  std::vector<ContinuousSymmetry> symmetries_continuous;

  // True if models_info declares any discrete or continuous symmetry.
  bool IsSymmetric() const { return !symmetries_discrete.empty() || !symmetries_continuous.empty(); }

  // The object's symmetry set as model_from_model transforms, identity first: the discrete set
  // {I} U symmetries_discrete, composed with each continuous symmetry sampled at angles
  // k * step for k = 0 .. ceil(360 / step) - 1 (step = 360 / count, <= continuous_step_deg).
  // Element order: for each continuous symmetry in turn, S' = {C(k) * S : k, S}, k outermost.
  // Precondition: continuous_step_deg in (0, 360].
  std::vector<Rigid3d> SymmetryTransforms(double continuous_step_deg = 1.0) const;
};

using ModelsInfo = std::map<int, ObjectInfo>;  // keyed by obj_id

// The rotation about a continuous symmetry's axis by `angle_deg`, as model_from_model:
// R = AngleAxis(angle, axis), t = offset - R offset.
Rigid3d ContinuousSymmetryTransform(const ContinuousSymmetry& symmetry, double angle_deg);

// Reads models_info.json. IoError naming the file, the object and the field for a missing
// diameter, a symmetry with other than 16 numbers or a non-rigid 4x4, a zero axis, bad JSON.
// The bounding box fields are optional (zero when absent).
ModelsInfo ReadModelsInfo(const std::string& path);

// Writes models_info.json in the BOP layout (atomic).
void WriteModelsInfo(const ModelsInfo& info, const std::string& path);

}  // namespace ppc
