#pragma once
// The subcommands of the `prehend` program. Each registers its options on the
// app and returns the action to run when it is chosen; the action returns the
// process exit code (0 ok, 1 ran but failed, 2 bad input).

#include <CLI/CLI.hpp>

#include <functional>

namespace prehend::cli {

using Action = std::function<int()>;

Action add_body_command(CLI::App& app);
Action add_ik_command(CLI::App& app);
Action add_scene_command(CLI::App& app);
/// validate, run and schema: one action for the three.
Action add_plan_commands(CLI::App& app);
Action add_evaluate_command(CLI::App& app);
/// render and export: from a saved run.
Action add_render_command(CLI::App& app);
Action add_export_command(CLI::App& app);
/// sweep: hand sizes x products.
Action add_sweep_command(CLI::App& app);
/// posture: a grasp posture from point pairs (paper 002 §4).
Action add_posture_command(CLI::App& app);
/// taxonomy: the grasp types.
Action add_taxonomy_command(CLI::App& app);
/// analyze: classify a data-glove recording.
Action add_analyze_command(CLI::App& app);

}  // namespace prehend::cli
