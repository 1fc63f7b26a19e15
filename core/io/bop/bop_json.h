// Helpers shared by the BOP readers and writers: JSON files parsed with errors that name the file,
// the record and the field (COLMAP file.h style), and atomic JSON output. Internal to core/io/bop.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ppc::bop_internal {

// Throws IoError "<file>: <record>: field '<field>': <problem>". `record` may be empty.
[[noreturn]] void ThrowFieldError(const std::string& file,
                                  const std::string& record,
                                  const std::string& field,
                                  const std::string& problem);

// Parses a whole JSON file; IoError naming the file (and the byte offset) if it is missing,
// truncated or garbled. `hint` is appended to the message for a missing file.
nlohmann::json ReadJsonFile(const std::string& path, const std::string& hint);

// Exactly `count` finite numbers stored at obj[key] (an array); IoError otherwise.
std::vector<double> GetNumbers(const nlohmann::json& obj,
                               const std::string& key,
                               size_t count,
                               const std::string& file,
                               const std::string& record);

// One finite number at obj[key]; IoError if missing or not a number.
double GetNumber(const nlohmann::json& obj, const std::string& key, const std::string& file, const std::string& record);

// One integer at obj[key]; IoError if missing, not a number or not integral.
int GetInt(const nlohmann::json& obj, const std::string& key, const std::string& file, const std::string& record);

// An id stored as a JSON object key ("12" -> 12); IoError if it is not a non-negative integer.
int ParseIdKey(const std::string& key, const std::string& file, const std::string& what);

// Writes `json` (indented by 2) atomically to `path`.
void WriteJsonAtomic(const nlohmann::json& json, const std::string& path);

}  // namespace ppc::bop_internal
