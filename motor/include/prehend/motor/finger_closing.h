#pragma once
// Closing one finger onto a part (paper 002 §3.3, the natural closing), as
// a sequence of steps of a closing parameter per chain joint (0 the finger
// as it started, 1 the type's closed posture). The proximal joint leads, so
// a finger rolls onto a round part from its base and the distal joints wrap
// round it; a segment that touches what the finger closes on stops, with
// every joint proximal to it. A step that would put a sensor deeper than the
// contact tolerance is shortened by bisection (paper 001 §4.3 dichotomy) and
// the finger stops there. A finger that slides on supports (a pinch of a
// coin: the fingertips meet the table beside it) instead curls its distal
// joints on while the proximal ones go only as far as the support lets them,
// so the fingertip slides along the table onto the rim.
//
// CloseFingerProgram runs it tick by tick against the world's contacts; the
// reach planner runs it ahead of time against the scene, to know whether
// the grasp it plans will close on the part.

#include <functional>
#include <span>
#include <vector>

namespace prehend {

class FingerClosing {
 public:
  /// How deep the finger's sensors would be at some DOF values: all within
  /// the tolerance, deeper only in a support (the table), or deeper in
  /// something else.
  enum class Depth { Within, IntoSupport, TooDeep };
  using DepthAt = std::function<Depth(std::span<const double>)>;

  /// `open` and `closed`: the finger's DOF values at the start and fully
  /// closed; `joint_of[i]`: the chain joint (0 proximal) DOF i belongs to;
  /// `joints`: how many joints the chain has.
  FingerClosing(std::vector<double> open, std::vector<double> closed, std::vector<int> joint_of, int joints);

  /// From now on a step too deep only into a support slides along it.
  void slide_on_supports() { slides_ = true; }

  /// The DOF values at the current closing.
  void values(std::span<double> out) const;
  /// Every joint stopped or fully closed.
  bool done() const;
  /// One step: each moving joint's parameter goes up by `step` (times the
  /// joint's rate). Returns false when nothing moved (done()).
  bool advance(double step, const DepthAt& depth_at);
  /// The segment on chain joint `joint` touches what the finger closes on:
  /// it and every joint proximal to it stop.
  void stop_through(int joint);

 private:
  double rate(std::size_t joint) const;
  double full_step(std::size_t joint, double step) const;
  void pose(const std::vector<double>& c, std::span<double> out) const;

  std::vector<double> open_, closed_;
  std::vector<int> joint_of_;
  std::vector<double> c_, next_, trial_;  // per chain joint, 0..1; trial_ per DOF
  std::vector<bool> frozen_;              // per chain joint
  bool slides_ = false;
};

}  // namespace prehend
