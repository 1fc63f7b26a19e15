#include "core/util/config.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/util/fs.h"
#include "core/util/rng.h"

namespace ppc {

YAML::Node LoadConfigYaml(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root(YAML::NodeType::Map);
  if (!path.empty()) {
    if (!std::filesystem::exists(path)) {
      throw IoError("config file " + path + " does not exist; pass --config with a file from configs/");
    }
    try {
      root = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
      throw ConfigError(path + ": not valid YAML: " + e.what());
    }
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

void WriteYamlFile(const YAML::Node& node, const std::string& path) {
  WriteFileAtomic(path, YAML::Dump(node) + "\n");
}

std::string YamlHash(const YAML::Node& node) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx",
                static_cast<unsigned long long>(HashString(YAML::Dump(node))));
  return buf;
}

}  // namespace ppc
