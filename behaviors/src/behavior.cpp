#include "prehend/behaviors/behavior.h"

#include <algorithm>

namespace prehend {

std::vector<SensorId> Actor::sensors(const Hand& hand) const {
  std::vector<SensorId> ids;
  for (int i = 0; i < 21; ++i) ids.push_back(hand.first_sensor + i);
  return ids;
}

Behavior::~Behavior() = default;

void Behavior::start(BehaviorContext& ctx) {
  status_ = BehaviorStatus::Running;
  start_time_ = ctx.time;
  on_start(ctx);
}

void Behavior::update(BehaviorContext& ctx) {
  if (status_ == BehaviorStatus::Running) on_update(ctx);
}

void Behavior::halt(BehaviorContext& ctx, const std::string& reason) {
  if (status_ != BehaviorStatus::Running) return;
  fail(ctx, OutcomeKind::Stopped, reason);
}

void Behavior::succeed(BehaviorContext& ctx) {
  if (status_ != BehaviorStatus::Running) return;
  outcome_ = {};
  end(ctx);
}

void Behavior::fail(BehaviorContext& ctx, OutcomeKind kind, const std::string& reason) {
  if (status_ != BehaviorStatus::Running) return;
  outcome_ = {kind, reason};
  end(ctx);
}

void Behavior::end(BehaviorContext& ctx) {
  status_ = BehaviorStatus::Done;
  end_time_ = ctx.time + ctx.dt;
  for (ProgramId id : owned_) ctx.actor.motor->release(id, type_ + " ended");
  owned_.clear();
}

ProgramId Behavior::run(BehaviorContext& ctx, std::unique_ptr<MotorProgram> program) {
  const ProgramId id = ctx.actor.motor->start(std::move(program), ctx.motor());
  owned_.push_back(id);
  return id;
}

void Behavior::end_with(BehaviorContext& ctx, ProgramId id, OutcomeKind failure) {
  const MotorProgram* p = ctx.actor.motor->program(id);
  if (!p) return;
  if (p->status() == ProgramStatus::ReachedGoal) succeed(ctx);
  else if (p->status() == ProgramStatus::Stopped) fail(ctx, failure, p->reason());
}

void Behavior::hand_over(ProgramId id) { owned_.erase(std::remove(owned_.begin(), owned_.end(), id), owned_.end()); }

}  // namespace prehend
