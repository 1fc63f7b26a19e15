// `ppc_eval bench [--sections render,critic,refine,train,datagen,score] [--quick] --json FILE [...]`:
// timing figures of the whole pipeline, side by side in one run on one machine (docs/benchmarks.md):
//   render   renders per second, 256 x 256 Lambertian, geodesic spheres of ~5K and ~50K triangles
//   critic   critic forward time per sample, CPU profile (model section of --train-config) and the
//            paper profile (FlowNetS, S = 512, width 1, fc 1024), batch 1 and --critic-batch
//   refine   one refinement iteration (all stencils of `instances` objects: one render batch + one
//            forward pass) versus the critic's forward pass of the same batch; the ratio is the
//            overhead of everything outside the network
//   train    training samples per second of a ppc_train-style loop (TrainingData + BatchLoader
//            workers + Adam step) versus forward+backward+step alone on one fixed batch; the share
//            of the loop spent waiting for batches
//   datagen  ppc_datagen frames per second (RunDatagen, a few frames of one object, HDF5)
// The JSON is one flat object of figures (keys prefixed by their section), e.g.
// refine_overhead_ratio, train_data_wait_share, render_per_s_5k, critic_forward_ms_cpu_profile,
// datagen_frames_per_s. Random critics are timed (timing does not depend on the weights) unless
// --critic names a checkpoint for the refine section. Relative default paths (configs/...,
// tools/demo_assets) assume the repository root as working directory.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace ppc {

struct BenchCommandOptions {
  std::string config;                                        // eval YAML for the refine section (configs/eval/*.yaml)
  std::vector<std::string> overrides;                        // eval config overrides key.path=value
  std::string train_config = "configs/train/demo.yaml";      // CPU profile (model, sample, data, train)
  std::string datagen_config = "configs/datagen/demo.yaml";  // datagen and the train section's shards
  std::string dataset = "tools/demo_assets";                 // BOP root with models/
  int obj_id = 1;                                            // object of the datagen, train and refine sections
  std::string critic;       // refine: checkpoint; empty: a random critic of the CPU profile
  std::string mesh;         // refine: mesh; empty: the dataset's model of obj_id
  int instances = 8;        // refine: objects refined jointly (the demo refines ~17: --batch-frames 8)
  int iterations = 10;      // refine: refinement iterations timed
  int repeats = 3;          // timed repetitions of each forward pass / render batch
  int render_batch = 8;     // render: requests per RenderBatch call
  int critic_batch = 4;     // critic: the small batch (besides batch 1)
  int train_batches = 6;    // train: timed batches (after one warm-up batch)
  int datagen_frames = 10;  // datagen: frames generated (the train section's shard too)
  std::vector<std::string> sections = {"render", "critic", "refine", "train", "datagen"};
  bool quick = false;  // fewer repeats, batches and frames (about 1 minute on 2 cores)
  std::string json;
  void Check() const;
};

void SetupBench(CLI::App& app);
// Runs the sections in order, prints a table of the figures and writes --json atomically.
int RunBench(BenchCommandOptions options);

}  // namespace ppc
