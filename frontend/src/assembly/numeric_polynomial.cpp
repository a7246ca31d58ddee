// Numeric polynomials (see numeric_polynomial.hpp).
#include "assembly/numeric_polynomial.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

namespace singc {

NumericPolynomial::NumericPolynomial(const GiNaC::ex& polynomial, const ir::Mechanism& m) {
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> index;
  for (std::size_t i = 0; i < m.configuration.size(); ++i)
    index[m.configuration[i].symbol] = int(i);
  GiNaC::exmap defaults;
  for (const auto& p : m.parameters) defaults[p.symbol] = p.default_value;
  const GiNaC::ex expanded = polynomial.expand();
  auto add_term = [&](const GiNaC::ex& term) {
    Term t{1.0, {}};
    GiNaC::ex coefficient = 1;
    const bool product = GiNaC::is_a<GiNaC::mul>(term);
    for (std::size_t i = 0; i < (product ? term.nops() : 1); ++i) {
      const GiNaC::ex factor = product ? term.op(i) : term;
      GiNaC::ex base = factor;
      int exponent = 1;
      if (GiNaC::is_a<GiNaC::power>(factor) && GiNaC::is_a<GiNaC::numeric>(factor.op(1)) &&
          GiNaC::ex_to<GiNaC::numeric>(factor.op(1)).is_pos_integer()) {
        base = factor.op(0);
        exponent = GiNaC::ex_to<GiNaC::numeric>(factor.op(1)).to_int();
      }
      if (const auto it = index.find(base); it != index.end()) {
        t.powers.push_back({it->second, exponent});
      } else {
        coefficient *= factor;
      }
    }
    const GiNaC::ex value = coefficient.subs(defaults).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(value))
      throw std::logic_error("internal error: a term of a polynomial is not a number");
    t.coefficient = GiNaC::ex_to<GiNaC::numeric>(value).to_double();
    terms_.push_back(std::move(t));
  };
  if (GiNaC::is_a<GiNaC::add>(expanded)) {
    for (std::size_t i = 0; i < expanded.nops(); ++i) add_term(expanded.op(i));
  } else if (!expanded.is_zero()) {
    add_term(expanded);
  }
}

double NumericPolynomial::operator()(const std::vector<double>& x) const {
  double sum = 0;
  for (const Term& t : terms_) {
    double p = t.coefficient;
    for (const auto& [v, e] : t.powers) p *= e == 1 ? x[v] : std::pow(x[v], e);
    sum += p;
  }
  return sum;
}

void NumericPolynomial::add_gradient(const std::vector<double>& x, double scale,
                                     double* gradient) const {
  for (const Term& t : terms_)
    for (std::size_t k = 0; k < t.powers.size(); ++k) {
      double p = scale * t.coefficient * t.powers[k].second;
      for (std::size_t i = 0; i < t.powers.size(); ++i) {
        const auto& [v, e] = t.powers[i];
        const int power = i == k ? e - 1 : e;
        p *= power == 1 ? x[v] : std::pow(x[v], power);
      }
      gradient[t.powers[k].first] += p;
    }
}

}  // namespace singc
