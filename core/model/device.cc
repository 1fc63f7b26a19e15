#include "core/model/device.h"

#include "core/util/errors.h"

namespace ppc {

torch::Device PickDevice(DeviceChoice wanted, const std::string& key) {
  if (wanted == DeviceChoice::kCuda && !torch::cuda::is_available())
    throw ConfigError(key + " = cuda but no CUDA device is available (libtorch CPU build?)");
  if (wanted == DeviceChoice::kCpu || !torch::cuda::is_available()) return torch::kCPU;
  return torch::kCUDA;
}

}  // namespace ppc
