#pragma once
// The published data a body is built from: ranges of motion and segment
// proportions, read from assets/body/*.csv so that every number names its
// source in the data, not in the code.

#include <map>
#include <string>
#include <string_view>

namespace prehend {

struct RangeOfMotion {
  double min = 0.0;  ///< rad
  double max = 0.0;  ///< rad
  std::string source;
};

struct Proportion {
  double value = 0.0;  ///< fraction of `of`
  char of = 'S';       ///< 'S' stature, 'L' hand length, 'B' hand breadth
  std::string source;
};

struct BodyParameters {
  std::string range_of_motion_file;
  std::string anthropometry_file;
  std::map<std::string, RangeOfMotion, std::less<>> ranges;    ///< key "joint.motion" without side prefix
  std::map<std::string, Proportion, std::less<>> proportions;  ///< key e.g. "upper_arm_length"

  /// Throw InputError naming the file when the key is missing.
  const RangeOfMotion& range(std::string_view key) const;
  const Proportion& proportion(std::string_view key) const;
};

/// The data directory: $PREHEND_ASSET_DIR if set, else the one chosen at build time.
std::string asset_dir();

/// Read assets/body/range_of_motion.csv and anthropometry.csv under `dir`.
/// Throws InputError with file and line for a malformed row.
BodyParameters load_body_parameters(const std::string& dir);

/// load_body_parameters(asset_dir()), read once per process.
const BodyParameters& default_body_parameters();

}  // namespace prehend
