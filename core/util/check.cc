#include "core/util/check.h"

#include <stdexcept>
#include <string>

namespace ppc {
namespace internal {

void ThrowCheckFailure(const char* file, int line, const std::string& message) {
  std::string path(file);
  const auto pos = path.rfind("/core/");
  if (pos != std::string::npos) path = path.substr(pos + 1);
  throw std::invalid_argument(path + ":" + std::to_string(line) + ": " + message);
}

}  // namespace internal
}  // namespace ppc
