#include "prehend/engine/finger_ik.h"

#include <array>
#include <cmath>

#include "prehend/engine/error.h"
#include "halton.h"

namespace prehend {
namespace {

constexpr std::size_t kMaxChainDofs = 16;
using ChainValues = std::array<double, kMaxChainDofs>;

// Angle about unit axis w that turns a towards b (both relative to the pivot),
// after projecting them onto the plane normal to w.
double best_angle(const Eigen::Vector3d& w, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d pa = a - w.dot(a) * w;
  const Eigen::Vector3d pb = b - w.dot(b) * w;
  if (pa.squaredNorm() < 1e-18 || pb.squaredNorm() < 1e-18) return 0.0;
  return std::atan2(w.dot(pa.cross(pb)), pa.dot(pb));
}

class FingerCcd {
 public:
  FingerCcd(const Body& body, const Chain& chain, BodyState& state, const Eigen::Vector3d& target,
            const Eigen::Vector3d& tip_point)
      : body_(body), chain_(chain), state_(state), target_(target), tip_point_(tip_point) {}

  double error() const { return (world_point(state_, chain_.tip, tip_point_) - target_).norm(); }

  void save(ChainValues& v) const {
    for (std::size_t c = 0; c < chain_.dofs.size(); ++c) v[c] = state_.q[chain_.dofs[c]];
  }
  void load(const ChainValues& v) {
    for (std::size_t c = 0; c < chain_.dofs.size(); ++c) state_.q[chain_.dofs[c]] = v[c];
    body_.constrain(state_.q);
    update_subtree(body_, chain_.joints.front(), state_);
  }

  // Start posture of restart `attempt` (>= 1): mid-range, then a fixed Halton
  // sequence over the ranges, so restarts are deterministic.
  void load_start(int attempt) {
    for (std::size_t c = 0; c < chain_.dofs.size(); ++c) {
      const DofId d = chain_.dofs[c];
      const double lo = body_.dof_min(d), hi = body_.dof_max(d);
      state_.q[d] = attempt == 1 ? 0.5 * (lo + hi) : detail::restart_value(attempt, static_cast<int>(c), lo, hi);
    }
    body_.constrain(state_.q);
    update_subtree(body_, chain_.joints.front(), state_);
  }

  // Sweeps from the distal DOF to the proximal one until converged or stalled.
  // Returns the number of sweeps and whether it stalled.
  std::pair<int, bool> run(const FingerIkOptions& options) {
    double previous = error();
    int stalled = 0, sweeps = 0;
    while (sweeps < options.max_sweeps && previous > options.tolerance) {
      ++sweeps;
      for (auto j = chain_.joints.rbegin(); j != chain_.joints.rend(); ++j)
        for (int k = body_.joint_dof_count(*j) - 1; k >= 0; --k) turn(*j, body_.first_dof(*j) + k);
      const double e = error();
      if (e > previous * (1.0 - 1e-4)) {
        if (++stalled >= 3) return {sweeps, true};
      } else {
        stalled = 0;
      }
      previous = e;
    }
    return {sweeps, false};
  }

 private:
  void turn(JointId j, DofId d) {
    if (body_.dof_is_dependent(d)) return;
    const Eigen::Vector3d pivot = state_.world_from_joint[j].translation();
    const Eigen::Vector3d tip = world_point(state_, chain_.tip, tip_point_);
    const double angle = best_angle(dof_world_axis(body_, state_, d), tip - pivot, target_ - pivot);
    // A coupled driver also turns its dependents, so the exact single-axis
    // angle overshoots: try shorter steps too and keep the best. Every trial
    // starts from the same saved values, since constrain() may also move the
    // coupled DOFs of this chain.
    ChainValues saved;
    save(saved);
    const double old = state_.q[d];
    double best_scale = 0.0, best_error = error();
    for (double scale : {1.0, 0.6, 0.35}) {
      state_.q[d] = old + scale * angle;
      body_.constrain(state_.q);
      update_subtree(body_, j, state_);
      const double e = error();
      if (e < best_error - 1e-12) {
        best_error = e;
        best_scale = scale;
      }
      for (std::size_t c = 0; c < chain_.dofs.size(); ++c) state_.q[chain_.dofs[c]] = saved[c];
    }
    state_.q[d] = old + best_scale * angle;
    body_.constrain(state_.q);
    update_subtree(body_, j, state_);
  }

  const Body& body_;
  const Chain& chain_;
  BodyState& state_;
  Eigen::Vector3d target_, tip_point_;
};

}  // namespace

IkResult solve_finger_ccd(const Body& body, const Chain& chain, BodyState& state, const Eigen::Vector3d& target,
                          const FingerIkOptions& options) {
  return solve_finger_ccd(body, chain, state, target, chain.tip_point, options);
}

IkResult solve_finger_ccd(const Body& body, const Chain& chain, BodyState& state, const Eigen::Vector3d& target,
                          const Eigen::Vector3d& tip_point, const FingerIkOptions& options) {
  if (chain.dofs.size() > kMaxChainDofs) throw InputError("finger chain '" + chain.name + "' has too many DOFs");
  FingerCcd ccd(body, chain, state, target, tip_point);
  body.constrain(state.q);
  update_subtree(body, chain.joints.front(), state);

  // Farther than the straightened finger: no posture can touch the target, so
  // one attempt points the finger at it.
  double length = tip_point.norm();
  for (std::size_t j = 1; j < chain.joints.size(); ++j) length += body.offset(chain.joints[j]).norm();
  const double distance = (target - state.world_from_joint[chain.joints.front()].translation()).norm();
  const bool too_far = distance > length + options.tolerance;
  const int attempts = too_far ? 1 : std::max(1, options.max_attempts);

  IkResult result;
  ChainValues best;
  ccd.save(best);
  double best_error = ccd.error();
  bool best_stalled = false;
  for (int a = 0; a < attempts; ++a) {
    if (a > 0) ccd.load_start(a);
    const auto [sweeps, stalled] = ccd.run(options);
    result.iterations += sweeps;
    result.attempts = a + 1;
    if (ccd.error() < best_error || a == 0) {
      best_error = ccd.error();
      best_stalled = stalled;
      ccd.save(best);
    }
    if (best_error <= options.tolerance) break;
  }
  ccd.load(best);
  result.position_error = ccd.error();
  if (result.position_error <= options.tolerance) result.status = IkStatus::Converged;
  else if (too_far || best_stalled) result.status = IkStatus::Unreachable;
  else result.status = IkStatus::IterationLimit;
  return result;
}

}  // namespace prehend
