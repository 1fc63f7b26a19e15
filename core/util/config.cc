#include "core/util/config.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/util/fs.h"
#include "core/util/rng.h"

namespace ppc {
namespace {

constexpr int kMaxConfigNodes = 1 << 20;  // a config is a few hundred nodes; aliases can multiply them

// ConfigError naming the file, the key path and both lines if a map of `node` holds a key twice
// (yaml-cpp keeps both and returns the first, so the second would be ignored without a word).
void CheckDuplicateKeys(const YAML::Node& node, const std::string& path, const std::string& prefix, int* budget) {
  if (--*budget < 0)
    throw ConfigError(path + ": more than " + std::to_string(kMaxConfigNodes) + " YAML nodes; not a ppc config");
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i)
      CheckDuplicateKeys(node[i], path, prefix + "[" + std::to_string(i) + "].", budget);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> line_of;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : YAML::Dump(it->first);
    const int line = it->first.Mark().line + 1;
    const auto [seen, fresh] = line_of.emplace(key, line);
    if (!fresh) {
      throw ConfigError(path + ": key '" + prefix + key + "' is given twice (line " + std::to_string(seen->second) +
                        " and line " + std::to_string(line) + "); keep one");
    }
    CheckDuplicateKeys(it->second, path, prefix + key + ".", budget);
  }
}

// Every scalar or sequence of `node` by key path ("train.lr"), as flow YAML.
void Flatten(const YAML::Node& node, const std::string& prefix, std::map<std::string, std::string>* out) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it)
      Flatten(it->second, prefix.empty() ? it->first.Scalar() : prefix + "." + it->first.Scalar(), out);
    return;
  }
  YAML::Node flow = YAML::Clone(node);  // a parsed node keeps its block style; compare in one style
  if (flow.IsSequence()) flow.SetStyle(YAML::EmitterStyle::Flow);
  YAML::Emitter e;
  e << YAML::Flow << flow;
  (*out)[prefix] = e.c_str();
}

}  // namespace

std::string YamlChanges(const YAML::Node& before,
                        const YAML::Node& now,
                        const std::function<bool(const std::string&)>& ignore,
                        const YAML::Node* defaults) {
  std::map<std::string, std::string> a, b, d;
  Flatten(before, "", &a);
  Flatten(now, "", &b);
  if (defaults) Flatten(*defaults, "", &d);
  for (const auto& [key, value] : d) {
    const auto it = b.find(key);
    if (!a.count(key) && it != b.end() && it->second == value) a.emplace(key, value);  // added since, at its default
  }
  for (const auto& [key, value] : a) b.emplace(key, "(absent)");
  for (const auto& [key, value] : b) a.emplace(key, "(absent)");
  std::string changes;
  for (const auto& [key, value] : b) {
    if (a.at(key) != value && !(ignore && ignore(key))) changes += "\n  " + key + ": " + a.at(key) + " -> " + value;
  }
  return changes;
}

YAML::Node LoadConfigYaml(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root(YAML::NodeType::Map);
  if (!path.empty()) {
    if (!std::filesystem::exists(path)) {
      throw IoError("config file " + path + " does not exist; pass --config with a file from configs/");
    }
    CheckInputFile(path, "a YAML config file (configs/)");
    try {
      root = YAML::Load(ReadFile(path));
    } catch (const YAML::Exception& e) {
      throw ConfigError(path + ": not valid YAML: " + e.what());
    }
    int budget = kMaxConfigNodes;
    CheckDuplicateKeys(root, path, "", &budget);
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) throw ConfigError(path + ": the top level must be a map");
  }
  for (const std::string& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ConfigError("override '" + item + "': expected key.path=value");
    }
    const std::string key_path = item.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(item.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw ConfigError("override '" + item + "': value is not valid YAML");
    }
    // Walk/create the path. yaml-cpp nodes are handles, so assignment through a copy mutates root.
    std::vector<std::string> parts;
    std::stringstream ss(key_path);
    for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
    std::vector<YAML::Node> chain{root};
    // yaml-cpp throws its own BadSubscript for a key below a value (found by fuzz/).
    auto check_section = [&](size_t i) {
      if (i > 0 && !chain.back().IsMap()) {
        throw ConfigError("override '" + item + "': '" + parts[i - 1] + "' holds a value, not a section of keys");
      }
    };
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      check_section(i);
      YAML::Node next = chain.back()[parts[i]];
      if (!next || next.IsNull()) {
        chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
        next = chain.back()[parts[i]];
      }
      chain.push_back(next);
    }
    check_section(parts.size() - 1);
    chain.back()[parts.back()] = value;
  }
  return root;
}

void WriteYamlFile(const YAML::Node& node, const std::string& path) { WriteFileAtomic(path, YAML::Dump(node) + "\n"); }

std::string YamlHash(const YAML::Node& node) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(HashString(YAML::Dump(node))));
  return buf;
}

}  // namespace ppc
