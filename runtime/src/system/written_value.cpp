// Numbers as written on a command line: read_number, and the values of --fix (written_value.hpp).
#include <singc/written_value.hpp>

#include <charconv>
#include <cmath>
#include <numbers>

namespace singc {

std::optional<double> read_number(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

FixedValue read_fixed_value(std::string_view text) {
  FixedValue out;
  out.degrees = text.size() > 3 && text.ends_with("deg");
  out.number = out.degrees ? text.substr(0, text.size() - 3) : text;
  if (const std::optional<double> number = read_number(out.number))
    out.value = out.degrees ? *number * std::numbers::pi / 180.0 : *number;
  return out;
}

}  // namespace singc
