// Classification of synthesised glove recordings (issue 8): the engine's own
// grasps of the main types on several objects and hand sizes, written as
// glove recordings with calibration error and sensor noise, analysed back.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "prehend/analysis/glove.h"
#include "prehend/analysis/grasp_analysis.h"
#include "prehend/analysis/synthesis.h"
#include "prehend/behaviors/grasp_types.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/plans/scene_file.h"

namespace prehend {
namespace {

struct Synthesised {
  SynthesizedGrasp grasp;
  Body body;
};

std::string synthesis_dir() {
  return (std::filesystem::temp_directory_path() / "prehend_analysis_tests").string();
}

// Every case, each an ordinary plan run; done once for the whole suite.
const std::vector<Synthesised>& grasps() {
  static const std::vector<Synthesised> all = [] {
    struct Object {
      const char *type, *name, *shape;
      Eigen::Vector3d size;
    };
    const std::vector<Object> objects = {
        {"medium-wrap", "can", "cylinder", {0.030, 0.200, 0}},
        {"large-diameter-wrap", "jar", "cylinder", {0.050, 0.160, 0}},
        {"small-diameter-wrap", "rod", "cylinder", {0.014, 0.200, 0}},
        {"power-sphere", "ball", "sphere", {0.040, 0, 0}},
        {"precision-sphere", "ball", "sphere", {0.040, 0, 0}},
        {"tripod", "marble", "sphere", {0.018, 0, 0}},
        {"thumb-index-pinch", "stick", "box", {0.010, 0.060, 0.010}},
        {"medium-wrap", "bottle", "cylinder", {0.036, 0.220, 0}},
        {"large-diameter-wrap", "pot", "cylinder", {0.056, 0.160, 0}},
        {"small-diameter-wrap", "handle", "cylinder", {0.012, 0.200, 0}},
        {"power-sphere", "orange", "sphere", {0.045, 0, 0}},
        {"precision-sphere", "apple", "sphere", {0.036, 0, 0}},
        {"tripod", "nut", "sphere", {0.015, 0, 0}},
        {"thumb-index-pinch", "block", "box", {0.015, 0.050, 0.015}},
        {"thumb-2-finger", "plate", "box", {0.060, 0.050, 0.012}},
        {"thumb-3-finger", "bar", "box", {0.080, 0.050, 0.020}},
        {"thumb-4-finger", "bar", "box", {0.140, 0.050, 0.020}},
        {"platform-push", "slab", "box", {0, 0, 0}},
        {"button-press", "button", "cylinder", {0, 0, 0}},
        {"hook", "rail", "cylinder", {0, 0, 0}},
    };
    std::vector<Synthesised> out;
    for (double hand : {0.170, 0.189, 0.210})
      for (const Object& o : objects) {
        SynthesisCase c;
        c.grasp_type = o.type;
        c.object = o.name;
        c.shape = o.shape;
        c.size = o.size;
        c.hand_length = hand;
        SynthesizedGrasp g = is_placed_grasp_type(o.type) ? synthesize_placed_grasp(c, synthesis_dir()) : synthesize_grasp(c, synthesis_dir());
        if (!g.success) {
          std::printf("  (no synthesis: %s on %s, hand %.3f m: %s)\n", o.type, o.name, hand, g.failure.c_str());
          continue;
        }
        // A pinch type is defined by the fingers that meet the thumb: the
        // synthesis is only a true example of it when the engine's grasp
        // touched with exactly those fingers.
        const GraspType& type = find_grasp_type(o.type);
        if (type.reference == GraspReference::Pinch && g.touching_fingers != type.active_fingers) {
          std::printf("  (not an example: %s on %s, hand %.3f m: the engine's grasp touched with fingers", o.type, o.name, hand);
          for (int f : g.touching_fingers) std::printf(" %d", f);
          std::printf(")\n");
          continue;
        }
        out.push_back({g, make_body(measurements_for_hand_length(hand))});
      }
    return out;
  }();
  return all;
}

TEST(Classification, SynthesisedRecordingsAreRecognised) {
  const std::vector<Synthesised>& all = grasps();
  ASSERT_GE(all.size(), 15u);
  std::map<std::string, std::map<std::string, int>> confusion;
  std::set<std::string> labels;
  int correct = 0, total = 0;
  for (const Synthesised& s : all) {
    const Scene scene = load_scene(s.grasp.scene_file);
    for (unsigned seed : {11u, 12u, 13u}) {
      GloveSynthesisOptions o;
      o.seed = seed;
      const SynthesizedRecording r = synthesize_recording(s.body, s.grasp, o);
      const GloveRecording read = parse_glove_recording(r.csv, "synth.csv", r.calibration);
      std::string got;
      try {
        const GraspAnalysis a = analyze_glove_recording(read, r.calibration, scene, s.grasp.what.object);
        got = a.grasp_type;
        std::printf("  %-20s hand %.3f seed %u -> %-20s conf %.2f  fingers %zu palm %d conv %+.2f diam %.1f mm opp %s: %s\n",
                    s.grasp.what.grasp_type.c_str(), s.grasp.what.hand_length, seed, got.c_str(), a.confidence,
                    a.touching_fingers.size(), a.palm_touching, a.convergence, a.fitted_diameter * 1000, a.opposition.c_str(),
                    a.rule.c_str());
      } catch (const InputError& e) {
        got = "rejected";
        std::printf("  %-20s hand %.3f seed %u -> rejected: %s\n", s.grasp.what.grasp_type.c_str(), s.grasp.what.hand_length,
                    seed, e.what());
      }
      ++confusion[s.grasp.what.grasp_type][got];
      labels.insert(s.grasp.what.grasp_type);
      labels.insert(got);
      ++total;
      if (got == s.grasp.what.grasp_type) ++correct;
    }
  }
  // The confusion matrix: rows the synthesised type, columns the analysed one.
  std::printf("\nconfusion matrix (rows: synthesised, columns: analysed)\n%-20s", "");
  int k = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) std::printf("  c%-2zu", i);
  std::printf("\n");
  k = 0;
  for (const std::string& row : labels) {
    std::printf("c%-2d %-16s", k++, row.substr(0, 16).c_str());
    for (const std::string& col : labels) std::printf(" %4d", confusion.count(row) && confusion[row].count(col) ? confusion[row][col] : 0);
    std::printf("\n");
  }
  std::printf("%d of %d correct (%.1f %%)\n", correct, total, 100.0 * correct / total);
  EXPECT_GE(correct, 0.9 * total);
}

}  // namespace
}  // namespace prehend

namespace prehend {
namespace {

// Recordings that must be rejected: each with the line that is wrong.
TEST(Classification, FaultyRecordingsAreRejected) {
  const std::vector<Synthesised>& all = grasps();
  ASSERT_FALSE(all.empty());
  const Synthesised& s = all.front();
  const Scene scene = load_scene(s.grasp.scene_file);
  struct Expected {
    GloveFault fault;
    std::string message;
  };
  const std::vector<Expected> faults = {
      {GloveFault::SensorFault, "sensor 'index_mcp': raw 2000 calibrates to"},
      {GloveFault::TimeBackwards, "s does not come after"},
      {GloveFault::MissingColumn, "expected 26 columns, got 25"},
      {GloveFault::NotANumber, "column 'thumb_mcp': 'nan?' is not a number"},
      {GloveFault::HandAway, "no grasp of '" + s.grasp.what.object + "': the hand never touches it"},
  };
  for (const Expected& e : faults) {
    GloveSynthesisOptions o;
    o.fault = e.fault;
    const SynthesizedRecording r = synthesize_recording(s.body, s.grasp, o);
    std::string message = "(accepted)";
    try {
      const GloveRecording read = parse_glove_recording(r.csv, "faulty.csv", r.calibration);
      analyze_glove_recording(read, r.calibration, scene, s.grasp.what.object);
    } catch (const InputError& error) {
      message = error.what();
    }
    std::printf("  rejected: %s\n", message.c_str());
    EXPECT_NE(message.find(e.message), std::string::npos) << message;
    EXPECT_EQ(message.rfind("faulty.csv:", 0), 0u) << "names the file and line: " << message;
    if (e.fault != GloveFault::HandAway) {
      // The line: two comment lines, the header, then samples from line 4.
      const int line = std::atoi(message.c_str() + std::string("faulty.csv:").size());
      const int victim = static_cast<int>(r.recording.samples.size()) * 3 / 4;
      EXPECT_EQ(line, 4 + victim + (e.fault == GloveFault::TimeBackwards ? 1 : 0)) << message;
    }
  }
}

}  // namespace
}  // namespace prehend

namespace prehend {
namespace {

// The round trip of issue 8: a grasp analysed on one hand is reproduced by
// a virtual human with another hand through a plan (the analysis's own
// snippet), and the reproduction, recorded and analysed, is the same type.
TEST(Classification, RoundTripToAnotherHandSize) {
  struct Case {
    const char *type, *object, *shape;
    Eigen::Vector3d size;
  };
  const std::vector<Case> cases = {
      {"medium-wrap", "can", "cylinder", {0.030, 0.200, 0}},
      {"power-sphere", "ball", "sphere", {0.040, 0, 0}},
      {"tripod", "marble", "sphere", {0.018, 0, 0}},
      {"thumb-index-pinch", "stick", "box", {0.010, 0.060, 0.010}},
  };
  const std::string dir = synthesis_dir() + "/round_trip";
  for (const Case& k : cases) {
    // Performed and analysed on a 0.189 m hand.
    SynthesisCase performed;
    performed.grasp_type = k.type;
    performed.object = k.object;
    performed.shape = k.shape;
    performed.size = k.size;
    const SynthesizedGrasp g = synthesize_grasp(performed, dir);
    ASSERT_TRUE(g.success) << g.failure;
    const Body performer = make_body(measurements_for_hand_length(0.189));
    const SynthesizedRecording r = synthesize_recording(performer, g, {});
    const GraspAnalysis first = analyze_glove_recording(r.recording, r.calibration, load_scene(g.scene_file), k.object);
    ASSERT_EQ(first.grasp_type, k.type);
    // Reproduced by a 0.210 m hand from the snippet alone.
    SynthesisCase reproduced = performed;
    reproduced.grasp_type = first.grasp_type;
    reproduced.part = first.part;
    reproduced.grasp_element = grasp_snippet_xml(first);
    reproduced.hand_length = 0.210;
    const SynthesizedGrasp g2 = synthesize_grasp(reproduced, dir);
    ASSERT_TRUE(g2.success) << g2.failure;
    const Body imitator = make_body(measurements_for_hand_length(0.210));
    GloveSynthesisOptions o;
    o.seed = 7;
    const SynthesizedRecording r2 = synthesize_recording(imitator, g2, o);
    const GraspAnalysis second = analyze_glove_recording(r2.recording, r2.calibration, load_scene(g2.scene_file), k.object);
    std::printf("  %-18s analysed on 0.189 m, reproduced on 0.210 m: %s (%s)\n", k.type, second.grasp_type.c_str(), second.rule.c_str());
    EXPECT_EQ(second.grasp_type, first.grasp_type);
    EXPECT_EQ(second.part, first.part);
  }
}

// The outputs: analysis.json has every level and the snippet is a grasp element.
TEST(Classification, OutputsHaveEveryLevel) {
  const Synthesised& s = grasps().front();
  const SynthesizedRecording r = synthesize_recording(s.body, s.grasp, {});
  const GraspAnalysis a = analyze_glove_recording(r.recording, r.calibration, load_scene(s.grasp.scene_file), s.grasp.what.object);
  const std::string json = analysis_json(a);
  for (const char* key : {"\"basic\"", "\"joint_angles_deg\"", "\"contacts\"", "\"medium\"", "\"virtual_fingers\"", "\"opposition\"",
                          "\"cohesive_index\"", "\"concept\"", "\"type\"", "\"confidence\"", "\"rule\"", "\"prehensile\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_EQ(analysis_json(a), json);  // stable
  EXPECT_NE(grasp_snippet_xml(a).find("<grasp object=\"" + s.grasp.what.object + "\" part=\"whole\" hand=\"right\" type=\"" + a.grasp_type + "\"/>"),
            std::string::npos);
  EXPECT_EQ(a.joint_angles_deg.size(), 20u);
  EXPECT_LE(a.penetration_after, load_scene(s.grasp.scene_file).tolerance + 1e-9);
  EXPECT_EQ(a.grasp_class, "power");
  EXPECT_TRUE(a.prehensile);
}

}  // namespace
}  // namespace prehend
