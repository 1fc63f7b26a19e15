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

#include "core/io/ply_check.h"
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
