#pragma once
// Numbers with units as people write them in plans, scenes and on the command
// line (docs/conventions.md): lengths default to metres and angles to degrees;
// a suffix may say otherwise ("35mm", "3.5cm", "0.035", "0.035m", "90deg",
// "1.57rad"). Results are SI: metres, radians, kilograms, seconds.

#include <optional>
#include <string>
#include <string_view>

namespace prehend {

enum class Quantity { Length, Angle, Mass, Duration, Number };

const char* to_string(Quantity quantity);

/// Parse `text` as a value of `quantity`. On failure returns nullopt and, if
/// `problem` is given, sets it to a message such as
/// "expected a length, got '35 kg'".
std::optional<double> parse_quantity(std::string_view text, Quantity quantity, std::string* problem = nullptr);

/// Like parse_quantity, but throw InputError with the message.
double parse_length(std::string_view text);
double parse_angle(std::string_view text);
double parse_mass(std::string_view text);
double parse_duration(std::string_view text);

}  // namespace prehend
