#include "core/metrics/tables.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "core/util/check.h"
#include "core/util/errors.h"

namespace ppc {

const char* TableExtension(TableFormat format) {
  switch (format) {
    case TableFormat::kMarkdown:
      return "md";
    case TableFormat::kLatex:
      return "tex";
    case TableFormat::kCsv:
      return "csv";
  }
  return "";
}

namespace {

std::string LatexEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '_' || c == '%' || c == '&' || c == '#' || c == '$' || c == '{' || c == '}') out += '\\';
    out += c;
  }
  return out;
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Rows of one metric: labels (object ids, '*' for symmetric, then "Mean") and one value per table
// (nullopt: not available, printed "-").
struct Rows {
  std::string key, title;
  std::vector<std::string> labels;
  std::vector<std::vector<std::optional<double>>> values;
};

// `value(table, obj_id)` and `mean(table)` give the cells.
template <class V, class M>
Rows MakeRows(
    const std::vector<RecallTable>& tables, const std::string& key, const std::string& title, V value, M mean) {
  Rows rows{key, title, {}, {}};
  const std::vector<ObjectRecall>& objects = tables[0].objects;
  for (size_t i = 0; i < objects.size(); ++i) {
    rows.labels.push_back(std::to_string(objects[i].obj_id) + (objects[i].symmetric ? "*" : ""));
    rows.values.emplace_back();
    for (const RecallTable& t : tables) {
      PPC_CHECK_EQ(t.objects.size(), objects.size());
      PPC_CHECK_EQ(t.objects[i].obj_id, objects[i].obj_id);
      rows.values.back().push_back(value(t, i));
    }
  }
  rows.labels.push_back("Mean");
  rows.values.emplace_back();
  for (const RecallTable& t : tables) rows.values.back().push_back(mean(t));
  return rows;
}

// The paper's metrics, then (when any table was scored with them) BOP's average recalls.
std::vector<Rows> AllRows(const std::vector<RecallTable>& tables) {
  std::vector<Rows> all;
  for (Metric m : kAllMetrics) {
    all.push_back(MakeRows(
        tables, MetricKey(m), MetricTitle(m),
        [m](const RecallTable& t, size_t i) { return std::optional<double>(t.objects[i].Recall(m)); },
        [m](const RecallTable& t) { return std::optional<double>(t.MeanRecall(m)); }));
  }
  const bool bop = std::any_of(tables.begin(), tables.end(), [](const RecallTable& t) { return t.bop_scored; });
  for (BopMetric m : kAllBopMetrics) {
    if (!bop) break;
    all.push_back(MakeRows(
        tables, BopMetricKey(m), BopMetricTitle(m),
        [m](const RecallTable& t, size_t i) { return t.BopRecall(t.objects[i].obj_id, m); },
        [m](const RecallTable& t) { return t.MeanBopRecall(m); }));
  }
  return all;
}

std::string Cell(const std::optional<double>& v, const char* format) {
  return v ? fmt::format(format, *v) : std::string("-");
}

std::string Markdown(const Rows& rows, const std::vector<std::string>& names) {
  std::string out = fmt::format("### {} (recall %, * = symmetric)\n\n| Object |", rows.title);
  for (const std::string& n : names) out += " " + n + " |";
  out += "\n|---|";
  for (size_t i = 0; i < names.size(); ++i) out += "---:|";
  out += "\n";
  for (size_t r = 0; r < rows.labels.size(); ++r) {
    const bool mean = r + 1 == rows.labels.size();
    out += mean ? "| **Mean** |" : "| " + rows.labels[r] + " |";
    for (const auto& v : rows.values[r])
      out += mean ? " **" + Cell(v, "{:.1f}") + "** |" : " " + Cell(v, "{:.1f}") + " |";
    out += "\n";
  }
  return out + "\n";
}

std::string Latex(const Rows& rows, const std::vector<std::string>& names) {
  std::string out = fmt::format("% {} (recall %, $^*$ = symmetric)\n\\begin{{tabular}}{{l{}}}\n\\hline\nObject",
                                rows.title, std::string(names.size(), 'r'));
  for (const std::string& n : names) out += " & " + LatexEscape(n);
  out += " \\\\\n\\hline\n";
  for (size_t r = 0; r < rows.labels.size(); ++r) {
    std::string label = rows.labels[r];
    if (!label.empty() && label.back() == '*') label = label.substr(0, label.size() - 1) + "$^*$";
    if (r + 1 == rows.labels.size()) out += "\\hline\n";
    out += label;
    for (const auto& v : rows.values[r]) out += " & " + Cell(v, "{:.1f}");
    out += " \\\\\n";
  }
  return out + "\\hline\n\\end{tabular}\n\n";
}

std::string Csv(const Rows& rows) {
  std::string out;
  for (size_t r = 0; r < rows.labels.size(); ++r) {
    out += rows.key + "," + rows.labels[r];
    for (const auto& v : rows.values[r]) out += "," + Cell(v, "{:.1f}");
    out += "\n";
  }
  return out;
}

}  // namespace

std::string FormatTables(const std::vector<RecallTable>& tables,
                         const std::vector<std::string>& names,
                         TableFormat format) {
  PPC_CHECK(!tables.empty());
  PPC_CHECK_EQ(tables.size(), names.size());
  std::string out;
  if (format == TableFormat::kCsv) {
    out = "metric,object";
    for (const std::string& n : names) out += "," + CsvField(n);
    out += "\n";
  }
  for (const Rows& rows : AllRows(tables)) {
    if (format == TableFormat::kMarkdown) out += Markdown(rows, names);
    if (format == TableFormat::kLatex) out += Latex(rows, names);
    if (format == TableFormat::kCsv) out += Csv(rows);
  }
  return out;
}

namespace {

nlohmann::json OrNull(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json RecallJson(const RecallTable& table) {
  nlohmann::json j = nlohmann::json::object();
  for (const ObjectRecall& o : table.objects) {
    nlohmann::json e = {{"instances", o.instances}, {"symmetric", o.symmetric}};
    for (Metric m : kAllMetrics) e[MetricKey(m)] = o.Recall(m);
    for (BopMetric m : kAllBopMetrics) e[BopMetricKey(m)] = OrNull(table.BopRecall(o.obj_id, m));
    if (table.bop_scored) e["bop_instances"] = table.bop.at(o.obj_id).targets;
    j[std::to_string(o.obj_id)] = e;
  }
  nlohmann::json mean = {{"instances", table.TotalInstances()}};
  for (Metric m : kAllMetrics) mean[MetricKey(m)] = table.MeanRecall(m);
  for (BopMetric m : kAllBopMetrics) {
    mean[BopMetricKey(m)] = OrNull(table.MeanBopRecall(m));
    mean[std::string("bop19_") + BopMetricKey(m)] = OrNull(table.PooledBopRecall(m));  // BOP's pooled figure
  }
  if (table.bop_scored) {
    int n = 0;
    for (const auto& [obj_id, c] : table.bop) n += c.targets;
    mean["bop_instances"] = n;
  }
  j["mean"] = mean;
  return j;
}

nlohmann::json ScoresJson(const std::vector<RecallTable>& tables, const std::vector<std::string>& names) {
  PPC_CHECK(!tables.empty());
  PPC_CHECK_EQ(tables.size(), names.size());
  if (tables.size() == 1) return RecallJson(tables[0]);
  nlohmann::json j = nlohmann::json::object();
  for (size_t i = 0; i < tables.size(); ++i) j[names[i]] = RecallJson(tables[i]);
  return j;
}

}  // namespace ppc
