// Private to the runtime: the matrix M of a boundary system's kernel rows M(x) u = 0 (L_P of
// the forward set, L_O of the inverse set: method.md section 8), read back from the system's
// rows, and the interval test that proves M of full column rank over a whole box, so that the
// box holds no point of the boundary set however wide it is.
#pragma once

#include <singc/box.hpp>
#include <singc/quadratic_system.hpp>

#include <optional>
#include <vector>

namespace singc::detail {

class KernelMatrix {
 public:
  /// M of `boundary` when its kernel rows have the shape the frontend writes (each term a unit
  /// u_j times a constant or times a variable free of units, right-hand side 0; the norm row
  /// sum u_j^2 = 1 and the inequalities on u set aside), nullopt for any other shape (a system
  /// with slack or defined variables, a row mixing terms with and without units) and for a
  /// union of systems (QuadraticSystem::alternatives).
  static std::optional<KernelMatrix> of(const QuadraticSystem& boundary);

  /// The variables of one axis of a chart (boundary system indices, -1 where it has none).
  struct Axis {
    int cosine = -1, sine = -1, value = -1;
  };
  /// Tells M which configuration variables move with which axis, the others being constant
  /// (`constant`, one flag per variable): M's entries can then be enclosed in the centred
  /// form M(c) + sum_a dM/da(box) (a - c_a), whose overestimate falls with the square of the
  /// box's width, not with the width as interval evaluation's does. A coordinate that a row of
  /// its own defines from the axes (a serial arm's tip) moves by that row's derivative. Without
  /// effect when some factor of M is none of these.
  void move_with(const std::vector<Axis>& axes, const std::vector<bool>& constant);

  /// Whether M(x) has full column rank at every x of `box` (a box of the boundary system whose
  /// squares and products enclose their definitions, as propagate_definitions leaves them).
  /// With Y a pseudo-inverse of M at the centre and E an enclosure of I - Y M(box): the
  /// spectral radius of |E| below 1, proven by a positive v with |E| v < v, everything
  /// outward rounded. Then Y M is invertible for every matrix in M(box), no unit vector u has
  /// M u = 0 there, and the boundary system has no solution in the box. With move_with(), give
  /// `centre`, the box at the axes' centre (degenerate sides), and `radius`, the axes' half
  /// widths: E is the intersection of both enclosures.
  bool full_rank_over(const Box& box, const Box* centre = nullptr,
                      const std::vector<double>* radius = nullptr) const;

  /// For a square M: the sign of det M, the same at every x of `box`, proven as full_rank_over
  /// proves M regular (det(Y M) > 0 there, as the spectral radius of I - Y M is below 1) with
  /// det Y's sign from interval elimination; 0 when not proven (or M is not square).
  int determinant_sign_over(const Box& box, const Box* centre = nullptr,
                            const std::vector<double>* radius = nullptr) const;

  std::size_t rows() const { return rows_.size(); }
  std::size_t columns() const { return units_.size(); }

 private:
  /// a * u_j, times the variable `factor` (-1 for a constant term), which is the product of
  /// the configuration variables `factors` (repeated for a power; empty when not known).
  struct Term {
    int column;
    int factor;
    double coefficient;
    std::vector<int> factors;
  };
  /// How a configuration variable moves: with axis `axis` as its cosine, sine or value.
  struct Motion {
    enum Kind { constant, cosine, sine, value, defined, unknown } kind = unknown;
    /// partner: the sine of a cosine, the cosine of a sine, a defined coordinate's definition
    int axis = -1, partner = -1;
  };
  /// A coordinate w defined by a row a_w w + sum_t a_t x_t = b that touches no unit, each x_t
  /// a product of configuration variables (`factors`).
  struct Definition {
    int variable;
    double own;
    std::vector<std::pair<double, std::vector<int>>> terms;  // (a_t, factors of x_t)
  };
  std::vector<Definition> definitions_;
  std::vector<Motion> motion_;  // per variable, empty until move_with()
  bool centred_ = false;
  std::vector<int> units_;               // the kernel vector's variables, one per column
  std::vector<std::vector<Term>> rows_;  // one per kernel row

  static std::vector<Definition> coordinate_definitions(const QuadraticSystem& s,
                                                        const std::vector<bool>& on_unit);
  /// M's enclosure over `box`, row-major.
  std::vector<Interval> over(const Box& box) const;
  /// The proof of full_rank_over: Y when it holds.
  std::optional<std::vector<double>> preconditioner_if_regular(
      const Box& box, const Box* centre, const std::vector<double>* radius) const;
  /// dM/d(axis) enclosed over `box`, row-major.
  std::vector<Interval> derivative_over(const Box& box, int axis) const;
  /// d(f_1 ... f_n)/d(axis) over `box` by the product rule, each f_i a moving variable.
  Interval product_derivative(const Box& box, const std::vector<int>& factors, int axis) const;
  /// d(v)/d(axis) over `box` for one moving variable.
  Interval variable_derivative(const Box& box, int v, int axis) const;
};

}  // namespace singc::detail
