#include "prehend/engine/error.h"

namespace prehend {
namespace {

std::string with_location(const SourceLocation& where, const std::string& message) {
  if (where.file.empty()) return message;
  if (where.line <= 0) return where.file + ": " + message;
  return where.file + ":" + std::to_string(where.line) + ": " + message;
}

}  // namespace

InputError::InputError(const std::string& message)
    : std::runtime_error(message), problem_(message) {}

InputError::InputError(const SourceLocation& where, const std::string& message)
    : std::runtime_error(with_location(where, message)), where_(where), problem_(message) {}

}  // namespace prehend
