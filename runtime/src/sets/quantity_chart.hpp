// Private to the runtime: a C-space that is a graph over some of its quantities, as a serial
// arm's is over its joint angles: every angle (and every coordinate no row ties) moves freely
// in its range, each other coordinate follows from one row of its own. Over a box of the free
// quantities the C-space is then one connected sheet, and two such boxes that share a face
// hold connected pieces of it: the paving of `aspects` can work on those boxes alone.
#pragma once

#include <singc/box.hpp>
#include <singc/quadratic_system.hpp>

#include <optional>
#include <vector>

namespace singc::detail {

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
  /// that each define one coordinate of their own (a variable in no other row and no square or
  /// product), its inequalities only angles' chords, and its free coordinates' ranges finite;
  /// nullopt otherwise (a mechanism with loops).
  static std::optional<QuantityChart> of(const QuadraticSystem& cspace);

  const std::vector<Axis>& axes() const { return axes_; }

  /// The box of `cspace` over a box of the axes (one side per axis, within the cuts): the
  /// cos and sin of the angles, the free coordinates, the defined ones by their rows, the
  /// squares and products by propagate_definitions. Every configuration with its free
  /// quantities in `sides` lies in it. False when it is empty.
  bool enclose(const std::vector<Interval>& sides, Box& box) const;

 private:
  struct Definition {
    int row;       ///< the equation row
    int variable;  ///< the coordinate variable it defines
  };
  const QuadraticSystem* cspace_ = nullptr;
  std::vector<Axis> axes_;
  std::vector<int> cosine_, sine_, value_;  // per axis: its variables (-1 when it has none)
  std::vector<Definition> definitions_;
};

}  // namespace singc::detail
