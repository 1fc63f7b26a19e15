#include "eval/eval_objects.h"

#include "core/util/logging.h"

namespace ppc {

ObjectModel MakeObjectModel(const ObjectInfo& info) {
  ObjectModel m;
  m.diameter_mm = info.diameter_mm;
  std::vector<Eigen::Vector3d> axes, offsets;
  for (const ContinuousSymmetry& c : info.symmetries_continuous) {
    axes.push_back(c.axis);
    offsets.push_back(c.offset_mm);
  }
  m.symmetric_twin = SymmetricTwin(info.symmetries_discrete, axes, offsets);
  return m;
}

std::map<int, EvalObject> LoadEvalObjects(const BopDataset& dataset,
                                          const std::vector<int>& obj_ids,
                                          const std::string& critics_dir,
                                          const EvalConfig& config,
                                          Renderer* renderer) {
  std::map<int, EvalObject> objects;
  for (const int id : obj_ids) {
    EvalObject& o = objects[id];
    ObjectBundle bundle = LoadObjectBundle(dataset, id);
    o.obj_id = id;
    o.model = MakeObjectModel(bundle.info);
    o.mesh = std::move(bundle.mesh);
    o.points = o.mesh.vertices.cast<double>();
    if (critics_dir != "oracle") {
      const std::string dir = critics_dir + "/obj_" + SixDigits(id);
      o.critic = std::make_unique<CriticBackend>(FindCriticCheckpoint(dir), renderer, o.mesh,
                                                 o.model.diameter_mm, config.critic);
    }
    PPC_LOG_INFO("object {}: {} vertices, diameter {:.1f} mm{}", id, o.mesh.NumVertices(), o.model.diameter_mm,
                 o.model.symmetric_twin ? ", symmetric (twin refined too)" : "");
  }
  return objects;
}

}  // namespace ppc
