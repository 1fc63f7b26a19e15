// ppc_datagen_contact_sheet: a grid of frames from HDF5 shards, for looking at generated data.
// Each tile shows a frame with the target's visible-mask outline (green) and a border: orange for
// frames with occluders, grey without. Usage:
//   ppc_datagen_contact_sheet --shards OUT/obj_000001 [--shards OUT/obj_000002 ...] --out sheet.png
//                             [--per-dir 6] [--cols 6] [--tile-width 320]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/cli/cli_app.h"
#include "core/io/image.h"
#include "core/io/shards/manifest.h"
#include "core/io/shards/shard_reader.h"

namespace {

cv::Mat Tile(const ppc::ShardSample& s, int tile_width) {
  cv::Mat rgb = s.rgb.clone();
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(s.mask_visib.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::drawContours(rgb, contours, -1, cv::Scalar(0, 255, 0), 2);
  const double scale = static_cast<double>(tile_width) / rgb.cols;
  cv::resize(rgb, rgb, cv::Size(), scale, scale, cv::INTER_AREA);
  const cv::Scalar border = s.occluder_ids.empty() ? cv::Scalar(128, 128, 128) : cv::Scalar(255, 140, 0);
  cv::copyMakeBorder(rgb, rgb, 4, 4, 4, 4, cv::BORDER_CONSTANT, border);
  const std::string label = "obj " + std::to_string(s.obj_id) + "  visib " + std::to_string(s.px_count_visib) + "/" +
                            std::to_string(s.px_count_all);
  cv::putText(rgb, label, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return rgb;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> dirs;
  std::string out;
  int per_dir = 6, cols = 6, tile_width = 320;
  CLI::App app{"contact sheet of ppc_datagen shards"};
  ppc::SetupCommonOptions(app, "ppc_datagen_contact_sheet");
  app.add_option("--shards", dirs, "shard folder(s) with manifest.json")->required();
  app.add_option("--out", out, "output PNG")->required();
  app.add_option("--per-dir", per_dir, "frames taken from each folder (first occluded and clean alternate)")
      ->check(ppc::IntInRange(1, 10000));
  app.add_option("--cols", cols, "tiles per row")->check(ppc::IntInRange(1, 1000));
  app.add_option("--tile-width", tile_width, "tile width, pixels")->check(ppc::IntInRange(16, 4096));
  return ppc::RunApp(app, "ppc_datagen_contact_sheet", argc, argv, [&] {
    std::vector<cv::Mat> tiles;
    for (const std::string& dir : dirs) {
      std::vector<ppc::ShardSample> occluded, clean;
      for (const std::string& path : ppc::ListCompleteShards(dir, ppc::BadShards::kWarn)) {
        const ppc::ShardReader reader(path);
        for (int i = 0; i < reader.size(); ++i) {
          auto& list = reader.ReadMeta(i).occluder_ids.empty() ? clean : occluded;
          if (static_cast<int>(list.size()) < per_dir) list.push_back(reader.Read(i));
        }
      }
      for (int i = 0; i < per_dir; ++i) {
        auto& list = (i % 2 == 0 ? occluded : clean);
        auto& other = (i % 2 == 0 ? clean : occluded);
        const size_t k = static_cast<size_t>(i / 2);
        if (k < list.size())
          tiles.push_back(Tile(list[k], tile_width));
        else if (k < other.size())
          tiles.push_back(Tile(other[other.size() - 1 - k], tile_width));
      }
    }
    if (tiles.empty()) throw std::runtime_error("no frames in the given shard folders");
    const int rows = (static_cast<int>(tiles.size()) + cols - 1) / cols;
    cv::Mat sheet(rows * tiles[0].rows, cols * tiles[0].cols, CV_8UC3, cv::Scalar(20, 20, 20));
    for (size_t i = 0; i < tiles.size(); ++i) {
      tiles[i].copyTo(
          sheet(cv::Rect((i % cols) * tiles[0].cols, (i / cols) * tiles[0].rows, tiles[0].cols, tiles[0].rows)));
    }
    ppc::WriteImage(sheet, out);
    std::printf("ppc_datagen_contact_sheet: %zu frames -> %s\n", tiles.size(), out.c_str());
  });
}
