// Monomials are vectors of (variable, exponent) sorted by variable; each distinct one of degree
// two or more gets exactly one auxiliary variable, shared by every row that uses it.
#include "systems/quadratic_form.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

namespace singc {
namespace {

using GiNaC::ex;
using Monomial = std::vector<std::pair<int, int>>;  // (variable, exponent), by variable

int degree(const Monomial& m) {
  int d = 0;
  for (const auto& [v, e] : m) d += e;
  return d;
}

class Reducer {
 public:
  Reducer(const std::string& name, const std::string& description,
          const std::vector<ir::Variable>& primary) {
    system_.name = name;
    system_.description = description;
    system_.variables = primary;
    for (std::size_t i = 0; i < primary.size(); ++i) index_of_[primary[i].symbol] = int(i);
  }

  void add(const PolynomialRow& row) {
    ir::LinearRow linear;
    linear.origin = row.origin;
    ex constant = 0;
    for (const auto& [monomial, coefficient] : collect(row.polynomial.expand())) {
      if (monomial.empty()) {
        constant += coefficient;
      } else {
        linear.terms.push_back({variable_for(monomial), coefficient});
      }
    }
    std::sort(linear.terms.begin(), linear.terms.end(),
              [](const auto& a, const auto& b) { return a.variable < b.variable; });
    linear.rhs = (-constant).expand();
    if (row.defines >= 0) system_.variables[row.defines].row = int(system_.equations.size());
    (row.inequality ? system_.inequalities : system_.equations).push_back(std::move(linear));
  }

  ir::QuadraticSystem take() { return std::move(system_); }

 private:
  /// Splits an expanded polynomial into coefficient (in parameters) per monomial.
  std::map<Monomial, ex> collect(const ex& polynomial) const {
    std::map<Monomial, ex> out;
    auto add_term = [&](const ex& term) {
      std::map<int, int> powers;
      ex coefficient = 1;
      const bool product = GiNaC::is_a<GiNaC::mul>(term);
      for (std::size_t i = 0; i < (product ? term.nops() : 1); ++i) {
        const ex factor = product ? term.op(i) : term;
        if (const auto [variable, exponent] = variable_power(factor); variable >= 0) {
          powers[variable] += exponent;
        } else {
          coefficient *= factor;
        }
      }
      const Monomial m(powers.begin(), powers.end());
      out[m] += coefficient;
    };
    if (GiNaC::is_a<GiNaC::add>(polynomial)) {
      for (std::size_t i = 0; i < polynomial.nops(); ++i) add_term(polynomial.op(i));
    } else {
      add_term(polynomial);
    }
    for (auto it = out.begin(); it != out.end();) {
      it->second = it->second.expand();
      it = it->second.is_zero() ? out.erase(it) : std::next(it);
    }
    return out;
  }

  /// (variable, exponent) when the factor is a variable or a whole power of one, else (-1, 0).
  std::pair<int, int> variable_power(const ex& factor) const {
    ex base = factor;
    int exponent = 1;
    if (GiNaC::is_a<GiNaC::power>(factor)) {
      base = factor.op(0);
      const ex e = factor.op(1);
      if (!GiNaC::is_a<GiNaC::numeric>(e) || !GiNaC::ex_to<GiNaC::numeric>(e).is_pos_integer()) {
        if (has_variable(base)) throw_not_polynomial(factor);
        return {-1, 0};
      }
      exponent = GiNaC::ex_to<GiNaC::numeric>(e).to_int();
    }
    if (const auto it = index_of_.find(base); it != index_of_.end()) return {it->second, exponent};
    if (has_variable(factor)) throw_not_polynomial(factor);
    return {-1, 0};
  }

  bool has_variable(const ex& e) const {
    for (const auto& [symbol, index] : index_of_)
      if (e.has(symbol)) return true;
    return false;
  }

  [[noreturn]] static void throw_not_polynomial(const ex& factor) {
    std::ostringstream s;
    s << "internal error: not a polynomial term: " << factor;
    throw std::logic_error(s.str());
  }

  /// The variable that stands for a monomial, creating its definition on first use.
  int variable_for(const Monomial& m) {
    if (degree(m) == 1) return m.front().first;
    if (const auto it = auxiliary_.find(m); it != auxiliary_.end()) return it->second;
    int result;
    if (all_even(m)) {
      Monomial half = m;
      for (auto& [v, e] : half) e /= 2;
      const int x = variable_for(half);
      result = new_variable(m, VariableKind::square);
      system_.squares.push_back({result, x});
    } else {
      // Peel off the highest variable with an odd exponent: x^2 y -> (x^2) * y.
      Monomial rest = m;
      auto odd = rest.end();
      for (auto it = rest.begin(); it != rest.end(); ++it)
        if (it->second % 2 == 1) odd = it;
      const int y = odd->first;
      if (--odd->second == 0) rest.erase(odd);
      const int x = variable_for(rest);
      result = new_variable(m, VariableKind::product);
      system_.products.push_back({result, x, y});
    }
    auxiliary_[m] = result;
    return result;
  }

  static bool all_even(const Monomial& m) {
    for (const auto& [v, e] : m)
      if (e % 2 != 0) return false;
    return true;
  }

  int new_variable(const Monomial& m, VariableKind kind) {
    std::string name;
    for (const auto& [v, e] : m) {
      if (!name.empty()) name += "*";
      name += system_.variables[v].name;
      if (e > 1) name += "^" + std::to_string(e);
    }
    system_.variables.push_back({name, kind, -1, GiNaC::realsymbol(name)});
    return int(system_.variables.size()) - 1;
  }

  ir::QuadraticSystem system_;
  std::map<ex, int, GiNaC::ex_is_less> index_of_;
  std::map<Monomial, int> auxiliary_;
};

}  // namespace

ir::QuadraticSystem reduce_to_quadratic(const std::string& name, const std::string& description,
                                        const std::vector<ir::Variable>& primary,
                                        const std::vector<PolynomialRow>& rows) {
  Reducer reducer(name, description, primary);
  for (const auto& row : rows) reducer.add(row);
  return reducer.take();
}

}  // namespace singc
