#pragma once
// The motor-control core (paper 000 §5.2): owns the running motor programs,
// asks each for its DOF targets every tick and merges them (DofMerge: the
// highest priority wins, ties go to the latest started; then limits and
// couplings). Programs that have ended stay readable until released, so the
// behaviour that started one can see how it ended.

#include <Eigen/Core>

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "prehend/motor/dof_merge.h"
#include "prehend/engine/leg_ik.h"
#include "prehend/motor/motor_program.h"

namespace prehend {

using ProgramId = int;

class MotorControl {
 public:
  explicit MotorControl(const Body& body);

  /// Starts the program (calls its start()) and returns its id.
  ProgramId start(std::unique_ptr<MotorProgram> program, const MotorContext& ctx);
  /// Null once released.
  MotorProgram* program(ProgramId id);
  const MotorProgram* program(ProgramId id) const;
  /// Halts it if running and forgets it.
  void release(ProgramId id, const std::string& reason = "released");

  /// Every running program writes its targets; the merged, constrained pose
  /// is written to q. DOFs no program claims keep their value.
  void compute(const MotorContext& ctx, Eigen::Ref<Eigen::VectorXd> q);
  /// After compute(): where the body stands and the legs that keep its feet
  /// where they are. Until a program first moves the body (a step) the
  /// feet stand where they started and the hip hinge's coupling keeps them
  /// there (anthropometry.cpp), so nothing is solved; from then on the
  /// running program's placement, or the last one, is applied to `state`
  /// and each leg solved onto its ankle's place (LegIk). Updates state's
  /// transforms.
  void stand(const MotorContext& ctx, BodyState& state);
  /// Where the feet stand now (valid after the first stand()).
  const BodyPlacement& placement() const { return placement_; }
  /// Whether a program has moved the body since the start, and where it
  /// stood then (valid after the first stand()).
  bool moved() const { return stepped_; }
  const Eigen::Isometry3d& home() const { return home_; }
  /// After the collision pass: running programs sense their contacts.
  void sense(const MotorContext& ctx);

  int running_count() const;
  /// The program that won each DOF in the last compute(), or -1.
  std::span<const int> winners() const { return merge_.winners(); }

 private:
  struct Slot {
    std::unique_ptr<MotorProgram> program;
    std::uint64_t start_order;
  };
  std::vector<Slot> slots_;  // index = ProgramId; empty slot when released
  std::uint64_t next_order_ = 0;
  DofMerge merge_;
  const Body& body_;
  std::array<std::optional<LegIk>, 2> legs_;  // right, left; none for a body without legs
  BodyPlacement placement_;
  Eigen::Isometry3d home_ = Eigen::Isometry3d::Identity();
  bool placed_ = false;   // placement_ holds the start's
  bool stepped_ = false;  // a program has moved the body
  std::vector<DofRequest> requests_;
  std::vector<double> scratch_;
};

}  // namespace prehend
