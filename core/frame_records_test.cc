#include "core/frame_records.h"

#include <cstdio>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "core/file_io.h"

namespace silmocap {
namespace {

std::string TempPath(const std::string& name) {
  return std::string(SILMOCAP_BINARY_DIR) + "/frame_records_test_" + name;
}

FrameTruth RandomTruth(int frame, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-500.0, 500.0), f(0.0, 1.0);
  FrameTruth t;
  t.frame = frame;
  for (double& v : t.params.v) v = u(rng);
  for (auto& j : t.joints3d) j = {u(rng), u(rng), u(rng)};
  for (auto& j : t.joints2d) j = {u(rng), u(rng)};
  for (int i = 0; i < kNumSegments; ++i) {
    t.segments[i].angle_deg = u(rng);
    t.segments[i].nearer_end = i % 2 ? NearerEnd::kDistal : NearerEnd::kProximal;
    t.segments[i].foreshortening = f(rng);
    t.segments[i].visible_fraction = f(rng);
  }
  t.orientation = static_cast<BodyOrientation>(frame % kNumOrientations);
  t.scale = 1.0 + f(rng);
  return t;
}

void ExpectEqualTruth(const FrameTruth& a, const FrameTruth& b) {
  EXPECT_EQ(a.frame, b.frame);
  EXPECT_EQ(a.params.v, b.params.v);
  EXPECT_EQ(a.joints3d, b.joints3d);
  EXPECT_EQ(a.joints2d, b.joints2d);
  for (int i = 0; i < kNumSegments; ++i) {
    EXPECT_EQ(a.segments[i].angle_deg, b.segments[i].angle_deg);
    EXPECT_EQ(a.segments[i].nearer_end, b.segments[i].nearer_end);
    EXPECT_EQ(a.segments[i].foreshortening, b.segments[i].foreshortening);
    EXPECT_EQ(a.segments[i].visible_fraction, b.segments[i].visible_fraction);
  }
  EXPECT_EQ(a.orientation, b.orientation);
  EXPECT_EQ(a.scale, b.scale);
}

TEST(FrameTruth, JsonRoundTripIsExact) {
  for (int k = 0; k < 12; ++k) {
    const FrameTruth t = RandomTruth(k, 100 + k);
    const std::string line = ToJsonLine(t);
    EXPECT_EQ(line.find('\n'), std::string::npos);
    EXPECT_NE(line.find("\"left_shoulder\""), std::string::npos);
    const StatusOr<FrameTruth> back = ParseFrameTruth(line, "truth.jsonl:1");
    ASSERT_TRUE(back.ok()) << back.status().message();
    ExpectEqualTruth(t, *back);
  }
}

TEST(SolvedFrame, JsonRoundTrip) {
  SolvedFrame f;
  f.frame = 7;
  f.status = FrameStatus::kInterpolated;
  f.keyframe = true;
  f.params.v[4] = 91.5;
  f.joints2d[3] = {10.25, 20.5};
  f.joints3d[14] = {0.1, 0.2, -3.0};
  f.segments[2].angle_deg = 33.0;
  f.segments[2].occluded = true;
  f.fit_score = 0.75;
  f.scale = 210.0;
  const StatusOr<SolvedFrame> back = ParseSolvedFrame(ToJsonLine(f), "poses.jsonl:1");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->frame, 7);
  EXPECT_EQ(back->status, FrameStatus::kInterpolated);
  EXPECT_TRUE(back->keyframe);
  EXPECT_EQ(back->params.v, f.params.v);
  EXPECT_EQ(back->joints2d, f.joints2d);
  EXPECT_EQ(back->joints3d, f.joints3d);
  EXPECT_EQ(back->segments[2].angle_deg, 33.0);
  EXPECT_TRUE(back->segments[2].occluded);
  EXPECT_EQ(back->fit_score, 0.75);
  EXPECT_EQ(back->scale, 210.0);
  EXPECT_FALSE(back->refined);
}

TEST(SolvedFrame, RefinedIsWrittenOnlyWhenTrue) {
  SolvedFrame f;
  EXPECT_EQ(ToJsonLine(f).find("refined"), std::string::npos);  // older readers see no change
  f.refined = true;
  const std::string line = ToJsonLine(f);
  EXPECT_NE(line.find("\"refined\":true"), std::string::npos);
  const StatusOr<SolvedFrame> back = ParseSolvedFrame(line, "poses.jsonl:1");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_TRUE(back->refined);
}

TEST(ReadTruthFile, ReadsWholeFileAndNamesTheBadLine) {
  const std::string path = TempPath("truth.jsonl");
  std::string good;
  for (int k = 0; k < 3; ++k) good += ToJsonLine(RandomTruth(k, k)) + "\n";
  ASSERT_TRUE(WriteFileAtomic(path, good).ok());
  const StatusOr<std::vector<FrameTruth>> all = ReadTruthFile(path);
  ASSERT_TRUE(all.ok()) << all.status().message();
  ASSERT_EQ(all->size(), 3u);
  ExpectEqualTruth((*all)[2], RandomTruth(2, 2));

  // Line 3 is not JSON; line 2 lacks a key.
  std::string line2 = ToJsonLine(RandomTruth(1, 1));
  line2.replace(line2.find("\"scale\""), 7, "\"scalf\"");
  ASSERT_TRUE(
      WriteFileAtomic(path, ToJsonLine(RandomTruth(0, 0)) + "\n" + line2 + "\n{oops\n").ok());
  StatusOr<std::vector<FrameTruth>> bad = ReadTruthFile(path);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kDataLoss);
  EXPECT_EQ(bad.status().message().rfind(path + ":2:", 0), 0u) << bad.status().message();
  EXPECT_NE(bad.status().message().find("scale"), std::string::npos) << bad.status().message();
  ASSERT_TRUE(WriteFileAtomic(path, ToJsonLine(RandomTruth(0, 0)) + "\n\n{oops\n").ok());
  bad = ReadTruthFile(path);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message().rfind(path + ":3:", 0), 0u) << bad.status().message();
  std::remove(path.c_str());

  const StatusOr<std::vector<FrameTruth>> missing = ReadTruthFile(TempPath("absent.jsonl"));
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
}

TEST(ParseFrameTruth, WrongTypesAreErrors) {
  std::string line = ToJsonLine(RandomTruth(0, 0));
  line.replace(line.find("\"orientation\":\""), 15, "\"orientation\":\"x");
  const StatusOr<FrameTruth> t = ParseFrameTruth(line, "t.jsonl:9");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().message().rfind("t.jsonl:9", 0), 0u) << t.status().message();
}

}  // namespace
}  // namespace silmocap
