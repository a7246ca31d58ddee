// Linear relaxations of y = x^2 and z = x y over a box (method.md section 4), with bounds
// relaxed outward so that every cut is valid despite floating-point rounding.
#pragma once

#include <singc/box.hpp>
#include <singc/quadratic_system.hpp>

#include <array>
#include <vector>

namespace singc {

/// lower <= sum(terms) <= upper; one side may be infinite.
struct Cut {
  std::array<LinearTerm, 3> terms{};
  int term_count = 0;
  double lower = 0.0;
  double upper = 0.0;

  /// sum(terms) at the point x (one value per variable).
  double evaluate(const std::vector<double>& x) const;
  /// True when x satisfies the cut.
  bool holds(const std::vector<double>& x) const;
};

/// Cuts for y = x^2 over the box: the secant above, tangents at both ends and the midpoint
/// below. Appends nothing when the box side of x is unbounded.
void append_square_cuts(const Square& square, const Box& box, std::vector<Cut>& cuts);

/// The four McCormick cuts for z = x y over the box. Appends nothing when a side is unbounded.
void append_product_cuts(const Product& product, const Box& box, std::vector<Cut>& cuts);

/// Every cut for every square and product of the system over the box.
std::vector<Cut> relaxation_cuts(const QuadraticSystem& system, const Box& box);

}  // namespace singc
