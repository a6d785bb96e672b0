#pragma once
// Carrying out a plan: the simulation tick (docs/architecture.md) in one
// place, run_plan(). A fixed step; nothing reads the wall clock except the
// optional phase profile.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "prehend/behaviors/behavior.h"
#include "prehend/engine/body.h"
#include "prehend/engine/motion_metrics.h"
#include "prehend/engine/recording.h"
#include "prehend/plans/plan.h"

namespace prehend {

/// How far past the contact tolerance a sensor or held object may be before
/// the run fails (m): the motor programs bisect their steps onto the
/// tolerance itself, and a finger resting there may be carried a few
/// floating-point ulps further.
inline constexpr double kBreachSlack = 1e-6;

struct BehaviorReport {
  std::string path;  ///< "plan/take[glass]/reach"
  std::string type;
  SourceLocation where;
  bool started = false;
  double start = 0.0, end = 0.0;  ///< s
  Outcome outcome;
  std::string note;               ///< automatic choices made when the plan was read
  std::string detail;             ///< what the behaviour chose while running
  char hand = 0;                  ///< the hand it moved ('r', 'l'; 0 for none)
  std::string object;             ///< the object it acted on (empty for none)
  /// How a reach moved (a successful reach's, when the run was recorded).
  std::optional<ReachMotion> motion;
};

/// Wall-clock seconds spent in each phase of the tick, summed over the run.
struct TickProfile {
  double plan = 0, motor = 0, kinematics = 0, collision = 0, record = 0;
  long ticks = 0;
};

struct RunResult {
  Body body;
  Recording recording;
  std::vector<BehaviorReport> behaviors;  ///< every behaviour of the plan, in plan order
  std::vector<GraspRecord> grasps;
  bool success = false;
  bool timed_out = false;
  double simulated_time = 0.0;
  std::string failure;  ///< "take_glass.xml:7: plan/take[glass]/reach: cannot reach (...)"
  TickProfile profile;
};

struct RunOptions {
  bool record = true;          ///< keep a frame per tick
  bool profile = false;        ///< time the phases
  bool evaluate_grasps = true;  ///< force closure, epsilon and volume of each grasp, after the run
};

RunResult run_plan(const Plan& plan, const RunOptions& options = {});

/// report.json (stable key order) and the human-readable summary.
std::string report_json(const Plan& plan, const RunResult& result);
std::string report_summary(const Plan& plan, const RunResult& result);

/// A holding check as report.json and the commands give it (holds,
/// weight_held, weight_N, capacity_N, extra_load_N, margin, push_tried,
/// grip_force_N; an infinite figure, of contacts in no force limit, as null).
nlohmann::ordered_json holding_json(const HoldingCheck& check);

}  // namespace prehend
