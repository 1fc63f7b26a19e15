#include "tests/robustness/robustness_support.h"

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>

#include "core/cli/cli_app.h"
#include "core/io/bop/camera.h"
#include "core/io/bop/dataset.h"
#include "core/io/bop/models_info.h"
#include "core/io/bop/scene.h"
#include "core/io/image.h"
#include "core/io/mesh.h"
#include "core/util/fs.h"
#include "tests/support/synthetic_bop.h"

namespace ppc::testing {

int CheckCatalogue(const std::vector<BadInput>& cases) {
  for (const BadInput& c : cases) {
    DYNAMIC_SECTION(c.name) {
      std::string message;
      int code = 0;
      try {
        c.run();
      } catch (const std::exception& e) {
        message = e.what();
        code = ExitCodeOf(e);
      }
      INFO("message: " << message);
      REQUIRE_FALSE(message.empty());  // it threw
      CHECK(code == c.exit_code);
      for (const std::string& w : c.words) CHECK_THAT(message, Catch::Contains(w));
    }
  }
  return static_cast<int>(cases.size());
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  REQUIRE(out.good());
}

void MakeTinyDataset(const std::string& root, int images) {
  SyntheticBop bop(root);
  ObjectInfo info;
  info.diameter_mm = 141.4;
  info.size_mm = Eigen::Vector3d(100, 100, 100);
  bop.AddObject(1, CornerTetrahedron(), info);
  bop.AddObject(2, CornerTetrahedron(), info);  // object 2: in models_info.json, without instances in the split
  DatasetCamera camera;
  camera.k = Intrinsics{572.4, 573.6, 325.3, 242.0};
  camera.width = 640, camera.height = 480;
  bop.SetCamera(camera);
  GtInfo gt_info;
  gt_info.bbox_obj = gt_info.bbox_visib = {300, 220, 60, 60};
  gt_info.px_count_all = gt_info.px_count_valid = gt_info.px_count_visib = 1800;
  gt_info.visib_fract = 1.0;
  for (int im = 0; im < images; ++im) {
    SyntheticImage image(camera.k, {GtInstance{1, Rigid3d(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 800))}},
                         BlackImage());
    image.gt_info = {gt_info};
    image.masks_visib = {cv::Mat(480, 640, CV_8UC1, cv::Scalar::all(0))};
    bop.AddImage("test", 1, im, image);
  }
  bop.Write();
}

ExeRun RunExe(const std::string& exe, const std::string& args, const std::string& dir) {
  const char* bin = std::getenv("PPC_BINARY_DIR");
  const std::string path = std::string(bin ? bin : ".") + "/" + exe;
  const std::string out = dir + "/.run.out", err = dir + "/.run.err";
  const std::string command = "cd '" + dir + "' && '" + path + "' " + args + " > '" + out + "' 2> '" + err + "'";
  const int status = std::system(command.c_str());
  ExeRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(out);
  r.err = ReadFile(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace ppc::testing
