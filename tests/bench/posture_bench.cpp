// Grasp posture generation from point pairs (paper 002 §4) plus its grasp
// evaluation on the glass (2,432 triangles): the whole §4.3-§4.5 pipeline
// and the force closure, epsilon and volume of its contacts (paper 002
// reports 30-40 s per posture; the target here is 50 ms).

#include <benchmark/benchmark.h>

#include "prehend/behaviors/posture_generation.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/engine/grasp_quality.h"
#include "prehend/engine/hand_sensors.h"
#include "prehend/plans/scene_file.h"

namespace {

using namespace prehend;

void BM_PostureAndEvaluation(benchmark::State& st) {
  const Scene scene = load_scene(PREHEND_SOURCE_DIR "/assets/scenes/kitchen.xml");
  const Body body = make_body(scene.humans.front().measurements);
  BodyState state(body);
  state.world_from_body = scene.humans.front().world_from_body;
  forward_kinematics(body, state);
  CollisionWorld world(scene);
  const SensorId right = world.add_sensors(0, hand_sensor_layout(body, 'r'));
  PointPairRequest r;
  r.object = "glass";
  r.palm_target = Eigen::Vector3d(-0.2135, 0.96, 0.30);
  r.active_target = Eigen::Vector3d(-0.1510, 0.98, 0.3168);
  r.maximise_contacts = st.range(0) != 0;
  int contacts = 0;
  for (auto _ : st) {
    const GeneratedPosture g = generate_grasp_posture(body, state, world, right, scene, r);
    std::vector<WrenchContact> w;
    for (const SensorContact& c : g.contacts) w.push_back({c.point, c.normal, 0.5, 8});
    benchmark::DoNotOptimize(evaluate_grasp(w, Eigen::Vector3d(-0.18, 0.96, 0.30), 0.07));
    contacts = static_cast<int>(g.contacts.size());
    if (g.outcome != GeneratedPosture::Outcome::Success) st.SkipWithError("the posture did not succeed");
  }
  st.counters["contacts"] = contacts;
}

BENCHMARK(BM_PostureAndEvaluation)->Arg(1)->Arg(0)->ArgName("perturbation")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
