// Option choices as enums with their config names. An enum lists its names once, next to its
// declaration, through a function found by argument-dependent lookup:
//
//   enum class GradientScheme { kForwardRandomSign, kCentral };
//   inline const EnumNameTable<GradientScheme>& EnumNames(GradientScheme) {
//     static const EnumNameTable<GradientScheme> names = {{GradientScheme::kForwardRandomSign,
//                                                          "forward_random_sign"}, ...};
//     return names;
//   }
//
// and YAML configs (core/util/config.h), resolved configs, checkpoints and the command line
// (core/cli/cli_app.h) read and write it by name: a config file or checkpoint written before the
// option became an enum reads the same, and an unknown name is an error listing the choices.
#pragma once

#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/util/errors.h"

namespace ppc {

template <typename E>
using EnumNameTable = std::vector<std::pair<E, std::string_view>>;

namespace internal {

template <typename T, typename = void>
struct HasEnumNames : std::false_type {};
template <typename T>
struct HasEnumNames<T, std::void_t<decltype(EnumNames(std::declval<T>()))>> : std::true_type {};

}  // namespace internal

// The config name of `value`. Precondition: `value` is in its table.
template <typename E>
std::string EnumName(E value) {
  for (const auto& [e, name] : EnumNames(E{})) {
    if (e == value) return std::string(name);
  }
  throw std::logic_error("enum value without a name: " + std::to_string(static_cast<long long>(value)));
}

// The names in table order, ", "-separated (for messages and --help).
template <typename E>
std::string EnumChoices() {
  std::string out;
  for (const auto& [e, name] : EnumNames(E{})) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

// The value named `name`; a ConfigError "`where`: expected one of A, B, got 'name'" otherwise.
template <typename E>
E EnumFromName(std::string_view name, const std::string& where) {
  for (const auto& [e, n] : EnumNames(E{})) {
    if (n == name) return e;
  }
  throw ConfigError(where + ": expected one of " + EnumChoices<E>() + ", got '" + std::string(name) + "'");
}

}  // namespace ppc
