#include "core/util/progress.h"

#include <cstdio>

namespace ppc {

double NowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Progress::Progress(std::string label, int64_t total, double interval_s)
    : label_(std::move(label)),
      total_(total),
      interval_s_(interval_s),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

double Progress::ElapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::Add(int64_t n) {
  done_ += n;
  Print(false);
}

void Progress::Print(bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && std::chrono::duration<double>(now - last_print_).count() < interval_s_) return;
  last_print_ = now;
  const double elapsed = ElapsedSeconds();
  const double rate = elapsed > 0 ? done_ / elapsed : 0.0;
  if (total_ > 0) {
    const double eta = rate > 0 ? (total_ - done_) / rate : 0.0;
    std::fprintf(stderr, "%s %lld/%lld (%.1f%%) %.2f it/s ETA %.0fs\n", label_.c_str(),
                 static_cast<long long>(done_), static_cast<long long>(total_),
                 100.0 * done_ / total_, rate, eta);
  } else {
    std::fprintf(stderr, "%s %lld %.2f it/s\n", label_.c_str(), static_cast<long long>(done_), rate);
  }
}

double Progress::Finish() {
  const double elapsed = ElapsedSeconds();
  const double rate = elapsed > 0 ? done_ / elapsed : 0.0;
  std::fprintf(stderr, "%s: %lld in %.1f s (%.2f it/s)\n", label_.c_str(),
               static_cast<long long>(done_), elapsed, rate);
  return rate;
}

}  // namespace ppc
