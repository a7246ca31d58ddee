// Expressions in the parameters and variables as C++, with the symbols renamed to the kernels'
// arrays; expression_text() keeps the text the same from run to run.
#include "c_expression.hpp"

#include <singc/expression_text.hpp>

namespace singc {

CNames::CNames(const ir::Mechanism& mechanism) {
  substitution_[mechanism.epsilon] = GiNaC::realsymbol("epsilon");
  for (std::size_t i = 0; i < mechanism.parameters.size(); ++i)
    substitution_[mechanism.parameters[i].symbol] =
        GiNaC::realsymbol("p[" + std::to_string(i) + "]");
}

CNames::CNames(const ir::Mechanism& mechanism, const ir::QuadraticSystem& system)
    : CNames(mechanism) {
  for (std::size_t i = 0; i < system.variables.size(); ++i)
    substitution_[system.variables[i].symbol] = GiNaC::realsymbol("x[" + std::to_string(i) + "]");
}

std::string CNames::print(const GiNaC::ex& e) const {
  const GiNaC::ex value = e.subs(substitution_).evalf();
  if (GiNaC::is_a<GiNaC::numeric>(value)) return shortest_double(to_double(value));
  return expression_text(value, TextStyle::cpp);
}

double to_double(const GiNaC::ex& e) {
  const GiNaC::ex v = e.evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::logic_error("internal error: not a number");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

}  // namespace singc
