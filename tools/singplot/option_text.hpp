// Option values as text, as singplot reads them: lists split at a separator, and numbers
// whose mistakes are InputErrors naming the option.
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "result.hpp"

namespace singplot {

/// The parts of `text` between `sep`s; a trailing `sep` gives a last empty part.
inline std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!text.empty() && text.back() == sep) parts.emplace_back();
  return parts;
}

/// A finite number, all of `text`; InputError "OPTION: 'TEXT' is not a number" otherwise.
inline double number(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw InputError(option + ": '" + text + "' is not a number");
  return v;
}

}  // namespace singplot
