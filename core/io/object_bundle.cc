#include "core/io/object_bundle.h"

namespace ppc {

ObjectBundle LoadObjectBundle(const BopDataset& dataset, int obj_id, double symmetry_step_deg) {
  ObjectBundle b;
  b.obj_id = obj_id;
  b.info = dataset.object_info(obj_id);
  b.diameter_mm = b.info.diameter_mm;
  b.mesh = LoadMesh(dataset.ModelPath(obj_id));
  b.symmetries = b.info.SymmetryTransforms(symmetry_step_deg);
  return b;
}

}  // namespace ppc
