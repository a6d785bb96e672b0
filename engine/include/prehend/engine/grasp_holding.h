#pragma once
// Can a grasp hold its object? Force closure says whether its contacts
// could resist any wrench at all; this says whether forces within a real
// hand's strength balance the object's weight, and a push of a share of
// that weight in any direction, through the same contacts (friction
// pyramids, soft pads' torsion: grasp_quality.h). Each question is a small
// linear programme over the contacts' edge forces, solved with GLPK's
// simplex (docs/grasp-quality.md).

#include <Eigen/Core>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "prehend/engine/collision_world.h"
#include "prehend/engine/grasp_quality.h"
#include "prehend/engine/scene.h"

namespace prehend {

/// The contacts of one digit (or of the palm) share one limit on their
/// normal forces' sum: what the muscles of that digit can press with.
struct ForceLimit {
  std::vector<int> contacts;  ///< indices into the contact list
  double max_normal_force;    ///< N
};

/// A hand's strength: the most a digit's pad and the palm press with.
/// For a hand of the reference length (0.189 m, anthropometry.h), the
/// mean of men's and women's tip pinch, 66 N (thumb tip against index
/// tip: 80 and 53 N), and of their grip, 410 N (514 and 308 N), at 20-59
/// years (Mathiowetz et al. 1985); scaled with the square of hand length,
/// as a muscle's force follows its cross-section.
struct GripStrength {
  double digit;  ///< N, any one digit's contacts together
  double palm;   ///< N, the palm's contacts together
};
GripStrength grip_strength(double hand_length);

/// The force limits of a grasp's contacts: those on one digit (or the
/// palm) of one hand share its strength.
class DigitLimits {
 public:
  explicit DigitLimits(double hand_length) : strength_(grip_strength(hand_length)) {}
  /// Contact `index` is on `digit` (0 the palm, 1 the thumb ... 5) of hand `side`.
  void add(char side, int digit, int index);
  const std::vector<ForceLimit>& limits() const { return limits_; }

 private:
  GripStrength strength_;
  std::vector<ForceLimit> limits_;
  std::map<std::pair<char, int>, std::size_t> of_;
};

/// A hand sensor's contact as the wrench space and the holding check take
/// it: a soft pad of skin over the finger's or palm's tissue, which resists
/// a twist about its normal (soft_finger_torsion) over a patch of half the
/// sensor's radius (4-6 mm on an adult's fingertip, where its pulp flattens
/// under a firm grip), with the object's friction.
WrenchContact pad_contact(const CollisionWorld& world, const SensorContact& c, const SceneObject& object);

/// What is to be held, and how hard it may be pushed.
struct HoldingLoad {
  double mass = 0.0;  ///< kg
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity{0.0, -9.81, 0.0};  ///< m/s^2 (the world's +Y is up)
  /// The push the grasp must also resist, in any direction, as a share of
  /// the weight (0.2: a carried object's accelerations and knocks).
  double disturbance = 0.2;
};

struct HoldingCheck {
  /// The weight is held, and so is a push of `required_margin` times the
  /// weight in each of holding_directions().
  bool holds = false;
  bool weight_held = false;  ///< the weight alone is held (the push aside)
  double weight = 0.0;    ///< N
  double capacity = 0.0;  ///< N: the largest weight the contacts could hold up (infinity: no bound)
  /// N: capacity - weight, how much more it could carry; negative when it
  /// cannot hold its weight (the safety margin in newtons).
  double extra_load = -1.0;
  double margin = -1.0;          ///< extra_load / weight
  double required_margin = 0.0;  ///< the push tried, a share of the weight (the load's disturbance)
  /// N: the least sum of normal forces that holds the weight (0 if it cannot).
  double grip_force = 0.0;
  /// The first push not resisted (unit; zero when there is none).
  Eigen::Vector3d weakest = Eigen::Vector3d::Zero();
};

/// The pushes tried: up, down and the four ways sideways (the world's axes).
/// The set of loads a grasp holds is convex, so holding these pushes holds
/// every push in their hull, which contains a ball of 1/sqrt(3) of their size
/// (with the 8 diagonals too, 0.81: 0.78 instead of 0.44 ms for 16 contacts,
/// and the scenario suite's outcomes were the same).
const std::vector<Eigen::Vector3d>& holding_directions();

/// Whether the contacts hold the load with forces within the limits (a
/// contact in no limit is unbounded). Hard and soft contacts as in
/// contact_wrenches(); a contact with mu 0 pushes along its normal only.
/// No contacts or no mass: not held, capacity and grip 0. A contact listed
/// twice in the limits, or bad numbers, are an InputError.
HoldingCheck check_holding(const std::vector<WrenchContact>& contacts, const std::vector<ForceLimit>& limits,
                           const HoldingLoad& load);

/// What a grasp of `object` (its id in `world`) lifts: its mass at the centre of its bounds.
HoldingLoad holding_load(const CollisionWorld& world, ObjectId id, const SceneObject& object);

/// Whether the contacts hold the load's weight alone (no push): one LP,
/// for a planner weighing many grasps (check_holding's `grip_force > 0`).
bool holds_weight(const std::vector<WrenchContact>& contacts, const std::vector<ForceLimit>& limits,
                  const HoldingLoad& load);

/// Frees the solver's memory of the calling thread (GLPK keeps an
/// environment per thread): a worker thread that ran holding checks calls
/// it before it ends. Later checks on the thread start a new one.
void release_holding_solver();

/// "holds its 1.96 N with a grip of 3.6 N, and could hold 440 N more" or
/// "would slip: the 2 contacts on 'weight' can hold at most 31 N of the
/// 196 N it weighs".
std::string describe_holding(const HoldingCheck& check, std::size_t contacts, const std::string& object);

}  // namespace prehend
