#pragma once
// Stepping: the whole body moves over the floor by a step or two, the feet
// lifted and set down, never sliding (MotorControl::stand solves the legs
// onto the ankle places this program gives every tick).

#include <Eigen/Geometry>

#include <array>
#include <string>

#include "prehend/motor/motor_program.h"

namespace prehend {

/// Moves the body by `displacement` (world, horizontal, m) in `steps` equal
/// steps of `step_time` s each, its facing kept. In each step the `lead`
/// foot ('r' or 'l') swings to its new place in the first half, then the
/// other joins it beside it in the second ("step-to" stepping): a foot is
/// either planted, where it stays to the micrometre, or in the air, lifted
/// on a minimum-jerk path (Flash & Hogan 1985). The pelvis moves on a
/// minimum-jerk profile over each step and dips as far as the planted legs
/// need to reach the floor while the feet are apart, no more (worked out
/// before it starts from the legs' length). Claims no DOF: the legs are the
/// motor core's (MotorControl::stand).
class StepProgram : public MotorProgram {
 public:
  StepProgram(std::string name, const Body& body, const Eigen::Vector3d& displacement, int steps, double step_time,
              char lead);

  void start(const MotorContext& ctx) override;
  void update(const MotorContext& ctx, std::span<double> targets) override;
  bool place(const MotorContext& ctx, BodyPlacement& placement) override;

  /// How far the pelvis dips at the middle of each step (m; after start()).
  double dip() const { return dip_; }
  /// Where the body stands and its feet are `t` s after the start (after
  /// start(); a planner looks along the steps with it).
  BodyPlacement at(double t) const;
  double duration() const { return steps_ * step_time_; }

 private:
  Eigen::Vector3d displacement_;  // horizontal
  Eigen::Vector3d step_;          // one step's
  int steps_;
  double step_time_;
  int lead_;  // 0 right, 1 left (BodyPlacement::ankles order)
  double start_time_ = 0.0;
  double lift_ = 0.0;    // m: how high a swinging foot rises
  double dip_ = 0.0;
  bool done_ = false;
  BodyPlacement start_;
  std::array<Eigen::Vector3d, 2> hips_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // in the body frame
  double leg_length_ = 0.0;
};

}  // namespace prehend
