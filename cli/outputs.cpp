#include "outputs.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "prehend/engine/animation_export.h"
#include "prehend/engine/body_mesh.h"
#include "prehend/engine/error.h"
#include "prehend/engine/kinematics.h"
#include "prehend/engine/renderer.h"
#include "prehend/engine/video.h"

namespace prehend::cli {

void add_render_options(CLI::App& c, RenderOptions& o) {
  c.add_flag("--quiet", o.quiet, "Print nothing but errors");
  c.add_flag("--frames", o.frames, "Render PNG frames into DIR/frames (OSMesa)");
  c.add_flag("--video", o.video, "Render DIR/animation.mp4 (H.264 through ffmpeg)");
  c.add_flag("--sensors", o.sensors, "Overlay the hands' sensors coloured by contact state, with the contact points and normals");
  c.add_option("--size", o.size, "Frame size WIDTHxHEIGHT")->default_str("960x540");
  c.add_option("--camera", o.camera, "front, side, hand (close-up of the grasping hand) or follow (the hand and the upper body); default: the plan's camera, else front")
      ->check(CLI::IsMember(camera_names()));
  c.add_option("--msaa", o.msaa, "Anti-aliasing samples: 4 (default) or 0 (none, about twice as fast)")
      ->check(CLI::IsMember({0, 4}))
      ->default_str("4");
  c.add_option("--fps", o.fps, "Frames per second of simulation time")->check(CLI::Range(1.0, 240.0))->default_str("30");
}

// The hand that travels further over the run: the one the hand cameras follow.
char busier_hand(const Body& body, const Recording& rec) {
  BodyState s(body);
  double travel[2] = {0.0, 0.0};
  Eigen::Vector3d last[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const JointId wrists[2] = {body.joint("r_radiocarpal"), body.joint("l_radiocarpal")};
  for (std::size_t i = 0; i < rec.frames.size(); i += 4) {
    s.q = rec.frames[i].q;
    s.world_from_body = rec.frames[i].world_from_body;
    forward_kinematics(body, s);
    for (int h = 0; h < 2; ++h) {
      const Eigen::Vector3d p = s.world_from_joint[wrists[h]].translation();
      if (i > 0) travel[h] += (p - last[h]).norm();
      last[h] = p;
    }
  }
  return travel[1] > travel[0] ? 'l' : 'r';
}

void render_run(const Scene& scene, const Body& body, const SkinnedMesh& skin, const Recording& rec,
                const RenderOptions& o, const std::string& plan_camera, const std::filesystem::path& dir) {
  int width = 0, height = 0;
  if (std::sscanf(o.size.c_str(), "%dx%d", &width, &height) != 2 || width < 16 || height < 16 || width > 8192 || height > 8192)
    throw InputError("--size must be WIDTHxHEIGHT, e.g. 1280x720, got '" + o.size + "'");
  if (rec.frames.empty()) throw InputError("the run recorded no frames");
  DrawOptions draw;
  draw.camera = parse_camera(!o.camera.empty() ? o.camera : !plan_camera.empty() ? plan_camera : "front");
  draw.hand = busier_hand(body, rec);
  draw.skin = &skin;
  const std::filesystem::path frames = dir / "frames";
  if (o.frames) std::filesystem::create_directories(frames);
  Renderer renderer(width, height, o.msaa);
  std::unique_ptr<VideoWriter> video;
  if (o.video) video = std::make_unique<VideoWriter>((dir / "animation.mp4").string(), width, height, o.fps);
  BodyState state(body);
  const double duration = rec.frames.back().time;
  const int count = static_cast<int>(std::floor(duration * o.fps + 1e-9)) + 1;
  const bool progress = !o.quiet && isatty(2);
  // Frame k shows the recorded tick nearest to k / fps.
  for (int k = 0; k < count; ++k) {
    const std::size_t i = std::min(rec.frames.size() - 1, static_cast<std::size_t>(std::lround(k / o.fps / rec.frame_time)));
    const RecordedFrame& f = rec.frames[i];
    state.q = f.q;
    state.world_from_body = f.world_from_body;
    forward_kinematics(body, state);
    draw.sensors = o.sensors;
    draw.contacts = f.contacts;
    const Image image = renderer.render(build_draw_list(body, state, scene, f.objects, draw));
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
                o.fps, (count - 1) / o.fps);
}

std::filesystem::path export_run(const std::string& format, JointNaming naming, const Scene& scene, const Body& body,
                                 const SkinnedMesh& skin, const Recording& rec, const std::string& name,
                                 const std::filesystem::path& dir) {
  if (format == "csv") {
    const auto path = dir / "tracks.csv";
    write_tracks_csv(path.string(), body, rec);
    return path;
  }
  if (format == "bvh") {
    const auto path = dir / "animation.bvh";
    write_bvh(path.string(), body, rec, naming);
    return path;
  }
  if (format != "glb" && format != "fbx") throw InputError("unknown export format '" + format + "' (known: glb, fbx, bvh, csv)");
  AnimationExport what{body, skin, rec, scene, name, naming};
  const auto path = dir / (format == "glb" ? "animation.glb" : "animation.fbx");
  if (format == "glb") write_glb(path.string(), what);
  else write_fbx(path.string(), what);
  return path;
}

}  // namespace prehend::cli
