// Per-object resources of ppc_eval: the mesh, the refiner's ObjectModel (diameter, symmetric twin
// from models_info.json), the oracle's model points, and the critic backend when one is loaded.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "core/io/bop/dataset.h"
#include "core/io/mesh.h"
#include "core/io/object_bundle.h"
#include "core/refine/critic_error.h"
#include "core/refine/refiner.h"
#include "eval/eval_config.h"

namespace ppc {

struct EvalObject {
  int obj_id = 0;
  Mesh mesh;                              // the bundle's (core/io/object_bundle.h)
  Eigen::Matrix3Xd points;                // mesh vertices, mm (oracle)
  ObjectModel model;                      // diameter + symmetric twin
  std::unique_ptr<CriticBackend> critic;  // null in oracle mode
  // More critics of the object (config ensemble.critics) of another patch geometry than `critic`:
  // refinement minimises the mean of their estimates and `critic`'s. One of the same geometry is
  // averaged inside `critic` instead (CriticBackend::AddEnsembleMember: its patches made once).
  std::vector<std::unique_ptr<CriticBackend>> ensemble;
};

// The symmetric twin of an object for the refiner (SymmetricTwin of its models_info symmetries).
ObjectModel MakeObjectModel(const ObjectInfo& info);

// The checkpoint of object `obj_id`'s critic for ppc_eval's --critics CRITICS [--fallback FALLBACK]:
//   - CRITICS "generic" (the shipped object-agnostic critic) or a checkpoint file: that one critic
//     for every object;
//   - else a folder of obj_XXXXXX/ ppc_train outputs: the object's (FindCriticCheckpoint); where it
//     has none, FALLBACK ("generic", a checkpoint or a run folder) with an info line naming the
//     object, or without FALLBACK an IoError naming the object and the folder.
std::string CriticCheckpointFor(const std::string& critics, const std::string& fallback, int obj_id);

// Loads the objects `obj_ids` of `dataset`; with `critics` != "oracle" also their critics
// (CriticCheckpointFor; with config.ensemble.critics the ensemble's too, `fallback` applying to it
// as well), meshes uploaded to `renderer`.
std::map<int, EvalObject> LoadEvalObjects(const BopDataset& dataset,
                                          const std::vector<int>& obj_ids,
                                          const std::string& critics,
                                          const EvalConfig& config,
                                          Renderer* renderer,
                                          const std::string& fallback = "");

// The critic objective of `object` in one observation (rgb referenced, must outlive it): its
// CriticErrorFunction, or with an ensemble the EnsembleErrorFunction of it and the ensemble's.
// With `reference` (the proposal) and critic.colour_match on, every critic of the objective sees
// the frame as CriticBackend::MatchColours maps it at `reference` (the first critic's mapping).
// Precondition: object.critic.
std::unique_ptr<ErrorFunction> MakeCriticError(const EvalObject& object,
                                               const cv::Mat& rgb,
                                               const Intrinsics& k,
                                               const Rigid3d* reference = nullptr);

}  // namespace ppc
