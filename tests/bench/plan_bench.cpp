// Simulating the take-the-glass plan without rendering, writing files or
// evaluating the grasp's quality (quality_bench measures that):
// simulated seconds per wall second, and one tick's time split into its
// phases (plan and behaviours, motor control, kinematics, collision, record).
// And planning a reach on a cluttered counter (round a box and beside a
// bottle, with the motion planner): the planning alone, its first tick.

#include <benchmark/benchmark.h>

#include "prehend/plans/plan.h"
#include "prehend/plans/run.h"

namespace {

using namespace prehend;

void BM_TakeGlass(benchmark::State& st) {
  const Plan plan = load_plan(PREHEND_SOURCE_DIR "/examples/take_glass.xml");
  RunOptions options;
  options.record = false;
  options.profile = true;
  options.evaluate_grasps = false;  // analysis, benchmarked in quality_bench
  TickProfile total;
  double simulated = 0.0;
  for (auto _ : st) {
    const RunResult r = run_plan(plan, options);
    if (!r.success) st.SkipWithError("the plan failed");
    simulated += r.simulated_time;
    total.plan += r.profile.plan;
    total.motor += r.profile.motor;
    total.kinematics += r.profile.kinematics;
    total.collision += r.profile.collision;
    total.record += r.profile.record;
    total.ticks += r.profile.ticks;
  }
  st.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  const double ticks = static_cast<double>(total.ticks);
  st.counters["tick_us"] = 1e6 * (total.plan + total.motor + total.kinematics + total.collision + total.record) / ticks;
  st.counters["plan_us"] = 1e6 * total.plan / ticks;
  st.counters["motor_us"] = 1e6 * total.motor / ticks;
  st.counters["kinematics_us"] = 1e6 * total.kinematics / ticks;
  st.counters["collision_us"] = 1e6 * total.collision / ticks;
}

BENCHMARK(BM_TakeGlass)->Unit(benchmark::kMillisecond);

void BM_PlanReachInClutter(benchmark::State& st) {
  // One tick of a reach: the behaviour starts, which is when it plans.
  const Plan plan = parse_plan(R"(<plan version="1" scene="../assets/scenes/cluttered_counter.xml" time_limit="0.008s">
  <reach object="glass" type="medium-wrap"/>
</plan>)", "clutter.xml", PREHEND_SOURCE_DIR "/examples");
  RunOptions options;
  options.record = false;
  options.evaluate_grasps = false;
  for (auto _ : st) {
    const RunResult r = run_plan(plan, options);
    // The reach is still running when the tick ends: planned, not failed.
    if (!r.behaviors.at(0).outcome.ok() && r.behaviors.at(0).outcome.kind != OutcomeKind::Stopped)
      st.SkipWithError(r.behaviors.at(0).outcome.reason.c_str());
    benchmark::DoNotOptimize(r.profile.ticks);
  }
}

BENCHMARK(BM_PlanReachInClutter)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
