#include <cstdio>

#include "hand_support.h"
#include "prehend/behaviors/behaviors.h"
#include "prehend/motor/programs.h"

namespace prehend {

void ReachBehavior::on_start(BehaviorContext& ctx) {
  const SceneObject* object = ctx.scene.find_object(p_.object);
  if (!object) return fail(ctx, OutcomeKind::CannotReach, "no object '" + p_.object + "' in the scene");
  const GraspPart* part = p_.part.empty() ? &object->parts.front() : object->find_part(p_.part);
  if (!part) return fail(ctx, OutcomeKind::CannotReach, "object '" + p_.object + "' has no part '" + p_.part + "'");
  const GraspType& type = find_grasp_type(p_.type);
  Hand& hand = ctx.actor.hand(p_.side);
  const Body& body = *ctx.actor.body;
  const BodyState& state = *ctx.actor.state;

  // The first candidate pose whose grasp and pre-grasp poses the arm reaches.
  const std::vector<GraspTarget> candidates = grasp_candidates(body, state, p_.side, *object, *part, type);
  IkOptions plan;
  plan.max_attempts = 6;
  double best_residual = 1e9;
  std::string best_reason;
  bool found = false;
  Eigen::Isometry3d pre = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < candidates.size() && i < 60 && !found; ++i) {
    const GraspTarget& c = candidates[i];
    const ArmIk ik(body, *hand.arm, c.wrist_from_tool);
    Eigen::VectorXd q = state.q;
    const IkResult at = ik.solve(state, c.world_from_tool, q, plan);
    if (!at.converged()) {
      const double residual = at.position_error + 0.1 * at.orientation_error;
      if (residual < best_residual) {
        best_residual = residual;
        char buf[200];
        std::snprintf(buf, sizeof buf, "cannot reach part '%s' of '%s' (residual %.3f m, %.1f deg)", part->name.c_str(),
                      object->name.c_str(), at.position_error, at.orientation_error / detail::kDeg);
        best_reason = buf;
      }
      continue;
    }
    pre = c.world_from_tool;
    pre.translation() += -p_.approach_distance * c.approach + Eigen::Vector3d(0, 0.02, 0);
    Eigen::VectorXd q_pre = state.q;
    if (!ik.solve(state, pre, q_pre, plan).converged()) continue;
    target_ = c;
    found = true;
  }
  if (!found) return fail(ctx, OutcomeKind::CannotReach, best_reason.empty() ? "no grasp pose found" : best_reason);

  reach_ = run(ctx, std::make_unique<ReachProgram>("reach " + p_.object, body, *hand.arm, target_.wrist_from_tool,
                                                   std::vector<Eigen::Isometry3d>{pre, target_.world_from_tool},
                                                   p_.duration));
  // Pre-shape: widest at two thirds of the reach, then the type's pre-shape.
  run(ctx, std::make_unique<MoveJointsProgram>(
               "preshape", detail::finger_dofs(hand),
               std::vector<MoveJointsProgram::Keyframe>{{p_.duration * 2.0 / 3.0, detail::posture(type.wide)},
                                                        {p_.duration, detail::posture(type.preshape)}}));
}

void ReachBehavior::on_update(BehaviorContext& ctx) {
  const MotorProgram* reach = ctx.actor.motor->program(reach_);
  if (!reach) return;
  if (reach->status() == ProgramStatus::ReachedGoal) succeed(ctx);
  else if (reach->status() == ProgramStatus::Stopped) fail(ctx, OutcomeKind::CannotReach, reach->reason());
}

void WaitBehavior::on_update(BehaviorContext& ctx) {
  if (ctx.time + ctx.dt >= start_time() + duration_ - 1e-9) succeed(ctx);
}

}  // namespace prehend
