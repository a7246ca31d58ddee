// Hand-built systems (QuadraticSystems without kernels) for the singularity sets: a small
// builder, and the eight systems of the 3-slider (method.md sections 2 and 5).
#pragma once

#include <singc/model.hpp>
#include <singc/quadratic_system.hpp>

#include <string>
#include <vector>

namespace singc::test {

/// Builds a QuadraticSystem from linear rows over named variables; squares and products are
/// created on first use. The initial box: ranges for coordinates, the unit bounds, definitions
/// propagated.
class SystemBuilder {
 public:
  SystemBuilder(std::string set, std::vector<SystemQuantity> quantities);
  /// A coordinate variable for quantity `quantity` with the given range.
  int coordinate(int quantity, Interval range);
  int unit(const std::string& name, double lo, double hi);
  /// A variable defined by the row w - sum(terms) = 0.
  int defined(const std::string& name, const std::vector<LinearTerm>& terms);
  int square(int x);
  int product(int x, int y);
  void equation(const std::vector<LinearTerm>& terms, double rhs);
  void inequality(const std::vector<LinearTerm>& terms, double rhs);
  QuadraticSystem build();

 private:
  int add(SystemVariable variable, Interval bounds);
  QuadraticSystem system_;
};

/// The eight singularity systems of the 3-slider with quantities yA (input), yB (output),
/// xC (passive), in singularity_types order (forward, inverse, RI, RO, II, IO, RPM, IIM); the
/// first component of every kernel vector in [0, 1].
std::vector<QuadraticSystem> slider_singularity_systems(double L1, double L2, double epsilon);

/// A Model "slider_singular" with no parameters whose systems are the eight of
/// slider_singularity_systems(1, 0.8, epsilon) (epsilon from linear_data), served by
/// table-driven kernels: what a generated model of the 3-slider with L2 = 0.8 provides.
const Model& slider_singularity_model();

}  // namespace singc::test
