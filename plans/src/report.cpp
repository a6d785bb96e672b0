#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

#include "prehend/plans/run.h"

namespace prehend {
namespace {

using nlohmann::ordered_json;

ordered_json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

const char* hand_name(char side) { return side == 'l' ? "left" : "right"; }

}  // namespace

std::string report_json(const Plan& plan, const RunResult& r) {
  ordered_json out;
  out["format"] = "prehend-report";
  out["version"] = 1;
  out["plan"] = plan.file;
  out["scene"] = plan.scene.file;
  out["human"] = plan.human;
  out["tick"] = plan.dt;
  out["simulated_time"] = r.simulated_time;
  out["success"] = r.success;
  out["timed_out"] = r.timed_out;
  out["failure"] = r.failure;
  ordered_json behaviors = ordered_json::array();
  for (const BehaviorReport& b : r.behaviors) {
    ordered_json j{{"path", b.path}, {"type", b.type}, {"line", b.where.line}, {"started", b.started}};
    j["start"] = b.started ? ordered_json(b.start) : ordered_json(nullptr);
    j["end"] = b.started ? ordered_json(b.end) : ordered_json(nullptr);
    j["outcome"] = to_string(b.outcome.kind);
    j["reason"] = b.outcome.reason;
    if (!b.note.empty()) j["choice"] = b.note;
    if (!b.detail.empty()) j["detail"] = b.detail;
    if (b.motion) {
      const ReachMotion& m = *b.motion;
      j["motion"] = {{"movement_time", m.movement_time},
                     {"peak_speed", m.peak_speed},
                     {"peak_share", m.peak_share},
                     {"peak_acceleration", m.peak_acceleration},
                     {"sharpest_turn_deg", m.sharpest_turn},
                     {"sharpest_turn_time", m.sharpest_turn_time},
                     {"start_aperture", m.start_aperture},
                     {"max_aperture", m.max_aperture},
                     {"max_aperture_share", m.max_aperture_share},
                     {"fastest_joint", {{"dof", m.fastest_dof}, {"deg_per_s", m.fastest_joint}, {"time", m.fastest_time}}},
                     {"worst_spike", {{"dof", m.spike_dof}, {"ratio", m.worst_spike}, {"time", m.spike_time}}},
                     {"contact_to_lift", m.contact_to_lift >= 0.0 ? ordered_json(m.contact_to_lift) : ordered_json(nullptr)}};
    }
    behaviors.push_back(std::move(j));
  }
  out["behaviors"] = std::move(behaviors);
  ordered_json grasps = ordered_json::array();
  for (const GraspRecord& g : r.grasps) {
    ordered_json j{{"hand", hand_name(g.side)}, {"object", g.object}, {"part", g.part}, {"type", g.type},
                   {"time", g.time},           {"active_fingers", g.active_fingers},
                   {"touching_fingers", g.touching_fingers},
                   {"force_closure", g.force_closure},
                   {"epsilon", g.epsilon},
                   {"volume", g.volume}};
    ordered_json contacts = ordered_json::array();
    for (const GraspContact& c : g.contacts)
      contacts.push_back({{"sensor", c.sensor},
                          {"segment", c.segment},
                          {"finger", c.finger},
                          {"state", to_string(c.contact.state)},
                          {"point", vec(c.contact.point)},
                          {"normal", vec(c.contact.normal)},
                          {"depth", c.contact.depth},
                          {"model", c.torsion > 0.0 ? "soft" : "hard"},
                          {"torsion", c.torsion}});
    if (g.holding) {
      j["holding"] = holding_json(*g.holding);
      j["holding"]["mass"] = g.mass;
      j["holding"]["centre_of_mass"] = vec(g.centre_of_mass);
    } else {
      j["holding"] = nullptr;
    }
    j["contacts"] = std::move(contacts);
    grasps.push_back(std::move(j));
  }
  out["grasps"] = std::move(grasps);
  out["frames"] = r.recording.frames.size();
  out["tolerance"] = plan.scene.tolerance;
  out["max_penetration"] = r.recording.max_penetration();
  out["joint_limit_violations"] = r.recording.limit_violations(r.body);
  return out.dump(2) + "\n";
}

nlohmann::ordered_json holding_json(const HoldingCheck& h) {
  auto newtons = [](double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); };
  return {{"holds", h.holds},
          {"weight_held", h.weight_held},
          {"weight_N", h.weight},
          {"capacity_N", newtons(h.capacity)},
          {"extra_load_N", newtons(h.extra_load)},
          {"margin", newtons(h.margin)},
          {"push_tried", h.required_margin},
          {"grip_force_N", h.grip_force}};
}

std::string report_summary(const Plan& plan, const RunResult& r) {
  std::string s;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s: %s after %.2f s simulated (%ld ticks)\n", plan.file.c_str(),
                r.success ? "success" : "FAILED", r.simulated_time, r.profile.ticks);
  s += buf;
  for (const BehaviorReport& b : r.behaviors) {
    if (b.started)
      std::snprintf(buf, sizeof buf, "  %-40s %6.2f-%6.2f s  %s\n", b.path.c_str(), b.start, b.end, b.outcome.describe().c_str());
    else
      std::snprintf(buf, sizeof buf, "  %-40s %15s  not started\n", b.path.c_str(), "");
    s += buf;
    for (const std::string* extra : {&b.note, &b.detail}) {
      if (extra->empty()) continue;
      s += "      (";
      s += *extra;
      s += ")\n";
    }
    if (b.motion) {
      const ReachMotion& m = *b.motion;
      std::snprintf(buf, sizeof buf,
                    "      (moved %.2f s, peak speed %.2f m/s at %.0f%%, sharpest turn %.0f deg at %.2f s; grip %.0f -> %.0f mm at "
                    "%.0f%%; fastest joint %s %.0f deg/s at %.2f s; worst spike %.1fx)\n",
                    m.movement_time, m.peak_speed, 100 * m.peak_share, m.sharpest_turn, m.sharpest_turn_time, 1e3 * m.start_aperture,
                    1e3 * m.max_aperture, 100 * m.max_aperture_share, m.fastest_dof.c_str(), m.fastest_joint,
                    m.fastest_time, m.worst_spike);
      s += buf;
      if (m.contact_to_lift >= 0.0) {
        std::snprintf(buf, sizeof buf, "      (from the first touch to the lift %.2f s)\n", m.contact_to_lift);
        s += buf;
      }
    }
  }
  for (const GraspRecord& g : r.grasps) {
    std::string fingers;
    for (int f : g.touching_fingers) {
      if (!fingers.empty()) fingers += ',';
      fingers += std::to_string(f);
    }
    std::snprintf(buf, sizeof buf,
                  "  grasp: %s hand, %s on '%s' part '%s': fingers touching [%s], %zu contacts, %s (epsilon %.4f)\n",
                  hand_name(g.side), g.type.c_str(), g.object.c_str(), g.part.c_str(), fingers.c_str(), g.contacts.size(),
                  g.force_closure ? "force closure" : "not force closure", g.epsilon);
    s += buf;
    if (g.holding) {
      s += "      (";
      s += describe_holding(*g.holding, g.wrench.size(), g.object);
      s += ")\n";
    }
  }
  std::snprintf(buf, sizeof buf, "  max penetration %.2f mm (tolerance %.1f mm), joint-limit violations %d\n",
                r.recording.max_penetration() * 1e3, plan.scene.tolerance * 1e3, r.recording.limit_violations(r.body));
  s += buf;
  if (!r.failure.empty()) {
    s += "  failure: ";
    s += r.failure;
    s += '\n';
  }
  return s;
}

}  // namespace prehend
