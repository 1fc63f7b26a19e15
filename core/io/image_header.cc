#include "core/io/image_header.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "core/util/errors.h"

namespace ppc {
namespace {

uint32_t Be32(const std::string& b, size_t at) {
  const auto u = [&](size_t i) { return static_cast<uint32_t>(static_cast<unsigned char>(b[at + i])); };
  return u(0) << 24 | u(1) << 16 | u(2) << 8 | u(3);
}

uint32_t Be16(const std::string& b, size_t at) {
  return static_cast<uint32_t>(static_cast<unsigned char>(b[at])) << 8 | static_cast<unsigned char>(b[at + 1]);
}

ImageHeader ParsePng(const std::string& b, const std::string& what) {
  if (b.size() < 33 || b.compare(12, 4, "IHDR") != 0)
    throw IoError(what + ": truncated or corrupt PNG (no IHDR chunk)");
  ImageHeader h{"PNG", static_cast<int>(std::min<uint32_t>(Be32(b, 16), 1u << 30)),
                static_cast<int>(std::min<uint32_t>(Be32(b, 20), 1u << 30))};
  if (h.width == 0 || h.height == 0) throw IoError(what + ": corrupt PNG (IHDR gives a size of 0)");
  size_t at = 8;
  while (at + 8 <= b.size()) {
    const uint64_t length = Be32(b, at);
    if (b.compare(at + 4, 4, "IEND") == 0) return h;
    at += 12 + length;
  }
  throw IoError(what + ": truncated PNG (" + std::to_string(b.size()) + " bytes end before its IEND chunk)");
}

bool IsFrameHeader(unsigned char m) {  // SOF0..SOF15 except DHT (C4), JPG (C8), DAC (CC)
  return m >= 0xc0 && m <= 0xcf && m != 0xc4 && m != 0xc8 && m != 0xcc;
}

ImageHeader ParseJpeg(const std::string& b, const std::string& what) {
  ImageHeader h{"JPEG", 0, 0};
  size_t at = 2, scan = 0;
  while (at + 4 <= b.size() && scan == 0) {
    if (static_cast<unsigned char>(b[at]) != 0xff)
      throw IoError(what + ": corrupt JPEG (no marker at byte " + std::to_string(at) + ")");
    const unsigned char m = static_cast<unsigned char>(b[at + 1]);
    if (m == 0xff) {  // fill byte
      ++at;
      continue;
    }
    if (m == 0x01 || (m >= 0xd0 && m <= 0xd8)) {  // markers without a length
      at += 2;
      continue;
    }
    if (m == 0xd9) break;  // end of image before any scan
    const size_t length = Be16(b, at + 2);
    if (IsFrameHeader(m) && at + 9 <= b.size()) {
      h.height = static_cast<int>(Be16(b, at + 5));
      h.width = static_cast<int>(Be16(b, at + 7));
    }
    if (m == 0xda) scan = at + 2 + length;
    at += 2 + length;
  }
  if (scan == 0 || scan > b.size()) throw IoError(what + ": truncated or corrupt JPEG (it ends before its image data)");
  if (h.width == 0 || h.height == 0) throw IoError(what + ": corrupt JPEG (no frame header with a size)");
  // The entropy-coded data never holds FF D9 (an FF there is stuffed as FF 00): the first EOI
  // after the scan starts is the end of the image; a file cut short has none.
  static const char kEoi[] = {'\xff', '\xd9'};
  if (std::search(b.begin() + static_cast<std::ptrdiff_t>(scan), b.end(), kEoi, kEoi + 2) == b.end())
    throw IoError(what + ": truncated JPEG (" + std::to_string(b.size()) +
                  " bytes end before its end-of-image marker)");
  return h;
}

}  // namespace

ImageHeader ParseImageHeader(const std::string& bytes, const std::string& what) {
  if (bytes.empty()) throw IoError(what + ": empty file; expected a PNG or JPEG image");
  if (bytes.size() >= 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return ParsePng(bytes, what);
  if (bytes.size() >= 3 && bytes.compare(0, 3, "\xff\xd8\xff") == 0) return ParseJpeg(bytes, what);
  throw IoError(what + ": not a PNG or JPEG image (" + std::to_string(bytes.size()) + " bytes)");
}

}  // namespace ppc
