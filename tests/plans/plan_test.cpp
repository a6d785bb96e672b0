#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "prehend/behaviors/grasp_frames.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/engine/error.h"
#include "prehend/engine/kinematics.h"
#include "prehend/plans/plan.h"
#include "prehend/plans/run.h"

namespace prehend {
namespace {

namespace fs = std::filesystem;
const std::string kExamples = PREHEND_SOURCE_DIR "/examples";

// Plans parsed from text next to the examples, so "../assets/..." resolves.
Plan parse(const std::string& body, const std::string& extra_root_attributes = "") {
  const std::string xml = "<plan version=\"1\" scene=\"../assets/scenes/kitchen.xml\"" + extra_root_attributes + ">\n" +
                          body + "\n</plan>\n";
  return parse_plan(xml, "plan.xml", kExamples);
}

void expect_error(const std::string& body, int line, const std::string& words, const std::string& root = "") {
  try {
    (void)parse(body, root);
    FAIL() << "expected an error containing '" << words << "'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("plan.xml:" + std::to_string(line) + ": ", 0), 0u) << e.what();
  }
}

TEST(PlanFile, TakeExpandsToReachGraspLift) {
  const Plan p = parse("<take object=\"glass\"/>");
  ASSERT_EQ(p.root.children.size(), 1u);
  const PlanNode& take = p.root.children[0];
  EXPECT_EQ(take.kind, PlanNode::Kind::Sequence);
  ASSERT_EQ(take.children.size(), 3u);
  EXPECT_EQ(take.children[0].element, "reach");
  EXPECT_EQ(take.children[1].element, "grasp");
  EXPECT_EQ(take.children[2].element, "lift");
  EXPECT_EQ(take.children[0].param("part").text, "body");  // the glass's first part
  EXPECT_EQ(take.children[0].param("hand").text, "right");
  EXPECT_NE(take.note.find("auto: right hand"), std::string::npos) << take.note;
  EXPECT_NE(take.note.find("→ medium-wrap (power: 0.25 kg ≥ 0.20 kg"), std::string::npos) << take.note;
  EXPECT_DOUBLE_EQ(take.children[2].param("height").number, 0.1);
  EXPECT_EQ(p.human, "alice");
}

TEST(PlanFile, AutoHandTakesTheObjectsSide) {
  const Plan p = parse("<reach object=\"bottle\"/>");
  EXPECT_EQ(p.root.children[0].param("hand").text, "left");  // the bottle stands on the left
  // Later steps without an object use the hand used last.
  const Plan q = parse("<take object=\"bottle\"/>\n<place/>");
  EXPECT_EQ(q.root.children[1].param("hand").text, "left");
}

TEST(PlanFile, UnitsAndStart) {
  const Plan p = parse("<parallel start=\"500ms\"><wait duration=\"1.5s\"/><wait duration=\"250ms\"/></parallel>");
  EXPECT_DOUBLE_EQ(p.root.children[0].start_delay, 0.5);
  EXPECT_DOUBLE_EQ(p.root.children[0].children[1].param("duration").number, 0.25);
}

TEST(PlanFile, UnknownElement) {
  expect_error("<sequence>\n  <juggle object=\"glass\"/>\n</sequence>", 3, "unknown element <juggle> (allowed: sequence, parallel, take, reach");
}

TEST(PlanFile, UnknownAttribute) {
  expect_error("<take object=\"glass\" speed=\"fast\"/>", 2, "unknown attribute 'speed' on <take> (allowed: start, object, part");
}

TEST(PlanFile, CameraIsOneOfThePresets) {
  EXPECT_EQ(parse("<take object=\"glass\"/>", " camera=\"follow\"").camera, "follow");
  EXPECT_EQ(parse("<take object=\"glass\"/>").camera, "");
  expect_error("<take object=\"glass\"/>", 1, "camera must be one of front, side, hand, follow; got 'drone'", " camera=\"drone\"");
}

TEST(PlanFile, MissingObject) { expect_error("<grasp hand=\"right\"/>", 2, "<grasp> needs the attribute 'object'"); }

TEST(PlanFile, UnknownObjectListsTheScenesObjects) {
  expect_error("<take object=\"cup\"/>", 2, "no object 'cup' in the scene (objects: counter, glass, mug, bottle, pen, ball, coin)");
}

TEST(PlanFile, UnknownPart) {
  expect_error("\n<take object=\"mug\" part=\"spout\"/>", 3, "object 'mug' has no part 'spout' (parts: body, handle)");
}

TEST(PlanFile, BadHand) { expect_error("<take object=\"glass\" hand=\"third\"/>", 2, "attribute 'hand' must be right, left, both or auto, got 'third'"); }

TEST(PlanFile, BothHandsSplitIntoParallelSteps) {
  const Plan p = parse("<take object=\"glass\" hand=\"both\"/>");
  const PlanNode& take = p.root.children[0];
  ASSERT_EQ(take.children.size(), 3u);
  for (const PlanNode& step : take.children) {
    ASSERT_EQ(step.kind, PlanNode::Kind::Parallel) << step.label;
    ASSERT_EQ(step.children.size(), 2u);
    EXPECT_EQ(step.children[0].param("hand").text, "right");
    EXPECT_EQ(step.children[1].param("hand").text, "left");
  }
  EXPECT_TRUE(take.children[1].children[0].params.count("bimanual"));
  expect_error("<take object=\"glass\" hand=\"both\"/>\n<place hand=\"both\"/>", 3, "<place> with both hands is not supported yet");
}

TEST(PlanFile, UnknownGraspType) { expect_error("<grasp object=\"glass\" type=\"lasso\"/>", 2, "unknown grasp type 'lasso' (known: large-diameter-wrap, medium-wrap,"); }

TEST(PlanFile, DurationWithAWrongUnit) {
  expect_error("<wait duration=\"3 kg\"/>", 2, "attribute 'duration': expected a duration, got '3 kg' (kg is a unit of mass)");
}

TEST(PlanFile, ZeroDuration) { expect_error("<wait duration=\"0\"/>", 2, "attribute 'duration' must be a positive duration"); }

TEST(PlanFile, NegativeStart) { expect_error("<wait duration=\"1\" start=\"-1s\"/>", 2, "attribute 'start' must not be negative"); }

TEST(PlanFile, EmptySequence) { expect_error("<sequence>\n</sequence>", 2, "<sequence> is empty"); }

TEST(PlanFile, UnknownHuman) { expect_error("<wait duration=\"1\"/>", 1, "no human 'zoe' in scene", " human=\"zoe\""); }

TEST(PlanFile, WrongVersionAndMissingScene) {
  try {
    (void)parse_plan("<plan version=\"3\" scene=\"x.xml\"><wait duration=\"1\"/></plan>", "plan.xml", kExamples);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unsupported plan version '3'"), std::string::npos);
  }
  try {
    (void)parse_plan("<plan version=\"1\" scene=\"nope.xml\">\n<wait duration=\"1\"/></plan>", "plan.xml", kExamples);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_NE(std::string(e.what()).find("nope.xml' not found"), std::string::npos);
  }
}

TEST(PlanSchema, CommittedSchemaIsTheGeneratedOne) {
  std::ifstream in(PREHEND_SOURCE_DIR "/plans/schema/plan.xsd");
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), plan_schema()) << "regenerate: build/cli/prehend schema plan > plans/schema/plan.xsd";
  for (const BehaviorSpec& s : behavior_registry())
    EXPECT_NE(text.str().find("<xs:complexType name=\"" + s.element + "\">"), std::string::npos) << s.element;
}

// ------------------------------------------------------------ running plans

const RunResult& take_glass() {
  static const Plan plan = load_plan(kExamples + "/take_glass.xml");
  static const RunResult result = run_plan(plan);
  return result;
}

TEST(TakeGlass, SucceedsWithEveryFingerOnTheGlass) {
  const RunResult& r = take_glass();
  ASSERT_TRUE(r.success) << r.failure;
  ASSERT_EQ(r.grasps.size(), 1u);
  const GraspRecord& g = r.grasps[0];
  EXPECT_EQ(g.object, "glass");
  EXPECT_EQ(g.touching_fingers, (std::vector<int>{1, 2, 3, 4, 5}));
  // The palm was drawn onto the glass: it opposes the fingers, and the grasp holds.
  EXPECT_TRUE(std::any_of(g.contacts.begin(), g.contacts.end(), [](const GraspContact& c) { return c.finger == 0; }));
  EXPECT_TRUE(g.force_closure);
  EXPECT_GT(g.epsilon, 0.02);
  for (const GraspContact& c : g.contacts) {
    EXPECT_LE(c.contact.depth, 0.002) << c.sensor;
    EXPECT_GT(c.contact.normal.norm(), 0.99);
  }
  EXPECT_LE(r.recording.max_penetration(), 0.002);
  EXPECT_EQ(r.recording.limit_violations(r.body), 0);
  // The glass went up with the hand: 10 cm.
  const double before = r.recording.frames.front().objects[1].translation().y();
  const double after = r.recording.frames.back().objects[1].translation().y();
  EXPECT_NEAR(after - before, 0.10, 0.01);
}

// The speed (m/s) of a point fixed to `joint` between the recorded frames
// from `from` to `to` (s), by forward kinematics, with the time of the frame
// each speed ends at.
struct PointSpeeds {
  std::vector<double> speed, time;
};
PointSpeeds point_speeds(const RunResult& r, JointId joint, const Eigen::Vector3d& point, double from, double to) {
  PointSpeeds out;
  BodyState s(r.body);
  Eigen::Vector3d last = Eigen::Vector3d::Zero();
  bool first = true;
  for (const RecordedFrame& f : r.recording.frames) {
    if (f.time < from - 1e-9 || f.time > to + 1e-9) continue;
    s.q = f.q;
    s.world_from_body = f.world_from_body;
    forward_kinematics(r.body, s);
    const Eigen::Vector3d p = s.world_from_joint[joint] * point;
    if (!first) {
      out.speed.push_back((p - last).norm() / r.recording.frame_time);
      out.time.push_back(f.time);
    }
    first = false;
    last = p;
  }
  return out;
}

TEST(TakeGlass, HandSpeedDuringTheReachIsBellShaped) {
  const RunResult& r = take_glass();
  const BehaviorReport& reach = r.behaviors.at(0);
  ASSERT_EQ(reach.type, "reach");
  // The hand's reference point (the palm frame the reach moves), not the wrist.
  const std::vector<double> speed =
      point_speeds(r, r.body.joint("r_radiocarpal"), palm_frame(r.body, 'r').translation(), reach.start, reach.end).speed;
  ASSERT_GT(speed.size(), 100u);
  const auto peak = std::max_element(speed.begin(), speed.end()) - speed.begin();
  const double at = double(peak) / double(speed.size());
  EXPECT_GT(at, 0.3);
  EXPECT_LT(at, 0.7);
  // One peak: rising before it and falling after it, allowing 15% ripple
  // (the arm's IK lags the path by a few ticks where it nears a joint limit).
  const double top = speed[peak];
  double high = 0.0;
  for (long i = 0; i < peak; ++i) {
    high = std::max(high, speed[i]);
    EXPECT_GE(speed[i] + 0.15 * top, high) << "dip before the peak at " << i;
  }
  double low = top;
  for (std::size_t i = peak; i < speed.size(); ++i) {
    low = std::min(low, speed[i]);
    EXPECT_LE(speed[i], low + 0.15 * top) << "second rise at " << i;
  }
  EXPECT_LT(speed.front(), 0.1 * top);
  EXPECT_LT(speed.back(), 0.1 * top);
}

TEST(TakeGlass, SamePlanGivesByteIdenticalOutputs) {
  const Plan plan = load_plan(kExamples + "/take_glass.xml");
  const fs::path dir = fs::temp_directory_path() / "prehend_determinism";
  fs::create_directories(dir);
  std::string first_tracks, first_report;
  for (int run = 0; run < 2; ++run) {
    const RunResult r = run_plan(plan);
    write_tracks_csv((dir / "tracks.csv").string(), r.body, r.recording);
    std::ifstream in(dir / "tracks.csv");
    std::ostringstream text;
    text << in.rdbuf();
    if (run == 0) {
      first_tracks = text.str();
      first_report = report_json(plan, r);
    } else {
      EXPECT_EQ(text.str(), first_tracks);
      EXPECT_EQ(report_json(plan, r), first_report);
    }
  }
  EXPECT_GT(first_tracks.size(), 10000u);
  fs::remove_all(dir);
}

TEST(Examples, MoveTheGlassAndPutItDown) {
  const Plan plan = load_plan(kExamples + "/move_glass.xml");
  const RunResult r = run_plan(plan);
  ASSERT_TRUE(r.success) << r.failure;
  const Eigen::Vector3d start = r.recording.frames.front().objects[1].translation();
  const Eigen::Vector3d end = r.recording.frames.back().objects[1].translation();
  EXPECT_NEAR(end.x() - start.x(), 0.15, 0.015);  // moved 15 cm to the left
  // Standing on the counter again: its lowest rim point on the top, tilted a few degrees at most.
  const Eigen::Matrix3d tilt = r.recording.frames.back().objects[1].linear();
  EXPECT_GT(tilt(1, 1), std::cos(10.0 * 3.14159265358979 / 180.0));
  const double rim = 0.036 * std::sqrt(1.0 - tilt(1, 1) * tilt(1, 1));  // how far the rim's lowest point is below the origin
  EXPECT_NEAR(end.y() - rim, 0.90, 0.001);
  EXPECT_LE(r.recording.max_penetration(), plan.scene.tolerance + kBreachSlack);
  EXPECT_EQ(r.recording.limit_violations(r.body), 0);
}

class ExamplePlans : public ::testing::TestWithParam<const char*> {};

TEST_P(ExamplePlans, SucceedWithoutPenetrationOrLimitViolations) {
  const Plan plan = load_plan(kExamples + "/" + GetParam());
  const RunResult r = run_plan(plan);
  ASSERT_TRUE(r.success) << r.failure;
  ASSERT_FALSE(r.grasps.empty());
  EXPECT_GE(r.grasps[0].touching_fingers.size(), 4u);
  EXPECT_LE(r.recording.max_penetration(), plan.scene.tolerance + kBreachSlack);
  EXPECT_EQ(r.recording.limit_violations(r.body), 0);
}

// No arm or trunk joint jumps between ticks in any example. Tracking IK
// that did not converge once swung a shoulder 24 deg in a tick while setting
// the mug down, and a withdraw towards an unreachable goal swung a wrist
// 29 deg; converged tracking reaches up to about 8 deg where a wrist joint
// runs into its limit mid-reach (see docs/motion.md).
class EveryExample : public ::testing::TestWithParam<const char*> {};
constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST_P(EveryExample, ArmsAndTrunkNeverJump) {
  const Plan plan = load_plan(kExamples + "/" + GetParam());
  const RunResult r = run_plan(plan);
  ASSERT_TRUE(r.success) << r.failure;
  std::vector<DofId> watched;
  for (DofId d = 0; d < r.body.dof_count(); ++d) {
    const std::string& n = r.body.dof_name(d);
    for (const char* joint : {"shoulder", "elbow", "radiocarpal", "sternoclavicular", "vl1", "vt6"})
      if (n.find(joint) != std::string::npos) watched.push_back(d);
  }
  ASSERT_EQ(watched.size(), 2u * 9u + 2u * 3u);  // both arms, two spine joints
  double worst = 0.0;
  std::string where;
  const auto& frames = r.recording.frames;
  for (std::size_t i = 1; i < frames.size(); ++i)
    for (DofId d : watched) {
      const double step = std::abs(frames[i].q[d] - frames[i - 1].q[d]);
      if (step > worst) {
        worst = step;
        where = r.body.dof_name(d) + " at " + std::to_string(frames[i].time) + " s";
      }
    }
  EXPECT_LT(worst, 8.5 * kDeg) << worst / kDeg << " deg in a tick, " << where;
}

// Every reach moves within what people do (docs/motion.md), as the run's
// motion figures measure it from the recorded frames (motion_metrics.h):
// the wrist's speed peaks before the middle of the movement, the hand
// decelerating for longer than it accelerates (Jeannerod 1984; Marteniuk
// et al. 1987: a grasp's longer deceleration); the movement takes a
// plausible time; no arm or trunk joint turns faster than 300 deg/s and no
// frame's step is more than twice its neighbours'.
TEST_P(EveryExample, ReachesMoveWithinHumanRanges) {
  const Plan plan = load_plan(kExamples + "/" + GetParam());
  const RunResult r = run_plan(plan);
  ASSERT_TRUE(r.success) << r.failure;
  int reaches = 0;
  for (const BehaviorReport& b : r.behaviors) {
    if (b.type != "reach") continue;
    ASSERT_TRUE(b.motion.has_value()) << b.path;
    ++reaches;
    const ReachMotion& m = *b.motion;
    EXPECT_GT(m.peak_share, 0.35) << b.path;
    EXPECT_LT(m.peak_share, 0.485) << b.path;
    EXPECT_GT(m.movement_time, 0.6) << b.path;
    EXPECT_LT(m.movement_time, 1.5) << b.path;
    EXPECT_LE(m.fastest_joint, 300.0) << b.path << ": " << m.fastest_dof << " at " << m.fastest_time << " s";
    EXPECT_LE(m.worst_spike, 2.0) << b.path << ": " << m.spike_dof << " at " << m.spike_time << " s";
  }
  EXPECT_GT(reaches, 0);
}

INSTANTIATE_TEST_SUITE_P(Examples, EveryExample,
                         ::testing::Values("take_glass.xml", "move_glass.xml", "pinch_pen.xml", "take_ball.xml",
                                           "take_bottle.xml", "take_hammer.xml", "take_mug.xml", "carry_box.xml",
                                           "press_button.xml", "take_glass_clutter.xml", "take_flashlight.xml",
                                           "mug_then_glass.xml", "take_coin.xml", "take_glass_step.xml"));

// A coin and a key lying flat on the desk, lower than a fingertip is thick:
// thumb and index come down beside them onto the desk and slide onto the
// edges, never deeper than the tolerance.
TEST(Examples, ACoinAndAKeyArePinchedFromTheDesk) {
  for (const char* object : {"coin", "key"}) {
    SCOPED_TRACE(object);
    // Their pinch would slip (the fingertips meet the edges from above: a
    // known gap, docs/grasp-quality.md): by default the take fails and says
    // so; slip="report" lifts it all the same.
    const std::string take = std::string("<take object=\"") + object + "\" height=\"8cm\"/></plan>";
    const RunResult strict = run_plan(parse_plan(
        "<plan version=\"1\" scene=\"../assets/scenes/desk_coin.xml\" time_limit=\"10s\">" + take, "t.xml", kExamples));
    EXPECT_FALSE(strict.success);
    EXPECT_NE(strict.failure.find("cannot hold: would slip: the "), std::string::npos) << strict.failure;
    const Plan plan = parse_plan(
        "<plan version=\"1\" scene=\"../assets/scenes/desk_coin.xml\" slip=\"report\" time_limit=\"10s\">" + take, "t.xml",
        kExamples);
    const RunResult r = run_plan(plan);
    ASSERT_TRUE(r.success) << r.failure;
    ASSERT_EQ(r.grasps.size(), 1u);
    ASSERT_TRUE(r.grasps[0].holding.has_value());
    EXPECT_FALSE(r.grasps[0].holding->holds);
    EXPECT_EQ(r.grasps[0].type, "thumb-index-pinch") << "lying flat, pinched by its edges";
    EXPECT_EQ(r.grasps[0].touching_fingers, (std::vector<int>{1, 2}));
    EXPECT_LE(r.recording.max_penetration(), plan.scene.tolerance + kBreachSlack);
    const ObjectId id = static_cast<ObjectId>(plan.scene.find_object(object) - plan.scene.objects.data());
    EXPECT_NEAR(r.recording.frames.back().objects[id].translation().y() - r.recording.frames.front().objects[id].translation().y(),
                0.08, 0.01);  // lifted 8 cm
  }
}

// A plan may name one hand for what only two can hold: the take refuses,
// with the reason, before the hand moves.
TEST(Plans, OneHandCannotHoldTheLargeBoxTwoHandsDo) {
  const Plan plan = parse_plan("<plan version=\"1\" scene=\"../assets/scenes/workshop.xml\" time_limit=\"10s\">"
                               "<take object=\"large_box\" hand=\"right\"/></plan>",
                               "t.xml", kExamples);
  const RunResult r = run_plan(plan);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.failure.find("take[large_box]/reach: cannot hold: 'large_box' is too large for one hand"), std::string::npos)
      << "refused before the hand moves: " << r.failure;
  EXPECT_NE(r.failure.find("take it with both hands"), std::string::npos) << r.failure;
  EXPECT_TRUE(r.grasps.empty()) << "it never closed on the box";
  // Both hands take it, past the racket beside it: the two reaches plan
  // with the same trunk lean, so neither moves the other off its path.
  // The two hands' fingertips on its sides hold its 6 kg (a known gap:
  // without the palms on, not a push of a fifth of it as well), so with
  // slip="report" they lift it.
  const Plan both = parse_plan("<plan version=\"1\" scene=\"../assets/scenes/workshop.xml\" slip=\"report\" time_limit=\"10s\">"
                               "<take object=\"large_box\" hand=\"both\"/></plan>",
                               "t.xml", kExamples);
  const RunResult b = run_plan(both);
  EXPECT_TRUE(b.success) << b.failure;
  ASSERT_EQ(b.grasps.size(), 2u);
  const GraspRecord& second = b.grasps[0].holding ? b.grasps[0] : b.grasps[1];
  ASSERT_TRUE(second.holding.has_value()) << "judged once both hands are on";
  EXPECT_GE(second.holding->capacity, second.holding->weight);
  EXPECT_GT(second.wrench.size(), b.grasps[0].contacts.size()) << "both hands' contacts";
  EXPECT_LE(b.recording.max_penetration(), both.scene.tolerance + kBreachSlack);
}

// The largest hip-hinge flexion (deg) of a run, and how far any ankle
// moved from where it stood at the start (m).
std::pair<double, double> hinge_and_foot_travel(const RunResult& r) {
  const Body& body = r.body;
  const DofId hinge = body.dof("humanoid_root.flexion");
  BodyState s(body);
  double most = 0.0, travel = 0.0;
  std::vector<Eigen::Vector3d> start;
  for (const RecordedFrame& f : r.recording.frames) {
    s.q = f.q;
    s.world_from_body = f.world_from_body;
    forward_kinematics(body, s);
    most = std::max(most, f.q[hinge] * 180.0 / std::numbers::pi);
    std::vector<Eigen::Vector3d> ankles;
    for (const char* j : {"r_talocrural", "l_talocrural"}) ankles.push_back(s.world_from_joint[body.joint(j)].translation());
    if (start.empty()) start = ankles;
    for (std::size_t k = 0; k < ankles.size(); ++k) travel = std::max(travel, (ankles[k] - start[k]).norm());
  }
  return {most, travel};
}

TEST(Plans, ATallPersonBendsFromTheHipsForALowTableAndNotForAGlassInReach) {
  const Plan low = load_plan(std::string(PREHEND_SOURCE_DIR) + "/tests/scenarios/plans/body_205_hand220_glass_low.xml");
  const RunResult r = run_plan(low);
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_LE(r.recording.max_penetration(), low.scene.tolerance + kBreachSlack);
  const auto [hinged, feet_moved] = hinge_and_foot_travel(r);
  EXPECT_GT(hinged, 10.0) << "the spine alone does not reach the glass at his knee height";
  EXPECT_LT(feet_moved, 1e-9) << "the feet stay where they stand";
  // The glass within reach of the spine's lean: no hip hinge.
  const Plan glass = load_plan(kExamples + "/take_glass.xml");
  const RunResult g = run_plan(glass);
  ASSERT_TRUE(g.success) << g.failure;
  EXPECT_EQ(hinge_and_foot_travel(g).first, 0.0);
}

// A plan of `body` on one of the scenario suite's scenes, run: it must
// succeed, never deeper than the tolerance.
std::pair<Plan, RunResult> run_on_scenario_scene(const std::string& scene, const std::string& body) {
  Plan plan = parse_plan("<plan version=\"1\" scene=\"../scenes/" + scene + "\" time_limit=\"20s\">" + body + "</plan>",
                         "t.xml", std::string(PREHEND_SOURCE_DIR) + "/tests/scenarios/plans");
  RunResult r = run_plan(plan);
  EXPECT_TRUE(r.success) << r.failure;
  EXPECT_LE(r.recording.max_penetration(), plan.scene.tolerance + kBreachSlack);
  return {std::move(plan), std::move(r)};
}

TEST(Plans, ATallPersonSetsTheGlassDownOnALowTableAndStandsUpAgain) {
  // The place bends from the hips again where the spine alone does not get
  // the glass down; the retract brings the trunk and hips back upright.
  const auto [plan, r] = run_on_scenario_scene(
      "body_205_table70.xml", "<take object=\"glass\" height=\"5cm\"/><move offset=\"0 0 -10cm\"/><place/><retract/>");
  ASSERT_TRUE(r.success);
  const auto [hinged, feet_moved] = hinge_and_foot_travel(r);
  EXPECT_GT(hinged, 10.0);
  EXPECT_LT(feet_moved, 1e-9);
  const Eigen::VectorXd& end = r.recording.frames.back().q;
  for (DofId d : trunk_flexion_dofs(r.body)) EXPECT_NEAR(end[d], 0.0, 1e-9) << r.body.dof_name(d);
}

TEST(Plans, ARightHandReachesAcrossTheBodyByTurningTheTrunkNotBendingFromTheHips) {
  // A glass 35 cm to the left: the spine's leans alone get the right hand
  // nowhere near; a person turns towards it (before this, the planner bent
  // 110 deg from the hips). The retract turns the trunk back.
  const auto [plan, r] =
      run_on_scenario_scene("dining_table_across.xml", "<take object=\"glass\" hand=\"right\"/><place/><retract/>");
  ASSERT_TRUE(r.success);
  EXPECT_NE(r.behaviors.at(0).detail.find("turned"), std::string::npos) << r.behaviors.at(0).detail;
  const DofId hinge = r.body.dof("humanoid_root.flexion"), vt6 = r.body.dof("vt6.twist");
  double most_twist = 0.0, most_hinge = 0.0;
  for (const RecordedFrame& f : r.recording.frames) {
    most_twist = std::max(most_twist, f.q[vt6]);
    most_hinge = std::max(most_hinge, std::abs(f.q[hinge]));
  }
  EXPECT_GT(most_twist, 10.0 * kDeg) << "turned to the left";
  EXPECT_EQ(most_hinge, 0.0);
  for (DofId d : {r.body.dof("vl1.twist"), vt6}) EXPECT_NEAR(r.recording.frames.back().q[d], 0.0, 1e-9);
}

TEST(Plans, AGlassCarriedAcrossTheBodyStaysUprightWhileTheHandTurns) {
  // A 1.60 m woman moves glass A 20 cm towards her midline and sets it
  // down: her wrist's deviation reaches its limit, so the hand turns about
  // the vertical on the way (plan_carry), the glass upright throughout.
  const auto [plan, r] =
      run_on_scenario_scene("seq_table_160.xml", "<take object=\"glass_a\" hand=\"right\" height=\"5cm\"/><move offset=\"20cm 0 0\"/><place/>");
  ASSERT_TRUE(r.success);
  const ObjectId glass = 1;
  ASSERT_EQ(plan.scene.objects[glass].name, "glass_a");
  double worst_tilt = 0.0, turned = 0.0;
  const Eigen::Matrix3d start = r.recording.frames.front().objects.at(glass).linear();
  for (const RecordedFrame& f : r.recording.frames) {
    const Eigen::Matrix3d now = f.objects.at(glass).linear();
    worst_tilt = std::max(worst_tilt, std::acos(std::clamp(now.col(1).dot(Eigen::Vector3d::UnitY()), -1.0, 1.0)));
    turned = std::max(turned, Eigen::AngleAxisd(now * start.transpose()).angle());
  }
  EXPECT_LT(worst_tilt, 10.5 * kDeg) << "the glass's axis from the vertical";
  EXPECT_GT(turned, 5.0 * kDeg) << "the hand turned the glass about the vertical";
  const Eigen::Vector3d end = r.recording.frames.back().objects.at(glass).translation();
  EXPECT_NEAR(end.x(), 0.05, 0.02) << "20 cm from x = -0.15";
  EXPECT_NEAR(end.y(), 0.75, 1e-3) << "on the table";
}

TEST(Plans, AGlassBeyondTheArmIsTakenAfterTwoStepsAndTheRetractStepsBack) {
  // A glass 1.10 m to the right on a long counter: two steps to the right,
  // the feet set down and never sliding; after the place and the retract,
  // two steps back to where he stood.
  const auto [plan, r] = run_on_scenario_scene("long_counter_step.xml", "<take object=\"glass\"/><place/><retract/>");
  ASSERT_TRUE(r.success);
  EXPECT_NE(r.behaviors.at(0).detail.find("2 steps"), std::string::npos) << r.behaviors.at(0).detail;
  const Body& body = r.body;
  BodyState s(body);
  std::vector<std::array<Eigen::Vector3d, 2>> ankles;
  double farthest = 0.0;
  const Eigen::Vector3d home = r.recording.frames.front().world_from_body.translation();
  for (const RecordedFrame& f : r.recording.frames) {
    s.q = f.q;
    s.world_from_body = f.world_from_body;
    forward_kinematics(body, s);
    ankles.push_back({s.world_from_joint[body.joint("r_talocrural")].translation(),
                      s.world_from_joint[body.joint("l_talocrural")].translation()});
    farthest = std::max(farthest, (f.world_from_body.translation() - home).norm());
  }
  EXPECT_GT(farthest, 0.3) << "stepped towards the glass";
  EXPECT_LT((r.recording.frames.back().world_from_body.translation() - home).norm(), 1e-9) << "and back";
  // A foot on the floor does not move: from one tick to the next, a foot at
  // the floor's height (its start's) either stays put or is leaving it.
  const double floor_y = ankles.front()[0].y();
  int lifts = 0;
  for (std::size_t i = 1; i < ankles.size(); ++i)
    for (int k = 0; k < 2; ++k) {
      EXPECT_GT(ankles[i][k].y(), floor_y - 1e-9) << "a foot below the floor at frame " << i;
      const bool down_before = ankles[i - 1][k].y() < floor_y + 1e-9, down_now = ankles[i][k].y() < floor_y + 1e-9;
      if (down_before && down_now) {
        EXPECT_LT((ankles[i][k] - ankles[i - 1][k]).norm(), 1e-9) << "slid at frame " << i;
      }
      lifts += down_before && !down_now;
    }
  EXPECT_EQ(lifts, 8) << "each foot lifted twice going there and twice coming back";
}


TEST(Plans, AHammerOverTheBenchsEdgeIsSetDownOnTheBenchNotOnItsOverhang) {
  // The handle sticks out 10 cm over the front edge and sags below the
  // bench's top there: the head and the handle over the bench land on it.
  const auto [plan, r] = run_on_scenario_scene("seq_workshop.xml", "<take object=\"hammer\" part=\"handle\"/><place/>");
  ASSERT_TRUE(r.success);
  const ObjectId hammer = 1, bench = 0;
  ASSERT_EQ(plan.scene.objects[hammer].name, "hammer");
  ASSERT_EQ(plan.scene.objects[bench].name, "table");
  const Eigen::Isometry3d at = r.recording.frames.back().objects.at(hammer);
  const auto& mesh = *std::get<std::shared_ptr<const TriangleMesh>>(plan.scene.objects[hammer].shape);
  const Eigen::AlignedBox3d top = placed_bounds(plan.scene.objects[bench].shape, plan.scene.objects[bench].world_from_object);
  double lowest_over_bench = 1e9, lowest = 1e9;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    const Eigen::Vector3d w = at * v;
    lowest = std::min(lowest, w.y());
    if (w.z() >= top.min().z() && w.z() <= top.max().z()) lowest_over_bench = std::min(lowest_over_bench, w.y());
  }
  EXPECT_NEAR(lowest_over_bench, top.max().y(), 1e-3) << "resting on the bench, neither floating nor sunk";
  EXPECT_LT(lowest, top.max().y() - 1e-3) << "the overhang reaches lower than the top (what the test is about)";
}

TEST(Examples, TheBallIsHeldInForceClosure) {
  const Plan plan = load_plan(kExamples + "/take_ball.xml");
  const RunResult r = run_plan(plan);
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_TRUE(r.grasps.at(0).force_closure);
  EXPECT_GT(r.grasps.at(0).epsilon, 0.0);
  EXPECT_GT(r.grasps.at(0).volume, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Kitchen, ExamplePlans,
                         ::testing::Values("take_ball.xml", "take_mug.xml", "take_bottle.xml"));

TEST(Examples, TakeTheHammerByItsHandle) {
  const Plan plan = load_plan(kExamples + "/take_hammer.xml");
  const RunResult r = run_plan(plan);
  ASSERT_TRUE(r.success) << r.failure;
  ASSERT_EQ(r.grasps.size(), 1u);
  const GraspRecord& g = r.grasps[0];
  EXPECT_EQ(g.part, "handle");
  // A wrap: every finger round the handle, where it sticks out over the bench.
  EXPECT_EQ(g.touching_fingers, (std::vector<int>{1, 2, 3, 4, 5}));
  const Eigen::Isometry3d hammer = r.recording.frames.front().objects[1];
  for (const GraspContact& c : g.contacts) {
    const Eigen::Vector3d local = hammer.inverse() * c.contact.point;  // handle along local x, -0.15 .. 0.15 m
    EXPECT_LT(local.x(), 0.15 + 0.002) << c.sensor << " is on the head, not the handle";
    if (c.finger >= 2) {
      EXPECT_LT(c.contact.point.z(), 0.12) << c.sensor << " is over the bench, not past its edge";
    }
  }
  EXPECT_LE(r.recording.max_penetration(), plan.scene.tolerance + kBreachSlack);
  EXPECT_EQ(r.recording.limit_violations(r.body), 0);
  const double lifted = r.recording.frames.back().objects[1].translation().y() - hammer.translation().y();
  EXPECT_NEAR(lifted, 0.10, 0.01);
  // The automatic choice: a power grasp (0.6 kg) round a 30 mm handle.
  EXPECT_EQ(g.type, "small-diameter-wrap");
  // Its contacts hold it, with a push of a fifth of its weight any way.
  ASSERT_TRUE(g.holding.has_value());
  EXPECT_TRUE(g.holding->holds);
  EXPECT_GT(g.holding->margin, g.holding->required_margin);
}

// Where the pre-shape at the part meets the part (the thenar against the
// can), the dichotomy search (paper 001 §4.3) stands the palm off by the
// least that clears it, to 1 mm, not by a fixed step.
TEST(Plans, AStandOffIsTheLeastThatClearsThePart) {
  const Plan plan = load_plan(std::string(PREHEND_SOURCE_DIR) + "/tests/scenarios/plans/position_right_wide_48cm.xml");
  const RunResult r = run_plan(plan);
  ASSERT_TRUE(r.success) << r.failure;
  std::string reach_detail;
  for (const auto& b : r.behaviors)
    if (b.type == "reach") reach_detail = b.detail;
  const std::size_t at = reach_detail.find("standing off ");
  ASSERT_NE(at, std::string::npos) << reach_detail;
  const int mm = std::stoi(reach_detail.substr(at + 13));
  EXPECT_GE(mm, 1);
  EXPECT_LE(mm, 5) << reach_detail;
}

TEST(Examples, PinchThePen) {
  const Plan plan = load_plan(kExamples + "/pinch_pen.xml");
  const RunResult r = run_plan(plan);
  ASSERT_TRUE(r.success) << r.failure;
  ASSERT_EQ(r.grasps.size(), 1u);
  // A known gap (the example says so, with slip="report"): the pads meet the
  // barrel above its middle and apart along it, and would let it slip.
  ASSERT_TRUE(r.grasps[0].holding.has_value());
  EXPECT_FALSE(r.grasps[0].holding->holds);
  EXPECT_FALSE(plan.grasps_must_hold);
  EXPECT_EQ(r.grasps[0].type, "thumb-index-pinch");
  EXPECT_EQ(r.grasps[0].touching_fingers, (std::vector<int>{1, 2}));  // thumb and index only
  for (const GraspContact& c : r.grasps[0].contacts) EXPECT_NE(c.finger, 0) << "the palm must not touch in a pinch";
  EXPECT_LE(r.recording.max_penetration(), plan.scene.tolerance + kBreachSlack);
  EXPECT_EQ(r.recording.limit_violations(r.body), 0);
  EXPECT_NEAR(r.recording.frames.back().objects[4].translation().y() - r.recording.frames.front().objects[4].translation().y(),
              0.08, 0.01);  // lifted 8 cm
}

TEST(Examples, CarryTheBoxWithBothHands) {
  const Plan plan = load_plan(kExamples + "/carry_box.xml");
  const RunResult r = run_plan(plan);
  ASSERT_TRUE(r.success) << r.failure;
  ASSERT_EQ(r.grasps.size(), 2u);
  EXPECT_NE(r.grasps[0].side, r.grasps[1].side);
  // Neither hand alone holds it; together they do.
  EXPECT_TRUE(r.grasps[0].force_closure);
  EXPECT_GT(r.grasps[0].epsilon, 0.0);
  double highest = 0.0;
  for (const RecordedFrame& f : r.recording.frames) highest = std::max(highest, f.objects[1].translation().y());
  EXPECT_NEAR(highest - 1.075, 0.08, 0.01);                                     // lifted 8 cm
  EXPECT_NEAR(r.recording.frames.back().objects[1].translation().y(), 1.075, 0.002);  // and set down again
  EXPECT_LE(r.recording.max_penetration(), plan.scene.tolerance + kBreachSlack);
  EXPECT_EQ(r.recording.limit_violations(r.body), 0);
}

// Clutter: a box stands in front of the glass and a bottle beside it. The
// reach goes round them (the motion planner), every finger closes on the
// glass, nothing goes deeper than the tolerance, and a second run in the same
// process (the planner's generators seeded per query) is identical.
TEST(Examples, TakeTheGlassBehindTheBox) {
  const Plan plan = load_plan(kExamples + "/take_glass_clutter.xml");
  const RunResult r = run_plan(plan);
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_NE(r.behaviors.at(0).detail.find("round what was in the way"), std::string::npos) << r.behaviors.at(0).detail;
  ASSERT_EQ(r.grasps.size(), 1u);
  EXPECT_EQ(r.grasps[0].touching_fingers, (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_LE(r.recording.max_penetration(), plan.scene.tolerance + kBreachSlack);
  const RunResult again = run_plan(plan);
  ASSERT_EQ(again.recording.frames.size(), r.recording.frames.size());
  for (std::size_t i = 0; i < r.recording.frames.size(); ++i)
    ASSERT_EQ(again.recording.frames[i].q, r.recording.frames[i].q) << "frame " << i;
}

// A sequence of two takes: the second reach starts from wherever the place
// left the arm, not from rest.
TEST(Examples, TheMugThenTheGlassWithOneHand) {
  const Plan plan = load_plan(kExamples + "/mug_then_glass.xml");
  const RunResult r = run_plan(plan);
  ASSERT_TRUE(r.success) << r.failure;
  ASSERT_EQ(r.grasps.size(), 2u);
  EXPECT_EQ(r.grasps[0].object, "mug");
  EXPECT_EQ(r.grasps[1].object, "glass");
  EXPECT_LE(r.recording.max_penetration(), plan.scene.tolerance + kBreachSlack);
}

// A run that drives a hand into the scene is a failure, named with the
// behaviour, the sensor, the object and the time (paper 002 §4.3, "collides").
TEST(Plans, DrivingTheHandIntoTheCounterFailsTheRun) {
  const Plan plan = parse_plan(R"(<plan version="1" scene="../assets/scenes/kitchen.xml" time_limit="10s">
  <take object="glass"/>
  <move offset="0 -30cm 0" duration="1s"/>
</plan>)", "plan.xml", kExamples);
  const RunResult r = run_plan(plan);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.failure.find("plan/move: collides:"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("into 'counter' at"), std::string::npos) << r.failure;
  // The run stops there, before the move's second is out.
  const BehaviorReport& move = r.behaviors.back();
  ASSERT_EQ(move.type, "move");
  EXPECT_EQ(move.outcome.kind, OutcomeKind::Collides);
  EXPECT_LT(move.end, move.start + 1.0);
  EXPECT_LT(r.simulated_time, move.start + 1.0);
}

TEST(Examples, GlassTwoMetresAwayCannotBeReached) {
  const Plan plan = load_plan(kExamples + "/failing/glass_far_away.xml");
  const RunResult r = run_plan(plan);
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.behaviors.at(0).outcome.kind, OutcomeKind::CannotReach);
  EXPECT_NE(r.behaviors.at(0).outcome.reason.find("out of reach (1."), std::string::npos)
      << r.behaviors.at(0).outcome.reason;
  EXPECT_FALSE(r.behaviors.at(1).started);
  EXPECT_NE(r.failure.find("glass_far_away.xml:4: plan/take[glass]/reach: cannot reach"), std::string::npos) << r.failure;
}

}  // namespace
}  // namespace prehend
