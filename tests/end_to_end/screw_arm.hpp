// A serial 6R arm by its joints' axes at home (a product of exponentials), computed here and
// not by singc: the tool's pose as `singc --frames variables` reports it (the motion from home:
// world point = R home point + t), and det of the twist Jacobian, the independent check of the
// 6R witnesses and poses of `cuspidal` and `ik`.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace singc::testing {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct ScrewArm {
  /// Each joint's point and unit axis at home, in world coordinates.
  std::array<Eigen::Vector3d, 6> point, axis;

  /// The motion of link `upto` (the first `upto` joints turned) as a 4x4 matrix.
  Eigen::Matrix4d motion(const Vector6d& q, int upto = 6) const {
    Eigen::Matrix4d G = Eigen::Matrix4d::Identity();
    for (int i = 0; i < upto; ++i) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(q[i], axis[std::size_t(i)]).toRotationMatrix();
      Eigen::Matrix4d E = Eigen::Matrix4d::Identity();
      E.block<3, 3>(0, 0) = R;
      E.block<3, 1>(0, 3) = point[std::size_t(i)] - R * point[std::size_t(i)];
      G = G * E;
    }
    return G;
  }

  /// The twist Jacobian: column i the turn of joint i, its angular velocity over the linear
  /// velocity of the world origin's image. Its determinant does not depend on that point.
  Matrix6d jacobian(const Vector6d& q) const {
    Matrix6d J;
    for (int i = 0; i < 6; ++i) {
      const Eigen::Matrix4d G = motion(q, i);
      const Eigen::Vector3d w = G.block<3, 3>(0, 0) * axis[std::size_t(i)];
      const Eigen::Vector3d a = G.block<3, 3>(0, 0) * point[std::size_t(i)] + G.block<3, 1>(0, 3);
      J.block<3, 1>(0, i) = w;
      J.block<3, 1>(3, i) = w.cross(-a);
    }
    return J;
  }

  double determinant(const Vector6d& q) const { return jacobian(q).determinant(); }
};

/// The axes of an arm from its standard DH table at zero angles: joint i turns about z_(i-1)
/// through o_(i-1) of the DH frames.
inline ScrewArm from_dh(const std::array<double, 6>& a, const std::array<double, 6>& d,
                        const std::array<double, 6>& alpha) {
  ScrewArm arm;
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (std::size_t i = 0; i < 6; ++i) {
    arm.point[i] = T.block<3, 1>(0, 3);
    arm.axis[i] = T.block<3, 1>(0, 2);
    Eigen::Matrix4d A;
    const double ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
    A << 1, 0, 0, a[i], 0, ca, -sa, 0, 0, sa, ca, d[i], 0, 0, 0, 1;
    T = T * A;
  }
  return arm;
}

/// The UR5e by its standard DH table (d1, a2, a3, d4, d5, d6; alpha = 90, 0, 0, 90, -90, 0
/// deg), as examples/ur5e.sym writes it.
inline ScrewArm ur5e() {
  return from_dh({0, -0.425, -0.3922, 0, 0, 0}, {0.1625, 0, 0, 0.1333, 0.0997, 0.0996},
                 {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0});
}

/// Wenger's orthogonal 3R with a spherical wrist at its end point E = (4.5, 1, 0)
/// (tests/end_to_end/mechanisms/wenger_6r.sym).
inline ScrewArm wenger_6r() {
  const Eigen::Vector3d E(4.5, 1, 0);
  return {{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(3, 1, 0), E, E, E},
          {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1),
           Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 1, 0)}};
}

}  // namespace singc::testing
