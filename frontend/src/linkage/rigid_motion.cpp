// Rigid motions and twists over GiNaC expressions (see rigid_motion.hpp).
#include "linkage/rigid_motion.hpp"

namespace singc::rigid {

Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 operator*(const ex& k, const Vec3& v) {
  return {k * v[0], k * v[1], k * v[2]};
}
Mat3 operator+(const Mat3& a, const Mat3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Mat3 operator-(const Mat3& a, const Mat3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return out;
}
Vec3 operator*(const Mat3& a, const Vec3& v) {
  return {dot(a[0], v), dot(a[1], v), dot(a[2], v)};
}

Mat3 identity() {
  return {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
}
Mat3 transpose(const Mat3& a) {
  Mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[i][j] = a[j][i];
  return out;
}
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
ex dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Mat3 skew(const Vec3& v) {
  return {Vec3{0, -v[2], v[1]}, Vec3{v[2], 0, -v[0]}, Vec3{-v[1], v[0], 0}};
}
Vec3 expanded(const Vec3& v) {
  return {v[0].expand(), v[1].expand(), v[2].expand()};
}
Mat3 expanded(const Mat3& m) {
  return {expanded(m[0]), expanded(m[1]), expanded(m[2])};
}
Vec3 normalized(const Vec3& v) {
  const ex norm = GiNaC::sqrt(dot(v, v).expand());
  return expanded((1 / norm) * v);
}
bool is_zero(const Vec3& v) {
  return v[0].expand().is_zero() && v[1].expand().is_zero() && v[2].expand().is_zero();
}

Mat3 rotation_about(const Vec3& u, const ex& c, const ex& s) {
  Mat3 out;
  const Mat3 k = skew(u);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out[i][j] = (c * ex(i == j ? 1 : 0) + s * k[i][j] + (1 - c) * u[i] * u[j]).expand();
  return out;
}

Mat3 euler_zyx(const ex& c_phi, const ex& s_phi, const ex& c_theta, const ex& s_theta,
               const ex& c_psi, const ex& s_psi) {
  const Mat3 z = rotation_about({0, 0, 1}, c_phi, s_phi);
  const Mat3 y = rotation_about({0, 1, 0}, c_theta, s_theta);
  const Mat3 x = rotation_about({1, 0, 0}, c_psi, s_psi);
  return expanded(z * y * x);
}

Motion compose(const Motion& parent, const Motion& relative) {
  Motion out;
  out.R = expanded(parent.R * relative.R);
  out.t = expanded(parent.t + parent.R * relative.t);
  // [t_p + R_p t_r]x R_p R_r = [t_p]x R_p R_r + R_p [t_r]x R_r.
  out.B = expanded(parent.B * relative.R + parent.R * relative.B);
  return out;
}

Motion joint_motion(const Vec3& P, const Vec3& shift, const Mat3& M, const Vec3& Q) {
  Motion out;
  const Vec3 at = P + shift;
  out.R = expanded(M);
  out.t = expanded(at - M * Q);
  // [at - M Q]x M = [at]x M - M [Q]x.
  out.B = expanded(skew(at) * M - M * skew(Q));
  return out;
}

Motion inverse_joint_motion(const Vec3& P, const Vec3& shift, const Mat3& M, const Vec3& Q) {
  Motion out;
  const Vec3 at = P + shift;
  const Mat3 Mt = transpose(M);
  out.R = expanded(Mt);
  out.t = expanded(Q - Mt * at);
  // [Q - M^T at]x M^T = [Q]x M^T - M^T [at]x.
  out.B = expanded(skew(Q) * Mt - Mt * skew(at));
  return out;
}

Twist operator+(const Twist& a, const Twist& b) {
  return {a.w + b.w, a.v + b.v};
}
Twist operator-(const Twist& a, const Twist& b) {
  return {a.w - b.w, a.v - b.v};
}
Twist operator*(const ex& k, const Twist& a) {
  return {k * a.w, k * a.v};
}
Twist expanded(const Twist& a) {
  return {expanded(a.w), expanded(a.v)};
}

Twist to_world(const Motion& pose, const Twist& local) {
  return expanded(Twist{pose.R * local.w, pose.B * local.w + pose.R * local.v});
}

Twist rotation_twist(const Vec3& u, const Vec3& p) {
  return expanded(Twist{u, cross(p, u)});
}

Twist translation_twist(const Vec3& d) {
  return expanded(Twist{{0, 0, 0}, d});
}

}  // namespace singc::rigid
