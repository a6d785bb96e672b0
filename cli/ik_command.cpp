// prehend ik: solve a reach for one arm and print the posture.

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "commands.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/engine/arm_ik.h"
#include "prehend/engine/error.h"

namespace prehend::cli {
namespace {

struct IkCommandOptions {
  MeasurementOptions measurements;
  std::string hand = "right";
  std::string target;
  std::string rotation;
  std::string method = "dls";
  bool json = false;
};

int run_ik(const IkCommandOptions& o) {
  const Body body = make_body(o.measurements.resolve());
  if (o.hand != "right" && o.hand != "left") throw InputError("--hand must be 'right' or 'left', got '" + o.hand + "'");
  const Chain& chain = body.chain(o.hand == "right" ? "r_arm" : "l_arm");
  BodyState state(body);
  forward_kinematics(body, state);

  // Target: the wrist frame, in the body frame (the body stands at the origin).
  // Orientation as intrinsic X-Y-Z angles from the rest orientation of the
  // hanging hand (fingers down, palm towards the thigh).
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = parse_triple(o.target, false, "--target");
  IkOptions options;
  options.use_orientation = !o.rotation.empty();
  if (options.use_orientation) {
    const Eigen::Vector3d r = parse_triple(o.rotation, true, "--rotation");
    target.linear() = (Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()) *
                       Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()))
                          .toRotationMatrix();
  }
  if (o.method != "dls" && o.method != "transpose")
    throw InputError("--method must be 'dls' or 'transpose', got '" + o.method + "'");

  const ArmIk ik(body, chain);
  const IkResult result = o.method == "dls" ? ik.solve(state, target, state.q, options)
                                            : ik.solve_transpose(state, target, state.q, options);
  body.constrain(state.q);
  forward_kinematics(body, state);
  const Eigen::Vector3d reached = state.world_from_joint[chain.tip].translation();

  if (o.json) {
    nlohmann::ordered_json out;
    out["chain"] = chain.name;
    out["method"] = o.method;
    out["status"] = to_string(result.status);
    out["iterations"] = result.iterations;
    out["attempts"] = result.attempts;
    out["position_error_m"] = result.position_error;
    out["orientation_error_deg"] = degrees(result.orientation_error);
    out["target"] = {target.translation().x(), target.translation().y(), target.translation().z()};
    out["reached"] = {reached.x(), reached.y(), reached.z()};
    nlohmann::ordered_json dofs;
    for (DofId d : chain.dofs) dofs[body.dof_name(d)] = degrees(state.q[d]);
    out["dofs_deg"] = std::move(dofs);
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("Reach with %s (%s%s) to (%.3f, %.3f, %.3f) m: %s\n", chain.name.c_str(),
                o.method == "dls" ? "damped least squares" : "Jacobian transpose",
                options.use_orientation ? ", full pose" : ", position only", target.translation().x(),
                target.translation().y(), target.translation().z(), result.describe().c_str());
    for (DofId d : chain.dofs)
      std::printf("  %-32s %8.2f deg  [%g, %g]\n", body.dof_name(d).c_str(), degrees(state.q[d]),
                  degrees(body.dof_min(d)), degrees(body.dof_max(d)));
    std::printf("  wrist at (%.4f, %.4f, %.4f) m; arm reach %.3f m\n", reached.x(), reached.y(), reached.z(),
                ik.reach());
  }
  return result.converged() ? 0 : 1;
}

}  // namespace

Action add_ik_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("ik", "Solve arm inverse kinematics to a wrist pose and print the posture");
  auto o = std::make_shared<IkCommandOptions>();
  o->measurements.add_to(*cmd);
  cmd->add_option("--hand", o->hand, "right or left")->default_str("right");
  cmd->add_option("--target", o->target, "Wrist position x,y,z in the body frame (m; +Y up, +Z forward)")
      ->required();
  cmd->add_option("--rotation", o->rotation,
                  "Wrist orientation as X,Y,Z angles (deg) from the hanging rest pose; omit for position only");
  cmd->add_option("--method", o->method, "dls (damped least squares) or transpose (Jacobian transpose)")
      ->default_str("dls");
  cmd->add_flag("--json", o->json, "Print JSON");
  return [o] { return run_ik(*o); };
}

}  // namespace prehend::cli
