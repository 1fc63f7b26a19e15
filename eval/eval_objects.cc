#include "eval/eval_objects.h"

#include <fmt/format.h>

#include <filesystem>

#include "core/model/critic_files.h"
#include "core/util/errors.h"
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

std::string CriticCheckpointFor(const std::string& critics, const std::string& fallback, int obj_id) {
  namespace fs = std::filesystem;
  if (critics == kGenericCritic || fs::is_regular_file(critics)) return ResolveCriticCheckpoint(critics);
  if (!fs::is_directory(critics)) {
    throw IoError("--critics " + critics + ": neither 'oracle', '" + kGenericCritic +
                  "', a checkpoint file nor a folder of obj_XXXXXX/ critics");
  }
  const std::string dir = critics + "/obj_" + SixDigits(obj_id);
  if (fs::is_directory(dir)) return FindCriticCheckpoint(dir);
  if (fallback.empty()) {
    throw IoError(
        fmt::format("no critic for object {} in {} (no obj_{}/): train one (ppc_train --obj {} ...), or "
                    "pass --fallback generic to refine it with the shipped generic critic",
                    obj_id, critics, SixDigits(obj_id), obj_id));
  }
  const std::string path = ResolveCriticCheckpoint(fallback);
  PPC_LOG_INFO("object {}: no critic in {}; --fallback {} ({})", obj_id, critics, fallback, path);
  return path;
}

std::map<int, EvalObject> LoadEvalObjects(const BopDataset& dataset,
                                          const std::vector<int>& obj_ids,
                                          const std::string& critics,
                                          const EvalConfig& config,
                                          Renderer* renderer,
                                          const std::string& fallback) {
  std::map<int, EvalObject> objects;
  for (const int id : obj_ids) {
    EvalObject& o = objects[id];
    ObjectBundle bundle = LoadObjectBundle(dataset, id);
    o.obj_id = id;
    o.model = MakeObjectModel(bundle.info);
    o.mesh = std::move(bundle.mesh);
    o.points = o.mesh.vertices.cast<double>();
    if (critics != "oracle") {
      o.critic = std::make_unique<CriticBackend>(CriticCheckpointFor(critics, fallback, id), renderer, o.mesh,
                                                 o.model.diameter_mm, config.critic);
    }
    PPC_LOG_INFO("object {}: {} vertices, diameter {:.1f} mm{}", id, o.mesh.NumVertices(), o.model.diameter_mm,
                 o.model.symmetric_twin ? ", symmetric (twin refined too)" : "");
  }
  return objects;
}

}  // namespace ppc
