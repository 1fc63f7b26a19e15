// The torch device of ppc's one device choice (core/util/device_choice.h).
#pragma once

#include <torch/torch.h>

#include <string>

#include "core/util/device_choice.h"

namespace ppc {

// The device `wanted` names: the CPU for cpu, CUDA for cuda, CUDA when libtorch sees a device for
// auto. ConfigError naming `key` (e.g. "train.device") for cuda when no CUDA device is available.
torch::Device PickDevice(DeviceChoice wanted, const std::string& key);

}  // namespace ppc
