// Background images for synthetic observations (paper appendix: random Pascal VOC2012 photos).
// A source is either a photo collection — a VOCdevkit root, a VOC2012 root (JPEGImages/, optionally
// an image set ImageSets/Main/<name>.txt), or any folder of .jpg/.jpeg/.png files — or, without
// photos, a procedural generator of cluttered textures so the toolkit works with no download.
// A sample is a random photo, tiled if smaller than the frame, then randomly cropped to the frame.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/util/rng.h"

namespace ppc {

class BackgroundSource {
 public:
  // @param dir        photo folder (see above); empty for procedural backgrounds
  // @param image_set  VOC image-set name ("train", "trainval", ...) or a path to such a list (one
  //                   image id per line); empty for every image. Ignored for a plain photo folder.
  // IoError naming the folder if it holds no images or the image set is missing.
  explicit BackgroundSource(const std::string& dir = "", const std::string& image_set = "");

  // A width x height CV_8UC3 RGB background drawn with `rng` (deterministic in the rng state).
  cv::Mat Sample(Rng& rng, int width, int height) const;

  bool procedural() const { return paths_.empty(); }
  const std::vector<std::string>& paths() const { return paths_; }
  // "procedural" or "<N> photos in <dir>", for logs.
  std::string Describe() const;

 private:
  std::string dir_;
  std::vector<std::string> paths_;  // sorted, so a seed picks the same photo on every machine
};

// `image` tiled (repeated) until it covers width x height, then a random width x height crop.
cv::Mat TileAndCrop(const cv::Mat& image, Rng& rng, int width, int height);

// A cluttered procedural texture: a random two-colour gradient overlaid with random rectangles,
// rotated boxes, ellipses, lines, polygons and blurred colour-noise patches in many colours.
cv::Mat ProceduralBackground(Rng& rng, int width, int height);

}  // namespace ppc
