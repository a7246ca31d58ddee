// How singc reads what robots' URDF files hold as xacro writes them: fixed joints with zero
// axes, names that are not identifiers or that a link shares, <mimic> joints on and off the
// chain, limits of every size, floating bases, short chains. Each rule is shown on a file
// written here, in the shape real files have; the Jacobians are checked against the test's own
// forward kinematics (urdf_kinematics.hpp), the tie of a mimic joint included.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>

#include "chain_jacobian.hpp"
#include "ir_helpers.hpp"
#include "urdf_kinematics.hpp"

namespace {

using singc::testing::value;

/// A robot's file: its links and joints (`body`) after the lines xacro's output opens with.
std::string robot(const std::string& name, const std::string& body) {
  return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<!-- generated as by xacro -->\n<robot "
         "name=\"" +
         name + "\">\n" + body + "</robot>\n";
}

/// The same written to the build's scratch folder: the test's own kinematics reads files.
struct RobotFile {
  std::string path, text;
  RobotFile(const std::string& name, const std::string& body)
      : path(std::string(SINGC_SCRATCH_DIR) + "/" + name + ".urdf"), text(robot(name, body)) {
    std::ofstream(path) << text;
  }
};

std::string link(const std::string& name) {
  return "  <link name=\"" + name + "\"/>\n";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& inside = "") {
  return "  <joint name=\"" + name + "\" type=\"" + type + "\">\n    <parent link=\"" + parent +
         "\"/>\n    <child link=\"" + child + "\"/>\n" + inside + "  </joint>\n";
}

std::string origin(const std::string& xyz, const std::string& rpy = "0 0 0") {
  return "    <origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/>\n";
}
std::string axis(const std::string& xyz) {
  return "    <axis xyz=\"" + xyz + "\"/>\n";
}
std::string limit(const std::string& lower, const std::string& upper) {
  return "    <limit lower=\"" + lower + "\" upper=\"" + upper +
         "\" effort=\"10\" velocity=\"1\"/>\n";
}

/// A 3R positioning arm from "base" to "tip": waist about z, shoulder and elbow about y.
std::string arm_3r() {
  return link("base") + link("l1") + link("l2") + link("l3") + link("tip") +
         joint("waist", "revolute", "base", "l1",
               origin("0 0 0.3") + axis("0 0 1") + limit("-3", "3")) +
         joint("shoulder", "revolute", "l1", "l2",
               origin("0 0.1 0") + axis("0 1 0") + limit("-2", "2")) +
         joint("elbow", "revolute", "l2", "l3",
               origin("0.5 0 0") + axis("0 1 0") + limit("-2.5", "2.5")) +
         joint("tip_joint", "fixed", "l3", "tip", origin("0.4 0 0.05"));
}

std::map<std::string, std::pair<double, double>> ranges(const singc::ir::Mechanism& m) {
  std::map<std::string, std::pair<double, double>> out;
  for (const auto& q : m.quantities) out[q.name] = {value(q.lo, {}), value(q.hi, {})};
  return out;
}

std::vector<std::string> input_names(const singc::ir::Mechanism& m) {
  std::vector<std::string> out;
  for (int k = 0; k < m.velocity.input_count; ++k)
    out.push_back(m.velocity.columns[m.velocity.output_count + k].name);
  return out;
}

/// singc's Jacobian of the chain against the test's forward kinematics of the file, at random
/// values of the independent joints (`identifier` maps the file's names to singc's).
void check_jacobian(const RobotFile& file, const singc::ir::Mechanism& m, const std::string& root,
                    const std::string& tip, const std::vector<int>& rows,
                    const std::map<std::string, std::string>& identifier = {}) {
  const auto joints = singc::testing::urdf::chain(file.path, root, tip);
  const std::vector<std::string> independent = singc::testing::urdf::independent_joints(joints);
  const auto range = ranges(m);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 4; ++trial) {
    std::map<std::string, double> q, by_identifier;
    for (const std::string& name : independent) {
      const std::string id = identifier.count(name) ? identifier.at(name) : name;
      const auto [lo, hi] = range.at(id);
      q[name] = std::uniform_real_distribution<double>(std::max(lo, -3.0), std::min(hi, 3.0))(rng);
      by_identifier[id] = q[name];
    }
    const Eigen::MatrixXd expected = singc::testing::urdf::twist_jacobian(joints, q, independent);
    const Eigen::MatrixXd derived =
        singc::testing::chain_jacobian(m, singc::testing::at_quantities(m, by_identifier));
    for (std::size_t r = 0; r < rows.size(); ++r) {
      INFO("row " << rows[r] << " at trial " << trial);
      CHECK((derived.row(Eigen::Index(r)) - expected.row(rows[r])).norm() < 1e-6);
    }
  }
}

std::string error_of(const std::string& text, const singc::UrdfChain& chain,
                     const std::vector<singc::Fix>& fixes = {}) {
  try {
    singc::compile_urdf_text(text, "robot.urdf", chain, fixes);
  } catch (const singc::CompileError& e) {
    return e.what();
  } catch (const singc::FixError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("fixed joints weld their links whatever axis or limit they carry", "[frontend][urdf]") {
  // xacro writes <axis xyz="0 0 0"/> on fixed joints (Jaco 2, TIAGo, iCub), sometimes a limit.
  const RobotFile file("fixed_axes",
                       arm_3r() + link("flange") +
                           joint("flange_joint", "fixed", "tip", "flange",
                                 origin("0 0 0.02") + axis("0 0 0") + limit("0", "0")));
  const auto m = singc::compile_urdf(file.path, {"flange", "", {"vx", "vy", "vz"}});
  CHECK(input_names(m) == std::vector<std::string>{"waist'", "shoulder'", "elbow'"});
  check_jacobian(file, m, "", "flange", {3, 4, 5});

  SECTION("a zero axis on a moving joint stays an error at its line") {
    std::string text = file.text;
    text.replace(text.find("0 1 0"), 5, "0 0 0");  // the shoulder's axis
    CHECK(error_of(text, {"flange", "", {"vx", "vy", "vz"}}) ==
          "robot.urdf:20: error: joint 'shoulder' has an axis of length 0");
  }
}

TEST_CASE("links and joints have separate namespaces, as in URDF", "[frontend][urdf]") {
  // Unitree's Z1 and ANYmal name joints like links.
  const RobotFile file("shared_names",
                       link("base") + link("waist") + link("shoulder") + link("tip") +
                           joint("waist", "continuous", "base", "waist", axis("0 0 1")) +
                           joint("shoulder", "revolute", "waist", "shoulder",
                                 origin("0 0 0.2") + axis("0 1 0") + limit("-1", "1")) +
                           joint("tip", "fixed", "shoulder", "tip", origin("0.3 0 0")));
  const auto m = singc::compile_urdf(file.path, {"tip", "", {"vx", "vz"}});
  CHECK(input_names(m) == std::vector<std::string>{"waist'", "shoulder'"});
  check_jacobian(file, m, "", "tip", {3, 5});

  SECTION("a .sym file that reads the tree uses both names") {
    const std::string sym = std::string(SINGC_SCRATCH_DIR) + "/shared_names.sym";
    std::ofstream(sym) << "mechanism shared\nrobot \"shared_names.urdf\"\n"
                          "input rate(waist), rate(shoulder)\noutput velocity(tip.origin)\n";
    // Two inputs, three outputs: the file reads, and the role rule refuses it on its counts.
    CHECK_THROWS_WITH(singc::compile_file(sym),
                      Catch::Contains("3 outputs but the mechanism has 2"));
  }
}

TEST_CASE("names that are not identifiers are made identifiers everywhere they are written",
          "[frontend][urdf]") {
  // UR's "base_link-base_link_inertia", names with dots and spaces; "arm.1" and "arm_1" both.
  const std::string body =
      link("world") + link("base_link-inertia") + link("arm 1") + link("link.2") + link("tool.0") +
      joint("base_link-base_link_inertia", "fixed", "world", "base_link-inertia") +
      joint("arm_1", "revolute", "base_link-inertia", "arm 1",
            origin("0 0 0.1") + axis("0 0 1") + limit("-3", "3")) +
      joint("arm.1", "revolute", "arm 1", "link.2",
            origin("0.3 0 0") + axis("0 0 1") + limit("-3", "3")) +
      joint("tool.0-joint", "fixed", "link.2", "tool.0", origin("0.2 0 0"));
  const RobotFile file("odd_names", body);
  const auto m = singc::compile_urdf(file.path, {"tool.0", "", {"vx", "vy"}});
  // A name that is an identifier keeps it; the other gets a suffix.
  CHECK(input_names(m) == std::vector<std::string>{"arm_1'", "arm_1_2'"});
  CHECK(m.velocity.columns[0].name == "tool_0.vx'");
  check_jacobian(file, m, "", "tool.0", {3, 4}, {{"arm.1", "arm_1_2"}});
  const std::string printed = singc::print_equations(m);
  CHECK_THAT(printed, Catch::Contains("joint arm_1_2 (revolute, line 20, \"arm.1\" in the file)"));

  SECTION("--tip and --fix take a name as the file writes it, or as singc does") {
    const auto by_id = singc::compile_urdf(file.path, {"tool_0", "", {"vx"}}, {{"arm.1", 0.5}});
    CHECK(ranges(by_id).count("arm_1_2") == 0);
    CHECK(ranges(by_id).count("arm_1") == 1);
    const auto again = singc::compile_urdf(file.path, {"tool.0", "", {"vx"}}, {{"arm_1_2", 0.5}});
    CHECK(singc::print_equations(again) == singc::print_equations(by_id));
  }

  SECTION("a control character in a name is refused with its line") {
    std::string text = file.text;
    text.replace(text.find("arm 1\"/>"), 5, "arm&#10;1");
    CHECK(error_of(text, {"tool.0", "", {"vx", "vy"}}) ==
          "robot.urdf:6: error: the name of a <link> holds a control character (U+000A), which "
          "no file or column could show");
  }
}

TEST_CASE("a mimic joint on the chain follows its leader", "[frontend][urdf]") {
  // The elbow turns twice the shoulder's angle plus 0.3; the wrist slide is half the lift.
  const std::string body =
      link("base") + link("column") + link("upper") + link("fore") + link("tip") +
      joint("lift", "prismatic", "base", "column", axis("0 0 1") + limit("0", "0.8")) +
      joint("shoulder", "revolute", "column", "upper",
            origin("0 0 0.5") + axis("0 1 0") + limit("-1", "1")) +
      joint("elbow", "revolute", "upper", "fore",
            origin("0.4 0 0") + axis("0 1 0") + limit("-1.5", "1.5") +
                "    <mimic joint=\"shoulder\" multiplier=\"2\" offset=\"0.3\"/>\n") +
      joint("slide", "prismatic", "fore", "tip",
            origin("0.3 0 0") + axis("1 0 0") + limit("0", "0.1") +
                "    <mimic joint=\"lift\" multiplier=\"0.5\" offset=\"0.01\"/>\n");
  const RobotFile file("mimic_chain", body);
  const auto m = singc::compile_urdf(file.path, {"tip", "", {"vx", "vz"}});

  SECTION("one quantity less per follower, its rate its leader's times the multiplier") {
    CHECK(input_names(m) == std::vector<std::string>{"lift'", "shoulder'"});
    CHECK(ranges(m).size() == 2);
    check_jacobian(file, m, "", "tip", {3, 5});
  }

  SECTION("the followers' limits narrow their leaders'") {
    // elbow in [-1.5, 1.5] puts the shoulder in [-0.9, 0.6]; slide in [0, 0.1], lift [0, 0.18].
    CHECK(ranges(m).at("shoulder").first == Approx(-0.9));
    CHECK(ranges(m).at("shoulder").second == Approx(0.6));
    CHECK(ranges(m).at("lift").second == Approx(0.18));
    CHECK(ranges(m).at("lift").first == 0);
  }

  SECTION("a follower cannot be fixed: its leader can") {
    CHECK(error_of(file.text, {"tip", "", {"vx", "vz"}}, {{"elbow", 0.1}}) ==
          "--fix elbow: joint elbow follows shoulder (<mimic>) and has no value of its own; fix "
          "shoulder");
    const auto slice =
        singc::compile_urdf(file.path, {"tip", "", {"vx", "vz"}}, {{"shoulder", 0.2}});
    CHECK(ranges(slice).size() == 1);
  }

  SECTION("a .sym file that reads the tree has the followers tied too") {
    const std::string sym = std::string(SINGC_SCRATCH_DIR) + "/mimic_tree.sym";
    std::ofstream(sym) << "mechanism tree\nrobot \"mimic_chain.urdf\"\n";
    const auto tree = singc::compile_file(sym);
    CHECK(ranges(tree).size() == 2);
    CHECK(ranges(tree).count("lift") == 1);
    CHECK(ranges(tree).count("shoulder") == 1);
    std::ofstream(sym) << "mechanism tree\nrobot \"mimic_chain.urdf\"\ninput rate(elbow)\n"
                          "output omega(fore)\n";
    CHECK_THROWS_WITH(singc::compile_file(sym),
                      Catch::EndsWith("joint 'elbow' follows 'shoulder' (<mimic>): its rate is "
                                      "that joint's, times the multiplier; name rate(shoulder)"));
  }

  SECTION("ties the method cannot take are refused at the mimic's line") {
    std::string half = file.text;
    half.replace(half.find("multiplier=\"2\""), 14, "multiplier=\"0.5\"");
    CHECK_THAT(error_of(half, {"tip", "", {"vx", "vz"}}),
               Catch::StartsWith("robot.urdf:28: error: joint 'elbow' follows 'shoulder' with the "
                                 "multiplier 0.5: singc ties angles by whole multipliers"));
    std::string crossed = file.text;
    crossed.replace(crossed.find("mimic joint=\"lift\""), 18, "mimic joint=\"elbow\"");
    CHECK(error_of(crossed, {"tip", "", {"vx", "vz"}}) ==
          "robot.urdf:36: error: joint 'slide' (prismatic) mimics 'elbow' (revolute): singc ties "
          "an angle to an angle and a slide to a slide");
    std::string unknown = file.text;
    unknown.replace(unknown.find("mimic joint=\"lift\""), 18, "mimic joint=\"lifter\"");
    CHECK(error_of(unknown, {"tip", "", {"vx", "vz"}}) ==
          "robot.urdf:36: error: joint 'slide' mimics 'lifter', which the file does not declare");
    std::string circle = file.text;
    circle.insert(circle.find("    <limit lower=\"-1\" upper=\"1\""),
                  "    <mimic joint=\"elbow\"/>\n");
    CHECK_THAT(error_of(circle, {"tip", "", {"vx", "vz"}}),
               Catch::Contains("the <mimic> joints go round in a circle"));
  }
}

TEST_CASE("mimic joints off the chain are not read", "[frontend][urdf]") {
  // A Panda-like hand: the flange is the chain's end, the fingers (one mimics the other, with a
  // multiplier no angle could take) hang off it.
  const std::string hand =
      link("hand") + link("finger_left") + link("finger_right") +
      joint("hand_joint", "fixed", "tip", "hand", origin("0 0 0.1", "0 0 -0.785398163397")) +
      joint("finger_joint1", "prismatic", "hand", "finger_left",
            origin("0 0 0.0584") + axis("0 1 0") + limit("0.0", "0.04")) +
      joint("finger_joint2", "prismatic", "hand", "finger_right",
            origin("0 0 0.0584") + axis("0 -1 0") + limit("0.0", "0.04") +
                "    <mimic joint=\"finger_joint1\" multiplier=\"0.37\"/>\n");
  const RobotFile file("hand", arm_3r() + hand);
  const auto m = singc::compile_urdf(file.path, {"tip", "", {"vx", "vy", "vz"}});
  CHECK(input_names(m) == std::vector<std::string>{"waist'", "shoulder'", "elbow'"});

  SECTION("a chain to a finger moves it on its own, within where its leader's limits put it") {
    const auto finger = singc::compile_urdf(file.path, {"finger_right", "l3", {"vy"}});
    CHECK(input_names(finger) == std::vector<std::string>{"finger_joint2'"});
    CHECK(ranges(finger).at("finger_joint2").second == Approx(0.37 * 0.04));
  }
}

TEST_CASE("limits as real files write them", "[frontend][urdf]") {
  // A rotor (the joint tried) about z, then an arm about y: the tip's vx and vz move with both.
  const auto with_limit = [](const std::string& type, const std::string& limit_xml) {
    return robot("rotor",
                 link("base") + link("rotor") + link("arm") + link("tip") +
                     joint("rotor_joint", type, "base", "rotor", axis("0 0 1") + limit_xml) +
                     joint("arm_joint", "revolute", "rotor", "arm",
                           origin("0.2 0 0") + axis("0 1 0") + limit("-1", "1")) +
                     joint("tip_joint", "fixed", "arm", "tip", origin("0.1 0 0")));
  };
  const singc::UrdfChain chain{"tip", "", {"vx", "vz"}};

  SECTION("a continuous joint ignores its limit, however large") {
    const auto m = singc::compile_urdf_text(with_limit("continuous", limit("-1e16", "1e16")),
                                            "rotor.urdf", chain);
    CHECK(ranges(m).at("rotor_joint") == std::pair<double, double>(-M_PI, M_PI));
    CHECK(m.limits.size() == 1);  // the tip joint's only
  }

  SECTION("a revolute joint whose limits are a turn apart or more turns all round") {
    for (const auto& [lower, upper] :
         {std::pair<std::string, std::string>{"-6.28318530718", "6.28318530718"},
          {"-1e16", "1e16"},
          {"-3.14159265359", "3.14159265359"}}) {
      INFO(lower << " " << upper);
      const auto m = singc::compile_urdf_text(with_limit("revolute", limit(lower, upper)),
                                              "rotor.urdf", chain);
      CHECK(ranges(m).at("rotor_joint") == std::pair<double, double>(-M_PI, M_PI));
      CHECK(m.limits.size() == 1);
    }
  }

  SECTION("a revolute joint's range off centre is kept as written") {
    // The Kinova Jaco 2's second joint.
    const auto m = singc::compile_urdf_text(
        with_limit("revolute", limit("0.820304748437", "5.46288055874")), "rotor.urdf", chain);
    CHECK(ranges(m).at("rotor_joint").first == Approx(0.820304748437));
    CHECK(ranges(m).at("rotor_joint").second == Approx(5.46288055874));
    CHECK(m.limits.size() == 2);
  }

  SECTION("a prismatic joint keeps limits of any finite size") {
    const auto m = singc::compile_urdf_text(with_limit("prismatic", limit("-2e10", "3e10")),
                                            "rail.urdf", chain);
    CHECK(ranges(m).at("rotor_joint") == std::pair<double, double>(-2e10, 3e10));
  }

  SECTION("an infinite or absent prismatic limit is an error naming the joint") {
    CHECK(error_of(with_limit("prismatic", limit("0", "inf")), chain) ==
          "robot.urdf:12: error: 'inf' in <limit upper> is not a finite number");
    CHECK(error_of(with_limit("prismatic", ""), chain) ==
          "robot.urdf:8: error: joint 'rotor_joint' (prismatic) has no <limit>, which URDF "
          "requires (a prismatic joint slides between finite limits)");
  }
}

TEST_CASE("floating and planar joints are read only off the chain", "[frontend][urdf]") {
  // A humanoid's world -> pelvis floating base, and a planar joint to a tray off the chain.
  for (const std::string type : {"floating", "planar"}) {
    INFO(type);
    const std::string text =
        robot("humanoid", link("world") + link("pelvis") + link("tray") + arm_3r() +
                              joint("root_joint", type, "world", "pelvis", origin("0 0 1")) +
                              joint("tray_joint", "planar", "pelvis", "tray", axis("0 0 1")) +
                              joint("pelvis_base", "fixed", "pelvis", "base", origin("0.1 0 0")));
    const auto m =
        singc::compile_urdf_text(text, "humanoid.urdf", {"tip", "pelvis", {"vx", "vy", "vz"}});
    CHECK(input_names(m) == std::vector<std::string>{"waist'", "shoulder'", "elbow'"});
    CHECK_THAT(
        error_of(text, {"tip", "", {"vx", "vy", "vz"}}),
        Catch::Contains("joint 'root_joint' is " + type + ", on the chain from 'world' to 'tip'") &&
            Catch::Contains("start the chain below it with --root pelvis"));
  }
}

TEST_CASE("a chain with fewer joints than outputs is told the outputs that move",
          "[frontend][urdf]") {
  // A quadruped's leg (hip about x, thigh and knee about y) moves its foot in space; a pan-tilt
  // head turns its camera about two axes through one point.
  const std::string leg =
      robot("leg", link("trunk") + link("hip") + link("thigh") + link("calf") + link("foot") +
                       joint("FR_hip_joint", "revolute", "trunk", "hip",
                             origin("0.19 -0.05 0") + axis("1 0 0") + limit("-0.8", "0.8")) +
                       joint("FR_thigh_joint", "revolute", "hip", "thigh",
                             origin("0 -0.08 0") + axis("0 1 0") + limit("-1", "4")) +
                       joint("FR_calf_joint", "revolute", "thigh", "calf",
                             origin("0 0 -0.2") + axis("0 1 0") + limit("-2.7", "-0.9")) +
                       joint("FR_foot_fixed", "fixed", "calf", "foot", origin("0 0 -0.2")));
  CHECK_THAT(error_of(leg, {"foot", "", {}}),
             Catch::Contains("with --outputs, e.g. --outputs vx,vy,vz, which move "
                             "independently at a generic configuration"));
  const std::string pan_tilt = robot(
      "pan_tilt",
      link("base") + link("pan") + link("camera") +
          joint("pan_joint", "continuous", "base", "pan", origin("0 0 0.1") + axis("0 0 1")) +
          joint("tilt_joint", "revolute", "pan", "camera", axis("0 1 0") + limit("-1.2", "1.2")));
  CHECK_THAT(error_of(pan_tilt, {"camera", "", {}}),
             Catch::Contains("e.g. --outputs wy,wz, which move"));
}
