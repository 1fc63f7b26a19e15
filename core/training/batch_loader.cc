#include "core/training/batch_loader.h"

#include "core/render/egl_context.h"
#include "core/synth/frame_generator.h"
#include "core/util/check.h"
#include "core/util/progress.h"

namespace ppc {

SampleWorker::SampleWorker() = default;
SampleWorker::~SampleWorker() = default;

BatchLoader::BatchLoader(int64_t count, int workers, int prefetch, MakeWorker make_worker, BuildBatch build)
    : count_(count), prefetch_(prefetch), build_(std::move(build)) {
  PPC_CHECK_GE(workers, 1);
  PPC_CHECK_GE(prefetch, 1);
  for (int w = 0; w < workers; ++w) threads_.emplace_back([this, make_worker] { Work(make_worker); });
}

BatchLoader::~BatchLoader() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  for (auto& t : threads_) t.join();
}

void BatchLoader::Work(MakeWorker make_worker) {
  struct ThreadEnd {  // runs after the worker (its renderers and contexts) is destroyed
    ~ThreadEnd() { ReleaseEglThread(); }
  } thread_end;
  try {
    std::unique_ptr<SampleWorker> worker = make_worker();
    while (true) {
      int64_t seq = 0;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [this] { return stop_ || (next_claim_ < count_ && next_claim_ < next_consume_ + prefetch_); });
        if (stop_ || next_claim_ >= count_) return;
        seq = next_claim_++;
      }
      std::vector<TrainingSample> batch = build_(*worker, seq);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ready_[seq] = std::move(batch);
      }
      cv_.notify_all();
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = std::current_exception();
    cv_.notify_all();
  }
}

std::vector<TrainingSample> BatchLoader::Next() {
  const double t0 = NowSeconds();
  std::unique_lock<std::mutex> lock(mutex_);
  PPC_CHECK_LT(next_consume_, count_);
  cv_.wait(lock, [this] { return error_ || ready_.count(next_consume_) > 0; });
  if (error_) std::rethrow_exception(error_);
  std::vector<TrainingSample> batch = std::move(ready_[next_consume_]);
  ready_.erase(next_consume_);
  ++next_consume_;
  wait_s_ += NowSeconds() - t0;
  lock.unlock();
  cv_.notify_all();
  return batch;
}

}  // namespace ppc
