#include "prehend/plans/units.h"

#include <charconv>
#include <cmath>
#include <numbers>

#include "prehend/engine/error.h"

namespace prehend {
namespace {

struct Unit {
  std::string_view suffix;
  Quantity quantity;
  double to_si;
};

// Default unit first for each quantity (an empty suffix).
constexpr Unit kUnits[] = {
    {"m", Quantity::Length, 1.0},           {"cm", Quantity::Length, 1e-2},
    {"mm", Quantity::Length, 1e-3},         {"deg", Quantity::Angle, std::numbers::pi / 180.0},
    {"rad", Quantity::Angle, 1.0},          {"kg", Quantity::Mass, 1.0},
    {"g", Quantity::Mass, 1e-3},            {"s", Quantity::Duration, 1.0},
    {"ms", Quantity::Duration, 1e-3},
};

double default_scale(Quantity q) {
  return q == Quantity::Angle ? std::numbers::pi / 180.0 : 1.0;  // degrees; SI otherwise
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

const char* to_string(Quantity quantity) {
  switch (quantity) {
    case Quantity::Length: return "length";
    case Quantity::Angle: return "angle";
    case Quantity::Mass: return "mass";
    case Quantity::Duration: return "duration";
    case Quantity::Number: return "number";
  }
  return "?";
}

std::optional<double> parse_quantity(std::string_view text, Quantity quantity, std::string* problem) {
  auto fail = [&](const std::string& why) -> std::optional<double> {
    if (problem) *problem = why;
    return std::nullopt;
  };
  const std::string_view t = trim(text);
  const std::string expected = std::string(quantity == Quantity::Angle ? "expected an " : "expected a ") +
                               to_string(quantity) + ", got '" + std::string(text) + "'";
  double value = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec != std::errc() || end == t.data()) return fail(expected);
  if (!std::isfinite(value)) return fail(expected + " (not a finite number)");
  const std::string_view suffix = trim(std::string_view(end, t.data() + t.size() - end));
  if (suffix.empty()) return value * default_scale(quantity);
  if (quantity == Quantity::Number) return fail(expected + " (no unit allowed)");
  for (const Unit& u : kUnits) {
    if (u.suffix != suffix) continue;
    if (u.quantity != quantity) return fail(expected + " (" + std::string(suffix) + " is a unit of " +
                                            to_string(u.quantity) + ")");
    return value * u.to_si;
  }
  return fail(expected + " (unknown unit '" + std::string(suffix) + "')");
}

namespace {
double parse_or_throw(std::string_view text, Quantity q) {
  std::string problem;
  if (auto v = parse_quantity(text, q, &problem)) return *v;
  throw InputError(problem);
}
}  // namespace

double parse_length(std::string_view text) { return parse_or_throw(text, Quantity::Length); }
double parse_angle(std::string_view text) { return parse_or_throw(text, Quantity::Angle); }
double parse_mass(std::string_view text) { return parse_or_throw(text, Quantity::Mass); }
double parse_duration(std::string_view text) { return parse_or_throw(text, Quantity::Duration); }

}  // namespace prehend
