// The ends of a `path` (path_ends.hpp): the given values held, the free quantities left open
// found by damped Gauss-Newton from a grid of starts, the distinct solutions counted.
#include "sets/path_ends.hpp"

#include "system/eigen_dense.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace singc::detail {
namespace {

constexpr double kTurn = 2 * std::numbers::pi;
/// Starts in all: a grid of at most this many points over the open axes.
constexpr double kStarts = 4096;
/// Two solutions closer than this on every open axis (radians, or the coordinate's units)
/// are one.
constexpr double kSame = 1e-6;

class EndProblem {
 public:
  /// The first `holds` axes given (in the chart's order) are held; the other axes are open, the
  /// values given of them hints (hint(), nan where none).
  EndProblem(const QuantityChart& chart, const QuadraticSystem& s,
             const std::map<int, double>& values, std::size_t holds)
      : chart_(chart), s_(s) {
    for (std::size_t a = 0; a < chart.axes().size(); ++a) {
      const auto given = values.find(chart.axes()[a].quantity);
      const double value = given == values.end() ? std::nan("") : given->second;
      const bool held = given != values.end() && holds > 0;
      if (held) --holds;
      held_.push_back(held ? value : std::nan(""));
      if (!held) open_.push_back(a), hint_.push_back(value);
    }
    for (const auto& [q, v] : values)
      if (chart.axis_of(q) < 0) targets_.emplace_back(q, v);
  }

  const std::vector<std::size_t>& open() const { return open_; }
  /// The hinted value of open axis k, nan where none.
  double hint(std::size_t k) const { return hint_[k]; }
  bool hinted() const {
    return std::any_of(hint_.begin(), hint_.end(), [](double h) { return !std::isnan(h); });
  }
  std::size_t target_count() const { return targets_.size(); }
  const QuantityChart::Axis& axis(std::size_t k) const { return chart_.axes()[open_[k]]; }

  /// The axes' point for values x of the open axes.
  std::vector<double> point(const std::vector<double>& x) const {
    std::vector<double> p = held_;
    for (std::size_t k = 0; k < open_.size(); ++k) p[open_[k]] = x[k];
    return p;
  }

  /// The given quantities' misfits at x (angles on the circle); nothing off the C-space.
  std::optional<Eigen::VectorXd> residual(const std::vector<double>& x) const {
    const std::vector<double> p = point(x);
    if (!chart_.on_cspace(p)) return std::nullopt;
    const std::vector<double> q = chart_.quantities_at(p);
    Eigen::VectorXd r(Eigen::Index(targets_.size()));
    for (std::size_t t = 0; t < targets_.size(); ++t) {
      const auto [quantity, value] = targets_[t];
      const double d = q[std::size_t(quantity)] - value;
      r[Eigen::Index(t)] = s_.quantities[std::size_t(quantity)].kind == QuantityKind::angle
                               ? std::remainder(d, kTurn)
                               : d;
    }
    return r;
  }

  /// The scale of the targets, for a relative tolerance.
  double scale() const {
    double m = 1.0;
    for (const auto& [q, v] : targets_) m = std::max(m, std::abs(v));
    return m;
  }

  /// x moved back into the axes' ranges (angles into the turn); false when it left a range
  /// that is not a turn.
  bool keep_in_range(std::vector<double>& x) const {
    for (std::size_t k = 0; k < x.size(); ++k) {
      const QuantityChart::Axis& a = axis(k);
      if (a.circle) {
        x[k] = std::remainder(x[k], kTurn);
        continue;
      }
      if (x[k] < a.cuts.front() || x[k] > a.cuts.back()) return false;
    }
    return true;
  }

 private:
  const QuantityChart& chart_;
  const QuadraticSystem& s_;
  std::vector<double> held_;
  std::vector<std::size_t> open_;
  std::vector<double> hint_;
  std::vector<std::pair<int, double>> targets_;
};

/// Damped Gauss-Newton from `x`: the solution, or nothing when it does not converge.
std::optional<std::vector<double>> newton(const EndProblem& p, std::vector<double> x) {
  const double tolerance = 1e-10 * p.scale();
  std::optional<Eigen::VectorXd> r = p.residual(x);
  if (x.empty()) return r && r->norm() < tolerance ? std::optional(x) : std::nullopt;
  for (int step = 0; r && step < 60; ++step) {
    if (r->norm() < tolerance) return x;
    Eigen::MatrixXd J(r->size(), Eigen::Index(x.size()));
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double h = 1e-7 * (1 + std::abs(x[k]));
      std::vector<double> up = x, down = x;
      up[k] += h;
      down[k] -= h;
      const std::optional<Eigen::VectorXd> ru = p.residual(up), rd = p.residual(down);
      if (!ru || !rd) return std::nullopt;
      J.col(Eigen::Index(k)) = (*ru - *rd) / (2 * h);
    }
    const Eigen::VectorXd dx = J.colPivHouseholderQr().solve(-*r);
    // Halve the step until the misfit falls: far from a solution a full step may overshoot.
    bool moved = false;
    for (double t = 1.0; t > 1e-3 && !moved; t *= 0.5) {
      std::vector<double> next = x;
      for (std::size_t k = 0; k < x.size(); ++k) next[k] += t * dx[Eigen::Index(k)];
      if (!p.keep_in_range(next)) continue;
      const std::optional<Eigen::VectorXd> rn = p.residual(next);
      if (rn && rn->norm() < r->norm()) x = std::move(next), r = rn, moved = true;
    }
    if (!moved) return std::nullopt;
  }
  if (r && r->norm() < tolerance) return x;
  return std::nullopt;
}

/// The grid of starts over the open axes.
std::vector<std::vector<double>> starts(const EndProblem& p) {
  const std::size_t k = p.open().size();
  const auto per_axis =
      std::size_t(std::clamp(std::floor(std::pow(kStarts, 1.0 / double(k)) + 1e-9), 2.0, 16.0));
  std::vector<std::vector<double>> out{{}};
  for (std::size_t a = 0; a < k; ++a) {
    const QuantityChart::Axis& axis = p.axis(a);
    const double lo = axis.circle ? -std::numbers::pi : axis.cuts.front();
    const double width = axis.circle ? kTurn : axis.cuts.back() - axis.cuts.front();
    std::vector<std::vector<double>> next;
    for (const std::vector<double>& start : out) {
      if (!std::isnan(p.hint(a))) {
        next.push_back(start);
        next.back().push_back(p.hint(a));
        continue;
      }
      for (std::size_t i = 0; i < per_axis; ++i) {
        next.push_back(start);
        next.back().push_back(lo + width * (double(i) + 0.5) / double(per_axis));
      }
    }
    out = std::move(next);
  }
  return out;
}

bool same(const EndProblem& p, const std::vector<double>& a, const std::vector<double>& b) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double d = p.axis(k).circle ? std::remainder(a[k] - b[k], kTurn) : a[k] - b[k];
    if (std::abs(d) > kSame) return false;
  }
  return true;
}

/// The distance from x to the hints (over the hinted axes, angles on the circle).
double from_hints(const EndProblem& p, const std::vector<double>& x) {
  double sum = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (std::isnan(p.hint(k))) continue;
    const double d = p.axis(k).circle ? std::remainder(x[k] - p.hint(k), kTurn) : x[k] - p.hint(k);
    sum += d * d;
  }
  return std::sqrt(sum);
}

std::string names(const QuadraticSystem& s, const EndProblem& p) {
  std::string out;
  for (std::size_t k = 0; k < p.open().size(); ++k)
    out += (k == 0 ? "" : ", ") + s.quantities[std::size_t(p.axis(k).quantity)].name;
  return out;
}

}  // namespace

std::vector<double> complete_end(const QuantityChart& chart, const QuadraticSystem& cspace,
                                 const std::map<int, double>& values, const std::string& option) {
  // Values of other quantities fix as many of the axes as they number: the axes' values given
  // beyond the rest are hints (an assembly mode is chosen by an approximate angle, not an
  // exact one).
  std::size_t others = 0;
  for (const auto& [q, v] : values) {
    if (cspace.quantities[std::size_t(q)].fixed)
      throw std::invalid_argument(option + ": " + cspace.quantities[std::size_t(q)].name +
                                  " is fixed (--fix): leave it out");
    others += chart.axis_of(q) < 0;
  }
  const EndProblem problem(chart, cspace, values,
                           chart.axes().size() - std::min(others, chart.axes().size()));
  if (problem.open().empty() && problem.target_count() == 0) {
    if (!chart.on_cspace(problem.point({})))
      throw std::invalid_argument(option +
                                  ": no configuration has these values (a quantity they fix "
                                  "leaves its range there: a joint limit)");
    return problem.point({});
  }
  if (problem.target_count() < problem.open().size())
    throw std::invalid_argument(option + " does not fix a configuration: give " +
                                std::to_string(problem.open().size() - problem.target_count()) +
                                " more value(s), e.g. of " + names(cspace, problem) +
                                " (the C-space is a graph over its free quantities)");
  std::vector<std::vector<double>> found;
  if (problem.open().empty()) {
    if (newton(problem, {})) found.emplace_back();
  } else {
    for (const std::vector<double>& start : starts(problem)) {
      const std::optional<std::vector<double>> x = newton(problem, start);
      if (!x) continue;
      if (std::none_of(found.begin(), found.end(),
                       [&](const std::vector<double>& f) { return same(problem, f, *x); }))
        found.push_back(*x);
    }
  }
  if (found.empty())
    throw std::invalid_argument(option + ": no configuration has these values" +
                                (problem.open().empty() ? std::string(" (the free quantities "
                                                                      "given fix the others)")
                                                        : ""));
  // With hints, the solution nearest them, unless another is as near.
  if (found.size() > 1 && problem.hinted()) {
    std::sort(found.begin(), found.end(), [&](const auto& a, const auto& b) {
      return from_hints(problem, a) < from_hints(problem, b);
    });
    if (from_hints(problem, found[1]) - from_hints(problem, found[0]) > kSame) found.resize(1);
  }
  if (found.size() > 1) {
    std::ostringstream text;
    text.precision(8);
    text << option << ": " << found.size()
         << " configurations have these values; give also a value of " << names(cspace, problem)
         << " to choose one:";
    for (std::size_t f = 0; f < found.size() && f < 8; ++f) {
      text << (f == 0 ? " " : " | ");
      for (std::size_t k = 0; k < found[f].size(); ++k)
        text << (k == 0 ? "" : ", ")
             << cspace.quantities[std::size_t(problem.axis(k).quantity)].name << "=" << found[f][k];
    }
    throw std::invalid_argument(text.str());
  }
  return problem.point(found.front());
}

}  // namespace singc::detail
