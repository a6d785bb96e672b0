#pragma once
// From the glove's 18 angles to the hand's 20 finger DOFs and back (paper
// 000 §4.1: "the mapping of the 18 Cyberglove sensor values to the 15 finger
// joints (with a total of 20 DOFs) is based on a heuristics that estimates
// the missing information"). The heuristics, in docs/glove-analysis.md:
//   - DIP flexion = 2/3 PIP flexion (the body's coupling, paper 001 §3.2);
//   - the glove measures only the spread between neighbouring fingers, so
//     the middle finger is the reference (MCP abduction 0) and the others'
//     absolute abductions are summed outwards from it;
//   - thumb CMC flexion from the thumb roll, CMC abduction from the
//     thumb-index abduction;
//   - the palm arch has no joint in the hand model and is ignored;
//   - wrist flexion and abduction go to the radiocarpal joint (the replay
//     places the hand by the tracker, which already includes them).

#include <Eigen/Core>

#include <array>

#include "prehend/analysis/glove.h"
#include "prehend/engine/body.h"

namespace prehend {

/// The hand's finger DOFs in the order of the finger chains (thumb first;
/// thumb CMC flexion, CMC abduction, MCP flexion, IP flexion; fingers MCP
/// flexion, MCP abduction, PIP flexion, DIP flexion), then the wrist.
struct HandDofs {
  std::array<DofId, 20> finger{};
  DofId wrist_flexion = -1, wrist_deviation = -1;
};
HandDofs hand_dofs(const Body& body, char side);

/// Calibrated glove angles (deg) → q: sets the 20 finger DOFs and the wrist
/// of `side`, then applies the body's limits and couplings. Returns how many
/// DOFs the limits had to move by more than 0.5 deg (a joint-limit
/// correction, paper 000 §4.1).
int glove_to_posture(const Body& body, char side, const std::array<double, kGloveSensorCount>& angles_deg,
                     Eigen::Ref<Eigen::VectorXd> q);

/// q → the angles (deg) the glove would read. Exact inverse of
/// glove_to_posture for postures it can produce (middle MCP abduction 0,
/// DIP = 2/3 PIP); the palm arch reads 0.
std::array<double, kGloveSensorCount> posture_to_glove(const Body& body, char side, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Raw values → angles and back through a calibration.
std::array<double, kGloveSensorCount> calibrated_angles(const GloveCalibration& c, const std::array<double, kGloveSensorCount>& raw);
std::array<double, kGloveSensorCount> raw_values(const GloveCalibration& c, const std::array<double, kGloveSensorCount>& angles_deg);

}  // namespace prehend
