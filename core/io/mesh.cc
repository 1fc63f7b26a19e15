#include "core/io/mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <assimp/Importer.hpp>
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
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32") return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

bool IsPlyIntegerType(const std::string& type) {
  return PlyTypeBytes(type) > 0 && type.find("float") == std::string::npos && type != "double";
}

struct PlyProperty {
  int bytes = 0;        // scalar: its size; list: the size of one item
  int count_bytes = 0;  // list: the size of its count (> 0); scalar: 0
  bool count_signed = false;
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

// Assimp loops forever, aborts or reads out of bounds on some truncated or malformed PLY files
// (several found by fuzz/ply_mesh), so before assimp sees a PLY: the header must be complete and
// name only known property types, and a binary body must hold every element and list it declares.
// A .ply file that does not start with the line "ply" is refused.
// Non-PLY files pass through.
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
  bool binary = false, big_endian = false, ended = false;
  std::vector<PlyElement> elements;
  size_t pos = 0;
  for (int line_no = 1; pos < file.size() && !ended; ++line_no) {
    const size_t eol = file.find('\n', pos);
    if (eol == std::string::npos) break;
    const std::string text = file.substr(pos, eol - pos);
    std::istringstream words(text);
    pos = eol + 1;
    std::string key, a, b, c;
    words >> key >> a >> b >> c;
    if (key == "format") {
      binary = a != "ascii";
      big_endian = a == "binary_big_endian";
    } else if (key == "element") {
      // assimp allocated without end on "element vertex uchar" (fuzz/ply_mesh): a count is digits.
      if (b.empty() || b.size() > 12 || b.find_first_not_of("0123456789") != std::string::npos) {
        fail("PLY header line " + std::to_string(line_no) + ": an element count that is not a non-negative integer");
      }
      elements.push_back({std::atoll(b.c_str()), {}});
    } else if (key == "property") {
      const bool list = a == "list";
      if (elements.empty()) fail("PLY header line " + std::to_string(line_no) + ": a property before any element");
      if (list ? !IsPlyIntegerType(b) || PlyTypeBytes(c) == 0 : PlyTypeBytes(a) == 0) {
        fail("PLY header line " + std::to_string(line_no) +
             ": a property of unknown type (known: [u]char, [u]short, [u]int, float, double, [u]int8..32, "
             "float32/64; list counts are integers)");
      }
      PlyProperty property;
      property.bytes = PlyTypeBytes(list ? c : a);
      property.count_bytes = list ? PlyTypeBytes(b) : 0;
      property.count_signed = list && b[0] != 'u';
      elements.back().properties.push_back(property);
    } else if (key == "end_header") {
      // Exactly "end_header": assimp reads past one followed by other bytes.
      if (text != "end_header" && text != "end_header\r") {
        fail("PLY header line " + std::to_string(line_no) + ": bytes after end_header on its line");
      }
      ended = true;
    } else if (line_no > 1 && key != "comment" && key != "obj_info" && !key.empty()) {
      // assimp takes some misspelt lines for others and then leaks or misreads (fuzz/ply_mesh).
      fail("PLY header line " + std::to_string(line_no) +
           ": unknown keyword (expected format, element, property, comment, obj_info or end_header)");
    }
  }
  if (!ended) fail("truncated PLY header (no end_header)");
  if (!binary) return;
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
        if (n < 0) fail("PLY element " + std::to_string(e) + ", instance " + std::to_string(i) + ": a negative list length");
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
  CheckPlyComplete(path);
  Assimp::Importer importer;
  // No JoinIdenticalVertices: BOP's PLY vertices are kept one-to-one so model points are exact.
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode || scene->mNumMeshes == 0) {
    throw IoError("cannot read mesh " + path + ": " + importer.GetErrorString() +
                  "; is it a complete PLY/OBJ file?");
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
  for (int i = 0; i < mesh.NumVertices(); ++i) {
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
    put(mesh.faces.col(f).data(), 12);
  }
  WriteFileAtomic(path, bytes);
}

}  // namespace ppc
