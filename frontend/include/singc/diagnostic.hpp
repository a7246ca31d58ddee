// Errors in user input, with the place in the .sym file they refer to. The CLI catches them and
// prints "file:line:column: error: message" with exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace singc {

/// A place in a source file; line and column count from 1.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

/// What the user wrote is wrong; `what()` is the one-line diagnostic.
class CompileError : public std::runtime_error {
 public:
  CompileError(SourceLocation location, const std::string& message)
      : std::runtime_error(location.file + ":" + std::to_string(location.line) + ":" +
                           std::to_string(location.column) + ": error: " + message),
        location_(std::move(location)),
        message_(message) {}

  const SourceLocation& location() const { return location_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  SourceLocation location_;
  std::string message_;
};

}  // namespace singc
