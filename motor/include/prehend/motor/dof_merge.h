#pragma once
// The motor-control core's merge step (paper 000 §5.2): several motor
// programs may ask for the same DOF in one tick. Per DOF the request with the
// highest priority wins; ties go to the program started most recently, which
// keeps the result deterministic. Joint limits and couplings are applied after
// the merge, to the whole pose. A pure step: no Bullet, no XML, no clock.

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

#include "prehend/engine/body.h"

namespace prehend {

struct DofRequest {
  DofId dof;
  double value;               ///< wanted value (rad)
  int priority;               ///< higher wins
  std::uint64_t start_order;  ///< when the asking program started; later wins a tie
  int program;                ///< who asked (reported back as the winner)
};

class DofMerge {
 public:
  explicit DofMerge(const Body& body);

  /// Write the winning request of each DOF into q, then constrain q to the
  /// body's limits and couplings. DOFs nobody asked for keep their value.
  /// Allocates nothing.
  void merge(std::span<const DofRequest> requests, Eigen::Ref<Eigen::VectorXd> q);

  /// The program that won each DOF in the last merge, or -1.
  std::span<const int> winners() const { return winner_program_; }

 private:
  const Body* body_;
  std::vector<int> winner_;          // index into the requests, per DOF
  std::vector<int> winner_program_;  // per DOF
};

}  // namespace prehend
