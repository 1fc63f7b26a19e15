#include "tests/datagen/datagen_test_support.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/io/bop/models_info.h"
#include "core/io/mesh.h"
#include "core/util/fs.h"
#include "tests/support/synthetic_bop.h"

namespace ppc::testing {
namespace {

Mesh Box(float hx, float hy, float hz) {
  Mesh m;
  m.vertices.resize(3, 8);
  m.colors.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    m.vertices.col(i) << (i & 1 ? hx : -hx), (i & 2 ? hy : -hy), (i & 4 ? hz : -hz);
    m.colors.col(i) << (i & 1 ? 0.9f : 0.2f), (i & 2 ? 0.8f : 0.3f), (i & 4 ? 0.7f : 0.1f);
  }
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  m.faces.resize(3, 12);
  for (int i = 0; i < 12; ++i) m.faces.col(i) << f[i][0], f[i][1], f[i][2];
  return m;
}

// A convex surface of revolution about z: radius(z) from `profile` over `rings` rings, closed by caps.
template <class F>
Mesh Revolution(int sides, int rings, float half_height, F profile) {
  Mesh m;
  const int n = sides * rings + 2;
  m.vertices.resize(3, n);
  m.colors.resize(3, n);
  for (int j = 0; j < rings; ++j) {
    const float z = -half_height + 2 * half_height * (j + 0.5f) / rings;
    for (int i = 0; i < sides; ++i) {
      const float a = 2 * float(M_PI) * i / sides, r = profile(z);
      m.vertices.col(j * sides + i) << r * std::cos(a), r * std::sin(a), z;
      m.colors.col(j * sides + i) << 0.5f + 0.5f * std::cos(a), 0.5f + 0.4f * std::sin(a), 0.3f + 0.6f * (j % 2);
    }
  }
  m.vertices.col(n - 2) << 0, 0, -half_height;
  m.vertices.col(n - 1) << 0, 0, half_height;
  m.colors.col(n - 2) << 0.1f, 0.9f, 0.2f;
  m.colors.col(n - 1) << 0.9f, 0.1f, 0.8f;
  std::vector<Eigen::Vector3i> faces;
  for (int j = 0; j + 1 < rings; ++j) {
    for (int i = 0; i < sides; ++i) {
      const int a = j * sides + i, b = j * sides + (i + 1) % sides, c = a + sides, d = b + sides;
      faces.emplace_back(a, b, d);
      faces.emplace_back(a, d, c);
    }
  }
  for (int i = 0; i < sides; ++i) {
    faces.emplace_back(n - 2, (i + 1) % sides, i);
    faces.emplace_back(n - 1, (rings - 1) * sides + i, (rings - 1) * sides + (i + 1) % sides);
  }
  m.faces.resize(3, faces.size());
  for (size_t i = 0; i < faces.size(); ++i) m.faces.col(i) = faces[i];
  return m;
}

}  // namespace

void WriteConvexModelSet(const std::string& root) {
  std::vector<Mesh> meshes;
  meshes.push_back(Box(40, 30, 25));
  meshes.push_back(Revolution(32, 16, 45, [](float z) { return std::sqrt(std::max(0.f, 45 * 45 - z * z)) + 1.0f; }));
  meshes.push_back(Revolution(12, 2, 45, [](float) { return 30.0f; }));
  SyntheticBop bop(root);
  for (size_t i = 0; i < meshes.size(); ++i) {
    Mesh& m = meshes[i];
    m.ComputeNormals();
    ObjectInfo o;
    const Eigen::Vector3f lo = m.vertices.rowwise().minCoeff(), hi = m.vertices.rowwise().maxCoeff();
    o.min_mm = lo.cast<double>();
    o.size_mm = (hi - lo).cast<double>();
    bop.AddObject(static_cast<int>(i) + 1, m, o);
  }
  bop.Write();
}

std::string WriteConfig(const std::string& path, const std::string& yaml) {
  WriteFileAtomic(path, yaml);
  return path;
}

int RunDatagenExe(const std::string& args, const std::string& env) {
  const char* bin = std::getenv("PPC_BINARY_DIR");
  const std::string exe = std::string(bin ? bin : ".") + "/datagen/ppc_datagen";
  const int status = std::system((env + " " + exe + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::map<std::string, std::string> ReadTree(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[std::filesystem::relative(e.path(), dir).string()] = ReadFile(e.path().string());
  }
  return files;
}

}  // namespace ppc::testing
