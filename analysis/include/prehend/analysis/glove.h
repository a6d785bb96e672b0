#pragma once
// Data-glove recordings (paper 000 §4.1): an 18-sensor CyberGlove and a wrist
// tracker, sampled over time, and the calibration that turns the glove's raw
// values into joint angles (angle_deg = gain * raw + offset, per sensor).
// The file formats are in docs/glove-analysis.md. Readers check everything a
// recording can get wrong and name the file and line; writers produce what
// the readers accept.

#include <Eigen/Geometry>

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "prehend/engine/error.h"

namespace prehend {

inline constexpr int kGloveSensorCount = 18;

/// The glove's sensors in the recording's column order (docs/glove-analysis.md).
enum GloveSensor : int {
  kThumbRoll = 0,            ///< thumb rotation across the palm (CMC)
  kThumbMcp,                 ///< thumb MCP flexion
  kThumbIp,                  ///< thumb IP flexion
  kThumbIndexAbduction,      ///< thumb-index abduction (CMC)
  kIndexMcp, kIndexPip,
  kMiddleMcp, kMiddlePip,
  kRingMcp, kRingPip,
  kLittleMcp, kLittlePip,
  kIndexMiddleAbduction,     ///< relative spread of neighbouring fingers
  kMiddleRingAbduction,
  kRingLittleAbduction,
  kPalmArch,
  kWristFlexion,
  kWristAbduction,
};

/// Column names, in order ("thumb_roll", ...).
const std::array<std::string_view, kGloveSensorCount>& glove_sensor_names();

/// What a sensor's angle may plausibly be (deg): the anatomical range of the
/// joint it measures (assets/body/range_of_motion.csv, relative abductions
/// from the sum of the two fingers' ranges). A calibrated value further than
/// kGloveRangeMargin outside is a fault of the glove or its calibration.
struct GloveSensorRange {
  double min_deg, max_deg;
};
const std::array<GloveSensorRange, kGloveSensorCount>& glove_sensor_ranges();
inline constexpr double kGloveRangeMargin = 25.0;  ///< deg

/// angle_deg = gain * raw + offset, per sensor.
struct GloveCalibration {
  std::array<double, kGloveSensorCount> gain{}, offset{};
  double angle_deg(int sensor, double raw) const { return gain[sensor] * raw + offset[sensor]; }
  double raw(int sensor, double angle_deg) const { return (angle_deg - offset[sensor]) / gain[sensor]; }
};

/// "sensor,gain,offset" with one row per sensor, by name, in any order; every
/// sensor exactly once; gains nonzero. Errors name the file and line.
GloveCalibration parse_glove_calibration(std::string_view text, const std::string& file);
GloveCalibration load_glove_calibration(const std::string& path);
std::string glove_calibration_csv(const GloveCalibration& calibration);

struct GloveSample {
  double time = 0.0;                                 ///< s
  std::array<double, kGloveSensorCount> raw{};       ///< the glove's raw values
  Eigen::Isometry3d world_from_wrist = Eigen::Isometry3d::Identity();  ///< the tracker: the hand's wrist frame (m)
  int line = 0;                                      ///< in the file it came from
};

struct GloveRecording {
  std::string file;          ///< for messages
  double hand_length = 0.0;  ///< m, from a "# hand_length_m=..." comment; 0 when not given
  std::vector<GloveSample> samples;
};

/// Reads a recording: a header naming the 26 columns (time_s, the 18 sensors,
/// tracker_x y z qw qx qy qz), then one sample per line. Lines starting with
/// '#' are comments. Throws InputError "file:line: ..." on a wrong column
/// count, a value that is not a number, time not increasing, a quaternion
/// that is not a rotation, or a value whose calibrated angle is far outside
/// its sensor's range.
GloveRecording parse_glove_recording(std::string_view text, const std::string& file, const GloveCalibration& calibration);
GloveRecording load_glove_recording(const std::string& path, const GloveCalibration& calibration);
/// The same format; numbers round-trip to well below sensor resolution.
std::string glove_recording_csv(const GloveRecording& recording);

/// The whole file as text; throws InputError when it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace prehend
