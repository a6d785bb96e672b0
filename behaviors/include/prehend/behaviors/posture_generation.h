#pragma once
// Grasp posture generation from point pairs (paper 002 §4): the user names a
// point on the product for the palm and one for an active finger; the hand
// is translated so the palm meets its point, turned about it while the
// active finger follows its natural grasping motion until its pad meets its
// point (§4.3.2), turned about the palm-to-finger axis to touch the product
// at the most places (§4.3.3), then the other fingers and the thumb close
// along their natural motion until they touch (§4.3.4). Optional: a finger
// corrected to a goal point by CCD (§4.4), and more contacts by small joint
// perturbations (§4.5). The hand is placed freely (the digital hand of paper
// 002, without the arm): the body is moved so its wrist is where the hand
// must be.

#include <Eigen/Geometry>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "prehend/engine/collision_world.h"
#include "prehend/engine/kinematics.h"
#include "prehend/engine/scene.h"

namespace prehend {

struct PointPairRequest {
  std::string object;                  ///< the product
  char side = 'r';
  std::string type = "medium-wrap";    ///< whose wide-to-closed paths are the natural grasping motion
  Eigen::Vector3d palm_target = Eigen::Vector3d::Zero();    ///< world, on the product's surface
  int active_finger = 2;                                     ///< 2 index ... 5 little
  Eigen::Vector3d active_target = Eigen::Vector3d::Zero();  ///< world, on the product's surface
  /// §4.4: move this finger's tip to this point by CCD after the rough posture.
  std::optional<std::pair<int, Eigen::Vector3d>> correction;
  bool maximise_contacts = true;  ///< §4.5
  /// When given, only wrist poses it accepts are kept in the roll search
  /// (§4.3.3): a hand on an arm must be where the arm can take it.
  std::function<bool(const Eigen::Isometry3d& world_from_wrist)> reachable;
};

struct GeneratedPosture {
  enum class Outcome { Success, CannotReach, Collides };
  Outcome outcome = Outcome::CannotReach;
  std::string reason;
  Eigen::Isometry3d world_from_wrist = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q;                     ///< the body's DOFs, the fingers posed
  Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();  ///< moved so the wrist is at world_from_wrist
  std::vector<SensorContact> contacts;   ///< the hand's sensors touching the product
  double active_residual = 0.0;          ///< m between the active finger's pad and its target
  double roll = 0.0;                     ///< rad about the palm-to-finger axis (§4.3.3)
  int contacts_before_perturbation = 0;  ///< §4.5
};
const char* to_string(GeneratedPosture::Outcome o);

/// Generates the posture for `human` of `scene`. The world must hold the
/// scene with that human's hand sensors from `first_sensor` (21, as
/// hand_sensor_layout orders them); `state` is the human's posture to start
/// from (the arm's posture only fixes the wrist's place on the body).
GeneratedPosture generate_grasp_posture(const Body& body, const BodyState& state, CollisionWorld& world,
                                        SensorId first_sensor, const Scene& scene, const PointPairRequest& request);

}  // namespace prehend
