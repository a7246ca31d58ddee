// Private to the runtime: a solver's `clearance` run, from its options to its report.
#pragma once

#include <singc/model.hpp>

#include "cli/cli_options.hpp"

namespace singc::detail {

/// Binds the C-space and the boundary, bounds the distance from --at to the boundary, prints
/// the interval and the nearest configuration (stdout, or JSON with --format json / --out
/// FILE.json) and a summary on stderr. Exit code 0, or 3 when a limit stopped it first.
int run_clearance(const Model& model, const CliOptions& options);

}  // namespace singc::detail
