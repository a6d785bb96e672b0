#include "cli_support.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/error.h"
#include "prehend/plans/units.h"

namespace prehend::cli {

void MeasurementOptions::add_to(CLI::App& command) {
  command.add_option("--stature", stature, "Standing height (m, or with a unit: 175cm)")->default_str("1.75");
  command.add_option("--hand-length", hand_length, "Wrist crease to middle fingertip (default: from stature)");
  command.add_option("--hand-breadth", hand_breadth, "Across the metacarpal heads (default: from hand length)");
}

Measurements MeasurementOptions::resolve() const {
  Measurements m;
  auto given = [](const std::string& text, const char* name) {
    const double v = parse_length(text);
    if (!(v > 0.0)) throw InputError(std::string(name) + " must be positive, got '" + text + "'");
    return v;
  };
  if (!stature.empty()) m.stature = given(stature, "stature");
  if (!hand_length.empty()) m.hand_length = given(hand_length, "hand length");
  if (!hand_breadth.empty()) m.hand_breadth = given(hand_breadth, "hand breadth");
  return resolve_measurements(m);
}

Eigen::Vector3d parse_triple(const std::string& text, bool angles, const char* what) {
  Eigen::Vector3d v;
  std::stringstream in(text);
  std::string part;
  int i = 0;
  while (std::getline(in, part, ',')) {
    if (i == 3) break;
    v[i++] = angles ? parse_angle(part) : parse_length(part);
  }
  if (i != 3 || std::getline(in, part))
    throw InputError(std::string(what) + " needs three comma-separated values, got '" + text + "'");
  return v;
}

double degrees(double radians) { return std::round(radians * 180.0 / std::numbers::pi * 1e6) / 1e6; }
double rounded(double metres) { return std::round(metres * 1e9) / 1e9; }

}  // namespace prehend::cli
