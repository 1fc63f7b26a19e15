// The one device choice of ppc (train.device, critic.device): "cpu", "cuda", or "auto" (CUDA when
// libtorch sees a device, else the CPU). The names alone are checked by CheckDeviceName
// (core/util/check.h), without torch.
#pragma once

#include <torch/torch.h>

#include <string>

namespace ppc {

// The device `wanted` names. ConfigError naming `key` (e.g. "train.device") if `wanted` is not
// cpu, cuda or auto, or is cuda and no CUDA device is available.
torch::Device PickDevice(const std::string& wanted, const std::string& key);

}  // namespace ppc
