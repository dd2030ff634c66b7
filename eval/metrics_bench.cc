// Cost of scoring a sequence (the harness scores three methods per run): 200 frames, the length
// of the paper's dance clip.
#include <benchmark/benchmark.h>

#include "eval/eval_test_util.h"
#include "eval/metrics.h"

namespace silmocap {
namespace {

void BM_ComputeSequenceMetrics(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const BodyDimensions body = Table1Body();
  std::vector<FrameTruth> truth;
  std::vector<SolvedFrame> solved;
  for (int i = 0; i < n; ++i) {
    PoseParams p = eval_test::StandingPose();
    p.set_angle_deg(Segment::kLeftUpperArm, 250.0 + 0.2 * i);
    p.set_tilt_deg(Segment::kLeftLowerLeg, 30.0);
    truth.push_back(eval_test::TruthOf(i, p, body));
    PoseParams q = p;
    q.set_tilt_deg(Segment::kLeftLowerLeg, -25.0);
    SolvedFrame f = eval_test::PerfectSolve(truth.back(), i % 5 == 0);
    f.joints3d = ForwardKinematics(q, body);
    solved.push_back(f);
  }
  for (auto _ : state) {
    auto m = ComputeSequenceMetrics(truth, solved, body);
    benchmark::DoNotOptimize(m);
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_ComputeSequenceMetrics)->Arg(200);

}  // namespace
}  // namespace silmocap
