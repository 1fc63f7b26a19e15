// The images of one BOP frame, checked against what the annotations say about them: an rgb image
// of another size than the dataset's camera (or one that the principal point of scene_camera's
// cam_K falls outside of) and a mask_visib of another size than its image are errors naming the
// file and the expected size, never refined or trained on.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include <vector>

#include "core/io/bop/dataset.h"
#include "core/io/bop/results_csv.h"

namespace ppc {

// The image size <root>/camera.json gives ("width", "height"); none without the file or the fields.
// IoError naming the file and the field if they are there but not positive integers.
std::optional<cv::Size> DatasetImageSize(const std::string& root);

// The camera of image `im_id` of `scene` (read from `scene_dir`); IoError naming
// scene_dir/scene_camera.json, the scene and the image if it has none (the image is not in the split).
const CameraInfo& FrameCamera(const Scene& scene, const std::string& scene_dir, int im_id);

// IoError "CSV: line L (scene S, image I, object O): ..." naming the row of `estimates` (read from
// `csv_path`) whose frame is not in `split`: no such scene folder, or no camera for its image.
void CheckEstimatesInSplit(const BopDataset& dataset,
                           const std::string& split,
                           const std::vector<PoseEstimate>& estimates,
                           const std::string& csv_path);

// Reads the colour image at `path` (RGB) and checks it: its size must be `expected` (when given,
// from DatasetImageSize) and the principal point (cx, cy) of `k` must lie inside it. IoError
// "PATH: image is W x H px, expected EW x EH (...)" otherwise, or as ReadImageRgb.
cv::Mat ReadFrameRgb(const std::string& path, const Intrinsics& k, const std::optional<cv::Size>& expected);

// The same checks from the files' headers, without decoding (for checking a whole list up front):
// the rgb image at `rgb_path` against `k` and `expected`, and each of `mask_paths` against its size.
void CheckFrameFiles(const std::string& rgb_path,
                     const std::vector<std::string>& mask_paths,
                     const Intrinsics& k,
                     const std::optional<cv::Size>& expected);

// Reads the single-channel mask at `path` and checks that it has the size of its image `image_path`
// (`image_size`); IoError naming both files and the sizes otherwise.
cv::Mat ReadFrameMask(const std::string& path, cv::Size image_size, const std::string& image_path);

}  // namespace ppc
