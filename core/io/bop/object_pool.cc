#include "core/io/bop/object_pool.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "core/util/errors.h"

namespace ppc {
namespace {

std::string Trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

// A non-negative decimal id (at most 9 digits); -1 if `s` is not one.
long long ParseId(const std::string& s) {
  if (s.empty() || s.size() > 9) return -1;
  for (const char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
  return std::stoll(s);
}

[[noreturn]] void Fail(const std::string& spec, const std::string& problem) {
  throw ConfigError("object pool '" + spec + "': " + problem +
                    " (expected ids and ranges separated by commas, e.g. \"1,4,7\", \"1-5,9\", or \"all\")");
}

}  // namespace

std::vector<int> ParseObjectPool(const std::string& spec,
                                 const std::vector<int>& available,
                                 const std::string& source) {
  const std::set<int> known(available.begin(), available.end());
  if (Trim(spec).empty()) Fail(spec, "empty selection");
  std::vector<std::string> items;
  size_t start = 0;
  while (true) {
    const size_t comma = spec.find(',', start);
    items.push_back(Trim(spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::set<int> ids;
  for (const std::string& item : items) {
    if (item.empty()) Fail(spec, "an empty item (two commas in a row, or a comma at an end)");
    if (item == "all") {
      if (items.size() > 1) Fail(spec, "'all' cannot be combined with other items");
      if (known.empty()) Fail(spec, "'all' selects nothing: " + source + " lists no objects");
      return {known.begin(), known.end()};
    }
    const size_t dash = item.find('-');
    long long lo, hi;
    if (dash == std::string::npos) {
      lo = hi = ParseId(item);
      if (lo < 0) Fail(spec, "'" + item + "' is not an obj_id (a non-negative integer), a range A-B or 'all'");
    } else {
      lo = ParseId(Trim(item.substr(0, dash)));
      hi = ParseId(Trim(item.substr(dash + 1)));
      if (lo < 0 || hi < 0) Fail(spec, "'" + item + "' is not a range A-B of obj_ids");
      if (lo > hi) Fail(spec, "range '" + item + "' runs backwards");
    }
    for (long long id = lo; id <= hi; ++id) {
      if (!known.count(static_cast<int>(id))) {
        const std::string range =
            known.empty() ? "none" : std::to_string(*known.begin()) + ".." + std::to_string(*known.rbegin());
        Fail(spec, "obj_id " + std::to_string(id) + (lo == hi ? "" : " (from '" + item + "')") + " is not in " +
                       source + " (" + std::to_string(known.size()) + " objects, ids " + range + ")");
      }
      ids.insert(static_cast<int>(id));
    }
  }
  return {ids.begin(), ids.end()};
}

std::vector<int> ObjectIds(const ModelsInfo& info) {
  std::vector<int> ids;
  for (const auto& [id, unused] : info) ids.push_back(id);
  return ids;
}

std::vector<int> ReadObjectPool(const std::string& spec, const std::string& models_info_path) {
  return ParseObjectPool(spec, ObjectIds(ReadModelsInfo(models_info_path)), models_info_path);
}

}  // namespace ppc
