#pragma once
// Planning a step or two towards a part the arm reaches from nowhere where
// the actor stands (internal to behaviors/).

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

#include "reach_planner.h"
#include "prehend/motor/step_program.h"

namespace prehend::detail {

struct StepPlan {
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();  ///< world, horizontal (m)
  int steps = 0;                                            ///< 0: no step helps
  ReachPlan reach;      ///< planned from where the steps end
  std::string failure;  ///< why no step helps

  bool found() const { return steps > 0; }
  /// "2 steps (0.62 m) to the right", "a step (0.31 m) forward and to the left".
  std::string describe(const Eigen::Isometry3d& world_from_body) const;
};

/// A reach planned after a step or two (each at most a quarter of the
/// stature forward, a fifth sideways) that bring the part within easy
/// reach of the shoulder with some trunk lean, the body's footprint clear
/// of everything on the floor on the way: from the three cheapest stances
/// in steps and lean, the first from which a reach is found (`may_turn` as
/// plan_reach's). No step, and no failure, when some lean already brings
/// the part within reach from where the actor stands.
StepPlan plan_step(BehaviorContext& ctx, const Hand& hand, const SceneObject& object, const GraspPart& part,
                   const GraspType& type, double approach_distance, bool may_turn = true);

/// What `steps` (not started) would drive a hand or a held object into, as
/// "held 'glass' into 'bottle'": both hands' sensors and what they hold, at
/// every centimetre of the pelvis's travel (with its dip), may touch nothing
/// deeper than half the tolerance, or than they touched it at the start.
/// Empty when nothing. Starts `steps` from the actor's posture now.
std::string steps_blocked(BehaviorContext& ctx, StepProgram& steps);

/// The steps that move the actor by `displacement` (world, horizontal):
/// as few as its stature allows, the foot on the side it goes leading (or
/// `lead` going forward or back), kStepTime each.
std::unique_ptr<StepProgram> steps_by(const Actor& actor, const Eigen::Vector3d& displacement, char lead,
                                      std::string name);

}  // namespace prehend::detail
