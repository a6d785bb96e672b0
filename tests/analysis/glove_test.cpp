// The glove formats (reader errors with their lines, writer round trip) and
// the mapping between glove angles and the hand's DOFs.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "prehend/analysis/glove.h"
#include "prehend/analysis/glove_mapping.h"
#include "prehend/engine/anthropometry.h"

namespace prehend {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

GloveCalibration unit_calibration() {
  GloveCalibration c;
  for (int i = 0; i < kGloveSensorCount; ++i) {
    c.gain[i] = 0.5;
    c.offset[i] = -20.0;
  }
  return c;
}

GloveRecording three_samples() {
  GloveRecording r;
  r.file = "test.csv";
  r.hand_length = 0.181;
  for (int k = 0; k < 3; ++k) {
    GloveSample s;
    s.time = 0.1 * k;
    for (int i = 0; i < kGloveSensorCount; ++i) s.raw[i] = 40.0 + i + 7.5 * k;
    s.world_from_wrist = Eigen::Isometry3d::Identity();
    s.world_from_wrist.linear() = Eigen::AngleAxisd(0.3 * k + 0.1, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    s.world_from_wrist.translation() = Eigen::Vector3d(-0.2, 1.0 + 0.01 * k, 0.3);
    r.samples.push_back(s);
  }
  return r;
}

// The text of three_samples() with line `line` (1-based, counting comments
// and the header) replaced.
std::string with_line(int line, const std::string& text) {
  std::string csv = glove_recording_csv(three_samples());
  std::size_t at = 0;
  for (int i = 1; i < line; ++i) at = csv.find('\n', at) + 1;
  csv.replace(at, csv.find('\n', at) - at, text);
  return csv;
}

std::string line_of(int line) {
  const std::string csv = glove_recording_csv(three_samples());
  std::size_t at = 0;
  for (int i = 1; i < line; ++i) at = csv.find('\n', at) + 1;
  return csv.substr(at, csv.find('\n', at) - at);
}

// Field `index` (0 the time) of a CSV line replaced.
std::string with_field(const std::string& line, int index, const std::string& value) {
  std::size_t at = 0;
  for (int c = 0; c < index; ++c) at = line.find(',', at) + 1;
  std::size_t end = line.find(',', at);
  if (end == std::string::npos) end = line.size();
  return line.substr(0, at) + value + line.substr(end);
}

std::string error_of(const std::string& csv) {
  try {
    parse_glove_recording(csv, "rec.csv", unit_calibration());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GloveRecording, WriterAndReaderRoundTrip) {
  const GloveRecording r = three_samples();
  const GloveRecording back = parse_glove_recording(glove_recording_csv(r), "rec.csv", unit_calibration());
  ASSERT_EQ(back.samples.size(), 3u);
  EXPECT_NEAR(back.hand_length, 0.181, 1e-9);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(back.samples[k].time, r.samples[k].time, 1e-9);
    for (int i = 0; i < kGloveSensorCount; ++i) EXPECT_NEAR(back.samples[k].raw[i], r.samples[k].raw[i], 1e-4);
    EXPECT_TRUE(back.samples[k].world_from_wrist.isApprox(r.samples[k].world_from_wrist, 1e-6));
    EXPECT_EQ(back.samples[k].line, 4 + k);  // two comments, the header, then the samples
  }
}

TEST(GloveRecording, ErrorsNameTheLine) {
  // Line 1 and 2 are comments, 3 the header, 4..6 the samples.
  const std::string fifth = line_of(5);
  EXPECT_EQ(error_of(with_line(5, fifth.substr(0, fifth.rfind(',')))), "rec.csv:5: expected 26 columns, got 25");
  EXPECT_EQ(error_of(with_line(5, with_field(fifth, 1, "4x2"))), "rec.csv:5: column 'thumb_roll': '4x2' is not a number");
  EXPECT_EQ(error_of(with_line(5, with_field(fifth, 20, ""))), "rec.csv:5: column 'tracker_y': '' is not a number");
  // Time going backwards: sample 3 at the time of sample 1.
  std::string sixth = line_of(6);
  sixth.replace(0, sixth.find(','), "0.000000");
  EXPECT_EQ(error_of(with_line(6, sixth)), "rec.csv:6: time 0 s does not come after 0.1 s on line 5");
  // A raw value far outside the calibrated range: index MCP at 0.5 * 900 - 20 = 430 deg.
  const std::string far = with_field(fifth, 1 + kIndexMcp, "900");
  EXPECT_NE(error_of(with_line(5, far)).find("rec.csv:5: sensor 'index_mcp': raw 900 calibrates to 430.0 deg, far outside its range -45 .. 90 deg"),
            std::string::npos)
      << error_of(with_line(5, far));
  EXPECT_NE(error_of(with_line(3, "time_s,thumb_roll")).find("rec.csv:3: expected the header 'time_s,thumb_roll,thumb_mcp,"),
            std::string::npos);
  EXPECT_EQ(error_of("# nothing\n"), "rec.csv: empty recording: no header line");
  // A tracker quaternion that is not a rotation.
  std::string quat = fifth;
  quat = quat.substr(0, quat.rfind(',')) + ",3.0";
  EXPECT_NE(error_of(with_line(5, quat)).find("rec.csv:5: the tracker quaternion has length"), std::string::npos);
}

TEST(GloveCalibration, ReadsAndChecks) {
  const GloveCalibration c = unit_calibration();
  const GloveCalibration back = parse_glove_calibration(glove_calibration_csv(c), "cal.csv");
  for (int i = 0; i < kGloveSensorCount; ++i) {
    EXPECT_EQ(back.gain[i], c.gain[i]);
    EXPECT_EQ(back.offset[i], c.offset[i]);
  }
  auto error = [](const std::string& text) {
    try {
      parse_glove_calibration(text, "cal.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  std::string csv = glove_calibration_csv(c);
  EXPECT_EQ(error("sensor,gain\n"), "cal.csv:1: expected the header 'sensor,gain,offset', got 'sensor,gain'");
  EXPECT_EQ(error("sensor,gain,offset\nthumb_roll,0.5,-20\nthumb_roll,0.5,-20\n"),
            "cal.csv:3: sensor 'thumb_roll' again (first on line 2)");
  EXPECT_EQ(error("sensor,gain,offset\nthumb_rol,0.5,-20\n"), "cal.csv:2: unknown sensor 'thumb_rol'");
  EXPECT_EQ(error("sensor,gain,offset\nthumb_roll,0,-20\n"), "cal.csv:2: sensor 'thumb_roll': a gain of 0 maps every value to one angle");
  EXPECT_EQ(error("sensor,gain,offset\nthumb_roll,0.5,-20\n"), "cal.csv: no calibration for sensor 'thumb_mcp'");
}

TEST(GloveMapping, RoundTripThroughTheGlove) {
  const Body body = make_body();
  const HandDofs h = hand_dofs(body, 'r');
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    // A posture the glove can express: the middle finger is the abduction
    // reference and the DIPs follow the PIPs.
    Eigen::VectorXd q = Eigen::VectorXd::Zero(body.dof_count());
    for (DofId d : h.finger) q[d] = std::uniform_real_distribution<double>(body.dof_min(d), body.dof_max(d))(rng);
    q[h.finger[9]] = 0.0;  // middle MCP abduction
    q[h.wrist_flexion] = 0.3;
    q[h.wrist_deviation] = -0.1;
    body.constrain(q);
    const std::array<double, kGloveSensorCount> angles = posture_to_glove(body, 'r', q);
    // ... through a calibration to raw values and back.
    GloveCalibration c = unit_calibration();
    for (int i = 0; i < kGloveSensorCount; ++i) c.gain[i] = 0.4 + 0.01 * i;
    const std::array<double, kGloveSensorCount> back_angles = calibrated_angles(c, raw_values(c, angles));
    Eigen::VectorXd back = Eigen::VectorXd::Zero(body.dof_count());
    EXPECT_EQ(glove_to_posture(body, 'r', back_angles, back), 0);
    for (DofId d : h.finger) EXPECT_NEAR(back[d], q[d], 1e-9) << body.dof_name(d);
    EXPECT_NEAR(back[h.wrist_flexion], 0.3, 1e-9);
  }
}

TEST(GloveMapping, HeuristicsOfPaper000) {
  const Body body = make_body();
  const HandDofs h = hand_dofs(body, 'r');
  std::array<double, kGloveSensorCount> a{};
  a[kIndexPip] = 60.0;
  a[kIndexMiddleAbduction] = 10.0;
  a[kMiddleRingAbduction] = 5.0;
  a[kRingLittleAbduction] = 8.0;
  a[kThumbRoll] = 30.0;
  a[kThumbIndexAbduction] = 40.0;
  a[kPalmArch] = 25.0;  // ignored: no joint in the model
  Eigen::VectorXd q = Eigen::VectorXd::Zero(body.dof_count());
  glove_to_posture(body, 'r', a, q);
  EXPECT_NEAR(q[h.finger[7]], 40.0 * kDeg, 1e-9);   // index DIP = 2/3 PIP
  EXPECT_NEAR(q[h.finger[5]], 10.0 * kDeg, 1e-9);   // index abduction = index-middle spread
  EXPECT_NEAR(q[h.finger[9]], 0.0, 1e-12);          // the middle finger is the reference
  EXPECT_NEAR(q[h.finger[13]], 5.0 * kDeg, 1e-9);   // ring = middle-ring spread
  EXPECT_NEAR(q[h.finger[17]], 13.0 * kDeg, 1e-9);  // little = middle-ring + ring-little
  EXPECT_NEAR(q[h.finger[0]], 30.0 * kDeg, 1e-9);   // thumb CMC flexion from the roll
  EXPECT_NEAR(q[h.finger[1]], 40.0 * kDeg, 1e-9);   // CMC abduction from the thumb-index abduction
  // Out of range: clamped to the limits and counted; the full flexion also
  // narrows the index's abduction (the body's coupling, paper 001 §3.2).
  a[kIndexMcp] = 120.0;
  EXPECT_EQ(glove_to_posture(body, 'r', a, q), 2);
  EXPECT_NEAR(q[h.finger[4]], body.dof_max(h.finger[4]), 1e-9);
}

}  // namespace
}  // namespace prehend

#include "prehend/analysis/grasp_analysis.h"
#include "prehend/plans/scene_file.h"

namespace prehend {
namespace {

// The example in docs/glove-analysis.md (tests/data/glove): a medium wrap of
// a can by a 0.189 m hand, 30 samples a second, read through its calibration.
TEST(GloveExample, TheCanIsWrapped) {
  const std::string dir = std::string(PREHEND_SOURCE_DIR) + "/tests/data/glove/";
  const GloveCalibration c = load_glove_calibration(dir + "calibration.csv");
  const GloveRecording r = load_glove_recording(dir + "medium_wrap_can.csv", c);
  EXPECT_NEAR(r.hand_length, 0.189, 1e-9);
  const GraspAnalysis a = analyze_glove_recording(r, c, load_scene(dir + "can_scene.xml"), "can");
  EXPECT_EQ(a.grasp_type, "medium-wrap");
  EXPECT_EQ(a.grasp_class, "power");
  EXPECT_EQ(a.opposition, "palm");
  EXPECT_TRUE(a.palm_touching);
  EXPECT_EQ(a.touching_fingers, (std::vector<int>{1, 2, 3, 4, 5}));
  try {
    analyze_glove_recording(r, c, load_scene(dir + "can_scene.xml"), "cup");
    ADD_FAILURE() << "an unknown object";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("can_scene.xml: no object 'cup' in the scene"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace prehend
