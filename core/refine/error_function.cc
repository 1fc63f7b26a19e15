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

}  // namespace ppc
