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
  /// The residuals' slopes at a centre, in the layout of jacobian(): S with F(x, p) - F(c, p) =
  /// S (x - c) for every x and p in the box, where `values` is values() of the box and
  /// `centre_values` values() of the box with the unknowns at c (the parameters over their
  /// sides). Only the unknowns' columns are slopes: a parameter's is whatever it multiplies,
  /// times x_p - p = 0. A square's slope is (x + c) where its derivative is 2x, and one factor
  /// of a product is taken at the centre, so each is about half the Jacobian's width: enough
  /// to prove a solution exists, and that none lies outside the image, but not that it is the
  /// only one (Neumaier, Interval Methods for Systems of Equations, ch. 2 and 5).
  std::vector<Interval> slopes(const Box& values, const Box& centre_values) const;

 private:
  /// A square y = x^2, in dependency order; its gradient over the kept variables is non-zero
  /// at `support` (positions in kept()), stored from `offset` in a flat store.
  struct Substitution {
    int y, x;
    std::vector<int> support;
    std::size_t offset;
  };

  void order(int v, std::vector<int>& state);
  /// jacobian() where other = values, slopes() where other = centre_values: the factors of
  /// F(x) - F(x') = S (x - x') for x over `values` and x' over `other`.
  std::vector<Interval> linear_factors(const Box& values, const Box& other) const;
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
