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

/// Where a step or two (each at most a quarter of the stature forward, a
/// fifth sideways) could take the actor so that some trunk lean brings the
/// shoulder within easy reach of the part, the body's footprint staying
/// clear of everything on the floor on the way: per direction the stance
/// whose steps and lean cost least, cheapest first. None, and no failure,
/// when some lean brings it within reach from where the actor stands.
struct StepStances {
  struct Stance {
    double cost;                   ///< m of stepping, the lean counted as stepping
    Eigen::Vector3d displacement;  ///< world, horizontal
  };
  std::vector<Stance> stances;
  std::string failure;   ///< why there is no stance
};
StepStances step_stances(BehaviorContext& ctx, const Hand& hand, const SceneObject& object, const GraspPart& part);

/// A reach planned from the first of step_stances() (at most three tried)
/// from which one is found (`may_turn` as plan_reach's).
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
