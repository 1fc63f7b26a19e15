// YAML configuration bound to options structs. An options struct lists its fields once:
//
//   struct ZoomOptions {
//     double scale = 1.2;  // patch side / projected diameter
//     void Check() const;
//     template <class V> void VisitFields(V& v) { v("scale", scale); }
//   };
//
// and gets reading (unknown keys and wrong types rejected with file and key path), writing
// (resolved_config.yaml) and `key.path=value` overrides from the command line for free.
// Supported field types: bool, int, int64_t, uint64_t, double, std::string, enums with names
// (core/util/enum_names.h, read and written by name), std::vector of those, and nested structs that
// have VisitFields.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "core/util/enum_names.h"
#include "core/util/errors.h"

namespace ppc {

// Loads a YAML file (an IoError if missing, a directory or unreadable; ConfigError if malformed or
// if a key is given twice in one map, naming the key path and both lines) and applies overrides of
// the form "section.key=value" (value parsed as YAML). An empty path gives an empty map.
YAML::Node LoadConfigYaml(const std::string& path, const std::vector<std::string>& overrides = {});

// The keys whose values differ between two configurations, one "\n  key.path: OLD -> NEW" line each
// (values as flow YAML, "(absent)" for a key only one has), in key order; keys for which `ignore`
// returns true are left out, and so is a key only `now` has whose value equals its value in
// `defaults` (when given: a key added since `before` was written, at the default that does what the
// code did before). Empty if they agree.
std::string YamlChanges(const YAML::Node& before,
                        const YAML::Node& now,
                        const std::function<bool(const std::string&)>& ignore = {},
                        const YAML::Node* defaults = nullptr);

// Writes `node` to `path` atomically (temporary name, then rename).
void WriteYamlFile(const YAML::Node& node, const std::string& path);

namespace internal {

template <typename T, typename = void>
struct HasVisitFields : std::false_type {};
template <typename T>
struct HasVisitFields<T, std::void_t<decltype(std::declval<T&>().VisitFields(std::declval<int&>()))>> : std::true_type {
};

template <typename T>
struct IsVector : std::false_type {};
template <typename T>
struct IsVector<std::vector<T>> : std::true_type {};

template <typename T>
T DecodeScalar(const YAML::Node& node, const std::string& where) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw ConfigError(where + ": expected a value of type " +
                      (std::is_same_v<T, bool>       ? std::string("bool")
                       : std::is_integral_v<T>       ? std::string("integer")
                       : std::is_floating_point_v<T> ? std::string("number")
                                                     : std::string("string")) +
                      ", got '" + YAML::Dump(node) + "'");
  }
}

class YamlReader {
 public:
  YamlReader(const YAML::Node& node, std::string where) : node_(node), where_(std::move(where)) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) throw ConfigError(where_ + ": expected a map");
  }

  template <typename T>
  void operator()(const char* key, T& value) {
    seen_.insert(key);
    if (!node_ || node_.IsNull()) return;
    const YAML::Node child = node_[key];
    if (!child) return;
    Read(child, Join(key), value);
  }

  // Rejects keys that no field claimed.
  void CheckNoUnknownKeys() const {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& kv : node_) {
      // A list or map as a key would make yaml-cpp throw its own bad conversion (found by fuzz/).
      if (!kv.first.IsScalar()) {
        const std::string at = where_.empty() ? "config:" : where_.back() == ':' ? where_ : where_ + ":";
        throw ConfigError(at + " a key is not a name: '" + YAML::Dump(kv.first) + "'");
      }
      const std::string key = kv.first.as<std::string>();
      if (!seen_.count(key)) {
        std::string known;
        for (const auto& k : seen_) known += (known.empty() ? "" : ", ") + k;
        throw ConfigError(Join(key) + ": unknown key (known here: " + known + ")");
      }
    }
  }

 private:
  std::string Join(const std::string& key) const {
    return where_.empty() ? key : (where_.back() == ':' ? where_ + " " + key : where_ + "." + key);
  }

  template <typename T>
  static void Read(const YAML::Node& node, const std::string& where, T& value) {
    if constexpr (HasVisitFields<T>::value) {
      YamlReader reader(node, where);
      value.VisitFields(reader);
      reader.CheckNoUnknownKeys();
    } else if constexpr (IsVector<T>::value) {
      if (!node.IsSequence()) throw ConfigError(where + ": expected a list");
      value.clear();
      for (size_t i = 0; i < node.size(); ++i) {
        typename T::value_type item{};
        Read(node[i], where + "[" + std::to_string(i) + "]", item);
        value.push_back(item);
      }
    } else if constexpr (std::is_enum_v<T>) {
      static_assert(HasEnumNames<T>::value, "an enum option needs EnumNames (core/util/enum_names.h)");
      value = EnumFromName<T>(DecodeScalar<std::string>(node, where), where);
    } else {
      value = DecodeScalar<T>(node, where);
    }
  }

  YAML::Node node_;
  std::string where_;
  std::set<std::string> seen_;
};

class YamlWriter {
 public:
  explicit YamlWriter(YAML::Node& node) : node_(node) {}

  template <typename T>
  void operator()(const char* key, T& value) {
    node_[key] = Encode(value);
  }

 private:
  template <typename T>
  static YAML::Node Encode(T& value) {
    if constexpr (HasVisitFields<T>::value) {
      YAML::Node child(YAML::NodeType::Map);
      YamlWriter writer(child);
      value.VisitFields(writer);
      return child;
    } else if constexpr (IsVector<T>::value) {
      YAML::Node list(YAML::NodeType::Sequence);
      for (auto& item : value) list.push_back(Encode(item));
      return list;
    } else if constexpr (std::is_enum_v<T>) {
      return YAML::Node(EnumName(value));
    } else {
      return YAML::Node(value);
    }
  }

  YAML::Node& node_;
};

}  // namespace internal

// Fills `options` from `node` (missing keys keep their defaults) and calls options->Check().
// `where` prefixes error messages, e.g. "configs/train/demo.yaml:".
template <typename T>
void ReadOptions(const YAML::Node& node, const std::string& where, T* options) {
  internal::YamlReader reader(node, where);
  options->VisitFields(reader);
  reader.CheckNoUnknownKeys();
  try {
    options->Check();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(where + " " + e.what());
  }
}

// The one way a configuration file becomes options: LoadConfigYaml(path, overrides), then
// ReadOptions with errors prefixed "path:" ("config:" for an empty path, i.e. the defaults).
template <typename T>
T LoadOptions(const std::string& path, const std::vector<std::string>& overrides = {}) {
  T options;
  ReadOptions(LoadConfigYaml(path, overrides), path.empty() ? "config:" : path + ":", &options);
  return options;
}

// The options as a YAML map, e.g. for resolved_config.yaml.
template <typename T>
YAML::Node OptionsToYaml(T options) {
  YAML::Node node(YAML::NodeType::Map);
  internal::YamlWriter writer(node);
  options.VisitFields(writer);
  return node;
}

// Hex digest (FNV-1a 64) of the options' YAML dump: a config hash for shards and checkpoints.
template <typename T>
std::string OptionsHash(const T& options);

std::string YamlHash(const YAML::Node& node);

template <typename T>
std::string OptionsHash(const T& options) {
  return YamlHash(OptionsToYaml(options));
}

}  // namespace ppc
