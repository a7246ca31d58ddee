// The spatial links-and-joints pass against kinematics computed here, independently, with
// Eigen: the loop residuals against forward kinematics at random joint values, the UR5e's L
// against its geometric Jacobian from the DH table, and the kernel of L against finite
// differences of the loop equations (a kernel vector must move the linkage along its C-space).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <random>

#include "ir_helpers.hpp"

namespace {

using singc::testing::example;
using singc::testing::value;
using Values = std::map<std::string, double>;  // quantity name -> value (radians for angles)

GiNaC::exmap point(const singc::ir::Mechanism& m, const Values& q) {
  return singc::testing::at_quantities(m, q);
}

Eigen::MatrixXd velocity_matrix(const singc::ir::Mechanism& m, const GiNaC::exmap& at) {
  const auto& L = m.velocity.entries;
  Eigen::MatrixXd l(L.rows(), L.cols());
  for (unsigned r = 0; r < L.rows(); ++r)
    for (unsigned c = 0; c < L.cols(); ++c) l(r, c) = value(L(r, c), at);
  return l;
}

Eigen::VectorXd residuals(const singc::ir::Mechanism& m, const Values& q) {
  const GiNaC::exmap at = point(m, q);
  Eigen::VectorXd r(m.constraints.size());
  for (std::size_t i = 0; i < m.constraints.size(); ++i)
    r[Eigen::Index(i)] = value(m.constraints[i].polynomial, at);
  return r;
}

double residual(const singc::ir::Mechanism& m, const std::string& origin_prefix, const Values& q) {
  for (const auto& c : m.constraints)
    if (c.origin.rfind(origin_prefix, 0) == 0) return value(c.polynomial, point(m, q));
  FAIL("no constraint " << origin_prefix);
  return 0;
}

/// Newton's method on Phi over the quantities (minimum-norm steps, finite differences). The
/// Jacobian's singular values below 1e-8 of its largest are dropped: the finite differences of
/// dependent rows (a prismatic chord's orientation equations) would otherwise leave tiny ones.
bool assemble(const singc::ir::Mechanism& m, Values& q) {
  for (int step = 0; step < 60; ++step) {
    const Eigen::VectorXd r = residuals(m, q);
    if (r.lpNorm<Eigen::Infinity>() < 1e-11) return true;
    Eigen::MatrixXd j(r.size(), Eigen::Index(q.size()));
    Eigen::Index k = 0;
    for (auto& [name, x] : q) {
      const double saved = x, h = 1e-7;
      x = saved + h;
      const Eigen::VectorXd plus = residuals(m, q);
      x = saved - h;
      const Eigen::VectorXd minus = residuals(m, q);
      x = saved;
      j.col(k++) = (plus - minus) / (2 * h);
    }
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(j);
    cod.setThreshold(1e-8);
    const Eigen::VectorXd dx = cod.solve(-r);
    k = 0;
    for (auto& [name, x] : q) x += dx[k++];
  }
  return false;
}

Eigen::Matrix3d rotation_zyx(double phi, double theta, double psi) {
  return (Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Values random_values(const singc::ir::Mechanism& m, std::mt19937& rng) {
  Values q;
  for (const auto& quantity : m.quantities) {
    const double lo = m.at_defaults(quantity.lo), hi = m.at_defaults(quantity.hi);
    q[quantity.name] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

// The platform of examples/stewart_gough.sym and stewart_gough_links.sym.
const Eigen::Vector3d kBase[6] = {{10, 1, 0},  {-4, 9, 0},       {-6, 8, 0.5},
                                  {-5, -9, 0}, {-3, -9.5, -0.5}, {9, -3, 0}};
const Eigen::Vector3d kPlatform[6] = {{5, 3, 0},      {3, 5, 0.5}, {-6, 1, 0},
                                      {-5, -2, -0.5}, {2, -6, 0},  {4, -4, 0}};

}  // namespace

TEST_CASE("spatial loop equations are forward kinematics", "[frontend][spatial]") {
  std::mt19937 rng(2026);

  SECTION("a U-P-S leg written in full closes where its S centre meets the platform's point") {
    const auto m = singc::compile_file(example("stewart_gough_links"), {},
                                       singc::LinkFrames::composed, singc::LegForm::full);
    for (int trial = 0; trial < 10; ++trial) {
      const Values q = random_values(m, rng);
      const Eigen::Vector3d p(q.at("x"), q.at("y"), q.at("z"));
      const Eigen::Matrix3d R = rotation_zyx(q.at("phi"), q.at("theta"), q.at("psi"));
      for (int i = 0; i < 6; ++i) {
        const std::string n = std::to_string(i + 1);
        // U: a turn about the vertical, then about the radius a_i has at home (turned by the
        // first); the leg is the second link's z axis, P_i long.
        const Eigen::Vector3d radial(kBase[i].x(), kBase[i].y(), 0);
        const Eigen::Matrix3d U =
            (Eigen::AngleAxisd(q.at("U" + n + ".1"), Eigen::Vector3d::UnitZ()) *
             Eigen::AngleAxisd(q.at("U" + n + ".2"), radial.normalized()))
                .toRotationMatrix();
        const Eigen::Vector3d centre = kBase[i] + U * Eigen::Vector3d(0, 0, q.at("P" + n));
        const Eigen::Vector3d gap = p + R * kPlatform[i] - centre;
        for (int axis = 0; axis < 3; ++axis) {
          const std::string origin = "loop " + n + " " + "xyz"[axis];
          CHECK(residual(m, origin, q) == Approx(gap[axis]).margin(1e-9));
        }
      }
    }
  }

  SECTION("the RSSR's coupler keeps its length between the crank's and the rocker's points") {
    const auto m = singc::compile_file(example("rssr"));
    REQUIRE(m.constraints.size() == 1);
    const double r = 1, s = 2, h = 3, e = 1;
    const double length2 = r * r + (h + s) * (h + s) + e * e;
    for (int trial = 0; trial < 10; ++trial) {
      const Values q = random_values(m, rng);
      const Eigen::Vector3d B(r * std::cos(q.at("A")), r * std::sin(q.at("A")), 0);
      const Eigen::Vector3d C(0, h + s * std::cos(q.at("R")), e + s * std::sin(q.at("R")));
      CHECK(residual(m, "loop 1 distance", q) ==
            Approx((C - B).squaredNorm() - length2).margin(1e-9));
    }
  }
}

TEST_CASE("the UR5e's L is [I | -J] over its twist and its geometric Jacobian",
          "[frontend][spatial]") {
  const auto m = singc::compile_file(example("ur5e"));
  REQUIRE(m.constraints.empty());
  REQUIRE(m.velocity.columns.size() == 12);
  // The standard DH table: d, a, alpha per joint.
  const double d[6] = {0.1625, 0, 0, 0.1333, 0.0997, 0.0996};
  const double a[6] = {0, -0.425, -0.3922, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  const char* joints[6] = {"shoulder_pan", "shoulder_lift", "elbow",
                           "wrist_1",      "wrist_2",       "wrist_3"};
  auto frames = [&](const double* theta) {
    std::vector<Eigen::Isometry3d> T{Eigen::Isometry3d::Identity()};
    for (int i = 0; i < 6; ++i) {
      Eigen::Isometry3d A = Eigen::Isometry3d::Identity();
      A.rotate(Eigen::AngleAxisd(theta[i], Eigen::Vector3d::UnitZ()));
      A.translate(Eigen::Vector3d(a[i], 0, d[i]));
      A.rotate(Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()));
      T.push_back(T.back() * A);
    }
    return T;
  };
  const double home[6] = {0, 0, 0, 0, 0, 0};
  const Eigen::Isometry3d last_at_home = frames(home).back();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    double theta[6];
    Values q;
    for (int i = 0; i < 6; ++i) q[joints[i]] = theta[i] = angle(rng);
    const auto T = frames(theta);
    // The last link's frame is the world's at home: its origin is where the link has moved the
    // world origin.
    const Eigen::Vector3d origin = (T.back() * last_at_home.inverse()).translation();
    Eigen::Matrix<double, 6, 6> J;  // angular over linear at the last link's origin
    for (int i = 0; i < 6; ++i) {
      const Eigen::Vector3d z = T[i].linear().col(2), o = T[i].translation();
      J.col(i) << z, z.cross(origin - o);
    }
    const Eigen::MatrixXd l = velocity_matrix(m, point(m, q));
    for (int k = 0; k < 5; ++k) {
      Eigen::VectorXd rates(6);
      for (int i = 0; i < 6; ++i) rates[i] = rate(rng);
      Eigen::VectorXd velocity(12);
      velocity << J * rates, rates;  // columns: the twist, then the joint rates
      CHECK((l * velocity).lpNorm<Eigen::Infinity>() < 1e-9);
    }
    // The rows of L are J's about some point of the arm (singc chooses it): an invertible
    // combination [[I, 0], [[c]x, I]] of them, of determinant 1, so det L_O = det(-J) = det J.
    const Eigen::MatrixXd l_o = l.rightCols(6);
    CHECK(l_o.determinant() == Approx(J.determinant()).margin(1e-12));
  }
}

namespace {

/// The quantities' velocities that a vector of L's kernel gives: a joint rate is its
/// quantity's derivative, except a free joint's (the angular velocity in the world and the
/// velocity of its second link's origin), which turns into Euler angle rates here.
Values quantity_rates(const singc::ir::Mechanism& m, const Eigen::VectorXd& kernel, const Values& q,
                      const std::string& free_prefix, const std::array<std::string, 6>& pose) {
  Values rates;
  for (std::size_t c = 0; c < m.velocity.columns.size(); ++c) {
    std::string name = m.velocity.columns[c].name;
    name.pop_back();  // the dash
    for (const auto& quantity : m.quantities)
      if (quantity.name == name) rates[name] = kernel[Eigen::Index(c)];
  }
  if (free_prefix.empty()) return rates;  // no free joint
  auto column = [&](const std::string& part) {
    for (std::size_t c = 0; c < m.velocity.columns.size(); ++c)
      if (m.velocity.columns[c].name == free_prefix + part + "'") return kernel[Eigen::Index(c)];
    FAIL("no column " << free_prefix << part);
    return 0.0;
  };
  // omega = phi' z + theta' Rz(phi) y + psi' Rz(phi) Ry(theta) x.
  const double phi = q.at(pose[3]), theta = q.at(pose[4]);
  Eigen::Matrix3d E;
  E.col(0) = Eigen::Vector3d::UnitZ();
  E.col(1) = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitY();
  E.col(2) = rotation_zyx(phi, theta, 0) * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d euler =
      E.inverse() * Eigen::Vector3d(column("wx"), column("wy"), column("wz"));
  rates[pose[0]] = column("vx");
  rates[pose[1]] = column("vy");
  rates[pose[2]] = column("vz");
  for (int k = 0; k < 3; ++k) rates[pose[3 + k]] = euler[k];
  return rates;
}

}  // namespace

// Loops that close at a revolute, a prismatic and a cylindrical joint (a planar 4-bar and a
// slider-crank written in space, whose revolutes are limited so that they go on the tree before
// the prismatic joint, and an RCCCR linkage: three cylindrical joints on skew axes
// between two revolutes, mobility 2, the last revolute walked against its written direction),
// each written at home with its points coinciding.
const char* const kFourBar3d = R"(mechanism four_bar_3d
ground frame: A = (0, 0, 0), D = (3, 0, 0)
link crank: A = (0, 0, 0), B = (1, 0, 0)
link coupler: B = (1, 0, 0), C = (3, 2, 0)
link rocker: D = (3, 0, 0), C = (3, 2, 0)
revolute JA: frame.A, crank.A about (0, 0, 1)
revolute JB: crank.B, coupler.B about (0, 0, 1)
revolute JC: coupler.C, rocker.C about (0, 0, 1)
revolute JD: frame.D, rocker.D about (0, 0, 1)
input rate(JA)
output rate(JD)
)";
const char* const kSliderCrank3d = R"(mechanism slider_crank_3d
ground frame: O = (0, 0, 0), B = (2, 0, 0)
link crank: O = (0, 0, 0), A = (0, 1, 0)
link rod: A = (0, 1, 0), B = (2, 0, 0)
link slider: B = (2, 0, 0)
revolute JO: frame.O, crank.O about (0, 0, 1) in [-180deg, 180deg]
revolute JA: crank.A, rod.A about (0, 0, 1) in [-180deg, 180deg]
revolute JB: rod.B, slider.B about (0, 0, 1) in [-180deg, 180deg]
prismatic P: frame.B, slider.B along (1, 0, 0) in [-4, 4]
input rate(JO)
output rate(P)
)";
const char* const kRcccr = R"(mechanism rcccr
ground frame: O = (0, 0, 0), E = (0, 4, 1)
link l1: O = (0, 0, 0), B = (1, 0, 0)
link l2: B = (1, 0, 0), C = (1, 2, 1)
link l3: C = (1, 2, 1), D = (0, 3, 2)
link l4: D = (0, 3, 2), E = (0, 4, 1)
revolute R1: frame.O, l1.O about (0, 0, 1)
cylindrical C2: l1.B, l2.B along (1, 0, 0) in [-5, 5]
cylindrical C3: l2.C, l3.C along (0, 1, 1) in [-5, 5]
cylindrical C4: l3.D, l4.D along (1, 1, 0) in [-5, 5]
revolute R5: l4.E, frame.E about (1, 0, 0)
input rate(R1), rate(R5)
output rate(C2)
)";

TEST_CASE("a vector of L's kernel moves the linkage along its configuration space",
          "[frontend][spatial]") {
  struct Case {
    const char* example;      // a shipped example, or the text of one
    std::string free_prefix;  // the columns of the free joint's rates ("": none)
  };
  for (const Case& c : {Case{"stewart_gough_links", "platform."}, Case{"three_rps", "pose."},
                        Case{kFourBar3d, ""}, Case{kSliderCrank3d, ""}, Case{kRcccr, ""}}) {
    const bool shipped = std::string(c.example).find('\n') == std::string::npos;
    INFO((shipped ? c.example : std::string(c.example).substr(0, 30)));
    const auto m = shipped ? singc::compile_file(example(c.example))
                           : singc::compile_mechanism(c.example, "inline.sym");
    const std::array<std::string, 6> pose = {"x", "y", "z", "phi", "theta", "psi"};
    std::mt19937 rng(11);
    int assembled = 0;
    for (int trial = 0; trial < 40 && assembled < 3; ++trial) {
      Values q = random_values(m, rng);
      if (!assemble(m, q)) continue;
      ++assembled;
      const Eigen::MatrixXd l = velocity_matrix(m, point(m, q));
      Eigen::FullPivLU<Eigen::MatrixXd> lu(l);
      lu.setThreshold(1e-9);
      const Eigen::MatrixXd kernel = lu.kernel();
      CHECK(kernel.cols() == m.velocity.input_count);
      for (Eigen::Index k = 0; k < kernel.cols(); ++k) {
        const Values rates = quantity_rates(m, kernel.col(k).normalized(), q, c.free_prefix, pose);
        // A step large enough that rounding in Phi (1e-12 over terms of size 10, 1e-11 over the
        // squared lengths of the reduced legs) stays below the tolerance, small enough that the
        // central difference's O(h^2) does too (at 1e-4, 2e-6 for the reduced Stewart-Gough
        // legs, whose Euler angle rates are large at some of its poses).
        const double h = 2e-5;
        Values plus = q, minus = q;
        for (const auto& [name, rate] : rates) {
          plus[name] += h * rate;
          minus[name] -= h * rate;
        }
        // The C-space's tangent: Phi changes by O(h^2) only.
        CHECK(((residuals(m, plus) - residuals(m, minus)) / (2 * h)).lpNorm<Eigen::Infinity>() <
              1e-6);
      }
    }
    CHECK(assembled == 3);
  }
}

TEST_CASE("spatial linkages: the tree, the slides and the S-S coupler", "[frontend][spatial]") {
  SECTION(
      "the Stewart-Gough legs in full close at their spherical joints: the paper's 42 columns") {
    const auto m = singc::compile_file(example("stewart_gough_links"), {},
                                       singc::LinkFrames::composed, singc::LegForm::full);
    CHECK(m.velocity.columns.size() == 42);  // the twist, 6 prismatic rates, 12 U and 18 S rates
    CHECK(m.velocity.output_count == 6);
    CHECK(m.velocity.input_count == 6);
    CHECK(m.constraints.size() == 18);  // three point equations per leg
    for (const auto& c : m.constraints) CHECK(c.origin.find("joint S") != std::string::npos);
  }

  SECTION("a loop closes at its costliest joint, the last declared among equals") {
    // The slider-crank's revolutes have ranges, as its prismatic joint always has: all equal.
    const std::pair<const char*, const char*> cases[] = {{kFourBar3d, "joint JD closes"},
                                                         {kSliderCrank3d, "joint P closes"},
                                                         {kRcccr, "joint C4 closes"}};
    for (const auto& [text, chord] : cases) {
      const auto m = singc::compile_mechanism(text, "inline.sym");
      REQUIRE(!m.constraints.empty());
      for (const auto& c : m.constraints) CHECK(c.origin.find(chord) != std::string::npos);
    }
  }

  SECTION("an S-S coupler is its length: no S rates, one loop equation, one row") {
    const auto m = singc::compile_file(example("rssr"));
    CHECK(m.velocity.columns.size() == 2);
    CHECK(m.velocity.entries.rows() == 1);
    CHECK(m.quantities.size() == 2);
  }

  SECTION("a fixed quantity's expressions are in its parameter already") {
    const auto m = singc::compile_file(example("ur5e"), {{"shoulder_pan", 0.3}, {"wrist_3", 0}});
    CHECK(m.quantities.size() == 4);
    for (const auto& v : m.configuration) CHECK(v.name.find("shoulder_pan") == std::string::npos);
  }
}
