#include "eval/refine_shards.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/util/check.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/rng.h"

namespace ppc {
namespace fs = std::filesystem;
namespace {

constexpr const char* kSidecarSuffix = ".shard.json";

// j[key] as T; IoError naming the sidecar and the field if absent or of another type.
template <typename T>
T Field(const nlohmann::json& j, const char* key, const std::string& path) {
  if (!j.contains(key)) throw IoError(fmt::format("{}: field '{}' is missing", path, key));
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw IoError(fmt::format("{}: field '{}' has the wrong type ({})", path, key, j.at(key).dump()));
  }
}

// The CSV's lines (without '\n'); the first is the header.
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

// The shard CSVs named by `paths` (folders expanded to the CSVs of their sidecars, sorted).
std::vector<std::string> ExpandPaths(const std::vector<std::string>& paths) {
  std::vector<std::string> csvs;
  for (const std::string& p : paths) {
    if (!fs::is_directory(p)) {
      csvs.push_back(p);
      continue;
    }
    std::vector<std::string> in_dir;
    for (const auto& e : fs::directory_iterator(p)) {
      const std::string name = e.path().string();
      if (name.size() > 11 && name.compare(name.size() - 11, 11, kSidecarSuffix) == 0) {
        in_dir.push_back(name.substr(0, name.size() - 11));
      }
    }
    if (in_dir.empty())
      throw IoError(
          fmt::format("{} is a directory with no *{} shard sidecars; expected a results CSV, or the "
                      "refine --out folder of a sharded run",
                      p, kSidecarSuffix));
    std::sort(in_dir.begin(), in_dir.end());
    csvs.insert(csvs.end(), in_dir.begin(), in_dir.end());
  }
  return csvs;
}

// IoError unless `m` belongs to the same run as `ref` (read from `ref_csv`).
void CheckSameRun(const ShardManifest& m,
                  const std::string& csv,
                  const ShardManifest& ref,
                  const std::string& ref_csv) {
  const auto foreign = [&](const std::string& field, const std::string& got, const std::string& want) {
    throw IoError(
        fmt::format("{}: a foreign shard: field '{}' of its sidecar is {} but {} for {} (proposals {}); "
                    "shards of one refine run over one proposals file only",
                    csv, field, got, want, ref_csv, ref.proposals));
  };
  if (m.proposals_hash != ref.proposals_hash) foreign("proposals_hash", m.proposals_hash, ref.proposals_hash);
  if (m.proposals_rows != ref.proposals_rows) {
    foreign("proposals_rows", std::to_string(m.proposals_rows), std::to_string(ref.proposals_rows));
  }
  if (m.num_shards != ref.num_shards)
    foreign("num_shards", std::to_string(m.num_shards), std::to_string(ref.num_shards));
  if (m.run_hash != ref.run_hash) foreign("run_hash", m.run_hash, ref.run_hash);
}

// The data lines of a checked shard, verified against its sidecar.
std::vector<std::string> ShardDataLines(const std::string& csv, const ShardManifest& m, std::string* header) {
  std::vector<std::string> lines = Lines(ReadFile(csv));
  if (lines.empty()) throw IoError(fmt::format("{}: empty shard CSV (no header)", csv));
  if (header->empty()) *header = lines.front();
  if (lines.front() != *header)
    throw IoError(fmt::format("{}: line 1: header '{}' differs from '{}'", csv, lines.front(), *header));
  if (lines.size() - 1 != m.rows.size()) {
    throw IoError(fmt::format("{}: {} data rows but its sidecar lists {}", csv, lines.size() - 1, m.rows.size()));
  }
  return std::vector<std::string>(lines.begin() + 1, lines.end());
}

}  // namespace

std::string ContentHash(const std::string& bytes) { return fmt::format("{:016x}", HashString(bytes)); }

std::string SidecarPath(const std::string& csv_path) { return csv_path + kSidecarSuffix; }

std::vector<size_t> ShardRows(const std::vector<PoseEstimate>& proposals, int num_shards, int shard_index) {
  PPC_CHECK_GT(num_shards, 0);
  PPC_CHECK_GE(shard_index, 0);
  PPC_CHECK_LT(shard_index, num_shards);
  std::map<std::pair<int, int>, size_t> frame_position;  // sorted (scene_id, im_id) -> k
  for (const PoseEstimate& p : proposals) frame_position[{p.scene_id, p.im_id}] = 0;
  size_t k = 0;
  for (auto& [key, position] : frame_position) position = k++;
  std::vector<size_t> rows;
  for (size_t i = 0; i < proposals.size(); ++i) {
    const size_t position = frame_position.at({proposals[i].scene_id, proposals[i].im_id});
    if (position % static_cast<size_t>(num_shards) == static_cast<size_t>(shard_index)) rows.push_back(i);
  }
  return rows;
}

std::pair<uint64_t, uint64_t> FrameSeedKey(int scene_id, int im_id, size_t row_in_frame) {
  return {(static_cast<uint64_t>(static_cast<uint32_t>(scene_id)) << 32) | static_cast<uint32_t>(im_id), row_in_frame};
}

void WriteShardManifest(const ShardManifest& m, const std::string& csv_path) {
  nlohmann::json j;
  j["num_shards"] = m.num_shards;
  j["shard_index"] = m.shard_index;
  j["proposals"] = m.proposals;
  j["proposals_hash"] = m.proposals_hash;
  j["proposals_rows"] = m.proposals_rows;
  j["run_hash"] = m.run_hash;
  j["csv"] = fs::path(csv_path).filename().string();
  j["csv_hash"] = m.csv_hash;
  j["rows"] = m.rows;
  WriteFileAtomic(SidecarPath(csv_path), j.dump() + "\n");
}

ShardManifest ReadShardManifest(const std::string& csv_path) {
  const std::string path = SidecarPath(csv_path);
  if (!fs::exists(path)) {
    throw IoError(fmt::format(
        "{}: no shard sidecar {} (a shard CSV of `ppc_eval refine --num-shards`, run to the end?)", csv_path, path));
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ReadFile(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw IoError(fmt::format("{}: not JSON: {}", path, e.what()));
  }
  ShardManifest m;
  m.num_shards = Field<int>(j, "num_shards", path);
  m.shard_index = Field<int>(j, "shard_index", path);
  if (m.num_shards < 1 || m.shard_index < 0 || m.shard_index >= m.num_shards) {
    throw IoError(
        fmt::format("{}: field 'shard_index' {} is not in [0, num_shards = {})", path, m.shard_index, m.num_shards));
  }
  m.proposals = Field<std::string>(j, "proposals", path);
  m.proposals_hash = Field<std::string>(j, "proposals_hash", path);
  m.proposals_rows = Field<size_t>(j, "proposals_rows", path);
  m.run_hash = Field<std::string>(j, "run_hash", path);
  m.csv_hash = Field<std::string>(j, "csv_hash", path);
  m.rows = Field<std::vector<size_t>>(j, "rows", path);
  for (const size_t r : m.rows) {
    if (r >= m.proposals_rows)
      throw IoError(fmt::format("{}: field 'rows': row {} >= proposals_rows {}", path, r, m.proposals_rows));
  }
  return m;
}

bool ShardComplete(const std::string& csv_path, const ShardManifest& expected, std::string* why) {
  if (!fs::exists(csv_path) || !fs::exists(SidecarPath(csv_path))) {
    *why = "no earlier output";
    return false;
  }
  ShardManifest m;
  try {
    m = ReadShardManifest(csv_path);
  } catch (const IoError& e) {
    *why = e.what();
    return false;
  }
  const bool same = m.num_shards == expected.num_shards && m.shard_index == expected.shard_index &&
                    m.proposals_hash == expected.proposals_hash && m.proposals_rows == expected.proposals_rows &&
                    m.run_hash == expected.run_hash && m.rows == expected.rows;
  if (!same)
    *why = SidecarPath(csv_path) + " is of another shard, proposals file or configuration";
  else if (ContentHash(ReadFile(csv_path)) != m.csv_hash)
    *why = csv_path + " does not match its sidecar's csv_hash";
  return same && why->empty();
}

ShardSet CheckShardSet(const std::vector<std::string>& paths) {
  const std::vector<std::string> csvs = ExpandPaths(paths);
  if (csvs.empty()) throw IoError("no shard CSVs given");
  ShardSet set;
  std::vector<std::string> by_index;
  std::vector<ShardManifest> manifests;
  ShardManifest first;  // the reference: the first shard read
  for (const std::string& csv : csvs) {
    if (!fs::exists(csv)) throw IoError(fmt::format("{}: no such shard CSV", csv));
    const ShardManifest m = ReadShardManifest(csv);
    if (ContentHash(ReadFile(csv)) != m.csv_hash) {
      throw IoError(
          fmt::format("{}: its bytes do not match field 'csv_hash' of {} (changed or truncated after "
                      "refine wrote it?); rerun that shard",
                      csv, SidecarPath(csv)));
    }
    if (by_index.empty()) {
      first = m;
      by_index.resize(m.num_shards);
      manifests.resize(m.num_shards);
    } else {
      CheckSameRun(m, csv, first, csvs.front());
    }
    std::string& slot = by_index[m.shard_index];
    if (!slot.empty()) {
      throw IoError(fmt::format("{}: shard {} of {} given twice (also {})", csv, m.shard_index, m.num_shards, slot));
    }
    slot = csv;
    manifests[m.shard_index] = m;
  }
  for (size_t i = 0; i < by_index.size(); ++i) {
    if (by_index[i].empty()) {
      throw IoError(fmt::format("shard {} of {} is missing (proposals {}; given: {})", i, by_index.size(),
                                first.proposals, fmt::join(csvs, ", ")));
    }
  }
  set.csvs = by_index;
  set.manifests = manifests;
  return set;
}

std::string MergeShardCsvs(const ShardSet& shards) {
  const size_t total = shards.manifests.front().proposals_rows;
  std::vector<std::string> merged(total);
  std::vector<bool> filled(total, false);
  std::string header;
  for (size_t s = 0; s < shards.csvs.size(); ++s) {
    const ShardManifest& m = shards.manifests[s];
    const std::vector<std::string> lines = ShardDataLines(shards.csvs[s], m, &header);
    for (size_t i = 0; i < lines.size(); ++i) {
      if (filled[m.rows[i]])
        throw IoError(fmt::format("{}: row {} of the proposals is also in another shard", shards.csvs[s], m.rows[i]));
      filled[m.rows[i]] = true;
      merged[m.rows[i]] = lines[i];
    }
  }
  const auto hole = std::find(filled.begin(), filled.end(), false);
  if (hole != filled.end()) {
    throw IoError(fmt::format("row {} of the proposals {} is in no shard", hole - filled.begin(),
                              shards.manifests.front().proposals));
  }
  std::string text = header + "\n";
  for (const std::string& line : merged) text += line + "\n";
  return text;
}

std::vector<PoseEstimate> ReadShardedResults(const ShardSet& shards) {
  MergeShardCsvs(shards);  // the same checks (headers, row counts, each row exactly once)
  std::vector<PoseEstimate> merged(shards.manifests.front().proposals_rows);
  for (size_t s = 0; s < shards.csvs.size(); ++s) {
    const std::vector<PoseEstimate> rows = ReadResultsCsv(shards.csvs[s]);
    for (size_t i = 0; i < rows.size(); ++i) merged[shards.manifests[s].rows[i]] = rows[i];
  }
  return merged;
}

}  // namespace ppc
