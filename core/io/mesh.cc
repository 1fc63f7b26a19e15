#include "core/io/mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "core/util/errors.h"
#include "core/util/fs.h"

namespace ppc {

double Mesh::ComputeDiameter() const {
  const int n = NumVertices();
  const int step = std::max(1, n / 5000);
  double best = 0.0;
  for (int i = 0; i < n; i += step) {
    for (int j = i + 1; j < n; ++j) {
      best = std::max(best, static_cast<double>((vertices.col(i) - vertices.col(j)).squaredNorm()));
    }
  }
  return std::sqrt(best);
}

void Mesh::ComputeNormals() {
  normals = Eigen::Matrix3Xf::Zero(3, vertices.cols());
  for (int f = 0; f < NumFaces(); ++f) {
    const Eigen::Vector3f a = vertices.col(faces(0, f));
    const Eigen::Vector3f b = vertices.col(faces(1, f));
    const Eigen::Vector3f c = vertices.col(faces(2, f));
    const Eigen::Vector3f n = (b - a).cross(c - a);  // |n| = 2 area: area weighting
    for (int k = 0; k < 3; ++k) normals.col(faces(k, f)) += n;
  }
  for (int i = 0; i < normals.cols(); ++i) {
    const float len = normals.col(i).norm();
    normals.col(i) = len > 0 ? Eigen::Vector3f(normals.col(i) / len) : Eigen::Vector3f(0, 0, 1);
  }
}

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

// Assimp loops forever, aborts, reads out of bounds or allocates what a header claims on some
// truncated or malformed PLY files (several found by fuzz/ply_mesh), so before assimp sees a PLY:
// the header must be complete and well formed (known format, keywords and property types, counts
// that are non-negative integers up to kMaxPlyElements), a binary body must hold every element and
// list it declares, and an ASCII body at least one character and a separator per declared value.
// A .ply file that does not start with the line "ply" is refused. Non-PLY files pass through.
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
      // "element NAME COUNT", a printable ASCII name, nothing after: assimp corrupted its heap on
      // element lines with control bytes in the name and more words (fuzz/ply_mesh).
      const bool printable =
          !a.empty() && std::all_of(a.begin(), a.end(), [](unsigned char ch) { return ch > 32 && ch < 127; });
      if (!printable || !c.empty())
        PlyHeaderError(path, line_no,
                       "an element line is 'element NAME COUNT' with a printable ASCII name, not '" + text + "'");
      elements.push_back({PlyElementCount(path, line_no, a, b), {}});
    } else if (key == "property") {
      const bool list = a == "list";
      if (elements.empty()) PlyHeaderError(path, line_no, "a property before any element");
      if (list ? !IsPlyIntegerType(b) || PlyTypeBytes(c) == 0 : PlyTypeBytes(a) == 0) {
        PlyHeaderError(path, line_no,
                       "unknown property type in '" + text +
                           "' (known: [u]char, [u]short, [u]int, float, double, [u]int8..32, float32/64; list "
                           "counts are integers)");
      }
      // "property TYPE NAME" or "property list COUNT TYPE NAME", a printable ASCII name, nothing
      // after it: assimp misread the element of a property line with more words and bytes above 127
      // (and allocated 3.5 GB for it; fuzz/ply_mesh).
      const std::string& name = list ? (words >> d, d) : b;
      const bool printable =
          !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char ch) { return ch > 32 && ch < 127; });
      if (!printable || (list ? !(words >> extra).fail() : !c.empty()))
        PlyHeaderError(path, line_no,
                       "a property line is 'property TYPE NAME' or 'property list COUNT TYPE NAME' "
                       "with a printable ASCII name, not '" +
                           text + "'");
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
        std::istringstream line(file.substr(at, eol - at));
        for (std::string w; line >> w;) words.push_back(w);
        at = eol + 1;
        ++line_no;
        const auto bad = [&](const std::string& what) {
          fail("PLY body line " + std::to_string(line_no) + " (element " + std::to_string(e) + ", instance " +
               std::to_string(i) + "): " + what);
        };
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

}  // namespace

Mesh LoadMesh(const std::string& path, float scale) {
  if (!std::filesystem::exists(path)) {
    throw IoError("mesh " + path + " does not exist; is the dataset's models/ folder complete?");
  }
  CheckInputFile(path, "a mesh file (PLY or OBJ)");
  CheckPlyComplete(path);
  Assimp::Importer importer;
  // No JoinIdenticalVertices: BOP's PLY vertices are kept one-to-one so model points are exact.
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode || scene->mNumMeshes == 0) {
    throw IoError("cannot read mesh " + path + ": " + importer.GetErrorString() + "; is it a complete PLY/OBJ file?");
  }
  // Assimp's triangulation aborts the process (an ai_assert) on a face without indices, as a PLY
  // face line "0" or an ASCII PLY that ends before its faces gives (found by fuzz/): refuse those
  // first, then triangulate.
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces; ++f) {
      if (scene->mMeshes[m]->mFaces[f].mNumIndices == 0) {
        throw IoError("mesh " + path + ": face " + std::to_string(f) +
                      " has no vertex indices (a truncated or malformed face list?)");
      }
    }
  }
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_SortByPType);
  if (!scene || scene->mNumMeshes == 0) {
    throw IoError("cannot read mesh " + path + ": " + importer.GetErrorString());
  }
  Mesh mesh;
  size_t nv = 0, nf = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    nv += scene->mMeshes[m]->mNumVertices;
    for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces; ++f) {
      if (scene->mMeshes[m]->mFaces[f].mNumIndices == 3) ++nf;
    }
  }
  if (nf == 0) throw IoError("mesh " + path + " has no triangles");
  mesh.vertices.resize(3, nv);
  mesh.normals.resize(3, nv);
  mesh.colors.resize(3, nv);
  mesh.faces.resize(3, nf);
  bool all_normals = true;
  size_t vbase = 0, fi = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    all_normals = all_normals && am->HasNormals();
    for (unsigned i = 0; i < am->mNumVertices; ++i) {
      const aiVector3D& v = am->mVertices[i];
      mesh.vertices.col(vbase + i) << v.x * scale, v.y * scale, v.z * scale;
      if (am->HasNormals()) {
        mesh.normals.col(vbase + i) << am->mNormals[i].x, am->mNormals[i].y, am->mNormals[i].z;
      }
      if (am->HasVertexColors(0)) {
        const aiColor4D& c = am->mColors[0][i];
        mesh.colors.col(vbase + i) << c.r, c.g, c.b;
      } else {
        mesh.colors.col(vbase + i).setConstant(0.5f);
      }
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= am->mNumVertices) {
          throw IoError("mesh " + path + ": face " + std::to_string(f) + " indexes vertex " +
                        std::to_string(face.mIndices[k]) + " of " + std::to_string(am->mNumVertices));
        }
        mesh.faces(k, fi) = static_cast<int>(vbase + face.mIndices[k]);
      }
      ++fi;
    }
    vbase += am->mNumVertices;
  }
  if (!mesh.vertices.allFinite()) throw IoError("mesh " + path + " has non-finite vertices");
  if (!all_normals) mesh.ComputeNormals();
  return mesh;
}

void WritePly(const Mesh& mesh, const std::string& path) {
  std::ostringstream os;
  os << "ply\nformat binary_little_endian 1.0\nelement vertex " << mesh.NumVertices()
     << "\nproperty float x\nproperty float y\nproperty float z\n"
     << "property float nx\nproperty float ny\nproperty float nz\n"
     << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
     << "element face " << mesh.NumFaces() << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string bytes = os.str();
  auto put = [&bytes](const void* p, size_t n) { bytes.append(static_cast<const char*>(p), n); };
  // assimp's PLY reader (5.2) skips line ends after "end_header\n" even in binary files, so a first
  // vertex whose x starts with byte 0x0a or 0x0d shifts every record and the file fails to load
  // (about 1 in 400 generated meshes). Such a vertex swaps places with the first one that does not;
  // the faces follow. (Other bytes, spaces and tabs included, load as they are: tests/io/mesh_test.)
  const auto space_first = [&mesh](int i) {
    const auto b = static_cast<unsigned char>(*reinterpret_cast<const char*>(mesh.vertices.col(i).data()));
    return b == 0x0a || b == 0x0d;
  };
  int first = 0;
  while (first < mesh.NumVertices() && space_first(first)) ++first;
  if (first == mesh.NumVertices() && first > 0)
    throw IoError(path + ": every vertex's x begins with byte 0x0a or 0x0d; no vertex order that PLY readers parse");
  const auto order = [first](int i) { return i == 0 ? first : i == first ? 0 : i; };  // a swap: its own inverse
  for (int k = 0; k < mesh.NumVertices(); ++k) {
    const int i = order(k);
    put(mesh.vertices.col(i).data(), 12);
    put(mesh.normals.col(i).data(), 12);
    for (int c = 0; c < 3; ++c) {
      const auto u = static_cast<unsigned char>(std::clamp(mesh.colors(c, i), 0.f, 1.f) * 255.f + 0.5f);
      put(&u, 1);
    }
  }
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    const unsigned char three = 3;
    put(&three, 1);
    for (int c = 0; c < 3; ++c) {
      const int32_t v = order(mesh.faces(c, f));
      put(&v, 4);
    }
  }
  WriteFileAtomic(path, bytes);
}

}  // namespace ppc
