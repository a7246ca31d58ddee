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
const Variable variables[] = {
    {"yA", VariableKind::coordinate, 0}, {"yB", VariableKind::coordinate, 1},
    {"xC", VariableKind::coordinate, 2}, {"yA^2", VariableKind::square, -1},
    {"yB^2", VariableKind::square, -1},  {"xC^2", VariableKind::square, -1}};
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

const SystemModel systems[] = {{"cspace", 6, variables, 2, 0, 4, entries, 3, squares, 0, nullptr,
                                linear_data, evaluate, jacobian, interval_evaluate}};
const Model model = {"three_slider", 2, parameter_names, parameter_defaults, 3, quantities,
                     ranges,         1, systems};

}  // namespace slider

// ---- angle arm -------------------------------------------------------------------------
namespace arm {

const char* const parameter_names[] = {"tlo", "thi"};
const double parameter_defaults[] = {-std::numbers::pi, std::numbers::pi};
const Quantity quantities[] = {{"t", QuantityKind::angle, Role::input},
                               {"u", QuantityKind::coordinate, Role::output}};
const Variable variables[] = {
    {"c_t", VariableKind::cosine, 0},    {"s_t", VariableKind::sine, 0},
    {"u", VariableKind::coordinate, 1},  {"c_t^2", VariableKind::square, -1},
    {"s_t^2", VariableKind::square, -1}, {"u^2", VariableKind::square, -1},
    {"c_t*u", VariableKind::product, -1}};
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

const SystemModel systems[] = {{"cspace", 7, variables, 2, 1, 5, entries, 3, squares, 1, products,
                                linear_data, evaluate, jacobian, interval_evaluate}};
const Model model = {"angle_arm", 2, parameter_names, parameter_defaults, 2, quantities,
                     ranges,      1, systems};

}  // namespace arm

}  // namespace

const Model& three_slider() {
  return slider::model;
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
