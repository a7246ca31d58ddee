// A small printer over GiNaC's expression tree (numbers, symbols, constants, sums, products,
// powers, functions) with canonical operand order; see expression_text.hpp.
#include <singc/expression_text.hpp>

#include <algorithm>
#include <charconv>
#include <sstream>
#include <vector>

namespace singc {
namespace {

using GiNaC::ex;

class Printer {
 public:
  explicit Printer(TextStyle style) : style_(style) {}

  std::string print(const ex& e) const {
    if (GiNaC::is_a<GiNaC::numeric>(e)) return number(GiNaC::ex_to<GiNaC::numeric>(e));
    if (GiNaC::is_a<GiNaC::add>(e)) return sum(e);
    if (GiNaC::is_a<GiNaC::mul>(e)) return product(e);
    if (GiNaC::is_a<GiNaC::power>(e)) return power(e.op(0), e.op(1));
    if (GiNaC::is_a<GiNaC::function>(e)) return function(e);
    if (GiNaC::is_a<GiNaC::constant>(e) && style_ == TextStyle::cpp)
      return number(GiNaC::ex_to<GiNaC::numeric>(e.evalf()));
    std::ostringstream s;  // symbols and constants
    s << e;
    return s.str();
  }

 private:
  bool cpp() const { return style_ == TextStyle::cpp; }

  std::string number(const GiNaC::numeric& n) const {
    // A fraction of long numbers (a URDF's rotations made exact) reads better as a decimal.
    if (!cpp() && n.denom() <= GiNaC::numeric(1000000000)) {
      std::ostringstream s;
      s << n;
      return s.str();
    }
    return shortest_double(n.to_double());
  }

  static bool negative_number(const ex& e) {
    return GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_negative();
  }

  /// Terms sorted by their text without sign, the constant last: "a*x - b + 2".
  std::string sum(const ex& e) const {
    std::vector<std::pair<std::string, bool>> terms;  // text without sign, negative?
    std::string constant;
    bool constant_negative = false;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const ex term = e.op(i);
      if (GiNaC::is_a<GiNaC::numeric>(term)) {
        constant_negative = negative_number(term);
        constant = print(constant_negative ? ex(-term) : term);
        continue;
      }
      std::string text = print(term);
      const bool negative = !text.empty() && text[0] == '-';
      terms.emplace_back(negative ? text.substr(1) : text, negative);
    }
    std::sort(terms.begin(), terms.end());
    if (!constant.empty()) terms.emplace_back(constant, constant_negative);
    std::string out;
    for (const auto& [text, negative] : terms) {
      if (out.empty()) {
        out = (negative ? "-" : "") + text;
      } else {
        out += (negative ? " - " : " + ") + text;
      }
    }
    return out;
  }

  /// Number first, then the other factors sorted; negative powers below a fraction bar.
  std::string product(const ex& e) const {
    GiNaC::numeric coefficient = 1;
    std::vector<std::string> above, below;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const ex f = e.op(i);
      if (GiNaC::is_a<GiNaC::numeric>(f)) {
        coefficient *= GiNaC::ex_to<GiNaC::numeric>(f);
      } else if (GiNaC::is_a<GiNaC::power>(f) && negative_number(f.op(1))) {
        below.push_back(factor(GiNaC::pow(f.op(0), -f.op(1))));
      } else {
        above.push_back(factor(f));
      }
    }
    std::sort(above.begin(), above.end());
    std::sort(below.begin(), below.end());
    const bool negative = coefficient.is_negative();
    if (negative) coefficient = -coefficient;
    std::string out;
    if (coefficient != 1 || above.empty()) out = number(coefficient);
    for (const auto& f : above) out += (out.empty() ? "" : "*") + f;
    for (const auto& f : below) out += "/" + f;
    return (negative ? "-" : "") + out;
  }

  /// A factor of a product: sums in parentheses.
  std::string factor(const ex& f) const {
    const std::string text = print(f);
    return GiNaC::is_a<GiNaC::add>(f) || negative_number(f) ? "(" + text + ")" : text;
  }

  std::string power(const ex& base, const ex& exponent) const {
    const bool numeric = GiNaC::is_a<GiNaC::numeric>(exponent);
    const GiNaC::numeric n = numeric ? GiNaC::ex_to<GiNaC::numeric>(exponent) : GiNaC::numeric(0);
    if (numeric && n == GiNaC::numeric(1, 2))
      return (cpp() ? "std::sqrt(" : "sqrt(") + print(base) + ")";
    if (numeric && n.is_negative())
      return (cpp() ? "1.0/" : "1/") + grouped(GiNaC::pow(base, -exponent));
    if (cpp()) {
      if (numeric && n.is_pos_integer() && n <= 4) {
        std::string out = grouped(base);
        for (int k = 1; k < n.to_int(); ++k) out += "*" + grouped(base);
        return "(" + out + ")";
      }
      return "std::pow(" + print(base) + ", " + print(exponent) + ")";
    }
    return grouped(base) + "^" +
           (numeric && n.is_pos_integer() ? print(exponent) : "(" + print(exponent) + ")");
  }

  /// An operand of ^ or of a fraction bar: anything but a symbol or a function in parentheses.
  std::string grouped(const ex& e) const {
    const std::string text = print(e);
    const bool atomic = GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::function>(e) ||
                        GiNaC::is_a<GiNaC::constant>(e) ||
                        (GiNaC::is_a<GiNaC::numeric>(e) && !negative_number(e) &&
                         GiNaC::ex_to<GiNaC::numeric>(e).is_integer());
    return atomic ? text : "(" + text + ")";
  }

  std::string function(const ex& e) const {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    std::string out = (cpp() ? "std::" : "") + name + "(";
    for (std::size_t i = 0; i < e.nops(); ++i) out += (i ? ", " : "") + print(e.op(i));
    return out + ")";
  }

  TextStyle style_;
};

}  // namespace

std::string shortest_double(double v) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, result.ptr);
  // Keep it a floating literal so that integer division can never creep in.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string expression_text(const GiNaC::ex& e, TextStyle style) {
  return Printer(style).print(e);
}

}  // namespace singc
