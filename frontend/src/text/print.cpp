// The readable rendering of the IR (`singc --emit-equations`). Golden tests pin it down, so
// every list is printed in IR order and numbers with a fixed format.
#include <cstdio>
#include <sstream>

#include <singc/expression_text.hpp>
#include <singc/frontend.hpp>

namespace singc {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string text(const GiNaC::ex& e) {
  return expression_text(e, TextStyle::math);
}

std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

/// "2*x - 3/2*y" from sparse terms; parenthesised coefficients when they are sums.
std::string linear_sum(const ir::QuadraticSystem& system, const ir::LinearRow& row) {
  std::string out;
  for (const auto& term : row.terms) {
    const std::string& name = system.variables[term.variable].name;
    std::string c = text(term.coefficient);
    bool negative = false;
    if (GiNaC::is_a<GiNaC::numeric>(term.coefficient) &&
        GiNaC::ex_to<GiNaC::numeric>(term.coefficient).is_negative()) {
      negative = true;
      c = text(-term.coefficient);
    } else if (GiNaC::is_a<GiNaC::add>(term.coefficient)) {
      c = "(" + c + ")";
    }
    if (out.empty()) {
      out = negative ? "-" : "";
    } else {
      out += negative ? " - " : " + ";
    }
    out += (c == "1" ? "" : c + "*") + name;
  }
  return out.empty() ? "0" : out;
}

void print_header(std::ostream& o, const ir::Mechanism& m) {
  o << "mechanism " << m.name << "\n";
  if (!m.reading.empty()) {
    o << "\nread from " << m.read_from << "\n";
    for (const std::string& line : m.reading) o << "  " << line << "\n";
  }
  o << "\nparameters\n";
  if (m.parameters.empty()) o << "  (none)\n";
  for (const auto& p : m.parameters)
    o << "  " << padded(p.name, 10) << "= " << number(p.default_value) << "\n";
  o << "\nquantities\n";
  for (const auto& q : m.quantities)
    o << "  " << padded(q.name, 10) << padded(name_of(q.kind), 12) << padded(name_of(q.role), 9)
      << "[" << text(q.lo) << ", " << text(q.hi) << "]\n";
}

void print_singular_matrices(std::ostream& o, const ir::Mechanism& m) {
  for (const ir::SingularMatrix& M : m.singular) {
    o << "\nsingular matrix " << M.name << " (" << M.entries.rows() << " x " << M.entries.cols()
      << ", " << M.origin << ")\n";
    for (unsigned i = 0; i < M.entries.rows(); ++i) {
      o << "  row " << i + 1 << "\n   ";
      for (unsigned j = 0; j < M.entries.cols(); ++j) o << " [" << text(M.entries(i, j)) << "]";
      o << "\n";
    }
  }
}

/// How the legs were read (reduced to distances or kept), each reduced leg's range of
/// directions, and where a reduced leg is singular on its own.
void print_legs(std::ostream& o, const ir::Mechanism& m) {
  if (m.legs.empty()) return;
  o << "\nlegs\n";
  for (const ir::LegReading& leg : m.legs) o << "  " << leg.line << "\n";
  for (const ir::Constraint& c : m.inequalities)
    o << "  " << text(c.polynomial) << " >= 0  # " << c.origin << "\n";
  for (const ir::LegSingularity& leg : m.leg_singularities) {
    o << "  singular where";
    for (std::size_t k = 0; k < leg.polynomials.size(); ++k)
      o << (k == 0 ? " " : ", ") << text(leg.polynomials[k]) << " = 0";
    o << "  # " << leg.origin << " (forward, inverse, RPM, II and IO)\n";
  }
}

void print_velocity(std::ostream& o, const ir::Mechanism& m) {
  const ir::VelocityMatrix& L = m.velocity;
  if (L.columns.empty()) {
    o << "\nno velocity matrix: the file names no inputs and outputs\n";
    return;
  }
  o << "\nvelocity matrix L (" << L.entries.rows() << " x " << L.entries.cols()
    << "), columns: output";
  for (std::size_t j = 0; j < L.columns.size(); ++j) {
    if (int(j) == L.output_count) o << " | input";
    if (int(j) == L.output_count + L.input_count) o << " | passive";
    o << " " << L.columns[j].name;
  }
  o << "\n";
  for (unsigned i = 0; i < L.entries.rows(); ++i) {
    o << "  row " << i + 1 << " (" << L.row_origins[i] << ")\n   ";
    for (unsigned j = 0; j < L.entries.cols(); ++j) {
      if (int(j) == L.output_count || int(j) == L.output_count + L.input_count) o << " |";
      o << " [" << text(L.entries(i, j)) << "]";
    }
    o << "\n";
  }
}

void print_system(std::ostream& o, const ir::QuadraticSystem& s) {
  o << "\nsystem " << s.name << ": " << s.description << "\n  " << s.variables.size()
    << " variables, " << s.equations.size() << " equations, " << s.inequalities.size()
    << " inequalities, " << s.squares.size() << " squares, " << s.products.size() << " products\n";
  if (!s.alternatives.empty()) {
    o << "  the set is also every solution of";
    for (const std::string& name : s.alternatives) o << " " << name;
    o << "\n";
  }
  o << "  variables\n";
  for (std::size_t i = 0; i < s.variables.size(); ++i) {
    const ir::Variable& v = s.variables[i];
    o << "    " << padded("x" + std::to_string(i), 5) << padded(v.name, 18)
      << padded(name_of(v.kind), 11) << "[" << number(v.lo) << ", " << number(v.hi) << "]\n";
  }
  o << "  linear equations\n";
  for (std::size_t i = 0; i < s.equations.size(); ++i) {
    const std::string row = linear_sum(s, s.equations[i]) + " = " + text(s.equations[i].rhs);
    o << "    " << padded("e" + std::to_string(i), 5) << padded(row, 40) << "# "
      << s.equations[i].origin << "\n";
  }
  if (!s.inequalities.empty()) o << "  linear inequalities\n";
  for (std::size_t i = 0; i < s.inequalities.size(); ++i) {
    const std::string row = linear_sum(s, s.inequalities[i]) + " >= " + text(s.inequalities[i].rhs);
    o << "    " << padded("i" + std::to_string(i), 5) << padded(row, 40) << "# "
      << s.inequalities[i].origin << "\n";
  }
  o << "  definitions\n";
  for (const Square& d : s.squares)
    o << "    " << padded(s.variables[d.y].name, 18) << "= " << s.variables[d.x].name << " * "
      << s.variables[d.x].name << "\n";
  for (const Product& d : s.products)
    o << "    " << padded(s.variables[d.z].name, 18) << "= " << s.variables[d.x].name << " * "
      << s.variables[d.y].name << "\n";
}

}  // namespace

std::string print_equations(const ir::Mechanism& mechanism) {
  std::ostringstream o;
  print_header(o, mechanism);
  print_legs(o, mechanism);
  print_velocity(o, mechanism);
  print_singular_matrices(o, mechanism);
  for (const auto& system : mechanism.systems) print_system(o, system);
  return o.str();
}

}  // namespace singc
