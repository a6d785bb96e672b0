#pragma once
// Automatic grasp choice (paper 001 §4.2, Table 2, and paper 000 §5.1): from
// the part's primitive, the object's mass, this virtual human's hand size
// and an optional task, the grasp type of the taxonomy and the hand(s), each
// with the reason it was chosen. Sizes are compared with the width and
// length of *this* hand, so a small hand may need two where a large one
// needs one. The thresholds are a configuration with documented defaults
// (assets/grasps/grasp_choice.xml).

#include <string>

#include "prehend/engine/scene.h"

namespace prehend {

/// The thresholds of the choice. Lengths are multiples of the hand breadth B
/// (across the knuckles) or the hand length L (wrist crease to middle
/// fingertip); masses in kg.
struct GraspChoiceConfig {
  double power_mass = 0.2;             ///< heavier: a power grasp (paper 001 §4.2: the mass threshold)
  double two_hands_mass = 6.0;         ///< heavier: two hands
  double fixed_mass = 30.0;            ///< heavier (or a support): it cannot be lifted, non-prehensile grasps only
  double pinch_max_length = 0.4;       ///< × B: less room along the fingers than two fingers need: a pinch
  double thin_max_diameter = 0.2;      ///< × B: thinner cylinders are pinched (light) or wrapped tight (heavy)
  double flat_max_thickness = 0.08;    ///< × B: thinner boxes (a card, a key) take a lateral pinch
  double small_wrap_max_diameter = 0.45;  ///< × B: up to this, a small-diameter wrap (or a light-tool wrap)
  double large_wrap_min_diameter = 1.0;   ///< × B: from this, a large-diameter wrap
  double disk_max_height = 0.5;        ///< × the diameter: a flatter cylinder is a disk
  double tripod_max_diameter = 0.6;    ///< × B: light spheres up to this take a tripod
  double precision_sphere_max_diameter = 0.7;  ///< × B: light spheres up to this take the fingertips; larger fill the hand (power sphere)
  double one_hand_max_diameter = 1.3;  ///< × L: larger cylinders and spheres need two hands
  double one_hand_max_width = 1.0;     ///< × L: boxes wider than this between their narrowest faces need two hands
  double button_max_size = 0.35;       ///< × B: a fixed part this small is pressed
  double hook_max_diameter = 0.4;      ///< × B: a fixed bar this thin is hooked

  /// Reads <grasp-choice version="1"> with one attribute per threshold
  /// (names as above with '-' for '_'); missing ones keep their defaults.
  /// Errors name the file and line.
  static GraspChoiceConfig load(const std::string& path);
  static GraspChoiceConfig parse(const std::string& xml, const std::string& file_name);
};

/// What the grasp is for (paper 000 §4.3): none lets the object decide.
enum class GraspTask { Any, Power, Precision };

struct HandSize {
  double length = 0.189;   ///< m, wrist crease to the middle fingertip
  double breadth = 0.088;  ///< m, across the metacarpal heads
};

struct GraspChoice {
  std::string type;        ///< a taxonomy type name
  bool two_hands = false;  ///< both hands, on opposite sides of the part
  bool non_prehensile = false;
  std::string rule;        ///< which rule decided ("mass", "too small", ...)
  /// "cylinder Ø 67 mm, height 120 mm, mass 0.25 kg, hand breadth 88 mm →
  /// medium-wrap (power: 0.25 kg ≥ 0.20 kg; Ø 0.76 B between 0.45 and 1.00 B)"
  std::string reason;
};

/// The grasp for `part` of `object` by a hand of `hand` size.
GraspChoice choose_grasp(const SceneObject& object, const GraspPart& part, const HandSize& hand,
                         GraspTask task = GraspTask::Any, const GraspChoiceConfig& config = {});

}  // namespace prehend
