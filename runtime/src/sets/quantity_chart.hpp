// Private to the runtime: a C-space that is a graph over some of its quantities, as a serial
// arm's is over its joint angles: every angle (and every coordinate no row ties) moves freely
// in its range, each other coordinate follows from one row of its own, and an angle and a
// length that only appear as the polar pair (r cos q, r sin q) of such a row follow from it
// (r = +-|(r cos q, r sin q)| for a length of one sign: a planar R-P-R leg, whose angle and
// length the platform's pose fixes). Over a box of the free quantities the C-space is then one
// sheet, and two boxes that it covers whole and that share a face hold connected pieces of
// it: the paving of `aspects` can work on those boxes alone.
#pragma once

#include <singc/box.hpp>
#include <singc/quadratic_system.hpp>

#include <optional>
#include <vector>

namespace singc::detail {

/// The variables of each quantity of a system: its cos, sin and value (-1 where it has none).
struct QuantityVariables {
  std::vector<int> cosine, sine, value;
};
QuantityVariables quantity_variables(const QuadraticSystem& s);

class QuantityChart {
 public:
  /// A free quantity: an axis of the chart.
  struct Axis {
    int quantity;
    bool angle;
    /// The range (angles in radians), cut at every multiple of pi/2 inside it: on a quarter
    /// turn cos and sin are monotone, so a box's (cos, sin) sides hold that arc and no other
    /// point of the circle, and its reported angle is the box's own side.
    std::vector<double> cuts;
    /// A whole turn: its ends are one point, so boxes at -pi and at pi share a face.
    bool circle = false;
  };

  /// The chart of `cspace` when its equations are only each angle's cos^2 + sin^2 = 1 and rows
  /// that each define one coordinate or product of their own (a variable in no other row and
  /// no square or product), each product so defined being one of a polar pair (above) or of
  /// free quantities, its inequalities only angles' chords, and its free coordinates' ranges
  /// finite; or, failing that, when every other row defines one coordinate from the angles and
  /// the coordinates rows before it define, a chain (`singc --frames variables`: each link's
  /// frame from the one before); nullopt otherwise (a mechanism with loops of another shape).
  static std::optional<QuantityChart> of(const QuadraticSystem& cspace);

  const std::vector<Axis>& axes() const { return axes_; }
  /// The axis of quantity `quantity`, or -1 when it is no axis (fixed, or following).
  int axis_of(int quantity) const;

  /// How much of a box of the axes the C-space lies over: none of it, part (a defined
  /// quantity's range, a joint limit, cuts the box: the C-space's edge may pass through it),
  /// or the whole box, proven (every defined side inside its range).
  enum class Cover { none, part, whole };

  /// The box of `cspace` over a box of the axes (one side per axis, within the cuts): the
  /// cos and sin of the angles, the free coordinates, the defined ones by their rows, the
  /// polar pairs, the squares and products by propagate_definitions. Every configuration with
  /// its free quantities in `sides` lies in it.
  Cover cover(const std::vector<Interval>& sides, Box& box) const;
  /// Every quantity's value at a point of the axes (one value per axis): the axes' own, the
  /// others' from the middle of their enclosure there, angles by atan2 of their cos and sin,
  /// a fixed quantity's its value.
  std::vector<double> quantities_at(const std::vector<double>& axes) const;

  /// Whether the C-space has a configuration at a point of the axes (one value per axis).
  bool on_cspace(const std::vector<double>& axes) const;

  /// cover() != none.
  bool enclose(const std::vector<Interval>& sides, Box& box) const {
    return cover(sides, box) != Cover::none;
  }

 private:
  struct Definition {
    int row;       ///< the equation row
    int variable;  ///< the coordinate or product variable it defines
    /// In a chain, the squares and products (indices into the system's) among the row's
    /// terms, evaluated from their operands before the row.
    std::vector<int> squares, products;
  };
  /// An angle and a length that follow from the defined products r cos q and r sin q.
  struct Polar {
    int cosine, sine, radius;          ///< cos q, sin q, r
    int cosine_product, sine_product;  ///< r cos q, r sin q
  };
  /// The chain of of(): every angle an axis, each row defining a coordinate from earlier ones.
  static std::optional<QuantityChart> chained(const QuadraticSystem& cspace);
  /// Appends an axis with its quantity's cos, sin and value variables.
  void add_axis(Axis axis, const QuantityVariables& vars);
  /// Narrows the sides of a chained definition's squares and products to their operands'.
  void evaluate_operands(const Definition& d, Box& box) const;

  const QuadraticSystem* cspace_ = nullptr;
  bool chained_ = false;
  std::vector<Axis> axes_;
  std::vector<int> cosine_, sine_, value_;  // per axis: its variables (-1 when it has none)
  std::vector<Definition> definitions_;
  std::vector<Polar> polars_;
};

}  // namespace singc::detail
