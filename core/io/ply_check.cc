#include "core/io/ply_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "core/io/mesh.h"
#include "core/util/errors.h"
#include "core/util/fs.h"

namespace ppc {
namespace {

// Bytes of a PLY scalar type name; 0 if unknown.
int PlyTypeBytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

bool IsPlyIntegerType(const std::string& type) {
  return PlyTypeBytes(type) > 0 && type.find("float") == std::string::npos && type != "double";
}

// Whether the ASCII word `w` is a value of the PLY scalar type `type`: for the integer types an
// integer in the type's range, for float/float32 a finite number of float range, for
// double/float64 a finite number; at most 64 characters, at most 18 digits before the point and 4
// in the exponent. (assimp's number parser gives up on an integer part beyond 2^64 without moving
// past it, so the rest of the word became the next value: a list length that made it allocate
// 33 GB, from a vertex line whose float x had 25 digits; found by fuzz/ply_mesh.)
bool FitsPlyType(const std::string& w, const std::string& type) {
  if (w.empty() || w.size() > 64) return false;
  if (IsPlyIntegerType(type)) {
    const size_t digits = w[0] == '-' || w[0] == '+' ? 1 : 0;
    if (w.size() == digits || w.size() - digits > 10 ||
        !std::all_of(w.begin() + static_cast<long>(digits), w.end(), ::isdigit))
      return false;
    const long long v = std::stoll(w);
    const int bits = 8 * PlyTypeBytes(type);
    if (type[0] == 'u') return v >= 0 && v < (1LL << bits);
    return v >= -(1LL << (bits - 1)) && v < (1LL << (bits - 1));
  }
  const size_t lead = w[0] == '-' || w[0] == '+' ? 1 : 0;
  const size_t integer_digits = std::find_if_not(w.begin() + static_cast<long>(lead), w.end(), ::isdigit) - w.begin();
  if (integer_digits - lead > 18) return false;
  const size_t e = w.find_first_of("eE");
  if (e != std::string::npos && w.size() - e > 6) return false;  // 'e', a sign and 4 digits
  char* end = nullptr;
  const double v = std::strtod(w.c_str(), &end);
  if (end != w.c_str() + w.size() || !std::isfinite(v)) return false;
  return PlyTypeBytes(type) == 8 || std::abs(v) <= 3.4028234663852886e38;
}

struct PlyProperty {
  int bytes = 0;        // scalar: its size; list: the size of one item
  int count_bytes = 0;  // list: the size of its count (> 0); scalar: 0
  bool count_signed = false;
  std::string type;        // scalar: its type; list: the items' type
  std::string count_type;  // list: the count's type
};
struct PlyElement {
  long long count = 0;
  std::vector<PlyProperty> properties;
  std::string name;
  int line_no = 0;
};

// The list count stored at `p` (`bytes` bytes, the file's byte order); -1 if negative.
long long ReadPlyCount(const char* p, int bytes, bool big_endian, bool is_signed) {
  unsigned long long v = 0;
  for (int i = 0; i < bytes; ++i) {
    const auto byte = static_cast<unsigned char>(p[big_endian ? i : bytes - 1 - i]);
    v = (v << 8) | byte;
  }
  if (is_signed && bytes < 8 && (v >> (8 * bytes - 1)) != 0) return -1;
  return static_cast<long long>(v);
}

// The first byte of a PLY text line (its '\n' and a '\r' before it removed) that assimp would read
// otherwise than ppc's checks, or npos: a control byte other than a tab (assimp ends a line at '\r',
// '\f' and '\0' too: a vertex line "0999999999999999\r990 0" was two lines to it and one here, and
// it allocated 8 GB; found by fuzz/ply_mesh), or, where `text_only`, a byte outside printable ASCII.
size_t BadPlyLineByte(const std::string& line, bool text_only) {
  for (size_t i = 0; i < line.size(); ++i) {
    const auto ch = static_cast<unsigned char>(line[i]);
    if ((ch < 32 && ch != '\t') || ch == 127 || (text_only && ch > 127)) return i;
  }
  return std::string::npos;
}

// Whether `name` is a name as PLY writers give elements and properties: a letter or '_', then
// letters, digits, '_', '-' or '.', at most 64 characters. (assimp took an element name of 18 or
// more leading digits for a count and allocated 64 GB; found by fuzz/ply_mesh.)
constexpr const char* kPlyNameRule = "a NAME of letters, digits, '_', '-' and '.' that starts with a letter or '_'";
bool IsPlyName(const std::string& name) {
  const auto inner = [](unsigned char ch) { return std::isalnum(ch) || ch == '_' || ch == '-' || ch == '.'; };
  return !name.empty() && name.size() <= 64 && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
         std::all_of(name.begin(), name.end(), inner);
}

[[noreturn]] void PlyHeaderError(const std::string& path, int line_no, const std::string& problem) {
  throw IoError("mesh " + path + ": PLY header line " + std::to_string(line_no) + ": " + problem);
}

// The count of "element NAME COUNT": a non-negative integer up to kMaxPlyElements. (assimp allocated
// without end on "element vertex uchar", found by fuzz/ply_mesh.)
long long PlyElementCount(const std::string& path, int line_no, const std::string& name, const std::string& text) {
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos)
    PlyHeaderError(path, line_no, "element '" + name + "' has count '" + text + "'; expected a non-negative integer");
  const long long count = std::stoll(text);
  if (count > kMaxPlyElements) {
    PlyHeaderError(path, line_no,
                   "element '" + name + "' declares " + text + " entries, more than ppc reads (at most " +
                       std::to_string(kMaxPlyElements) + ")");
  }
  return count;
}

}  // namespace

void CheckPlyComplete(const std::string& path) {
  const std::string file = ReadFile(path);
  const auto fail = [&path](const std::string& what) { throw IoError("mesh " + path + ": " + what); };
  // assimp takes a .ply file, or one starting with "ply" in any case, for a PLY, and loops forever on
  // a header such as "plY" with no end_header (fuzz/ply_mesh).
  std::string ext = std::filesystem::path(path).extension().string(), magic = file.substr(0, 3);
  for (std::string* s : {&ext, &magic}) {
    std::transform(s->begin(), s->end(), s->begin(), [](unsigned char ch) { return std::tolower(ch); });
  }
  if (ext != ".ply" && magic != "ply") return;
  if (file.rfind("ply\n", 0) != 0 && file.rfind("ply\r\n", 0) != 0) fail("not a PLY file: the first line is not 'ply'");
  bool binary = false, big_endian = false, ended = false, seen_format = false;
  std::vector<PlyElement> elements;
  size_t pos = 0;
  for (int line_no = 1; pos < file.size() && !ended; ++line_no) {
    const size_t eol = file.find('\n', pos);
    if (eol == std::string::npos) break;
    std::string text = file.substr(pos, eol - pos);
    if (!text.empty() && text.back() == '\r') text.pop_back();
    // Comments may hold any text (UTF-8 too), other lines printable ASCII; no control bytes anywhere.
    const bool comment = text.rfind("comment", 0) == 0 || text.rfind("obj_info", 0) == 0;
    if (const size_t bad = BadPlyLineByte(text, !comment); bad != std::string::npos)
      PlyHeaderError(path, line_no,
                     fmt::format("byte 0x{:02x} at column {}: header lines are printable ASCII (comments any "
                                 "text) without control bytes",
                                 static_cast<unsigned char>(text[bad]), bad + 1));
    std::istringstream words(text);
    pos = eol + 1;
    std::string key, a, b, c, d, extra;
    words >> key >> a >> b >> c;
    if (key == "format") {
      if (a != "ascii" && a != "binary_little_endian" && a != "binary_big_endian")
        PlyHeaderError(path, line_no, "unknown format '" + a + "' (ascii, binary_little_endian or binary_big_endian)");
      if (b != "1.0" || !c.empty()) PlyHeaderError(path, line_no, "the format line is 'format TYPE 1.0'");
      // One format line: assimp freed memory it had not allocated on a second one (fuzz/ply_mesh).
      if (seen_format) PlyHeaderError(path, line_no, "a second format line");
      seen_format = true;
      binary = a != "ascii";
      big_endian = a == "binary_big_endian";
    } else if (key == "element") {
      // "element NAME COUNT", a name (IsPlyName), nothing after: assimp corrupted its heap on
      // element lines with control bytes in the name and more words (fuzz/ply_mesh).
      if (!IsPlyName(a) || !c.empty())
        PlyHeaderError(
            path, line_no,
            std::string("an element line is 'element NAME COUNT' with ") + kPlyNameRule + ", not '" + text + "'");
      elements.push_back({PlyElementCount(path, line_no, a, b), {}, a, line_no});
    } else if (key == "property") {
      const bool list = a == "list";
      if (elements.empty()) PlyHeaderError(path, line_no, "a property before any element");
      if (list ? !IsPlyIntegerType(b) || PlyTypeBytes(c) == 0 : PlyTypeBytes(a) == 0) {
        PlyHeaderError(path, line_no,
                       "unknown property type in '" + text +
                           "' (known: [u]char, [u]short, [u]int, float, double, [u]int8..32, float32/64; list "
                           "counts are integers)");
      }
      // "property TYPE NAME" or "property list COUNT TYPE NAME", a name (IsPlyName), nothing
      // after it: assimp misread the element of a property line with more words and bytes above 127
      // (and allocated 3.5 GB for it; fuzz/ply_mesh).
      const std::string& name = list ? (words >> d, d) : b;
      if (!IsPlyName(name) || (list ? !(words >> extra).fail() : !c.empty()))
        PlyHeaderError(path, line_no,
                       std::string("a property line is 'property TYPE NAME' or 'property list COUNT TYPE NAME' with ") +
                           kPlyNameRule + ", not '" + text + "'");
      PlyProperty property;
      property.bytes = PlyTypeBytes(list ? c : a);
      property.count_bytes = list ? PlyTypeBytes(b) : 0;
      property.count_signed = list && b[0] != 'u';
      property.type = list ? c : a;
      property.count_type = list ? b : "";
      elements.back().properties.push_back(property);
    } else if (key == "end_header") {
      // Exactly "end_header": assimp reads past one followed by other bytes.
      if (text != "end_header") PlyHeaderError(path, line_no, "bytes after end_header on its line");
      ended = true;
    } else if (line_no > 1 && key != "comment" && key != "obj_info" && !key.empty()) {
      // assimp takes some misspelt lines for others and then leaks or misreads (fuzz/ply_mesh).
      PlyHeaderError(
          path, line_no,
          "unknown keyword '" + key + "' (expected format, element, property, comment, obj_info or end_header)");
    }
  }
  if (!ended) fail("truncated PLY header (no end_header)");
  // assimp reads the data of the elements it knows only, and in a binary body does not step over
  // another's: the next element's list counts were read from its bytes (11 GB for an element
  // 'vetrtex'; found by fuzz/ply_mesh).
  for (const PlyElement& e : elements) {
    const bool known =
        e.name == "vertex" || e.name == "face" || e.name == "tristrips" || e.name == "edge" || e.name == "material";
    if (binary && !known)
      PlyHeaderError(path, e.line_no,
                     "element '" + e.name +
                         "': a binary PLY may hold vertex, face, tristrips, edge and material elements only (assimp "
                         "does not step over the data of others)");
  }
  if (!binary) {
    // Walks the body line by line, as PLY writers lay it out and assimp reads it: one element
    // instance per line, each scalar a value of its declared type, each list a count and that
    // many values, nothing more. assimp reserves a list before reading it (a 150-byte file with
    // the face line "3000000000 0 1 2" made it allocate 12 GB) and reads a word such as "0/0" as
    // two values, so that a later line's number became a list length (both found by fuzz/ply_mesh).
    const auto value_error = [](const std::string& w, const std::string& type) {
      return "'" + w.substr(0, 40) + (w.size() > 40 ? "..." : "") + "' is not a value of type " + type;
    };
    size_t at = pos;
    int line_no = 0;
    for (size_t e = 0; e < elements.size(); ++e) {
      for (long long i = 0; i < elements[e].count; ++i) {
        if (at >= file.size()) {
          fail("truncated PLY (" + std::to_string(file.size() - pos) + " body bytes; element " + std::to_string(e) +
               ", instance " + std::to_string(i) + ": the body ends before the values the header declares)");
        }
        std::vector<std::string> words;  // a blank line is an instance without values, as assimp reads it
        const size_t eol = std::min(file.find('\n', at), file.size());
        std::string text = file.substr(at, eol - at);
        if (!text.empty() && text.back() == '\r') text.pop_back();
        std::istringstream line(text);
        for (std::string w; line >> w;) words.push_back(w);
        at = eol + 1;
        ++line_no;
        const auto bad = [&](const std::string& what) {
          fail("PLY body line " + std::to_string(line_no) + " (element " + std::to_string(e) + ", instance " +
               std::to_string(i) + "): " + what);
        };
        if (const size_t c = BadPlyLineByte(text, true); c != std::string::npos)
          bad(fmt::format("byte 0x{:02x} at column {}: body lines are printable ASCII",
                          static_cast<unsigned char>(text[c]), c + 1));
        size_t w = 0;
        for (const PlyProperty& p : elements[e].properties) {
          if (w >= words.size()) bad("fewer values than the header declares");
          if (p.count_bytes == 0) {
            if (!FitsPlyType(words[w], p.type)) bad(value_error(words[w], p.type));
            ++w;
            continue;
          }
          const std::string& count = words[w++];
          if (count.empty() || count.size() > 18 || !std::all_of(count.begin(), count.end(), ::isdigit) ||
              !FitsPlyType(count, p.count_type))
            bad("a list length '" + count.substr(0, 40) + "' that is not a count of type " + p.count_type);
          const long long n = std::stoll(count);
          if (n > static_cast<long long>(words.size() - w))
            bad("truncated PLY list: a list of " + count + " values where the line has " +
                std::to_string(words.size() - w));
          for (long long k = 0; k < n; ++k, ++w)
            if (!FitsPlyType(words[w], p.type)) bad(value_error(words[w], p.type));
        }
        if (w < words.size()) bad("more values than the header declares");
      }
    }
    return;
  }
  // Walks the body: fixed-size elements at once, elements with lists instance by instance (each
  // instance takes at least one byte, so the walk ends within the file).
  const long long size = static_cast<long long>(file.size());
  long long at = static_cast<long long>(pos);
  const auto truncated = [&](size_t e) {
    fail("truncated PLY (" + std::to_string(size - static_cast<long long>(pos)) + " body bytes; element " +
         std::to_string(e) + " of the header does not fit)");
  };
  for (size_t e = 0; e < elements.size(); ++e) {
    const PlyElement& element = elements[e];
    if (element.count < 0) fail("PLY element " + std::to_string(e) + " has a negative count");
    bool has_list = false;
    long long stride = 0;
    for (const PlyProperty& p : element.properties) {
      has_list = has_list || p.count_bytes > 0;
      stride += p.count_bytes > 0 ? p.count_bytes : p.bytes;
    }
    if (!has_list) {
      if (stride > 0 && element.count > (size - at) / stride) truncated(e);
      at += stride * element.count;
      continue;
    }
    for (long long i = 0; i < element.count; ++i) {
      for (const PlyProperty& p : element.properties) {
        if (p.count_bytes == 0) {
          if (size - at < p.bytes) truncated(e);
          at += p.bytes;
          continue;
        }
        if (size - at < p.count_bytes) truncated(e);
        const long long n = ReadPlyCount(file.data() + at, p.count_bytes, big_endian, p.count_signed);
        if (n < 0)
          fail("PLY element " + std::to_string(e) + ", instance " + std::to_string(i) + ": a negative list length");
        at += p.count_bytes;
        if (n > (size - at) / p.bytes) truncated(e);
        at += n * p.bytes;
      }
    }
  }
}

}  // namespace ppc
