#include "core/util/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace ppc {

double NowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Progress::Progress(std::string label, int64_t total, double interval_s)
    : label_(std::move(label)),
      total_(total),
      interval_s_(interval_s),
      in_place_(::isatty(STDERR_FILENO) == 1),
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
  const double interval = in_place_ ? 0.25 : interval_s_;
  if (!force && std::chrono::duration<double>(now - last_print_).count() < interval) return;
  last_print_ = now;
  const double elapsed = ElapsedSeconds();
  const double rate = elapsed > 0 ? done_ / elapsed : 0.0;
  // In place: carriage return, the line, erase to its end, no newline (Finish() ends the line).
  const char* start = in_place_ ? "\r" : "";
  const char* end = in_place_ ? "\033[K" : "\n";
  if (total_ > 0) {
    const double eta = rate > 0 ? (total_ - done_) / rate : 0.0;
    constexpr int kBarWidth = 24;
    const int filled = static_cast<int>(kBarWidth * std::min<int64_t>(done_, total_) / total_);
    const std::string bar =
        in_place_ ? "[" + std::string(filled, '#') + std::string(kBarWidth - filled, '.') + "] " : "";
    std::fprintf(stderr, "%s%s %s%lld/%lld (%.1f%%) %.2f it/s ETA %.0fs%s", start, label_.c_str(), bar.c_str(),
                 static_cast<long long>(done_), static_cast<long long>(total_), 100.0 * done_ / total_, rate, eta, end);
  } else {
    std::fprintf(stderr, "%s%s %lld %.2f it/s%s", start, label_.c_str(), static_cast<long long>(done_), rate, end);
  }
  std::fflush(stderr);
}

double Progress::Finish() {
  const double elapsed = ElapsedSeconds();
  const double rate = elapsed > 0 ? done_ / elapsed : 0.0;
  std::fprintf(stderr, "%s%s: %lld in %.1f s (%.2f it/s)\n", in_place_ ? "\r\033[K" : "", label_.c_str(),
               static_cast<long long>(done_), elapsed, rate);
  return rate;
}

}  // namespace ppc
