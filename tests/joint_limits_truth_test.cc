// The joint-limits table (core/joint_limits.h) against real motion: every frame of the CMU clips
// the project ships lies inside it, so the sequence solver's limit costs and the metrics'
// violation rate never count a real pose as impossible. (If a new clip fails, the table is what
// is wrong, not the clip: widen the range that it names and say why in joint_limits.cc.)
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/joint_limits.h"
#include "synth/motion_source.h"

namespace silmocap {
namespace {

TEST(JointLimitsTruth, EveryFrameOfTheShippedClipsIsInside) {
  for (const char* name : {"131_01.bvh", "131_03.bvh", "60_01_scaled.bvh"}) {
    MotionOptions m;
    m.path = fmt::format("{}/data/mocap/{}", SILMOCAP_SOURCE_DIR, name);
    m.fps = 30.0;
    StatusOr<MotionClip> clip = LoadMotionClip(m, Table1Body());
    ASSERT_TRUE(clip.ok()) << clip.status().message();
    ASSERT_GT(clip->poses.size(), 100u) << name;
    double worst = 0.0;
    int worst_frame = -1;
    for (size_t t = 0; t < clip->poses.size(); ++t) {
      const double e = MaxJointLimitExcessDeg(clip->poses[t]);
      if (e > worst) {
        worst = e;
        worst_frame = static_cast<int>(t);
      }
    }
    // 0.01 degrees: the resampling's slerp rounds (seen: 2e-5 degrees).
    EXPECT_LE(worst, 0.01) << name << ": frame " << worst_frame << " is " << worst
                           << " deg outside the limits";
  }
}

}  // namespace
}  // namespace silmocap
