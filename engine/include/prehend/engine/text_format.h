#pragma once
// printf into a std::string, for the numbers in messages and reports
// (GCC 12, Debian 12's compiler, has no std::format).

#include <string>

namespace prehend {

/// The printf-formatted text, of any length.
[[gnu::format(printf, 1, 2)]] std::string format_text(const char* format, ...);

}  // namespace prehend
