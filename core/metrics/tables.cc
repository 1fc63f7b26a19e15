#include "core/metrics/tables.h"

#include <fmt/format.h>

#include "core/util/check.h"
#include "core/util/errors.h"

namespace ppc {

TableFormat ParseTableFormat(const std::string& name) {
  if (name == "md") return TableFormat::kMarkdown;
  if (name == "latex") return TableFormat::kLatex;
  if (name == "csv") return TableFormat::kCsv;
  throw ConfigError("unknown table format '" + name + "'; expected md, latex or csv");
}

const char* TableExtension(TableFormat format) {
  switch (format) {
    case TableFormat::kMarkdown: return "md";
    case TableFormat::kLatex: return "tex";
    case TableFormat::kCsv: return "csv";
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

// Rows of one metric: labels (object ids, '*' for symmetric, then "Mean") and one value per table.
struct Rows {
  std::vector<std::string> labels;
  std::vector<std::vector<double>> values;
};

Rows MetricRows(const std::vector<RecallTable>& tables, Metric metric) {
  Rows rows;
  const std::vector<ObjectRecall>& objects = tables[0].objects;
  for (size_t i = 0; i < objects.size(); ++i) {
    rows.labels.push_back(std::to_string(objects[i].obj_id) + (objects[i].symmetric ? "*" : ""));
    rows.values.emplace_back();
    for (const RecallTable& t : tables) {
      PPC_CHECK_EQ(t.objects.size(), objects.size());
      PPC_CHECK_EQ(t.objects[i].obj_id, objects[i].obj_id);
      rows.values.back().push_back(t.objects[i].Recall(metric));
    }
  }
  rows.labels.push_back("Mean");
  rows.values.emplace_back();
  for (const RecallTable& t : tables) rows.values.back().push_back(t.MeanRecall(metric));
  return rows;
}

std::string Markdown(const Rows& rows, const std::vector<std::string>& names, Metric metric) {
  std::string out = fmt::format("### {} (recall %, * = symmetric)\n\n| Object |", MetricTitle(metric));
  for (const std::string& n : names) out += " " + n + " |";
  out += "\n|---|";
  for (size_t i = 0; i < names.size(); ++i) out += "---:|";
  out += "\n";
  for (size_t r = 0; r < rows.labels.size(); ++r) {
    const bool mean = r + 1 == rows.labels.size();
    out += mean ? "| **Mean** |" : "| " + rows.labels[r] + " |";
    for (double v : rows.values[r]) out += fmt::format(mean ? " **{:.1f}** |" : " {:.1f} |", v);
    out += "\n";
  }
  return out + "\n";
}

std::string Latex(const Rows& rows, const std::vector<std::string>& names, Metric metric) {
  std::string out = fmt::format("% {} (recall %, $^*$ = symmetric)\n\\begin{{tabular}}{{l{}}}\n\\hline\nObject",
                                MetricTitle(metric), std::string(names.size(), 'r'));
  for (const std::string& n : names) out += " & " + LatexEscape(n);
  out += " \\\\\n\\hline\n";
  for (size_t r = 0; r < rows.labels.size(); ++r) {
    std::string label = rows.labels[r];
    if (!label.empty() && label.back() == '*') label = label.substr(0, label.size() - 1) + "$^*$";
    if (r + 1 == rows.labels.size()) out += "\\hline\n";
    out += label;
    for (double v : rows.values[r]) out += fmt::format(" & {:.1f}", v);
    out += " \\\\\n";
  }
  return out + "\\hline\n\\end{tabular}\n\n";
}

std::string Csv(const Rows& rows, Metric metric) {
  std::string out;
  for (size_t r = 0; r < rows.labels.size(); ++r) {
    out += std::string(MetricKey(metric)) + "," + rows.labels[r];
    for (double v : rows.values[r]) out += fmt::format(",{:.1f}", v);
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
  for (Metric metric : kAllMetrics) {
    const Rows rows = MetricRows(tables, metric);
    if (format == TableFormat::kMarkdown) out += Markdown(rows, names, metric);
    if (format == TableFormat::kLatex) out += Latex(rows, names, metric);
    if (format == TableFormat::kCsv) out += Csv(rows, metric);
  }
  return out;
}

nlohmann::json RecallJson(const RecallTable& table) {
  nlohmann::json j = nlohmann::json::object();
  for (const ObjectRecall& o : table.objects) {
    nlohmann::json e = {{"instances", o.instances}, {"symmetric", o.symmetric}};
    for (Metric m : kAllMetrics) e[MetricKey(m)] = o.Recall(m);
    j[std::to_string(o.obj_id)] = e;
  }
  nlohmann::json mean = {{"instances", table.TotalInstances()}};
  for (Metric m : kAllMetrics) mean[MetricKey(m)] = table.MeanRecall(m);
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
