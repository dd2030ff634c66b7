#include "experiments/render_cache.h"

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <system_error>

#include <fmt/format.h>

#include "core/progress.h"
#include "experiments/build_info.h"
#include "synth/render_sequence.h"

namespace silmocap {
namespace fs = std::filesystem;
namespace {

// A render folder is complete when its last-written file exists (the renderer writes
// sequence.json after all frames); the cache only ever holds folders renamed into place whole.
bool RenderComplete(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / "truth.jsonl", ec) && fs::exists(dir / "sequence.json", ec);
}

}  // namespace

std::string SourceOr(const std::string& source_dir) {
  return source_dir.empty() ? SourceDir() : source_dir;
}

std::string ResolveDataPath(const std::string& path, const std::string& source_dir) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  std::error_code ec;
  if (fs::exists(path, ec)) return path;
  const fs::path alt = fs::path(SourceOr(source_dir)) / path;
  if (fs::exists(alt, ec)) return alt.string();
  return path;
}

StatusOr<std::string> EnsureRender(const ExperimentConfig& config,
                                   const std::string& cache_dir,
                                   const std::string& source_dir,
                                   bool show_progress,
                                   bool* was_cached) {
  const std::string source = SourceOr(source_dir);
  const fs::path root =
      cache_dir.empty() ? fs::path(source) / "results" / "cache" : fs::path(cache_dir);
  const fs::path final_dir = root / RenderHash(config);
  if (was_cached != nullptr) *was_cached = true;
  if (RenderComplete(final_dir)) return final_dir.string();
  if (was_cached != nullptr) *was_cached = false;
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) return Internal("render cache {}: cannot create: {}", root.string(), ec.message());
  // A private temporary folder per process: concurrent sweeps may render the same hash.
  const fs::path tmp = root / fmt::format("{}.tmp.{}", final_dir.filename().string(), getpid());
  fs::remove_all(tmp, ec);
  RenderOptions render = config.render;
  render.motion.path = ResolveDataPath(render.motion.path, source);
  if (!render.background.empty() && render.background != "procedural") {
    render.background = ResolveDataPath(render.background, source);
  }
  std::unique_ptr<Progress> bar;
  if (show_progress) bar = std::make_unique<Progress>("render " + config.name, 0);
  StatusOr<RenderSummary> rendered = RenderSequence(
      render,
      tmp.string(),
      [&bar](int done, int /*total*/) {
        if (bar) bar->Update(done);
      },
      Provenance());
  if (bar) bar->Finish();
  if (!rendered.ok()) {
    fs::remove_all(tmp, ec);
    return rendered.status();
  }
  fs::rename(tmp, final_dir, ec);
  if (ec) {
    // Another process renamed the same render into place first: keep theirs, drop ours.
    fs::remove_all(tmp, ec);
    if (!RenderComplete(final_dir)) {
      return Internal("render cache {}: could not move the render into place", final_dir.string());
    }
  }
  return final_dir.string();
}

}  // namespace silmocap
