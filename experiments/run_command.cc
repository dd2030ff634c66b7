// placeholder: filled by its owner
#include <CLI/CLI.hpp>

#include "experiments/commands.h"

namespace silmocap {

void AddRunCommand(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("run", "(not yet implemented)");
  cmd->callback([exit_code]() { *exit_code = 2; });
}

}  // namespace silmocap
