// Stepping: the body moves over the floor with its feet lifted and set
// down, never sliding, the pelvis dipping only as far as the legs need.

#include "prehend/motor/step_program.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/collision_world.h"
#include "prehend/motor/motor_control.h"

namespace prehend {
namespace {

struct Frame {
  Eigen::Isometry3d world_from_body;
  std::array<Eigen::Vector3d, 2> ankles;  // right, left, from the solved legs
  std::array<Eigen::Vector3d, 2> targets;
  double max_knee;  // deg
};

struct Stepping {
  Body body = make_body({1.75, 0.19, 0.087});
  Scene scene;
  CollisionWorld world{scene};
  double dip = 0.0;

  std::vector<Frame> run(const Eigen::Vector3d& displacement, int steps, char lead, double hinge_deg = 0.0) {
    BodyState state(body);
    state.world_from_body.translation() = Eigen::Vector3d(0.3, 0.0, -0.2);
    state.q[body.dof("humanoid_root.flexion")] = hinge_deg * std::numbers::pi / 180.0;
    body.constrain(state.q);
    forward_kinematics(body, state);
    MotorControl motor(body);
    const double dt = 1.0 / 120.0;
    auto step = std::make_unique<StepProgram>("step", body, displacement, steps, 0.7, lead);
    const StepProgram* program = step.get();
    const ProgramId id = motor.start(std::move(step), MotorContext{body, state, world, 0.0, dt});
    dip = program->dip();
    std::vector<Frame> frames;
    for (int tick = 0; motor.program(id)->running() && tick < 1000; ++tick) {
      const double t = tick * dt;
      motor.compute(MotorContext{body, state, world, t, dt}, state.q);
      motor.stand(MotorContext{body, state, world, t, dt}, state);
      Frame f{state.world_from_body, {}, motor.placement().ankles, 0.0};
      for (int k = 0; k < 2; ++k)
        f.ankles[k] = state.world_from_joint[body.joint(k == 0 ? "r_talocrural" : "l_talocrural")].translation();
      for (const char* knee : {"r_knee.flexion", "l_knee.flexion"})
        f.max_knee = std::max(f.max_knee, state.q[body.dof(knee)] * 180.0 / std::numbers::pi);
      frames.push_back(f);
    }
    return frames;
  }
};

TEST(StepProgram, TwoStepsSidewaysEndWhereTheyAimedWithTheLegsStraightAgain) {
  Stepping s;
  const Eigen::Vector3d d(-0.6, 0.0, 0.0);  // to the right of a body facing +Z
  const std::vector<Frame> frames = s.run(d, 2, 'r');
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames.size(), 168u) << "two steps of 0.7 s at 120 Hz";
  const Frame& last = frames.back();
  EXPECT_TRUE(last.world_from_body.translation().isApprox(Eigen::Vector3d(0.3 - 0.6, 0.0, -0.2), 1e-12));
  EXPECT_LT(last.max_knee, 1e-3);
  for (int k = 0; k < 2; ++k) EXPECT_NEAR((last.ankles[k] - frames.front().ankles[k]).x(), -0.6, 0.02);
}

TEST(StepProgram, APlantedFootStaysToTheMicrometreAndASwingingOneIsOffTheFloor) {
  Stepping s;
  for (const auto& [d, lead] : {std::pair{Eigen::Vector3d(0.0, 0.0, 0.7), 'l'}, std::pair{Eigen::Vector3d(-0.5, 0.0, 0.2), 'r'},
                                std::pair{Eigen::Vector3d(0.35, 0.0, 0.0), 'l'}}) {
    const std::vector<Frame> frames = s.run(d, 2, lead, 20.0);
    const double floor_y = frames.front().ankles[0].y();
    EXPECT_GT(s.dip, 0.0);
    EXPECT_LT(s.dip, 0.05) << "a step of " << d.norm() / 2 << " m";
    for (std::size_t i = 0; i < frames.size(); ++i)
      for (int k = 0; k < 2; ++k) {
        // The solved leg puts the ankle where the step wants it.
        EXPECT_LT((frames[i].ankles[k] - frames[i].targets[k]).norm(), 1e-9) << i << " " << k;
        // On the floor only where it was set down: at its start or a step on.
        if (frames[i].ankles[k].y() < floor_y + 1e-9) {
          const Eigen::Vector3d moved = frames[i].ankles[k] - frames.front().ankles[k];
          const double steps_on = moved.norm() / (0.5 * d.norm());
          EXPECT_LT(std::abs(steps_on - std::round(steps_on)) * 0.5 * d.norm(), 1e-9) << i << " " << k;
        }
        // A foot never moves by more than a smooth swing does in a tick.
        if (i > 0) {
          EXPECT_LT((frames[i].ankles[k] - frames[i - 1].ankles[k]).norm(), 0.02) << i << " " << k;
        }
      }
  }
}

TEST(StepProgram, ThePelvisMovesWithoutJumps) {
  Stepping s;
  const std::vector<Frame> frames = s.run(Eigen::Vector3d(0.0, 0.0, 0.7), 2, 'r');
  double worst = 0.0, fastest = 0.0;
  const double dt = 1.0 / 120.0;
  for (std::size_t i = 2; i < frames.size(); ++i) {
    const Eigen::Vector3d v1 = (frames[i].world_from_body.translation() - frames[i - 1].world_from_body.translation()) / dt;
    const Eigen::Vector3d v0 = (frames[i - 1].world_from_body.translation() - frames[i - 2].world_from_body.translation()) / dt;
    worst = std::max(worst, (v1 - v0).norm() / dt);
    fastest = std::max(fastest, v1.norm());
  }
  EXPECT_LT(fastest, 1.0) << "m/s: a step, not a lunge";
  EXPECT_LT(worst, 8.0) << "m/s^2";
}

}  // namespace
}  // namespace prehend
