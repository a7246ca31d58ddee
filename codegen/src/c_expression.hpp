// Printing GiNaC expressions as C++ over the kernel arguments: parameters become p[i],
// variables x[i]. Numbers print as the shortest double that reads back exactly.
#pragma once

#include <ginac/ginac.h>

#include <string>

#include <singc/expression_text.hpp>  // shortest_double, for the emitters
#include <singc/ir.hpp>

namespace singc {

/// Maps the mechanism's parameter symbols to `p[i]` (and, optionally, a system's variables to
/// `x[i]`) for printing.
class CNames {
 public:
  explicit CNames(const ir::Mechanism& mechanism);
  CNames(const ir::Mechanism& mechanism, const ir::QuadraticSystem& system);

  /// A C++ expression of type double.
  std::string print(const GiNaC::ex& e) const;

 private:
  GiNaC::exmap substitution_;
};

/// The value of a variable-free numeric expression as a double.
double to_double(const GiNaC::ex& e);

}  // namespace singc
