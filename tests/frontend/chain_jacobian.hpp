// Test helper: a serial chain's Jacobian as singc's velocity equation gives it, for comparing
// with the chain's forward kinematics differentiated (urdf_kinematics.hpp).
#pragma once

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include "ir_helpers.hpp"

namespace singc::testing {

/// From L = [L_O | L_I]: outputs = -L_O^-1 L_I inputs, at the point `at`.
inline Eigen::MatrixXd chain_jacobian(const ir::Mechanism& m, const GiNaC::exmap& at) {
  const auto& L = m.velocity.entries;
  const int n_out = m.velocity.output_count, n_in = m.velocity.input_count;
  REQUIRE(int(L.rows()) == n_out);
  Eigen::MatrixXd lo(n_out, n_out), li(n_out, n_in);
  for (int r = 0; r < n_out; ++r) {
    for (int c = 0; c < n_out; ++c) lo(r, c) = value(L(r, c), at);
    for (int c = 0; c < n_in; ++c) li(r, c) = value(L(r, n_out + c), at);
  }
  return -lo.inverse() * li;
}

}  // namespace singc::testing
