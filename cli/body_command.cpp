// prehend body: print the body model of a virtual human of the given size.

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "commands.h"
#include "prehend/engine/anthropometry.h"

namespace prehend::cli {
namespace {

using nlohmann::ordered_json;

ordered_json vec(const Eigen::Vector3d& v) { return {rounded(v.x()), rounded(v.y()), rounded(v.z())}; }

const char* kind_name(CouplingKind k) {
  return k == CouplingKind::Proportional ? "proportional" : "abduction_narrowing";
}

ordered_json body_json(const Body& body) {
  const Measurements& m = body.measurements();
  ordered_json out;
  out["measurements"] = {{"stature", rounded(m.stature)},
                         {"hand_length", rounded(m.hand_length)},
                         {"hand_breadth", rounded(m.hand_breadth)}};
  out["joint_count"] = body.joint_count();
  out["dof_count"] = body.dof_count();
  ordered_json joints = ordered_json::array();
  for (JointId j = 0; j < body.joint_count(); ++j) {
    ordered_json jo;
    jo["name"] = body.joint_name(j);
    jo["parent"] = body.parent(j) == kNoParent ? ordered_json(nullptr) : ordered_json(body.joint_name(body.parent(j)));
    jo["offset"] = vec(body.offset(j));
    jo["segment"] = body.segment_name(j);
    jo["segment_length"] = rounded(body.segment_length(j));
    jo["segment_radius"] = rounded(body.segment_radius(j));
    ordered_json dofs = ordered_json::array();
    for (int k = 0; k < body.joint_dof_count(j); ++k) {
      const DofId d = body.first_dof(j) + k;
      dofs.push_back({{"name", body.dof_name(d)},
                      {"axis", vec(body.dof_axis(d))},
                      {"min_deg", degrees(body.dof_min(d))},
                      {"max_deg", degrees(body.dof_max(d))},
                      {"coupled", body.dof_is_dependent(d)}});
    }
    jo["dofs"] = std::move(dofs);
    joints.push_back(std::move(jo));
  }
  out["joints"] = std::move(joints);
  ordered_json couplings = ordered_json::array();
  for (const Coupling& c : body.couplings()) {
    ordered_json co{{"kind", kind_name(c.kind)}, {"driver", body.dof_name(c.driver)},
                    {"dependent", body.dof_name(c.dependent)}};
    if (c.kind == CouplingKind::Proportional) {
      co["ratio"] = c.ratio;
    } else {
      co["full_flexion_deg"] = degrees(c.full_flexion);
      co["narrowing"] = c.narrowing;
    }
    co["source"] = c.source;
    couplings.push_back(std::move(co));
  }
  out["couplings"] = std::move(couplings);
  ordered_json chains = ordered_json::array();
  for (const Chain& c : body.chains()) {
    ordered_json names = ordered_json::array();
    for (JointId j : c.joints) names.push_back(body.joint_name(j));
    chains.push_back({{"name", c.name}, {"joints", std::move(names)}, {"dof_count", c.dofs.size()}});
  }
  out["chains"] = std::move(chains);
  return out;
}

void print_text(const Body& body) {
  const Measurements& m = body.measurements();
  std::printf("Virtual human: stature %.3f m, hand length %.3f m, hand breadth %.3f m\n", m.stature, m.hand_length,
              m.hand_breadth);
  std::printf("%d joints, %d DOFs (arm chain %zu DOFs, hand %zu DOFs with the wrist)\n\n", body.joint_count(),
              body.dof_count(), body.chain("r_arm").dofs.size(),
              [&] {
                std::size_t n = 3;  // the wrist
                for (const auto& f : finger_chain_names('r')) n += body.chain(f).dofs.size();
                return n;
              }());
  std::printf("%-38s %-36s %-32s %9s  %s\n", "joint", "parent", "segment", "length_m", "DOFs (limits in deg)");
  for (JointId j = 0; j < body.joint_count(); ++j) {
    std::string dofs;
    for (int k = 0; k < body.joint_dof_count(j); ++k) {
      const DofId d = body.first_dof(j) + k;
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s%s [%g, %g]%s", k ? ", " : "", body.dof_motion(d).c_str(),
                    degrees(body.dof_min(d)), degrees(body.dof_max(d)), body.dof_is_dependent(d) ? " coupled" : "");
      dofs += buf;
    }
    const JointId p = body.parent(j);
    std::printf("%-38s %-36s %-32s %9.4f  %s\n", body.joint_name(j).c_str(),
                p == kNoParent ? "-" : body.joint_name(p).c_str(), body.segment_name(j).c_str(),
                body.segment_length(j), dofs.empty() ? "-" : dofs.c_str());
  }
  std::printf("\nCouplings:\n");
  for (const Coupling& c : body.couplings()) {
    if (c.kind == CouplingKind::Proportional)
      std::printf("  %s = %.4f * %s\n", body.dof_name(c.dependent).c_str(), c.ratio, body.dof_name(c.driver).c_str());
    else
      std::printf("  %s range x (1 - %.2f * %s / %g deg)\n", body.dof_name(c.dependent).c_str(), c.narrowing,
                  body.dof_name(c.driver).c_str(), degrees(c.full_flexion));
  }
}

}  // namespace

Action add_body_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("body", "Print the body model: joints, DOFs with limits, couplings, lengths");
  auto measurements = std::make_shared<MeasurementOptions>();
  auto json = std::make_shared<bool>(false);
  measurements->add_to(*cmd);
  cmd->add_flag("--json", *json, "Print JSON instead of a table");
  return [measurements, json] {
    const Body body = make_body(measurements->resolve());
    if (*json) std::cout << body_json(body).dump(2) << "\n";
    else print_text(body);
    return 0;
  };
}

}  // namespace prehend::cli
