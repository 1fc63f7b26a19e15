#include "eval/eval_objects.h"

#include <fmt/format.h>

#include <filesystem>

#include "core/model/critic_files.h"
#include "core/util/check.h"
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
  const std::vector<std::string> ensemble = config.ensemble.List();
  PPC_CHECK_MSG(
      ensemble.empty() || critics != "oracle",
      "ensemble.critics " + config.ensemble.critics + " with --critics oracle: the oracle is exact, not averaged");
  // An ensemble's critics run on ensemble.test_views views each (0: critic.test_views).
  CriticErrorOptions critic_options = config.critic;
  critic_options.test_views = config.RefiningTestViews();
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
                                                 o.model.diameter_mm, critic_options);
    }
    for (const std::string& member : ensemble) {
      const std::string path = CriticCheckpointFor(member, fallback, id);
      // Same patches: one backend averages the critics (the patches made once); else one backend each.
      if (!o.critic->AddEnsembleMember(path)) {
        PPC_LOG_INFO("object {}: ensemble with {} (another patch geometry: its own patches)", id, path);
        o.ensemble.push_back(
            std::make_unique<CriticBackend>(path, renderer, o.mesh, o.model.diameter_mm, critic_options));
      }
    }
    // The shared backend's estimate already is a mean: averaged again with other backends its
    // critics would weigh less than theirs, so a list mixes no patch geometries.
    PPC_CHECK_MSG(o.ensemble.empty() || o.critic->ensemble_size() == 1,
                  fmt::format("ensemble.critics {} for object {}: critics of the first critic's patch geometry and of "
                              "another one; their mean would weigh them unequally: list critics of one patch geometry",
                              config.ensemble.critics, id));
    PPC_LOG_INFO("object {}: {} vertices, diameter {:.1f} mm{}", id, o.mesh.NumVertices(), o.model.diameter_mm,
                 o.model.symmetric_twin ? ", symmetric (twin refined too)" : "");
  }
  return objects;
}

std::unique_ptr<ErrorFunction> MakeCriticError(const EvalObject& object,
                                               const cv::Mat& frame,
                                               const Intrinsics& k,
                                               const Rigid3d* reference) {
  PPC_CHECK_MSG(object.critic != nullptr, fmt::format("object {} has no critic", object.obj_id));
  // A mapped frame is a new image that the functions' cv::Mat headers keep alive.
  const cv::Mat rgb = reference != nullptr ? object.critic->MatchColours(frame, k, *reference) : frame;
  auto single = std::make_unique<CriticErrorFunction>(object.critic.get(), rgb, k);
  if (object.ensemble.empty()) return single;
  std::vector<std::unique_ptr<ErrorFunction>> members;
  members.push_back(std::move(single));
  for (const auto& e : object.ensemble) members.push_back(std::make_unique<CriticErrorFunction>(e.get(), rgb, k));
  return std::make_unique<EnsembleErrorFunction>(std::move(members));
}

}  // namespace ppc
