// Builds batches ahead of the trainer on worker threads. Each worker owns its SampleWorker (a
// Renderer and, for online frames, a FrameGenerator: EGL contexts per thread, created in that thread). Batch `seq` is
// built by whichever worker claims it, but its content depends only on `seq` (the build function seeds every sample by
// (seed, epoch, batch, index)), so results do not depend on thread timing. At most `prefetch` batches are built ahead
// of the one the trainer consumes.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/render/renderer.h"
#include "core/training/sample_builder.h"

namespace ppc {

class FrameGenerator;

// What one worker thread owns: the sample renderer (the target's mesh) and, when the run uses
// online frames, a frame generator (its own renderer with every model of the dataset).
struct SampleWorker {
  SampleWorker();
  ~SampleWorker();
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<FrameGenerator> generator;
};

class BatchLoader {
 public:
  using MakeWorker = std::function<std::unique_ptr<SampleWorker>()>;
  using BuildBatch = std::function<std::vector<TrainingSample>(SampleWorker&, int64_t seq)>;

  // Starts `workers` threads building batches 0 .. count-1 in claim order.
  BatchLoader(int64_t count, int workers, int prefetch, MakeWorker make_worker, BuildBatch build);
  ~BatchLoader();
  BatchLoader(const BatchLoader&) = delete;
  BatchLoader& operator=(const BatchLoader&) = delete;

  // The next batch in order (blocks until it is built); rethrows a worker's exception.
  std::vector<TrainingSample> Next();
  // Seconds Next() spent waiting so far.
  double wait_seconds() const { return wait_s_; }

 private:
  void Work(MakeWorker make_worker);

  const int64_t count_;
  const int prefetch_;
  BuildBatch build_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::map<int64_t, std::vector<TrainingSample>> ready_;
  int64_t next_claim_ = 0, next_consume_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
  double wait_s_ = 0;
  std::vector<std::thread> threads_;
};

}  // namespace ppc
