// Grasp quality (paper 002 §5) for 4, 8 and 16 contacts x 8 edges (up to
// 128 wrenches in 6-D). Contacts: random points on a 4 cm sphere with inward
// normals, mu = 1, fixed seed; 20 force-closure sets, evaluated in turn.
//
//   BM_Epsilon                 L1 epsilon and force closure, support points (the nearest facet only)
//   BM_EpsilonAndVolume        L1 epsilon and volume, support points (the whole hull)
//   BM_QhullEpsilon            L1 epsilon, qhull's whole hull without the volume
//   BM_QhullEpsilonAndVolume   L1 epsilon and volume, qhull (the method before 2026-12-12)
//   BM_EpsilonLInf             L-infinity epsilon, support points
//   BM_EpsilonAndVolumeLInf    L-infinity epsilon and volume, support points (3 and 4 contacts)
//   BM_QhullEpsilonAndVolumeLInf  the same with qhull on the pruned Minkowski sum (3 contacts)
//   BM_HoldingCheck            can they hold 0.5 kg and a 20 % push (GLPK, 16 LPs), soft pads
//                              (torsion of a 4 mm patch: 16 edge forces a contact), 5 digits of 66 N

#include <benchmark/benchmark.h>

#include <map>
#include <random>
#include <utility>

#include "prehend/engine/grasp_holding.h"
#include "prehend/engine/grasp_quality.h"

namespace {

using namespace prehend;

const std::vector<std::vector<WrenchContact>>& sets(int contacts) {
  static std::map<int, std::vector<std::vector<WrenchContact>>> made;
  auto& out = made[contacts];
  if (!out.empty()) return out;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n;
  GraspQualityOptions epsilon_only;
  epsilon_only.volume = false;
  while (out.size() < 20) {
    std::vector<WrenchContact> s;
    for (int i = 0; i < contacts; ++i) {
      const Eigen::Vector3d d = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
      s.push_back({0.04 * d, -d, 1.0, 8});
    }
    if (evaluate_grasp(s, Eigen::Vector3d::Zero(), 0.04, epsilon_only).force_closure) out.push_back(std::move(s));
  }
  return out;
}

void run(benchmark::State& st, WrenchSpace space, bool volume, HullMethod method) {
  const auto& grasps = sets(static_cast<int>(st.range(0)));
  GraspQualityOptions options;
  options.space = space;
  options.volume = volume;
  options.method = method;
  std::size_t i = 0;
  for (auto _ : st)
    benchmark::DoNotOptimize(evaluate_grasp(grasps[i++ % grasps.size()], Eigen::Vector3d::Zero(), 0.04, options));
}

void BM_Epsilon(benchmark::State& st) { run(st, WrenchSpace::L1, false, HullMethod::SupportPoints); }
void BM_EpsilonAndVolume(benchmark::State& st) { run(st, WrenchSpace::L1, true, HullMethod::SupportPoints); }
void BM_QhullEpsilon(benchmark::State& st) { run(st, WrenchSpace::L1, false, HullMethod::Qhull); }
void BM_QhullEpsilonAndVolume(benchmark::State& st) { run(st, WrenchSpace::L1, true, HullMethod::Qhull); }
void BM_EpsilonLInf(benchmark::State& st) { run(st, WrenchSpace::LInf, false, HullMethod::SupportPoints); }
void BM_EpsilonAndVolumeLInf(benchmark::State& st) { run(st, WrenchSpace::LInf, true, HullMethod::SupportPoints); }
void BM_QhullEpsilonAndVolumeLInf(benchmark::State& st) { run(st, WrenchSpace::LInf, true, HullMethod::Qhull); }

void BM_HoldingCheck(benchmark::State& st) {
  const int contacts = static_cast<int>(st.range(0));
  std::vector<std::vector<WrenchContact>> grasps = sets(contacts);
  for (auto& g : grasps)
    for (WrenchContact& c : g) c.torsion = soft_finger_torsion(c.mu, 0.004);
  std::vector<ForceLimit> digits(5, ForceLimit{{}, 66.0});
  for (int c = 0; c < contacts; ++c) digits[static_cast<std::size_t>(c % 5)].contacts.push_back(c);
  HoldingLoad load;
  load.mass = 0.5;
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(check_holding(grasps[i++ % grasps.size()], digits, load));
}

BENCHMARK(BM_Epsilon)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EpsilonAndVolume)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_QhullEpsilon)->Arg(16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_QhullEpsilonAndVolume)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EpsilonLInf)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EpsilonAndVolumeLInf)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_QhullEpsilonAndVolumeLInf)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HoldingCheck)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
