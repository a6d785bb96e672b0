#include "prehend/motor/motor_program.h"

namespace prehend {

const char* to_string(ProgramStatus status) {
  switch (status) {
    case ProgramStatus::Running: return "running";
    case ProgramStatus::ReachedGoal: return "reached goal";
    case ProgramStatus::Stopped: return "stopped";
  }
  return "?";
}

MotorProgram::MotorProgram(std::string name, std::vector<DofId> dofs, int priority)
    : dofs_(std::move(dofs)), name_(std::move(name)), priority_(priority) {}

void MotorProgram::halt(const std::string& reason) {
  if (!running()) return;
  on_halt();
  stop_with(reason);
}

void MotorProgram::stop_with(const std::string& reason) {
  if (!running()) return;
  status_ = ProgramStatus::Stopped;
  reason_ = reason;
}

}  // namespace prehend
