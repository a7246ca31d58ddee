// The paper's palette and the most-specific-type rule for boxes of `all`.
#include "colors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "result.hpp"

namespace singplot {
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

const Rgb kGrey{0.6, 0.6, 0.6};

}  // namespace

Rgb parse_rgb(const std::string& text) {
  bool ok = text.size() == 7 && text[0] == '#';
  for (std::size_t i = 1; ok && i < 7; ++i) ok = hex_digit(text[i]) >= 0;
  if (!ok) throw InputError("'" + text + "' is not a colour of the form #rrggbb");
  auto channel = [&](std::size_t i) {
    return (16 * hex_digit(text[i]) + hex_digit(text[i + 1])) / 255.0;
  };
  return {channel(1), channel(3), channel(5)};
}

std::string hex_rgb(const Rgb& c) {
  auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return text;
}

std::string escape_markup(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

const std::vector<std::string>& known_types() {
  // workspace last, so that the numbers of the others (VTK's type codes) stay as they were; no
  // box is of it and of another type.
  static const std::vector<std::string> types = {
      "cspace", "forward", "inverse", "IO", "RI", "II", "RO", "RPM", "IIM", "workspace"};
  return types;
}

int type_rank(const std::string& type) {
  const auto& types = known_types();
  const auto it = std::find(types.begin(), types.end(), type);
  return it == types.end() ? -1 : static_cast<int>(it - types.begin());
}

std::string deciding_type(const std::vector<std::string>& types) {
  if (types.empty()) return "";
  std::string best = types.front();
  for (const std::string& t : types)
    if (type_rank(t) > type_rank(best)) best = t;
  return best;
}

Palette::Palette()
    : colors_{{"cspace", {0.12, 0.35, 0.85}},
              {"workspace", {0.45, 0.2, 0.6}},
              {"forward", kGrey},
              {"inverse", kGrey},
              {"RI", {0.13, 0.63, 0.22}},
              {"IO", {0.13, 0.63, 0.22}},
              {"RO", {0.85, 0.1, 0.1}},
              {"II", {0.85, 0.1, 0.1}},
              {"RPM", {1.0, 0.55, 0.0}},
              {"IIM", {0, 0, 0}}} {}

void Palette::override_with(const std::string& spec) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--color expects TYPE=#rrggbb, got '" + spec + "'");
  colors_[spec.substr(0, eq)] = parse_rgb(spec.substr(eq + 1));
}

Rgb Palette::color(const std::string& type) const {
  const auto it = colors_.find(type);
  if (it != colors_.end()) return it->second;
  // The pieces of --color-by component, in the ten colours of matplotlib's "tab10".
  static const Rgb cycle[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17},
                              {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                              {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}, {0.74, 0.74, 0.13},
                              {0.09, 0.75, 0.81}};
  for (const std::string prefix : {"component ", "aspect "}) {
    if (!type.starts_with(prefix)) continue;
    try {
      return cycle[std::stoul(type.substr(prefix.size())) % std::size(cycle)];
    } catch (const std::exception&) {
      break;
    }
  }
  return kGrey;
}

}  // namespace singplot
