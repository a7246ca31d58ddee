// Identifiers of the .sym language (see names.hpp).
#include "text/names.hpp"

#include <cctype>
#include <set>

namespace singc {

bool is_reserved(const std::string& name) {
  static const std::set<std::string> reserved = {
      "pi",        "cos",        "sin",       "tan",    "sqrt",       "exp",       "log",
      "asin",      "acos",       "atan",      "in",     "deg",        "mechanism", "parameter",
      "angle",     "coordinate", "input",     "output", "constraint", "ground",    "link",
      "revolute",  "prismatic",  "vector",    "matrix", "singular",   "dot",       "cross",
      "rows",      "columns",    "transpose", "Rx",     "Ry",         "Rz",        "cylindrical",
      "universal", "spherical",  "free"};
  return reserved.count(name) > 0;
}

bool is_c_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

std::string identifier_characters(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) || static_cast<unsigned char>(c) >= 0x80)
      c = '_';
  return out;
}

namespace {

bool usable(const std::string& name) {
  return is_c_identifier(name) && !is_reserved(name);
}

/// The name with each character an identifier cannot hold made '_'.
std::string spelled_as_identifier(const std::string& name) {
  std::string out = identifier_characters(name);
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "_" + out;
  if (is_reserved(out)) out += "_";
  return out;
}

}  // namespace

IdentifierMap::IdentifierMap(const std::vector<std::string>& names) {
  std::set<std::string> taken;
  for (const std::string& name : names)
    if (usable(name)) {
      identifier_[name] = name;
      taken.insert(name);
    }
  for (const std::string& name : names) {
    if (identifier_.count(name)) continue;
    const std::string base = spelled_as_identifier(name);
    std::string candidate = base;
    for (int k = 2; taken.count(candidate); ++k) candidate = base + "_" + std::to_string(k);
    identifier_[name] = candidate;
    taken.insert(candidate);
  }
}

}  // namespace singc
