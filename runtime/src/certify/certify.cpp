// The parametric Krawczyk test of a solution box (singc/certify.hpp).
#include <singc/certify.hpp>
#include <singc/solver.hpp>

#include "certify/krawczyk.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace singc {
namespace {

/// The unknowns' room around a solution box, as a share of each side's width (see certify).
constexpr double kRoom = 0.25;
/// Each unknown's side counts as at least f r of its initial width, r the box's widest primary
/// side as a share of its own initial width, f the first of these floors and, when the test
/// fails with it, the second: a side far narrower than the box (a kernel component that is 0
/// along the set, as tE' on the 2-DOF manipulator's RI) gets room for the image's second-order
/// terms, on the scale of its own variable (coordinates of hundreds beside unit vectors). A
/// small floor suits surfaces, a larger one curves' wider boxes. Measured (--certify, 2
/// threads), one floor alone of 0.02, 0.05, 0.1, 0.25, 0.5: the Stewart-Gough slice's J at
/// sigma 2, 35004, 35428, 33566, 28726, 22929 of 49875 boxes; 0.05 then 0.25, 0.5 or 1: 36566,
/// 36427, 35984; the 2-DOF RI at sigma 0.01, boxes of 4 to 8 sigma certified: 872 of 1732 with
/// 0.05 alone, 1346 with 0.05 then 0.5.
constexpr std::array<double, 2> kFloors = {0.05, 0.5};
/// Tries of the test: the first on the padded box, each next inflated from the last image
/// (kFit). A fourth try changed the 2-DOF manipulator's II and RO by 0.5 % of their boxes.
constexpr int kTries = 3;
/// The most room a try may have, as a share of each side's width (at least the floor's).
constexpr double kMostRoom = 1.0;
/// Epsilon-inflation between tries: a row whose image fits takes that image, widened by kFit
/// of its width, a row whose image spills the hull of its side and image, widened by kRoom.
/// Narrowing the rows that fit narrows every row's image, whose error terms sum over all the
/// unknowns' radii; widening every row (by kRoom, as before) did not (the 2-DOF manipulator at
/// sigma 0.01, 1 thread, with 3 tries: II 3.12 s -> 2.92 s, RO 2.40 -> 2.26, RI 1.96 -> 1.82,
/// IO 2.92 -> 2.78; a third try alone changed nothing).
constexpr double kFit = 0.1;

Certificate refused(std::string reason) {
  Certificate c;
  c.reason = std::move(reason);
  return c;
}

/// Whether the initial box holds the variable at one value, to rounding (a --fix, a held pose).
bool pinned(const Interval& initial) {
  return initial.width() <= 1e-12 * (1 + std::abs(initial.mid()));
}

/// The widest primary side of `box` as a share of its width in the system's initial box. A
/// pinned variable's side is all of its initial one and says nothing of the box's size.
double relative_size(const QuadraticSystem& s, const Box& box) {
  double r = 0;
  for (std::size_t v = 0; v < s.variables.size(); ++v) {
    const double initial = s.initial_box[v].width();
    if (is_primary(s.variables[v].kind) && initial > 0 && std::isfinite(initial) &&
        !pinned(s.initial_box[v]))
      r = std::max(r, box[v].width() / initial);
  }
  return r;
}

/// `side` widened by `share` of its width either way, and by a few ulps of its size.
Interval widened(const Interval& side, double share) {
  const double pad = share * side.width() + 1e-12 * (1 + std::abs(side.mid()));
  return {side.lo - pad, side.hi + pad};
}

/// Widens each unknown's side of `box` by `room` of its width (at least the floor's).
void pad_unknowns(const QuadraticSystem& s, const detail::Linearisation& lin, double size,
                  double room, double floor_share, Box& box) {
  for (const int u : lin.unknowns) {
    Interval& side = box[std::size_t(u)];
    const double initial = s.initial_box[std::size_t(u)].width();
    const double floor = std::isfinite(initial) ? floor_share * size * initial : 0.0;
    const double pad = room * std::max(side.width(), floor) + 1e-12 * (1 + std::abs(side.mid()));
    side = {side.lo - pad, side.hi + pad};
  }
}

/// The solution box with room around the unknowns' sides, when the Krawczyk test proves it and
/// every inequality holds on it; else nothing, and why in `reason`.
std::optional<Box> proven_region(const QuadraticSystem& s, const detail::Linearisation& lin,
                                 const Box& solution_box, double floor_share, std::string& reason) {
  // The unknowns' sides get room around the piece of the set: the parameters sweep a tight
  // hull of it from side to side, so K could at best touch those sides. The room grows by
  // epsilon-inflation, up to the whole side around it: a region much wider than the box would
  // prove a solution there that the box does not hold (the set moved away from it).
  const double size = relative_size(s, solution_box);
  Box box = solution_box, most = solution_box;
  pad_unknowns(s, lin, size, kRoom, floor_share, box);
  pad_unknowns(s, lin, size, kMostRoom, floor_share, most);
  for (int attempt = 1;; ++attempt) {
    // The last try stops at its first row outside; an earlier one needs every row's image.
    const bool last = attempt == kTries;
    const std::vector<Interval> K = detail::krawczyk_image(lin, box, last);
    bool inside = true;
    for (std::size_t i = 0; i < K.size() && inside; ++i) {
      const Interval& X = box[std::size_t(lin.unknowns[i])];
      inside = X.lo < K[i].lo && K[i].hi < X.hi;
    }
    if (inside) {
      // Every solution whose other variables are in the region has its squares here.
      box = lin.form->values(std::move(box));
      if (detail::inequalities_hold(s, box)) return box;
      reason = "an inequality may fail in the box";
      return std::nullopt;
    }
    if (last) break;
    // The next try (kFit), within the most room. Every solution of this try's box is in its
    // image, so in the next box too: the region holds every solution of the solution box.
    Box next = box;
    for (std::size_t i = 0; i < K.size(); ++i) {
      const std::size_t u = std::size_t(lin.unknowns[i]);
      const Interval& X = box[u];
      const bool fits = X.lo < K[i].lo && K[i].hi < X.hi;
      next[u] = fits ? widened(K[i], kFit) : widened(hull(X, K[i]), kRoom);
    }
    for (const int u : lin.unknowns) {
      next[std::size_t(u)] = intersect(next[std::size_t(u)], most[std::size_t(u)]);
    }
    box = std::move(next);
  }
  reason = "the Krawczyk image is not inside the box";
  return std::nullopt;
}

}  // namespace

std::vector<double> jacobian_at(const QuadraticSystem& s, const std::vector<double>& x) {
  Box point;
  for (const double v : x) point.push_back({v, v});
  std::vector<double> out;
  for (const Interval& e : detail::jacobian_over(s, point)) out.push_back(e.mid());
  return out;
}

Certificate certify(const QuadraticSystem& s, const Box& solution_box) {
  std::optional<detail::Linearisation> unused;
  return detail::certify_with(s, solution_box, unused);
}

bool certified_in_set(const QuadraticSystem& system, const Box& box) {
  if (certify(system, box).certified) return true;
  const Box configuration = project_configuration(system, box);
  for (const QuadraticSystem& part : system.alternatives) {
    Box in_part = over_configuration(part, configuration);
    if (propagate_definitions(part, in_part) && certify(part, in_part).certified) return true;
  }
  return false;
}

Certificate detail::certify_with(const QuadraticSystem& s, const Box& solution_box,
                                 std::optional<Linearisation>& operator_out, bool slopes) {
  if (s.residual_count() > int(s.variables.size())) return refused("more residuals than variables");
  std::vector<double> centre;
  for (const Interval& side : solution_box) {
    if (!std::isfinite(side.lo) || !std::isfinite(side.hi) || !(side.lo < side.hi))
      return refused("a side that is unbounded or a single point");
    centre.push_back(side.mid());
  }
  // The best-conditioned m columns are the unknowns; the d others, the parameters.
  std::optional<detail::Linearisation> lin = detail::linearise(s, centre);
  if (!lin) return refused("the Jacobian at the centre has deficient rank");
  lin->slopes = slopes;
  std::string reason;
  std::optional<Box> region;
  for (const double floor : kFloors)
    if (!region) region = proven_region(s, *lin, solution_box, floor, reason);
  if (!region) return refused(reason);
  Certificate c;
  c.certified = true;
  c.parameters = lin->parameters;
  c.region = std::move(*region);
  operator_out = lin;
  return c;
}

}  // namespace singc
