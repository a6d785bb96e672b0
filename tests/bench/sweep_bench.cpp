// A sweep of hand sizes × paper 002's eight products on both cores
// (`--benchmark_filter=BM_Sweep/100` is the 100 × 8 case).

#include <benchmark/benchmark.h>

#include <filesystem>

#include "prehend/plans/sweep.h"

namespace {

void BM_Sweep(benchmark::State& st) {
  prehend::SweepOptions o;
  const int hands = static_cast<int>(st.range(0));
  for (int k = 0; k < hands; ++k) o.hand_lengths.push_back(hands == 1 ? 0.185 : 0.165 + 0.040 * k / (hands - 1));
  o.products = prehend::paper_products();
  o.jobs = 2;
  o.scene_dir = (std::filesystem::temp_directory_path() / "prehend_sweep_bench").string();
  std::size_t cells = 0;
  for (auto _ : st) cells += prehend::run_sweep(o).size();
  st.counters["cells_per_s"] = benchmark::Counter(double(cells), benchmark::Counter::kIsRate);
  std::filesystem::remove_all(o.scene_dir);
}
BENCHMARK(BM_Sweep)->Arg(2)->Arg(100)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
