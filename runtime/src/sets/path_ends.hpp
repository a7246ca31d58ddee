// Private to the runtime: the ends of a `path`, completed from the values a user gives to a
// point of a chart's axes, by Newton's method from a grid of starts when some free quantity is
// not given.
#pragma once

#include "sets/quantity_chart.hpp"

#include <map>
#include <string>
#include <vector>

namespace singc::detail {

/// The point of the chart's axes (one value per axis) whose configuration has `values` (a value
/// per quantity index): the axes given are held, the others found so that the other given
/// quantities take their values. Throws std::invalid_argument, naming the option `option`,
/// when no configuration or more than one has them, or too few are given to fix one.
std::vector<double> complete_end(const QuantityChart& chart, const QuadraticSystem& cspace,
                                 const std::map<int, double>& values, const std::string& option);

}  // namespace singc::detail
