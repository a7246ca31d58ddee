// Private to the runtime: a quadratic system with its squares substituted, the form the
// certificates work on (krawczyk.hpp). Every y = x^2 is replaced by its definition in the rows
// that use it, so the unknowns are the variables that move with the set to first order: a
// square at the vertex of its parabola has a side far narrower than the first-order sweep the
// linearisation sees, and its row was where most certificates of the 2-DOF manipulator's
// curves failed. Products stay variables with their rows z - x y = 0: substituting them too
// turned the rows of the Stewart-Gough platform's J into sums of products that lose the
// cancellations the constant linear rows keep (none of its boxes certified; measured).
#pragma once

#include <singc/box.hpp>
#include <singc/quadratic_system.hpp>

#include <vector>

namespace singc::detail {

class SubstitutedSystem {
 public:
  explicit SubstitutedSystem(const QuadraticSystem& s);

  /// The variables that stay (all but the squares), as indices into the system's.
  const std::vector<int>& kept() const { return kept_; }
  /// The position of variable v in kept(), or -1 for a square.
  int position(int v) const { return position_[std::size_t(v)]; }
  /// Residuals: the linear equations, then the products' rows z - x y.
  std::size_t rows() const { return s_.equations.size() + s_.products.size(); }
  /// The product of row r, or nullptr for a linear equation's row.
  const Product* product_of(std::size_t r) const;

  /// `box` with each square's side replaced by the square of its operand's side (in the order
  /// of their dependencies): it encloses x^2 for every x in the box, which the box's own side
  /// of a square, bounding only the solutions, need not.
  Box values(Box box) const;
  /// The residuals' enclosure over `values` (from values()).
  std::vector<Interval> residuals(const Box& values) const;
  /// The Jacobian over `values` (from values()), rows() x kept().size() row-major: the chain
  /// rule through the squares, each factor enclosed over the box, so that it encloses the
  /// derivative at every point of the kept variables' sides.
  std::vector<Interval> jacobian(const Box& values) const;

 private:
  /// A square y = x^2, in dependency order; its gradient over the kept variables is non-zero
  /// at `support` (positions in kept()), stored from `offset` in a flat store.
  struct Substitution {
    int y, x;
    std::vector<int> support;
    std::size_t offset;
  };

  void order(int v, std::vector<int>& state);
  /// The support of variable v: itself when it is kept, else its square's.
  const std::vector<int>& support_of(int v) const;
  /// Adds `factor` times d(variable v) to `into`, indexed by kept position.
  void add_gradient(int v, Interval factor, const std::vector<Interval>& store,
                    Interval* into) const;

  const QuadraticSystem& s_;
  std::vector<int> kept_, position_;
  std::vector<int> square_of_;                 // per variable: its index into substitutions_, or -1
  std::vector<std::vector<int>> own_support_;  // per kept variable: {its position}
  std::vector<Substitution> substitutions_;    // in dependency order
  std::size_t store_size_ = 0;
};

}  // namespace singc::detail
