#pragma once
// The behaviours a plan composes. Each starts motor programs and finishes
// with an outcome; see behavior.h for the lifecycle.

#include <Eigen/Geometry>

#include <string>

#include "prehend/behaviors/behavior.h"
#include "prehend/behaviors/grasp_frames.h"
#include "prehend/behaviors/grasp_types.h"
#include "prehend/motor/joint_path.h"

namespace prehend {

/// Moves the hand to a grasp pose on a part: first to a pre-grasp pose
/// `approach_distance` back along the approach direction, then in, along one
/// minimum-jerk profile (a bell-shaped hand speed), while the fingers open
/// wider than the part (widest at two thirds of the reach) and then to the
/// grasp type's pre-shape. Fails with "cannot reach" and the IK residual.
class ReachBehavior : public Behavior {
 public:
  struct Params {
    std::string object, part;  ///< part empty: the object's first part
    char side = 'r';
    std::string type = "medium-wrap";
    double duration = 0.0;           ///< s; 0: from the way (ReachBehavior::start_reach)
    double approach_distance = 0.08;  ///< m
    /// The reach is for taking the object (a take's first step): it fails
    /// before moving when the hand cannot hold the object (cannot_hold()).
    bool to_hold = false;
    bool bimanual = false;  ///< the other hand takes the object too
  };
  explicit ReachBehavior(Params p) : Behavior("reach"), p_(std::move(p)) {}
  /// The pose chosen (after start).
  const GraspTarget& target() const { return target_; }
  Subject subject() const override { return {p_.side, p_.object}; }

 private:
  void on_start(BehaviorContext& ctx) override;
  void on_update(BehaviorContext& ctx) override;
  void start_reach(BehaviorContext& ctx);
  Params p_;
  GraspTarget target_;
  ProgramId step_ = -1;   // the steps towards the part, when it is out of reach from where the actor stands
  ProgramId wait_for_ = -1;  // the other hand's reach's steps, for the second reach of a two-handed take
  ProgramId reach_ = -1;
  bool paired_ = false;  // the second reach of a two-handed take
  std::vector<DofId> path_dofs_;  // the reach's, planned from where it starts
  JointPath path_;
};

/// Closes the grasp type's fingers along their paths until they touch; on
/// success the object is attached to the hand and the fingers are held.
class GraspBehavior : public Behavior {
 public:
  struct Params {
    std::string object, part;
    char side = 'r';
    std::string type = "medium-wrap";
    double duration = 0.8;  ///< s for a finger's whole closing path
    bool bimanual = false;  ///< one of two hands: the other hand provides the opposition
  };
  explicit GraspBehavior(Params p) : Behavior("grasp"), p_(std::move(p)) {}

 private:
  void on_start(BehaviorContext& ctx) override;
  void on_update(BehaviorContext& ctx) override;
  void close_fingers(BehaviorContext& ctx, double duration);
  bool palm_touches(BehaviorContext& ctx) const;
  void open_thumb(BehaviorContext& ctx);
  void draw_palm_in(BehaviorContext& ctx);
  void finish(BehaviorContext& ctx);
  Params p_;
  GraspType type_;
  ObjectId object_ = -1;
  std::vector<std::pair<int, ProgramId>> fingers_;  // finger number, program
  // A palm grasp from the side opens the thumb, draws the palm onto the
  // part, then closes the fingers (palm_first_); from above, the fingers
  // close first, and if the palm is still off the part the thumb opens, the
  // palm comes on and they close again, once (reclosed_).
  enum class Phase { ThumbOpen, PalmIn, Closing } phase_ = Phase::Closing;
  ProgramId palm_in_ = -1, thumb_open_ = -1;
  bool palm_first_ = false, reclosed_ = false;
};

/// Grasps with a posture generated from point pairs (paper 002 §4): the palm
/// on one product point, the active finger's pad on another. The arm takes
/// the wrist there (through a pose 8 cm back along the palm's normal) while
/// the fingers open and then take the generated posture; then the object is
/// held. Fails with paper 002's outcomes (cannot reach the target point,
/// reaches it but collides), or "cannot reach" when the arm cannot get there.
class PostureBehavior : public Behavior {
 public:
  struct Params {
    std::string object;
    char side = 'r';
    std::string type = "medium-wrap";  ///< its closing paths are the natural grasping motion
    Eigen::Vector3d palm_target = Eigen::Vector3d::Zero();    ///< world (m)
    int finger = 2;                                            ///< the active finger, 2 index .. 5 little
    Eigen::Vector3d finger_target = Eigen::Vector3d::Zero();  ///< world (m)
    double duration = 1.2;                                     ///< s of the reach
  };
  explicit PostureBehavior(Params p) : Behavior("posture"), p_(std::move(p)) {}

 private:
  void on_start(BehaviorContext& ctx) override;
  void on_update(BehaviorContext& ctx) override;
  Params p_;
  ObjectId object_ = -1;
  ProgramId reach_ = -1, fingers_ = -1;
};

/// Carries the held object by an offset (lift: straight up), keeping the
/// hand's orientation.
class CarryBehavior : public Behavior {
 public:
  struct Params {
    char side = 'r';
    Eigen::Vector3d offset = Eigen::Vector3d(0, 0.1, 0);  ///< m, world
    double duration = 1.0;
  };
  CarryBehavior(std::string type, Params p) : Behavior(std::move(type)), p_(std::move(p)) {}

 private:
  void on_start(BehaviorContext& ctx) override;
  void on_update(BehaviorContext& ctx) override;
  Params p_;
  ProgramId move_ = -1;
};

/// Opens the hand and lets go of the held object (it stays where it is).
class ReleaseBehavior : public Behavior {
 public:
  struct Params {
    char side = 'r';
    double duration = 0.5;
  };
  explicit ReleaseBehavior(Params p) : Behavior("release"), p_(p) {}

 private:
  void on_start(BehaviorContext& ctx) override;
  void on_update(BehaviorContext& ctx) override;
  Params p_;
  ProgramId open_ = -1;
};

/// Lowers the held object until it touches a support, then releases it.
class PlaceBehavior : public Behavior {
 public:
  struct Params {
    char side = 'r';
    double duration = 1.2;   ///< s for the descent
    double max_drop = 0.3;   ///< m
  };
  explicit PlaceBehavior(Params p) : Behavior("place"), p_(p) {}

 private:
  void on_start(BehaviorContext& ctx) override;
  void on_update(BehaviorContext& ctx) override;
  Params p_;
  ProgramId lower_ = -1, open_ = -1;
  ObjectId held_ = -1;
  double support_top_ = -1e9;  // m, the top of the support under the object
  void settle(BehaviorContext& ctx);
};

/// Back to the rest posture of the arm, the trunk and (holding nothing) the
/// hand, along a path in joint space planned clear of the scene: straight,
/// by way of the hand drawn back (up to 25 cm, as far as the arm reaches),
/// or round what is in the way. Fails with "collides" when there is none.
class RetractBehavior : public Behavior {
 public:
  struct Params {
    char side = 'r';
    double duration = 1.2;
  };
  explicit RetractBehavior(Params p) : Behavior("retract"), p_(p) {}

 private:
  void on_start(BehaviorContext& ctx) override;
  void on_update(BehaviorContext& ctx) override;
  JointPath plan_back(BehaviorContext& ctx, const std::vector<DofId>& dofs, bool with_fingers,
                      const Eigen::VectorXd& withdrawn);
  Params p_;
  ProgramId move_ = -1;
  ProgramId step_back_ = -1;  // to where the actor stood at the start, after a reach stepped away
};

class WaitBehavior : public Behavior {
 public:
  explicit WaitBehavior(double duration) : Behavior("wait"), duration_(duration) {}

 private:
  void on_start(BehaviorContext&) override {}
  void on_update(BehaviorContext& ctx) override;
  double duration_;
};

}  // namespace prehend
