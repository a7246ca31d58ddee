// Numbers as a user writes them on a command line, shared by the solvers' options and by
// singc's --fix, so that both read `--fix NAME=V` alike.
#pragma once

#include <optional>
#include <string_view>

namespace singc {

/// A finite number (what std::from_chars reads, plus a leading '+'), else nullopt.
std::optional<double> read_number(std::string_view text);

/// The value of `--fix NAME=V`: V without its `deg` suffix, and whether it had one.
struct FixText {
  std::string_view number;
  bool degrees = false;
};
FixText split_degrees(std::string_view text);

/// degrees * pi / 180.
double radians_from_degrees(double degrees);

}  // namespace singc
