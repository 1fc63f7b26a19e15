// The Phong twin of a BOP split (ppc_datagen --format bop --like ROOT/SPLIT): every image of the
// source split rendered again by ppc's own renderer with its randomisation, with the source's
// cameras, image sizes, instances (scene_gt order, so the GT indices are kept) and poses, and no
// other objects; written as a BOP split with the same scene and image ids and the same targets.
#pragma once

#include <string>
#include <vector>

#include "core/io/bop/camera.h"
#include "core/io/bop/dataset.h"
#include "core/io/bop/targets.h"
#include "core/synth/frame_generator.h"
#include "core/synth/shard_plan.h"

namespace ppc {

struct TwinImage {
  int im_id = 0;
  FrameSpec spec;  // cam_K, size of the source rgb, scene_gt's instances
};

struct TwinScene {
  int scene_id = 0;
  std::vector<TwinImage> images;  // ascending im_id
  std::vector<Target> targets;    // the source targets of this scene
};

// The source split as the twin needs it, read and checked before anything is rendered.
struct TwinSource {
  std::string split_dir;          // ROOT/SPLIT as given to --like
  DatasetCamera camera;           // ROOT/camera.json, else the first image's K and size
  std::vector<TwinScene> scenes;  // ascending scene_id
  std::string targets_path;       // the source's targets file; "": every instance of every image is a target
};

// Reads ROOT/SPLIT: the scene folders (scene_camera.json, scene_gt.json), each image's size from
// its rgb/gray file (else ROOT/camera.json) and the targets file (BopDataset::TargetsPath's places,
// else ROOT/test_targets_bop19.json if ROOT has no split "test"; without one every image's
// instances, counted per object, are its targets). IoError naming the file and the record: an
// obj_id that `models` has no model of, an image without camera or size, a target that the split
// does not have, a split without scenes.
// @param depth_scale  the twin's depth_scale (camera.depth_scale of the result)
TwinSource ReadTwinSource(const std::string& split_dir, const BopDataset& models, double depth_scale);

// Writes the twin into c.out (a BOP split; its parent the dataset root, which gets camera.json and
// the targets file as WriteBopSplit writes them). Image (s, i) is drawn from
// DeriveSeed(c.seed, HashString("bop_like"), s, i); scenes are built in temporary folders and
// renamed, a finished scene folder is skipped (stats.shards_*: scenes). Uses c.options,
// c.generator, c.seed, c.out, c.progress, c.on_frame.
OutputStats WriteBopTwin(const TwinSource& source, const OutputContext& c);

}  // namespace ppc
