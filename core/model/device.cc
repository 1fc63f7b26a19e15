#include "core/model/device.h"

#include "core/util/check.h"
#include "core/util/errors.h"

namespace ppc {

torch::Device PickDevice(const std::string& wanted, const std::string& key) {
  try {
    CheckDeviceName(wanted, key);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  if (wanted == "cuda" && !torch::cuda::is_available())
    throw ConfigError(key + " = cuda but no CUDA device is available (libtorch CPU build?)");
  if (wanted == "cpu" || !torch::cuda::is_available()) return torch::kCPU;
  return torch::kCUDA;
}

}  // namespace ppc
