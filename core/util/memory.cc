#include "core/util/memory.h"

#include <malloc.h>

namespace ppc {

bool KeepFreedMemoryForReuse() {
  const bool mmap = mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
  const bool trim = mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024) == 1;
  return mmap && trim;
}

std::size_t HeapFreeBytes() { return mallinfo2().fordblks; }

}  // namespace ppc
