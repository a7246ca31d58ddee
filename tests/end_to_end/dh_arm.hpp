// A serial positioning arm by its standard Denavit-Hartenberg table, computed here and not by
// singc: its end point, and det of the Jacobian of the end point's position in the joint
// angles (central differences, or from the joints' axes), the independent check of aspects,
// paths, cuspidal witnesses and cusp points on the 3R arms of tests/end_to_end/mechanisms.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace singc::testing {

struct DhArm {
  std::array<double, 3> a, d, alpha;  ///< alpha in radians

  /// Link i's transform at joint angle t: Rot_z(t) Trans_z(d) Trans_x(a) Rot_x(alpha).
  Eigen::Matrix4d link(int i, double t) const {
    const double ct = std::cos(t), st = std::sin(t), ca = std::cos(alpha[i]),
                 sa = std::sin(alpha[i]);
    Eigen::Matrix4d A;
    A << ct, -st * ca, st * sa, a[i] * ct, st, ct * ca, -ct * sa, a[i] * st, 0, sa, ca, d[i], 0, 0,
        0, 1;
    return A;
  }

  Eigen::Vector3d tip(const Eigen::Vector3d& q) const {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    for (int i = 0; i < 3; ++i) T = T * link(i, q[i]);
    return T.block<3, 1>(0, 3);
  }

  Eigen::Matrix3d jacobian(const Eigen::Vector3d& q) const {
    Eigen::Matrix3d J;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d h = Eigen::Vector3d::Zero();
      h[k] = 1e-6;
      J.col(k) = (tip(q + h) - tip(q - h)) / 2e-6;
    }
    return J;
  }

  double determinant(const Eigen::Vector3d& q) const { return jacobian(q).determinant(); }

  /// The Jacobian from the joints' axes: column i is z_i x (tip - o_i) with z_i and o_i the
  /// axis and origin of joint i, exact to rounding (the cusp tests differentiate its det).
  Eigen::Matrix3d axis_jacobian(const Eigen::Vector3d& q) const {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    std::array<Eigen::Vector3d, 3> z, o;
    for (int i = 0; i < 3; ++i) {
      z[i] = T.block<3, 1>(0, 2);
      o[i] = T.block<3, 1>(0, 3);
      T = T * link(i, q[i]);
    }
    const Eigen::Vector3d end = T.block<3, 1>(0, 3);
    Eigen::Matrix3d J;
    for (int i = 0; i < 3; ++i) J.col(i) = z[i].cross(end - o[i]);
    return J;
  }
};

/// Wenger's orthogonal 3R (a cuspidal arm): a = (1, 2, 1.5), d = (0, 1, 0),
/// alpha = (-90, 90, 0) deg.
inline DhArm wenger_3r() {
  return {{1, 2, 1.5}, {0, 1, 0}, {-M_PI / 2, M_PI / 2, 0}};
}

/// The 3R elbow arm without offsets: a = (0, 1, 1), d = 0, alpha = (90, 0, 0) deg.
inline DhArm elbow_3r() {
  return {{0, 1, 1}, {0, 0, 0}, {M_PI / 2, 0, 0}};
}

/// A 3R arm drawn at random (tests/end_to_end/mechanisms/generic_3r.sym): a = (1.45, 0.73, 0.2),
/// d = (0.95, -0.4, 0), alpha = (71, 15, 0) deg.
inline DhArm generic_3r() {
  return {{1.45, 0.73, 0.2}, {0.95, -0.4, 0}, {71 * M_PI / 180, 15 * M_PI / 180, 0}};
}

}  // namespace singc::testing
