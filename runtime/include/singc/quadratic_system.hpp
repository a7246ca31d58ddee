// A system in quadratic form with numeric data only (method.md section 3): what the solver
// works on, built either by bind() from a generated Model or by hand in tests.
#pragma once

#include <singc/box.hpp>
#include <singc/model.hpp>

#include <map>
#include <string>
#include <vector>

namespace singc {

/// One coefficient of a sparse linear row.
struct LinearTerm {
  int column;
  double coefficient;
};

/// sum(terms) = rhs for an equation, sum(terms) >= rhs for an inequality.
struct LinearRow {
  std::vector<LinearTerm> terms;
  double rhs = 0.0;
};

/// A solver variable (owned copy of singc::Variable).
struct SystemVariable {
  std::string name;
  VariableKind kind;
  int quantity = -1;  ///< index into QuadraticSystem::quantities, or -1
  double lo = -1.0;   ///< bounds of a unit variable (Variable::lo, Variable::hi)
  double hi = 1.0;
  int row = -1;  ///< for a defined variable: the index into equations of its defining row
};

/// True for the variables that make up a configuration: coordinates, cosines and sines.
inline bool is_configuration(VariableKind kind) {
  return kind == VariableKind::coordinate || kind == VariableKind::cosine ||
         kind == VariableKind::sine;
}

/// A declared quantity, as results report it.
struct SystemQuantity {
  std::string name;
  QuantityKind kind;
  /// Its range for the bound parameters (angles in radians; bind() fills it in), the whole
  /// line when unknown (a system built by hand).
  Interval range = Interval::entire();
  /// True when a Binding fixed it: its variables are pinned to the fixed value.
  bool fixed = false;
  Role role = Role::passive;
};

/// A numeric quadratic system: linear rows, the square and product definitions, the initial
/// box. Residuals are laid out like SystemModel's kernels: equations, squares, products.
struct QuadraticSystem {
  std::string mechanism;  ///< the model name, for reports
  std::string set;        ///< the set name, e.g. "cspace"
  std::vector<SystemQuantity> quantities;
  std::vector<SystemVariable> variables;
  std::vector<LinearRow> equations;     ///< a.x = b
  std::vector<LinearRow> inequalities;  ///< a.x >= b
  std::vector<Square> squares;
  std::vector<Product> products;
  Box initial_box;
  std::vector<double> parameters;        ///< passed to the kernels
  const SystemModel* kernels = nullptr;  ///< generated kernels, null for hand-built systems
  /// Systems over the same configuration variables whose solutions are also this set's: the set
  /// is the union of this system's solutions and theirs (SystemModel::alternatives). solve()
  /// and has_solution_within() search them all; none has alternatives of its own.
  std::vector<QuadraticSystem> alternatives;

  /// Number of residuals: equations + squares + products.
  int residual_count() const;
  /// Indices of the non-auxiliary variables (is_primary), in order.
  std::vector<int> primary_variables() const;
  /// Indices of the configuration variables (is_configuration), in order. Every system of a
  /// model starts with the same ones: each coordinate's value, each angle's cosine then sine.
  std::vector<int> configuration_variables() const;
  /// Residuals at a point, computed from the tables (the oracle for generated kernels).
  std::vector<double> residuals(const std::vector<double>& x) const;
  /// Outward enclosure of the residuals over a box, computed from the tables.
  std::vector<Interval> interval_residuals(const Box& box) const;
};

/// Whether two systems of a model have the same configuration variables (count, kinds and
/// quantities, in order), so that a box of one's configuration is a box of the other's.
bool same_configuration(const QuadraticSystem& a, const QuadraticSystem& b);

/// The run-time choices that turn a SystemModel into a QuadraticSystem.
struct Binding {
  std::vector<double> parameters;  ///< one value per Model parameter (defaults filled in)
  double epsilon = 1e-4;           ///< the ||w||^2 >= epsilon threshold
  std::map<int, double> fixes;     ///< quantity index -> value (angles in radians)
};

/// Evaluates the model's tables for `binding` and computes the initial box: coordinates from
/// their ranges, cos/sin from the angle ranges (plus a chord inequality for partial ranges),
/// units in [Variable::lo, Variable::hi], defined variables, squares and products by interval
/// propagation (propagate_definitions). Fixed quantities are pinned. Throws
/// std::invalid_argument for bad parameters, ranges, fixes or tables.
QuadraticSystem bind(const Model& model, const SystemModel& system, const Binding& binding);

/// Narrows the side of every defined variable w to the interval evaluation of its row,
/// w = (b - sum_{k != w} a_k x_k) / a_w, and of every square and product to its definition
/// evaluated over the box, repeating until nothing changes (definitions may chain: a square
/// of a defined variable, a product of squares). Outward rounded, so no point of the box that
/// satisfies the definitions is removed. Returns false when some side becomes empty: then the
/// box holds no such point.
bool propagate_definitions(const QuadraticSystem& system, Box& box);

}  // namespace singc
