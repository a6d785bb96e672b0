#include "prehend/analysis/glove_mapping.h"

#include <cmath>
#include <numbers>
#include <string>

#include "prehend/engine/anthropometry.h"

namespace prehend {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

HandDofs hand_dofs(const Body& body, char side) {
  HandDofs h;
  int k = 0;
  for (const std::string& name : finger_chain_names(side)) {
    const Chain& chain = body.chain(name);
    if (chain.dofs.size() != 4) throw InputError("finger chain '" + name + "' has " + std::to_string(chain.dofs.size()) + " DOFs, not 4");
    for (DofId d : chain.dofs) h.finger[k++] = d;
  }
  const std::string wrist(1, side);
  h.wrist_flexion = body.dof(wrist + "_radiocarpal.flexion");
  h.wrist_deviation = body.dof(wrist + "_radiocarpal.deviation");
  return h;
}

int glove_to_posture(const Body& body, char side, const std::array<double, kGloveSensorCount>& a,
                     Eigen::Ref<Eigen::VectorXd> q) {
  const HandDofs h = hand_dofs(body, side);
  // Per finger chain in DOF order (degrees). Thumb: roll → CMC flexion,
  // thumb-index abduction → CMC abduction, MCP, IP.
  std::array<double, 20> deg{};
  deg[0] = a[kThumbRoll];
  deg[1] = a[kThumbIndexAbduction];
  deg[2] = a[kThumbMcp];
  deg[3] = a[kThumbIp];
  // Abductions: the model's MCP abduction is positive away from the middle
  // finger (radial for the index, ulnar for ring and little; radial for the
  // middle itself). The glove reads the angle between neighbours, so with the
  // middle finger as the reference (0, the glove cannot see it):
  //   index = index-middle; ring = middle-ring; little = ring + ring-little.
  const double abduction[4] = {a[kIndexMiddleAbduction], 0.0, a[kMiddleRingAbduction],
                               a[kMiddleRingAbduction] + a[kRingLittleAbduction]};
  const int mcp[4] = {kIndexMcp, kMiddleMcp, kRingMcp, kLittleMcp};
  const int pip[4] = {kIndexPip, kMiddlePip, kRingPip, kLittlePip};
  for (int f = 0; f < 4; ++f) {
    deg[4 + 4 * f + 0] = a[mcp[f]];
    deg[4 + 4 * f + 1] = abduction[f];
    deg[4 + 4 * f + 2] = a[pip[f]];
    deg[4 + 4 * f + 3] = 2.0 / 3.0 * a[pip[f]];  // DIP not measured: the 2/3 coupling (paper 000 §4.1)
  }
  for (int k = 0; k < 20; ++k) q[h.finger[k]] = deg[k] * kDeg;
  q[h.wrist_flexion] = a[kWristFlexion] * kDeg;
  q[h.wrist_deviation] = a[kWristAbduction] * kDeg;
  // Joint limits (paper 000 §4.1: "joint rotations stay within given
  // constraints"): the body's limits and couplings, counted when they bite.
  const Eigen::VectorXd before = q;
  body.constrain(q);
  int moved = 0;
  for (int k = 0; k < 20; ++k)
    if (std::abs(q[h.finger[k]] - before[h.finger[k]]) > 0.5 * kDeg) ++moved;
  return moved;
}

std::array<double, kGloveSensorCount> posture_to_glove(const Body& body, char side, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const HandDofs h = hand_dofs(body, side);
  auto deg = [&](int k) { return q[h.finger[k]] / kDeg; };
  std::array<double, kGloveSensorCount> a{};
  a[kThumbRoll] = deg(0);
  a[kThumbIndexAbduction] = deg(1);
  a[kThumbMcp] = deg(2);
  a[kThumbIp] = deg(3);
  const int mcp[4] = {kIndexMcp, kMiddleMcp, kRingMcp, kLittleMcp};
  const int pip[4] = {kIndexPip, kMiddlePip, kRingPip, kLittlePip};
  for (int f = 0; f < 4; ++f) {
    a[mcp[f]] = deg(4 + 4 * f);
    a[pip[f]] = deg(4 + 4 * f + 2);
  }
  // Relative spreads from the absolute abductions (signs as in glove_to_posture).
  const double index = deg(5), middle = deg(9), ring = deg(13), little = deg(17);
  a[kIndexMiddleAbduction] = index - middle;
  a[kMiddleRingAbduction] = middle + ring;
  a[kRingLittleAbduction] = little - ring;
  a[kPalmArch] = 0.0;
  a[kWristFlexion] = q[h.wrist_flexion] / kDeg;
  a[kWristAbduction] = q[h.wrist_deviation] / kDeg;
  return a;
}

std::array<double, kGloveSensorCount> calibrated_angles(const GloveCalibration& c, const std::array<double, kGloveSensorCount>& raw) {
  std::array<double, kGloveSensorCount> a{};
  for (int i = 0; i < kGloveSensorCount; ++i) a[i] = c.angle_deg(i, raw[i]);
  return a;
}

std::array<double, kGloveSensorCount> raw_values(const GloveCalibration& c, const std::array<double, kGloveSensorCount>& angles) {
  std::array<double, kGloveSensorCount> r{};
  for (int i = 0; i < kGloveSensorCount; ++i) r[i] = c.raw(i, angles[i]);
  return r;
}

}  // namespace prehend
