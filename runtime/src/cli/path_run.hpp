// Private to the runtime: a solver's `path` run, from its options to its report.
#pragma once

#include <singc/model.hpp>

#include "cli/cli_options.hpp"

namespace singc::detail {

/// Binds the C-space and the boundary, finds the path from --from to --to, writes its
/// waypoints as CSV (stdout, or --out FILE) and a summary on stderr. Exit code 0 with a path,
/// 4 when the ends lie apart (the message says which regions, and whether that is proven),
/// 3 when a limit stopped the paving first.
int run_path(const Model& model, const CliOptions& options);

}  // namespace singc::detail
