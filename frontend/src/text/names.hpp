// What may name a thing in a .sym file, shared by the resolver and the URDF reader: a URDF's
// names are made such names, since the IR's names go into .sym files, CSV columns and --fix.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace singc {

/// The words of the .sym language and its functions, which no declaration may take.
bool is_reserved(const std::string& name);

/// Letters, digits and '_', not starting with a digit.
bool is_c_identifier(const std::string& s);

/// The name with each byte that an identifier cannot hold (all but ASCII letters, digits and
/// '_') made '_'.
std::string identifier_characters(const std::string& name);

/// Gives each name of one namespace an identifier that is neither reserved nor another's:
/// a name that is one already keeps it, every other character of the rest becomes '_' (and a
/// leading digit gets a '_' before it), with "_2", "_3", ... after it where that is taken.
/// All the names are given first, so that a name keeps its spelling whatever order they come in.
class IdentifierMap {
 public:
  explicit IdentifierMap(const std::vector<std::string>& names);
  /// The identifier of one of the names given.
  const std::string& operator[](const std::string& name) const { return identifier_.at(name); }

 private:
  std::map<std::string, std::string> identifier_;
};

}  // namespace singc
