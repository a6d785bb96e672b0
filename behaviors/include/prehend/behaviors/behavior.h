#pragma once
// Behaviours (paper 000 §5.2) are goal-directed: reach a pose, close the hand
// with a grasp type, lift, place, release... A behaviour starts motor
// programs, reacts to their ends and to contacts, and finishes with an
// Outcome (success, or a failure kind with its reason). Lifecycle as in
// BehaviorTree.CPP: start() once, update() every tick while running, halt()
// from outside; a behaviour releases the programs it owns when it ends,
// except those it hands to its hand (the hold of a grasp).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "prehend/behaviors/outcome.h"
#include "prehend/engine/collision_world.h"
#include "prehend/engine/grasp_holding.h"
#include "prehend/engine/grasp_quality.h"
#include "prehend/engine/scene.h"
#include "prehend/motor/motor_control.h"

namespace prehend {

/// A contact of a finished grasp, for the report.
struct GraspContact {
  std::string sensor;   ///< e.g. "r_carpal_distal_phalanx_2"
  std::string segment;  ///< the segment carrying it
  int finger;           ///< 0 palm, 1 thumb ... 5 little
  SensorContact contact;
  /// The soft pad's torsion limit (m of moment per newton, WrenchContact::torsion).
  double torsion = 0.0;
};

struct GraspRecord {
  char side;
  std::string object, part, type, choice_reason;
  double time;
  std::vector<GraspContact> contacts;
  std::vector<int> active_fingers, touching_fingers;
  /// The final contacts as wrenches are made of (a two-handed grasp: both
  /// hands'), with the object's friction, the centre of its bounds and its
  /// largest radius from there; and their stability, once evaluated
  /// (paper 002 §5, GraspIt's conventions).
  std::vector<WrenchContact> wrench;
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
  double torque_scale = 1.0;
  bool force_closure = false;
  double epsilon = 0.0, volume = 0.0;
  /// Each digit's and palm's contacts in `wrench` with its strength
  /// (grip_strength of the hand), the object's mass, and whether they hold
  /// it (grasp_holding.h): checked when the grasp is to lift the object;
  /// a two-handed one once both hands are on it.
  std::vector<ForceLimit> force_limits;
  double mass = 0.0;
  std::optional<HoldingCheck> holding;
};

/// One hand of an actor, and what it holds.
struct Hand {
  char side = 'r';
  const Chain* arm = nullptr;
  std::array<const Chain*, 5> fingers{};  ///< thumb first
  SensorId first_sensor = 0;              ///< its 21 sensors are consecutive (hand_sensors.h order)
  std::optional<ObjectId> held;
  ProgramId hold = -1;                    ///< keeps the fingers closed while holding
  std::string held_part, grasp_type;
  int thumb_variant = 0;                  ///< how the last reach pre-shaped the thumb (grasp_types.h)
  double palm_gap = 0.025;                ///< m the last reach left between palm and part (clearance and stand-off)
};

/// A virtual human as the behaviours see it.
struct Actor {
  std::string name;
  int index = 0;
  const Body* body = nullptr;
  BodyState* state = nullptr;
  MotorControl* motor = nullptr;
  Hand right, left;
  std::vector<GraspRecord> grasps;
  /// The trunk lean and turn (deg) the last reach planned, and when it
  /// started: a reach of the other hand starting in the same tick (a
  /// two-handed take) plans with the same, so that both arms' paths are
  /// made for the trunk they will both have.
  struct PlannedLean {
    double time = -1.0;
    double lean = 0.0;
    double twist = 0.0;
    /// Where that reach steps to first (its steps' program), for the other
    /// hand's reach to plan from there and start with it.
    std::optional<Eigen::Isometry3d> stance;
    ProgramId steps = -1;
    double duration = 0.0;  ///< s that reach takes, once it started: the other hand's takes the same
  } reach_lean;
  /// The steps back home a retract started: one retract of a two-handed
  /// pair steps back, the other does not start steps of its own.
  ProgramId steps_back = -1;

  Hand& hand(char side) { return side == 'l' ? left : right; }
  /// The hand's sensors: ids first_sensor .. first_sensor + 20.
  std::vector<SensorId> sensors(const Hand& hand) const;
};

struct BehaviorContext {
  const Scene& scene;
  CollisionWorld& world;
  Actor& actor;
  double time;  ///< s, start of this tick
  double dt;    ///< s
  /// A grasp that cannot hold what it lifts fails (else it lifts it and its
  /// record says it would slip): the plan's slip attribute.
  bool grasps_must_hold = true;
  MotorContext motor() const { return {*actor.body, *actor.state, world, time, dt}; }
};

enum class BehaviorStatus { Idle, Running, Done };

class Behavior {
 public:
  explicit Behavior(std::string type) : type_(std::move(type)) {}
  virtual ~Behavior();
  Behavior(const Behavior&) = delete;
  Behavior& operator=(const Behavior&) = delete;

  const std::string& type() const { return type_; }
  BehaviorStatus status() const { return status_; }
  const Outcome& outcome() const { return outcome_; }
  double start_time() const { return start_time_; }
  /// What the behaviour chose or found, for the report ("palm facing ...").
  const std::string& detail() const { return detail_; }
  double end_time() const { return end_time_; }
  /// The hand the behaviour moves ('r', 'l', or 0) and the object it acts
  /// on (empty for none), for the report's motion figures.
  struct Subject {
    char hand = 0;
    std::string object;
  };
  virtual Subject subject() const { return {}; }

  void start(BehaviorContext& ctx);
  void update(BehaviorContext& ctx);
  void halt(BehaviorContext& ctx, const std::string& reason);

 protected:
  virtual void on_start(BehaviorContext& ctx) = 0;
  virtual void on_update(BehaviorContext& ctx) = 0;
  void succeed(BehaviorContext& ctx);
  void fail(BehaviorContext& ctx, OutcomeKind kind, const std::string& reason);
  /// Starts a program owned by this behaviour (released when it ends).
  ProgramId run(BehaviorContext& ctx, std::unique_ptr<MotorProgram> program);
  /// Hands an owned program over (it is no longer released at the end).
  void hand_over(ProgramId id);
  /// Ends the behaviour as its program ended: success when it reached its
  /// goal, `failure` with the program's reason when it stopped.
  void end_with(BehaviorContext& ctx, ProgramId program, OutcomeKind failure);
  void set_detail(std::string d) { detail_ = std::move(d); }

 private:
  void end(BehaviorContext& ctx);
  std::string type_;
  BehaviorStatus status_ = BehaviorStatus::Idle;
  Outcome outcome_;
  double start_time_ = 0.0, end_time_ = 0.0;
  std::vector<ProgramId> owned_;
  std::string detail_;
};

}  // namespace prehend
