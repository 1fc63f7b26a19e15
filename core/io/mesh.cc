#include "core/io/mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <assimp/Importer.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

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

[[noreturn]] void PlyHeaderError(const std::string& path, int line_no, const std::string& problem) {
  throw IoError("mesh " + path + ": PLY header line " + std::to_string(line_no) + ": " + problem);
}

// The count of "element NAME COUNT": a non-negative integer up to kMaxPlyElements.
long long PlyElementCount(const std::string& path, int line_no, const std::string& name, const std::string& text) {
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos)
    PlyHeaderError(path, line_no, "element '" + name + "' has count '" + text + "'; expected a non-negative integer");
  const long long count = std::stoll(text);
  if (count > kMaxPlyElements) {
    PlyHeaderError(path, line_no, "element '" + name + "' declares " + text + " entries, more than ppc reads (at most " +
                                      std::to_string(kMaxPlyElements) + ")");
  }
  return count;
}

// Assimp loops forever, crashes or allocates what a header claims on some malformed PLY files, so
// a PLY's header must be well formed (known format and types, counts that are non-negative
// integers up to kMaxPlyElements) and its body at least as long as the header's fixed-size part
// (lists counted as empty) before assimp sees it. Non-PLY files pass through.
void CheckPlyComplete(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line)) return;
  std::string magic = line.substr(0, 3), ext = std::filesystem::path(path).extension().string();
  for (std::string* t : {&magic, &ext})
    for (char& ch : *t) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  // assimp takes a .ply file, or one starting with "ply" in any case, for a PLY, and loops forever on
  // a header such as "plY" with no end_header (found by fuzz/ply_mesh): such a file is refused.
  if (ext != ".ply" && magic != "ply") return;
  if (line != "ply") throw IoError("mesh " + path + ": not a PLY file: the first line is not 'ply'");
  bool binary = false, ended = false, elements = false;
  long long min_body = 0, values = 0, count = 0;
  for (int line_no = 2; !ended && std::getline(in, line); ++line_no) {
    if (in.eof()) break;  // a last line without its newline: the header was cut
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key, a, b, c;
    words >> key >> a >> b >> c;
    if (key == "format") {
      if (a != "ascii" && a != "binary_little_endian" && a != "binary_big_endian")
        PlyHeaderError(path, line_no, "unknown format '" + a + "' (ascii, binary_little_endian or binary_big_endian)");
      binary = a != "ascii";
    } else if (key == "element") {
      count = PlyElementCount(path, line_no, a, b);
      elements = true;
    } else if (key == "property") {
      if (!elements) PlyHeaderError(path, line_no, "a property before any element");
      const std::string type = a == "list" ? c : a;
      if (PlyTypeBytes(type) == 0 || (a == "list" && PlyTypeBytes(b) == 0))
        PlyHeaderError(path, line_no, "unknown property type in '" + line + "'");
      min_body += count * (a == "list" ? PlyTypeBytes(b) : PlyTypeBytes(a));
      values += count;
    } else if (key == "end_header") {
      ended = true;
    } else if (key != "comment" && key != "obj_info" && !key.empty()) {
      PlyHeaderError(path, line_no, "unknown keyword '" + key + "'");
    }
    if (line_no > 10000) break;
  }
  if (!ended) throw IoError("mesh " + path + ": truncated PLY header (no end_header)");
  const long long header = static_cast<long long>(in.tellg());
  const long long size = static_cast<long long>(std::filesystem::file_size(path));
  if (!binary) min_body = std::max(0LL, 2 * values - 1);  // each value a character and a separator
  if (size - header < min_body) {
    throw IoError("mesh " + path + ": truncated PLY (" + std::to_string(size - header) +
                  " body bytes, the header needs at least " + std::to_string(min_body) + ")");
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
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || scene->mNumMeshes == 0) {
    throw IoError("cannot read mesh " + path + ": " + importer.GetErrorString() +
                  "; is it a complete PLY/OBJ file?");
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
