// `silmocap benchmark SUITE.yaml --out DIR [--jobs N] [--backend local|slurm]`: every condition
// of a suite (experiments/config/benchmark_suite.h) run as one `silmocap run` through the sweep
// machinery (experiments/sweep/sweep.h: in parallel, resumable, local or Slurm, renders from the
// render cache), then aggregated over the conditions:
//   DIR/benchmark.json  per condition its labels and every method's summary as `run` writes it;
//                       per method the mean, median and worst over conditions of each
//                       BenchmarkMetrics() entry, overall and broken down by camera, azimuth
//                       band, look and clip kind;
//   DIR/BENCHMARK.md    those tables (experiments/report/benchmark_tables.h);
//   DIR/benchmark.html  the tables, one chart per breakdown, a link to each condition's
//                       report.html (experiments/report/benchmark_page.h).
// The runs are DIR/runs/<config hash>/, as a sweep's.
#pragma once

#include <string>
#include <vector>

#include "core/status.h"
#include "experiments/config/benchmark_suite.h"
#include "experiments/sweep/sweep.h"

namespace silmocap {

struct BenchmarkOptions {
  // How the conditions run: a sweep's options (out_dir required: the benchmark folder; jobs are
  // conditions at once). Unlike a sweep's, each condition writes its report.html by default,
  // which benchmark.html links.
  SweepOptions sweep = [] {
    SweepOptions s;
    s.reports = true;
    return s;
  }();
  std::string source_dir;  // "" = the compiled-in source directory
  Status Validate() const;
};

struct BenchmarkRunResult {
  int conditions = 0;
  int skipped = 0;  // finished before this invocation
  int ran = 0;
  double seconds = 0.0;  // this invocation, aggregation included
};

// Plans, runs what is not finished, aggregates. Failed conditions are an error after the
// finished ones are aggregated.
StatusOr<BenchmarkRunResult> RunBenchmark(const BenchmarkSuite& suite,
                                          const BenchmarkOptions& options);

// Aggregates the finished runs of `planned` in `out_dir` into benchmark.json, BENCHMARK.md and
// benchmark.html (atomically). `seconds` is the run time recorded in the files (0 = unknown).
Status AggregateBenchmark(const BenchmarkSuite& suite,
                          const std::vector<PlannedCondition>& planned,
                          const std::string& out_dir,
                          double seconds);

}  // namespace silmocap
