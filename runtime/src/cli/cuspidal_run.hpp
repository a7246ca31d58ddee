// Private to the runtime: a solver's `ik` and `cuspidal` runs, from their options to their
// reports.
#pragma once

#include <singc/model.hpp>

#include "cli/cli_options.hpp"

namespace singc::detail {

/// Every configuration of the pose --at with its aspect: CSV (or JSON by --format or the --out
/// extension) on stdout or --out, a summary on stderr saying whether they are proven all. Exit
/// code 0, 3 when a limit stopped the paving, 2 for a pose that is not one.
int run_ik(const Model& model, const CliOptions& options);

/// Tries --poses poses for two configurations in one aspect: "cuspidal" and the witness on
/// stdout, exit 0; "no witness in N poses", exit 5. --out FILE gets the JSON of either.
int run_cuspidal(const Model& model, const CliOptions& options);

}  // namespace singc::detail
