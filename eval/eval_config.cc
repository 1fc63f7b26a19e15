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

void ViewCheckOptions::Check() const { PPC_CHECK_MSG(tolerance_px >= 0, "view_check.tolerance_px: >= 0"); }

std::vector<std::string> EnsembleOptions::List() const {
  std::vector<std::string> list;
  if (critics.empty()) return list;
  size_t begin = 0;
  while (true) {
    const size_t comma = critics.find(',', begin);
    std::string entry = critics.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    const size_t first = entry.find_first_not_of(" \t");
    const size_t last = entry.find_last_not_of(" \t");
    list.push_back(first == std::string::npos ? "" : entry.substr(first, last - first + 1));
    if (comma == std::string::npos) return list;
    begin = comma + 1;
  }
}

void EnsembleOptions::Check() const {
  for (const std::string& c : List()) {
    PPC_CHECK_MSG(!c.empty(), "ensemble.critics '" + critics + "': an empty entry; separate critics by single commas");
    PPC_CHECK_MSG(c != "oracle", "ensemble.critics: the oracle is exact, not a critic to average with; name a critic");
  }
  PPC_CHECK_MSG(test_views == 0 || IsTestViewCount(test_views),
                "ensemble.test_views: 0 (critic.test_views), 1, 2, 4 or 8");
}

int EvalConfig::RefiningTestViews() const {
  return !ensemble.List().empty() && ensemble.test_views > 0 ? ensemble.test_views : critic.test_views;
}

void EvalConfig::Check() const {
  refine.Check();
  critic.Check();
  renderer.Check();
  oracle.Check();
  edge_check.Check();
  second_opinion.Check();
  ensemble.Check();
  view_check.Check();
  PPC_CHECK_MSG(!view_check.enabled || !HeldOutViews(RefiningTestViews()).empty(),
                "view_check.enabled: the refining critics average all 8 views (critic.test_views or "
                "ensemble.test_views 8), none is left to check on; use 1, 2 or 4");
  PPC_CHECK_GT(montage_patch_size, 0);
  PPC_CHECK_LE(montage_patch_size, 4096);
}

void WriteResolvedConfig(const EvalConfig& config, const std::string& path) {
  WriteYamlFile(OptionsToYaml(config), path);
}

}  // namespace ppc
