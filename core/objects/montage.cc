#include "core/objects/montage.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/objects/measure.h"
#include "core/render/renderer.h"
#include "core/util/check.h"
#include "core/util/rng.h"

namespace ppc::objects {

void MontageOptions::Check() const {
  PPC_CHECK_MSG(cell_px >= 32 && cell_px <= 1024, "--cell must be in [32, 1024], got " << cell_px);
  PPC_CHECK_MSG(cols >= 1, "--cols must be at least 1, got " << cols);
  PPC_CHECK_MSG(poses >= 1, "--poses must be at least 1, got " << poses);
}

cv::Mat RenderMontage(const std::vector<Mesh>& meshes,
                      const std::vector<std::string>& labels,
                      const MontageOptions& options) {
  options.Check();
  PPC_CHECK_EQ(meshes.size(), labels.size());
  PPC_CHECK(!meshes.empty());
  RendererOptions ro;
  ro.max_width = ro.max_height = options.cell_px;
  Renderer renderer(ro);
  const int cells = static_cast<int>(meshes.size()) * options.poses;
  const int cols = std::min(options.cols, cells), rows = (cells + cols - 1) / cols;
  cv::Mat sheet(rows * options.cell_px, cols * options.cell_px, CV_8UC3, cv::Scalar(90, 90, 90));
  Rng rng(DeriveSeed(options.seed, HashString("montage")));
  const double f = 2.0 * options.cell_px;
  for (size_t m = 0; m < meshes.size(); ++m) {
    const int id = renderer.AddMesh(meshes[m]);
    const double diameter = FastDiameter(meshes[m]);
    const Eigen::Vector3d centre =
        0.5 * (meshes[m].vertices.rowwise().minCoeff() + meshes[m].vertices.rowwise().maxCoeff()).cast<double>();
    for (int p = 0; p < options.poses; ++p) {
      Eigen::Matrix3d r =
          (Eigen::AngleAxisd(2.1, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()))
              .toRotationMatrix();
      if (p > 0) {
        r = Eigen::Quaterniond(Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1))
                .normalized()
                .toRotationMatrix();
      }
      // The diameter spans ~85 % of the cell at this distance.
      const double z = f * diameter / (0.85 * options.cell_px);
      RenderRequest req;
      req.items.push_back({id, Rigid3d(r, Eigen::Vector3d(0, 0, z) - r * centre), 1});
      req.k = {f, f, (options.cell_px - 1) / 2.0, (options.cell_px - 1) / 2.0};
      req.width = req.height = options.cell_px;
      req.near_mm = static_cast<float>(std::max(1.0, z - diameter));
      req.far_mm = static_cast<float>(z + diameter);
      req.shading = Shading::kPhong;
      req.phong.light_in_cam = Eigen::Vector3f(-0.5f, -1.0f, 0.0f) * static_cast<float>(z);
      req.phong.ambient = 0.45f;
      req.phong.diffuse = 0.6f;
      req.want_instance = true;
      const RenderOutput out = renderer.Render(req);
      const int cell = static_cast<int>(m) * options.poses + p;
      cv::Mat roi = sheet(
          cv::Rect((cell % cols) * options.cell_px, (cell / cols) * options.cell_px, options.cell_px, options.cell_px));
      out.rgb.copyTo(roi, out.instance > 0);
      if (p == 0)
        cv::putText(roi, labels[m], cv::Point(4, 14), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1,
                    cv::LINE_AA);
    }
  }
  return sheet;
}

}  // namespace ppc::objects
