// The URDF reader's numbers: frames composed in floating point (unit quaternions) along the
// tree, and made exact afterwards, so that a file's decimals give the exact polynomials of the
// same chain written in .sym (see urdf.cpp).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "linkage/rigid_motion.hpp"

namespace singc::urdf {

/// A frame in floating point: the rotation as a unit quaternion (w, x, y, z), and the origin.
struct Frame {
  std::array<double, 4> q{1, 0, 0, 0};
  std::array<double, 3> t{0, 0, 0};
};

std::array<double, 4> quaternion_product(const std::array<double, 4>& a,
                                         const std::array<double, 4>& b);
std::array<double, 3> rotate(const std::array<double, 4>& q, const std::array<double, 3>& v);
/// URDF's rpy: the rotation Rz(yaw) Ry(pitch) Rx(roll), as a quaternion.
std::array<double, 4> rpy_quaternion(double roll, double pitch, double yaw);
/// The turn by `angle` about the unit axis u.
std::array<double, 4> axis_quaternion(const std::array<double, 3>& u, double angle);
/// parent followed by relative (relative is expressed in the parent's frame).
Frame compose(const Frame& parent, const Frame& relative);
/// The frame seen from `base`: base^-1 f.
Frame relative_to(const Frame& base, const Frame& f);

/// The simplest rational within 1e-12 (relative, for large x) of x: the first convergent of its
/// continued fraction that close. A decimal as written (0.1625) comes back exactly (13/80).
GiNaC::numeric simplest_rational(double x);

/// An angle that is a multiple of pi/2 to the precision it was written with (`rounding`, half
/// a unit of its last digit: 1.5708 and 3.1416 as well as 1.5707963267949), or within 1e-9 of
/// one, is that multiple exactly; others stay as given. The precision counts up to 5e-5, so
/// that 1.571 or 1.57 stays what it says, as does a calibrated file's 1.570451237.
GiNaC::ex exact_angle(const GiNaC::ex& angle, double rounding = 0);

/// The exact rigid motion nearest a frame: exactly orthonormal, its rotation and origin within
/// about 1e-12 of the frame's.
rigid::Motion exact_motion(const Frame& f);

/// A rational point (c, s) on the unit circle within about 1e-12 of (cos a, sin a), exact
/// (0, +-1) at multiples of pi/2: c^2 + s^2 = 1 holds exactly, so that a turn by it is a
/// rotation.
std::array<GiNaC::ex, 2> exact_cosine_sine(double a);

double to_double(const GiNaC::ex& e);

/// A joint of a chain in floating point, for the chain's twist.
struct ChainJoint {
  Frame origin;  // in its parent's frame, as the file's <origin>
  bool moves = false, prismatic = false;
  std::array<double, 3> axis{0, 0, 0};  // in its own frame
  int column = -1;                      // the input it moves with
  double multiplier = 1;                // its rate per unit of that input's
  double value = 0;                     // where it is
};

/// The tip's twist per unit rate of each input (a column each), rows wx, wy, wz, vx, vy, vz:
/// the angular velocity and the velocity of the tip frame's origin, in the chain's root frame.
Eigen::MatrixXd chain_twists(const std::vector<ChainJoint>& chain, int columns);

/// The rows of J, taken in `order` while each adds to the rank of those before it.
std::vector<int> independent_rows(const Eigen::MatrixXd& J, const std::vector<int>& order);

}  // namespace singc::urdf
