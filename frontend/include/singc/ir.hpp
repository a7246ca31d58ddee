// The intermediate representation between the frontend and codegen: a mechanism with its
// parameters, quantities, velocity matrix and one system in quadratic form per set. Every
// expression is a GiNaC expression over the parameter and variable symbols; print_equations()
// renders it (that is what `singc --emit-equations` shows).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include <singc/diagnostic.hpp>
#include <singc/model.hpp>

namespace singc::ir {

struct Parameter {
  std::string name;
  double default_value;
  GiNaC::realsymbol symbol;
  SourceLocation location;
};

/// A declared coordinate or angle. Ranges are expressions in the parameters (radians).
struct Quantity {
  std::string name;
  QuantityKind kind;
  Role role;
  GiNaC::ex lo, hi;
  SourceLocation location;       // the declaration
  SourceLocation role_location;  // the name in its input or output line, if any
};

/// A solver variable. Configuration variables come first in every system, in the same order:
/// a coordinate's value, or an angle's cosine and sine.
struct Variable {
  std::string name;
  VariableKind kind;
  int quantity;  // index into Mechanism::quantities, or -1
  GiNaC::realsymbol symbol;
  double lo = 0, hi = 0;  // initial bounds at the parameters' default values (for units: fixed)
  int row = -1;           // for a defined variable, the equation row that defines it
};

struct LinearTerm {
  int variable;
  GiNaC::ex coefficient;  // in the parameters only
};

/// sum(terms) = rhs (an equation) or sum(terms) >= rhs (an inequality).
struct LinearRow {
  std::vector<LinearTerm> terms;
  GiNaC::ex rhs;
  std::string origin;  // where it came from, e.g. "line 10: yA^2 + xC^2 = L1^2"
};

/// A system in the quadratic form of method.md section 3: linear rows over all variables
/// plus the definitions y = x^2 and z = x*y of the auxiliary ones.
struct QuadraticSystem {
  std::string name;         // the SET word, e.g. "cspace"
  std::string description;  // one line for --help and --emit-equations
  std::vector<Variable> variables;
  std::vector<LinearRow> equations;
  std::vector<LinearRow> inequalities;
  std::vector<Square> squares;
  std::vector<Product> products;
  /// The systems (by name) whose solutions are this set's too: the set is the union of this
  /// system's and theirs. A reduced leg's gimbal lock is such a system of forward, inverse, RPM,
  /// II and IO (systems.cpp): searched apart, it is a small C-space slice, where a kernel
  /// component of its own in every LP of the set made the set's search five times slower.
  std::vector<std::string> alternatives;
};

/// One velocity of m: the time derivative of a quantity ("yB'") or, for a linkage, a joint
/// rate ("JA'"), a link's angular velocity ("rocker'") or a point's velocity component ("G.x'").
struct VelocityColumn {
  std::string name;
  int quantity = -1;  // the quantity whose derivative it is, if there is one
  /// Its quantity is fixed by a slice (`singc --fix`). The sets are slices of the mechanism's
  /// (the rate still moves), except `workspace`, which holds a fixed output at 0: the boundary
  /// of where the other outputs reach with that one at its value (a platform's orientation).
  bool fixed = false;
};

/// L(q) of the velocity equation L(q) m = 0, columns grouped output | input | passive.
struct VelocityMatrix {
  std::vector<VelocityColumn> columns;
  int output_count = 0;
  int input_count = 0;
  GiNaC::matrix entries;                 // entries polynomial in the variable symbols
  std::vector<std::string> row_origins;  // one per row: "line 10", "loop 1 twist, angular"
  SourceLocation first_output;           // where the outputs are named, for errors
};

/// A constraint Phi_i(q) = 0 as a polynomial in the configuration variables.
struct Constraint {
  GiNaC::ex polynomial;
  std::string origin;
};

/// Where a leg that the frontend reduced to a distance (method.md section 9) has passive twists
/// that depend on each other: the common zeros of `polynomials` (a U-P-S leg along its U joint's
/// fixed axis, the U's gimbal lock, where the leg spins about itself). The reduced L has no
/// passive column of the leg to show it, so the sets it belongs to in the full form (forward,
/// inverse, RPM, II and IO) have its system as an alternative (systems.cpp).
struct LegSingularity {
  std::string name;  // "leg lower1, upper1"
  std::vector<GiNaC::ex> polynomials;
  std::string origin;  // "loop 7: U1's fixed axis along the leg"
};

/// How the frontend read one leg of a parallel linkage: reduced to the distance between its
/// ends, or kept as written, with the reason (a line of --emit-equations' `legs`).
struct LegReading {
  std::string line;
  bool reduced = false;
};

/// A joint freedom's limit as g(q) >= 0, with g <= 1 and g = 0 exactly at the limits, and dg/dt
/// = rate * (the freedom's velocity, L's column `column`). Every set has g >= 0, as a quantity's
/// range where the freedom is one (`in_range`), else as a row of its own (a planar revolute
/// joint's angle is the difference of two links' angles). The set `workspace` writes g = s^2 and
/// rate * column - 2 s s' = 0, so that a joint at its limit (s = 0) is locked to first order.
struct JointLimit {
  std::string name;      // the freedom's name, e.g. "J2"
  GiNaC::ex polynomial;  // g, in the configuration variables
  GiNaC::ex rate;        // dg/dt per unit of the freedom's velocity
  int column = -1;       // that velocity's column of L, or -1 without a velocity equation
  bool in_range = false;
  std::string origin;  // "line 12: joint J2 in [-1.0472, 1.0472]: ..."
};

/// A matrix of a `singular NAME` statement: its set holds the configurations where it is rank
/// deficient (NAME x = 0, ||x|| = 1). Entries are polynomial in the configuration variables.
struct SingularMatrix {
  std::string name;
  GiNaC::matrix entries;
  std::string origin;  // "line 40", where the matrix is defined
  SourceLocation location;
};

/// A point of a drawn link, in the world frame: expressions in the configuration variables (and
/// the parameters), z = 0 for a planar linkage.
struct DrawnPoint {
  std::string name;
  GiNaC::ex x, y, z;
};

struct DrawnLink {
  std::string name;
  bool ground = false;
  bool output = false;  // its angular velocity or twist is an output
  std::vector<DrawnPoint> points;
};

/// A joint between two drawn points, each a link and a point of it (indices into Drawing).
struct DrawnJoint {
  std::string name;
  std::string kind;                       // "revolute", "prismatic", ... as written
  int link = -1, point = -1;              // on its first link
  int other_link = -1, other_point = -1;  // on its second
  bool input = false, output = false;     // its rate is an input or an output
};

/// A linkage as `singplot --mechanism` draws it: its links' points where the configuration puts
/// them, its joints, and what the inputs and outputs are. Empty for a file of equations.
struct Drawing {
  bool spatial = false;
  std::vector<DrawnLink> links;
  std::vector<DrawnJoint> joints;
  std::vector<std::pair<int, int>> output_points;  // link, point: a point velocity output
};

struct Mechanism {
  std::string name;
  std::string file;
  /// How the mechanism was read, a line each, when it was not written in .sym (a URDF chain's
  /// joints with their transforms and axes); --emit-equations shows them first.
  std::vector<std::string> reading;
  std::string read_from;  // the file of `reading`
  std::vector<Parameter> parameters;
  std::vector<Quantity> quantities;
  std::vector<Variable> configuration;  // the configuration variables, shared by all systems
  std::vector<Constraint> constraints;
  /// The joints' limits, in declaration order (see JointLimit).
  std::vector<JointLimit> limits;
  /// Conditions g(q) >= 0 of every set that are no joint's limit: a reduced leg's range of
  /// directions (its U joint's tilt range as the angle between the leg and the U's fixed axis).
  std::vector<Constraint> inequalities;
  /// How the frontend reduced the legs of a parallel linkage, a line each (or why it did not),
  /// and where the reduced legs are singular on their own; --emit-equations shows both.
  std::vector<LegReading> legs;
  std::vector<LegSingularity> leg_singularities;
  VelocityMatrix velocity;
  std::vector<SingularMatrix> singular;  // in the order of their `singular` statements
  GiNaC::realsymbol epsilon{"epsilon"};  // the ||w||^2 >= epsilon threshold, set at run time
  std::vector<QuadraticSystem> systems;
  /// Why the sets of method.md section 2 are not among `systems`, and what applies; empty when
  /// they are. The solver says it when one of them is asked for.
  std::string absent_sets;
  /// The singularity set that bounds the aspects by default (the solver's `aspects`): forward
  /// where L has passive columns (the singularities where the inputs lose control of the
  /// passive joints), inverse where it has none (a serial arm, whose forward set is empty);
  /// empty without those sets.
  std::string aspect_boundary;
  /// Why there is no set `workspace` although the outputs move (a reduced leg's range of
  /// directions), and what applies; empty otherwise. Without it the solver would take IO for
  /// the workspace boundary, as for a mechanism without limits.
  std::string absent_workspace;
  /// How the linkage looks at a configuration (links and joints only).
  Drawing drawing;

  /// Whether `e` depends on a configuration variable.
  bool depends_on_configuration(const GiNaC::ex& e) const {
    for (const auto& v : configuration)
      if (e.has(v.symbol)) return true;
    return false;
  }
  /// The value of a variable-free expression at the parameters' defaults.
  double at_defaults(const GiNaC::ex& e) const {
    GiNaC::exmap defaults;
    for (const auto& p : parameters) defaults[p.symbol] = p.default_value;
    return GiNaC::ex_to<GiNaC::numeric>(e.subs(defaults).evalf()).to_double();
  }
};

}  // namespace singc::ir
