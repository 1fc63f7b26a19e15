// Where critics are found: a ppc_train output folder, a checkpoint file, or a critic that ppc ships
// (configs/critics/NAME/: "generic", the object-agnostic critic of issue 13). Torch-free.
#pragma once

#include <string>

namespace ppc {

// The name of the shipped object-agnostic critic (ppc_train --init generic, ppc_eval refine
// --critics generic, --fallback generic).
inline constexpr const char* kGenericCritic = "generic";

// The checkpoint file of a ppc_train --out folder: DIR/critic.pt, DIR/final.pt or DIR/last.pt if
// present, else the name-wise last *.pt in DIR/checkpoints/ or DIR. IoError naming DIR otherwise.
std::string FindCriticCheckpoint(const std::string& dir);

// The folder of the shipped critics: $PPC_CRITICS_DIR when set, else the source tree's
// configs/critics (compiled in).
std::string ShippedCriticsDir();

// The checkpoint of shipped critic `name`: NAME/critic.pt when its training has finished, else
// NAME/checkpoints/last.pt (a pretraining stopped between sessions; its moving average is what
// LoadCriticWeights uses). IoError naming where it looked and how to make it.
std::string ShippedCriticPath(const std::string& name);

// A --init / --critics / --fallback argument as one checkpoint file: "generic" (ShippedCriticPath),
// a checkpoint file, or a ppc_train output folder (FindCriticCheckpoint). IoError otherwise.
std::string ResolveCriticCheckpoint(const std::string& arg);

}  // namespace ppc
