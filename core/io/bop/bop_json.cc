#include "core/io/bop/bop_json.h"

#include <cmath>
#include <filesystem>

#include "core/util/errors.h"
#include "core/util/fs.h"

namespace ppc::bop_internal {

void ThrowFieldError(const std::string& file,
                     const std::string& record,
                     const std::string& field,
                     const std::string& problem) {
  std::string message = file + ": ";
  if (!record.empty()) message += record + ": ";
  message += "field '" + field + "': " + problem;
  throw IoError(message);
}

nlohmann::json ReadJsonFile(const std::string& path, const std::string& hint) {
  if (!std::filesystem::exists(path)) {
    throw IoError("no file " + path + (hint.empty() ? "" : "; " + hint));
  }
  const std::string text = ReadFile(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw IoError(path + ": invalid JSON (truncated or garbled?) at byte " + std::to_string(e.byte) + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw IoError(path + ": invalid JSON value: " + e.what());
  }
}

namespace {

const nlohmann::json& Field(const nlohmann::json& obj,
                            const std::string& key,
                            const std::string& file,
                            const std::string& record) {
  if (!obj.is_object()) ThrowFieldError(file, record, key, "the record is not a JSON object");
  const auto it = obj.find(key);
  if (it == obj.end()) ThrowFieldError(file, record, key, "missing");
  return *it;
}

double CheckedNumber(const nlohmann::json& value,
                     const std::string& key,
                     const std::string& file,
                     const std::string& record) {
  if (!value.is_number()) ThrowFieldError(file, record, key, "expected a number, got " + value.dump());
  const double x = value.get<double>();
  if (!std::isfinite(x)) ThrowFieldError(file, record, key, "not a finite number");
  return x;
}

}  // namespace

std::vector<double> GetNumbers(const nlohmann::json& obj,
                               const std::string& key,
                               size_t count,
                               const std::string& file,
                               const std::string& record) {
  const nlohmann::json& value = Field(obj, key, file, record);
  if (!value.is_array()) ThrowFieldError(file, record, key, "expected an array of numbers");
  if (value.size() != count) {
    ThrowFieldError(file, record, key,
                    "expected " + std::to_string(count) + " numbers, got " + std::to_string(value.size()));
  }
  std::vector<double> out;
  out.reserve(count);
  for (const auto& v : value) out.push_back(CheckedNumber(v, key, file, record));
  return out;
}

double GetNumber(const nlohmann::json& obj,
                 const std::string& key,
                 const std::string& file,
                 const std::string& record) {
  return CheckedNumber(Field(obj, key, file, record), key, file, record);
}

int GetInt(const nlohmann::json& obj, const std::string& key, const std::string& file, const std::string& record) {
  const double x = GetNumber(obj, key, file, record);
  if (x != std::floor(x) || std::abs(x) > 2e9) {
    ThrowFieldError(file, record, key, "expected an integer, got " + Field(obj, key, file, record).dump());
  }
  return static_cast<int>(x);
}

int ParseIdKey(const std::string& key, const std::string& file, const std::string& what) {
  size_t used = 0;
  long id = -1;
  try {
    id = std::stol(key, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != key.size() || key.empty() || id < 0 || id > 2000000000) {
    throw IoError(file + ": key '" + key + "': expected an " + what + " (a non-negative integer)");
  }
  return static_cast<int>(id);
}

void WriteJsonAtomic(const nlohmann::json& json, const std::string& path) {
  WriteFileAtomic(path, json.dump(2) + "\n");
}

}  // namespace ppc::bop_internal
