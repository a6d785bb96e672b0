#pragma once
// Errors raised for bad input (files, measurements, names). Every module throws
// InputError for things a user can fix; the CLI turns it into exit code 2.

#include <stdexcept>
#include <string>

namespace prehend {

/// Where in a user's file something was found; line 0 means "no line".
struct SourceLocation {
  std::string file;
  int line = 0;
};

/// A problem with user input. what() is the full message, already prefixed
/// with "file:line: " when a location is known, so it can be printed as is.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message);
  InputError(const SourceLocation& where, const std::string& message);

  const SourceLocation& where() const { return where_; }
  /// The message without the location prefix.
  const std::string& problem() const { return problem_; }

 private:
  SourceLocation where_;
  std::string problem_;
};

}  // namespace prehend
