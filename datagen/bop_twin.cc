#include "datagen/bop_twin.h"

#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "core/util/errors.h"
#include "core/util/fs.h"
#include "datagen/bop_split_files.h"

namespace ppc {
namespace fs = std::filesystem;
namespace {

// The size of the image file at `path` (decoded: OpenCV has no header-only reader); IoError if
// unreadable.
cv::Size ImageSize(const std::string& path) {
  const cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw IoError("cannot read image " + path + "; is it a PNG or JPEG file?");
  return image.size();
}

// The size of image (scene_id, im_id): its rgb/gray file, else camera.json's; IoError naming both.
cv::Size SourceImageSize(const std::string& scene_dir, int scene_id, int im_id, const DatasetCamera* root) {
  try {
    return ImageSize(FindImagePath(scene_dir, scene_id, im_id));
  } catch (const IoError& e) {
    if (root) return {root->width, root->height};
    throw IoError(std::string(e.what()) + " and no camera.json beside the split gives the size");
  }
}

// The instances of every image of one source scene; IoError naming scene_gt.json and the record for
// an object without model.
TwinScene ReadTwinScene(const std::string& dir, int scene_id, const BopDataset& models, const DatasetCamera* root) {
  const Scene scene = ReadScene(dir, scene_id);
  TwinScene twin;
  twin.scene_id = scene_id;
  for (const auto& [im_id, gts] : scene.gt) {
    for (size_t i = 0; i < gts.size(); ++i) {
      if (models.models_info().count(gts[i].obj_id)) continue;
      throw IoError(dir + "/scene_gt.json: scene " + std::to_string(scene_id) + ", image " + std::to_string(im_id) +
                    ", instance " + std::to_string(i) + ": field 'obj_id': object " + std::to_string(gts[i].obj_id) +
                    " has no model in " + models.root() + "/models/models_info.json; is --dataset right?");
    }
    TwinImage image;
    image.im_id = im_id;
    image.spec.k = scene.camera.at(im_id).k;  // ReadScene checks that every image has a camera
    const cv::Size size = SourceImageSize(dir, scene_id, im_id, root);
    image.spec.width = size.width;
    image.spec.height = size.height;
    image.spec.instances = gts;
    twin.images.push_back(image);
  }
  return twin;
}

// Every image's instances, counted per object: the targets when the source has no targets file.
std::vector<Target> AllInstances(const TwinScene& scene) {
  std::vector<Target> targets;
  for (const TwinImage& image : scene.images) {
    std::map<int, int> count;
    for (const GtInstance& gt : image.spec.instances) ++count[gt.obj_id];
    for (const auto& [obj_id, n] : count) targets.push_back({scene.scene_id, image.im_id, obj_id, n});
  }
  return targets;
}

// The source's targets file: where BopDataset::TargetsPath looks, else ROOT/test_targets_bop19.json
// when ROOT has no split named test (a dataset whose one test split has another name, such as
// tests/photoreal/data's test_photoreal); "" if none.
std::string SourceTargetsPath(const SplitLayout& layout) {
  const std::string found = FindTargetsPath(layout.root, layout.split);
  if (!found.empty()) return found;
  const std::string test = layout.root + "/" + TargetsFileName("test");
  return fs::exists(test) && !fs::exists(layout.root + "/test") ? test : "";
}

// The targets of `path` by scene; IoError naming the file and the record for a target whose image
// or object is not in the split.
void AssignTargets(const std::string& path, std::vector<TwinScene>* scenes) {
  const std::vector<Target> targets = ReadTargets(path);
  std::map<std::pair<int, int>, const TwinImage*> images;
  std::map<int, TwinScene*> by_id;
  for (TwinScene& scene : *scenes) {
    by_id[scene.scene_id] = &scene;
    for (const TwinImage& image : scene.images) images[{scene.scene_id, image.im_id}] = &image;
  }
  for (size_t i = 0; i < targets.size(); ++i) {
    const Target& t = targets[i];
    const auto it = images.find({t.scene_id, t.im_id});
    int count = 0;
    if (it != images.end()) {
      for (const GtInstance& gt : it->second->spec.instances) count += gt.obj_id == t.obj_id;
    }
    if (count < t.inst_count) {
      throw IoError(path + ": record " + std::to_string(i) + " (scene " + std::to_string(t.scene_id) + ", image " +
                    std::to_string(t.im_id) + ", obj_id " + std::to_string(t.obj_id) + "): inst_count " +
                    std::to_string(t.inst_count) + " but the split has " + std::to_string(count) +
                    " such instances there; is it the targets file of this split?");
    }
    by_id.at(t.scene_id)->targets.push_back(t);
  }
}

}  // namespace

TwinSource ReadTwinSource(const std::string& split_dir, const BopDataset& models, double depth_scale) {
  const SplitLayout layout = Layout(split_dir);
  TwinSource source;
  source.split_dir = layout.split_dir;
  const std::string camera_path = layout.root + "/camera.json";
  const bool has_camera = fs::exists(camera_path);
  if (has_camera) source.camera = ReadDatasetCamera(camera_path);
  for (int scene_id : ListSceneIds(layout.split_dir)) {
    const std::string dir = layout.split_dir + "/" + SixDigits(scene_id);
    source.scenes.push_back(ReadTwinScene(dir, scene_id, models, has_camera ? &source.camera : nullptr));
  }
  if (source.scenes.empty() || source.scenes.front().images.empty()) {
    throw IoError("--like " + split_dir + ": no scene folder with images (scene_gt.json); is it a BOP split folder?");
  }
  if (!has_camera) {
    const TwinImage& first = source.scenes.front().images.front();
    source.camera.k = first.spec.k;
    source.camera.width = first.spec.width;
    source.camera.height = first.spec.height;
  }
  source.camera.depth_scale = depth_scale;
  source.targets_path = SourceTargetsPath(layout);
  if (!source.targets_path.empty()) {
    AssignTargets(source.targets_path, &source.scenes);
  } else {
    for (TwinScene& scene : source.scenes) scene.targets = AllInstances(scene);
  }
  return source;
}

OutputStats WriteBopTwin(const TwinSource& source, const OutputContext& c) {
  OutputStats stats;
  EnsureDirectory(c.out);
  const SplitLayout layout = Layout(c.out);
  WriteRootCamera(layout, source.camera, "the camera of " + source.split_dir);
  const uint64_t stream = HashString("bop_like");
  for (const TwinScene& source_scene : source.scenes) {
    const std::string final_dir = c.out + "/" + SixDigits(source_scene.scene_id);
    if (fs::exists(final_dir + "/scene_gt.json")) {
      ++stats.shards_skipped;
      continue;
    }
    const std::string dir = BeginScene(c.out, source_scene.scene_id);
    Scene scene;
    scene.scene_id = source_scene.scene_id;
    for (const TwinImage& image : source_scene.images) {
      const uint64_t seed = DeriveSeed(c.seed, stream, source_scene.scene_id, image.im_id);
      AddFrameFiles(c.generator->GenerateFor(image.spec, seed), image.im_id, dir, c.options->output, &scene);
      ++stats.frames;
      c.progress->Add();
      if (c.on_frame) c.on_frame();
    }
    CommitScene(scene, source_scene.targets, dir, final_dir);
    ++stats.shards_built;
  }
  WriteAllTargets(layout);
  return stats;
}

}  // namespace ppc
