// prehend validate PLAN | prehend run PLAN --out DIR | prehend schema plan|scene

#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "prehend/engine/error.h"
#include "prehend/engine/recording.h"
#include "outputs.h"
#include "prehend/plans/plan.h"
#include "prehend/plans/run.h"
#include "prehend/plans/saved_run.h"

namespace prehend::cli {
namespace {

struct RunCommandOptions {
  std::string plan;
  std::string out = "out";
  RenderOptions render;
};

int run(const RunCommandOptions& o) {
  const Plan plan = load_plan(o.plan);  // bad input stops here, before anything is written
  const RunResult result = run_plan(plan);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw InputError("cannot create the output folder '" + o.out + "': " + ec.message());
  const std::filesystem::path dir(o.out);
  write_tracks_csv((dir / "tracks.csv").string(), result.body, result.recording);
  write_bvh((dir / "animation.bvh").string(), result.body, result.recording);
  write_file_atomically((dir / "report.json").string(), report_json(plan, result));
  save_run(dir.string(), plan, result.body, result.recording);
  const SkinnedMesh skin = make_body_mesh(result.body);
  const auto glb = export_run("glb", JointNaming::HAnim, plan.scene, result.body, skin, result.recording, plan.name, dir);
  if (!o.render.quiet) {
    std::cout << report_summary(plan, result);
    std::cout << "  wrote " << (dir / "tracks.csv").string() << ", " << (dir / "animation.bvh").string() << ", "
              << glb.string() << ", " << (dir / "report.json").string() << ", " << (dir / "run.prehend").string() << "\n";
    std::cout.flush();
  }
  if (o.render.frames || o.render.video) render_run(plan.scene, result.body, skin, result.recording, o.render, plan.camera, dir);
  return result.success ? 0 : 1;
}

}  // namespace

Action add_plan_commands(CLI::App& app) {
  auto which = std::make_shared<std::string>();
  auto plan_file = std::make_shared<std::string>();
  CLI::App* validate = app.add_subcommand("validate", "Check a plan and its scene; print nothing but errors");
  validate->add_option("PLAN", *plan_file, "Plan file (XML)")->required();

  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* runc = app.add_subcommand(
      "run", "Carry out a plan and write tracks.csv, animation.bvh, animation.glb, report.json and run.prehend");
  runc->add_option("PLAN", o->plan, "Plan file (XML)")->required();
  runc->add_option("--out", o->out, "Output folder (created if missing)")->default_str("out");
  add_render_options(*runc, o->render);

  auto schema = std::make_shared<std::string>();
  CLI::App* schemac = app.add_subcommand("schema", "Print the XML schema of plans or scenes");
  schemac->add_option("WHAT", *schema, "plan or scene")->required()->check(CLI::IsMember({"plan", "scene"}));

  return [=]() -> int {
    if (validate->parsed()) {
      const Plan plan = load_plan(*plan_file);
      std::printf("%s: ok (%zu top-level steps, scene %s, human %s)\n", plan_file->c_str(), plan.root.children.size(),
                  plan.scene.file.c_str(), plan.human.c_str());
      return 0;
    }
    if (runc->parsed()) return run(*o);
    if (*schema == "plan") {
      std::cout << plan_schema();
    } else {
      std::ifstream in(PREHEND_SOURCE_SCHEMA_DIR "/scene.xsd");
      std::ostringstream text;
      text << in.rdbuf();
      std::cout << text.str();
    }
    return 0;
  };
}

}  // namespace prehend::cli
