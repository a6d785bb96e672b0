#include "prehend/motor/dof_merge.h"

#include <algorithm>

#include "prehend/engine/error.h"

namespace prehend {

DofMerge::DofMerge(const Body& body)
    : body_(&body), winner_(body.dof_count(), -1), winner_program_(body.dof_count(), -1) {}

void DofMerge::merge(std::span<const DofRequest> requests, Eigen::Ref<Eigen::VectorXd> q) {
  std::fill(winner_.begin(), winner_.end(), -1);
  for (int i = 0; i < static_cast<int>(requests.size()); ++i) {
    const DofRequest& r = requests[i];
    if (r.dof < 0 || r.dof >= body_->dof_count())
      throw InputError("motor request for DOF " + std::to_string(r.dof) + ", the body has " +
                       std::to_string(body_->dof_count()));
    int& w = winner_[r.dof];
    if (w < 0) {
      w = i;
      continue;
    }
    const DofRequest& best = requests[w];
    if (r.priority > best.priority || (r.priority == best.priority && r.start_order > best.start_order)) w = i;
  }
  for (DofId d = 0; d < body_->dof_count(); ++d) {
    winner_program_[d] = winner_[d] < 0 ? -1 : requests[winner_[d]].program;
    if (winner_[d] >= 0) q[d] = requests[winner_[d]].value;
  }
  body_->constrain(q);
}

}  // namespace prehend
