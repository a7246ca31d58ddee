// singplot --mechanism: the linkage drawn where its forward kinematics puts it (the geometry of
// the sketch, not its pixels), at a result's box, as valid picture files and animations.
#include <catch2/catch.hpp>

#include <singc/frontend.hpp>
#include <singc/pose.hpp>

#include <cmath>
#include <filesystem>

#include "mechanism_sketch.hpp"
#include "run_tool.hpp"
#include "xml_check.hpp"

using namespace singplot;
using singplot::testing::output_path;

namespace {

std::string example(const std::string& name) {
  return std::string(SINGC_EXAMPLES_DIR) + "/" + name;
}

bool at(const Point2& a, const Point2& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]) < 1e-9;
}

/// Whether the sketch has a dot (a joint, an output point) at p.
bool has_dot(const Sketch& sketch, const Point2& p) {
  return std::any_of(sketch.dots.begin(), sketch.dots.end(),
                     [&](const Dot& d) { return at(d.at, p); });
}

/// The 2-DOF manipulator's RPM configurations, as a result file, once per test process.
std::string rpm_result() {
  static const std::string path = [] {
    const std::string out = output_path("rpm_" + std::to_string(getpid()) + ".csv");
    const auto r =
        testing::run(SINGC_PLANAR_2DOF_LINKS_SOLVER, "RPM --sigma 0.05 --out " + out, "rpm_solver");
    if (r.exit_code != 0) throw std::runtime_error("the solver failed: " + r.stderr_text);
    return out;
  }();
  return path;
}

/// The rows of a CSV result: its boxes.
std::size_t box_count(const std::string& csv) {
  const std::string text = testing::read_text(csv);
  return std::size_t(std::count(text.begin(), text.end(), '\n')) - 1;
}

}  // namespace

TEST_CASE("a planar linkage is sketched at its forward kinematics") {
  const auto m = singc::compile_file(example("four_bar.sym"));
  const double crank = 0.7;
  const singc::Pose pose = singc::pose_at(m, {{"crank", crank}});  // the rest found
  const Sketch sketch = sketch_pose(pose, -60, 30);
  // By hand: B on the crank (length 1) from A = (0, 0); D = (3, 0) on the ground.
  CHECK(has_dot(sketch, {std::cos(crank), std::sin(crank)}));
  CHECK(has_dot(sketch, {0, 0}));
  CHECK(has_dot(sketch, {3, 0}));
  // C: at 3 from B and at 2 from D, the joint dot between the coupler and the rocker.
  const auto C = std::find_if(sketch.dots.begin(), sketch.dots.end(), [&](const Dot& d) {
    return std::abs(std::hypot(d.at[0] - std::cos(crank), d.at[1] - std::sin(crank)) - 3) < 1e-8 &&
           std::abs(std::hypot(d.at[0] - 3, d.at[1]) - 2) < 1e-8;
  });
  CHECK(C != sketch.dots.end());
  SECTION("the ground pivots are marked, the output link highlighted") {
    CHECK(std::count_if(sketch.marks.begin(), sketch.marks.end(),
                        [](const Mark& k) { return k.kind == Mark::ground; }) == 2);
    CHECK(std::any_of(sketch.strokes.begin(), sketch.strokes.end(), [](const Stroke& s) {
      return s.color.r > 0.8 && s.color.g < 0.2;  // the rocker, red
    }));
  }
  SECTION("the frame fits every point into the picture") {
    const Frame frame = fit({sketch}, 800, 600);
    for (const Dot& d : sketch.dots) {
      const Point2 p = frame.pixel(d.at);
      CHECK(p[0] >= 0);
      CHECK(p[0] <= 800);
      CHECK(p[1] >= 0);
      CHECK(p[1] <= 600);
    }
  }
}

TEST_CASE("a spatial linkage is sketched as its projection from the viewpoint") {
  const auto m = singc::compile_file(example("rssr.sym"));
  const singc::Pose pose = singc::pose_at(m, {{"A", -1.0}});  // the crank reaches A < 0 only
  const Sketch sketch = sketch_pose(pose, -60, 30);
  for (const auto& link : pose.links)
    for (const auto& p : link.points) CHECK(has_dot(sketch, project(p.at, -60, 30)));
  // Seen from above (elevation 90), the picture is the x-y plane turned by the azimuth.
  const Point2 top = project({1, 2, 5}, -90, 90);
  CHECK(top[0] == Approx(1).margin(1e-12));
  CHECK(top[1] == Approx(2).margin(1e-12));
}

TEST_CASE("a URDF robot's chain is sketched at its joints' origins") {
  // The UR5e at shoulder_lift = -1, elbow = 1, the rest at 0: its planar part (the shoulder,
  // elbow and wrist 1 about the same horizontal axis) by hand, from the file's offsets:
  // shoulder at height 0.1625, upper arm 0.425 and forearm 0.3922 long.
  const auto m = singc::compile_urdf(example("ur5e.urdf"), {"tool0", "", {}});
  const singc::Pose pose =
      singc::pose_at(m, {{"shoulder_pan", 0}, {"shoulder_lift", -1}, {"elbow", 1},
                         {"wrist_1", 0}, {"wrist_2", 0}, {"wrist_3", 0}});
  std::map<std::string, std::array<double, 3>> joint_at;
  for (const auto& link : pose.links)
    for (const auto& p : link.points) joint_at[p.name] = p.at;
  // rpy (0, 0, pi) of base_link turns x to -x; the lift turns the arm up by -1 about the
  // shoulder's axis, the elbow back by 1, so the forearm is horizontal.
  const std::array<double, 3> elbow = joint_at.at("elbow");
  const std::array<double, 3> wrist = joint_at.at("wrist_1");
  CHECK(std::hypot(elbow[0], elbow[1]) == Approx(0.425 * std::cos(1.0)).margin(1e-9));
  CHECK(elbow[2] == Approx(0.1625 + 0.425 * std::sin(1.0)).margin(1e-9));
  CHECK(wrist[2] == Approx(elbow[2]).margin(1e-9));
  CHECK(std::hypot(wrist[0] - elbow[0], wrist[1] - elbow[1]) == Approx(0.3922).margin(1e-9));
  const Sketch sketch = sketch_pose(pose, -60, 30);
  CHECK(has_dot(sketch, project(elbow, -60, 30)));

  SECTION("singplot draws it from the command line") {
    const std::string file = output_path("ur5e_urdf.png");
    std::remove(file.c_str());
    const auto run = testing::singplot("--mechanism " + example("ur5e.urdf") +
                                           " --tip tool0 --at shoulder_lift=-1,elbow=1 -o " + file,
                                       "mechanism_urdf");
    INFO(run.stderr_text);
    REQUIRE(run.exit_code == 0);
    CHECK(testing::read_text(file).size() > 3000);
    const auto without_tip = testing::singplot(
        "--mechanism " + example("ur5e.urdf") + " --at elbow=1 -o " + file, "mechanism_urdf");
    CHECK(without_tip.exit_code == 2);
    CHECK_THAT(without_tip.stderr_text, Catch::Contains("a URDF file needs --tip LINK"));
  }
}

TEST_CASE("singplot --mechanism draws a result's box as PNG, SVG and PDF") {
  for (const std::string ext : {"png", "svg", "pdf"}) {
    const std::string file = output_path("rpm_drawing." + ext);
    std::remove(file.c_str());
    const auto run = testing::singplot("--mechanism " + example("planar_2dof_links.sym") +
                                           " --at " + rpm_result() + ":3 -o " + file,
                                       "mechanism_formats");
    INFO(run.stderr_text);
    REQUIRE(run.exit_code == 0);
    const std::string bytes = testing::read_text(file);
    CHECK(bytes.size() > 3000);
    if (ext == "png") CHECK(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
    if (ext == "svg") CHECK(testing::check_xml(bytes).well_formed);
    if (ext == "pdf") CHECK(bytes.compare(0, 5, "%PDF-") == 0);
  }
}

TEST_CASE("singplot --animate walks through a result's boxes") {
  SECTION("into one animated SVG, a frame per box") {
    const std::string file = output_path("rpm_animation.svg");
    const auto run = testing::singplot("--mechanism " + example("planar_2dof_links.sym") +
                                           " --animate " + rpm_result() + " -o " + file,
                                       "animate_svg");
    INFO(run.stderr_text);
    REQUIRE(run.exit_code == 0);
    const std::string svg = testing::read_text(file);
    const auto xml = testing::check_xml(svg);
    CHECK(xml.well_formed);
    CHECK(xml.root == "svg");
    std::size_t frames = 0;
    for (std::size_t at = svg.find("<animate "); at != std::string::npos;
         at = svg.find("<animate ", at + 1))
      ++frames;
    CHECK(frames == box_count(rpm_result()));  // the boxes around the eight RPM configurations
  }
  SECTION("into numbered PNG files") {
    const std::string stem = output_path("rpm_frame");
    // Frames of an earlier run of the test (with more boxes) would be taken for this one's.
    for (std::size_t k = 1; k < 100; ++k) {
      char name[16];
      std::snprintf(name, sizeof name, "_%04zu.png", k);
      std::filesystem::remove(stem + name);
    }
    const auto run = testing::singplot("--mechanism " + example("planar_2dof_links.sym") +
                                           " --animate " + rpm_result() + " -o " + stem + ".png",
                                       "animate_png");
    INFO(run.stderr_text);
    REQUIRE(run.exit_code == 0);
    char last[16], after[16];
    std::snprintf(last, sizeof last, "_%04zu.png", box_count(rpm_result()));
    std::snprintf(after, sizeof after, "_%04zu.png", box_count(rpm_result()) + 1);
    CHECK(std::filesystem::exists(stem + "_0001.png"));
    CHECK(std::filesystem::exists(stem + last));
    CHECK_FALSE(std::filesystem::exists(stem + after));
  }
}

TEST_CASE("singplot --mechanism reports bad input with exit code 2") {
  const std::string out = " -o " + output_path("never.png");
  const auto code = [&](const std::string& args) {
    const auto run = testing::singplot(args + out, "mechanism_errors");
    return std::pair{run.exit_code, run.stderr_text};
  };
  const std::string four_bar = "--mechanism " + example("four_bar.sym");
  CHECK(code(four_bar).first == 2);  // no --at
  CHECK_THAT(code(four_bar + " --at cranck=1").second, Catch::Contains("no quantity 'cranck'"));
  CHECK_THAT(code(four_bar + " --at crank=x").second, Catch::Contains("is not a number"));
  CHECK_THAT(code(four_bar + " --at " + rpm_result() + ":99").second, Catch::Contains("no box 99"));
  CHECK_THAT(code("--mechanism " + example("three_slider.sym") + " --at yA=0").second,
             Catch::Contains("only links and joints can be drawn"));
  const std::string bad = output_path("bad_mechanism.sym");
  std::ofstream(bad) << "mechanism bad\nlink crank: A, B length\n";
  const auto [exit_code, message] = code("--mechanism " + bad + " --at x=1");
  CHECK(exit_code == 2);
  CHECK_THAT(message, Catch::StartsWith(bad + ":2:"));
}
