// From result boxes to what is drawn: the chosen axes (2 or 3 columns), which of them are
// angles, angle boxes that straddle pi split in two, optional degrees, and the data ranges.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "result.hpp"

namespace singplot {

struct Axis {
  std::string name;
  bool angle = false;  // angles wrap at pi and may be shown in degrees
};

/// A box projected on the chosen axes, in display units (degrees if asked).
struct ProjectedBox {
  std::array<Interval, 3> sides{};  // the first `dims` are used
  std::vector<std::string> types;   // all its types, as read
  std::string deciding;             // the type that gives its colour (see colors.hpp)
  int component = -1;               // as read (--components, aspects)
  std::size_t result = 0;           // where it came from: the result's index in project()'s
  std::size_t row = 0;              // list, and the box's index in that result
};

struct Range {
  double lo = 0;
  double hi = 1;
};

/// Checks that every result has every axis (InputError listing the available columns
/// otherwise) and decides which are angles: those in `angles` when it is given, else those
/// whose boxes look like angles (see looks_like_angle).
std::vector<Axis> resolve_axes(const std::vector<Result>& results,
                               const std::vector<std::string>& names,
                               const std::optional<std::vector<std::string>>& angles);

/// An angle column, as the solvers write it: every lo in [-pi, pi], every box at most 2 pi
/// wide, and some box straddling pi (hi > pi) or covering the whole circle. A coordinate
/// that stays inside (-pi, pi) cannot be told from an angle; --angles names them.
bool looks_like_angle(const std::vector<Result>& results, const std::string& name);

/// The side of an angle box as pieces inside [-pi, pi]: [lo, hi] itself, or, when hi > pi,
/// [lo, pi] and [-pi, hi - 2 pi]; the whole circle when it is 2 pi wide or more.
std::vector<Interval> wrap_angle(Interval side);

/// Every box of every result on the axes; a box straddling pi on an angle axis becomes
/// several boxes (one per piece), then angles are converted to degrees if `degrees`.
std::vector<ProjectedBox> project(const std::vector<Result>& results, const std::vector<Axis>& axes,
                                  bool degrees);

/// The range shown on axis `k`: the boxes' finite extent with a margin of 4 percent (kept
/// inside [-pi, pi], or [-180, 180], on an angle axis), or `limit` when given.
Range axis_range(const std::vector<ProjectedBox>& boxes, std::size_t k, const Axis& axis,
                 bool degrees, const std::optional<Range>& limit);

}  // namespace singplot
