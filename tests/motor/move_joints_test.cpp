// A guarded joint move (how a hand opens after letting go): a finger whose
// next step would go deeper than the tolerance into an object waits, and
// the rest of the move goes on.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/collision_world.h"
#include "prehend/engine/hand_sensors.h"
#include "prehend/motor/motor_control.h"
#include "prehend/motor/programs.h"

namespace prehend {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The right index curled, then straightened over 0.5 s; a box stands where
// the straight finger would end, 1 cm into it. The arm hangs, so the finger
// sweeps down into the box's top face.
struct OpeningIndex {
  Body body = make_body({1.75, 0.19, 0.087});
  BodyState state{body};
  const Chain& index = body.chain("r_index");
  std::vector<SensorDef> layout = hand_sensor_layout(body, 'r');
  std::vector<SensorId> index_sensors;  // the index's 3 segments and tip
  Scene scene;
  std::unique_ptr<CollisionWorld> world;
  std::vector<double> straight;
  double box_top = 0.0;

  OpeningIndex() {
    for (DofId d : index.dofs)
      if (body.dof_motion(d) == "flexion") state.q[d] = 80 * kDeg;
    body.constrain(state.q);
    forward_kinematics(body, state);
    BodyState open(body);
    forward_kinematics(body, open);
    const Eigen::Vector3d tip = world_point(open, index.tip, index.tip_point);
    SceneObject box;
    box.name = "box";
    box.shape = Primitive::box(Eigen::Vector3d(0.02, 0.04, 0.02));  // full size
    box.world_from_object.translation() = tip + Eigen::Vector3d(0, 0.01 - 0.02, 0);  // top 1 cm above the tip
    box_top = box.world_from_object.translation().y() + 0.02;
    scene.objects.push_back(box);
    world = std::make_unique<CollisionWorld>(scene);
    world->add_sensors(0, layout);
    for (int i = 0; i < 21; ++i)
      if (layout[i].finger == 2) index_sensors.push_back(i);
    straight.assign(index.dofs.size(), 0.0);
    world->update_human(0, state);
    world->detect();
  }

  // Runs the move to the end; returns the index's deepest sensor depth over
  // all ticks and whether the program ended.
  std::pair<double, bool> run(bool guarded, double seconds = 1.5) {
    MotorControl motor(body);
    const double dt = 1.0 / 120.0;
    auto move = MoveJointsProgram::to("open index", index.dofs, straight, 0.5);
    if (guarded) {
      std::vector<std::size_t> all(index.dofs.size());
      for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
      move->guard(index.joints.front(), index_sensors, all);
    }
    const ProgramId id = motor.start(std::move(move), MotorContext{body, state, *world, 0.0, dt});
    double deepest = 0.0;
    for (double t = 0.0; t < seconds; t += dt) {
      Eigen::VectorXd q = state.q;
      motor.compute(MotorContext{body, state, *world, t, dt}, q);
      state.q = q;
      forward_kinematics(body, state);
      world->update_human(0, state);
      world->detect();
      motor.sense(MotorContext{body, state, *world, t + dt, dt});
      for (const SensorContact& c : world->contacts())
        if (layout[c.sensor].finger == 2) deepest = std::max(deepest, c.depth);
    }
    return {deepest, !motor.program(id)->running()};
  }
};

TEST(GuardedMove, AFingerWaitsAtTheObjectInsteadOfSweepingIntoIt) {
  OpeningIndex unguarded;
  const auto [blind_depth, blind_done] = unguarded.run(false);
  EXPECT_GT(blind_depth, 0.005) << "the set-up must put the straightening finger into the box";
  EXPECT_TRUE(blind_done);

  OpeningIndex guarded;
  const auto [depth, done] = guarded.run(true);
  EXPECT_LE(depth, guarded.scene.tolerance + 1e-9);
  EXPECT_TRUE(done);  // it gives up waiting at twice the move's time
  // It stopped on the box: touching it, and still flexed.
  bool touching = false;
  for (const SensorContact& c : guarded.world->contacts()) touching = touching || guarded.layout[c.sensor].finger == 2;
  EXPECT_TRUE(touching);
  EXPECT_GT(guarded.state.q[guarded.index.dofs.front()], 3 * kDeg);  // not straight: 1 cm short of it
}

TEST(GuardedMove, WithNothingInTheWayItIsThePlainMove) {
  OpeningIndex a, b;
  a.scene.objects.clear();
  b.scene.objects.clear();
  a.world = std::make_unique<CollisionWorld>(a.scene);
  b.world = std::make_unique<CollisionWorld>(b.scene);
  a.world->add_sensors(0, a.layout);
  b.world->add_sensors(0, b.layout);
  a.run(false, 0.6);
  b.run(true, 0.6);
  EXPECT_EQ(a.state.q, b.state.q);
  for (DofId d : a.index.dofs) EXPECT_NEAR(a.state.q[d], 0.0, 1e-12);
}

}  // namespace
}  // namespace prehend
