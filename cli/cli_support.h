#pragma once
// Small helpers shared by the subcommands.

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include <string>

#include "prehend/engine/measurements.h"

namespace prehend::cli {

/// The --stature, --hand-length and --hand-breadth options (lengths with
/// optional units: 1.75, 175cm, 190mm).
struct MeasurementOptions {
  std::string stature, hand_length, hand_breadth;
  void add_to(CLI::App& command);
  /// Parsed and validated; throws InputError.
  Measurements resolve() const;
};

/// "x,y,z" with each a length ("0.3,1.1,45cm") or an angle, by `angles`.
Eigen::Vector3d parse_triple(const std::string& text, bool angles, const char* what);

/// Degrees, rounded to 1e-6 so that data given in whole degrees prints as such.
double degrees(double radians);
/// Metres rounded to 1e-9 (nanometres): prints 0.1 rather than 0.10000000000000001.
double rounded(double metres);

}  // namespace prehend::cli
