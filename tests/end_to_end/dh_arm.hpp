// A serial positioning arm by its standard Denavit-Hartenberg table, computed here and not by
// singc: its end point, and det of the Jacobian of the end point's position in the joint
// angles (central differences), the independent check of aspects, paths and cuspidal
// witnesses on the 3R arms of tests/end_to_end/mechanisms.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace singc::testing {

struct DhArm {
  std::array<double, 3> a, d, alpha;  ///< alpha in radians

  Eigen::Vector3d tip(const Eigen::Vector3d& q) const {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    for (int i = 0; i < 3; ++i) {
      const double ct = std::cos(q[i]), st = std::sin(q[i]), ca = std::cos(alpha[i]),
                   sa = std::sin(alpha[i]);
      Eigen::Matrix4d A;
      A << ct, -st * ca, st * sa, a[i] * ct, st, ct * ca, -ct * sa, a[i] * st, 0, sa, ca, d[i], 0,
          0, 0, 1;
      T = T * A;
    }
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

}  // namespace singc::testing
