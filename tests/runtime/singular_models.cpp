// The builder of hand-made systems and the 3-slider's singularity systems (see
// singular_models.hpp).
#include "singular_models.hpp"

#include <algorithm>
#include <deque>
#include <stdexcept>
#include <utility>

namespace singc::test {

SystemBuilder::SystemBuilder(std::string set, std::vector<SystemQuantity> quantities) {
  system_.mechanism = "hand_built";
  system_.set = std::move(set);
  system_.quantities = std::move(quantities);
}

int SystemBuilder::add(SystemVariable variable, Interval bounds) {
  system_.variables.push_back(std::move(variable));
  system_.initial_box.push_back(bounds);
  return static_cast<int>(system_.variables.size()) - 1;
}

int SystemBuilder::coordinate(int quantity, Interval range) {
  return add({system_.quantities.at(static_cast<std::size_t>(quantity)).name,
              VariableKind::coordinate, quantity},
             range);
}

int SystemBuilder::unit(const std::string& name, double lo, double hi) {
  return add({name, VariableKind::unit, -1, lo, hi}, {lo, hi});
}

int SystemBuilder::defined(const std::string& name, const std::vector<LinearTerm>& terms) {
  const int row = static_cast<int>(system_.equations.size());
  const int w = add({name, VariableKind::defined, -1, -1.0, 1.0, row}, Interval::entire());
  LinearRow definition{{{w, 1.0}}, 0.0};
  for (const LinearTerm& t : terms) definition.terms.push_back({t.column, -t.coefficient});
  system_.equations.push_back(definition);
  return w;
}

int SystemBuilder::square(int x) {
  for (const Square& q : system_.squares) {
    if (q.x == x) return q.y;
  }
  const int y =
      add({system_.variables.at(static_cast<std::size_t>(x)).name + "^2", VariableKind::square, -1},
          Interval::entire());
  system_.squares.push_back({y, x});
  return y;
}

int SystemBuilder::product(int x, int y) {
  if (x == y) throw std::invalid_argument("a product of a variable with itself is a square");
  for (const Product& p : system_.products) {
    if ((p.x == x && p.y == y) || (p.x == y && p.y == x)) return p.z;
  }
  const auto name = [this](int i) {
    return system_.variables.at(static_cast<std::size_t>(i)).name;
  };
  const int z = add({name(x) + "*" + name(y), VariableKind::product, -1}, Interval::entire());
  system_.products.push_back({z, x, y});
  return z;
}

void SystemBuilder::equation(const std::vector<LinearTerm>& terms, double rhs) {
  system_.equations.push_back({terms, rhs});
}

void SystemBuilder::inequality(const std::vector<LinearTerm>& terms, double rhs) {
  system_.inequalities.push_back({terms, rhs});
}

QuadraticSystem SystemBuilder::build() {
  QuadraticSystem out = system_;
  propagate_definitions(out, out.initial_box);
  return out;
}

namespace {

/// The 3-slider's configuration part: the C-space rows over yA, yB, xC.
struct Slider {
  SystemBuilder b;
  int yA, yB, xC;

  Slider(const std::string& set, double L1, double L2)
      : b(set, {{"yA", QuantityKind::coordinate},
                {"yB", QuantityKind::coordinate},
                {"xC", QuantityKind::coordinate}}) {
    const Interval range(-(L1 + L2), L1 + L2);
    yA = b.coordinate(0, range);
    yB = b.coordinate(1, range);
    xC = b.coordinate(2, range);
    b.equation({{b.square(yA), 1.0}, {b.square(xC), 1.0}}, L1 * L1);
    b.equation({{b.square(yB), 1.0}, {b.square(xC), 1.0}}, L2 * L2);
  }
  /// ||(a, c)||^2 = 1, or ||a||^2 = 1 when c < 0.
  void unit_norm(int a, int c = -1) {
    std::vector<LinearTerm> terms{{b.square(a), 1.0}};
    if (c >= 0) terms.push_back({b.square(c), 1.0});
    b.equation(terms, 1.0);
  }
};

// L = [[2 yA, 0, 2 xC], [0, 2 yB, 2 xC]] over (vA, vB, vC) = (input, output, passive).

/// L_I (vB, vC) = 0, ||(vB, vC)|| = 1; RO adds vB^2 >= epsilon.
QuadraticSystem forward(double L1, double L2, const std::string& set, double epsilon) {
  Slider s(set, L1, L2);
  const int vB = s.b.unit("vB", 0.0, 1.0), vC = s.b.unit("vC", -1.0, 1.0);
  s.b.equation({{s.b.product(s.xC, vC), 2.0}}, 0.0);
  s.b.equation({{s.b.product(s.yB, vB), 2.0}, {s.b.product(s.xC, vC), 2.0}}, 0.0);
  s.unit_norm(vB, vC);
  if (set == "RO") s.b.inequality({{s.b.square(vB), 1.0}}, epsilon);
  return s.b.build();
}

/// L_O (vA, vC) = 0, ||(vA, vC)|| = 1; RI adds vA^2 >= epsilon.
QuadraticSystem inverse(double L1, double L2, const std::string& set, double epsilon) {
  Slider s(set, L1, L2);
  const int vA = s.b.unit("vA", 0.0, 1.0), vC = s.b.unit("vC", -1.0, 1.0);
  s.b.equation({{s.b.product(s.yA, vA), 2.0}, {s.b.product(s.xC, vC), 2.0}}, 0.0);
  s.b.equation({{s.b.product(s.xC, vC), 2.0}}, 0.0);
  s.unit_norm(vA, vC);
  if (set == "RI") s.b.inequality({{s.b.square(vA), 1.0}}, epsilon);
  return s.b.build();
}

/// L^T u = (w_i or 0, w_o or 0, 0), ||u|| = 1: II keeps the input row as w, IO the output
/// row, IIM neither; w^2 >= epsilon.
QuadraticSystem left_kernel(double L1, double L2, const std::string& set, double epsilon) {
  Slider s(set, L1, L2);
  const int u1 = s.b.unit("u1", 0.0, 1.0), u2 = s.b.unit("u2", -1.0, 1.0);
  const LinearTerm input{s.b.product(s.yA, u1), 2.0}, output{s.b.product(s.yB, u2), 2.0};
  if (set == "II") {
    const int w = s.b.defined("w_i", {input});
    s.b.inequality({{s.b.square(w), 1.0}}, epsilon);
  } else {
    s.b.equation({input}, 0.0);
  }
  if (set == "IO") {
    const int w = s.b.defined("w_o", {output});
    s.b.inequality({{s.b.square(w), 1.0}}, epsilon);
  } else {
    s.b.equation({output}, 0.0);
  }
  s.b.equation({{s.b.product(s.xC, u1), 2.0}, {s.b.product(s.xC, u2), 2.0}}, 0.0);
  s.unit_norm(u1, u2);
  return s.b.build();
}

/// L_P vC = 0, vC^2 = 1.
QuadraticSystem passive(double L1, double L2) {
  Slider s("RPM", L1, L2);
  const int vC = s.b.unit("vC", 0.0, 1.0);
  s.b.equation({{s.b.product(s.xC, vC), 2.0}}, 0.0);
  s.b.equation({{s.b.product(s.xC, vC), 2.0}}, 0.0);
  s.unit_norm(vC);
  return s.b.build();
}

}  // namespace

std::vector<QuadraticSystem> slider_singularity_systems(double L1, double L2, double epsilon) {
  return {forward(L1, L2, "forward", epsilon),
          inverse(L1, L2, "inverse", epsilon),
          inverse(L1, L2, "RI", epsilon),
          forward(L1, L2, "RO", epsilon),
          left_kernel(L1, L2, "II", epsilon),
          left_kernel(L1, L2, "IO", epsilon),
          passive(L1, L2),
          left_kernel(L1, L2, "IIM", epsilon)};
}

namespace {

// ---- a Model over the hand-built systems ---------------------------------------------------

constexpr int system_count = 8;

/// The tables of one system, kept alive for the Model's pointers.
struct Tables {
  QuadraticSystem system;
  std::vector<Variable> variables;
  std::vector<Entry> entries;
  std::vector<double> coefficients;
};

std::deque<Tables>& tables() {
  static std::deque<Tables> all = [] {
    std::deque<Tables> out;
    for (QuadraticSystem& s : slider_singularity_systems(1.0, 0.8, 1e-4)) {
      Tables t;
      t.system = std::move(s);
      for (const SystemVariable& v : t.system.variables) {
        t.variables.push_back({v.name.c_str(), v.kind, v.quantity, v.lo, v.hi, v.row});
      }
      int row = 0;
      for (const auto* rows : {&t.system.equations, &t.system.inequalities}) {
        for (const LinearRow& r : *rows) {
          for (const LinearTerm& term : r.terms) {
            t.entries.push_back({row, term.column});
            t.coefficients.push_back(term.coefficient);
          }
          ++row;
        }
      }
      out.push_back(std::move(t));
    }
    return out;
  }();
  return all;
}

template <int I>
void linear_data(const double*, double epsilon, double* coefficients, double* rhs) {
  const Tables& t = tables()[I];
  std::copy(t.coefficients.begin(), t.coefficients.end(), coefficients);
  int row = 0;
  for (const LinearRow& r : t.system.equations) rhs[row++] = r.rhs;
  // Every inequality of these systems is ||w||^2 >= epsilon.
  for (std::size_t i = 0; i < t.system.inequalities.size(); ++i) rhs[row++] = epsilon;
}

template <int I>
void evaluate(const double* x, const double*, double* residuals) {
  const QuadraticSystem& s = tables()[I].system;
  const std::vector<double> r = s.residuals(std::vector<double>(x, x + s.variables.size()));
  std::copy(r.begin(), r.end(), residuals);
}

template <int I>
void jacobian(const double* x, const double*, double* j) {
  const QuadraticSystem& s = tables()[I].system;
  const std::size_t n = s.variables.size();
  std::fill(j, j + n * static_cast<std::size_t>(s.residual_count()), 0.0);
  std::size_t row = 0;
  for (const LinearRow& r : s.equations) {
    for (const LinearTerm& t : r.terms)
      j[row * n + static_cast<std::size_t>(t.column)] += t.coefficient;
    ++row;
  }
  for (const Square& q : s.squares) {
    j[row * n + static_cast<std::size_t>(q.y)] = 1.0;
    j[row * n + static_cast<std::size_t>(q.x)] = -2.0 * x[q.x];
    ++row;
  }
  for (const Product& p : s.products) {
    j[row * n + static_cast<std::size_t>(p.z)] = 1.0;
    j[row * n + static_cast<std::size_t>(p.x)] = -x[p.y];
    j[row * n + static_cast<std::size_t>(p.y)] = -x[p.x];
    ++row;
  }
}

template <int I>
void interval_evaluate(const Interval* box, const double*, Interval* residuals) {
  const QuadraticSystem& s = tables()[I].system;
  const std::vector<Interval> r = s.interval_residuals(Box(box, box + s.variables.size()));
  std::copy(r.begin(), r.end(), residuals);
}

template <int I>
SystemModel system_model() {
  const Tables& t = tables()[I];
  return {t.system.set.c_str(),
          "a 3-slider singularity set",
          static_cast<int>(t.variables.size()),
          t.variables.data(),
          static_cast<int>(t.system.equations.size()),
          static_cast<int>(t.system.inequalities.size()),
          static_cast<int>(t.entries.size()),
          t.entries.data(),
          static_cast<int>(t.system.squares.size()),
          t.system.squares.data(),
          static_cast<int>(t.system.products.size()),
          t.system.products.data(),
          linear_data<I>,
          evaluate<I>,
          jacobian<I>,
          interval_evaluate<I>,
          0,
          nullptr};
}

template <int... I>
std::vector<SystemModel> system_models(std::integer_sequence<int, I...>) {
  return {system_model<I>()...};
}

const Quantity slider_quantities[] = {{"yA", QuantityKind::coordinate, Role::input},
                                      {"yB", QuantityKind::coordinate, Role::output},
                                      {"xC", QuantityKind::coordinate, Role::passive}};

void slider_ranges(const double*, double* lo, double* hi) {
  for (int q = 0; q < 3; ++q) lo[q] = -1.8, hi[q] = 1.8;
}

}  // namespace

const Model& slider_singularity_model() {
  static const std::vector<SystemModel> systems =
      system_models(std::make_integer_sequence<int, system_count>());
  static const Model model = {"slider_singular",
                              0,
                              nullptr,
                              nullptr,
                              3,
                              slider_quantities,
                              slider_ranges,
                              system_count,
                              systems.data(),
                              nullptr,
                              "forward",
                              nullptr};
  return model;
}

}  // namespace singc::test
