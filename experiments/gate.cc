#include "experiments/gate.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/frame_records.h"
#include "experiments/build_info.h"
#include "experiments/config.h"
#include "experiments/report.h"
#include "experiments/run_experiment.h"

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

StatusOr<GateResult> RunGate(const GateOptions& options) {
  SILMOCAP_RETURN_IF_ERROR(options.Validate());
  const fs::path golden_dir = options.golden_dir.empty()
                                  ? fs::path(SourceDir()) / "results" / "golden"
                                  : fs::path(options.golden_dir);
  const fs::path work_dir = options.work_dir.empty() ? fs::path(SourceDir()) / "results" / "gate"
                                                     : fs::path(options.work_dir);
  std::vector<fs::path> configs;
  std::error_code ec;
  for (fs::directory_iterator it(golden_dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".yaml") configs.push_back(it->path());
  }
  if (ec) return NotFound("gate: cannot read {}: {}", golden_dir.string(), ec.message());
  if (configs.empty()) return NotFound("gate: no gate configs (*.yaml) in {}", golden_dir.string());
  std::sort(configs.begin(), configs.end());  // a stable table order

  GateResult result;
  for (const fs::path& config_path : configs) {
    const std::string name = config_path.stem().string();
    SILMOCAP_ASSIGN_OR_RETURN(ExperimentConfig config, LoadConfigFile(config_path.string()));
    SILMOCAP_RETURN_IF_ERROR(ApplyOverrides(&config, options.overrides));
    RunOptions run;
    run.out_dir = (work_dir / name).string();
    run.cache_dir = options.cache_dir;
    run.show_progress = options.show_progress;
    StatusOr<RunResult> ran = RunExperiment(config, run);
    if (!ran.ok()) return ran.status().WithContext("gate " + config_path.string());
    SILMOCAP_ASSIGN_OR_RETURN(RunSummary summary, ReadRunSummary(run.out_dir));

    const fs::path golden_path = golden_dir / (name + ".golden.json");
    Json golden;
    const bool have_golden = fs::exists(golden_path, ec);
    if (have_golden) {
      SILMOCAP_ASSIGN_OR_RETURN(std::string text, ReadFileToString(golden_path.string()));
      golden = Json::parse(text, nullptr, /*allow_exceptions=*/false);
      if (golden.is_discarded() || !golden.is_object() || !golden.contains("metrics") ||
          !golden["metrics"].is_array()) {
        return DataLoss("{}: malformed golden file (expected {{\"metrics\": [...]}})",
                        golden_path.string());
      }
    } else if (!options.update) {
      return NotFound("{}: no golden file; create it with `silmocap gate --update`",
                      golden_path.string());
    }

    if (options.update) {
      Json metrics = Json::array();
      auto add = [&](const std::string& metric, bool lower, double tolerance) {
        metrics.push_back({{"metric", metric},
                           {"golden", NumberOrNull(summary.Get(metric))},
                           {"tolerance", tolerance},
                           {"direction", lower ? "lower_is_better" : "higher_is_better"}});
      };
      if (have_golden) {
        // Keep the chosen metrics, tolerances and directions; only the golden values change.
        for (const Json& m : golden["metrics"]) {
          add(m.value("metric", ""),
              m.value("direction", "") != "higher_is_better",
              m.value("tolerance", 0.0));
        }
      } else {
        for (const MetricSpec& spec : kDefaultMetrics) {
          const double g = summary.Get(spec.metric);
          const double tol = std::max(spec.abs_tolerance,
                                      std::isfinite(g) ? spec.rel_tolerance * std::abs(g) : 0.0);
          add(spec.metric, spec.lower_is_better, std::round(tol * 1e4) / 1e4);
        }
      }
      golden = Json{{"config", config_path.filename().string()},
                    {"git_revision", GitRevision(SourceDir())},
                    {"metrics", metrics}};
      SILMOCAP_RETURN_IF_ERROR(WriteFileAtomic(golden_path.string(), golden.dump(2) + "\n"));
      result.updated = true;
    }

    int index = 0;
    for (const Json& m : golden["metrics"]) {
      const std::string where = fmt::format("{}: metrics[{}]", golden_path.string(), index++);
      if (!m.is_object() || !m.contains("metric") || !m["metric"].is_string() ||
          !m.contains("tolerance") || !m["tolerance"].is_number() || !m.contains("golden")) {
        return DataLoss("{}: expected {{metric, golden, tolerance, direction}}", where);
      }
      GateRow row;
      row.config = name;
      row.metric = m["metric"].get<std::string>();
      row.golden = m["golden"].is_number() ? m["golden"].get<double>() : NAN;
      row.tolerance = m["tolerance"].get<double>();
      const std::string direction = m.value("direction", "lower_is_better");
      if (direction != "lower_is_better" && direction != "higher_is_better") {
        return DataLoss(
            "{}: direction = {}: must be lower_is_better or higher_is_better", where, direction);
      }
      row.lower_is_better = direction == "lower_is_better";
      row.now = summary.Get(row.metric);
      if (!std::isfinite(row.golden)) {
        row.pass = true;  // nothing to compare against (e.g. no samples when the golden was made)
      } else if (!std::isfinite(row.now)) {
        row.pass = false;  // a metric that disappeared is a regression
      } else if (row.lower_is_better) {
        row.pass = row.now <= row.golden + row.tolerance;
      } else {
        row.pass = row.now >= row.golden - row.tolerance;
      }
      result.pass = result.pass && row.pass;
      result.rows.push_back(row);
    }
  }
  return result;
}

}  // namespace silmocap
