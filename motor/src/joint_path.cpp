#include "prehend/motor/joint_path.h"

#include <algorithm>

#include "prehend/engine/error.h"

namespace prehend {

JointPath::JointPath(std::vector<Eigen::VectorXd> waypoints, const std::vector<double>& lengths)
    : waypoints_(std::move(waypoints)) {
  if (waypoints_.empty()) return;
  if (lengths.size() + 1 != waypoints_.size())
    throw InputError("joint path: " + std::to_string(waypoints_.size()) + " waypoints need " +
                     std::to_string(waypoints_.size() - 1) + " segment lengths, got " + std::to_string(lengths.size()));
  double total = 0.0;
  for (double l : lengths) total += std::max(l, 0.0);
  knots_.assign(1, 0.0);
  const double n = static_cast<double>(lengths.size());
  for (std::size_t i = 0; i < lengths.size(); ++i)
    knots_.push_back(total > 0.0 ? knots_.back() + std::max(lengths[i], 0.0) / total : double(i + 1) / n);
  knots_.back() = 1.0;
}

void JointPath::at(double s, Eigen::VectorXd& out) const {
  if (waypoints_.size() == 1 || s <= 0.0) {
    out = waypoints_.front();
    return;
  }
  if (s >= 1.0) {
    out = waypoints_.back();
    return;
  }
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(knots_.begin(), knots_.end(), s) - knots_.begin()) - 1;
  const double span = knots_[i + 1] - knots_[i];
  const double u = span > 0.0 ? (s - knots_[i]) / span : 1.0;
  out = (1.0 - u) * waypoints_[i] + u * waypoints_[i + 1];
}

Eigen::VectorXd JointPath::at(double s) const {
  Eigen::VectorXd out;
  at(s, out);
  return out;
}

Eigen::VectorXd JointPath::on_segment(std::size_t i, double fraction) const {
  return (1.0 - fraction) * waypoints_[i] + fraction * waypoints_[i + 1];
}

}  // namespace prehend
