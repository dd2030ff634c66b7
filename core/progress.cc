#include "core/progress.h"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace silmocap {

Progress::Progress(std::string label, int64_t total, bool force)
    : label_(std::move(label)), total_(total), enabled_(force || isatty(STDERR_FILENO) == 1) {
  start_ = std::chrono::steady_clock::now();
  last_draw_ = start_ - std::chrono::seconds(1);
}

Progress::~Progress() { Finish(); }

void Progress::Update(int64_t done) {
  done_ = done;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100) && done_ != total_) return;
  last_draw_ = now;
  Draw(false);
}

void Progress::Finish() {
  if (finished_) return;
  finished_ = true;
  if (enabled_) Draw(true);
}

void Progress::Draw(bool final_line) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
  std::string line;
  if (total_ > 0) {
    const int width = 30;
    const double frac = std::min(1.0, static_cast<double>(done_) / static_cast<double>(total_));
    const int filled = static_cast<int>(frac * width);
    const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
    line = fmt::format("\r{} [{}{}] {}/{} {:.1f}/s ETA {:.0f}s ",
                       label_,
                       std::string(filled, '#'),
                       std::string(width - filled, '.'),
                       done_,
                       total_,
                       rate,
                       eta);
  } else {
    line = fmt::format("\r{} {} done {:.1f}/s ", label_, done_, rate);
  }
  std::fputs(line.c_str(), stderr);
  if (final_line) std::fputs("\n", stderr);
  std::fflush(stderr);
}

}  // namespace silmocap
