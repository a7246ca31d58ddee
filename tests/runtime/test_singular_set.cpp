// The set `all`: deduplication of forward and inverse boxes by containment, and labelling of
// each kept box with every type the membership test finds in it.
#include "singular_models.hpp"

#include <singc/singular_set.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using singc::Box;
using singc::Interval;
using singc::LabelledBox;
using singc::QuadraticSystem;

namespace {

/// A 1-d or 2-d box from [lo, hi] pairs.
Box box(std::initializer_list<Interval> sides) {
  return sides;
}

struct AllRun {
  std::vector<LabelledBox> boxes;
  singc::SingularityStats stats;
  std::vector<std::string> phases;
};

AllRun run_all(const std::vector<QuadraticSystem>& systems, double sigma,
               double progress_interval = 2.0) {
  singc::SingularitySystems pointers{};
  for (std::size_t t = 0; t < pointers.size(); ++t) pointers[t] = &systems[t];
  singc::SolverOptions options;
  options.sigma = sigma;
  options.progress_interval = progress_interval;
  AllRun run;
  run.stats = singc::singular_configurations(
      pointers, options, [&run](const LabelledBox& b) { run.boxes.push_back(b); },
      [&run](const std::string& phase, const singc::SolverStats&, std::size_t) {
        if (run.phases.empty() || run.phases.back() != phase) run.phases.push_back(phase);
      });
  return run;
}

bool near(const Box& configuration, const std::vector<double>& point, double tolerance) {
  for (std::size_t i = 0; i < point.size(); ++i) {
    if (configuration[i].lo > point[i] + tolerance || configuration[i].hi < point[i] - tolerance) {
      return false;
    }
  }
  return true;
}

bool contains_point(const Box& configuration, const std::vector<double>& point) {
  return near(configuration, point, 0.0);
}

std::string joined(const std::vector<std::string>& types) {
  std::string text;
  for (const std::string& t : types) text += (text.empty() ? "" : ";") + t;
  return text;
}

/// The types of `text` (joined with ';') that are not in `allowed`.
std::vector<std::string> types_outside(const std::vector<std::string>& types,
                                       const std::string& allowed) {
  std::vector<std::string> outside;
  const std::string list = ";" + allowed + ";";
  for (const std::string& t : types) {
    if (list.find(";" + t + ";") == std::string::npos) outside.push_back(t);
  }
  return outside;
}

/// Completeness: every expected configuration lies in some box, and every box containing it
/// has exactly its types. Soundness: every box is near one expected configuration and has no
/// other types than that configuration's. (A box near a configuration need not contain it in
/// general: a solution box beside the one holding a configuration can survive LP shrinking by
/// its margin of 1e-9, and then may lack some of the types; grouping joins such boxes.)
void check_labels(const AllRun& run,
                  const std::vector<std::pair<std::vector<double>, std::string>>& expected,
                  bool one_box_each) {
  for (const auto& [point, types] : expected) {
    INFO("configuration " << point[0] << ", " << point[1] << ", " << point[2]);
    int containing = 0;
    for (const LabelledBox& b : run.boxes) {
      if (!contains_point(b.configuration, point)) continue;
      ++containing;
      CHECK(joined(b.types) == types);
    }
    CHECK(containing > 0);
  }
  // Around a regular point all boxes are within 1e-7 of it and form one group; at a
  // bifurcation LP shrinking stalls, the boxes spread over about sigma and may form two.
  if (one_box_each) {
    CHECK(run.boxes.size() == expected.size());
  } else {
    CHECK(run.boxes.size() <= 2 * expected.size());
  }
  for (const LabelledBox& b : run.boxes) {
    // Each box is a forward or inverse solution box, labelled with its own set at least.
    REQUIRE(!b.types.empty());
    CHECK((b.types.front() == "forward" || b.types.front() == "inverse"));
    int matches = 0;
    for (const auto& [point, types] : expected) {
      if (!near(b.configuration, point, 1e-6)) continue;
      ++matches;
      INFO("box near " << point[0] << ", " << point[1] << ", " << point[2] << ": "
                       << joined(b.types));
      CHECK(types_outside(b.types, types).empty());
    }
    CHECK(matches == 1);
  }
}

}  // namespace

TEST_CASE("maximal_boxes drops every box contained in another", "[all]") {
  using V = std::vector<std::size_t>;
  SECTION("disjoint and overlapping boxes are all kept, in input order") {
    CHECK(singc::maximal_boxes({box({{0, 1}}), box({{2, 3}}), box({{0.5, 2.5}})}) == V{0, 1, 2});
  }
  SECTION("a box inside another is dropped, whichever comes first") {
    CHECK(singc::maximal_boxes({box({{0, 1}, {0, 1}}), box({{0.2, 0.4}, {0.5, 1}})}) == V{0});
    CHECK(singc::maximal_boxes({box({{0.2, 0.4}, {0.5, 1}}), box({{0, 1}, {0, 1}})}) == V{1});
  }
  SECTION("containment in one side only is not containment") {
    CHECK(singc::maximal_boxes({box({{0, 1}, {0, 1}}), box({{0.2, 0.4}, {0.5, 1.5}})}) == V{0, 1});
  }
  SECTION("of equal boxes only the first is kept") {
    CHECK(singc::maximal_boxes({box({{3, 4}}), box({{0, 1}}), box({{0, 1}}), box({{0, 1}})}) ==
          V{0, 1});
  }
  SECTION("chains collapse to their largest box") {
    CHECK(singc::maximal_boxes(
              {box({{0.4, 0.6}}), box({{0.2, 0.8}}), box({{0.3, 0.7}}), box({{0, 1}})}) == V{3});
  }
  SECTION("a wide box far in the order still contains a narrow one") {
    std::vector<Box> boxes;
    for (int i = 0; i < 100; ++i) boxes.push_back(box({{i * 0.01, i * 0.01 + 0.005}, {0, 1}}));
    boxes.push_back(box({{-1, 2}, {-1, 2}}));
    CHECK(singc::maximal_boxes(boxes) == V{100});
  }
  SECTION("boxes without sides are all equal") {
    CHECK(singc::maximal_boxes({Box{}, Box{}}) == V{0});
    CHECK(singc::maximal_boxes({}).empty());
  }
}

TEST_CASE("group_boxes joins boxes whose hull stays below sigma", "[all]") {
  using V = std::vector<std::size_t>;
  const auto members = [](const std::vector<singc::BoxGroup>& groups) {
    std::vector<V> out;
    for (const singc::BoxGroup& g : groups) out.push_back(g.members);
    return out;
  };
  SECTION("boxes beside one another around a point become one") {
    const auto groups =
        singc::group_boxes({box({{0, 1e-8}, {0, 1e-8}}), box({{1e-8, 2e-8}, {0, 1e-8}}),
                            box({{5, 5.1}, {0, 0.1}}), box({{-1e-8, 0}, {-3e-8, -2e-8}})},
                           0.01);
    CHECK(members(groups) == std::vector<V>{{0, 1, 3}, {2}});
    CHECK(groups[0].hull[0].lo == -1e-8);
    CHECK(groups[0].hull[0].hi == 2e-8);
    CHECK(groups[0].hull[1].lo == -3e-8);
  }
  SECTION("a hull of sigma or more is not formed") {
    CHECK(members(singc::group_boxes({box({{0, 0.006}}), box({{0.005, 0.01}})}, 0.01)) ==
          std::vector<V>{{0}, {1}});
    CHECK(members(singc::group_boxes({box({{0, 0.004}}), box({{0.005, 0.009}})}, 0.01)) ==
          std::vector<V>{{0, 1}});
  }
  SECTION("along a curve, boxes join the earliest group that fits") {
    std::vector<Box> boxes;
    for (int i = 0; i < 10; ++i) boxes.push_back(box({{i * 0.003, i * 0.003 + 0.003}}));
    const auto groups = singc::group_boxes(boxes, 0.01);
    CHECK(members(groups) == std::vector<V>{{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {9}});
    for (const singc::BoxGroup& g : groups) CHECK(g.hull[0].width() < 0.01);
  }
  SECTION("every box lies in its group's hull, for random boxes") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> position(-1.0, 1.0), width(0.0, 0.02);
    std::vector<Box> boxes;
    for (int i = 0; i < 2000; ++i) {
      Box b;
      for (int k = 0; k < 3; ++k) {
        const double lo = position(rng);
        b.push_back({lo, lo + width(rng)});
      }
      boxes.push_back(b);
    }
    const auto groups = singc::group_boxes(boxes, 0.05);
    std::vector<int> seen(boxes.size(), 0);
    for (const singc::BoxGroup& g : groups) {
      for (const Interval& side : g.hull) CHECK(side.width() < 0.05);
      for (std::size_t m : g.members) {
        ++seen[m];
        CHECK(singc::is_subset(boxes[m], g.hull));
      }
    }
    CHECK(std::count(seen.begin(), seen.end(), 1) == static_cast<long>(boxes.size()));
    CHECK(groups.size() < boxes.size());
  }
}

TEST_CASE("configuration_system keeps the configuration variables only", "[all]") {
  const auto systems = singc::test::slider_singularity_systems(1.0, 1.0, 1e-4);
  const QuadraticSystem c = singc::configuration_system(systems[5]);
  REQUIRE(c.variables.size() == 3);
  CHECK(c.variables[1].name == "yB");
  CHECK(c.initial_box.size() == 3);
  CHECK(c.equations.empty());
  CHECK(c.quantities.size() == 3);
}

TEST_CASE("all labels the 3-slider's singular configurations with their types", "[all]") {
  const double sigma = 1e-3;
  SECTION("L1 = L2 = 1: six configurations, all forward and inverse") {
    const AllRun run = run_all(singc::test::slider_singularity_systems(1.0, 1.0, 1e-4), sigma);
    const std::string bifurcation = "forward;inverse;RI;RO;IIM";
    const std::string turning = "forward;inverse;II;IO;RPM";
    check_labels(run,
                 {{{0, 0, 1}, bifurcation},
                  {{0, 0, -1}, bifurcation},
                  {{1, 1, 0}, turning},
                  {{1, -1, 0}, turning},
                  {{-1, 1, 0}, turning},
                  {{-1, -1, 0}, turning}},
                 false);
    SECTION("the statistics add up") {
      const singc::SingularityStats& s = run.stats;
      CHECK(s.labelled == run.boxes.size());
      CHECK(s.forward.solution_boxes + s.inverse.solution_boxes ==
            s.labelled + s.contained + s.merged);
      // Each box is tested for the types it did not come from (six or seven).
      CHECK(s.membership_tests >= 6 * s.labelled);
      CHECK(s.membership_tests <= 7 * s.labelled);
      CHECK(s.membership.boxes_processed > 0);
      CHECK(s.total().lps_solved ==
            s.forward.lps_solved + s.inverse.lps_solved + s.membership.lps_solved);
      CHECK(s.total().solution_boxes == s.labelled);
    }
    SECTION("boxes contained in others are not reported") {
      CHECK(run.stats.contained > 0);
      std::vector<Box> reported;
      for (const LabelledBox& b : run.boxes) reported.push_back(b.configuration);
      CHECK(singc::maximal_boxes(reported).size() == reported.size());
    }
  }
  SECTION("L1 = 1, L2 = 0.8: eight forward configurations, four of them inverse") {
    const AllRun run = run_all(singc::test::slider_singularity_systems(1.0, 0.8, 1e-4), sigma);
    const std::string turning = "forward;inverse;II;IO;RPM";
    const std::string ro = "forward;RO;II";
    check_labels(run,
                 {{{1, 0.8, 0}, turning},
                  {{1, -0.8, 0}, turning},
                  {{-1, 0.8, 0}, turning},
                  {{-1, -0.8, 0}, turning},
                  {{0.6, 0, 0.8}, ro},
                  {{0.6, 0, -0.8}, ro},
                  {{-0.6, 0, 0.8}, ro},
                  {{-0.6, 0, -0.8}, ro}},
                 true);
  }
}

TEST_CASE("all reports its phases as progress", "[all]") {
  const AllRun run = run_all(singc::test::slider_singularity_systems(1.0, 0.8, 1e-4), 1e-2, 0.0);
  REQUIRE(run.phases.size() >= 3);
  CHECK(run.phases[0] == "forward");
  CHECK(run.phases[1] == "inverse");
  CHECK(run.phases[2] == "labelling 1 of " + std::to_string(run.boxes.size()));
  CHECK(run.phases.back() == "labelling " + std::to_string(run.boxes.size()) + " of " +
                                 std::to_string(run.boxes.size()));
}

TEST_CASE("all needs every system with the same configuration variables", "[all]") {
  auto systems = singc::test::slider_singularity_systems(1.0, 1.0, 1e-4);
  singc::SingularitySystems pointers{};
  for (std::size_t t = 0; t < pointers.size(); ++t) pointers[t] = &systems[t];
  const auto run = [&pointers]() {
    singc::singular_configurations(pointers, {}, [](const LabelledBox&) {});
  };
  SECTION("a missing system") {
    pointers[6] = nullptr;
    CHECK_THROWS_WITH(run(), Catch::Matchers::Contains("'RPM'"));
  }
  SECTION("a system whose configuration differs") {
    systems[4].variables[1].quantity = 2;
    CHECK_THROWS_WITH(run(), Catch::Matchers::Contains("system 'II'"));
  }
}
