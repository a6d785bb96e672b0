#include "prehend/analysis/glove.h"
#include "prehend/engine/text_format.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace prehend {
namespace {

constexpr int kColumnCount = 1 + kGloveSensorCount + 7;  // time, sensors, tracker position + quaternion

const std::array<std::string_view, 7> kTrackerColumns = {"tracker_x", "tracker_y", "tracker_z", "tracker_qw",
                                                          "tracker_qx", "tracker_qy", "tracker_qz"};

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return std::string(s.substr(b, e - b));
}

std::vector<std::string> split_commas(std::string_view line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i)
    if (i == line.size() || line[i] == ',') {
      out.push_back(trim(line.substr(start, i - start)));
      start = i + 1;
    }
  return out;
}

// A finite decimal number, the whole field; otherwise an error naming the column.
double parse_number(const std::string& field, std::string_view column, const SourceLocation& where) {
  if (!field.empty()) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(field.c_str(), &end);
    if (end == field.c_str() + field.size() && errno == 0 && std::isfinite(v)) return v;
  }
  std::string message = "column '";
  message += column;
  message += "': '";
  message += field;
  message += "' is not a number";
  throw InputError(where, message);
}

// Splits text into lines, numbered from 1, keeping the number of each.
template <class F>
void for_each_line(std::string_view text, F&& f) {
  int number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    f(number, text.substr(start, end - start));
    start = end + 1;
  }
}

}  // namespace

const std::array<std::string_view, kGloveSensorCount>& glove_sensor_names() {
  static const std::array<std::string_view, kGloveSensorCount> names = {
      "thumb_roll",  "thumb_mcp",  "thumb_ip",  "thumb_index_abduction", "index_mcp", "index_pip",
      "middle_mcp",  "middle_pip", "ring_mcp",  "ring_pip",              "little_mcp", "little_pip",
      "index_middle_abduction", "middle_ring_abduction", "ring_little_abduction", "palm_arch",
      "wrist_flexion", "wrist_abduction"};
  return names;
}

const std::array<GloveSensorRange, kGloveSensorCount>& glove_sensor_ranges() {
  // From assets/body/range_of_motion.csv; a relative abduction spans the two
  // fingers' ranges combined (glove_mapping.h for the signs). The palm arch
  // has no joint in the model; a CyberGlove reads it over about 0..40 deg.
  static const std::array<GloveSensorRange, kGloveSensorCount> ranges = {{
      {-20, 50}, {-10, 50}, {-20, 80}, {-10, 70},  // thumb
      {-45, 90}, {0, 100}, {-45, 90}, {0, 100}, {-45, 90}, {0, 100}, {-45, 90}, {0, 100},
      {-30, 35}, {-30, 35}, {-35, 50},  // index-middle, middle-ring, ring-little
      {-10, 40},                        // palm arch
      {-70, 80}, {-30, 20},             // wrist flexion, abduction (radial +)
  }};
  return ranges;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0}, "cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

GloveCalibration parse_glove_calibration(std::string_view text, const std::string& file) {
  GloveCalibration c;
  std::array<int, kGloveSensorCount> seen_at{};
  bool header = false;
  for_each_line(text, [&](int number, std::string_view raw_line) {
    const std::string line = trim(raw_line);
    if (line.empty() || line[0] == '#') return;
    const SourceLocation where{file, number};
    const std::vector<std::string> fields = split_commas(line);
    if (!header) {
      if (fields != std::vector<std::string>{"sensor", "gain", "offset"})
        throw InputError(where, "expected the header 'sensor,gain,offset', got '" + line + "'");
      header = true;
      return;
    }
    if (fields.size() != 3)
      throw InputError(where, "expected 3 columns (sensor,gain,offset), got " + std::to_string(fields.size()));
    int sensor = -1;
    for (int i = 0; i < kGloveSensorCount; ++i)
      if (glove_sensor_names()[i] == fields[0]) sensor = i;
    if (sensor < 0) throw InputError(where, "unknown sensor '" + fields[0] + "'");
    if (seen_at[sensor] != 0)
      throw InputError(where, "sensor '" + fields[0] + "' again (first on line " + std::to_string(seen_at[sensor]) + ")");
    seen_at[sensor] = number;
    c.gain[sensor] = parse_number(fields[1], "gain", where);
    c.offset[sensor] = parse_number(fields[2], "offset", where);
    if (c.gain[sensor] == 0.0) throw InputError(where, "sensor '" + fields[0] + "': a gain of 0 maps every value to one angle");
  });
  if (!header) throw InputError(SourceLocation{file, 0}, "empty calibration: expected the header 'sensor,gain,offset'");
  for (int i = 0; i < kGloveSensorCount; ++i)
    if (seen_at[i] == 0) throw InputError(SourceLocation{file, 0}, "no calibration for sensor '" + std::string(glove_sensor_names()[i]) + "'");
  return c;
}

GloveCalibration load_glove_calibration(const std::string& path) {
  return parse_glove_calibration(read_text_file(path), path);
}

std::string glove_calibration_csv(const GloveCalibration& c) {
  std::string out = "sensor,gain,offset\n";
  for (int i = 0; i < kGloveSensorCount; ++i) {
    out += glove_sensor_names()[i];
    out += format_text(",%.9g", c.gain[i]);
    out += format_text(",%.9g\n", c.offset[i]);
  }
  return out;
}

GloveRecording parse_glove_recording(std::string_view text, const std::string& file, const GloveCalibration& calibration) {
  GloveRecording r;
  r.file = file;
  std::vector<std::string> columns;
  int previous_line = 0;
  for_each_line(text, [&](int number, std::string_view raw_line) {
    const std::string line = trim(raw_line);
    const SourceLocation where{file, number};
    if (line.empty()) return;
    if (line[0] == '#') {
      // Metadata: the performer's hand length, so the virtual hand can match it.
      const std::string key = "hand_length_m=";
      const std::size_t at = line.find(key);
      if (at != std::string::npos) {
        r.hand_length = parse_number(trim(line.substr(at + key.size())), "hand_length_m", where);
        if (r.hand_length < 0.12 || r.hand_length > 0.26)
          throw InputError(where, "hand_length_m " + format_text("%.3f", r.hand_length) + " is outside 0.12 .. 0.26 m");
      }
      return;
    }
    const std::vector<std::string> fields = split_commas(line);
    if (columns.empty()) {
      std::vector<std::string> expected{"time_s"};
      for (std::string_view n : glove_sensor_names()) expected.emplace_back(n);
      for (std::string_view n : kTrackerColumns) expected.emplace_back(n);
      if (fields != expected) {
        std::string message = "expected the header '";
        for (std::size_t i = 0; i < expected.size(); ++i) {
          if (i) message += ',';
          message += expected[i];
        }
        message += "'";
        throw InputError(where, message);
      }
      columns = expected;
      return;
    }
    if (static_cast<int>(fields.size()) != kColumnCount)
      throw InputError(where, "expected " + std::to_string(kColumnCount) + " columns, got " + std::to_string(fields.size()));
    GloveSample s;
    s.line = number;
    s.time = parse_number(fields[0], columns[0], where);
    for (int i = 0; i < kGloveSensorCount; ++i) {
      s.raw[i] = parse_number(fields[1 + i], columns[1 + i], where);
      const double angle = calibration.angle_deg(i, s.raw[i]);
      const GloveSensorRange range = glove_sensor_ranges()[i];
      if (angle < range.min_deg - kGloveRangeMargin || angle > range.max_deg + kGloveRangeMargin) {
        std::string message = "sensor '";
        message += glove_sensor_names()[i];
        message += "': raw " + format_text("%g", s.raw[i]);
        message += " calibrates to " + format_text("%.1f", angle);
        message += " deg, far outside its range " + format_text("%.0f", range.min_deg);
        message += " .. " + format_text("%.0f", range.max_deg);
        message += " deg (a faulty sensor or the wrong calibration)";
        throw InputError(where, message);
      }
    }
    double v[7];
    for (int k = 0; k < 7; ++k) v[k] = parse_number(fields[1 + kGloveSensorCount + k], columns[1 + kGloveSensorCount + k], where);
    const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 0.01)
      throw InputError(where, "the tracker quaternion has length " + format_text("%.4f", q.norm()) + ", not 1");
    s.world_from_wrist = Eigen::Isometry3d::Identity();
    s.world_from_wrist.linear() = q.normalized().toRotationMatrix();
    s.world_from_wrist.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    if (!r.samples.empty() && s.time <= r.samples.back().time) {
      std::string message = "time " + format_text("%.6g", s.time);
      message += " s does not come after " + format_text("%.6g", r.samples.back().time);
      message += " s on line " + std::to_string(previous_line);
      throw InputError(where, message);
    }
    previous_line = number;
    r.samples.push_back(s);
  });
  if (columns.empty()) throw InputError(SourceLocation{file, 0}, "empty recording: no header line");
  if (r.samples.empty()) throw InputError(SourceLocation{file, 0}, "the recording has no samples");
  return r;
}

GloveRecording load_glove_recording(const std::string& path, const GloveCalibration& calibration) {
  return parse_glove_recording(read_text_file(path), path, calibration);
}

std::string glove_recording_csv(const GloveRecording& r) {
  std::string out = "# prehend glove recording (docs/glove-analysis.md)\n";
  if (r.hand_length > 0) out += "# hand_length_m=" + format_text("%.6f", r.hand_length) + "\n";
  out += "time_s";
  for (std::string_view n : glove_sensor_names()) {
    out += ',';
    out += n;
  }
  for (std::string_view n : kTrackerColumns) {
    out += ',';
    out += n;
  }
  out += '\n';
  for (const GloveSample& s : r.samples) {
    out += format_text("%.6f", s.time);
    for (double raw : s.raw) out += format_text(",%.4f", raw);
    const Eigen::Vector3d p = s.world_from_wrist.translation();
    const Eigen::Quaterniond q(s.world_from_wrist.rotation());
    for (double v : {p.x(), p.y(), p.z()}) out += format_text(",%.7f", v);
    for (double v : {q.w(), q.x(), q.y(), q.z()}) out += format_text(",%.8f", v);
    out += '\n';
  }
  return out;
}

}  // namespace prehend
