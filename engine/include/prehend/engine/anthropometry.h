#pragma once
// Virtual humans of any size from a few measurements (stature, hand length,
// hand breadth). Segment lengths are fractions of stature and of hand length
// from published tables (assets/body/anthropometry.csv names each source);
// joint limits come from assets/body/range_of_motion.csv.
//
// The rest pose is H-Anim's: standing, facing +Z, +X to the body's left, +Y
// up, arms hanging with the palms towards the thighs. Every joint frame is
// parallel to the body frame at rest, so a joint's offset is the vector from
// its parent's centre to its own.

#include <string>
#include <string_view>
#include <vector>

#include "prehend/engine/body.h"
#include "prehend/engine/body_parameters.h"
#include "prehend/engine/measurements.h"

namespace prehend {

/// Accepted measurement ranges (m); anything outside is refused.
struct MeasurementRange {
  double min;
  double max;
};
inline constexpr MeasurementRange kStatureRange{1.20, 2.30};
inline constexpr MeasurementRange kHandLengthRange{0.12, 0.26};
inline constexpr MeasurementRange kHandBreadthRange{0.05, 0.13};
/// Hand breadth over hand length; real hands lie near 0.45.
inline constexpr MeasurementRange kHandAspectRange{0.30, 0.65};

/// Fill the derived measurements (zero hand sizes come from the stature, or a
/// zero breadth from the given length) and check every value against the
/// ranges above. Throws InputError saying which value is wrong and why.
Measurements resolve_measurements(const Measurements& requested,
                                  const BodyParameters& parameters = default_body_parameters());

/// The editable description of a virtual human with these measurements.
BodyDef make_body_def(const Measurements& requested,
                      const BodyParameters& parameters = default_body_parameters());

/// make_body_def + Body::build.
Body make_body(const Measurements& requested = {},
               const BodyParameters& parameters = default_body_parameters());

/// Names of the hand chains of one side, thumb first: "r_thumb", "r_index", ...
std::vector<std::string> finger_chain_names(char side);

/// The trunk's forward flexion DOFs, in the order a lean uses them: the
/// lumbar and thoracic spine ("vl1.flexion", "vt6.flexion"), then,
/// `with_hinge`, the hip hinge ("humanoid_root.flexion": the pelvis tilting
/// on the hips) where the body has one (an imported rig may not).
std::vector<DofId> trunk_flexion_dofs(const Body& body, bool with_hinge = true);

/// The reference body's proportions (make_body() at 1.75 m: a hand 0.189 m
/// long and 0.0875 m broad), by which a hand length alone sets a human: for
/// populations of hand sizes (sweeps, synthesised glove recordings).
inline constexpr double kReferenceStature = 1.75, kReferenceHandLength = 0.189, kReferenceHandBreadth = 0.0875;
Measurements measurements_for_hand_length(double hand_length);

/// A finger's number (1 thumb ... 5 little) from its name ("thumb", "index",
/// "middle", "ring", "little") or its number as text; 0 when it is neither.
int finger_number(std::string_view name);

}  // namespace prehend
