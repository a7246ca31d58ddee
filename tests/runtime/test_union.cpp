// A set that is a union of systems (QuadraticSystem::alternatives): bind() binds the systems a
// SystemModel names, solve() reports every system's boxes over the set's variables, and the
// membership test and certificates find a point of any of them.
#include "test_models.hpp"

#include <singc/certify.hpp>
#include <singc/solver.hpp>

#include "search/union_search.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

using singc::Box;
using singc::Interval;
using singc::QuadraticSystem;
using singc::VariableKind;

namespace {

const double r = std::sqrt(0.5);

/// x^2 + y^2 = 1 and x + sign y = 0, with x, y in [-3, 3] and, when `with_unit`, a unit
/// variable u = x after them (a stand-in for a kernel component the alternative lacks).
QuadraticSystem circle_and_diagonal(double sign, bool with_unit) {
  QuadraticSystem s;
  s.mechanism = "circle";
  s.set = with_unit ? "points" : "lock";
  s.variables = {{"x", VariableKind::coordinate, -1},
                 {"y", VariableKind::coordinate, -1},
                 {"x^2", VariableKind::square, -1},
                 {"y^2", VariableKind::square, -1}};
  s.equations = {{{{2, 1.0}, {3, 1.0}}, 1.0}, {{{0, 1.0}, {1, sign}}, 0.0}};
  s.squares = {{2, 0}, {3, 1}};
  s.initial_box = {{-3.0, 3.0}, {-3.0, 3.0}, Interval::entire(), Interval::entire()};
  if (with_unit) {
    s.variables.push_back({"u", VariableKind::unit, -1});
    s.equations.push_back({{{4, 1.0}, {0, -1.0}}, 0.0});
    s.initial_box.push_back({-1.0, 1.0});
  }
  singc::propagate_definitions(s, s.initial_box);
  return s;
}

/// The points +-(r, r) of x = y, and, as an alternative, the points +-(r, -r) of x = -y.
QuadraticSystem four_points() {
  QuadraticSystem set = circle_and_diagonal(-1.0, true);
  set.alternatives.push_back(circle_and_diagonal(1.0, false));
  return set;
}

singc::SolverOptions with_sigma(double sigma) {
  singc::SolverOptions options;
  options.sigma = sigma;
  return options;
}

bool holds(const Box& box, double x, double y) {
  return box[0].contains(x) && box[1].contains(y);
}

}  // namespace

TEST_CASE("solve() of a union reports every system's points over the set's variables", "[union]") {
  const QuadraticSystem set = four_points();
  std::vector<Box> boxes;
  const singc::SolverStats stats =
      singc::solve(set, with_sigma(1e-3), [&boxes](const Box& box) { boxes.push_back(box); });
  CHECK(stats.complete);
  CHECK(stats.explored.whole());
  CHECK(stats.solution_boxes == boxes.size());
  // Each of the four points is in a box, whichever system it is a solution of.
  for (const auto& [x, y] :
       std::vector<std::pair<double, double>>{{r, r}, {-r, -r}, {r, -r}, {-r, r}}) {
    INFO("the point (" << x << ", " << y << ")");
    CHECK(std::any_of(boxes.begin(), boxes.end(),
                      [x = x, y = y](const Box& box) { return holds(box, x, y); }));
  }
  for (const Box& box : boxes) {
    REQUIRE(box.size() == set.variables.size());
    // The alternative has no u: its boxes carry the set's initial side, which holds every u.
    if (box[0].contains(r) && box[1].contains(-r)) CHECK(box[4].lo == -1.0);
    if (box[0].contains(r) && box[1].contains(-r)) CHECK(box[4].hi == 1.0);
    // The set's own boxes have u = x.
    if (box[0].contains(r) && box[1].contains(r)) CHECK(box[4].width() < 0.01);
  }
}

TEST_CASE("the membership test of a union finds a point of any of its systems", "[union]") {
  const QuadraticSystem set = four_points();
  singc::SolverStats stats;
  SECTION("a point of the alternative only") {
    CHECK(singc::has_solution_within(set, {{0.6, 0.8}, {-0.8, -0.6}}, with_sigma(1e-3), stats));
    CHECK_FALSE(singc::has_solution_within(set.alternatives.front(), {{0.6, 0.8}, {0.6, 0.8}},
                                           with_sigma(1e-3), stats));
  }
  SECTION("a point of the set's own system") {
    CHECK(singc::has_solution_within(set, {{0.6, 0.8}, {0.6, 0.8}}, with_sigma(1e-3), stats));
  }
  SECTION("a box between the points") {
    CHECK_FALSE(
        singc::has_solution_within(set, {{-0.3, 0.3}, {0.6, 1.2}}, with_sigma(1e-3), stats));
  }
}

TEST_CASE("a box of a union is certified by the system it holds a point of", "[union]") {
  const QuadraticSystem set = four_points();
  Box own = set.initial_box, other = set.initial_box;
  own[0] = own[1] = {r - 1e-3, r + 1e-3};
  own[4] = own[0];
  other[0] = {r - 1e-3, r + 1e-3};
  other[1] = {-r - 1e-3, -r + 1e-3};
  REQUIRE(singc::propagate_definitions(set, own));
  REQUIRE(singc::propagate_definitions(set, other));
  CHECK(singc::certified_in_set(set, own));
  CHECK_FALSE(singc::certify(set, other).certified);
  CHECK(singc::certified_in_set(set, other));
  Box neither = set.initial_box;
  neither[0] = neither[1] = {0.1, 0.2};
  REQUIRE(singc::propagate_definitions(set, neither));
  CHECK_FALSE(singc::certified_in_set(set, neither));
}

TEST_CASE("a union's search refuses a checkpoint, which holds one search", "[union]") {
  const QuadraticSystem set = four_points();
  singc::SolverOptions options = with_sigma(1e-3);
  SECTION("saving one") {
    options.on_checkpoint = [](const std::vector<singc::OpenBox>&) {};
    CHECK_THROWS_AS(singc::solve(set, options, [](const Box&) {}), std::invalid_argument);
  }
  SECTION("resuming one") {
    options.start.push_back({set.initial_box, 0});
    CHECK_THROWS_AS(singc::solve(set, options, [](const Box&) {}), std::invalid_argument);
  }
}

TEST_CASE("a union's search stops at its box limit over all its systems", "[union]") {
  const QuadraticSystem set = four_points();
  singc::SolverOptions options = with_sigma(1e-6);
  options.max_boxes = 3;
  const singc::SolverStats stats = singc::solve(set, options, [](const Box&) {});
  CHECK_FALSE(stats.complete);
  CHECK_FALSE(stats.explored.whole());
  CHECK(stats.boxes_processed <= 3);
}

TEST_CASE("a union's searches go on as the go-on hook decides, as an MPI job's ranks agree",
          "[union]") {
  const QuadraticSystem set = four_points();
  std::vector<bool> asked;
  std::size_t searched = 0;
  const auto search = [&searched](const QuadraticSystem& part, const singc::SolverOptions& options,
                                  const singc::SolutionCallback& on_box,
                                  const singc::ProgressCallback& progress) {
    ++searched;
    return singc::solve(part, options, on_box, progress);
  };
  SECTION("asked once per system, told that nothing stopped yet") {
    const singc::SolverStats stats = singc::detail::search_union(
        set, with_sigma(1e-3), [](const Box&) {}, {}, search,
        [&asked](bool stop_here) {
          asked.push_back(stop_here);
          return !stop_here;
        });
    CHECK(asked == std::vector<bool>{false, false});
    CHECK(searched == 2);
    CHECK(stats.complete);
  }
  SECTION("another rank stopped: this one skips the alternative, and the union is incomplete") {
    std::size_t boxes = 0;
    const singc::SolverStats stats = singc::detail::search_union(
        set, with_sigma(1e-3), [&boxes](const Box&) { ++boxes; }, {}, search,
        [&asked](bool stop_here) {
          asked.push_back(stop_here);
          return asked.size() == 1;
        });
    CHECK(searched == 1);
    CHECK(boxes == stats.solution_boxes);
    CHECK_FALSE(stats.complete);
    CHECK_FALSE(stats.explored.whole());
  }
}

TEST_CASE("bind() binds the systems a set names as its alternatives", "[union][bind]") {
  const singc::Model& slider = singc::test::three_slider();
  std::vector<singc::SystemModel> systems(slider.systems, slider.systems + slider.system_count);
  const char* const cspace[] = {"cspace"};
  systems[1].alternative_count = 1;
  systems[1].alternatives = cspace;
  singc::Model model = slider;
  model.systems = systems.data();
  const singc::Binding binding{{1.0, 1.0}, 1e-4, {}};
  SECTION("by name") {
    const QuadraticSystem io = singc::bind(model, systems[1], binding);
    REQUIRE(io.alternatives.size() == 1);
    CHECK(io.alternatives.front().set == "cspace");
    CHECK(io.alternatives.front().variables.size() == 6);
    CHECK(singc::bind(model, systems[0], binding).alternatives.empty());
  }
  SECTION("a name that is no system of the model") {
    const char* const missing[] = {"lock9"};
    systems[1].alternatives = missing;
    CHECK_THROWS_WITH(singc::bind(model, systems[1], binding),
                      Catch::Contains("its alternative 'lock9' is no system of the model"));
  }
  SECTION("an alternative over other configuration variables") {
    // The C-space's tables with the variables of yA and yB swapped: a box of it is no box of IO.
    std::vector<singc::Variable> swapped(
        slider.systems[0].variables,
        slider.systems[0].variables + slider.systems[0].variable_count);
    std::swap(swapped[0].quantity, swapped[1].quantity);
    singc::SystemModel other = slider.systems[0];
    other.name = "other";
    other.variables = swapped.data();
    systems.push_back(other);
    const char* const others[] = {"other"};
    systems[1].alternatives = others;
    model.systems = systems.data();
    model.system_count = int(systems.size());
    CHECK_THROWS_WITH(singc::bind(model, systems[1], binding),
                      Catch::Contains("its alternative 'other' has other configuration variables"));
  }
  SECTION("an alternative with alternatives of its own") {
    const char* const io[] = {"IO"};
    systems[0].alternative_count = 1;
    systems[0].alternatives = io;
    CHECK_THROWS_WITH(singc::bind(model, systems[1], binding),
                      Catch::Contains("has alternatives of its own"));
  }
}
