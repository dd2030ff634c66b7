#include "experiments/sweep/benchmark.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "experiments/config/build_info.h"
#include "experiments/report/benchmark_page.h"
#include "experiments/report/benchmark_stats.h"
#include "experiments/report/benchmark_tables.h"
#include "experiments/run/render_cache.h"
#include "experiments/sweep/sweep.h"

namespace silmocap {
namespace fs = std::filesystem;
namespace {

using Json = nlohmann::ordered_json;

Json NumberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

// The sweep that runs the conditions: the base config and one list point per condition (its
// overrides, in order), so that the sweep's hash of each point is the condition's ConfigHash.
SweepSpec SuiteSweep(const BenchmarkSuite& suite, const std::vector<PlannedCondition>& planned) {
  SweepSpec spec;
  spec.name = suite.name;
  spec.sequences = {suite.base};
  for (const PlannedCondition& c : planned) spec.list.push_back(c.overrides);
  return spec;
}

std::vector<ConditionRun> ReadConditionRuns(const std::vector<PlannedCondition>& planned,
                                            const std::string& out_dir) {
  std::vector<ConditionRun> runs;
  for (const PlannedCondition& c : planned) {
    ConditionRun r;
    r.name = c.name;
    r.labels = c.labels;
    r.run_dir = fs::absolute(fs::path(out_dir) / "runs" / ConfigHash(c.config)).string();
    StatusOr<RunSummary> s = ReadRunSummary(r.run_dir);
    r.finished = s.ok();
    if (s.ok()) r.summary = std::move(s).value();
    runs.push_back(std::move(r));
  }
  return runs;
}

Json StatJson(const Stat& s) {
  return Json{{"n", s.n},
              {"mean", NumberOrNull(s.mean)},
              {"median", NumberOrNull(s.median)},
              {"worst", NumberOrNull(s.worst)}};
}

Json GroupJson(const GroupStats& g) {
  Json metrics = Json::object();
  for (size_t i = 0; i < BenchmarkMetrics().size(); ++i) {
    metrics[BenchmarkMetrics()[i].name] = StatJson(g.metrics[i]);
  }
  return Json{{"conditions", g.conditions}, {"metrics", metrics}};
}

Json LabelsJson(const ConditionLabels& l) {
  return Json{{"clip", l.clip},
              {"kind", l.kind},
              {"look", l.look},
              {"camera", l.camera},
              {"azimuth_deg", l.azimuth_deg},
              {"azimuth_band", l.azimuth_band},
              {"elevation_deg", l.elevation_deg},
              {"background", l.background},
              {"noise", l.noise},
              {"peers", l.peers}};
}

// A condition: its labels, its run folder and every method's summary as `run` wrote it.
StatusOr<Json> ConditionJson(const ConditionRun& r, const std::string& out_dir) {
  std::error_code ec;
  Json c{{"name", r.name},
         {"labels", LabelsJson(r.labels)},
         {"run", fs::relative(r.run_dir, out_dir, ec).string()},
         {"finished", r.finished}};
  if (!r.finished) return c;
  const std::string path = (fs::path(r.run_dir) / "summary.json").string();
  SILMOCAP_ASSIGN_OR_RETURN(const std::string text, ReadFileToString(path));
  const Json summary = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (summary.is_discarded() || !summary.is_object()) return DataLoss("{}: malformed JSON", path);
  c["config_hash"] = summary.value("config_hash", "");
  c["render_hash"] = summary.value("render_hash", "");
  c["frames"] = summary.value("frames", 0);
  c["input_ratio"] = summary.value("input_ratio", Json(nullptr));
  c["methods"] = summary.value("methods", Json::object());
  return c;
}

Json MethodJson(const MethodStats& m) {
  Json breakdowns = Json::object();
  for (size_t b = 0; b < BreakdownNames().size(); ++b) {
    Json groups = Json::object();
    for (const GroupStats& g : m.breakdowns[b]) groups[g.group] = GroupJson(g);
    breakdowns[BreakdownNames()[b]] = groups;
  }
  return Json{{"peer", m.peer}, {"overall", GroupJson(m.overall)}, {"by", breakdowns}};
}

StatusOr<std::string> BenchmarkJson(const BenchmarkSuite& suite,
                                    const std::vector<ConditionRun>& runs,
                                    const std::vector<MethodStats>& stats,
                                    const BenchmarkProvenance& provenance,
                                    const std::string& out_dir) {
  Json conditions = Json::array();
  for (const ConditionRun& r : runs) {
    SILMOCAP_ASSIGN_OR_RETURN(Json c, ConditionJson(r, out_dir));
    conditions.push_back(std::move(c));
  }
  Json methods = Json::object();
  for (const MethodStats& m : stats) methods[m.method] = MethodJson(m);
  Json metric_list = Json::array();
  for (const BenchmarkMetric& m : BenchmarkMetrics()) {
    metric_list.push_back(
        {{"name", m.name},
         {"label", m.label},
         {"direction", m.lower_is_better ? "lower_is_better" : "higher_is_better"}});
  }
  const Json root{{"suite", suite.name},
                  {"split", suite.split},
                  {"file", suite.path},
                  {"seed", suite.seed},
                  {"git_revision", provenance.git_revision},
                  {"time_s", provenance.seconds},
                  {"metrics", metric_list},
                  {"methods", methods},
                  {"conditions", conditions}};
  return root.dump(1) + "\n";
}

}  // namespace

Status BenchmarkOptions::Validate() const {
  if (sweep.out_dir.empty()) return InvalidArgument("benchmark: --out must name a folder");
  if (sweep.jobs < 0) {
    return InvalidArgument("benchmark: --jobs = {}: must be >= 0 (0 = all cores)", sweep.jobs);
  }
  if (sweep.backend != "local" && sweep.backend != "slurm") {
    return InvalidArgument("benchmark: --backend {}: expected local or slurm", sweep.backend);
  }
  return Status::Ok();
}

Status AggregateBenchmark(const BenchmarkSuite& suite,
                          const std::vector<PlannedCondition>& planned,
                          const std::string& out_dir,
                          double seconds) {
  const std::vector<ConditionRun> runs = ReadConditionRuns(planned, out_dir);
  const std::vector<MethodStats> stats = ComputeBenchmarkStats(runs, suite.peers);
  BenchmarkProvenance provenance;
  provenance.command = fmt::format("silmocap benchmark {} --out {}", suite.path, out_dir);
  provenance.git_revision = GitRevision(SourceDir());
  provenance.seconds = seconds;
  const fs::path dir(out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Internal("benchmark: cannot create {}: {}", out_dir, ec.message());
  SILMOCAP_ASSIGN_OR_RETURN(const std::string json,
                            BenchmarkJson(suite, runs, stats, provenance, out_dir));
  SILMOCAP_RETURN_IF_ERROR(WriteFileAtomic((dir / "benchmark.json").string(), json));
  SILMOCAP_RETURN_IF_ERROR(WriteFileAtomic((dir / "BENCHMARK.md").string(),
                                           BenchmarkMarkdown(suite, runs, stats, provenance)));
  return WriteFileAtomic((dir / "benchmark.html").string(),
                         BenchmarkHtml(suite, runs, stats, provenance, out_dir));
}

StatusOr<BenchmarkRunResult> RunBenchmark(const BenchmarkSuite& suite,
                                          const BenchmarkOptions& options) {
  SILMOCAP_RETURN_IF_ERROR(options.Validate());
  const auto start = std::chrono::steady_clock::now();
  SILMOCAP_ASSIGN_OR_RETURN(const std::vector<PlannedCondition> planned,
                            PlanSuite(suite, options.source_dir));
  StatusOr<SweepResult> ran = RunSweep(SuiteSweep(suite, planned), options.sweep);
  BenchmarkRunResult result;
  result.conditions = static_cast<int>(planned.size());
  if (ran.ok()) {
    result.skipped = ran->skipped;
    result.ran = ran->ran;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Failed runs (kInternal after the sweep aggregated) still leave the finished conditions'
  // tables; any other error stopped the sweep before it ran anything.
  if (ran.ok() || ran.status().code() == StatusCode::kInternal) {
    SILMOCAP_RETURN_IF_ERROR(
        AggregateBenchmark(suite, planned, options.sweep.out_dir, result.seconds));
  }
  if (!ran.ok()) return ran.status().WithContext("benchmark " + suite.name);
  return result;
}

}  // namespace silmocap
