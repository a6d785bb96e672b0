// Epsilon and volume of the L1 grasp wrench space for 16 contacts x 8 edges
// (128 wrenches in 6-D, qhull). Contacts: random points on a 4 cm sphere with
// inward normals, mu = 1, fixed seed; the sets that are force closure are
// timed.

#include <benchmark/benchmark.h>

#include <random>

#include "prehend/engine/grasp_quality.h"

namespace {

using namespace prehend;

std::vector<std::vector<WrenchContact>> sets(int count, int contacts) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n;
  std::vector<std::vector<WrenchContact>> out;
  while (static_cast<int>(out.size()) < count) {
    std::vector<WrenchContact> s;
    for (int i = 0; i < contacts; ++i) {
      const Eigen::Vector3d d = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
      s.push_back({0.04 * d, -d, 1.0, 8});
    }
    if (evaluate_grasp(s, Eigen::Vector3d::Zero(), 0.04).force_closure) out.push_back(std::move(s));
  }
  return out;
}

void BM_EpsilonAndVolume(benchmark::State& st) {
  const auto grasps = sets(20, static_cast<int>(st.range(0)));
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(evaluate_grasp(grasps[i++ % grasps.size()], Eigen::Vector3d::Zero(), 0.04));
}

BENCHMARK(BM_EpsilonAndVolume)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
