#include "experiments/sweep/gate.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>

#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/frame_records.h"
#include "experiments/config/build_info.h"
#include "experiments/config/config.h"
#include "experiments/config/data_paths.h"
#include "experiments/run/run_experiment.h"
#include "experiments/run/run_summary.h"
#include "experiments/sweep/benchmark.h"

namespace silmocap {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

struct MetricSpec {
  const char* metric;
  bool lower_is_better;
  double abs_tolerance;  // tolerance = max(abs, rel * |golden|) when a golden file is created
  double rel_tolerance;
};

// The metrics a new golden file gates on. Tolerances are wider than run-to-run noise (the runs are
// deterministic, so noise only comes from compiler/library changes) and narrower than the effect
// of a real regression such as Algorithm 1 with 2 divisions.
constexpr MetricSpec kDefaultMetrics[] = {
    // The paper's method (its figures stay reproducible).
    {"methods.paper.mpjae_deg.mean", true, 1.0, 0.10},
    {"methods.paper.keyframes.mpjae_deg.mean", true, 1.0, 0.10},
    {"methods.paper_auto.mpjae_deg.mean", true, 1.0, 0.10},
    {"methods.paper.joint2d_err_pct_height.median", true, 0.3, 0.10},
    {"methods.paper_auto.joint2d_err_pct_height.median", true, 0.3, 0.10},
    {"methods.paper.pa_mpjpe_pct_height.mean", true, 0.5, 0.10},
    {"methods.paper.pck_0.05", false, 0.03, 0.05},
    {"methods.paper.inputs", true, 2.0, 0.10},
    {"methods.paper.silhouette_iou.mean", false, 0.02, 0.0},
    // The sequence solver, without and with its user.
    {"methods.ours_auto.mpjae_deg.mean", true, 1.0, 0.10},
    {"methods.ours_auto.joint2d_err_pct_height.median", true, 0.3, 0.10},
    {"methods.ours_auto.depth_dir_error_rate", true, 0.03, 0.10},
    {"methods.ours_auto.orientation_accuracy", false, 0.05, 0.0},
    {"methods.ours_auto.torso_yaw_err_deg.median", true, 5.0, 0.20},
    {"methods.ours.mpjae_deg.mean", true, 1.0, 0.10},
    {"methods.ours.pa_mpjpe_pct_height.mean", true, 0.5, 0.10},
    {"methods.ours.inputs", true, 2.0, 0.10},
    // The baseline.
    {"methods.taylor.mpjae_deg.mean", true, 1.0, 0.10},
};

std::string Fmt(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "nan"; }

Json NumberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

Status GateOptions::Validate() const {
  for (const std::string& o : overrides) {
    if (o.find('=') == std::string::npos) return InvalidArgument("--set {}: expected key=value", o);
  }
  return Status::Ok();
}

std::string GateResult::Table() const {
  size_t w = 6;
  for (const GateRow& r : rows) w = std::max(w, r.config.size() + 1 + r.metric.size());
  std::string t = fmt::format("{:<{}}  {:>10}  {:>10}  {:>10}  {:<6}  {}\n",
                              "metric",
                              w,
                              "golden",
                              "now",
                              "tolerance",
                              "better",
                              "status");
  for (const GateRow& r : rows) {
    t += fmt::format("{:<{}}  {:>10}  {:>10}  {:>10}  {:<6}  {}\n",
                     r.config + ":" + r.metric,
                     w,
                     Fmt(r.golden),
                     Fmt(r.now),
                     Fmt(r.tolerance),
                     r.lower_is_better ? "lower" : "higher",
                     r.pass ? "ok" : "WORSE");
  }
  t += pass ? "gate: PASS\n"
            : "gate: FAIL (a metric is worse than its golden value beyond tolerance)\n";
  return t;
}

namespace {

// One gate set: a config (NAME.yaml, one run) or a benchmark suite (NAME.golden.json naming it in
// "suite": the means over its conditions), and its golden file.
struct GateSet {
  std::string name;
  fs::path config;  // one of config and suite
  fs::path suite;
  fs::path golden;
};

// The metrics a new golden file of a suite gates on: the means over conditions.
constexpr MetricSpec kDefaultSuiteMetrics[] = {
    {"methods.paper_auto.mpjae_deg.mean", true, 1.0, 0.05},
    {"methods.paper.mpjae_deg.mean", true, 1.0, 0.05},
    {"methods.paper.inputs.mean", true, 2.0, 0.05},
    {"methods.ours_auto.mpjae_deg.mean", true, 1.0, 0.05},
    {"methods.ours_auto.joint2d_err_pct_height.mean", true, 0.3, 0.05},
    {"methods.ours_auto.orientation_accuracy.mean", false, 0.05, 0.0},
    {"methods.ours.mpjae_deg.mean", true, 1.0, 0.05},
    {"methods.ours.inputs.mean", true, 2.0, 0.05},
    {"methods.taylor.mpjae_deg.mean", true, 1.0, 0.05},
};

StatusOr<Json> ReadJsonFile(const fs::path& path) {
  SILMOCAP_ASSIGN_OR_RETURN(std::string text, ReadFileToString(path.string()));
  Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return DataLoss("{}: malformed JSON", path.string());
  return j;
}

// Every NAME.yaml (a config) and every NAME.golden.json with a "suite" (a suite), by name.
StatusOr<std::vector<GateSet>> FindGateSets(const fs::path& golden_dir) {
  std::vector<GateSet> sets;
  std::error_code ec;
  for (fs::directory_iterator it(golden_dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path p = it->path();
    const std::string file = p.filename().string();
    if (p.extension() == ".yaml") {
      sets.push_back({p.stem().string(), p, {}, golden_dir / (p.stem().string() + ".golden.json")});
    } else if (file.size() > 12 && file.ends_with(".golden.json")) {
      SILMOCAP_ASSIGN_OR_RETURN(const Json golden, ReadJsonFile(p));
      if (!golden.contains("suite")) continue;  // a config's golden file
      if (!golden["suite"].is_string()) return DataLoss("{}: suite: expected a file name", file);
      const std::string name = file.substr(0, file.size() - 12);
      sets.push_back(
          {name, {}, ResolveDataPath(golden["suite"].get<std::string>(), SourceDir()), p});
    }
  }
  if (ec) return NotFound("gate: cannot read {}: {}", golden_dir.string(), ec.message());
  if (sets.empty()) return NotFound("gate: no gate sets (*.yaml) in {}", golden_dir.string());
  std::sort(
      sets.begin(), sets.end(), [](const GateSet& a, const GateSet& b) { return a.name < b.name; });
  return sets;
}

// benchmark.json's per-method statistics over all conditions as summary keys
// ("methods.ours.mpjae_deg.mean"), so that both kinds of set are gated by one comparison.
StatusOr<RunSummary> SuiteValues(const fs::path& benchmark_dir) {
  SILMOCAP_ASSIGN_OR_RETURN(const Json b, ReadJsonFile(benchmark_dir / "benchmark.json"));
  RunSummary s;
  s.dir = benchmark_dir.string();
  if (!b.contains("methods") || !b["methods"].is_object()) {
    return DataLoss("{}/benchmark.json: methods: expected an object", benchmark_dir.string());
  }
  for (auto m = b["methods"].begin(); m != b["methods"].end(); ++m) {
    const auto overall = m.value().find("overall");
    if (overall == m.value().end() || !overall->is_object()) continue;
    const auto metrics = overall->find("metrics");
    if (metrics == overall->end() || !metrics->is_object()) continue;
    for (auto metric = metrics->begin(); metric != metrics->end(); ++metric) {
      for (const char* field : {"mean", "median", "worst"}) {
        const auto v = metric->find(field);
        s.values.emplace_back(fmt::format("methods.{}.{}.{}", m.key(), metric.key(), field),
                              v != metric->end() && v->is_number() ? v->get<double>() : NAN);
      }
    }
  }
  return s;
}

StatusOr<RunSummary> RunGateSet(const GateSet& set,
                                const GateOptions& options,
                                const fs::path& work) {
  const fs::path out = work / set.name;
  if (!set.config.empty()) {
    SILMOCAP_ASSIGN_OR_RETURN(ExperimentConfig config, LoadConfigFile(set.config.string()));
    SILMOCAP_RETURN_IF_ERROR(ApplyOverrides(&config, options.overrides));
    RunOptions run;
    run.out_dir = out.string();
    run.cache_dir = options.cache_dir;
    run.show_progress = options.show_progress;
    StatusOr<RunResult> ran = RunExperiment(config, run);
    if (!ran.ok()) return ran.status().WithContext("gate " + set.config.string());
    return ReadRunSummary(run.out_dir);
  }
  SILMOCAP_ASSIGN_OR_RETURN(BenchmarkSuite suite, LoadSuiteFile(set.suite.string()));
  for (const std::string& o : options.overrides) {
    const size_t eq = o.find('=');
    suite.fixed.emplace_back(o.substr(0, eq), o.substr(eq + 1));
  }
  // Fresh runs every time: the benchmark would otherwise reuse finished runs of the same config
  // made by an older build.
  std::error_code ec;
  fs::remove_all(out, ec);
  BenchmarkOptions bench;
  bench.sweep.out_dir = out.string();
  bench.sweep.cache_dir = options.cache_dir;
  bench.sweep.reports = false;
  bench.sweep.show_progress = options.show_progress;
  bench.sweep.silmocap_binary = options.silmocap_binary;
  StatusOr<BenchmarkRunResult> ran = RunBenchmark(suite, bench);
  if (!ran.ok()) return ran.status().WithContext("gate " + set.suite.string());
  return SuiteValues(out);
}

// The golden file as it is, or (with --update) rewritten from `now`: an existing file keeps its
// metrics, tolerances and directions; a new one takes the defaults for its kind of set.
StatusOr<Json> LoadOrUpdateGolden(const GateSet& set, const RunSummary& now, bool update) {
  std::error_code ec;
  Json golden;
  if (fs::exists(set.golden, ec)) {
    SILMOCAP_ASSIGN_OR_RETURN(golden, ReadJsonFile(set.golden));
  }
  // A suite's golden file may start as {"suite": FILE} alone, for --update to fill.
  const bool have = golden.contains("metrics");
  if (have && !golden["metrics"].is_array()) {
    return DataLoss("{}: metrics: expected a list", set.golden.string());
  }
  if (!have && !update) {
    return NotFound("{}: no golden metrics; create them with `silmocap gate --update`",
                    set.golden.string());
  }
  if (!update) return golden;
  Json metrics = Json::array();
  auto add = [&](const std::string& metric, bool lower, double tolerance) {
    metrics.push_back({{"metric", metric},
                       {"golden", NumberOrNull(now.Get(metric))},
                       {"tolerance", tolerance},
                       {"direction", lower ? "lower_is_better" : "higher_is_better"}});
  };
  if (have) {
    for (const Json& m : golden["metrics"]) {
      add(m.value("metric", ""),
          m.value("direction", "") != "higher_is_better",
          m.value("tolerance", 0.0));
    }
  } else {
    const bool suite = !set.suite.empty();
    for (const MetricSpec& spec : suite ? std::span<const MetricSpec>(kDefaultSuiteMetrics)
                                        : std::span<const MetricSpec>(kDefaultMetrics)) {
      const double g = now.Get(spec.metric);
      const double tol =
          std::max(spec.abs_tolerance, std::isfinite(g) ? spec.rel_tolerance * std::abs(g) : 0.0);
      add(spec.metric, spec.lower_is_better, std::round(tol * 1e4) / 1e4);
    }
  }
  Json out{{"config", set.config.empty() ? std::string() : set.config.filename().string()}};
  if (!set.suite.empty()) {
    out = Json{{"suite", fs::relative(set.suite, SourceDir(), ec).string()}};
  }
  out["git_revision"] = GitRevision(SourceDir());
  out["metrics"] = metrics;
  SILMOCAP_RETURN_IF_ERROR(WriteFileAtomic(set.golden.string(), out.dump(2) + "\n"));
  return out;
}

// One row per golden metric, compared with its value now.
StatusOr<std::vector<GateRow>> CompareWithGolden(const GateSet& set,
                                                 const Json& golden,
                                                 const RunSummary& now) {
  std::vector<GateRow> rows;
  int index = 0;
  for (const Json& m : golden["metrics"]) {
    const std::string where = fmt::format("{}: metrics[{}]", set.golden.string(), index++);
    if (!m.is_object() || !m.contains("metric") || !m["metric"].is_string() ||
        !m.contains("tolerance") || !m["tolerance"].is_number() || !m.contains("golden")) {
      return DataLoss("{}: expected {{metric, golden, tolerance, direction}}", where);
    }
    GateRow row;
    row.config = set.name;
    row.metric = m["metric"].get<std::string>();
    row.golden = m["golden"].is_number() ? m["golden"].get<double>() : NAN;
    row.tolerance = m["tolerance"].get<double>();
    const std::string direction = m.value("direction", "lower_is_better");
    if (direction != "lower_is_better" && direction != "higher_is_better") {
      return DataLoss(
          "{}: direction = {}: must be lower_is_better or higher_is_better", where, direction);
    }
    row.lower_is_better = direction == "lower_is_better";
    row.now = now.Get(row.metric);
    if (!std::isfinite(row.golden)) {
      row.pass = true;  // nothing to compare against (e.g. no samples when the golden was made)
    } else if (!std::isfinite(row.now)) {
      row.pass = false;  // a metric that disappeared is a regression
    } else if (row.lower_is_better) {
      row.pass = row.now <= row.golden + row.tolerance;
    } else {
      row.pass = row.now >= row.golden - row.tolerance;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

StatusOr<GateResult> RunGate(const GateOptions& options) {
  SILMOCAP_RETURN_IF_ERROR(options.Validate());
  const fs::path golden_dir = options.golden_dir.empty()
                                  ? fs::path(SourceDir()) / "results" / "golden"
                                  : fs::path(options.golden_dir);
  const fs::path work_dir = options.work_dir.empty() ? fs::path(SourceDir()) / "results" / "gate"
                                                     : fs::path(options.work_dir);
  SILMOCAP_ASSIGN_OR_RETURN(const std::vector<GateSet> sets, FindGateSets(golden_dir));
  GateResult result;
  for (const GateSet& set : sets) {
    SILMOCAP_ASSIGN_OR_RETURN(const RunSummary now, RunGateSet(set, options, work_dir));
    SILMOCAP_ASSIGN_OR_RETURN(const Json golden, LoadOrUpdateGolden(set, now, options.update));
    result.updated = result.updated || options.update;
    SILMOCAP_ASSIGN_OR_RETURN(const std::vector<GateRow> rows, CompareWithGolden(set, golden, now));
    for (const GateRow& row : rows) {
      result.pass = result.pass && row.pass;
      result.rows.push_back(row);
    }
  }
  return result;
}

}  // namespace silmocap
