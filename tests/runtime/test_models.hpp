// Hand-written stand-ins for generated code, shared by the runtime tests: the tables and
// kernels singc would emit for two small mechanisms, and a system built without a Model.
#pragma once

#include <singc/model.hpp>
#include <singc/quadratic_system.hpp>

#include <vector>

namespace singc::test {

/// The 3-slider of method.md section 5: quantities yA, yB, xC (coordinates, ranges
/// [-(L1 + L2), L1 + L2]; roles input, output, passive). Parameters L1, L2 (defaults 1, 1).
/// Set "cspace", variables yA, yB, xC, yA^2, yB^2, xC^2:
///   yA^2 + xC^2 = L1^2,  yB^2 + xC^2 = L2^2.
/// Set "IO", variables yA, yB, xC, u1 (unit, [0, 1]), u2 (unit, [-1, 1]), w (defined by row 4),
/// yA^2, yB^2, xC^2, u1^2, u2^2, w^2, yA*u1, yB*u2, xC*u1, xC*u2: the C-space rows and
///   2 yA u1 = 0,  2 xC u1 + 2 xC u2 = 0,  w - 2 yB u2 = 0,  u1^2 + u2^2 = 1,  w^2 >= epsilon.
const Model& three_slider();

/// The 3-slider's C-space bound with these lengths.
QuadraticSystem three_slider_cspace(double L1, double L2);

/// The variables of the 3-slider point with xC = L2 sin(theta), yB = L2 cos(theta),
/// yA = sign sqrt(L1^2 - xC^2); needs L2 <= L1.
std::vector<double> three_slider_point(double L1, double L2, double theta, double sign);

/// A mechanism with an angle t (range [tlo, thi], parameters tlo, thi, defaults -pi, pi) and a
/// coordinate u in [-1, 2]. Variables c_t, s_t, u, c_t^2, s_t^2, u^2, c_t*u; set "cspace":
///   c_t^2 + s_t^2 = 1,  c_t*u - s_t = 0,  u^2 >= epsilon.
const Model& angle_arm();

/// Built by hand (no Model, no kernels): x^2 + y^2 = 1 and x - y = offset, with x, y in
/// [-3, 3]. Offset 0 has the two solutions +-(1/sqrt 2, 1/sqrt 2); offset 4 has none.
QuadraticSystem circle_line(double offset);

}  // namespace singc::test
