// Floating-point frames and their exact counterparts for the URDF reader (see urdf_frames.hpp).
#include "urdf/urdf_frames.hpp"

#include <algorithm>
#include <cmath>

namespace singc::urdf {

double to_double(const GiNaC::ex& e) {
  return GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double();
}

GiNaC::ex exact_angle(const GiNaC::ex& angle, double rounding) {
  const double a = to_double(angle);
  const double k = std::round(a / (M_PI / 2));
  const double tolerance = std::max(1e-9, std::min(rounding, 5e-5));
  if (std::abs(a - k * M_PI / 2) <= tolerance) return GiNaC::numeric(long(k)) * GiNaC::Pi / 2;
  return angle;
}

GiNaC::numeric simplest_rational(double x) {
  const double tolerance = 1e-12 * std::max(1.0, std::abs(x));
  GiNaC::numeric p0 = 1, q0 = 0, p1 = long(std::floor(x)), q1 = 1;
  double rest = x - std::floor(x);
  for (int step = 0; step < 40 && std::abs(to_double(p1 / q1) - x) > tolerance && rest > 0;
       ++step) {
    const double inverse = 1.0 / rest;
    if (inverse > 1e15) break;  // x is the last convergent to double precision
    const long a = long(std::floor(inverse));
    rest = inverse - std::floor(inverse);
    const GiNaC::numeric p2 = a * p1 + p0, q2 = a * q1 + q0;
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
  }
  return p1 / q1;
}

std::array<double, 4> quaternion_product(const std::array<double, 4>& a,
                                         const std::array<double, 4>& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

std::array<double, 3> rotate(const std::array<double, 4>& q, const std::array<double, 3>& v) {
  const std::array<double, 4> p =
      quaternion_product(quaternion_product(q, {0, v[0], v[1], v[2]}), {q[0], -q[1], -q[2], -q[3]});
  return {p[1], p[2], p[3]};
}

std::array<double, 4> rpy_quaternion(double roll, double pitch, double yaw) {
  const std::array<double, 4> x{std::cos(roll / 2), std::sin(roll / 2), 0, 0};
  const std::array<double, 4> y{std::cos(pitch / 2), 0, std::sin(pitch / 2), 0};
  const std::array<double, 4> z{std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
  return quaternion_product(z, quaternion_product(y, x));
}

std::array<double, 4> axis_quaternion(const std::array<double, 3>& u, double angle) {
  const double s = std::sin(angle / 2);
  return {std::cos(angle / 2), s * u[0], s * u[1], s * u[2]};
}

Frame compose(const Frame& parent, const Frame& relative) {
  Frame f;
  f.q = quaternion_product(parent.q, relative.q);
  const std::array<double, 3> offset = rotate(parent.q, relative.t);
  for (int k = 0; k < 3; ++k) f.t[k] = parent.t[k] + offset[k];
  return f;
}

Frame relative_to(const Frame& base, const Frame& f) {
  const std::array<double, 4> undo{base.q[0], -base.q[1], -base.q[2], -base.q[3]};
  Frame out;
  out.q = quaternion_product(undo, f.q);
  out.t = rotate(undo, {f.t[0] - base.t[0], f.t[1] - base.t[1], f.t[2] - base.t[2]});
  return out;
}

/// A quaternion scaled to make its largest component 1 and the others rational gives a
/// rotation that is exactly orthonormal (a quaternion need not be of unit length: its rotation
/// divides by its squared norm), and turns by multiples of pi/2 come out exact since their
/// scaled components are 0 and +-1.
rigid::Motion exact_motion(const Frame& f) {
  double largest = 0;
  for (const double c : f.q)
    if (std::abs(c) > std::abs(largest)) largest = c;
  std::array<GiNaC::numeric, 4> q;
  for (int k = 0; k < 4; ++k) q[k] = simplest_rational(f.q[k] / largest);
  const GiNaC::numeric &w = q[0], &x = q[1], &y = q[2], &z = q[3];
  const GiNaC::numeric n = w * w + x * x + y * y + z * z;
  using rigid::Vec3;
  rigid::Motion m;
  m.R = {
      Vec3{(w * w + x * x - y * y - z * z) / n, 2 * (x * y - w * z) / n, 2 * (x * z + w * y) / n},
      Vec3{2 * (x * y + w * z) / n, (w * w - x * x + y * y - z * z) / n, 2 * (y * z - w * x) / n},
      Vec3{2 * (x * z - w * y) / n, 2 * (y * z + w * x) / n, (w * w - x * x - y * y + z * z) / n}};
  for (int k = 0; k < 3; ++k) m.t[k] = simplest_rational(f.t[k]);
  using rigid::operator*;
  m.B = rigid::expanded(rigid::skew(m.t) * m.R);
  return m;
}

/// The half-angle substitution: with t = tan(a / 2) rational, ((1 - t^2), 2 t) / (1 + t^2) lies
/// on the circle exactly. Near a = pi, where t is unbounded, it is taken from the other side.
std::array<GiNaC::ex, 2> exact_cosine_sine(double a) {
  const double k = std::round(a / (M_PI / 2));
  if (std::abs(a - k * M_PI / 2) < 1e-9) {
    static const int cosines[] = {1, 0, -1, 0};
    const int quarter = int(((long(k) % 4) + 4) % 4);
    return {GiNaC::numeric(cosines[quarter]), GiNaC::numeric(cosines[(quarter + 3) % 4])};
  }
  const bool flipped = std::cos(a) < 0;  // then (c, s) = -(cos(a - pi), sin(a - pi))
  const GiNaC::numeric t = simplest_rational(std::tan((flipped ? a - M_PI : a) / 2));
  const GiNaC::numeric sign = flipped ? -1 : 1;
  return {sign * (1 - t * t) / (1 + t * t), sign * 2 * t / (1 + t * t)};
}

Eigen::MatrixXd chain_twists(const std::vector<ChainJoint>& chain, int columns) {
  struct Screw {
    const ChainJoint* joint;
    Eigen::Vector3d axis, point;
  };
  std::vector<Screw> screws;
  Frame frame;  // the root's, then each joint's
  for (const ChainJoint& j : chain) {
    frame = compose(frame, j.origin);
    if (!j.moves) continue;
    Eigen::Vector3d u(j.axis[0], j.axis[1], j.axis[2]);
    u.normalize();
    const std::array<double, 3> world = rotate(frame.q, {u.x(), u.y(), u.z()});
    screws.push_back({&j, {world[0], world[1], world[2]}, {frame.t[0], frame.t[1], frame.t[2]}});
    Frame moved;
    if (j.prismatic)
      moved.t = {j.value * u.x(), j.value * u.y(), j.value * u.z()};
    else
      moved.q = axis_quaternion({u.x(), u.y(), u.z()}, j.value);
    frame = compose(frame, moved);
  }
  const Eigen::Vector3d tip(frame.t[0], frame.t[1], frame.t[2]);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, columns);
  for (const Screw& s : screws) {
    Eigen::Matrix<double, 6, 1> twist;
    if (s.joint->prismatic)
      twist << Eigen::Vector3d::Zero(), s.axis;
    else
      twist << s.axis, s.axis.cross(tip - s.point);
    J.col(s.joint->column) += s.joint->multiplier * twist;
  }
  return J;
}

std::vector<int> independent_rows(const Eigen::MatrixXd& J, const std::vector<int>& order) {
  std::vector<int> chosen;
  Eigen::MatrixXd rows(0, J.cols());
  for (const int r : order) {
    if (Eigen::Index(chosen.size()) == J.cols()) break;
    Eigen::MatrixXd more(rows.rows() + 1, J.cols());
    more << rows, J.row(r);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(more);
    lu.setThreshold(1e-9);
    if (lu.rank() == more.rows()) {
      rows = more;
      chosen.push_back(r);
    }
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

}  // namespace singc::urdf
