// One object as everything downstream uses it (a training sample, the online frames, a critic's
// refinement): its id, mesh, diameter and symmetries, loaded from a BOP dataset in one place. A
// sample is built from one bundle, so a pool of objects is a vector of bundles.
#pragma once

#include <vector>

#include "core/geometry/rigid3.h"
#include "core/io/bop/dataset.h"
#include "core/io/mesh.h"

namespace ppc {

struct ObjectBundle {
  int obj_id = 0;
  Mesh mesh;               // mm, colours = albedo
  double diameter_mm = 0;  // models_info.json diameter
  ObjectInfo info;         // its models_info.json record (symmetries as listed there)
  // model_from_model symmetry transforms, identity first, continuous symmetries sampled every
  // symmetry_step_deg (ObjectInfo::SymmetryTransforms); just the identity for an asymmetric object.
  std::vector<Rigid3d> symmetries{Rigid3d()};
  bool symmetric() const { return info.IsSymmetric(); }
};

// The bundle of object `obj_id` of `dataset` (IoError naming the file if its mesh or record is
// missing or bad).
ObjectBundle LoadObjectBundle(const BopDataset& dataset, int obj_id, double symmetry_step_deg = 5.0);

}  // namespace ppc
