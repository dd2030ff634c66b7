// `silmocap sweep SWEEP.yaml --out DIR [--jobs N] [--aggregate-only]`.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "experiments/commands.h"
#include "experiments/sweep.h"

namespace silmocap {

void AddSweepCommand(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("sweep",
                                 "Run a parameter sweep (one `silmocap run` per point, "
                                 "resumable) and aggregate sweep.csv / sweep.md");
  struct Args {
    std::string file;
    SweepOptions options;
    bool aggregate_only = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("sweep", args->file, "sweep file (YAML)")->required();
  cmd->add_option("--out", args->options.out_dir, "sweep folder")->required();
  cmd->add_option("--jobs", args->options.jobs, "parallel runs (0 = all cores)")
      ->capture_default_str();
  cmd->add_option("--cache", args->options.cache_dir, "render cache (default results/cache)");
  cmd->add_flag("--aggregate-only", args->aggregate_only, "only rebuild sweep.csv / sweep.md");
  cmd->callback([args, exit_code]() {
    StatusOr<SweepSpec> spec = LoadSweepFile(args->file);
    if (!spec.ok()) {
      std::fprintf(stderr, "silmocap sweep: %s\n", spec.status().message().c_str());
      *exit_code = 2;
      return;
    }
    if (args->aggregate_only) {
      Status s = AggregateSweep(*spec, args->options.out_dir);
      if (!s.ok()) std::fprintf(stderr, "silmocap sweep: %s\n", s.message().c_str());
      *exit_code = s.ok() ? 0 : 1;
      return;
    }
    StatusOr<SweepResult> result = RunSweep(*spec, args->options);
    if (!result.ok()) {
      std::fprintf(stderr, "silmocap sweep: %s\n", result.status().message().c_str());
      *exit_code = 1;
      return;
    }
    std::printf("sweep %s: %d runs planned, %d already finished, %d ran -> %s/sweep.csv\n",
                spec->name.c_str(),
                result->planned,
                result->skipped,
                result->ran,
                args->options.out_dir.c_str());
    *exit_code = 0;
  });
}

}  // namespace silmocap
