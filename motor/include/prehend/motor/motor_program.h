#pragma once
// A motor program is a primitive goal-directed movement (paper 000 §5.2): it
// claims a set of DOFs while it runs, has a priority, computes the values it
// wants for them every tick, is told about the contacts of the segments it
// drives, and ends by itself when it reaches its goal, or is stopped.
//
// Lifecycle: start() once when MotorControl starts it; then every tick
// update() (write targets) and, after the collision pass, sense(); it ends by
// calling finish() or stop_with(). MotorControl stops it from outside with
// halt().

#include <array>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "prehend/engine/body.h"
#include "prehend/engine/collision_world.h"
#include "prehend/engine/kinematics.h"

namespace prehend {

enum class ProgramStatus { Running, ReachedGoal, Stopped };
const char* to_string(ProgramStatus status);

/// What a program sees in a tick. `state` is the pose after the previous tick
/// (forward kinematics done); `world` holds the last collision pass.
struct MotorContext {
  const Body& body;
  const BodyState& state;
  const CollisionWorld& world;
  double time;  ///< s, simulation time at the start of this tick
  double dt;    ///< s
};

/// Where the body stands and where its ankles are to be (world, m): the
/// feet, planted or swinging, that the legs are solved to each tick
/// (MotorControl::stand). Ankles: right, then left.
struct BodyPlacement {
  Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
  std::array<Eigen::Vector3d, 2> ankles{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
};

class MotorProgram {
 public:
  MotorProgram(std::string name, std::vector<DofId> dofs, int priority);
  virtual ~MotorProgram() = default;
  MotorProgram(const MotorProgram&) = delete;
  MotorProgram& operator=(const MotorProgram&) = delete;

  const std::string& name() const { return name_; }
  std::span<const DofId> dofs() const { return dofs_; }
  int priority() const { return priority_; }
  ProgramStatus status() const { return status_; }
  bool running() const { return status_ == ProgramStatus::Running; }
  /// Why it stopped (empty while running or after reaching its goal).
  const std::string& reason() const { return reason_; }

  virtual void start(const MotorContext&) {}
  /// Write the wanted value of each claimed DOF, in dofs() order (targets
  /// starts as the current values).
  virtual void update(const MotorContext& ctx, std::span<double> targets) = 0;
  /// After update(), for a program that moves the whole body (a step):
  /// where it stands and its feet are at the end of this tick. Returns
  /// whether it moved them; others leave `placement` as it is.
  virtual bool place(const MotorContext&, BodyPlacement&) { return false; }
  /// After the collision pass of this tick.
  virtual void sense(const MotorContext&) {}
  /// Stopped from outside (by its behaviour or the motor control).
  void halt(const std::string& reason);

 protected:
  void finish() { if (running()) status_ = ProgramStatus::ReachedGoal; }
  void stop_with(const std::string& reason);
  virtual void on_halt() {}
  std::vector<DofId> dofs_;

 private:
  std::string name_;
  int priority_;
  ProgramStatus status_ = ProgramStatus::Running;
  std::string reason_;
};

}  // namespace prehend
