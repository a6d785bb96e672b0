#pragma once
// The grasp taxonomy (paper 000 §3.1: Cutkosky's, extended with flat and
// non-prehensile grasps) as the behaviours execute it: per type its class,
// opposition and virtual fingers, which fingers close, their pre-shapes and
// closing paths (paper 002 §3.3: from open to clenched), and how the hand's
// reference frame sits on the part's primitive (paper 001 §4.3). The types
// come from one data file, assets/grasps/taxonomy.xml, compiled into the
// program; grasp analysis reads the same file.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "prehend/engine/body.h"
#include "prehend/engine/error.h"
#include "prehend/engine/kinematics.h"

namespace prehend {

/// How the reach places the hand's reference frame (paper 001 §4.3).
enum class GraspReference {
  Palm,   ///< the palm's surface point faces the part: wraps, spheres, disks, hook, platform
  Pinch,  ///< the point between the thumb tip and what it meets, across the part
};

/// Cutkosky's first split, plus the non-prehensile grasps of paper 000 §3.1.
enum class GraspClass { Power, Precision, NonPrehensile };
const char* to_string(GraspClass c);

/// Pinch frame: what the thumb tip closes onto.
enum class PinchMeets {
  IndexTip,    ///< the index fingertip (thumb-index pinch)
  Fingertips,  ///< the centroid of the active fingers' tips (tripod, thumb-n-finger)
  IndexSide,   ///< the side of the index's middle phalanx (lateral pinch)
  None,        ///< nothing: the reference is the index fingertip itself (button press)
};

struct GraspType {
  std::string name;
  std::vector<std::string> aliases;  ///< other names plans may use ("cylindrical")
  std::string description;
  GraspClass grasp_class = GraspClass::Power;
  std::string shape;       ///< prismatic, circular, flat or none: the object shape it suits
  std::string opposition;  ///< pad, palm or side (Iberall)
  /// Groups that oppose each other: "palm" or finger numbers, e.g. {"palm", "2 3 4 5", "1"}.
  std::vector<std::string> virtual_fingers;
  std::string reference_point;  ///< index-mcp, open-hand-centre, pinch-midpoint, tripod-centre, ... (paper 001 §4.3)
  std::vector<int> active_fingers;  ///< 1 thumb ... 5 little
  bool palm = false;                ///< the palm touches the object
  bool holds = true;                ///< a held object is attached to the hand (not so for a push or a press)
  PinchMeets meets = PinchMeets::IndexTip;  ///< Pinch frame only
  SourceLocation where;             ///< in the taxonomy file
  /// Finger postures in degrees, per finger (thumb first), in the chain's DOF
  /// order: thumb CMC flexion, CMC abduction, MCP flexion, IP flexion; fingers
  /// MCP flexion, MCP abduction, PIP flexion, DIP flexion (coupled).
  std::array<std::vector<double>, 5> wide;      ///< widest aperture, at 2/3 of the reach
  std::array<std::vector<double>, 5> preshape;  ///< at the end of the reach
  std::array<std::vector<double>, 5> closed;    ///< end of each finger's closing path
  double palm_clearance = 0.003;  ///< m between the palm and the part's surface at the end of the reach
  GraspReference reference = GraspReference::Palm;
  /// Other ways to hold the thumb (rows as in wide, preshape, closed), tried
  /// by the reach when the tables' thumb would run into the part or the
  /// scene: alongside the part, or abducted round it.
  struct ThumbVariant {
    std::vector<double> wide, preshape, closed;
  };
  std::vector<ThumbVariant> thumb_variants;
};

/// A grasp type's postures for one hand, in radians, in the order of the
/// hand's finger DOFs (thumb first, each chain in DOF order). For a pinch the
/// thumb's closed posture is solved (finger CCD, paper 002 §4.4) so that its
/// tip meets the index fingertip of this hand, whatever its size.
struct HandPostures {
  std::vector<double> wide, preshape, closed;
  /// Pinch: where the closed thumb and index tips meet, in the wrist's frame (m).
  Eigen::Vector3d pinch_point = Eigen::Vector3d::Zero();
};
/// `thumb_variant` 0 uses the tables; k > 0 the type's thumb_variants[k - 1].
/// `opening` (0..1) opens the pre-shape that far towards wide (for parts
/// thinner than the pre-shape expects).
HandPostures hand_postures(const Body& body, char side, const GraspType& type, int thumb_variant = 0, double opening = 0.0);

/// A body at rest with one hand's fingers in `row` (a HandPostures row:
/// thumb first, each chain in DOF order), constrained, its frames computed.
BodyState hand_in_posture(const Body& body, char side, const std::vector<double>& row);

/// The taxonomy compiled into the program (assets/grasps/taxonomy.xml).
const std::vector<GraspType>& grasp_taxonomy();
/// Reads a taxonomy file; errors name the file and line.
std::vector<GraspType> load_grasp_taxonomy(const std::string& path);
std::vector<GraspType> parse_grasp_taxonomy(const std::string& xml, const std::string& file_name);

/// By name or alias. Throws InputError naming the known types when unknown.
const GraspType& find_grasp_type(std::string_view name);
std::vector<std::string> grasp_type_names();

}  // namespace prehend
