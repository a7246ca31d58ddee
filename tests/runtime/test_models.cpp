// The hand-written tables and kernels of the test mechanisms (see test_models.hpp), written the
// way singc's codegen emits them: static arrays and allocation-free functions.
#include "test_models.hpp"

#include <cmath>
#include <numbers>

namespace singc::test {
namespace {

// ---- 3-slider --------------------------------------------------------------------------
namespace slider {

const char* const parameter_names[] = {"L1", "L2"};
const double parameter_defaults[] = {1.0, 1.0};
const Quantity quantities[] = {{"yA", QuantityKind::coordinate, Role::input},
                               {"yB", QuantityKind::coordinate, Role::output},
                               {"xC", QuantityKind::coordinate, Role::passive}};
const Variable variables[] = {{"yA", VariableKind::coordinate, 0, 0.0, 0.0, -1},
                              {"yB", VariableKind::coordinate, 1, 0.0, 0.0, -1},
                              {"xC", VariableKind::coordinate, 2, 0.0, 0.0, -1},
                              {"yA^2", VariableKind::square, -1, 0.0, 0.0, -1},
                              {"yB^2", VariableKind::square, -1, 0.0, 0.0, -1},
                              {"xC^2", VariableKind::square, -1, 0.0, 0.0, -1}};
const Entry entries[] = {{0, 3}, {0, 5}, {1, 4}, {1, 5}};
const Square squares[] = {{3, 0}, {4, 1}, {5, 2}};

void ranges(const double* p, double* lo, double* hi) {
  for (int q = 0; q < 3; ++q) {
    lo[q] = -(p[0] + p[1]);
    hi[q] = p[0] + p[1];
  }
}

void linear_data(const double* p, double, double* coefficients, double* rhs) {
  for (int e = 0; e < 4; ++e) coefficients[e] = 1.0;
  rhs[0] = p[0] * p[0];
  rhs[1] = p[1] * p[1];
}

void evaluate(const double* x, const double* p, double* r) {
  r[0] = x[3] + x[5] - p[0] * p[0];
  r[1] = x[4] + x[5] - p[1] * p[1];
  r[2] = x[3] - x[0] * x[0];
  r[3] = x[4] - x[1] * x[1];
  r[4] = x[5] - x[2] * x[2];
}

void jacobian(const double* x, const double*, double* j) {
  for (int i = 0; i < 30; ++i) j[i] = 0.0;
  j[0 * 6 + 3] = 1.0, j[0 * 6 + 5] = 1.0;
  j[1 * 6 + 4] = 1.0, j[1 * 6 + 5] = 1.0;
  j[2 * 6 + 3] = 1.0, j[2 * 6 + 0] = -2.0 * x[0];
  j[3 * 6 + 4] = 1.0, j[3 * 6 + 1] = -2.0 * x[1];
  j[4 * 6 + 5] = 1.0, j[4 * 6 + 2] = -2.0 * x[2];
}

void interval_evaluate(const Interval* x, const double* p, Interval* r) {
  r[0] = x[3] + x[5] - Interval(p[0]) * Interval(p[0]);
  r[1] = x[4] + x[5] - Interval(p[1]) * Interval(p[1]);
  r[2] = x[3] - sqr(x[0]);
  r[3] = x[4] - sqr(x[1]);
  r[4] = x[5] - sqr(x[2]);
}

// The IO set of method.md section 2 (L1 = L2 = 1: the four points (+-1, +-1, 0)):
//   L^T u = (w_o, 0, 0) over (vA, vB, vC) = (input, output, passive), ||u||^2 = 1,
//   w_o^2 >= epsilon, with w_o = 2 yB u2 a defined variable. Rows:
//   0: yA^2 + xC^2 = L1^2   1: yB^2 + xC^2 = L2^2   2: 2 yA*u1 = 0   3: 2 xC*u1 + 2 xC*u2 = 0
//   4: w - 2 yB*u2 = 0      5: u1^2 + u2^2 = 1      6 (inequality): w^2 >= epsilon
namespace io {

const Variable variables[] = {{"yA", VariableKind::coordinate, 0, 0.0, 0.0, -1},
                              {"yB", VariableKind::coordinate, 1, 0.0, 0.0, -1},
                              {"xC", VariableKind::coordinate, 2, 0.0, 0.0, -1},
                              {"u1", VariableKind::unit, -1, 0.0, 1.0, -1},
                              {"u2", VariableKind::unit, -1, -1.0, 1.0, -1},
                              {"w", VariableKind::defined, -1, 0.0, 0.0, 4},
                              {"yA^2", VariableKind::square, -1, 0.0, 0.0, -1},
                              {"yB^2", VariableKind::square, -1, 0.0, 0.0, -1},
                              {"xC^2", VariableKind::square, -1, 0.0, 0.0, -1},
                              {"u1^2", VariableKind::square, -1, 0.0, 0.0, -1},
                              {"u2^2", VariableKind::square, -1, 0.0, 0.0, -1},
                              {"w^2", VariableKind::square, -1, 0.0, 0.0, -1},
                              {"yA*u1", VariableKind::product, -1, 0.0, 0.0, -1},
                              {"yB*u2", VariableKind::product, -1, 0.0, 0.0, -1},
                              {"xC*u1", VariableKind::product, -1, 0.0, 0.0, -1},
                              {"xC*u2", VariableKind::product, -1, 0.0, 0.0, -1}};
constexpr int n = 16;
const Entry entries[] = {{0, 6},  {0, 8}, {1, 7},  {1, 8}, {2, 12}, {3, 14},
                         {3, 15}, {4, 5}, {4, 13}, {5, 9}, {5, 10}, {6, 11}};
const Square squares[] = {{6, 0}, {7, 1}, {8, 2}, {9, 3}, {10, 4}, {11, 5}};
const Product products[] = {{12, 0, 3}, {13, 1, 4}, {14, 2, 3}, {15, 2, 4}};
const double coefficient[] = {1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 1.0, -2.0, 1.0, 1.0, 1.0};

void linear_data(const double* p, double epsilon, double* coefficients, double* rhs) {
  for (int e = 0; e < 12; ++e) coefficients[e] = coefficient[e];
  const double b[] = {p[0] * p[0], p[1] * p[1], 0.0, 0.0, 0.0, 1.0, epsilon};
  for (int r = 0; r < 7; ++r) rhs[r] = b[r];
}

// Residuals: the six equations, the six squares, the four products.
template <typename T, typename Sqr, typename Mul>
void residuals(const T* x, const double* p, T* r, Sqr square, Mul multiply) {
  r[0] = x[6] + x[8] - T(p[0]) * T(p[0]);
  r[1] = x[7] + x[8] - T(p[1]) * T(p[1]);
  r[2] = T(2.0) * x[12];
  r[3] = T(2.0) * x[14] + T(2.0) * x[15];
  r[4] = x[5] - T(2.0) * x[13];
  r[5] = x[9] + x[10] - T(1.0);
  for (int i = 0; i < 6; ++i) r[6 + i] = x[squares[i].y] - square(x[squares[i].x]);
  for (int i = 0; i < 4; ++i) {
    r[12 + i] = x[products[i].z] - multiply(x[products[i].x], x[products[i].y]);
  }
}

void evaluate(const double* x, const double* p, double* r) {
  residuals<double>(
      x, p, r, [](double v) { return v * v; }, [](double a, double b) { return a * b; });
}

void jacobian(const double* x, const double*, double* j) {
  for (int i = 0; i < 16 * n; ++i) j[i] = 0.0;
  for (int e = 0; e < 12; ++e) {
    if (entries[e].row < 6) j[entries[e].row * n + entries[e].column] = coefficient[e];
  }
  for (int i = 0; i < 6; ++i) {
    j[(6 + i) * n + squares[i].y] = 1.0;
    j[(6 + i) * n + squares[i].x] = -2.0 * x[squares[i].x];
  }
  for (int i = 0; i < 4; ++i) {
    const Product& q = products[i];
    j[(12 + i) * n + q.z] = 1.0;
    j[(12 + i) * n + q.x] = -x[q.y];
    j[(12 + i) * n + q.y] = -x[q.x];
  }
}

void interval_evaluate(const Interval* x, const double* p, Interval* r) {
  residuals<Interval>(
      x, p, r, [](Interval v) { return sqr(v); }, [](Interval a, Interval b) { return a * b; });
}

}  // namespace io

const SystemModel systems[] = {
    {"cspace", "the configuration space", 6, variables, 2, 0, 4, entries, 3, squares, 0, nullptr,
     linear_data, evaluate, jacobian, interval_evaluate, 0, nullptr},
    {"IO", "impossible output", io::n, io::variables, 6, 1, 12, io::entries, 6, io::squares, 4,
     io::products, io::linear_data, io::evaluate, io::jacobian, io::interval_evaluate, 0, nullptr}};
const Model model = {
    "three_slider", 2,       parameter_names, parameter_defaults, 3, quantities, ranges, 2, systems,
    nullptr,        nullptr, nullptr};

}  // namespace slider

// ---- angle arm -------------------------------------------------------------------------
namespace arm {

const char* const parameter_names[] = {"tlo", "thi"};
const double parameter_defaults[] = {-std::numbers::pi, std::numbers::pi};
const Quantity quantities[] = {{"t", QuantityKind::angle, Role::input},
                               {"u", QuantityKind::coordinate, Role::output}};
const Variable variables[] = {{"c_t", VariableKind::cosine, 0, 0.0, 0.0, -1},
                              {"s_t", VariableKind::sine, 0, 0.0, 0.0, -1},
                              {"u", VariableKind::coordinate, 1, 0.0, 0.0, -1},
                              {"c_t^2", VariableKind::square, -1, 0.0, 0.0, -1},
                              {"s_t^2", VariableKind::square, -1, 0.0, 0.0, -1},
                              {"u^2", VariableKind::square, -1, 0.0, 0.0, -1},
                              {"c_t*u", VariableKind::product, -1, 0.0, 0.0, -1}};
// Rows: 0: c^2 + s^2 = 1, 1: c u - s = 0, 2 (inequality): u^2 >= epsilon.
const Entry entries[] = {{0, 3}, {0, 4}, {1, 6}, {1, 1}, {2, 5}};
const Square squares[] = {{3, 0}, {4, 1}, {5, 2}};
const Product products[] = {{6, 0, 2}};

void ranges(const double* p, double* lo, double* hi) {
  lo[0] = p[0], hi[0] = p[1];
  lo[1] = -1.0, hi[1] = 2.0;
}

void linear_data(const double*, double epsilon, double* coefficients, double* rhs) {
  const double c[] = {1.0, 1.0, 1.0, -1.0, 1.0};
  for (int e = 0; e < 5; ++e) coefficients[e] = c[e];
  rhs[0] = 1.0, rhs[1] = 0.0, rhs[2] = epsilon;
}

void evaluate(const double* x, const double*, double* r) {
  r[0] = x[3] + x[4] - 1.0;
  r[1] = x[6] - x[1];
  r[2] = x[3] - x[0] * x[0];
  r[3] = x[4] - x[1] * x[1];
  r[4] = x[5] - x[2] * x[2];
  r[5] = x[6] - x[0] * x[2];
}

void jacobian(const double* x, const double*, double* j) {
  for (int i = 0; i < 42; ++i) j[i] = 0.0;
  j[0 * 7 + 3] = 1.0, j[0 * 7 + 4] = 1.0;
  j[1 * 7 + 6] = 1.0, j[1 * 7 + 1] = -1.0;
  j[2 * 7 + 3] = 1.0, j[2 * 7 + 0] = -2.0 * x[0];
  j[3 * 7 + 4] = 1.0, j[3 * 7 + 1] = -2.0 * x[1];
  j[4 * 7 + 5] = 1.0, j[4 * 7 + 2] = -2.0 * x[2];
  j[5 * 7 + 6] = 1.0, j[5 * 7 + 0] = -x[2], j[5 * 7 + 2] = -x[0];
}

void interval_evaluate(const Interval* x, const double*, Interval* r) {
  r[0] = x[3] + x[4] - Interval(1.0);
  r[1] = x[6] - x[1];
  r[2] = x[3] - sqr(x[0]);
  r[3] = x[4] - sqr(x[1]);
  r[4] = x[5] - sqr(x[2]);
  r[5] = x[6] - x[0] * x[2];
}

const SystemModel systems[] = {{"cspace", "the configuration space", 7, variables, 2, 1, 5, entries,
                                3, squares, 1, products, linear_data, evaluate, jacobian,
                                interval_evaluate, 0, nullptr}};
const Model model = {"angle_arm", 2,          parameter_names, parameter_defaults,
                     2,           quantities, ranges,          1,
                     systems,     nullptr,    nullptr,         nullptr};

}  // namespace arm

}  // namespace

const Model& three_slider() {
  return slider::model;
}
QuadraticSystem three_slider_cspace(double L1, double L2) {
  Binding binding;
  binding.parameters = {L1, L2};
  return bind(three_slider(), three_slider().systems[0], binding);
}
const Model& angle_arm() {
  return arm::model;
}

std::vector<double> three_slider_point(double L1, double L2, double theta, double sign) {
  const double xC = L2 * std::sin(theta);
  const double yB = L2 * std::cos(theta);
  const double yA = sign * std::sqrt(std::max(0.0, L1 * L1 - xC * xC));
  return {yA, yB, xC, yA * yA, yB * yB, xC * xC};
}

QuadraticSystem circle_line(double offset) {
  QuadraticSystem s;
  s.mechanism = "circle_line";
  s.set = "points";
  s.variables = {{"x", VariableKind::coordinate, -1},
                 {"y", VariableKind::coordinate, -1},
                 {"x^2", VariableKind::square, -1},
                 {"y^2", VariableKind::square, -1}};
  s.equations = {{{{2, 1.0}, {3, 1.0}}, 1.0}, {{{0, 1.0}, {1, -1.0}}, offset}};
  s.squares = {{2, 0}, {3, 1}};
  s.initial_box = {{-3.0, 3.0}, {-3.0, 3.0}, Interval::entire(), Interval::entire()};
  propagate_definitions(s, s.initial_box);
  return s;
}

}  // namespace singc::test
