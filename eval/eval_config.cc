#include "eval/eval_config.h"

#include "core/util/check.h"
#include "core/util/config.h"

namespace ppc {

void OracleConfig::Check() const {
  PPC_CHECK_GT(max_points, 0);
  PPC_CHECK_LE(max_points, 10000000);
}

void SecondOpinionOptions::Check() const {
  PPC_CHECK_MSG(critics != "oracle", "second_opinion.critics: the oracle knows the answer; name a critic");
  PPC_CHECK_MSG(tolerance_px >= 0, "second_opinion.tolerance_px: >= 0");
}

void EnsembleOptions::Check() const {
  PPC_CHECK_MSG(critics != "oracle",
                "ensemble.critics: the oracle is exact, not a critic to average with; name a critic");
}

void EvalConfig::Check() const {
  refine.Check();
  critic.Check();
  renderer.Check();
  oracle.Check();
  edge_check.Check();
  second_opinion.Check();
  PPC_CHECK_GT(montage_patch_size, 0);
  PPC_CHECK_LE(montage_patch_size, 4096);
}

void WriteResolvedConfig(const EvalConfig& config, const std::string& path) {
  WriteYamlFile(OptionsToYaml(config), path);
}

}  // namespace ppc
