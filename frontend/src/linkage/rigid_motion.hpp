// Rigid motions and twists over GiNaC expressions, for the spatial linkage pass. A link's pose
// is composed joint by joint along the spanning tree, and every product is kept multilinear:
// each joint's cosine and sine (or slide) appears at most to the first power in any term, which
// is what keeps the loop equations and L close to the quadratic form of method.md section 3.
#pragma once

#include <ginac/ginac.h>

#include <array>

namespace singc::rigid {

using GiNaC::ex;
using Vec3 = std::array<ex, 3>;
using Mat3 = std::array<Vec3, 3>;  // rows

Vec3 operator+(const Vec3& a, const Vec3& b);
Vec3 operator-(const Vec3& a, const Vec3& b);
Vec3 operator*(const ex& k, const Vec3& v);
Mat3 operator+(const Mat3& a, const Mat3& b);
Mat3 operator-(const Mat3& a, const Mat3& b);
Mat3 operator*(const Mat3& a, const Mat3& b);
Vec3 operator*(const Mat3& a, const Vec3& v);

Mat3 identity();
Mat3 transpose(const Mat3& a);
Vec3 cross(const Vec3& a, const Vec3& b);
ex dot(const Vec3& a, const Vec3& b);
/// [v]x, the matrix of v x (.).
Mat3 skew(const Vec3& v);
Vec3 expanded(const Vec3& v);
Mat3 expanded(const Mat3& m);
/// v / |v| (symbolically: the square root stays exact).
Vec3 normalized(const Vec3& v);
bool is_zero(const Vec3& v);

/// The rotation by the angle whose cosine and sine are c and s about the unit axis u
/// (Rodrigues: c I + s [u]x + (1 - c) u u^T), linear in c and s.
Mat3 rotation_about(const Vec3& u, const ex& c, const ex& s);
/// Rz(phi) Ry(theta) Rx(psi) from the three cosines and sines, as stewart_gough.sym writes it.
Mat3 euler_zyx(const ex& c_phi, const ex& s_phi, const ex& c_theta, const ex& s_theta,
               const ex& c_psi, const ex& s_psi);

/// x -> t + R x, with B = [t]x R, the lower-left block of the motion's adjoint. B is composed
/// with the identity [R a]x R = R [a]x instead of being formed from t and R, because forming it
/// would multiply t and R, whose terms share the same joints' variables, and double degrees.
struct Motion {
  Mat3 R = identity();
  Vec3 t{0, 0, 0};
  Mat3 B{};  // zeros
};

/// parent followed by relative (relative is expressed in the parent's frame).
Motion compose(const Motion& parent, const Motion& relative);

/// The motion of a joint's second link relative to its first, when the joint's point P (first
/// link's frame) moves by `shift` and the second link turns by M about it, Q (second link's
/// frame) being the second link's point at P: x -> P + shift + M (x - Q).
Motion joint_motion(const Vec3& P, const Vec3& shift, const Mat3& M, const Vec3& Q);
/// The inverse of joint_motion(P, shift, M, Q), in the same multilinear form.
Motion inverse_joint_motion(const Vec3& P, const Vec3& shift, const Mat3& M, const Vec3& Q);

/// A twist in Plücker coordinates: angular velocity w and the velocity v of the point at the
/// origin of its frame.
struct Twist {
  Vec3 w{0, 0, 0}, v{0, 0, 0};
};
Twist operator+(const Twist& a, const Twist& b);
Twist operator-(const Twist& a, const Twist& b);
Twist operator*(const ex& k, const Twist& a);
Twist expanded(const Twist& a);

/// A twist given in a link's frame, in the world (the adjoint of the link's motion).
Twist to_world(const Motion& pose, const Twist& local);
/// The unit twist of a turn about the axis u through the point p (both in one frame).
Twist rotation_twist(const Vec3& u, const Vec3& p);
/// The unit twist of a slide along d.
Twist translation_twist(const Vec3& d);

}  // namespace singc::rigid
