// libFuzzer entry of one target (PPC_FUZZ_TARGET, set per executable in fuzz/CMakeLists.txt).
#include <cstdio>
#include <cstdlib>

#include "fuzz/fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const ppc::fuzz::FuzzTarget* target = [] {
    const ppc::fuzz::FuzzTarget* t = ppc::fuzz::FindTarget(PPC_FUZZ_TARGET);
    if (!t) {
      std::fprintf(stderr, "no fuzz target %s\n", PPC_FUZZ_TARGET);
      std::abort();
    }
    return t;
  }();
  ppc::fuzz::RunOne(*target, data, size);
  return 0;
}
