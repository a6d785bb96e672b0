#pragma once
// Test recordings for grasp analysis (issue 8: no public glove recordings
// can be fetched, so make them): the engine's own grasps, each an ordinary
// plan run (reach + grasp) on a generated scene, written as glove recordings
// through a person's calibration, with the calibration the analyst believes
// in slightly wrong and sensor noise added. Seeded and deterministic.

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "prehend/analysis/glove.h"
#include "prehend/engine/body.h"

namespace prehend {

/// One grasp to synthesise: a taxonomy type on one object standing on a
/// 0.90 m table in front of the right shoulder of a human whose hand has
/// `hand_length` (stature and breadth in the reference body's proportions).
struct SynthesisCase {
  std::string grasp_type;
  std::string object;        ///< its name in the generated scene
  std::string shape;         ///< "cylinder" (size: radius, height), "sphere" (radius) or "box" (x y z)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< m
  double mass = 0.2;         ///< kg
  double hand_length = 0.189;  ///< m
  /// The plan's grasp element as text (a snippet from grasp_snippet_xml());
  /// empty: <grasp object="…" hand="right" type="…"/>. The reach before it
  /// uses the same type and part.
  std::string grasp_element;
  std::string part;  ///< for the reach; empty: the object's own choice
};

struct SynthesizedGrasp {
  SynthesisCase what;
  std::string scene_file;  ///< the generated scene (kept: the analysis replays in it)
  bool success = false;
  std::string failure;     ///< the run's failure when not success
  Eigen::VectorXd q_held;  ///< the last frame's DOFs (rad)
  Eigen::Isometry3d world_from_wrist = Eigen::Isometry3d::Identity();  ///< the held hand's wrist frame
  std::vector<int> touching_fingers;  ///< as the engine's grasp record says
};

/// Writes the scene into `dir` and runs "reach, grasp" with the case's type.
SynthesizedGrasp synthesize_grasp(const SynthesisCase& c, const std::string& dir);

/// The grasps the reach planner cannot set up on a free object (platform
/// push, button press, hook; power and precision disk, lying flat; lateral
/// pinch) made directly: the right hand's wrist frame placed at a pose in
/// front of the shoulder, the type's pre-shape set (hand_postures()), a fixed
/// object put against the hand, and each active finger closed along its
/// closing path until a segment touches (first touch to 1/1000 of the path,
/// as the finger programs stop). The objects: a slab under the palm, a
/// button at the index fingertip, a bar across the proximal phalanges
/// (`size` ignored); a disk (cylinder, `size` = radius, height) under the
/// palm, its top face on the palm (power) or the type's palm clearance below
/// it (precision), placed where most digits close onto its rim; a card (box,
/// `size` = length, width, thickness) against the radial side of the curled
/// index's middle phalanx, the thumb closing onto it. Throws InputError for
/// other types.
SynthesizedGrasp synthesize_placed_grasp(const SynthesisCase& c, const std::string& dir);
bool is_placed_grasp_type(const std::string& type);

/// What goes wrong on purpose, for recordings that must be rejected.
enum class GloveFault {
  None,
  SensorFault,    ///< one sample's index MCP reads far outside its range (a broken sensor)
  TimeBackwards,  ///< two samples swapped
  MissingColumn,  ///< one row is cut short
  NotANumber,     ///< one value is "nan?"
  HandAway,       ///< the tracker stays 20 cm from the object: nothing is ever grasped
};

struct GloveSynthesisOptions {
  unsigned seed = 1;
  double gain_error = 0.02;        ///< relative, 1 sigma: the analyst's calibration vs the glove's
  double offset_error_deg = 1.0;   ///< 1 sigma
  double noise_deg = 0.3;          ///< sensor noise, 1 sigma, per sample
  double tracker_noise_m = 0.0003; ///< tracker position noise, 1 sigma
  double rate_hz = 60.0;
  GloveFault fault = GloveFault::None;
};

struct SynthesizedRecording {
  GloveRecording recording;
  std::string csv;                  ///< the recording as a file (with the fault, if any)
  GloveCalibration true_calibration;  ///< the glove's own
  GloveCalibration calibration;     ///< what the analyst has (with errors): use this to read the file
};

/// A recording of `body` (the performer's hand) moving into the held posture:
/// the open hand approaches along the palm normal (0.4 s), the fingers close
/// linearly from open to held (0.5 s), then hold (0.8 s).
SynthesizedRecording synthesize_recording(const Body& body, const SynthesizedGrasp& grasp, const GloveSynthesisOptions& options);

}  // namespace prehend
