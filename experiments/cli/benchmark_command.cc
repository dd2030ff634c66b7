// `silmocap benchmark SUITE.yaml --out DIR [--jobs N] [--backend local|slurm] [--slurm-arg=ARG
//      ...] [--max-parallel N] [--cache DIR] [--no-reports] [--aggregate-only]`.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "experiments/cli/commands.h"
#include "experiments/sweep/benchmark.h"

namespace silmocap {
namespace {

int RunBenchmarkCommand(const std::string& file,
                        const BenchmarkOptions& options,
                        bool aggregate_only) {
  StatusOr<BenchmarkSuite> suite = LoadSuiteFile(file);
  if (!suite.ok()) {
    std::fprintf(stderr, "silmocap benchmark: %s\n", suite.status().message().c_str());
    return 2;
  }
  if (aggregate_only) {
    StatusOr<std::vector<PlannedCondition>> planned = PlanSuite(*suite, options.source_dir);
    Status s = planned.ok() ? AggregateBenchmark(*suite, *planned, options.sweep.out_dir, 0.0)
                            : planned.status();
    if (!s.ok()) std::fprintf(stderr, "silmocap benchmark: %s\n", s.message().c_str());
    return s.ok() ? 0 : 1;
  }
  StatusOr<BenchmarkRunResult> result = RunBenchmark(*suite, options);
  if (!result.ok()) {
    std::fprintf(stderr, "silmocap benchmark: %s\n", result.status().message().c_str());
    return 1;
  }
  std::printf(
      "benchmark %s: %d conditions (%d already finished, %d ran) in %.0f s -> %s/BENCHMARK.md\n",
      suite->name.c_str(),
      result->conditions,
      result->skipped,
      result->ran,
      result->seconds,
      options.sweep.out_dir.c_str());
  return 0;
}

}  // namespace

void AddBenchmarkCommand(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "benchmark",
      "Run every condition of a benchmark suite (one `silmocap run` each, in parallel, resumable) "
      "and write benchmark.json, BENCHMARK.md and benchmark.html");
  struct Args {
    std::string file;
    BenchmarkOptions options;
    bool no_reports = false;
    bool aggregate_only = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("suite", args->file, "suite file (YAML, e.g. experiments/suites/test.yaml)")
      ->required();
  cmd->add_option("--out", args->options.sweep.out_dir, "benchmark folder")->required();
  cmd->add_option("--jobs", args->options.sweep.jobs, "conditions at once (0 = all cores)")
      ->capture_default_str();
  cmd->add_option("--cache", args->options.sweep.cache_dir, "render cache (default results/cache)");
  cmd->add_option("--backend", args->options.sweep.backend, "where conditions run: local | slurm")
      ->capture_default_str();
  cmd->add_option("--slurm-arg",
                  args->options.sweep.slurm_args,
                  "an extra sbatch argument, e.g. --slurm-arg=--partition=X (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--max-parallel",
                  args->options.sweep.max_parallel,
                  "slurm: array tasks running at once (0 = no limit)");
  cmd->add_flag("--no-reports", args->no_reports, "no report.html per condition");
  cmd->add_flag("--aggregate-only", args->aggregate_only, "only rebuild the tables from the runs");
  cmd->callback([args, exit_code]() {
    args->options.sweep.reports = !args->no_reports;
    *exit_code = RunBenchmarkCommand(args->file, args->options, args->aggregate_only);
  });
}

}  // namespace silmocap
