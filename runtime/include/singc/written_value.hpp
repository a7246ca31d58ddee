// Numbers as a user writes them on a command line, shared by the solvers' options and by
// singc's --fix, so that both read `--fix NAME=V` alike.
#pragma once

#include <optional>
#include <string_view>

namespace singc {

/// A finite number (what std::from_chars reads, plus a leading '+'), else nullopt.
std::optional<double> read_number(std::string_view text);

/// A fixed quantity's value as written (`--fix NAME=V` of singc and of the solvers, Python's
/// `fix=`): a number, for an angle optionally with a `deg` suffix ("30deg"), then converted to
/// radians. Whether it is a number, and whether degrees fit the quantity (an angle's only),
/// are the caller's to say, in its own kind of error.
struct FixedValue {
  std::string_view number;      // the text without its `deg` suffix
  bool degrees = false;         // written with one
  std::optional<double> value;  // radians when in degrees; nullopt: not a number
};
FixedValue read_fixed_value(std::string_view text);

}  // namespace singc
