// The parametric Krawczyk test of a solution box (singc/certify.hpp).
#include <singc/certify.hpp>

#include "certify/krawczyk.hpp"

#include <array>
#include <cmath>
#include <optional>

namespace singc {
namespace {

/// The unknowns' room around a solution box, as shares of each side's width, tried in turn (see
/// certify). More room leaves the image more slack but widens the Jacobian's enclosure: a
/// quarter suits curves, the whole width surfaces (measured, --certify at 2 threads: the
/// Stewart-Gough slice's J at sigma 2, 15984 of 49875 boxes with a quarter alone, 23228 with
/// the whole width alone; the 2-DOF RI at sigma 0.05, 596 of 2752 against 536).
constexpr std::array<double, 2> kRooms = {0.25, 1.0};

Certificate refused(std::string reason) {
  Certificate c;
  c.reason = std::move(reason);
  return c;
}

/// The solution box with the unknowns' sides widened by `room` of their width, when the
/// Krawczyk test proves it and every inequality holds on it; else nothing, and why in `reason`.
std::optional<Box> proven_region(const QuadraticSystem& s, const detail::Linearisation& lin,
                                 Box box, double room, std::string& reason) {
  // The unknowns' sides get room around the piece of the set: the parameters sweep a tight
  // hull of it from side to side, so K could at best touch those sides.
  for (const int u : lin.unknowns) {
    Interval& side = box[std::size_t(u)];
    const double pad = room * side.width() + 1e-12 * (1 + std::abs(side.mid()));
    side = {side.lo - pad, side.hi + pad};
  }
  // Stopped at its first row outside: then that row, the last, is refused below.
  const std::vector<Interval> K = detail::krawczyk_image(s, lin, box, true);
  for (std::size_t i = 0; i < K.size(); ++i) {
    const Interval& X = box[std::size_t(lin.unknowns[i])];
    if (!(X.lo < K[i].lo && K[i].hi < X.hi)) {
      reason = "the Krawczyk image is not inside the box";
      return std::nullopt;
    }
  }
  if (!detail::inequalities_hold(s, box)) {
    reason = "an inequality may fail in the box";
    return std::nullopt;
  }
  return box;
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

Certificate detail::certify_with(const QuadraticSystem& s, const Box& solution_box,
                                 std::optional<Linearisation>& operator_out) {
  if (s.residual_count() > int(s.variables.size())) return refused("more residuals than variables");
  std::vector<double> centre;
  for (const Interval& side : solution_box) {
    if (!std::isfinite(side.lo) || !std::isfinite(side.hi) || !(side.lo < side.hi))
      return refused("a side that is unbounded or a single point");
    centre.push_back(side.mid());
  }
  // The best-conditioned m columns are the unknowns; the d others, the parameters.
  const std::optional<detail::Linearisation> lin = detail::linearise(s, centre);
  if (!lin) return refused("the Jacobian at the centre has deficient rank");
  std::string reason;
  for (const double room : kRooms) {
    std::optional<Box> region = proven_region(s, *lin, solution_box, room, reason);
    if (!region) continue;
    Certificate c;
    c.certified = true;
    c.parameters = lin->parameters;
    c.region = std::move(*region);
    operator_out = lin;
    return c;
  }
  return refused(reason);
}

}  // namespace singc
