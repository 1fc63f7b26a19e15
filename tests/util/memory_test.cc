// KeepFreedMemoryForReuse (core/util/memory.h): a freed frame-sized buffer stays in the heap for the
// next one instead of going back to the kernel (glibc's default for blocks above 128 KiB).
#include "core/util/memory.h"

#include <catch2/catch.hpp>
#include <cstring>
#include <memory>

namespace ppc {
namespace {

TEST_CASE("Memory.AFreedFrameBufferStaysForReuse", "[util]") {
  REQUIRE(KeepFreedMemoryForReuse());
  const std::size_t frame = 640 * 480 * 3 * sizeof(float);  // one float RGB frame, 3.5 MiB
  const std::size_t before = HeapFreeBytes();
  {
    std::unique_ptr<char[]> buffer(new char[frame]);
    std::memset(buffer.get(), 1, frame);  // touched, as an image is
  }
  INFO("free in the heap before " << before << ", after " << HeapFreeBytes());
  CHECK(HeapFreeBytes() >= before + frame);
}

}  // namespace
}  // namespace ppc
