// Recall tables laid out like the paper's (Tables 1-3): objects as rows (symmetric objects marked
// with a star), one column per results file, the mean over objects last; one table per metric,
// then, when scored, one per BOP 19 average recall (AR_VSD, AR_MSSD, AR_MSPD, AR; "-" = unavailable).
// Recalls in percent with one decimal. And the JSON of ARCHITECTURE.md.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/metrics/recall.h"
#include "core/util/enum_names.h"

namespace ppc {

enum class TableFormat { kMarkdown, kLatex, kCsv };

inline const EnumNameTable<TableFormat>& EnumNames(TableFormat) {
  static const EnumNameTable<TableFormat> names = {
      {TableFormat::kMarkdown, "md"}, {TableFormat::kLatex, "latex"}, {TableFormat::kCsv, "csv"}};
  return names;
}

// File extension without the dot: md, tex, csv.
const char* TableExtension(TableFormat format);

// The tables of every metric. `tables[i]` is the result of the results file named `names[i]`.
// Precondition: tables non-empty, names.size() == tables.size(), all tables list the same objects.
std::string FormatTables(const std::vector<RecallTable>& tables,
                         const std::vector<std::string>& names,
                         TableFormat format);

// {"<obj_id>": {"add_s_0.1d": .., "add_0.1d": .., "reproj_5px": .., "reproj_s_5px": ..,
//  "cm5_deg5": .., "cm5_deg5_s": .., "ar_vsd": .., "ar_mssd": .., "ar_mspd": .., "ar": ..,
//  "instances": n, "bop_instances": n_valid, "symmetric": bool}, ..., "mean": {...}}
// (recall and AR in percent; AR null when not available (BOP metrics off, no depth for VSD, no
// valid instance); bop_instances only when the BOP metrics were scored; the mean's counts are
// totals, its AR the mean over the objects that have one; the mean also holds bop19_ar_vsd,
// bop19_ar_mssd, bop19_ar_mspd, bop19_ar: BOP's pooled figures, PooledBopRecall).
nlohmann::json RecallJson(const RecallTable& table);

// RecallJson of the single table, or for several {"<name>": RecallJson, ...}.
nlohmann::json ScoresJson(const std::vector<RecallTable>& tables, const std::vector<std::string>& names);

}  // namespace ppc
