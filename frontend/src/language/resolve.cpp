// Name resolution and lowering of expressions to GiNaC polynomials. Angles never appear as
// symbols in the result: cos(k1 t1 + ... + c) and sin(...) are expanded into the cosine and
// sine variables with the angle-addition formulas.
#include "language/resolve.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "language/resolve_linkage.hpp"
#include "language/vector_algebra.hpp"
#include "text/decimal.hpp"
#include "text/names.hpp"

namespace singc {
namespace {

using GiNaC::ex;

// Powers and multiple angles expand polynomially; these caps keep pathological input an error
// instead of an expansion that never ends.
constexpr int kMaxExponent = 32;
constexpr int kMaxAngleMultiple = 16;
constexpr const char* kAngleArgumentRule =
    "the argument of cos() or sin() must be angles with whole-number multiples plus a constant";

constexpr const char* kEitherOr =
    "a file describes a mechanism either by equations (coordinate, angle, constraint) or by "
    "links and joints, not both";

/// A lowered expression (a number, or a vector or matrix: vector_algebra.hpp) and whether it
/// depends on configuration variables.
struct Lowered {
  ex value;
  bool variable = false;
};

/// The value of a `vector` or `matrix` statement.
struct Definition {
  Lowered lowered;
  std::string name;
  SourceLocation location;
};

/// cos + i sin of an angle sum, kept as its real and imaginary parts.
struct Phasor {
  ex re, im;
  Phasor operator*(const Phasor& o) const {
    return {(re * o.re - im * o.im).expand(), (re * o.im + im * o.re).expand()};
  }
};

/// k1 t1 + ... + c: integer multiples of angles plus a variable-free constant.
struct AngleSum {
  std::map<int, long> multiples;  // quantity index -> k
  ex constant = 0;
};

class Resolver final : public ResolverContext {
 public:
  explicit Resolver(const ast::Mechanism& m) : ast_(m) {}

  Resolved run() {
    out_.file = ast_.file;
    out_.name = mechanism_name();
    for (const auto& p : ast_.parameters) declare_parameter(p);
    if (ast_.is_linkage()) {
      if (!ast_.quantities.empty()) throw CompileError(ast_.quantities.front().location, kEitherOr);
      if (!ast_.constraints.empty())
        throw CompileError(ast_.constraints.front().location, kEitherOr);
      if (!ast_.definitions.empty())
        throw CompileError(ast_.definitions.front().location,
                           "vector and matrix definitions belong to mechanisms written as "
                           "equations; " +
                               std::string(kEitherOr));
      if (!ast_.singular.empty()) throw CompileError(ast_.singular.front().location, kEitherOr);
      linkage::Linkage l = resolve_linkage(ast_, *this);
      return {std::move(out_), std::move(l)};
    }
    reject_linkage_velocities();
    for (const auto& q : ast_.quantities) declare_quantity(q);
    for (const auto& d : ast_.definitions) define(d);
    for (const auto& c : ast_.constraints) lower_constraint(c);
    for (const auto& s : ast_.singular) declare_singular(s);
    // Without roles there is no velocity equation: only the configuration space and the
    // singular matrices' sets are built.
    const bool velocity = !ast_.inputs.empty() || !ast_.outputs.empty();
    if (out_.quantities.empty())
      throw CompileError(start(), "the mechanism declares no coordinate or angle");
    if (out_.constraints.empty() && (velocity || ast_.singular.empty()))
      throw CompileError(start(), "the mechanism has no constraint");
    if (velocity) assign_roles();
    return {std::move(out_), std::nullopt};
  }

 private:
  SourceLocation start() const { return {ast_.file, 1, 1}; }

  std::string mechanism_name() const {
    if (ast_.name.empty()) throw CompileError(start(), "missing 'mechanism NAME' line");
    if (!is_c_identifier(ast_.name) || is_reserved(ast_.name))
      throw CompileError(ast_.name_location, "'" + ast_.name + "' cannot name a mechanism");
    return ast_.name;
  }

  /// Links have a namespace of their own, as in URDF: every use of a name says whether it
  /// wants a link (LINK.POINT, omega(LINK), twist(LINK)) or something else.
  void declare_name(const std::string& name, const SourceLocation& at, NameInfo info) override {
    if (is_reserved(name))
      throw CompileError(at, "'" + name + "' is a reserved word and cannot be declared");
    const bool link = info.kind == NameKind::link;
    auto& names = link ? links_ : names_;
    auto& locations = link ? link_locations_ : locations_;
    if (names.count(name))
      throw CompileError(at, std::string(link ? "link " : "") + "'" + name +
                                 "' is declared twice (first at line " +
                                 std::to_string(locations.at(name).line) + ")");
    names[name] = info;
    locations[name] = at;
  }

  void declare_parameter(const ast::ParameterDecl& p) {
    const Lowered v = lower_guarded(*p.value);
    if (v.variable)
      throw CompileError(p.value->location, "a parameter's default cannot use coordinates");
    algebra::require_number(v.value, p.value->location, "a parameter's default");
    const double value = evaluate(v.value, p.value->location, "the parameter's default");
    declare_name(p.name, p.location, {NameKind::parameter, int(out_.parameters.size())});
    out_.parameters.push_back({p.name, value, GiNaC::realsymbol(p.name), p.location});
  }

  void declare_quantity(const ast::QuantityDecl& q) {
    const bool angle = q.kind == ast::QuantityKind::angle;
    ir::Quantity quantity{q.name,
                          angle ? QuantityKind::angle : QuantityKind::coordinate,
                          Role::passive,
                          angle ? ex(-GiNaC::Pi) : ex(0),
                          angle ? ex(GiNaC::Pi) : ex(0),
                          q.location,
                          {}};
    if (q.range) std::tie(quantity.lo, quantity.hi) = range(*q.range, q.name);
    const int index = int(out_.quantities.size());
    declare_name(q.name, q.location, {angle ? NameKind::angle : NameKind::coordinate, index});
    out_.quantities.push_back(quantity);
    if (angle) {
      add_variable("cos(" + q.name + ")", VariableKind::cosine, index);
      add_variable("sin(" + q.name + ")", VariableKind::sine, index);
    } else {
      add_variable(q.name, VariableKind::coordinate, index);
    }
  }

  /// The bounds of `name`'s range, which must not be empty at the parameters' defaults.
  std::pair<ex, ex> range(const ast::Range& r, const std::string& name) override {
    const ex lo_bound = range_bound(*r.lo), hi_bound = range_bound(*r.hi);
    const double lo = evaluate(lo_bound, r.lo->location, "the range's lower bound");
    const double hi = evaluate(hi_bound, r.hi->location, "the range's upper bound");
    if (!(lo <= hi))
      throw CompileError(r.location, "empty range for '" + name + "': lower bound " + format(lo) +
                                         " exceeds upper bound " + format(hi));
    return {lo_bound, hi_bound};
  }

  ex range_bound(const ast::Expr& e) {
    const Lowered v = lower_guarded(e);
    if (v.variable) throw CompileError(e.location, "a range can use only numbers and parameters");
    algebra::require_number(v.value, e.location, "a range's bound");
    return v.value;
  }

  void add_variable(const std::string& name, VariableKind kind, int quantity) {
    variable_of_[{quantity, kind}] = int(out_.configuration.size());
    out_.configuration.push_back({name, kind, quantity, GiNaC::realsymbol(name)});
  }

  const GiNaC::realsymbol& variable(int quantity, VariableKind kind) const {
    return out_.configuration[variable_of_.at({quantity, kind})].symbol;
  }

  void assign_roles() {
    check_roles_named(ast_);
    std::map<int, std::string> assigned;
    auto assign = [&](const ast::RoleDecl& r, Role role, const std::string& word) {
      const auto it = names_.find(r.name);
      if (it == names_.end()) throw CompileError(r.location, "unknown name '" + r.name + "'");
      if (it->second.kind == NameKind::parameter)
        throw CompileError(r.location, "'" + r.name + "' is a parameter; only coordinates and " +
                                           "angles can be " + word + "s");
      if (it->second.kind != NameKind::coordinate && it->second.kind != NameKind::angle)
        throw CompileError(r.location, "'" + r.name + "' is a vector or matrix; only " +
                                           "coordinates and angles can be " + word + "s");
      const int q = it->second.index;
      if (assigned.count(q))
        throw CompileError(r.location,
                           "'" + r.name + "' is already " +
                               (assigned[q] == word ? "an " + word : "an " + assigned[q]) +
                               (assigned[q] == word ? "" : "; it cannot also be an " + word));
      assigned[q] = word;
      out_.quantities[q].role = role;
      out_.quantities[q].role_location = r.location;
    };
    for (const auto& r : ast_.inputs) assign(r, Role::input, "input");
    for (const auto& r : ast_.outputs) assign(r, Role::output, "output");
  }

  /// `vector NAME = ...` or `matrix NAME = ...`: the value, of the shape the keyword says.
  void define(const ast::DefinitionDecl& d) {
    const Lowered v = lower_guarded(*d.value);
    const algebra::Shape shape = algebra::shape_of(v.value);
    const bool vector = d.kind == ast::DefinitionDecl::Kind::vector;
    if (shape.is_number() || vector != shape.is_vector())
      throw CompileError(d.value->location, std::string("'") + d.name + "' is declared a " +
                                                (vector ? "vector" : "matrix") + " but is " +
                                                algebra::describe(shape));
    declare_name(d.name, d.location, {NameKind::value, int(definitions_.size())});
    definitions_.push_back({v, d.name, d.location});
  }

  /// A constraint between numbers, or between vectors or matrices entry by entry (an
  /// equation per entry that is not identically 0 = 0).
  void lower_constraint(const ast::ConstraintDecl& c) {
    const Lowered lhs = lower_guarded(*c.lhs);
    const Lowered rhs = lower_guarded(*c.rhs);
    if (!lhs.variable && !rhs.variable)
      throw CompileError(c.location, "the constraint involves no coordinate or angle");
    const ex difference = algebra::add(lhs.value, rhs.value, true, c.location);
    const std::vector<ex> sides = algebra::entries(difference);
    const std::string origin = "line " + std::to_string(c.location.line);
    int kept = 0;
    for (std::size_t k = 0; k < sides.size(); ++k) {
      const ex phi = sides[k].expand();
      if (phi.is_zero()) continue;
      const std::string entry = sides.size() == 1 ? "" : " (entry " + std::to_string(k + 1) + ")";
      if (!out_.depends_on_configuration(phi))
        throw CompileError(c.location, "entry " + std::to_string(k + 1) +
                                           " of the constraint involves no coordinate or angle "
                                           "and is not 0 = 0");
      out_.constraints.push_back({phi, origin + entry + ": " + c.text});
      ++kept;
    }
    if (kept == 0) throw CompileError(c.location, "the constraint holds identically (0 = 0)");
  }

  /// `singular J`: J must be a matrix with at least as many rows as columns, or its kernel
  /// would never be {0} and the set would be everything.
  void declare_singular(const ast::SingularDecl& s) {
    const auto it = names_.find(s.matrix);
    if (it == names_.end() || it->second.kind != NameKind::value ||
        algebra::shape_of(definitions_[it->second.index].lowered.value).is_vector())
      throw CompileError(s.location, "'" + s.matrix + "' is not a declared matrix");
    const Definition& d = definitions_[it->second.index];
    const algebra::Shape shape = algebra::shape_of(d.lowered.value);
    if (!d.lowered.variable)
      throw CompileError(s.location, "'" + s.matrix +
                                         "' involves no coordinate or angle: its rank is the "
                                         "same everywhere");
    if (shape.rows < shape.cols)
      throw CompileError(s.location, "'" + s.matrix + "' is " + algebra::describe(shape) +
                                         ": with fewer rows than columns it is always rank "
                                         "deficient");
    for (const auto& m : out_.singular)
      if (m.name == s.matrix)
        throw CompileError(s.location, "'singular " + s.matrix + "' is stated twice");
    if (is_built_in_set(s.matrix))
      throw CompileError(d.location, "'" + s.matrix +
                                         "' is the name of a built-in set; give the matrix "
                                         "another name");
    out_.singular.push_back({s.matrix, GiNaC::ex_to<GiNaC::matrix>(d.lowered.value),
                             "line " + std::to_string(d.location.line), s.location});
  }

  static bool is_built_in_set(const std::string& name) {
    static const std::set<std::string> sets = {"cspace", "forward", "inverse", "RI",  "RO",  "II",
                                               "IO",     "RPM",     "IIM",     "all", "cusp"};
    return sets.count(name) > 0;
  }

  // --- links and joints -------------------------------------------------------------------

  void reject_linkage_velocities() const {
    for (const auto* list : {&ast_.inputs, &ast_.outputs})
      for (const auto& r : *list)
        if (r.kind != ast::RoleDecl::Kind::name)
          throw CompileError(r.location,
                             "rate(), omega(), velocity() and twist() name velocities of links "
                             "and joints; this file has none (name a coordinate or angle)");
  }

  const NameInfo* find_name(const std::string& name) const override {
    const auto it = names_.find(name);
    return it == names_.end() ? nullptr : &it->second;
  }

  const NameInfo* find_link(const std::string& name) const override {
    const auto it = links_.find(name);
    return it == links_.end() ? nullptr : &it->second;
  }

  ex constant(const ast::Expr& e, const std::string& what) override {
    const Lowered v = lower_guarded(e);
    algebra::require_number(v.value, e.location, what);
    evaluate(v.value, e.location, what);
    return v.value;
  }

  // --- expressions -------------------------------------------------------------------------

  /// GiNaC reports some arithmetic failures (a pole, an overflow) as exceptions of its own.
  Lowered lower_guarded(const ast::Expr& e) {
    try {
      return lower(e);
    } catch (const CompileError&) {
      throw;
    } catch (const std::exception& failure) {
      throw CompileError(e.location,
                         std::string("cannot evaluate the expression: ") + failure.what());
    }
  }

  Lowered lower(const ast::Expr& e) {
    using K = ast::Expr::Kind;
    switch (e.kind) {
      case K::number:
        return {exact_number(e), false};
      case K::name:
        return lower_name(e);
      case K::negate: {
        const Lowered a = lower(*e.operands[0]);
        return {algebra::negate(a.value), a.variable};
      }
      case K::add:
      case K::subtract:
      case K::multiply: {
        const Lowered a = lower(*e.operands[0]);
        const Lowered b = lower(*e.operands[1]);
        const ex v = e.kind == K::multiply
                         ? algebra::multiply(a.value, b.value, e.location)
                         : algebra::add(a.value, b.value, e.kind == K::subtract, e.location);
        return {v, a.variable || b.variable};
      }
      case K::tuple: {
        const Arguments args = arguments(e);
        return {algebra::tuple(args.values, args.locations), args.variable};
      }
      case K::divide:
        return lower_division(e);
      case K::power:
        return lower_power(e);
      case K::call:
        return lower_call(e);
    }
    throw CompileError(e.location, "internal error: unknown expression kind");
  }

  /// Decimal literals are exact rationals, so that 1.5^2 stays 9/4 through the algebra.
  static ex exact_number(const ast::Expr& e) {
    std::string_view text = e.text;
    const bool degrees = text.size() > 3 && text.ends_with("deg");
    if (degrees) text.remove_suffix(3);
    const std::optional<GiNaC::numeric> value = exact_decimal(text, DecimalSyntax::token);
    if (!value) throw CompileError(e.location, "number '" + e.text + "' is out of range");
    return degrees ? ex(*value * GiNaC::Pi / 180) : ex(*value);
  }

  Lowered lower_name(const ast::Expr& e) {
    if (e.text == "pi") return {GiNaC::Pi, false};
    const auto it = names_.find(e.text);
    if (it == names_.end())
      throw CompileError(e.location, links_.count(e.text)
                                         ? "'" + e.text + "' is a link, not a number"
                                         : "unknown name '" + e.text + "'");
    switch (it->second.kind) {
      case NameKind::parameter:
        return {out_.parameters[it->second.index].symbol, false};
      case NameKind::coordinate:
        return {variable(it->second.index, VariableKind::coordinate), true};
      case NameKind::angle:
        throw CompileError(e.location,
                           "angle '" + e.text + "' can appear only inside cos() or sin()");
      case NameKind::value:
        return definitions_[it->second.index].lowered;
      case NameKind::link:
      case NameKind::joint:
      case NameKind::freedom:
        throw CompileError(e.location,
                           "'" + e.text + "' is a " +
                               (it->second.kind == NameKind::link    ? "link"
                                : it->second.kind == NameKind::joint ? "joint"
                                                                     : "free joint's quantity") +
                               ", not a number");
    }
    throw CompileError(e.location, "internal error: unknown name kind");
  }

  Lowered lower_division(const ast::Expr& e) {
    const Lowered a = lower(*e.operands[0]);
    const Lowered b = lower(*e.operands[1]);
    algebra::require_number(b.value, e.operands[1]->location, "a divisor");
    if (b.variable)
      throw CompileError(e.location,
                         "non-polynomial term: division by an expression in the coordinates or "
                         "angles");
    if (evaluate(b.value, e.operands[1]->location, "the divisor") == 0.0)
      throw CompileError(e.operands[1]->location, "division by zero");
    return {algebra::divide(a.value, b.value, e.location), a.variable};
  }

  Lowered lower_power(const ast::Expr& e) {
    const Lowered base = lower(*e.operands[0]);
    const Lowered exponent = lower(*e.operands[1]);
    const SourceLocation& at = e.operands[1]->location;
    algebra::require_number(base.value, e.operands[0]->location, "the base of a power");
    algebra::require_number(exponent.value, at, "an exponent");
    if (exponent.variable)
      throw CompileError(at, "non-polynomial term: the exponent depends on coordinates or angles");
    if (!base.variable) {
      // Exact arithmetic on huge constant powers would never finish.
      if (std::fabs(evaluate(exponent.value, at, "the exponent")) > 1024)
        throw CompileError(at, "exponent larger than 1024 in a constant power");
      return {GiNaC::pow(base.value, exponent.value), false};
    }
    if (!GiNaC::is_a<GiNaC::numeric>(exponent.value) ||
        !GiNaC::ex_to<GiNaC::numeric>(exponent.value).is_nonneg_integer())
      throw CompileError(at,
                         "non-polynomial term: a coordinate or angle raised to a power "
                         "that is not a whole number >= 0");
    if (GiNaC::ex_to<GiNaC::numeric>(exponent.value) > kMaxExponent)
      throw CompileError(at, "exponent larger than " + std::to_string(kMaxExponent));
    return {GiNaC::pow(base.value, exponent.value), true};
  }

  Lowered lower_call(const ast::Expr& e) {
    static const std::set<std::string> constant_functions = {"sqrt", "exp",  "log", "tan", "asin",
                                                             "acos", "atan", "cos", "sin"};
    if (algebra::is_function(e.text)) {
      const Arguments args = arguments(e);
      return {algebra::apply(e.text, args.values, args.locations, e.location), args.variable};
    }
    const bool rotation = e.text == "Rx" || e.text == "Ry" || e.text == "Rz";
    if (!constant_functions.count(e.text) && !rotation)
      throw CompileError(e.location, "unknown function '" + e.text + "'");
    if (e.operands.size() != 1)
      throw CompileError(e.location, "'" + e.text + "' takes one argument, given " +
                                         std::to_string(e.operands.size()));
    const ast::Expr& arg = *e.operands[0];
    if (rotation) {
      const AngleSum sum = angle_sum(arg);
      const Phasor p = phasor(sum);
      return {algebra::rotation(e.text[1], p.re, p.im), !sum.multiples.empty()};
    }
    if (e.text == "cos" || e.text == "sin") {
      const AngleSum sum = angle_sum(arg);
      if (!sum.multiples.empty()) {
        const Phasor p = phasor(sum);
        return {e.text == "cos" ? p.re : p.im, true};
      }
    }
    const Lowered a = lower(arg);
    algebra::require_number(a.value, arg.location, "the argument of '" + e.text + "'");
    if (a.variable)
      throw CompileError(
          e.location, "non-polynomial term: '" + e.text + "' of an expression in the coordinates");
    return {apply_function(e.text, a.value), false};
  }

  /// The operands of a call or tuple, lowered, with their places.
  struct Arguments {
    std::vector<ex> values;
    std::vector<SourceLocation> locations;
    bool variable = false;
  };
  Arguments arguments(const ast::Expr& e) {
    Arguments out;
    for (const auto& operand : e.operands) {
      const Lowered v = lower(*operand);
      out.values.push_back(v.value);
      out.locations.push_back(operand->location);
      out.variable = out.variable || v.variable;
    }
    return out;
  }

  static ex apply_function(const std::string& f, const ex& a) {
    if (f == "sqrt") return GiNaC::sqrt(a);
    if (f == "exp") return GiNaC::exp(a);
    if (f == "log") return GiNaC::log(a);
    if (f == "tan") return GiNaC::tan(a);
    if (f == "asin") return GiNaC::asin(a);
    if (f == "acos") return GiNaC::acos(a);
    if (f == "atan") return GiNaC::atan(a);
    if (f == "cos") return GiNaC::cos(a);
    return GiNaC::sin(a);
  }

  /// The argument of cos/sin as k1 t1 + ... + c. Coordinates are not allowed in it.
  AngleSum angle_sum(const ast::Expr& e) {
    using K = ast::Expr::Kind;
    const std::string rule = kAngleArgumentRule;
    switch (e.kind) {
      case K::name: {
        const auto it = names_.find(e.text);
        if (it != names_.end() && it->second.kind == NameKind::angle) {
          AngleSum s;
          s.multiples[it->second.index] = 1;
          return s;
        }
        if (it != names_.end() && it->second.kind == NameKind::coordinate)
          throw CompileError(e.location, "non-polynomial term: cos() or sin() of coordinate '" +
                                             e.text + "'; declare it as an angle");
        return constant_sum(e);
      }
      case K::negate:
        return scaled(angle_sum(*e.operands[0]), -1);
      case K::add:
      case K::subtract: {
        AngleSum a = angle_sum(*e.operands[0]);
        const AngleSum b = scaled(angle_sum(*e.operands[1]), e.kind == K::add ? 1 : -1);
        for (const auto& [q, k] : b.multiples) a.multiples[q] += k;
        a.constant += b.constant;
        return a;
      }
      case K::multiply: {
        const AngleSum a = angle_sum(*e.operands[0]);
        const AngleSum b = angle_sum(*e.operands[1]);
        if (!a.multiples.empty() && !b.multiples.empty())
          throw CompileError(e.location, rule + " (a product of angles is not)");
        const AngleSum& angles = a.multiples.empty() ? b : a;
        const AngleSum& factor = a.multiples.empty() ? a : b;
        if (angles.multiples.empty()) return constant_sum(e);
        return scaled(angles, whole_multiple(factor.constant, e.location));
      }
      case K::number:
      case K::power:
      case K::divide:
      case K::tuple:
      case K::call: {
        // A constant is fine; anything that mentions an angle here is not a whole multiple.
        try {
          return constant_sum(e);
        } catch (const CompileError&) {
          throw CompileError(e.location, rule);
        }
      }
    }
    throw CompileError(e.location, rule);
  }

  /// A part of a cos/sin argument with no angle in it: it must not depend on the variables
  /// either (sin(t) lowers to a variable), or cos(constant) would not be a polynomial.
  AngleSum constant_sum(const ast::Expr& e) {
    const Lowered v = lower(e);
    if (v.variable)
      throw CompileError(e.location,
                         std::string(kAngleArgumentRule) + " (this part depends on the variables)");
    algebra::require_number(v.value, e.location, "the argument of cos() or sin()");
    AngleSum s;
    s.constant = v.value;
    return s;
  }

  static long whole_multiple(const ex& factor, const SourceLocation& at) {
    if (!GiNaC::is_a<GiNaC::numeric>(factor) || !GiNaC::ex_to<GiNaC::numeric>(factor).is_integer())
      throw CompileError(
          at, std::string(kAngleArgumentRule) + " (the multiple must be a whole number)");
    return GiNaC::ex_to<GiNaC::numeric>(factor).to_long();
  }

  static AngleSum scaled(AngleSum s, long k) {
    for (auto& [q, m] : s.multiples) m *= k;
    s.constant = s.constant * k;
    return s;
  }

  /// cos(sum) + i sin(sum) as a polynomial in the cosine and sine variables.
  Phasor phasor(const AngleSum& sum) {
    Phasor p{GiNaC::cos(sum.constant), GiNaC::sin(sum.constant)};
    for (const auto& [q, k] : sum.multiples) {
      if (std::labs(k) > kMaxAngleMultiple)
        throw CompileError(out_.quantities[q].location,
                           "multiple of angle '" + out_.quantities[q].name + "' larger than " +
                               std::to_string(kMaxAngleMultiple));
      // On the unit circle the inverse of cos + i sin is its conjugate.
      const Phasor unit{
          variable(q, VariableKind::cosine),
          k >= 0 ? ex(variable(q, VariableKind::sine)) : ex(-variable(q, VariableKind::sine))};
      for (long i = 0; i < std::labs(k); ++i) p = p * unit;
    }
    return p;
  }

  /// The value of a variable-free expression at the parameters' defaults.
  double evaluate(const ex& e, const SourceLocation& at, const std::string& what) const override {
    GiNaC::exmap defaults;
    for (const auto& p : out_.parameters) defaults[p.symbol] = p.default_value;
    const ex v = e.subs(defaults).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
      throw CompileError(at, what + " is not a real number");
    const double d = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
    if (!std::isfinite(d)) throw CompileError(at, what + " is not a finite number");
    return d;
  }

  static std::string format(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
  }

  const ast::Mechanism& ast_;
  ir::Mechanism out_;
  std::map<std::string, NameInfo> names_;
  std::map<std::string, NameInfo> links_;
  std::vector<Definition> definitions_;
  std::map<std::string, SourceLocation> locations_, link_locations_;
  std::map<std::pair<int, VariableKind>, int> variable_of_;
};

}  // namespace

Resolved resolve(const ast::Mechanism& mechanism) {
  return Resolver(mechanism).run();
}

}  // namespace singc
