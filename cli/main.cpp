// prehend: the command-line program. Subcommands live in *_command.cpp; this
// file only wires them and maps errors to exit codes (2 for bad input).

#include <CLI/CLI.hpp>

#include <malloc.h>

#include <iostream>

#include "commands.h"
#include "prehend/engine/error.h"

int main(int argc, char** argv) {
  // llvmpipe frees and re-maps its large buffers every frame unless glibc
  // keeps them: 3-4x faster rendering (toolchain notes). assimp 5.2.5's glTF
  // writer reallocates its whole buffer for every accessor (glTF2Asset.inl,
  // Buffer::Grow); served from the heap rather than fresh mappings, the
  // copies do not fault in new pages each time: a run's glb in 0.6 s, not 1.1.
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest (mallopt(3))
  CLI::App app{"Prehend: virtual humans that reach for and grasp objects, driven by XML plans.", "prehend"};
  app.set_version_flag("--version", std::string("prehend ") + PREHEND_VERSION);
  app.require_subcommand(1);
  app.footer("Exit codes: 0 success, 1 the run failed, 2 bad input.");

  const prehend::cli::Action body = prehend::cli::add_body_command(app);
  const prehend::cli::Action ik = prehend::cli::add_ik_command(app);
  const prehend::cli::Action scene = prehend::cli::add_scene_command(app);
  const prehend::cli::Action plans = prehend::cli::add_plan_commands(app);
  const prehend::cli::Action evaluate = prehend::cli::add_evaluate_command(app);
  const prehend::cli::Action render = prehend::cli::add_render_command(app);
  const prehend::cli::Action export_ = prehend::cli::add_export_command(app);
  const prehend::cli::Action sweep = prehend::cli::add_sweep_command(app);
  const prehend::cli::Action taxonomy = prehend::cli::add_taxonomy_command(app);
  const prehend::cli::Action analyze = prehend::cli::add_analyze_command(app);
  const prehend::cli::Action posture = prehend::cli::add_posture_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (app.got_subcommand("body")) return body();
    if (app.got_subcommand("ik")) return ik();
    if (app.got_subcommand("scene")) return scene();
    if (app.got_subcommand("evaluate")) return evaluate();
    if (app.got_subcommand("render")) return render();
    if (app.got_subcommand("export")) return export_();
    if (app.got_subcommand("sweep")) return sweep();
    if (app.got_subcommand("taxonomy")) return taxonomy();
    if (app.got_subcommand("analyze")) return analyze();
    if (app.got_subcommand("posture")) return posture();
    if (app.got_subcommand("validate") || app.got_subcommand("run") || app.got_subcommand("schema")) return plans();
  } catch (const prehend::InputError& e) {
    std::cerr << "prehend: error: " << e.what() << "\n";
    return 2;
  } catch (const std::runtime_error& e) {
    std::cerr << "prehend: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "prehend: internal error: " << e.what() << "\n";
    return 3;
  }
  return 2;
}
