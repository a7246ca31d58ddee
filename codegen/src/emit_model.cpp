// Emits NAME_model.cpp: the static tables of every system and its kernels (linear data,
// evaluation, Jacobian, interval evaluation), each statement commented with its equation.
#include "emit_model.hpp"

#include <sstream>

#include "c_expression.hpp"

namespace singc {
namespace {

/// Wraps a C expression in parentheses unless it is already atomic (a number, a name, x[i], a
/// call or a parenthesised group) so that a leading minus sign cannot change its meaning.
std::string grouped(const std::string& e) {
  int depth = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    const char c = e[i];
    if (c == '(' || c == '[') ++depth;
    if (c == ')' || c == ']') --depth;
    if (depth == 0 && i > 0 && (c == '+' || c == '-' || c == '*' || c == '/') && e[i - 1] != 'e' &&
        e[i - 1] != 'E')
      return "(" + e + ")";
  }
  return e;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// Emits the kernels and tables of one system. `prefix` names its symbols (e.g. "cspace_").
class SystemEmitter {
 public:
  SystemEmitter(const ir::Mechanism& m, const ir::QuadraticSystem& s, std::ostream& out)
      : s_(s), names_(m, s), o_(out), prefix_(s.name + "_") {}

  void emit() {
    o_ << "// ---- system " << s_.name << ": " << s_.description << "\n\n";
    emit_tables();
    emit_linear_data();
    emit_evaluate(false);
    emit_evaluate(true);
    emit_jacobian();
  }

 private:
  int n() const { return int(s_.variables.size()); }
  int rows() const { return int(s_.equations.size() + s_.inequalities.size()); }
  const ir::LinearRow& row(int i) const {
    return i < int(s_.equations.size()) ? s_.equations[i]
                                        : s_.inequalities[i - s_.equations.size()];
  }
  std::string var(int i) const { return "x[" + std::to_string(i) + "]"; }
  int entry_count() const {
    int count = 0;
    for (int i = 0; i < rows(); ++i) count += int(row(i).terms.size());
    return count;
  }
  const std::string& name(int i) const { return s_.variables[i].name; }

  std::string row_comment(int i) const {
    const bool equation = i < int(s_.equations.size());
    return "  // " + std::string(equation ? "e" : "i") +
           std::to_string(equation ? i : i - int(s_.equations.size())) + ", " + row(i).origin +
           "\n";
  }

  void emit_tables() {
    o_ << "constexpr singc::Variable " << prefix_ << "variables[] = {\n";
    for (int i = 0; i < n(); ++i) {
      const ir::Variable& v = s_.variables[i];
      const bool unit = has_own_bounds(v.kind);
      o_ << "    {" << quoted(v.name) << ", singc::VariableKind::" << name_of(v.kind) << ", "
         << v.quantity << ", " << (unit ? shortest_double(v.lo) : "0.0") << ", "
         << (unit ? shortest_double(v.hi) : "0.0") << ", " << v.row << "},  // x[" << i << "]\n";
    }
    o_ << "};\n\n";
    if (entry_count() > 0) {
      o_ << "// Non-zeros of the linear rows (row, variable), in the order linear_data fills "
            "them.\n";
      o_ << "constexpr singc::Entry " << prefix_ << "entries[] = {\n";
      for (int i = 0; i < rows(); ++i) {
        if (row(i).terms.empty()) continue;
        o_ << "   ";
        for (const auto& t : row(i).terms) o_ << " {" << i << ", " << t.variable << "},";
        o_ << "  // " << row(i).origin << "\n";
      }
      o_ << "};\n\n";
    }
    if (!s_.squares.empty()) {
      o_ << "constexpr singc::Square " << prefix_ << "squares[] = {\n";
      for (const Square& d : s_.squares)
        o_ << "    {" << d.y << ", " << d.x << "},  // " << name(d.y) << " = " << name(d.x) << " * "
           << name(d.x) << "\n";
      o_ << "};\n\n";
    }
    if (!s_.products.empty()) {
      o_ << "constexpr singc::Product " << prefix_ << "products[] = {\n";
      for (const Product& d : s_.products)
        o_ << "    {" << d.z << ", " << d.x << ", " << d.y << "},  // " << name(d.z) << " = "
           << name(d.x) << " * " << name(d.y) << "\n";
      o_ << "};\n\n";
    }
  }

  void emit_linear_data() {
    o_ << "void " << prefix_ << "linear_data([[maybe_unused]] const double* p,\n"
       << "    [[maybe_unused]] double epsilon, double* a, double* b) {\n";
    int entry = 0;
    for (int i = 0; i < rows(); ++i) {
      o_ << row_comment(i);
      for (const auto& t : row(i).terms)
        o_ << "  a[" << entry++ << "] = " << names_.print(t.coefficient) << ";  // "
           << name(t.variable) << "\n";
      o_ << "  b[" << i << "] = " << names_.print(row(i).rhs) << ";\n";
    }
    o_ << "}\n\n";
  }

  /// "2.0 * x[3] - x[5]": the linear part of a row over the kernel's x.
  std::string linear_part(const ir::LinearRow& r) const {
    std::string out;
    for (const auto& t : r.terms) {
      std::string c = names_.print(t.coefficient);
      bool negative = false;
      if (GiNaC::is_a<GiNaC::numeric>(t.coefficient.evalf()) && c[0] == '-') {
        negative = true;
        c.erase(0, 1);
      }
      // A coefficient that is a sum (2*cos(p[0]) - 20) multiplies as a whole.
      if (GiNaC::is_a<GiNaC::add>(t.coefficient)) c = "(" + c + ")";
      const std::string term = (c == "1.0" ? "" : c + " * ") + var(t.variable);
      if (out.empty()) {
        out = (negative ? "-" : "") + term;
      } else {
        out += (negative ? " - " : " + ") + term;
      }
    }
    return out.empty() ? "0.0" : out;
  }

  void emit_evaluate(bool interval) {
    const std::string type = interval ? "singc::Interval" : "double";
    o_ << "void " << prefix_ << (interval ? "interval_evaluate" : "evaluate") << "(const " << type
       << "* x,\n    [[maybe_unused]] const double* p, " << type << "* r) {\n";
    int residual = 0;
    for (int i = 0; i < int(s_.equations.size()); ++i) {
      o_ << row_comment(i);
      const std::string rhs = names_.print(s_.equations[i].rhs);
      o_ << "  r[" << residual++ << "] = " << linear_part(s_.equations[i]) << " - "
         << (interval ? "singc::Interval(" + rhs + ")" : grouped(rhs)) << ";\n";
    }
    for (const Square& d : s_.squares) {
      o_ << "  // " << name(d.y) << " = " << name(d.x) << " * " << name(d.x) << "\n";
      o_ << "  r[" << residual++ << "] = " << var(d.y) << " - "
         << (interval ? "singc::sqr(" + var(d.x) + ")" : var(d.x) + " * " + var(d.x)) << ";\n";
    }
    for (const Product& d : s_.products) {
      o_ << "  // " << name(d.z) << " = " << name(d.x) << " * " << name(d.y) << "\n";
      o_ << "  r[" << residual++ << "] = " << var(d.z) << " - " << var(d.x) << " * " << var(d.y)
         << ";\n";
    }
    o_ << "}\n\n";
  }

  void emit_jacobian() {
    o_ << "void " << prefix_ << "jacobian([[maybe_unused]] const double* x,\n"
       << "    [[maybe_unused]] const double* p, double* J) {\n";
    o_ << "  constexpr int n = " << n() << ";\n";
    o_ << "  std::fill(J, J + " << (s_.equations.size() + s_.squares.size() + s_.products.size())
       << " * n, 0.0);\n";
    int residual = 0;
    for (int i = 0; i < int(s_.equations.size()); ++i, ++residual) {
      o_ << row_comment(i);
      for (const auto& t : s_.equations[i].terms)
        o_ << "  J[" << residual << " * n + " << t.variable << "] = " << names_.print(t.coefficient)
           << ";\n";
    }
    for (const Square& d : s_.squares) {
      o_ << "  // " << name(d.y) << " = " << name(d.x) << " * " << name(d.x) << "\n";
      o_ << "  J[" << residual << " * n + " << d.y << "] = 1.0;\n";
      o_ << "  J[" << residual << " * n + " << d.x << "] = -2.0 * " << var(d.x) << ";\n";
      ++residual;
    }
    for (const Product& d : s_.products) {
      o_ << "  // " << name(d.z) << " = " << name(d.x) << " * " << name(d.y) << "\n";
      o_ << "  J[" << residual << " * n + " << d.z << "] = 1.0;\n";
      o_ << "  J[" << residual << " * n + " << d.x << "] = -" << var(d.y) << ";\n";
      o_ << "  J[" << residual << " * n + " << d.y << "] = -" << var(d.x) << ";\n";
      ++residual;
    }
    o_ << "}\n\n";
  }

  const ir::QuadraticSystem& s_;
  CNames names_;
  std::ostream& o_;
  std::string prefix_;
};

void emit_mechanism_tables(const ir::Mechanism& m, std::ostream& o) {
  const CNames names(m);
  o << "// ---- the mechanism: parameters, quantities and their ranges\n\n";
  if (!m.parameters.empty()) {
    o << "constexpr const char* parameter_names[] = {";
    for (std::size_t i = 0; i < m.parameters.size(); ++i)
      o << (i ? ", " : "") << quoted(m.parameters[i].name);
    o << "};\nconstexpr double parameter_defaults[] = {";
    for (std::size_t i = 0; i < m.parameters.size(); ++i)
      o << (i ? ", " : "") << shortest_double(m.parameters[i].default_value);
    o << "};\n\n";
  }
  o << "constexpr singc::Quantity quantities[] = {\n";
  for (const auto& q : m.quantities)
    o << "    {" << quoted(q.name) << ", singc::QuantityKind::" << name_of(q.kind)
      << ", singc::Role::" << name_of(q.role) << "},  // line " << q.location.line << "\n";
  o << "};\n\n";
  o << "void ranges([[maybe_unused]] const double* p, double* lo, double* hi) {\n";
  for (std::size_t i = 0; i < m.quantities.size(); ++i) {
    const auto& q = m.quantities[i];
    o << "  lo[" << i << "] = " << names.print(q.lo) << ";  // " << q.name << "\n";
    o << "  hi[" << i << "] = " << names.print(q.hi) << ";\n";
  }
  o << "}\n\n";
}

void emit_system_table(const ir::QuadraticSystem& s, std::ostream& o) {
  const std::string p = s.name + "_";
  const auto entries = [&] {
    std::size_t count = 0;
    for (const auto& r : s.equations) count += r.terms.size();
    for (const auto& r : s.inequalities) count += r.terms.size();
    return count;
  }();
  o << "    {" << quoted(s.name) << ",\n     " << quoted(s.description) << ",\n     "
    << s.variables.size() << ", " << p << "variables, " << s.equations.size() << ", "
    << s.inequalities.size() << ", " << entries << ", "
    << (entries == 0 ? "nullptr" : p + "entries") << ", " << s.squares.size() << ", "
    << (s.squares.empty() ? "nullptr" : p + "squares") << ", " << s.products.size() << ", "
    << (s.products.empty() ? "nullptr" : p + "products") << ",\n     " << p << "linear_data, " << p
    << "evaluate, " << p << "jacobian, " << p << "interval_evaluate, " << s.alternatives.size()
    << ", " << (s.alternatives.empty() ? "nullptr" : p + "alternatives") << "},\n";
}

/// The names of the systems whose solutions are also a set's (ir::QuadraticSystem::alternatives).
void emit_alternatives(const ir::QuadraticSystem& s, std::ostream& o) {
  if (s.alternatives.empty()) return;
  o << "// The set " << s.name << " is the union of its system's solutions and these systems'.\n"
    << "const char* const " << s.name << "_alternatives[] = {";
  for (std::size_t k = 0; k < s.alternatives.size(); ++k)
    o << (k == 0 ? "" : ", ") << quoted(s.alternatives[k]);
  o << "};\n\n";
}

}  // namespace

std::string model_namespace(const ir::Mechanism& m) {
  return m.name + "_mechanism";
}

std::string emit_model_header(const ir::Mechanism& m) {
  std::ostringstream o;
  o << "// Generated by singc from " << m.file << ": the model of mechanism " << m.name
    << ".\n// Link with singc::solver (an executable) or singc::runtime; pass model() to "
       "singc::solver_main.\n"
    << "#pragma once\n\n#include <singc/model.hpp>\n\nnamespace " << model_namespace(m)
    << " {\n\n/// The tables and kernels of every system of " << m.name
    << ".\nconst singc::Model& model();\n\n}  // namespace " << model_namespace(m) << "\n";
  return o.str();
}

std::string emit_model_source(const ir::Mechanism& m) {
  std::ostringstream o;
  o << "// Generated by singc from " << m.file << ": tables and kernels of mechanism " << m.name
    << ",\n// one block per system. Each statement is commented with the equation it comes from.\n"
    << "#include \"" << m.name << "_model.hpp\"\n\n#include <algorithm>\n#include <cmath>\n\n"
    << "namespace " << model_namespace(m) << " {\nnamespace {\n\n";
  emit_mechanism_tables(m, o);
  for (const auto& s : m.systems) SystemEmitter(m, s, o).emit();
  for (const auto& s : m.systems) emit_alternatives(s, o);
  o << "const singc::SystemModel systems[] = {\n";
  for (const auto& s : m.systems) emit_system_table(s, o);
  o << "};\n\n}  // namespace\n\nconst singc::Model& model() {\n"
    << "  static const singc::Model mechanism{" << quoted(m.name) << ",\n      "
    << m.parameters.size() << ", "
    << (m.parameters.empty() ? "nullptr, nullptr" : "parameter_names, parameter_defaults")
    << ",\n      " << m.quantities.size() << ", quantities, ranges, " << m.systems.size()
    << ", systems,\n      " << (m.absent_sets.empty() ? "nullptr" : quoted(m.absent_sets)) << ", "
    << (m.aspect_boundary.empty() ? "nullptr" : quoted(m.aspect_boundary)) << ",\n      "
    << (m.absent_workspace.empty() ? "nullptr" : quoted(m.absent_workspace))
    << "};\n  return mechanism;\n}\n\n}  // namespace " << model_namespace(m) << "\n";
  return o.str();
}

}  // namespace singc
