// Progress of long work on stderr: "label 120/1000 (12.0%) 35.2 it/s ETA 25s". On a terminal the
// line is redrawn in place a few times a second (a bar); otherwise (a log file, CI) a new line is
// printed at most every `interval_s` seconds. Finish() ends with a one-line summary.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace ppc {

class Progress {
 public:
  // @param label     what is counted, e.g. "datagen frames"
  // @param total     number of items expected (0 if unknown)
  // @param interval_s minimum seconds between two printed lines when stderr is not a terminal
  Progress(std::string label, int64_t total, double interval_s = 5.0);

  // Adds `n` finished items and prints a line if the interval has passed.
  void Add(int64_t n = 1);

  // Prints the final line "label: N items in T s (R it/s)" and returns the rate.
  double Finish();

  int64_t done() const { return done_; }
  double ElapsedSeconds() const;

 private:
  void Print(bool force);

  std::string label_;
  int64_t total_;
  int64_t done_ = 0;
  double interval_s_;
  bool in_place_;  // stderr is a terminal: redraw one line instead of printing new ones
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

// Seconds since an arbitrary epoch (steady clock), for timing.
double NowSeconds();

}  // namespace ppc
