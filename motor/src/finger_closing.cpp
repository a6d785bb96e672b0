#include "prehend/motor/finger_closing.h"

#include <algorithm>

namespace prehend {

FingerClosing::FingerClosing(std::vector<double> open, std::vector<double> closed, std::vector<int> joint_of,
                             int joints)
    : open_(std::move(open)),
      closed_(std::move(closed)),
      joint_of_(std::move(joint_of)),
      c_(static_cast<std::size_t>(joints), 0.0),
      trial_(open_.size()),
      frozen_(static_cast<std::size_t>(joints), false) {}

void FingerClosing::pose(const std::vector<double>& c, std::span<double> out) const {
  for (std::size_t i = 0; i < open_.size(); ++i) out[i] = open_[i] + c[joint_of_[i]] * (closed_[i] - open_[i]);
}

void FingerClosing::values(std::span<double> out) const { pose(c_, out); }

bool FingerClosing::done() const {
  for (std::size_t j = 0; j < c_.size(); ++j)
    if (!frozen_[j] && c_[j] < 1.0) return false;
  return true;
}

// The proximal joint leads (paper 002 §3.3's natural closing: the finger
// rolls onto the object from its base), so proximal segments meet a round
// object before the tip and the distal joints wrap round it.
double FingerClosing::rate(std::size_t joint) const { return joint == 0 ? 1.6 : 1.0; }

double FingerClosing::full_step(std::size_t joint, double step) const {
  return (!frozen_[joint] && c_[joint] < 1.0) ? std::min(1.0, c_[joint] + step * rate(joint)) : c_[joint];
}

void FingerClosing::stop_through(int joint) {
  for (int j = 0; j <= joint && j < static_cast<int>(frozen_.size()); ++j) frozen_[static_cast<std::size_t>(j)] = true;
}

bool FingerClosing::advance(double step, const DepthAt& depth_at) {
  auto too_deep = [&](std::span<const double> v) { return depth_at(v) != Depth::Within; };
  if (done()) return false;
  next_.resize(c_.size());
  for (std::size_t j = 0; j < c_.size(); ++j) next_[j] = full_step(j, step);
  pose(next_, trial_);
  const Depth full = depth_at(trial_);
  if (full == Depth::Within) {
    c_ = next_;
    return true;
  }
  // Too deep in a support: the distal joints curl on while the proximal ones go only
  // as far as they can (one more joint held back each try), so a fingertip
  // pressed on the table slides along it instead of stopping.
  for (std::size_t held = 0; slides_ && full == Depth::IntoSupport && held + 1 < c_.size(); ++held) {
    bool distal_moves = false;
    for (std::size_t j = held + 1; j < c_.size(); ++j) distal_moves = distal_moves || full_step(j, step) > c_[j];
    if (!distal_moves) break;
    auto trial_at = [&](double share) {
      for (std::size_t j = 0; j < c_.size(); ++j)
        next_[j] = j <= held ? c_[j] + share * (full_step(j, step) - c_[j]) : full_step(j, step);
      pose(next_, trial_);
      return !too_deep(trial_);
    };
    if (!trial_at(0.0)) continue;
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 6; ++it) {
      const double mid = 0.5 * (lo + hi);
      (trial_at(mid) ? lo : hi) = mid;
    }
    trial_at(lo);
    c_ = next_;
    return true;
  }
  // Dichotomy (paper 001 §4.3): the largest part of the step that keeps
  // every sensor within the tolerance; what remains would go too deep, so
  // the moving joints stop there.
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 10; ++it) {
    const double mid = 0.5 * (lo + hi);
    for (std::size_t j = 0; j < c_.size(); ++j) next_[j] = c_[j] + mid * (full_step(j, step) - c_[j]);
    pose(next_, trial_);
    (too_deep(trial_) ? hi : lo) = mid;
  }
  for (std::size_t j = 0; j < c_.size(); ++j) next_[j] = c_[j] + lo * (full_step(j, step) - c_[j]);
  for (std::size_t j = 0; j < c_.size(); ++j)
    if (!frozen_[j] && c_[j] < 1.0) frozen_[j] = true;
  c_ = next_;
  return true;
}

}  // namespace prehend
