// The process's heap, tuned for ppc's frame-sized buffers.
#pragma once

#include <cstddef>

namespace ppc {

// glibc serves every allocation above its mmap threshold (128 KiB at first) with a fresh mmap and
// returns it to the kernel on free, and trims the heap's top above 128 KiB as well: each 640 x 480
// float image of the compositor, the HSV noise, a read-back or a patch batch then costs its pages
// anew, zeroed by the kernel on first touch. ppc makes and drops such buffers many times a frame,
// and on these machines the page faults were most of ppc_datagen's time (860k per 80 frames).
// Keeps freed memory in the heap for reuse instead: allocations up to 32 MiB (glibc's largest
// mmap threshold on 64-bit) come from the heap, and the heap is trimmed only above 1 GiB free.
// Results do not change (the same bytes). Executables call it first; true when glibc took both.
bool KeepFreedMemoryForReuse();

// Bytes the allocator holds free for reuse (glibc's mallinfo2 fordblks): for tests.
std::size_t HeapFreeBytes();

}  // namespace ppc
