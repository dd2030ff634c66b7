// BVH parsing speed (MB/s).
#include <string>

#include <benchmark/benchmark.h>

#include "core/bvh.h"
#include "core/file_io.h"
#include "core/frame_records.h"

namespace silmocap {
namespace {

// Parses data/mocap/131_01.bvh from memory (file I/O excluded), reporting bytes per second.
void BM_ParseBvh(benchmark::State& state) {
  const std::string path = std::string(SILMOCAP_SOURCE_DIR) + "/data/mocap/131_01.bvh";
  const StatusOr<std::string> text = ReadFileToString(path);
  if (!text.ok()) {
    state.SkipWithError(text.status().message().c_str());
    return;
  }
  for (auto _ : state) {
    StatusOr<BvhClip> clip = ParseBvh(*text, path);
    if (!clip.ok()) {
      state.SkipWithError(clip.status().message().c_str());
      return;
    }
    benchmark::DoNotOptimize(clip->frames.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(text->size()));
}
BENCHMARK(BM_ParseBvh)->Unit(benchmark::kMillisecond);

// Forward kinematics of every frame of the clip (31 joints), per frame.
void BM_BvhForwardKinematics(benchmark::State& state) {
  const StatusOr<BvhClip> clip =
      ReadBvh(std::string(SILMOCAP_SOURCE_DIR) + "/data/mocap/131_01.bvh");
  if (!clip.ok()) {
    state.SkipWithError(clip.status().message().c_str());
    return;
  }
  int f = 0;
  for (auto _ : state) {
    BvhGlobalPose g = BvhForwardKinematics(*clip, f);
    benchmark::DoNotOptimize(g.position.data());
    f = (f + 1) % clip->num_frames;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BvhForwardKinematics);

}  // namespace
}  // namespace silmocap
