// The command line of a generated solver: `return singc::solver_main(argc, argv, model());`.
#pragma once

#include <singc/model.hpp>

namespace singc {

/// Parses the arguments, solves the chosen set and writes the solution boxes. Returns 0 on
/// success, 2 for a usage error, 1 for a failure during the run; errors are one `error:` line
/// on stderr. Never throws.
int solver_main(int argc, char** argv, const Model& model);

}  // namespace singc
