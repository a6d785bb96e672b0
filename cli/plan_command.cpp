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
#include "prehend/engine/renderer.h"
#include "prehend/engine/video.h"
#include "prehend/engine/kinematics.h"
#include "prehend/plans/plan.h"
#include "prehend/plans/run.h"

namespace prehend::cli {
namespace {

struct RunCommandOptions {
  std::string plan;
  std::string out = "out";
  bool quiet = false;
  bool frames = false;
  bool video = false;
  std::string size = "960x540";
  std::string camera = "front";
  double fps = 30.0;
};

// PNG frames and/or an MP4 of the recording, taken on simulation time: frame
// k shows the recorded tick nearest to k / fps.
void render_outputs(const Plan& plan, const RunResult& result, const RunCommandOptions& o, const std::filesystem::path& dir) {
  int width = 0, height = 0;
  if (std::sscanf(o.size.c_str(), "%dx%d", &width, &height) != 2 || width < 16 || height < 16 || width > 8192 || height > 8192)
    throw InputError("--size must be WIDTHxHEIGHT, e.g. 1280x720, got '" + o.size + "'");
  DrawOptions draw;
  draw.camera = o.camera == "side" ? CameraPreset::Side : o.camera == "hand" ? CameraPreset::Hand : CameraPreset::Front;
  const std::filesystem::path frames = dir / "frames";
  if (o.frames) std::filesystem::create_directories(frames);
  Renderer renderer(width, height);
  std::unique_ptr<VideoWriter> video;
  if (o.video) video = std::make_unique<VideoWriter>((dir / "animation.mp4").string(), width, height, o.fps);
  BodyState state(result.body);
  const Recording& rec = result.recording;
  const double duration = rec.frames.back().time;
  const int count = static_cast<int>(std::floor(duration * o.fps + 1e-9)) + 1;
  const bool progress = !o.quiet && isatty(2);
  for (int k = 0; k < count; ++k) {
    const std::size_t i = std::min(rec.frames.size() - 1, static_cast<std::size_t>(std::lround(k / o.fps / rec.frame_time)));
    const RecordedFrame& f = rec.frames[i];
    state.q = f.q;
    state.world_from_body = f.world_from_body;
    forward_kinematics(result.body, state);
    const Image image = renderer.render(build_draw_list(result.body, state, plan.scene, f.objects, draw));
    if (o.frames) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", k);
      write_png((frames / name).string(), image);
    }
    if (video) video->add(image);
    if (progress) {
      const int bar = 30 * (k + 1) / count;
      std::fprintf(stderr, "\r  rendering [%s%s] %d/%d", std::string(bar, '#').c_str(), std::string(30 - bar, ' ').c_str(),
                   k + 1, count);
    }
  }
  if (progress) std::fprintf(stderr, "\n");
  if (video) video->finish();
  if (!o.quiet && o.frames)
    std::printf("  wrote %d frames (%dx%d, %g fps) to %s\n", count, width, height, o.fps, frames.string().c_str());
  if (!o.quiet && video)
    std::printf("  wrote %s (H.264, %dx%d, %g fps, %.2f s)\n", (dir / "animation.mp4").string().c_str(), width, height,
                o.fps, count / o.fps);
}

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
  if (o.frames || o.video) render_outputs(plan, result, o, dir);
  if (!o.quiet) {
    std::cout << report_summary(plan, result);
    std::cout << "  wrote " << (dir / "tracks.csv").string() << ", " << (dir / "animation.bvh").string() << ", "
              << (dir / "report.json").string() << "\n";
  }
  return result.success ? 0 : 1;
}

}  // namespace

Action add_plan_commands(CLI::App& app) {
  auto which = std::make_shared<std::string>();
  auto plan_file = std::make_shared<std::string>();
  CLI::App* validate = app.add_subcommand("validate", "Check a plan and its scene; print nothing but errors");
  validate->add_option("PLAN", *plan_file, "Plan file (XML)")->required();

  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* runc = app.add_subcommand("run", "Carry out a plan and write tracks.csv, animation.bvh and report.json");
  runc->add_option("PLAN", o->plan, "Plan file (XML)")->required();
  runc->add_option("--out", o->out, "Output folder (created if missing)")->default_str("out");
  runc->add_flag("--quiet", o->quiet, "Print nothing but errors");
  runc->add_flag("--frames", o->frames, "Also render PNG frames into DIR/frames (OSMesa)");
  runc->add_flag("--video", o->video, "Also render DIR/animation.mp4 (H.264 through ffmpeg)");
  runc->add_option("--size", o->size, "Frame size WIDTHxHEIGHT")->default_str("960x540");
  runc->add_option("--camera", o->camera, "front, side or hand")->check(CLI::IsMember({"front", "side", "hand"}))->default_str("front");
  runc->add_option("--fps", o->fps, "Frames per second of simulation time")->check(CLI::Range(1.0, 240.0))->default_str("30");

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
