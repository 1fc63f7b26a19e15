// The size of a PNG or JPEG from its header, and whether the file is complete, read without
// decoding: so a truncated file fails with its name (not libjpeg's bare "Premature end of JPEG
// file" and a grey-filled image) and a header claiming a huge size fails before the allocation.
#pragma once

#include <string>

namespace ppc {

struct ImageHeader {
  std::string format;         // "PNG" or "JPEG"
  int width = 0, height = 0;  // px
};

// Parses `bytes` (the whole file): PNG (the IHDR chunk, and a chunk walk to IEND) or JPEG (the
// markers up to the first scan, its SOFn frame header, and an end-of-image marker after that scan).
// IoError "WHAT: ..." for an empty file, another format, or a truncated or corrupt header.
ImageHeader ParseImageHeader(const std::string& bytes, const std::string& what);

}  // namespace ppc
