// The parametric Krawczyk test of a solution box (singc/certify.hpp).
#include <singc/certify.hpp>

#include "certify/krawczyk.hpp"

#include <cmath>

namespace singc {
namespace {

/// The unknowns' room around a solution box, as a share of each side's width (see certify).
constexpr double kRoom = 0.25;

Certificate refused(std::string reason) {
  Certificate c;
  c.reason = std::move(reason);
  return c;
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
  Box box = solution_box;
  if (s.residual_count() > int(s.variables.size())) return refused("more residuals than variables");
  std::vector<double> centre;
  for (const Interval& side : box) {
    if (!std::isfinite(side.lo) || !std::isfinite(side.hi) || !(side.lo < side.hi))
      return refused("a side that is unbounded or a single point");
    centre.push_back(side.mid());
  }
  // The best-conditioned m columns are the unknowns; the d others, the parameters.
  const std::optional<detail::Linearisation> lin = detail::linearise(s, centre);
  if (!lin) return refused("the Jacobian at the centre has deficient rank");
  // The unknowns' sides get room around the piece of the set: the parameters sweep a tight
  // hull of it from side to side, so K could at best touch those sides.
  for (const int u : lin->unknowns) {
    Interval& side = box[std::size_t(u)];
    const double pad = kRoom * side.width() + 1e-12 * (1 + std::abs(side.mid()));
    side = {side.lo - pad, side.hi + pad};
  }
  // Stopped at its first row outside: then that row, the last, is refused below.
  const std::vector<Interval> K = detail::krawczyk_image(s, *lin, box, true);
  for (std::size_t i = 0; i < K.size(); ++i) {
    const Interval& X = box[std::size_t(lin->unknowns[i])];
    if (!(X.lo < K[i].lo && K[i].hi < X.hi))
      return refused("the Krawczyk image is not inside the box");
  }
  if (!detail::inequalities_hold(s, box)) return refused("an inequality may fail in the box");
  Certificate c;
  c.certified = true;
  c.parameters = lin->parameters;
  c.region = std::move(box);
  operator_out = lin;
  return c;
}

}  // namespace singc
