// prehend render DIR | prehend export DIR --format glb|fbx|bvh|csv [--naming ...]:
// again from a saved run (DIR/run.prehend), without simulating.

#include <algorithm>
#include <iostream>
#include <memory>

#include "commands.h"
#include "outputs.h"
#include "prehend/engine/error.h"
#include "prehend/plans/saved_run.h"

namespace prehend::cli {

Action add_render_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto o = std::make_shared<RenderOptions>();
  CLI::App* c = app.add_subcommand("render", "Render a saved run again (frames and/or video) without simulating");
  c->add_option("DIR", *dir, "A run's output folder (holding run.prehend)")->required();
  add_render_options(*c, *o);
  return [=]() -> int {
    if (!o->frames && !o->video) throw InputError("render: say what to render: --frames and/or --video");
    const SavedRun run = load_run(*dir);
    render_run(run.plan.scene, run.body, make_body_mesh(run.body), run.recording, *o, run.plan.camera, *dir);
    return 0;
  };
}

Action add_export_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto formats = std::make_shared<std::vector<std::string>>();
  auto naming = std::make_shared<std::string>("hanim");
  CLI::App* c = app.add_subcommand("export", "Export a saved run's animation for animation packages");
  c->add_option("DIR", *dir, "A run's output folder (holding run.prehend)")->required();
  c->add_option("--format", *formats, "glb, fbx, bvh or csv (repeatable)")
      ->required()
      ->check(CLI::IsMember({"glb", "fbx", "bvh", "csv"}));
  c->add_option("--naming", *naming, "Joint names: hanim (H-Anim 2.0), hanim-short (r_index1, ...) or rig (RightHandIndex1, ...)")
      ->check(CLI::IsMember(joint_naming_names()))
      ->default_str("hanim");
  return [=]() -> int {
    const SavedRun run = load_run(*dir);
    // The skin only for the formats that carry it.
    const bool skinned = std::any_of(formats->begin(), formats->end(), [](const std::string& f) { return f == "glb" || f == "fbx"; });
    const SkinnedMesh skin = skinned ? make_body_mesh(run.body) : SkinnedMesh{};
    for (const std::string& f : *formats) {
      const auto path = export_run(f, parse_joint_naming(*naming), run.plan.scene, run.body, skin, run.recording, run.plan.name, *dir);
      std::cout << "  wrote " << path.string() << "\n";
    }
    return 0;
  };
}

}  // namespace prehend::cli
