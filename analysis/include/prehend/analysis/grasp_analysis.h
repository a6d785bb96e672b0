#pragma once
// Grasp analysis (paper 000 §4, fig. 4): a glove recording replayed on a
// virtual hand in the scene with the engine's 21 sensors; the moment the
// grasp is held; the posture corrected (no segment inside the object, joints
// within limits); then features at three levels and the taxonomy class.
//   basic (§4.1): joint angles, one contact point per touching segment;
//   medium (§4.2): virtual fingers, opposition type, Kang & Ikeuchi's grasp
//     cohesive index;
//   concept (§4.3): the taxonomy type (assets/grasps/taxonomy.xml, through
//     grasp_taxonomy()), power / precision, prehensile or not, the rule that
//     decided and its confidence, a purpose hint from the grasped part.

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

#include "prehend/analysis/glove.h"
#include "prehend/engine/scene.h"

namespace prehend {

struct AnalysisOptions {
  double stable_window = 0.2;  ///< s the set of touching fingers must stay the same (the grasp is held)
  /// A segment counts as touching when its sensor sphere comes within this
  /// of the surface: glove and tracker are accurate to a few millimetres,
  /// and one approximate contact per segment is all classification needs
  /// (paper 000 §4.1, after [KI92]).
  double touch_margin = 0.004;  ///< m
};

/// One contact point per touching segment (the contact web).
struct SegmentContact {
  std::string segment;  ///< H-Anim segment name ("r_carpal_distal_phalanx_2", "r_carpal")
  int finger = 0;       ///< 1 thumb ... 5 little; 0 the palm
  int phalanx = 0;      ///< 1 proximal (the thumb: metacarpal) ... 3 distal; 0 the palm
  Eigen::Vector3d point_hand = Eigen::Vector3d::Zero();   ///< on the object, wrist frame (m)
  Eigen::Vector3d normal_hand = Eigen::Vector3d::Zero();  ///< into the object, wrist frame
  double gap = 0.0;     ///< m between the segment's surface and the object (negative: inside)
};

struct VirtualFinger {
  std::string name;          ///< "palm", "1", "2 3 4 5"
  std::vector<int> fingers;  ///< real fingers; empty for the palm
  Eigen::Vector3d force_direction = Eigen::Vector3d::Zero();  ///< unit, wrist frame
  double cohesion = 1.0;     ///< |sum of the fingers' unit force directions| / count
};

struct GraspAnalysis {
  std::string file, object, part;
  double hand_length = 0.0, hand_breadth = 0.0;  ///< the virtual hand's (m)
  // The held moment.
  double held_from = 0.0, held_to = 0.0;  ///< s
  int held_first_line = 0, held_last_line = 0;
  // Basic features.
  std::vector<std::pair<std::string, double>> joint_angles_deg;  ///< the 20 finger DOFs after correction
  int limit_corrections = 0;          ///< DOFs the joint limits moved
  double penetration_before = 0.0;    ///< m, deepest segment inside the object before the correction
  double penetration_after = 0.0;
  std::vector<int> backed_off_fingers;  ///< fingers opened until no segment was inside
  std::vector<int> closed_fingers;      ///< fingers closed the last few degrees onto the object
  std::vector<SegmentContact> contacts;
  // Medium-level features.
  std::vector<int> touching_fingers;
  bool palm_touching = false;
  std::vector<VirtualFinger> virtual_fingers;
  std::string opposition;         ///< pad, palm, side, or none
  double cohesive_index = 0.0;    ///< Kang & Ikeuchi's, over the real-finger virtual fingers
  double convergence = 0.0;       ///< how much the fingers' force directions turn towards each other across the hand (0 along a prism, large on a ball)
  double fitted_diameter = 0.0;   ///< m, circle through the contacts with their normals (0 when too few)
  /// Disk cues (circular shape, paper 000 §4.2-4.3), about the palm normal
  /// (+X of the wrist frame, the axis of a disk held from above):
  /// the mean |component along it| of the touching digits' force directions
  /// (0 when they all push across it, onto a rim; large on a ball or a
  /// prism the hand wraps), and the angle their directions span round it
  /// (deg; 0 with fewer than two digits).
  double axial_push = 0.0;
  double spread_deg = 0.0;
  /// How deep the digits' contacts reach along the palm normal against how
  /// wide they lie across it (0 with fewer than two): small round the rim of
  /// a disk, about 0.5 or more on a ball.
  double flatness = 0.0;
  // Concept-level features.
  std::string grasp_type;
  std::string grasp_class;        ///< power, precision, non-prehensile
  bool prehensile = false;
  double confidence = 0.0;        ///< 0.5 (a coin toss at a threshold) .. 1
  std::string rule;
  std::string purpose;            ///< "use", "displacement (hand-over)", or empty
};

/// Analyses a recording read with `calibration` (raw → angles) in `scene`,
/// for a grasp of `object`. The virtual hand has the recording's hand length
/// (or the reference 0.189 m). Throws InputError naming the file and line
/// when the recording holds no grasp of the object.
GraspAnalysis analyze_glove_recording(const GloveRecording& recording, const GloveCalibration& calibration,
                                      const Scene& scene, std::string_view object, const AnalysisOptions& options = {});

/// analysis.json: stable key order, features per level.
std::string analysis_json(const GraspAnalysis& analysis);
/// A plan snippet another plan can use: <grasp object="…" part="…" type="…"/>.
std::string grasp_snippet_xml(const GraspAnalysis& analysis);

}  // namespace prehend
