// The boxes of one solver result file (CSV or JSON, the README's "Output" format), as read
// by singplot: column names, and per box its types and one [lo, hi] per column.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace singplot {

/// Bad user input (a malformed file, an unknown axis, a bad option value): exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Interval {
  double lo = 0;
  double hi = 0;
};

struct ResultBox {
  std::vector<std::string> types;  // one set name, or the labels of an `all` box
  std::vector<Interval> sides;     // one per Result::columns entry
  int component = -1;              // with --components (and for aspects), else -1
};

struct Result {
  std::string file;                  // the path it was read from, for messages
  std::string mechanism;             // from JSON; empty for CSV
  std::string set;                   // from JSON, or inferred from the types column for CSV
  std::vector<std::string> columns;  // quantity names, in file order, without `types`
  /// Quantities a slice fixed, with their values: from JSON's "fixed"; CSV does not say.
  std::vector<std::pair<std::string, double>> fixed;
  std::vector<ResultBox> boxes;

  /// The index of column `name`, or -1.
  int column(const std::string& name) const;
};

/// A box of one of several results: the result's index in their list, the box's in it.
struct BoxRef {
  std::size_t result = 0, row = 0;
};

/// Reads a result file; JSON when its first non-blank character is `{`, CSV otherwise.
/// Throws InputError naming the file (and the line, for CSV) when it cannot be read or parsed.
Result read_result(const std::string& path);

/// The same from text already in memory; `path` only names it in messages.
Result parse_result(const std::string& text, const std::string& path);

}  // namespace singplot
