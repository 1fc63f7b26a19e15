#include "core/io/bop/frame_images.h"

#include <filesystem>
#include <set>

#include "core/io/bop/bop_json.h"
#include "core/io/image.h"
#include "core/util/errors.h"

namespace ppc {

std::optional<cv::Size> DatasetImageSize(const std::string& root) {
  const std::string path = root + "/camera.json";
  if (!std::filesystem::exists(path)) return std::nullopt;
  const nlohmann::json j = bop_internal::ReadJsonFile(path, "");
  if (!j.is_object() || !j.contains("width") || !j.contains("height")) return std::nullopt;
  const int width = bop_internal::GetInt(j, "width", path, "");
  const int height = bop_internal::GetInt(j, "height", path, "");
  if (width <= 0 || width > kMaxImageSide) bop_internal::ThrowFieldError(path, "", "width", "must be in [1, 32768] px");
  if (height <= 0 || height > kMaxImageSide)
    bop_internal::ThrowFieldError(path, "", "height", "must be in [1, 32768] px");
  return cv::Size(width, height);
}

const CameraInfo& FrameCamera(const Scene& scene, const std::string& scene_dir, int im_id) {
  const auto it = scene.camera.find(im_id);
  if (it == scene.camera.end()) {
    throw IoError(scene_dir + "/scene_camera.json: scene " + std::to_string(scene.scene_id) + " has no image " +
                  std::to_string(im_id) + " (no camera for it; is the image id right and in this split?)");
  }
  return it->second;
}

void CheckEstimatesInSplit(const BopDataset& dataset,
                           const std::string& split,
                           const std::vector<PoseEstimate>& estimates,
                           const std::string& csv_path) {
  const std::vector<int> scene_ids = dataset.SceneIds(split);
  const std::set<int> scenes(scene_ids.begin(), scene_ids.end());
  for (const PoseEstimate& e : estimates) {
    const std::string row = csv_path + ": line " + std::to_string(e.line_no) + " (scene " + std::to_string(e.scene_id) +
                            ", image " + std::to_string(e.im_id) + ", object " + std::to_string(e.obj_id) + "): ";
    if (!scenes.count(e.scene_id)) {
      throw IoError(row + "split '" + split + "' has no scene " + std::to_string(e.scene_id) + " (no folder " +
                    dataset.SceneDir(split, e.scene_id) + "); are --split and the proposals of one dataset?");
    }
    const Scene& scene = dataset.LoadScene(split, e.scene_id);
    if (!scene.camera.count(e.im_id)) {
      throw IoError(row + "scene " + std::to_string(e.scene_id) + " of split '" + split + "' has no image " +
                    std::to_string(e.im_id) + " (" + dataset.SceneDir(split, e.scene_id) +
                    "/scene_camera.json has no entry for it)");
    }
  }
}

namespace {

void CheckFrameSize(cv::Size size,
                    const std::string& path,
                    const Intrinsics& k,
                    const std::optional<cv::Size>& expected) {
  if (expected && size != *expected) {
    throw IoError(path + ": image is " + std::to_string(size.width) + " x " + std::to_string(size.height) +
                  " px, expected " + std::to_string(expected->width) + " x " + std::to_string(expected->height) +
                  " (the width and height of the dataset's camera.json)");
  }
  if (!(k.cx >= 0 && k.cx < size.width && k.cy >= 0 && k.cy < size.height)) {
    throw IoError(path + ": image is " + std::to_string(size.width) + " x " + std::to_string(size.height) +
                  " px, but scene_camera's cam_K puts the principal point at (" + std::to_string(k.cx) + ", " +
                  std::to_string(k.cy) + "), outside it; expected about " + std::to_string(int(2 * k.cx + 0.5)) +
                  " x " + std::to_string(int(2 * k.cy + 0.5)) + " px (is it the image of this camera?)");
  }
}

}  // namespace

cv::Mat ReadFrameRgb(const std::string& path, const Intrinsics& k, const std::optional<cv::Size>& expected) {
  const cv::Mat rgb = ReadImageRgb(path);
  CheckFrameSize(rgb.size(), path, k, expected);
  return rgb;
}

void CheckFrameFiles(const std::string& rgb_path,
                     const std::vector<std::string>& mask_paths,
                     const Intrinsics& k,
                     const std::optional<cv::Size>& expected) {
  const cv::Size size = ReadImageFileSize(rgb_path);
  CheckFrameSize(size, rgb_path, k, expected);
  for (const std::string& mask : mask_paths) {
    const cv::Size mask_size = ReadImageFileSize(mask);
    if (mask_size != size) {
      throw IoError(mask + ": image is " + std::to_string(mask_size.width) + " x " + std::to_string(mask_size.height) +
                    " px, expected " + std::to_string(size.width) + " x " + std::to_string(size.height) +
                    " (the size of its image " + rgb_path + ")");
    }
  }
}

cv::Mat ReadFrameMask(const std::string& path, cv::Size image_size, const std::string& image_path) {
  const cv::Mat mask = ReadImageGray(path);
  CheckImageSize(mask, image_size, path, "the size of its image " + image_path);
  return mask;
}

}  // namespace ppc
