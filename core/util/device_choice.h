// The one device choice of ppc (train.device, critic.device): cpu, cuda, or auto (CUDA when libtorch
// sees a device, else the CPU). Torch-free, so options structs can hold it; PickDevice
// (core/model/device.h) turns it into a torch::Device.
#pragma once

#include "core/util/enum_names.h"

namespace ppc {

enum class DeviceChoice { kAuto, kCpu, kCuda };

inline const EnumNameTable<DeviceChoice>& EnumNames(DeviceChoice) {
  static const EnumNameTable<DeviceChoice> names = {
      {DeviceChoice::kAuto, "auto"}, {DeviceChoice::kCpu, "cpu"}, {DeviceChoice::kCuda, "cuda"}};
  return names;
}

}  // namespace ppc
