// Errors in user input, with the place in the .sym (or URDF) file they refer to. The CLI catches
// them and prints "file:line:column: error: message" with exit code 2 ("file:line: error: ..."
// where the column is not known, as in a URDF file's elements).
#pragma once

#include <stdexcept>
#include <string>

namespace singc {

/// A place in a source file; line and column count from 1, and 0 is "not known".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

/// What the user wrote is wrong; `what()` is the one-line diagnostic.
class CompileError : public std::runtime_error {
 public:
  CompileError(SourceLocation location, const std::string& message)
      : std::runtime_error(prefix(location) + "error: " + message),
        location_(std::move(location)),
        message_(message) {}

  const SourceLocation& location() const { return location_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  static std::string prefix(const SourceLocation& at) {
    std::string p = at.file + ":";
    if (at.line > 0) p += std::to_string(at.line) + ":";
    if (at.line > 0 && at.column > 0) p += std::to_string(at.column) + ":";
    return p + " ";
  }

  SourceLocation location_;
  std::string message_;
};

}  // namespace singc
