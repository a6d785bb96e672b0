#pragma once
// A path in joint space: waypoints (one value per DOF each) joined by
// straight segments, walked by a progress s in [0, 1] that is spread over the
// waypoints by a given length per segment (the hand's travel, so that a
// minimum-jerk progress gives the hand a bell-shaped speed). The planner
// checks exactly the postures that JointPathProgram then takes, since both
// evaluate the path here.

#include <Eigen/Core>

#include <vector>

namespace prehend {

class JointPath {
 public:
  JointPath() = default;
  /// `lengths[i]` is the length of the segment from waypoint i to i + 1
  /// (any unit, >= 0; all zero: equal shares).
  JointPath(std::vector<Eigen::VectorXd> waypoints, const std::vector<double>& lengths);

  bool empty() const { return waypoints_.empty(); }
  std::size_t size() const { return waypoints_.size(); }
  const std::vector<Eigen::VectorXd>& waypoints() const { return waypoints_; }
  /// Progress at each waypoint: 0 at the first, 1 at the last.
  const std::vector<double>& knots() const { return knots_; }
  /// The posture at progress s (clamped to [0, 1]).
  Eigen::VectorXd at(double s) const;
  /// Writes the posture at s into `out` (sized like a waypoint).
  void at(double s, Eigen::VectorXd& out) const;
  /// The posture `fraction` (0..1) of the way along segment i.
  Eigen::VectorXd on_segment(std::size_t i, double fraction) const;

 private:
  std::vector<Eigen::VectorXd> waypoints_;
  std::vector<double> knots_;
};

}  // namespace prehend
