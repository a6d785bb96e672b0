// Classification of synthesised glove recordings (issue 8): the engine's own
// grasps of the main types on several objects and hand sizes, written as
// glove recordings with calibration error and sensor noise, analysed back.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "prehend/analysis/glove.h"
#include "prehend/analysis/grasp_analysis.h"
#include "prehend/analysis/synthesis.h"
#include "prehend/behaviors/grasp_types.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/engine/arm_ik.h"
#include "prehend/engine/collision_world.h"
#include "prehend/engine/draw_list.h"
#include "prehend/engine/hand_sensors.h"
#include "prehend/engine/kinematics.h"
#include "prehend/engine/renderer.h"
#include "prehend/plans/plan.h"
#include "prehend/plans/saved_run.h"
#include "prehend/plans/scene_file.h"

namespace prehend {
namespace {

struct Synthesised {
  SynthesizedGrasp grasp;
  Body body;
};

// One folder per test process: ctest runs the tests of this file in
// parallel, each as its own process, and they synthesise the same scenes.
std::string synthesis_dir() {
  return (std::filesystem::temp_directory_path() / ("prehend_analysis_tests_" + std::to_string(::getpid()))).string();
}

// And it goes when the process ends.
struct SynthesisDirRemover {
  ~SynthesisDirRemover() {
    std::error_code ignored;
    std::filesystem::remove_all(synthesis_dir(), ignored);
  }
} remove_synthesis_dir_at_exit;

// With PREHEND_GLOVE_RUNS=DIR set, each placed grasp's held posture is saved
// as a run folder DIR/NAME (a one-frame run.prehend and its plan), to look at
// with `prehend render DIR/NAME --frames --camera hand --sensors`, and four
// close-ups of the hand are written next to it.
void save_posture_run(const SynthesizedGrasp& g, const Body& body) {
  const char* root = std::getenv("PREHEND_GLOVE_RUNS");
  if (!root || !*root) return;
  const std::filesystem::path scene(g.scene_file);
  const std::filesystem::path dir = std::filesystem::path(root) / scene.stem();
  std::filesystem::create_directories(dir);
  const std::string plan_file = (dir / "plan.xml").string();
  write_file_atomically(plan_file, "<plan version=\"1\" name=\"" + scene.stem().string() + "\" scene=\"" +
                                       std::filesystem::absolute(scene).string() +
                                       "\" human=\"subject\">\n  <wait duration=\"0.1s\"/>\n</plan>\n");
  const Plan plan = load_plan(plan_file);
  // The arm reaches the held wrist pose (the body standing where the scene
  // puts it), so that the hand camera sees the hand, not the body behind it.
  BodyState state(body);
  state.q = g.q_held;
  forward_kinematics(body, state);
  const ArmIk arm(body, body.chain("r_arm"));
  const IkResult reached = arm.solve(state, g.world_from_wrist, state.q);
  forward_kinematics(body, state);
  RecordedFrame frame;
  frame.q = state.q;
  frame.world_from_body = Eigen::Isometry3d::Identity();
  if (reached.status != IkStatus::Converged) {  // else the body carried by the hand
    state.q = g.q_held;
    forward_kinematics(body, state);
    frame.q = g.q_held;
    frame.world_from_body = g.world_from_wrist * state.world_from_joint[body.joint("r_radiocarpal")].inverse();
  }
  for (const SceneObject& o : plan.scene.objects) frame.objects.push_back(o.world_from_object);
  Recording recording;
  recording.frame_time = 0.05;
  recording.frames = {frame, frame};
  recording.frames[1].time = 0.05;
  save_run(dir.string(), plan, body, recording);
  // Close-ups from four sides (the sensors coloured by contact state), to
  // see the grasp without the body in the way: DIR/NAME/{thumb_side, front,
  // little_side, below}.png.
  BodyState shown(body);
  shown.q = frame.q;
  shown.world_from_body = frame.world_from_body;
  forward_kinematics(body, shown);
  CollisionWorld world(plan.scene);
  world.add_sensors(0, hand_sensor_layout(body, 'r'));
  world.update_human(0, shown);
  world.detect();
  DrawOptions options;
  options.sensors = true;
  DrawList list = build_draw_list(body, shown, plan.scene, frame.objects, options, &world);
  const Eigen::Vector3d wrist_at = shown.world_from_joint[body.joint("r_radiocarpal")].translation();
  std::erase_if(list.items, [&](const DrawItem& item) {  // only the hand, its sensors and the object: not the body or the floor
    return (item.world_from_mesh.block<3, 1>(0, 3).cast<double>() - wrist_at).norm() > 0.16;
  });
  const Eigen::Vector3d wrist = shown.world_from_joint[body.joint("r_radiocarpal")].translation();
  const Eigen::Vector3d knuckle = shown.world_from_joint[body.joint("r_metacarpophalangeal_3")].translation();
  const Eigen::Vector3d palm_normal = shown.world_from_joint[body.joint("r_radiocarpal")].linear().col(0);
  const Eigen::Vector3f centre = (0.3 * wrist + 0.7 * knuckle + 0.03 * palm_normal).cast<float>();
  Renderer renderer(640, 480, 4);
  const std::vector<std::pair<std::string, Eigen::Vector3f>> views = {
      {"thumb_side", {0.22f, 0.02f, 0.04f}}, {"front", {-0.04f, 0.06f, 0.22f}}, {"little_side", {-0.22f, 0.02f, 0.04f}},
      {"below", {0.03f, -0.22f, 0.06f}}};
  for (const auto& [view, offset] : views) {
    list.camera.target = centre;
    list.camera.eye = centre + offset;
    list.camera.fov_y_deg = 35.0f;
    write_png((dir / (view + ".png")).string(), renderer.render(list));
  }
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
        // Placed too (size: the disk's radius and height; the card's
        // length, width and thickness).
        {"power-disk", "lid", "cylinder", {0.035, 0.015, 0}},
        {"power-disk", "puck", "cylinder", {0.040, 0.025, 0}},
        {"precision-disk", "cap", "cylinder", {0.030, 0.020, 0}},
        {"precision-disk", "disk", "cylinder", {0.040, 0.025, 0}},
        {"lateral-pinch", "card", "box", {0.060, 0.040, 0.001}},
        {"lateral-pinch", "key", "box", {0.040, 0.022, 0.0025}},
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
        if (is_placed_grasp_type(o.type)) save_posture_run(g, out.back().body);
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
        std::printf("  %-20s hand %.3f seed %u -> %-20s conf %.2f  fingers %zu palm %d conv %+.2f diam %.1f mm opp %s axial %.2f spread %.0f flat %.2f: %s\n",
                    s.grasp.what.grasp_type.c_str(), s.grasp.what.hand_length, seed, got.c_str(), a.confidence,
                    a.touching_fingers.size(), a.palm_touching, a.convergence, a.fitted_diameter * 1000, a.opposition.c_str(),
                    a.axial_push, a.spread_deg, a.flatness, a.rule.c_str());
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
  // And each type on its own: recovered in at least 2/3 of its recordings.
  for (const auto& [type, row] : confusion) {
    int of = 0;
    for (const auto& [got, count] : row) of += count;
    const int right = row.count(type) ? row.at(type) : 0;
    EXPECT_GE(3 * right, 2 * of) << type << ": " << right << " of " << of;
  }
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
