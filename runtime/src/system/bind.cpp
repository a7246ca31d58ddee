// bind(): turns a generated SystemModel plus run-time choices (parameters, epsilon, fixes) into
// a numeric QuadraticSystem with its initial box.
#include <singc/angle.hpp>
#include <singc/model_sets.hpp>
#include <singc/quadratic_system.hpp>

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace singc {
namespace {

std::string number_text(double v) {
  std::ostringstream text;
  text << std::setprecision(17) << v;
  return text.str();
}

void check_parameters(const Model& model, const Binding& binding) {
  if (binding.parameters.size() != static_cast<std::size_t>(model.parameter_count)) {
    throw std::invalid_argument("expected " + std::to_string(model.parameter_count) +
                                " parameter values, got " +
                                std::to_string(binding.parameters.size()));
  }
  for (int i = 0; i < model.parameter_count; ++i) {
    if (!std::isfinite(binding.parameters[static_cast<std::size_t>(i)])) {
      throw std::invalid_argument(std::string("parameter '") + model.parameter_names[i] +
                                  "' is not a finite number");
    }
  }
  if (!std::isfinite(binding.epsilon) || binding.epsilon < 0.0) {
    throw std::invalid_argument("epsilon must be a finite number >= 0");
  }
}

/// The quantity ranges for the bound parameters, validated.
std::vector<Interval> quantity_ranges(const Model& model, const Binding& binding) {
  const auto count = static_cast<std::size_t>(model.quantity_count);
  std::vector<double> lo(count), hi(count);
  if (count > 0) model.ranges(binding.parameters.data(), lo.data(), hi.data());
  std::vector<Interval> ranges(count);
  for (std::size_t q = 0; q < count; ++q) {
    if (!std::isfinite(lo[q]) || !std::isfinite(hi[q]) || !(lo[q] <= hi[q])) {
      throw std::invalid_argument(std::string("the range of '") + model.quantities[q].name +
                                  "' is [" + number_text(lo[q]) + ", " + number_text(hi[q]) +
                                  "], which is not a non-empty finite interval");
    }
    ranges[q] = {lo[q], hi[q]};
  }
  return ranges;
}

void check_fixes(const Model& model, const Binding& binding, const std::vector<Interval>& ranges) {
  for (const auto& [q, value] : binding.fixes) {
    if (q < 0 || q >= model.quantity_count) {
      throw std::invalid_argument("fix of quantity index " + std::to_string(q) +
                                  ", which does not exist");
    }
    const Quantity& quantity = model.quantities[q];
    if (!std::isfinite(value)) {
      throw std::invalid_argument(std::string("the fixed value of '") + quantity.name +
                                  "' is not a finite number");
    }
    // An angle's value is only meaningful modulo 2 pi, so only coordinates are range-checked.
    const Interval range = ranges[static_cast<std::size_t>(q)];
    if (quantity.kind == QuantityKind::coordinate && !range.contains(value)) {
      throw std::invalid_argument(std::string("the fixed value ") + number_text(value) + " of '" +
                                  quantity.name + "' is outside its range [" +
                                  number_text(range.lo) + ", " + number_text(range.hi) + "]");
    }
  }
}

/// Generated tables are trusted, but a bad index would corrupt memory: fail loudly instead.
void check_tables(const Model& model, const SystemModel& system) {
  const auto bad = [&system](const std::string& what) {
    throw std::invalid_argument(std::string("system '") + system.name + "' is malformed: " + what);
  };
  const auto is_variable = [&system](int i) { return i >= 0 && i < system.variable_count; };
  for (int i = 0; i < system.variable_count; ++i) {
    const Variable& v = system.variables[i];
    const bool needs_quantity = v.kind == VariableKind::coordinate ||
                                v.kind == VariableKind::cosine || v.kind == VariableKind::sine;
    if (needs_quantity && (v.quantity < 0 || v.quantity >= model.quantity_count)) {
      bad(std::string("variable '") + v.name + "' has no quantity");
    }
    if (has_own_bounds(v.kind) && !(std::isfinite(v.lo) && std::isfinite(v.hi) && v.lo <= v.hi)) {
      bad(std::string(name_of(v.kind)) + " variable '" + v.name + "' has bounds [" +
          number_text(v.lo) + ", " + number_text(v.hi) + "]");
    }
    if (v.kind == VariableKind::defined) {
      int occurrences = 0;
      for (int e = 0; e < system.entry_count; ++e) {
        occurrences += system.entries[e].row == v.row && system.entries[e].column == i ? 1 : 0;
      }
      if (v.row < 0 || v.row >= system.equation_count || occurrences != 1) {
        bad(std::string("defined variable '") + v.name + "' is not in its equation row " +
            std::to_string(v.row) + " exactly once");
      }
    }
  }
  const int row_count = system.equation_count + system.inequality_count;
  for (int e = 0; e < system.entry_count; ++e) {
    const Entry& entry = system.entries[e];
    if (entry.row < 0 || entry.row >= row_count || !is_variable(entry.column)) bad("bad entry");
  }
  for (int i = 0; i < system.square_count; ++i) {
    if (!is_variable(system.squares[i].y) || !is_variable(system.squares[i].x)) bad("bad square");
  }
  for (int i = 0; i < system.product_count; ++i) {
    const Product& p = system.products[i];
    if (!is_variable(p.z) || !is_variable(p.x) || !is_variable(p.y)) bad("bad product");
  }
}

/// The linear rows of the system for the bound parameters and epsilon.
void add_linear_rows(const SystemModel& system, const Binding& binding, QuadraticSystem& out) {
  const int row_count = system.equation_count + system.inequality_count;
  std::vector<double> coefficients(static_cast<std::size_t>(system.entry_count));
  std::vector<double> rhs(static_cast<std::size_t>(row_count));
  system.linear_data(binding.parameters.data(), binding.epsilon, coefficients.data(), rhs.data());
  std::vector<LinearRow> rows(static_cast<std::size_t>(row_count));
  for (int r = 0; r < row_count; ++r) rows[static_cast<std::size_t>(r)].rhs = rhs[r];
  for (int e = 0; e < system.entry_count; ++e) {
    const Entry& entry = system.entries[e];
    rows[static_cast<std::size_t>(entry.row)].terms.push_back(
        {entry.column, coefficients[static_cast<std::size_t>(e)]});
  }
  const auto split = rows.begin() + system.equation_count;
  out.equations.assign(rows.begin(), split);
  out.inequalities.assign(split, rows.end());
}

/// Bounds of a cosine/sine variable whose angle lies in `range`.
Interval trig_bounds(VariableKind kind, Interval range) {
  return kind == VariableKind::cosine ? cos_enclosure(range) : sin_enclosure(range);
}

/// The initial bounds of a primary variable; the others (defined variables, squares and
/// products) start unbounded and are narrowed by propagate_definitions.
Interval primary_bounds(const SystemVariable& v, const std::vector<Interval>& ranges,
                        const Binding& binding) {
  if (has_own_bounds(v.kind)) return {v.lo, v.hi};
  if (!is_primary(v.kind)) return Interval::entire();
  const auto fix = binding.fixes.find(v.quantity);
  if (v.kind == VariableKind::coordinate) {
    if (fix == binding.fixes.end()) return ranges[static_cast<std::size_t>(v.quantity)];
    return {rounding::down(fix->second), rounding::up(fix->second)};
  }
  if (fix == binding.fixes.end())
    return trig_bounds(v.kind, ranges[static_cast<std::size_t>(v.quantity)]);
  return trig_bounds(v.kind, Interval(fix->second));
}

/// The variables of `kind` (cosine or sine) for each quantity, -1 where there is none.
std::vector<int> variable_of_quantity(const QuadraticSystem& system, VariableKind kind) {
  std::vector<int> index(system.quantities.size(), -1);
  for (std::size_t i = 0; i < system.variables.size(); ++i) {
    const SystemVariable& v = system.variables[i];
    if (v.kind == kind && v.quantity >= 0)
      index[static_cast<std::size_t>(v.quantity)] = static_cast<int>(i);
  }
  return index;
}

/// cos(m) c + sin(m) s >= cos(h) for each angle with a partial, unfixed range: on the unit
/// circle it is cos(t - m) >= cos(h), exactly the arc |t - m| <= h.
void add_chord_inequalities(const std::vector<Interval>& ranges, const Binding& binding,
                            QuadraticSystem& out) {
  const std::vector<int> cosine = variable_of_quantity(out, VariableKind::cosine);
  const std::vector<int> sine = variable_of_quantity(out, VariableKind::sine);
  for (std::size_t q = 0; q < out.quantities.size(); ++q) {
    const Interval range = ranges[q];
    if (cosine[q] < 0 || sine[q] < 0 || binding.fixes.count(static_cast<int>(q)) != 0) continue;
    if (!(range.width() < 2.0 * std::numbers::pi)) continue;
    const double m = range.mid();
    const double h = 0.5 * range.width();
    const double cm = std::cos(m), sm = std::sin(m), ch = std::cos(h);
    // Covers the rounding of m, h and the three cosines, for angles of moderate size.
    const double margin = 1e-12 * (1.0 + std::abs(range.lo) + std::abs(range.hi));
    out.inequalities.push_back({{{cosine[q], cm}, {sine[q], sm}}, ch - margin});
  }
}

/// The systems named by system.alternatives, bound alike. One level only: a set is one union;
/// and each over the set's configuration variables, so that a box of one is a box of the set.
std::vector<QuadraticSystem> bind_alternatives(const Model& model, const SystemModel& system,
                                               const Binding& binding, const QuadraticSystem& set) {
  std::vector<QuadraticSystem> bound;
  for (int k = 0; k < system.alternative_count; ++k) {
    const std::string name = system.alternatives[k];
    const SystemModel* found = find_system(model, name);
    const auto malformed = [&](const std::string& why) {
      return std::invalid_argument(std::string("system '") + system.name +
                                   "' is malformed: its alternative '" + name + "' " + why);
    };
    if (found == nullptr) throw malformed("is no system of the model");
    if (found->alternative_count != 0) throw malformed("has alternatives of its own");
    bound.push_back(bind(model, *found, binding));
    if (!same_configuration(bound.back(), set))
      throw malformed("has other configuration variables");
  }
  return bound;
}

}  // namespace

QuadraticSystem bind(const Model& model, const SystemModel& system, const Binding& binding) {
  check_tables(model, system);
  check_parameters(model, binding);
  const std::vector<Interval> ranges = quantity_ranges(model, binding);
  check_fixes(model, binding, ranges);

  QuadraticSystem out;
  out.mechanism = model.name;
  out.set = system.name;
  for (int q = 0; q < model.quantity_count; ++q) {
    out.quantities.push_back({model.quantities[q].name, model.quantities[q].kind,
                              ranges[static_cast<std::size_t>(q)], binding.fixes.count(q) != 0,
                              model.quantities[q].role});
  }
  for (int i = 0; i < system.variable_count; ++i) {
    const Variable& v = system.variables[i];
    out.variables.push_back({v.name, v.kind, v.quantity, v.lo, v.hi, v.row});
  }
  add_linear_rows(system, binding, out);
  out.squares.assign(system.squares, system.squares + system.square_count);
  out.products.assign(system.products, system.products + system.product_count);
  out.parameters = binding.parameters;
  out.kernels = &system;

  for (const SystemVariable& v : out.variables) {
    out.initial_box.push_back(primary_bounds(v, ranges, binding));
  }
  // An empty initial box is a system without solutions; solve() then proves nothing remains.
  propagate_definitions(out, out.initial_box);
  add_chord_inequalities(ranges, binding, out);
  out.alternatives = bind_alternatives(model, system, binding, out);
  return out;
}

}  // namespace singc
