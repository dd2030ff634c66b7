// End-to-end tests of `silmocap benchmark` and of the gate's suite sets: a two-condition suite of
// tiny renders run through the sweep machinery with the real `silmocap` binary.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "experiments/report/report.h"
#include "experiments/sweep/benchmark.h"
#include "experiments/sweep/gate.h"

namespace silmocap {
namespace {
namespace fs = std::filesystem;
using Json = nlohmann::json;

const char kTinySuite[] =
    "name: tiny\n"
    "split: smoke\n"
    "base: experiments/suites/base.yaml\n"
    "seed: 2\n"
    "set: {render.size: 320x240, keyframes: \"every:5\"}\n"
    "clips:\n"
    "  walk: {kind: walk, motion.path: data/mocap/131_01.bvh, motion.frames: \"100:120\"}\n"
    "  salsa: {kind: dance, motion.path: data/mocap/60_01_scaled.bvh, motion.frames: "
    "\"50:110:3\"}\n"
    "conditions:\n"
    "  - {clip: walk, render.azimuth_deg: 90}\n"
    "  - {clip: salsa, render.azimuth_deg: 0, render.camera: perspective}\n";

fs::path Scratch(const std::string& name) {
  fs::path p = fs::path(testing::TempDir()) /
               ("silmocap_benchmark_e2e_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string Cache() {
  return (fs::path(testing::TempDir()) / "silmocap_benchmark_e2e_cache").string();
}

std::string Binary() { return std::string(SILMOCAP_BINARY_DIR) + "/silmocap"; }

Json ReadJson(const fs::path& p) {
  StatusOr<std::string> text = ReadFileToString(p.string());
  EXPECT_TRUE(text.ok()) << p;
  return text.ok() ? Json::parse(*text) : Json();
}

TEST(Benchmark, RunsEveryConditionAggregatesAndResumes) {
  const fs::path dir = Scratch("run");
  const fs::path suite_path = dir / "tiny.yaml";
  ASSERT_TRUE(WriteFileAtomic(suite_path.string(), kTinySuite).ok());
  StatusOr<BenchmarkSuite> suite = LoadSuiteFile(suite_path.string());
  ASSERT_TRUE(suite.ok()) << suite.status().message();
  BenchmarkOptions options;
  options.sweep.out_dir = (dir / "out").string();
  options.sweep.cache_dir = Cache();
  options.sweep.show_progress = false;
  options.sweep.silmocap_binary = Binary();
  StatusOr<BenchmarkRunResult> first = RunBenchmark(*suite, options);
  ASSERT_TRUE(first.ok()) << first.status().message();
  EXPECT_EQ(first->conditions, 2);
  EXPECT_EQ(first->ran, 2);

  const Json b = ReadJson(fs::path(options.sweep.out_dir) / "benchmark.json");
  ASSERT_EQ(b["conditions"].size(), 2u);
  // Each condition carries its run's own summary; the mean over conditions is the mean of the
  // values in the run folders.
  double sum = 0.0;
  for (const Json& c : b["conditions"]) {
    ASSERT_TRUE(c["finished"].get<bool>());
    const Json run =
        ReadJson(fs::path(options.sweep.out_dir) / c["run"].get<std::string>() / "summary.json");
    const double v = run["methods"]["ours"]["mpjae_deg.mean"].get<double>();
    EXPECT_DOUBLE_EQ(c["methods"]["ours"]["mpjae_deg.mean"].get<double>(), v);
    sum += v;
    EXPECT_TRUE(
        fs::exists(fs::path(options.sweep.out_dir) / c["run"].get<std::string>() / "report.html"));
  }
  const Json& ours = b["methods"]["ours"]["overall"]["metrics"]["mpjae_deg"];
  EXPECT_EQ(ours["n"].get<int>(), 2);
  EXPECT_NEAR(ours["mean"].get<double>(), sum / 2.0, 1e-9);
  EXPECT_TRUE(b["methods"]["ours"]["by"]["clip kind"].contains("dance"));
  EXPECT_TRUE(b["methods"]["ours"]["by"]["camera"].contains("perspective"));

  const std::string html = ReadFileToString(options.sweep.out_dir + "/benchmark.html").value();
  EXPECT_NE(html.find("/report.html\">"), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  const std::string md = ReadFileToString(options.sweep.out_dir + "/BENCHMARK.md").value();
  EXPECT_NE(md.find("2 of 2 conditions finished"), std::string::npos);

  // A second invocation runs nothing and writes the same statistics.
  StatusOr<BenchmarkRunResult> second = RunBenchmark(*suite, options);
  ASSERT_TRUE(second.ok()) << second.status().message();
  EXPECT_EQ(second->skipped, 2);
  EXPECT_EQ(second->ran, 0);
  const Json again = ReadJson(fs::path(options.sweep.out_dir) / "benchmark.json");
  EXPECT_EQ(again["methods"], b["methods"]);
  EXPECT_EQ(again["conditions"], b["conditions"]);
}

TEST(Benchmark, ABadConditionIsAnErrorBeforeAnythingRuns) {
  const fs::path dir = Scratch("bad");
  std::string text = kTinySuite;
  text += "  - {clip: walk, render.azimuth_dge: 10}\n";
  StatusOr<BenchmarkSuite> suite = LoadSuiteString(text, "bad.yaml");
  ASSERT_TRUE(suite.ok()) << suite.status().message();
  BenchmarkOptions options;
  options.sweep.out_dir = (dir / "out").string();
  options.sweep.cache_dir = Cache();
  options.sweep.show_progress = false;
  options.sweep.silmocap_binary = Binary();
  StatusOr<BenchmarkRunResult> r = RunBenchmark(*suite, options);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("bad.yaml:12: condition"), std::string::npos)
      << r.status().message();
  EXPECT_NE(r.status().message().find("render.azimuth_dge"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out" / "runs"));
}

TEST(GateSuite, TheMeansOverASuiteAreGatedAndAWorseSettingFails) {
  const fs::path dir = Scratch("gate");
  const fs::path suite_path = dir / "tiny.yaml";
  ASSERT_TRUE(WriteFileAtomic(suite_path.string(), kTinySuite).ok());
  fs::create_directories(dir / "golden");
  const Json start = {{"suite", suite_path.string()}};
  ASSERT_TRUE(WriteFileAtomic((dir / "golden" / "tiny.golden.json").string(), start.dump()).ok());
  GateOptions options;
  options.golden_dir = (dir / "golden").string();
  options.work_dir = (dir / "work").string();
  options.cache_dir = Cache();
  options.show_progress = false;
  options.silmocap_binary = Binary();

  StatusOr<GateResult> missing = RunGate(options);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("no golden metrics"), std::string::npos);

  options.update = true;
  StatusOr<GateResult> golden = RunGate(options);
  ASSERT_TRUE(golden.ok()) << golden.status().message();
  EXPECT_TRUE(golden->pass);
  const Json written = ReadJson(dir / "golden" / "tiny.golden.json");
  ASSERT_TRUE(written.contains("metrics"));
  EXPECT_GE(written["metrics"].size(), 5u);
  EXPECT_EQ(written["metrics"][0]["metric"], "methods.paper_auto.mpjae_deg.mean");
  EXPECT_TRUE(written["metrics"][0]["golden"].is_number());

  options.update = false;
  StatusOr<GateResult> same = RunGate(options);
  ASSERT_TRUE(same.ok()) << same.status().message();
  EXPECT_TRUE(same->pass) << same->Table();

  // The paper's Algorithm 1 with 2 divisions (its search cannot narrow) is worse on the means.
  options.overrides = {"solver.fit2d.angle_divisions=2"};
  StatusOr<GateResult> worse = RunGate(options);
  ASSERT_TRUE(worse.ok()) << worse.status().message();
  EXPECT_FALSE(worse->pass) << worse->Table();
}

}  // namespace
}  // namespace silmocap
