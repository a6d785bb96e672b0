#include "prehend/engine/hand_sensors.h"

#include "prehend/engine/anthropometry.h"

namespace prehend {

const char* to_string(SensorKind kind) {
  switch (kind) {
    case SensorKind::Segment: return "segment";
    case SensorKind::Fingertip: return "fingertip";
    case SensorKind::Palm: return "palm";
  }
  return "?";
}

std::vector<SensorDef> hand_sensor_layout(const Body& body, char side) {
  std::vector<SensorDef> sensors;
  const std::string s(1, side);
  int finger = 1;
  for (const std::string& name : finger_chain_names(side)) {
    const Chain& chain = body.chain(name);
    for (JointId j : chain.joints)
      sensors.push_back({body.segment_name(j), j, 0.5 * body.segment_end(j), body.segment_radius(j),
                         SensorKind::Segment, finger, side});
    // The fingertip sensor is smaller and touches the end of the distal segment.
    const JointId distal = chain.joints.back();
    const Eigen::Vector3d end = body.segment_end(distal);
    const double r = 0.6 * body.segment_radius(distal);
    sensors.push_back({s + "_fingertip_" + std::to_string(finger), distal, end - r * end.normalized(), r,
                       SensorKind::Fingertip, finger, side});
    ++finger;
  }
  // Palm centre: halfway from the wrist to the middle finger's MCP joint, as
  // thick as the palm.
  const JointId wrist = body.joint(s + "_radiocarpal");
  sensors.push_back({s + "_palm", wrist, 0.5 * body.segment_end(wrist), body.segment_radius(wrist), SensorKind::Palm,
                     0, side});
  return sensors;
}

}  // namespace prehend
