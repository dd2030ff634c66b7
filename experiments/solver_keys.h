// The `solver.` keys of config files and of `silmocap solve --set key=value`: one table mapping
// every SolverOptions field to a dotted key, with type-checked setters.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/status.h"
#include "solver/solve_pipeline.h"

namespace silmocap {

// Sets one option from its text form. `key` may be given with or without the "solver." prefix
// ("solver.fit2d.angle_divisions" or "fit2d.angle_divisions"). After setting, the options are
// validated, so out-of-range values fail with the Validate() message. Errors:
//   "unknown key 'solver.x'"
//   "solver.fit2d.angle_divisions = 'abc': not an integer"
//   "fit2d.angle_divisions = 0: must be >= 2"
// On error `options` is left unchanged.
Status SetSolverOption(SolverOptions* options, const std::string& key, const std::string& value);

// Every key ("solver.background.method", ...) with its current value in the text form
// SetSolverOption accepts, in a fixed order (for writing resolved configs).
std::vector<std::pair<std::string, std::string>> ListSolverOptions(const SolverOptions& options);

}  // namespace silmocap
