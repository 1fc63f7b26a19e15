#include "core/refine/error_function.h"

#include <map>

#include "core/util/check.h"

namespace ppc {

std::vector<std::vector<double>> EvaluateJointly(const std::vector<ErrorFunction*>& functions,
                                                 const std::vector<std::vector<Rigid3d>>& poses) {
  PPC_CHECK_EQ(functions.size(), poses.size());
  std::vector<std::vector<double>> result(functions.size());
  std::map<ErrorBackend*, std::vector<size_t>> groups;
  for (size_t i = 0; i < functions.size(); ++i) {
    ErrorBackend* backend = functions[i]->backend();
    if (backend == nullptr) {
      result[i] = functions[i]->Evaluate(poses[i]);
    } else {
      groups[backend].push_back(i);
    }
  }
  for (const auto& [backend, indices] : groups) {
    std::vector<ErrorFunction*> fs;
    std::vector<std::vector<Rigid3d>> ps;
    for (const size_t i : indices) {
      fs.push_back(functions[i]);
      ps.push_back(poses[i]);
    }
    std::vector<std::vector<double>> values = backend->EvaluateMany(fs, ps);
    PPC_CHECK_EQ(values.size(), indices.size());
    for (size_t j = 0; j < indices.size(); ++j) result[indices[j]] = std::move(values[j]);
  }
  for (size_t i = 0; i < functions.size(); ++i) PPC_CHECK_EQ(result[i].size(), poses[i].size());
  return result;
}

namespace {

// Member m of every ensemble of a call, jointly; the mean over the members.
class EnsembleBackend : public ErrorBackend {
 public:
  std::vector<std::vector<double>> EvaluateMany(const std::vector<ErrorFunction*>& functions,
                                                const std::vector<std::vector<Rigid3d>>& poses) override {
    PPC_CHECK_EQ(functions.size(), poses.size());
    std::vector<const EnsembleErrorFunction*> ensembles;
    for (ErrorFunction* f : functions) {
      const auto* e = dynamic_cast<const EnsembleErrorFunction*>(f);
      PPC_CHECK_MSG(e != nullptr, "the ensemble backend evaluates EnsembleErrorFunctions only");
      ensembles.push_back(e);
    }
    std::vector<std::vector<double>> sum(functions.size());
    for (size_t i = 0; i < functions.size(); ++i) sum[i].assign(poses[i].size(), 0.0);
    if (ensembles.empty()) return sum;
    const size_t members = ensembles.front()->members().size();
    for (size_t m = 0; m < members; ++m) {
      std::vector<ErrorFunction*> fm;
      for (const EnsembleErrorFunction* e : ensembles) {
        PPC_CHECK_MSG(e->members().size() == members, "ensembles of one call differ in their number of members");
        fm.push_back(e->members()[m].get());
      }
      const std::vector<std::vector<double>> values = EvaluateJointly(fm, poses);
      for (size_t i = 0; i < functions.size(); ++i)
        for (size_t j = 0; j < values[i].size(); ++j) sum[i][j] += values[i][j];
    }
    for (std::vector<double>& s : sum)
      for (double& v : s) v /= static_cast<double>(members);
    return sum;
  }
};

EnsembleBackend& SharedEnsembleBackend() {
  static EnsembleBackend backend;  // stateless: one for every ensemble
  return backend;
}

}  // namespace

EnsembleErrorFunction::EnsembleErrorFunction(std::vector<std::unique_ptr<ErrorFunction>> members)
    : members_(std::move(members)) {
  PPC_CHECK_MSG(!members_.empty(), "an ensemble needs at least one error function");
  for (const auto& m : members_) PPC_CHECK_MSG(m != nullptr, "an ensemble member is null");
}

std::vector<double> EnsembleErrorFunction::Evaluate(const std::vector<Rigid3d>& cam_from_model) {
  return SharedEnsembleBackend().EvaluateMany({this}, {cam_from_model}).front();
}

ErrorBackend* EnsembleErrorFunction::backend() { return &SharedEnsembleBackend(); }

}  // namespace ppc
