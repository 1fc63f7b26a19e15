#include "core/model/device.h"

#include "core/util/errors.h"

namespace ppc {

void CheckDeviceName(const std::string& wanted, const std::string& key) {
  if (wanted != "auto" && wanted != "cpu" && wanted != "cuda")
    throw std::invalid_argument(key + " must be auto, cpu or cuda, got '" + wanted + "'");
}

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
