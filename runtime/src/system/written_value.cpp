// read_number and the `deg` suffix of --fix values (written_value.hpp).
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

FixText split_degrees(std::string_view text) {
  if (text.size() > 3 && text.ends_with("deg")) return {text.substr(0, text.size() - 3), true};
  return {text, false};
}

double radians_from_degrees(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

}  // namespace singc
