// Exact decimals (decimal.hpp).
#include "text/decimal.hpp"

#include <cctype>
#include <charconv>
#include <string>

namespace singc {

std::optional<GiNaC::numeric> exact_decimal(std::string_view text, DecimalSyntax syntax) {
  std::size_t i = 0;
  bool negative = false;
  if (syntax == DecimalSyntax::attribute && i < text.size() && (text[i] == '+' || text[i] == '-'))
    negative = text[i++] == '-';
  std::string digits;
  long exponent = 0;
  const auto digit = [&](std::size_t k) {
    return k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]));
  };
  for (; digit(i); ++i) digits += text[i];
  if (i < text.size() && text[i] == '.')
    for (++i; digit(i); ++i) {
      digits += text[i];
      --exponent;
    }
  if (digits.empty()) return std::nullopt;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t start = i + 1;
    if (start < text.size() && text[start] == '+') ++start;  // from_chars takes '-' only
    long written = 0;
    const auto [end, error] =
        std::from_chars(text.data() + start, text.data() + text.size(), written);
    if (error != std::errc() || end == text.data() + start) return std::nullopt;
    if (syntax == DecimalSyntax::attribute && (written > 300 || written < -300))
      return std::nullopt;
    exponent += written;
    i = std::size_t(end - text.data());
  }
  if (i != text.size()) return std::nullopt;
  const std::size_t first = digits.find_first_not_of('0');
  if (first == std::string::npos) return GiNaC::numeric(0);
  // A nonzero value past a double's range (the lexer and the URDF's bound keep it within; this
  // keeps a pathological exponent from an integer of its size).
  const long magnitude = exponent + long(digits.size() - first);
  if (magnitude > 400 || magnitude < -400 - long(digits.size())) return std::nullopt;
  // Leading zeros and a long mantissa are fine for GiNaC's exact integers.
  const GiNaC::numeric mantissa(digits.c_str());
  const GiNaC::numeric value = mantissa * GiNaC::numeric(10).power(GiNaC::numeric(exponent));
  return negative ? -value : value;
}

}  // namespace singc
