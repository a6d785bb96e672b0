#pragma once
// What `run`, `render` and `export` write into a run's folder, shared by the
// three commands.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

#include "prehend/engine/body.h"
#include "prehend/engine/body_mesh.h"
#include "prehend/engine/joint_naming.h"
#include "prehend/engine/recording.h"
#include "prehend/engine/scene.h"

namespace prehend::cli {

struct RenderOptions {
  bool frames = false;  ///< PNGs into DIR/frames
  bool video = false;   ///< DIR/animation.mp4
  std::string size = "960x540";
  std::string camera;  ///< empty: the plan's choice, else front
  double fps = 30.0;
  bool quiet = false;
  bool sensors = false;  ///< overlay the sensors by contact state, and the contacts
  int msaa = 4;          ///< multisample anti-aliasing samples (0: none, about twice as fast)
};

/// --quiet, --frames, --video, --size, --camera, --fps.
void add_render_options(CLI::App& command, RenderOptions& options);

/// PNG frames and/or the MP4, taken on simulation time. `plan_camera` is
/// the plan's choice, used when the options name none.
void render_run(const Scene& scene, const Body& body, const SkinnedMesh& skin, const Recording& recording,
                const RenderOptions& options, const std::string& plan_camera, const std::filesystem::path& dir);

/// One export: "glb", "fbx", "bvh" or "csv"; returns the file written.
/// (The skin is made once by the caller: it takes a few tenths of a second.)
std::filesystem::path export_run(const std::string& format, JointNaming naming, const Scene& scene, const Body& body,
                                 const SkinnedMesh& skin, const Recording& recording, const std::string& name,
                                 const std::filesystem::path& dir);

}  // namespace prehend::cli
