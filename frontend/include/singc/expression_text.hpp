// Expressions as text in an order that depends only on the expression. GiNaC orders the terms
// of sums and the factors of products by hash values that change from run to run, so its own
// printing would make --emit-equations and the generated code differ between two runs.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace singc {

enum class TextStyle {
  math,  // --emit-equations: exact rationals (decimals where the denominator passes 10^9), x^2, Pi
  cpp,   // generated C++: doubles, x*x, std::sqrt
};

/// The shortest decimal that reads back as `v`, always a floating literal ("1.5", "2.0",
/// "-3.1415926535897931"): the numbers of the generated C++.
std::string shortest_double(double v);

/// The expression with the terms of every sum and the factors of every product sorted by their
/// own text (numbers first in products, last in sums).
std::string expression_text(const GiNaC::ex& e, TextStyle style);

}  // namespace singc
