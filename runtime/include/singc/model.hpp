// The fixed ABI between a generated mechanism and the runtime: static tables that describe each
// system in quadratic form, and allocation-free kernels specialised to the mechanism.
//
// singc's codegen emits one `singc::Model` per mechanism; the runtime only ever reads it. All
// arrays are owned by the generated translation unit and live for the whole program.
#pragma once

#include <singc/interval.hpp>

namespace singc {

/// What a declared quantity of the .sym file is.
enum class QuantityKind { coordinate, angle };

/// How a quantity's velocity enters the velocity equation L(q) m = 0.
enum class Role { output, input, passive };

/// A coordinate or angle as the user declared it; results are reported per quantity.
struct Quantity {
  const char* name;
  QuantityKind kind;
  Role role;
};

/// What a solver variable stands for; it decides the variable's initial bounds.
enum class VariableKind {
  coordinate,  ///< the value of a coordinate quantity; bounds: the quantity's range
  cosine,      ///< cos of an angle quantity; bounds: from the angle's range
  sine,        ///< sin of an angle quantity; bounds: from the angle's range
  unit,        ///< a component of a unit (kernel) vector; bounds Variable::lo, Variable::hi
  slack,       ///< s of a joint limit g(q) = s^2 (the set `workspace`); bounds as a unit's
  defined,     ///< w in an equation row w - (...) = 0 (Variable::row); bounds by interval
               ///< evaluation of the rest of that row, e.g. w_o = L_o^T u of method.md
  square,      ///< y = x^2 (see Square); bounds by interval evaluation
  product,     ///< z = x * y (see Product); bounds by interval evaluation
};

/// The enumerators' own names ("coordinate", "output", ...), for messages and generated code.
inline const char* name_of(QuantityKind kind) {
  return kind == QuantityKind::angle ? "angle" : "coordinate";
}
inline const char* name_of(Role role) {
  switch (role) {
    case Role::output:
      return "output";
    case Role::input:
      return "input";
    case Role::passive:
      break;
  }
  return "passive";
}
inline const char* name_of(VariableKind kind) {
  switch (kind) {
    case VariableKind::coordinate:
      return "coordinate";
    case VariableKind::cosine:
      return "cosine";
    case VariableKind::sine:
      return "sine";
    case VariableKind::unit:
      return "unit";
    case VariableKind::slack:
      return "slack";
    case VariableKind::defined:
      return "defined";
    case VariableKind::square:
      return "square";
    case VariableKind::product:
      break;
  }
  return "product";
}

/// True for the variables whose initial bounds are Variable::lo and Variable::hi.
inline bool has_own_bounds(VariableKind kind) {
  return kind == VariableKind::unit || kind == VariableKind::slack;
}

/// True for the variables that are not functions of others: box sizes and splits are measured
/// on these, and LP shrinking narrows these.
inline bool is_primary(VariableKind kind) {
  return kind != VariableKind::square && kind != VariableKind::product &&
         kind != VariableKind::defined;
}

struct Variable {
  const char* name;  ///< e.g. "yA", "cos(tA)", "yA^2", "cos(tA)*sin(tB)", "v(yB)", "u1"
  VariableKind kind;
  int quantity;   ///< index into Model::quantities for coordinate/cosine/sine, else -1
  double lo, hi;  ///< bounds of a unit variable ([0, 1] fixes a kernel vector's sign)
  int row;        ///< the defining equation row of a defined variable, else -1
};

/// y = x^2, variables by index.
struct Square {
  int y, x;
};

/// z = x * y, variables by index; x != y.
struct Product {
  int z, x, y;
};

/// One non-zero of the linear part: row `row`, variable `column`.
struct Entry {
  int row, column;
};

/// One system in quadratic form:
///   rows [0, equation_count):                 sum_j a_ij x_j  = b_i
///   rows [equation_count, equation_count + inequality_count): sum_j a_ij x_j >= b_i
///   squares and products: the only non-linear equations.
/// Residuals (evaluate, jacobian, interval_evaluate) are laid out as: the equation rows
/// (a_i . x - b_i), then each square (y - x^2), then each product (z - x y).
struct SystemModel {
  const char* name;         ///< the SET word that selects it, e.g. "cspace", "RI"
  const char* description;  ///< one line for --help
  int variable_count;
  const Variable* variables;
  int equation_count;
  int inequality_count;
  int entry_count;
  const Entry* entries;
  int square_count;
  const Square* squares;
  int product_count;
  const Product* products;

  /// Coefficient of each entry (entry_count values) and right-hand side of each row
  /// (equation_count + inequality_count values), for the given parameter values. `epsilon` is
  /// the run's ||w||^2 >= epsilon threshold, used by inequality rows that need it.
  void (*linear_data)(const double* parameters, double epsilon, double* coefficients, double* rhs);
  /// Residuals at a point x (variable_count values) into residuals (residual_count() values).
  void (*evaluate)(const double* x, const double* parameters, double* residuals);
  /// Dense row-major Jacobian of the residuals, residual_count() x variable_count.
  void (*jacobian)(const double* x, const double* parameters, double* jacobian);
  /// Outward-rounded enclosure of the residuals over a box.
  void (*interval_evaluate)(const Interval* box, const double* parameters, Interval* residuals);
  /// The systems (names of Model::systems, none with alternatives of its own) whose solutions
  /// are also this set's: the set is the union (a reduced leg's gimbal lock in forward, ...).
  int alternative_count;
  const char* const* alternatives;

  int residual_count() const { return equation_count + square_count + product_count; }
};

/// A whole mechanism: its parameters, the quantities it reports, and one system per set.
struct Model {
  const char* name;
  int parameter_count;
  const char* const* parameter_names;
  const double* parameter_defaults;
  int quantity_count;
  const Quantity* quantities;
  /// Range [lo, hi] of each quantity (angles in radians) for the given parameter values.
  void (*ranges)(const double* parameters, double* lo, double* hi);
  int system_count;
  const SystemModel* systems;
  /// Why the sets of method.md section 2 are not among `systems` (a redundant mechanism, one
  /// without inputs or outputs) and what applies instead, or nullptr when they are there.
  const char* absent_sets;
  /// The system whose singularities bound the aspects by default (the set `aspects`):
  /// "forward" for a mechanism with passive joints, "inverse" for one without (a serial arm);
  /// nullptr without those systems.
  const char* aspect_boundary;
  /// Why there is no set `workspace` although the outputs move (a parallel platform's legs
  /// reduced to distances with a range of directions), or nullptr: without limits, the
  /// workspace boundary is then IO.
  const char* absent_workspace;
};

}  // namespace singc
