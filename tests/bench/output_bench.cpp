// Rendering and exporting the take-the-glass run.
//   BM_Render: one 1280x720 frame of the kitchen with the skinned human
//   (posing the skin on the CPU, building the draw list, rasterising with
//   llvmpipe), with 4x MSAA or none, with or without writing the PNG.
//   BM_Export: a 60 s, 120 Hz animation (the 3 s run's frames repeated) to
//   each format.
//   BM_BodyMesh: the skinned body of the take-the-glass human (every run
//   that writes a glb or renders makes it once).
// Frames per second and seconds per export are the figures recorded in
// docs/performance.md.

#include <benchmark/benchmark.h>

#include <malloc.h>

#include <filesystem>

#include "prehend/engine/animation_export.h"
#include "prehend/engine/body_mesh.h"
#include "prehend/engine/kinematics.h"
#include "prehend/engine/renderer.h"
#include "prehend/plans/plan.h"
#include "prehend/plans/run.h"

namespace {

using namespace prehend;
namespace fs = std::filesystem;

struct Run {
  Plan plan = load_plan(PREHEND_SOURCE_DIR "/examples/take_glass.xml");
  RunResult result = run_plan(plan);
  SkinnedMesh skin = make_body_mesh(result.body);
};

Run& glass() {
  static Run r;
  return r;
}

void BM_Render(benchmark::State& st) {
  // As the prehend program does: llvmpipe's per-frame buffers stay mapped.
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  Run& r = glass();
  const int samples = static_cast<int>(st.range(0));
  const bool png = st.range(1) != 0;
  Renderer renderer(1280, 720, samples);
  DrawOptions draw;
  draw.skin = &r.skin;
  BodyState state(r.result.body);
  const fs::path file = fs::temp_directory_path() / "prehend_bench_frame.png";
  std::size_t i = 0;
  for (auto _ : st) {
    const RecordedFrame& f = r.result.recording.frames[(i += 4) % r.result.recording.frames.size()];
    state.q = f.q;
    state.world_from_body = f.world_from_body;
    forward_kinematics(r.result.body, state);
    const Image image = renderer.render(build_draw_list(r.result.body, state, r.plan.scene, f.objects, draw));
    if (png) write_png(file.string(), image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  st.counters["fps"] = benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
  fs::remove(file);
}
BENCHMARK(BM_Render)->ArgsProduct({{0, 4}, {0, 1}})->ArgNames({"msaa", "png"})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Export(benchmark::State& st) {
  Run& r = glass();
  // 60 s at 120 Hz.
  Recording minute;
  minute.frame_time = r.result.recording.frame_time;
  const std::size_t n = static_cast<std::size_t>(60.0 / minute.frame_time) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    RecordedFrame f = r.result.recording.frames[i % r.result.recording.frames.size()];
    f.time = double(i) * minute.frame_time;
    minute.frames.push_back(std::move(f));
  }
  const int format = static_cast<int>(st.range(0));
  const char* names[] = {"glb", "fbx", "bvh", "csv"};
  const fs::path file = fs::temp_directory_path() / (std::string("prehend_bench.") + names[format]);
  const AnimationExport what{r.result.body, r.skin, minute, r.plan.scene, "bench", JointNaming::HAnim};
  for (auto _ : st) {
    switch (format) {
      case 0: write_glb(file.string(), what); break;
      case 1: write_fbx(file.string(), what); break;
      case 2: write_bvh(file.string(), r.result.body, minute); break;
      default: write_tracks_csv(file.string(), r.result.body, minute); break;
    }
  }
  st.SetLabel(names[format]);
  st.counters["MB"] = double(fs::file_size(file)) / 1e6;
  fs::remove(file);
}
BENCHMARK(BM_Export)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_BodyMesh(benchmark::State& st) {
  const Body& body = glass().result.body;
  for (auto _ : st) {
    const SkinnedMesh mesh = make_body_mesh(body);
    benchmark::DoNotOptimize(mesh.positions.data());
  }
}
BENCHMARK(BM_BodyMesh)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
