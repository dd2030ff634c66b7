// BM_Refine40: the clip refinement (solver/refine.h) of one 40-frame window on one thread,
// from a start 3 degrees (seeded noise) off every angle of a moving pose, against the
// silhouettes of the refinement's own model. Counter ms_per_frame: wall time per frame.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "solver/refine.h"
#include "solver/refine_testing.h"

namespace silmocap {
namespace {

void BM_Refine40(benchmark::State& state) {
  constexpr int kFrames = 40;
  constexpr double kScale = 250.0;
  const BodyDimensions body = Table1Body();
  std::vector<NormalizedSilhouette> silhouettes;
  std::vector<RefineFrame> frames(kFrames);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 3.0);
  for (int t = 0; t < kFrames; ++t) {
    silhouettes.push_back(
        refine_testing::ModelSilhouette(refine_testing::TestPose(t), body, kScale));
  }
  for (int t = 0; t < kFrames; ++t) {
    const PoseParams truth = refine_testing::TestPose(t);
    RefineFrame& f = frames[t];
    f.usable = true;
    f.initial = truth;
    for (int i = 3; i < PoseParams::kSize; ++i) f.initial.v[i] += noise(rng);
    f.scale = kScale;
    f.silhouette = &silhouettes[t];
    for (int i = 0; i < kNumSegments; ++i) f.signs[i] = truth.tilt_deg(SegmentAt(i)) >= 0 ? 1 : -1;
  }
  RefineOptions options;
  options.window_frames = kFrames;
  int iterations = 0;
  for (auto _ : state) {
    StatusOr<RefineResult> r = RefineSequence(frames, body, options);
    if (!r.ok()) state.SkipWithError(r.status().message().c_str());
    iterations = r.ok() ? r->summary.iterations : 0;
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * kFrames);
  state.counters["ms_per_frame"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kFrames * 1e-3,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ceres_iterations"] = iterations;
}
BENCHMARK(BM_Refine40)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace silmocap
