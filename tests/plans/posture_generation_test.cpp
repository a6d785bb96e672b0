// Grasp posture generation from point pairs (paper 002 §4) on a product
// mesh (the 2,432-triangle glass): its three outcomes.

#include <gtest/gtest.h>

#include "prehend/behaviors/posture_generation.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/engine/grasp_quality.h"
#include "prehend/engine/hand_sensors.h"
#include "prehend/plans/plan.h"
#include "prehend/plans/run.h"
#include "prehend/plans/scene_file.h"

namespace prehend {
namespace {

class PostureGeneration : public ::testing::Test {
 protected:
  PostureGeneration()
      : scene(load_scene(PREHEND_SOURCE_DIR "/assets/scenes/kitchen.xml")),
        body(make_body(scene.humans.front().measurements)),
        state(body),
        world(scene) {
    state.world_from_body = scene.humans.front().world_from_body;
    forward_kinematics(body, state);
    right = world.add_sensors(0, hand_sensor_layout(body, 'r'));
  }

  // Palm on the glass's right side (-X), the index pad `degrees` round it
  // towards the far side, `dy` higher.
  GeneratedPosture generate(double degrees, double dy) {
    PointPairRequest r;
    r.object = "glass";
    const double a = 3.14159265358979 * (180.0 - degrees) / 180.0;
    r.palm_target = Eigen::Vector3d(-0.18 - 0.0335, 0.96, 0.30);
    r.active_target = Eigen::Vector3d(-0.18 + 0.0335 * std::cos(a), 0.96 + dy, 0.30 + 0.0335 * std::sin(a));
    return generate_grasp_posture(body, state, world, right, scene, r);
  }

  Scene scene;
  Body body;
  BodyState state;
  CollisionWorld world;
  SensorId right = 0;
};

TEST_F(PostureGeneration, SucceedsWithTheFingerOnItsTargetAndNothingInside) {
  const GeneratedPosture g = generate(150.0, 0.02);
  ASSERT_EQ(g.outcome, GeneratedPosture::Outcome::Success) << g.reason;
  EXPECT_LT(g.active_residual, 1e-3);
  EXPECT_GE(g.contacts.size(), 5u);
  for (const SensorContact& c : g.contacts) EXPECT_LE(c.depth, scene.tolerance) << world.sensor(c.sensor).name;
  EXPECT_GE(static_cast<int>(g.contacts.size()), g.contacts_before_perturbation) << "§4.5 only adds contacts";
  std::vector<WrenchContact> w;
  for (const SensorContact& c : g.contacts) w.push_back({c.point, c.normal, 0.5, 8});
  EXPECT_TRUE(evaluate_grasp(w, Eigen::Vector3d(-0.18, 0.96, 0.30), 0.07).force_closure);
  const GeneratedPosture again = generate(150.0, 0.02);
  EXPECT_EQ(again.q, g.q) << "deterministic";
  EXPECT_TRUE(again.world_from_wrist.isApprox(g.world_from_wrist, 0.0));
}

TEST_F(PostureGeneration, CannotReachATargetBeyondTheFinger) {
  PointPairRequest r;
  r.object = "glass";
  r.palm_target = Eigen::Vector3d(-0.2135, 0.96, 0.30);
  r.active_target = r.palm_target + Eigen::Vector3d(0.0, 0.25, 0.0);  // 25 cm up: beyond the open index
  const GeneratedPosture g = generate_grasp_posture(body, state, world, right, scene, r);
  EXPECT_EQ(g.outcome, GeneratedPosture::Outcome::CannotReach);
  EXPECT_GT(g.active_residual, 0.05);
  EXPECT_NE(g.reason.find("cannot reach its target"), std::string::npos) << g.reason;
}

TEST_F(PostureGeneration, ReachesButCollidesWhenThePairsForceTheHandIn) {
  // A quarter round the glass: the index's pad gets there only with the
  // palm turned into the glass.
  const GeneratedPosture g = generate(90.0, 0.0);
  ASSERT_EQ(g.outcome, GeneratedPosture::Outcome::Collides) << g.reason;
  EXPECT_LT(g.active_residual, scene.tolerance);
  bool deep = false;
  for (const SensorContact& c : g.contacts) deep = deep || c.depth > scene.tolerance;
  EXPECT_TRUE(deep);
}

TEST_F(PostureGeneration, RefusesBadRequests) {
  PointPairRequest r;
  r.object = "vase";
  EXPECT_THROW((void)generate_grasp_posture(body, state, world, right, scene, r), InputError);
  r.object = "glass";
  r.active_finger = 7;
  EXPECT_THROW((void)generate_grasp_posture(body, state, world, right, scene, r), InputError);
}

}  // namespace
}  // namespace prehend

namespace prehend {
namespace {

// As a plan behaviour: the outcome of paper 002 §4 becomes the behaviour's,
// with its reason, and the run fails with it.
TEST(PostureBehavior, ReportsThePapersOutcomesInARun) {
  auto run_with = [](const std::string& palm, const std::string& finger) {
    const Plan plan = parse_plan(
        "<plan version=\"1\" scene=\"../assets/scenes/kitchen.xml\">\n"
        "  <posture object=\"glass\" hand=\"right\" palm_target=\"" + palm + "\" finger=\"index\" finger_target=\"" + finger + "\"/>\n"
        "</plan>",
        "p.xml", PREHEND_SOURCE_DIR "/examples");
    RunOptions o;
    o.evaluate_grasps = false;
    return run_plan(plan, o);
  };
  const RunResult far = run_with("-0.2135 0.96 0.30", "-0.2135 1.21 0.30");
  EXPECT_FALSE(far.success);
  EXPECT_NE(far.failure.find("p.xml:2: plan/posture[glass]: cannot reach: finger 2 cannot reach its target"), std::string::npos)
      << far.failure;
  const RunResult into = run_with("-0.2135 0.96 0.30", "-0.18 0.96 0.3335");
  EXPECT_FALSE(into.success);
  EXPECT_NE(into.failure.find("collides: finger 2 reaches its target, but"), std::string::npos) << into.failure;
  EXPECT_LE(into.recording.max_penetration(), 0.002) << "a posture that collides is not carried out";
}

TEST(PostureBehavior, PlanChecksItsParameters) {
  try {
    (void)parse_plan("<plan version=\"1\" scene=\"../assets/scenes/kitchen.xml\">\n"
                     "  <posture object=\"glass\" palm_target=\"0 1 0\" finger=\"toe\" finger_target=\"0 1 0.1\"/>\n</plan>",
                     "p.xml", PREHEND_SOURCE_DIR "/examples");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.xml:2: attribute 'finger' must be index, middle, ring or little, got 'toe'"),
              std::string::npos)
        << e.what();
  }
  try {
    (void)parse_plan("<plan version=\"1\" scene=\"../assets/scenes/kitchen.xml\">\n  <posture object=\"glass\" finger_target=\"0 1 0.1\"/>\n</plan>",
                     "p.xml", PREHEND_SOURCE_DIR "/examples");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.xml:2: <posture> needs the attribute 'palm_target'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace prehend
