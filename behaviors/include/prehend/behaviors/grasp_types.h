#pragma once
// Grasp types the behaviours can execute: which fingers close, their
// pre-shapes and closing paths (paper 002 §3.3: from open to clenched), and
// how the hand's reference frame sits on the part's primitive (paper 001
// §4.3). This is the starting set (a medium wrap, usable on cylinders,
// spheres and boxes); the full taxonomy, shared with grasp analysis, comes
// with the grasp-knowledge work.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "prehend/engine/body.h"

namespace prehend {

/// Where the hand's reference frame sits (paper 001 §4.3).
enum class GraspReference {
  Palm,   ///< on the palm's surface: wraps, the palm against the part
  Pinch,  ///< midway between the thumb and index fingertips, across the part
};

struct GraspType {
  std::string name;
  std::string description;
  std::vector<int> active_fingers;  ///< 1 thumb ... 5 little
  bool palm = false;                ///< the palm touches the object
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

/// Throws InputError naming the known types when `name` is unknown.
const GraspType& find_grasp_type(std::string_view name);
std::vector<std::string> grasp_type_names();

}  // namespace prehend
