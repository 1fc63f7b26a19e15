#include "datagen/bop_split_files.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "core/io/bop/dataset.h"
#include "core/io/image.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/logging.h"

namespace ppc {
namespace fs = std::filesystem;

SplitLayout Layout(const std::string& out) {
  fs::path p = fs::path(out).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // a trailing slash
  SplitLayout l;
  l.split_dir = p.string();
  l.split = p.filename().string();
  l.root = p.has_parent_path() ? p.parent_path().string() : ".";
  return l;
}

std::string BeginScene(const std::string& out, int scene_id) {
  const std::string prefix = ".tmp_" + SixDigits(scene_id) + "_";
  for (const auto& entry : fs::directory_iterator(out)) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(entry.path());
  }
  const std::string dir = out + "/" + prefix + std::to_string(::getpid());
  for (const char* sub : {"rgb", "depth", "mask", "mask_visib"}) EnsureDirectory(dir + "/" + sub);
  return dir;
}

void CommitScene(const Scene& scene,
                 const std::vector<Target>& targets,
                 const std::string& dir,
                 const std::string& final_dir) {
  WriteScene(scene, dir);
  WriteTargets(targets, dir + "/" + kSceneTargetsFile);
  std::error_code ec;
  fs::rename(dir, final_dir, ec);
  if (ec) throw IoError("cannot rename " + dir + " to " + final_dir + ": " + ec.message());
}

void AddFrameFiles(const Frame& frame, int im_id, const std::string& dir, const OutputOptions& output, Scene* scene) {
  WriteImage(frame.rgb, dir + "/rgb/" + SixDigits(im_id) + output.rgb_format, output.jpeg_quality);
  WriteImage(frame.depth, dir + "/depth/" + SixDigits(im_id) + ".png");
  scene->camera[im_id].k = frame.k;
  scene->camera[im_id].depth_scale = frame.depth_scale;
  auto& gt = scene->gt[im_id];  // present (maybe empty) for every image, as BOP lists them
  auto& gt_info = scene->gt_info[im_id];
  for (size_t i = 0; i < frame.objects.size(); ++i) {
    const FrameObject& o = frame.objects[i];
    const std::string name = SixDigits(im_id) + "_" + SixDigits(static_cast<int>(i)) + ".png";
    WriteImage(o.mask, dir + "/mask/" + name);
    WriteImage(o.mask_visib, dir + "/mask_visib/" + name);
    gt.push_back({o.obj_id, o.cam_from_model});
    gt_info.push_back(o.info);
  }
}

void WriteAllTargets(const SplitLayout& l) {
  std::vector<Target> all;
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::directory_iterator(l.split_dir)) {
    if (fs::exists(entry.path() / kSceneTargetsFile)) scenes.push_back(entry.path());
  }
  std::sort(scenes.begin(), scenes.end());
  for (const fs::path& scene : scenes) {
    const auto t = ReadTargets((scene / kSceneTargetsFile).string());
    all.insert(all.end(), t.begin(), t.end());
  }
  WriteTargets(all, l.root + "/" + TargetsFileName(l.split));
  std::error_code ec;
  fs::remove(l.split_dir + "/test_targets_bop19.json", ec);
}

void WriteRootCamera(const SplitLayout& l, const DatasetCamera& camera, const std::string& what) {
  const std::string path = l.root + "/camera.json";
  if (!fs::exists(path)) {
    WriteDatasetCamera(camera, path);
    return;
  }
  const DatasetCamera existing = ReadDatasetCamera(path);
  if (!SameIntrinsics(existing, camera)) {
    throw IoError(path + ": fields 'fx', 'fy', 'cx', 'cy', 'width', 'height' differ from " + what +
                  "; a dataset has one camera: write the split into another dataset root or fix the camera");
  }
  if (existing.depth_scale != camera.depth_scale) {
    PPC_LOG_INFO("{} keeps depth_scale {}; the split's scene_camera.json files give {}", path, existing.depth_scale,
                 camera.depth_scale);
  }
}

}  // namespace ppc
