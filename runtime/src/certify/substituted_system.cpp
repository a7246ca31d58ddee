// A quadratic system with its squares substituted (substituted_system.hpp).
#include "certify/substituted_system.hpp"

#include <algorithm>
#include <stdexcept>

namespace singc::detail {

SubstitutedSystem::SubstitutedSystem(const QuadraticSystem& s)
    : s_(s),
      position_(s.variables.size(), -1),
      square_of_(s.variables.size(), -1),
      own_support_(s.variables.size()) {
  std::vector<int> defining(s.variables.size(), -1);  // the square that defines a variable
  for (std::size_t q = 0; q < s.squares.size(); ++q) defining[std::size_t(s.squares[q].y)] = int(q);
  for (std::size_t v = 0; v < s.variables.size(); ++v) {
    if (defining[v] >= 0) continue;
    position_[v] = int(kept_.size());
    own_support_[v] = {int(kept_.size())};
    kept_.push_back(int(v));
  }
  // 0: not visited, 1: on the path, 2: ordered.
  std::vector<int> state(s.variables.size(), 0);
  for (const Square& q : s.squares) order(q.y, state);
}

void SubstitutedSystem::order(int v, std::vector<int>& state) {
  if (position_[std::size_t(v)] >= 0 || state[std::size_t(v)] == 2) return;
  if (state[std::size_t(v)] == 1) throw std::invalid_argument("cyclic squares");
  state[std::size_t(v)] = 1;
  const auto q = std::find_if(s_.squares.begin(), s_.squares.end(),
                              [v](const Square& square) { return square.y == v; });
  order(q->x, state);
  Substitution sub{v, q->x, support_of(q->x), store_size_};
  store_size_ += sub.support.size();
  square_of_[std::size_t(v)] = int(substitutions_.size());
  substitutions_.push_back(std::move(sub));
  state[std::size_t(v)] = 2;
}

const std::vector<int>& SubstitutedSystem::support_of(int v) const {
  const int q = square_of_[std::size_t(v)];
  return q < 0 ? own_support_[std::size_t(v)] : substitutions_[std::size_t(q)].support;
}

const Product* SubstitutedSystem::product_of(std::size_t r) const {
  return r < s_.equations.size() ? nullptr : &s_.products[r - s_.equations.size()];
}

Box SubstitutedSystem::values(Box box) const {
  for (const Substitution& sub : substitutions_)
    box[std::size_t(sub.y)] = sqr(box[std::size_t(sub.x)]);
  return box;
}

std::vector<Interval> SubstitutedSystem::residuals(const Box& values) const {
  std::vector<Interval> r;
  r.reserve(rows());
  for (const LinearRow& row : s_.equations) {
    Interval sum{-row.rhs, -row.rhs};
    for (const LinearTerm& t : row.terms)
      sum += Interval(t.coefficient) * values[std::size_t(t.column)];
    r.push_back(sum);
  }
  for (const Product& p : s_.products)
    r.push_back(values[std::size_t(p.z)] - values[std::size_t(p.x)] * values[std::size_t(p.y)]);
  return r;
}

void SubstitutedSystem::add_gradient(int v, Interval factor, const std::vector<Interval>& store,
                                     Interval* into) const {
  const int q = square_of_[std::size_t(v)];
  if (q < 0) {
    into[std::size_t(position_[std::size_t(v)])] += factor;
    return;
  }
  const Substitution& sub = substitutions_[std::size_t(q)];
  for (std::size_t k = 0; k < sub.support.size(); ++k)
    into[std::size_t(sub.support[k])] += factor * store[sub.offset + k];
}

std::vector<Interval> SubstitutedSystem::jacobian(const Box& values) const {
  return linear_factors(values, values);
}

std::vector<Interval> SubstitutedSystem::slopes(const Box& values, const Box& centre_values) const {
  return linear_factors(values, centre_values);
}

std::vector<Interval> SubstitutedSystem::linear_factors(const Box& values, const Box& other) const {
  const std::size_t n = kept_.size();
  // The squares' factors, in dependency order: x^2 - x'^2 = (x + x') (x - x'), kept by support
  // position; with other = values, d(x^2) = 2x dx.
  std::vector<Interval> store(store_size_, Interval(0.0));
  std::vector<Interval> dense(n, Interval(0.0));
  for (const Substitution& sub : substitutions_) {
    std::fill(dense.begin(), dense.end(), Interval(0.0));
    add_gradient(sub.x, values[std::size_t(sub.x)] + other[std::size_t(sub.x)], store,
                 dense.data());
    for (std::size_t k = 0; k < sub.support.size(); ++k)
      store[sub.offset + k] = dense[std::size_t(sub.support[k])];
  }
  std::vector<Interval> J(rows() * n, Interval(0.0));
  std::size_t r = 0;
  for (const LinearRow& row : s_.equations) {
    for (const LinearTerm& t : row.terms)
      add_gradient(t.column, Interval(t.coefficient), store, &J[r * n]);
    ++r;
  }
  // x y - x' y' = y' (x - x') + x (y - y').
  for (const Product& p : s_.products) {
    add_gradient(p.z, Interval(1.0), store, &J[r * n]);
    add_gradient(p.x, -other[std::size_t(p.y)], store, &J[r * n]);
    add_gradient(p.y, -values[std::size_t(p.x)], store, &J[r * n]);
    ++r;
  }
  return J;
}

}  // namespace singc::detail
