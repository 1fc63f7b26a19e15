// Pretrained-weight import. tools/convert_flownet2s.py turns FlowNet2-S_checkpoint.pth.tar (a
// pickled dict with `state_dict`) into a PPCW file, a plain binary list of named float32 tensors
// that needs no Python pickle support on the C++ side:
//   "PPCW0001" | uint32 count | count x { uint32 name_len | name | uint32 ndim | int64 dims[ndim] |
//   float32 data[prod(dims)] }    (all little-endian, C order)
#pragma once

#include <torch/torch.h>

#include <string>
#include <utility>
#include <vector>

#include "core/model/critic.h"

namespace ppc {

using NamedTensors = std::vector<std::pair<std::string, torch::Tensor>>;

// Reads a PPCW file. IoError naming the path and the entry if it is truncated or malformed.
NamedTensors ReadWeightFile(const std::string& path);

// Writes tensors (converted to contiguous CPU float32) as a PPCW file, atomically.
void WriteWeightFile(const NamedTensors& tensors, const std::string& path);

// FlowNet2-S parameters the critic does not use (decoder levels 3 and 2, the flow4 prediction).
bool IsUnusedFlowNet2SName(const std::string& name);

struct WeightImportStats {
  int loaded = 0;                    // encoder tensors copied from the file
  std::vector<std::string> ignored;  // FlowNet2-S tensors the critic has no use for
};

// Copies FlowNet2-S weights from a PPCW file into the critic's FlowNetS encoder. Every encoder
// parameter must be in the file with the same shape and every file entry must be an encoder
// parameter or a known unused FlowNet2-S one; otherwise nothing is copied and an IoError lists
// the missing, unexpected and mismatched names. The FC and segmentation heads stay initialised
// at random (they are new). Precondition: backbone flownets with width 1 (other widths change the
// shapes, so pretrained weights cannot load; the error says so).
WeightImportStats ImportFlowNet2SWeights(const std::string& path, Critic& critic);

}  // namespace ppc
