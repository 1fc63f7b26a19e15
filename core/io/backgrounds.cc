#include "core/io/backgrounds.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "core/io/image.h"
#include "core/util/check.h"
#include "core/util/errors.h"

namespace ppc {
namespace fs = std::filesystem;
namespace {

bool IsImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png";
}

std::vector<std::string> ListImages(const fs::path& dir) {
  std::vector<std::string> paths;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && IsImageFile(entry.path())) paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::vector<std::string> ReadImageSet(const fs::path& voc_root, const std::string& image_set) {
  fs::path list = image_set;
  if (!fs::exists(list)) list = voc_root / "ImageSets" / "Main" / (image_set + ".txt");
  std::ifstream in(list);
  if (!in) {
    throw IoError("background image set '" + image_set + "' not found (tried " + image_set + " and " + list.string() +
                  "); is --backgrounds a VOC2012 root?");
  }
  std::vector<std::string> paths;
  for (std::string id; in >> id;) {
    paths.push_back((voc_root / "JPEGImages" / (id + ".jpg")).string());
    if (in.peek() != '\n') in.ignore(1 << 20, '\n');  // "<id> <label>" lists: keep the id
  }
  std::sort(paths.begin(), paths.end());
  paths.erase(std::unique(paths.begin(), paths.end()), paths.end());
  return paths;
}

// A per-image palette of a few colours, so a background looks like one scene rather than a rainbow.
using Palette = std::vector<cv::Vec3d>;

Palette RandomPalette(Rng& rng) {
  Palette palette(UniformInt(rng, 3, 6));
  for (auto& c : palette) c = cv::Vec3d(Uniform(rng, 0, 255), Uniform(rng, 0, 255), Uniform(rng, 0, 255));
  return palette;
}

cv::Scalar RandomColor(Rng& rng, const Palette& palette) {
  const cv::Vec3d& c = palette[UniformInt(rng, 0, static_cast<int>(palette.size()) - 1)];
  const double shade = Uniform(rng, 0.5, 1.2);
  return cv::Scalar(std::clamp(c[0] * shade + Normal(rng, 0, 20), 0.0, 255.0),
                    std::clamp(c[1] * shade + Normal(rng, 0, 20), 0.0, 255.0),
                    std::clamp(c[2] * shade + Normal(rng, 0, 20), 0.0, 255.0));
}

cv::Mat Gradient(Rng& rng, int width, int height) {
  const cv::Vec3d a(Uniform(rng, 0, 255), Uniform(rng, 0, 255), Uniform(rng, 0, 255));
  const cv::Vec3d b(Uniform(rng, 0, 255), Uniform(rng, 0, 255), Uniform(rng, 0, 255));
  const double angle = Uniform(rng, 0, 2 * M_PI), c = std::cos(angle), s = std::sin(angle);
  const double span = std::abs(c) * width + std::abs(s) * height;
  cv::Mat image(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double w = std::clamp(((x - width / 2.0) * c + (y - height / 2.0) * s) / span + 0.5, 0.0, 1.0);
      const cv::Vec3d v = a * (1 - w) + b * w;
      image.at<cv::Vec3b>(y, x) =
          cv::Vec3b(cv::saturate_cast<uchar>(v[0]), cv::saturate_cast<uchar>(v[1]), cv::saturate_cast<uchar>(v[2]));
    }
  }
  return image;
}

// A patch of smooth colour noise (coarse random grid, cubic upsampling) pasted at a random place.
void NoisePatch(Rng& rng, cv::Mat* image) {
  const int w = UniformInt(rng, image->cols / 8, image->cols / 2),
            h = UniformInt(rng, image->rows / 8, image->rows / 2);
  cv::Mat coarse(UniformInt(rng, 3, 12), UniformInt(rng, 3, 12), CV_8UC3);
  for (int i = 0; i < coarse.rows * coarse.cols * 3; ++i) coarse.data[i] = static_cast<uchar>(UniformInt(rng, 0, 255));
  cv::Mat patch;
  cv::resize(coarse, patch, cv::Size(w, h), 0, 0, cv::INTER_CUBIC);
  const int x = UniformInt(rng, 0, image->cols - w), y = UniformInt(rng, 0, image->rows - h);
  cv::Mat roi = (*image)(cv::Rect(x, y, w, h));
  cv::addWeighted(roi, 0.3, patch, 0.7, 0.0, roi);
}

void RandomShape(Rng& rng, const Palette& palette, cv::Mat* image) {
  const int w = image->cols, h = image->rows, extent = std::max(w, h);
  const cv::Point c(UniformInt(rng, 0, w - 1), UniformInt(rng, 0, h - 1));
  const cv::Scalar color = RandomColor(rng, palette);
  switch (UniformInt(rng, 0, 4)) {
    case 0: {  // axis-aligned rectangle, filled or outlined
      const cv::Point d(UniformInt(rng, 4, extent / 4), UniformInt(rng, 4, extent / 4));
      cv::rectangle(*image, c - d, c + d, color, Bernoulli(rng, 0.7) ? cv::FILLED : UniformInt(rng, 1, 6));
      break;
    }
    case 1: {  // rotated box
      const cv::RotatedRect box(c, cv::Size2f(Uniform(rng, 5, extent / 3.0), Uniform(rng, 5, extent / 3.0)),
                                static_cast<float>(Uniform(rng, 0, 180)));
      cv::Point2f p[4];
      box.points(p);
      const std::vector<cv::Point> pts(p, p + 4);
      cv::fillConvexPoly(*image, pts, color, cv::LINE_AA);
      break;
    }
    case 2:
      cv::ellipse(*image, c, cv::Size(UniformInt(rng, 3, extent / 6), UniformInt(rng, 3, extent / 6)),
                  Uniform(rng, 0, 180), 0, 360, color, Bernoulli(rng, 0.7) ? cv::FILLED : UniformInt(rng, 1, 5),
                  cv::LINE_AA);
      break;
    case 3:
      cv::line(*image, c, cv::Point(UniformInt(rng, 0, w - 1), UniformInt(rng, 0, h - 1)), color, UniformInt(rng, 1, 8),
               cv::LINE_AA);
      break;
    default: {  // polygon
      std::vector<cv::Point> pts;
      const int n = UniformInt(rng, 3, 7);
      for (int i = 0; i < n; ++i) {
        pts.emplace_back(c.x + UniformInt(rng, -extent / 8, extent / 8),
                         c.y + UniformInt(rng, -extent / 8, extent / 8));
      }
      cv::fillPoly(*image, std::vector<std::vector<cv::Point>>{pts}, color, cv::LINE_AA);
    }
  }
}

}  // namespace

BackgroundSource::BackgroundSource(const std::string& dir, const std::string& image_set) : dir_(dir) {
  if (dir.empty()) return;
  fs::path root = dir;
  if (!fs::is_directory(root)) {
    throw IoError("background folder " + dir + " does not exist; pass a VOCdevkit/VOC2012 root or a photo folder");
  }
  if (fs::is_directory(root / "VOC2012" / "JPEGImages")) root = root / "VOC2012";
  const bool voc = fs::is_directory(root / "JPEGImages");
  // An image set selects VOC images; a plain photo folder uses all its photos.
  paths_ = !image_set.empty() && voc ? ReadImageSet(root, image_set) : ListImages(voc ? root / "JPEGImages" : root);
  if (paths_.empty()) {
    throw IoError("no .jpg/.jpeg/.png images in background folder " + dir +
                  "; leave --backgrounds out for procedural backgrounds");
  }
}

std::string BackgroundSource::Describe() const {
  return procedural() ? std::string("procedural backgrounds")
                      : std::to_string(paths_.size()) + " background photos in " + dir_;
}

cv::Mat BackgroundSource::Sample(Rng& rng, int width, int height) const {
  PPC_CHECK(width > 0 && height > 0);
  if (procedural()) return ProceduralBackground(rng, width, height);
  const std::string& path = paths_[UniformInt(rng, 0, static_cast<int>(paths_.size()) - 1)];
  return TileAndCrop(ReadImageRgb(path), rng, width, height);
}

cv::Mat TileAndCrop(const cv::Mat& image, Rng& rng, int width, int height) {
  PPC_CHECK(!image.empty());
  const int nx = (width + image.cols - 1) / image.cols, ny = (height + image.rows - 1) / image.rows;
  cv::Mat tiled = (nx > 1 || ny > 1) ? cv::repeat(image, ny, nx) : image;
  const int x = UniformInt(rng, 0, tiled.cols - width), y = UniformInt(rng, 0, tiled.rows - height);
  return tiled(cv::Rect(x, y, width, height)).clone();
}

cv::Mat ProceduralBackground(Rng& rng, int width, int height) {
  PPC_CHECK(width > 0 && height > 0);
  cv::Mat image = Gradient(rng, width, height);
  const Palette palette = RandomPalette(rng);
  const int patches = UniformInt(rng, 1, 4), shapes = UniformInt(rng, 12, 40);
  for (int i = 0; i < patches; ++i) NoisePatch(rng, &image);
  for (int i = 0; i < shapes; ++i) {
    RandomShape(rng, palette, &image);
    if (i == shapes / 2) cv::GaussianBlur(image, image, cv::Size(0, 0), Uniform(rng, 1.0, 4.0));  // depth cue
  }
  cv::GaussianBlur(image, image, cv::Size(0, 0), Uniform(rng, 0.3, 1.2));
  return image;
}

}  // namespace ppc
