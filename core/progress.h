// A terminal progress bar with rate and ETA for long work (rendering, solving, sweeps). Prints
// to stderr only when stderr is a terminal (or when forced), so logs and CI output stay clean.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace silmocap {

class Progress {
 public:
  // `total` units of work (0 = unknown), `label` shown before the bar.
  Progress(std::string label, int64_t total, bool force = false);
  ~Progress();
  void Update(int64_t done);
  void Increment() { Update(done_ + 1); }
  void Finish();

 private:
  void Draw(bool final_line);
  std::string label_;
  int64_t total_ = 0;
  int64_t done_ = 0;
  bool enabled_ = false;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace silmocap
