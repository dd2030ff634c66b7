// End to end on real footage with several people (issue 13, part 2): `silmocap solve` on
// data/video/vtest_100_half.avi follows one person, switches only where a track ends, and
// `--performer all` solves every long track into its own folder.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/frame_records.h"
#include "experiments/performer_audit.h"

namespace silmocap {
namespace {

namespace fs = std::filesystem;

const fs::path kTmp =
    fs::temp_directory_path() / ("silmocap_tracking_e2e_" + std::to_string(::getpid()));
const std::string kVideo = std::string(SILMOCAP_SOURCE_DIR) + "/data/video/vtest_100_half.avi";

int RunCli(const std::string& args, std::string* output) {
  fs::create_directories(kTmp);
  const std::string log = (kTmp / "cli.log").string();
  const std::string cmd =
      std::string(SILMOCAP_BINARY_DIR) + "/silmocap " + args + " > " + log + " 2>&1";
  const int rc = std::system(cmd.c_str());
  const StatusOr<std::string> text = ReadFileToString(log);
  output->assign(text.ok() ? *text : std::string());
  return rc;
}

size_t CountLines(const fs::path& file) {
  std::ifstream in(file);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

nlohmann::json Tracking(const fs::path& dir) {
  return nlohmann::json::parse(ReadFileToString((dir / "solve.json").string()).value())
      .at("tracking");
}

TEST(TrackingCli, AutoFollowsAPersonOnNearlyEveryPosedFrameAndSwitchesOnlyAtTrackEnds) {
  const fs::path out = kTmp / "auto";
  std::string log;
  ASSERT_EQ(RunCli("solve " + kVideo + " --out " + out.string() + " --no-overlays", &log), 0)
      << log;
  EXPECT_EQ(CountLines(out / "tracks.jsonl"), 100u);
  const nlohmann::json tracking = Tracking(out);
  EXPECT_EQ(tracking.at("performer"), "auto");
  EXPECT_GE(tracking.at("tracks").size(), 3u) << tracking.dump(2);  // several people
  for (const auto& t : tracking.at("tracks")) {
    EXPECT_TRUE(t.contains("mean_box"));
    EXPECT_GE(t.at("frames").get<int>(), 20);
  }
  const StatusOr<PerformerAudit> audit = AuditPerformer(kVideo, out.string());
  ASSERT_TRUE(audit.ok()) << audit.status().message();
  // The floor, on the shipped clip (the full video: scripts/bench_tracking).
  EXPECT_GE(audit->frames_with_pose, 80) << audit->ToJson();
  EXPECT_GE(audit->person_fraction, 0.97) << audit->ToJson();
  EXPECT_EQ(audit->switches_not_at_track_end, 0) << audit->ToJson();
  EXPECT_EQ(audit->jumps, 0) << audit->ToJson();
  EXPECT_EQ(audit->switches, tracking.at("switches").get<int>());
}

TEST(TrackingCli, AllWritesPosesAndBvhPerLongTrack) {
  const fs::path out = kTmp / "all";
  std::string log;
  ASSERT_EQ(
      RunCli("solve " + kVideo + " --out " + out.string() + " --performer all --no-overlays", &log),
      0)
      << log;
  const nlohmann::json tracking = Tracking(out);
  ASSERT_GE(tracking.at("performers").size(), 3u) << tracking.dump(2);
  for (const auto& p : tracking.at("performers")) {
    const int id = p.at("track").get<int>();
    const auto& segment = p.at("followed").at(0);
    const fs::path dir = out / "performers" / std::to_string(id);
    EXPECT_EQ(CountLines(dir / "poses.jsonl"),
              static_cast<size_t>(segment.at("last_frame").get<int>() -
                                  segment.at("first_frame").get<int>() + 1))
        << dir;
    EXPECT_TRUE(fs::is_regular_file(dir / "motion.bvh")) << dir;
    // The first pose line is the track's first frame.
    std::ifstream poses(dir / "poses.jsonl");
    std::string first;
    std::getline(poses, first);
    EXPECT_EQ(nlohmann::json::parse(first).at("frame"), segment.at("first_frame")) << dir;
  }
}

TEST(TrackingCli, SameInputGivesIdenticalTrackFiles) {
  std::string log;
  for (const char* name : {"det_a", "det_b"}) {
    ASSERT_EQ(RunCli("solve " + kVideo + " --out " + (kTmp / name).string() +
                         " --no-overlays --set performer.min_track_frames=10",
                     &log),
              0)
        << log;
  }
  for (const char* file : {"tracks.jsonl", "solve.json"}) {
    EXPECT_TRUE(ReadFileToString((kTmp / "det_a" / file).string()).value() ==
                ReadFileToString((kTmp / "det_b" / file).string()).value())
        << file;
  }
  // Poses too, but for the per-frame timings.
  std::ifstream a(kTmp / "det_a" / "poses.jsonl"), b(kTmp / "det_b" / "poses.jsonl");
  std::string la, lb;
  int lines = 0;
  while (std::getline(a, la) && std::getline(b, lb)) {
    nlohmann::json ja = nlohmann::json::parse(la), jb = nlohmann::json::parse(lb);
    ja.erase("time_ms");
    jb.erase("time_ms");
    EXPECT_TRUE(ja == jb) << "poses.jsonl line " << lines + 1;
    ++lines;
  }
  EXPECT_EQ(lines, 100);
}

TEST(TrackingCli, BadPerformerValuesExitNonZeroNamingThem) {
  std::string log;
  const std::string base = "solve " + kVideo + " --out " + (kTmp / "bad").string() + " ";
  EXPECT_NE(RunCli(base + "--performer 999", &log), 0);
  EXPECT_NE(log.find("performer 999: no such track"), std::string::npos) << log;
  EXPECT_NE(RunCli(base + "--performer walker", &log), 0);
  EXPECT_NE(log.find("'walker'"), std::string::npos) << log;
  EXPECT_NE(RunCli(base + "--set performer.min_track_frames=0", &log), 0);
  EXPECT_NE(log.find("performer.min_track_frames = 0"), std::string::npos) << log;
  const fs::path inputs = kTmp / "inputs.yaml";
  ASSERT_TRUE(
      WriteFileAtomic(inputs.string(), "keyframes:\n  - frame: 0\n    orientation: right\n").ok());
  EXPECT_NE(RunCli(base + "--performer all --inputs " + inputs.string(), &log), 0);
  EXPECT_NE(log.find("--performer all"), std::string::npos) << log;
}

}  // namespace
}  // namespace silmocap
