// `silmocap run` (issue 4 part 4): one experiment end to end. Renders the config's clip (or
// reuses the render cache), runs the solver's 2D pass once, then three methods on the same 2D
// results:
//   ours_auto  the simulated user's orientation and directions only (no joint corrections),
//   ours       the simulated user including occluded-joint corrections (the paper's method),
//   taylor     the Taylor-style manual baseline (experiments/taylor_baseline.h),
// scores all three against the ground truth and writes DIR/{config.resolved.yaml, frames.csv,
// summary.json, summary.md} plus the solver outputs of `ours` (poses.jsonl, motion.bvh). Every
// file is written atomically. Timings appear only in fields whose name starts with "time_".
#pragma once

#include <string>
#include <vector>

#include "core/status.h"
#include "experiments/config.h"

namespace silmocap {

struct RunOptions {
  std::string out_dir;  // created if missing; required
  // Render cache root; "" = <source_dir>/results/cache. Renders live in <cache>/<RenderHash>.
  std::string cache_dir;
  std::string source_dir;       // "" = the compiled-in source directory (git, data/ fallback)
  bool write_overlays = false;  // solver overlays of `ours` (slow; off for sweeps and tests)
  bool show_progress = true;    // progress bars on a terminal (stderr)
  Status Validate() const;
};

struct MethodResult {
  std::string name;  // "ours_auto" | "ours" | "taylor"
  int inputs = 0;    // headline input count (eval/simulated_user.h InputCounts::total)
  double mpjae_deg_mean = 0.0;
  double keyframe_mpjae_deg_mean = 0.0;
};

struct RunResult {
  std::string out_dir;
  std::string render_dir;  // the cache entry used
  bool render_cached = false;
  int frames = 0;
  int keyframes = 0;
  std::vector<MethodResult> methods;  // ours_auto, ours, taylor
  double input_ratio = 0.0;           // ours / taylor inputs
};

// Renders `config` into the cache unless an entry with its RenderHash exists. Concurrent callers
// for the same hash render into private temporary folders; the first rename into place wins and
// the others discard their copy. Returns the cache entry's folder.
StatusOr<std::string> EnsureRender(const ExperimentConfig& config,
                                   const std::string& cache_dir,
                                   const std::string& source_dir,
                                   bool show_progress,
                                   bool* was_cached = nullptr);

StatusOr<RunResult> RunExperiment(const ExperimentConfig& config, const RunOptions& options);

// A config path as given, or relative to `source_dir` when it does not exist as given (configs
// name data/ paths relative to the repository root).
std::string ResolveDataPath(const std::string& path, const std::string& source_dir);

}  // namespace silmocap
