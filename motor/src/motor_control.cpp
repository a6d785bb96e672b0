#include "prehend/motor/motor_control.h"

namespace prehend {

MotorControl::MotorControl(const Body& body) : merge_(body), body_(body) {
  requests_.reserve(256);
  scratch_.reserve(256);
  for (int k = 0; k < 2; ++k) {
    const char side = k == 0 ? 'r' : 'l';
    const std::string s(1, side);
    if (body.find_joint(s + "_hip") && body.find_joint(s + "_knee") && body.find_joint(s + "_talocrural"))
      legs_[k].emplace(body, side);
  }
}

ProgramId MotorControl::start(std::unique_ptr<MotorProgram> program, const MotorContext& ctx) {
  program->start(ctx);
  slots_.push_back({std::move(program), next_order_++});
  return static_cast<ProgramId>(slots_.size() - 1);
}

MotorProgram* MotorControl::program(ProgramId id) {
  return id >= 0 && id < static_cast<int>(slots_.size()) ? slots_[id].program.get() : nullptr;
}

const MotorProgram* MotorControl::program(ProgramId id) const {
  return id >= 0 && id < static_cast<int>(slots_.size()) ? slots_[id].program.get() : nullptr;
}

void MotorControl::release(ProgramId id, const std::string& reason) {
  if (MotorProgram* p = program(id)) {
    p->halt(reason);
    slots_[id].program.reset();
  }
}

void MotorControl::compute(const MotorContext& ctx, Eigen::Ref<Eigen::VectorXd> q) {
  requests_.clear();
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    MotorProgram* p = slots_[i].program.get();
    if (!p || !p->running()) continue;
    const auto dofs = p->dofs();
    scratch_.resize(dofs.size());
    for (std::size_t k = 0; k < dofs.size(); ++k) scratch_[k] = ctx.state.q[dofs[k]];
    p->update(ctx, scratch_);
    for (std::size_t k = 0; k < dofs.size(); ++k)
      requests_.push_back({dofs[k], scratch_[k], p->priority(), slots_[i].start_order, static_cast<int>(i)});
  }
  merge_.merge(requests_, q);
}

void MotorControl::stand(const MotorContext& ctx, BodyState& state) {
  if (!placed_) {
    placement_.world_from_body = ctx.state.world_from_body;
    for (int k = 0; k < 2; ++k)
      if (legs_[k]) placement_.ankles[k] = legs_[k]->ankle(ctx.state);
    home_ = placement_.world_from_body;
    placed_ = true;
  }
  for (Slot& s : slots_)
    if (s.program && s.program->running() && s.program->place(ctx, placement_)) stepped_ = true;
  if (!stepped_) return;
  state.world_from_body = placement_.world_from_body;
  forward_kinematics(body_, state);
  for (int k = 0; k < 2; ++k)
    if (legs_[k]) legs_[k]->solve(state, placement_.ankles[k]);
  forward_kinematics(body_, state);
}

void MotorControl::sense(const MotorContext& ctx) {
  for (Slot& s : slots_)
    if (s.program && s.program->running()) s.program->sense(ctx);
}

int MotorControl::running_count() const {
  int n = 0;
  for (const Slot& s : slots_) n += s.program && s.program->running();
  return n;
}

}  // namespace prehend
