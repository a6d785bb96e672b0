// Arm IK benchmark (issue: foundation). 10,000 random reachable 6-D targets
// for the right arm, made by forward kinematics of random in-limit postures
// (fixed seed), solved to 0.1 mm and 0.1 deg from the comfortable posture by
// Prehend's damped-least-squares solver and by KDL's ChainIkSolverPos_LMA on
// the same chain, in the same run. Each benchmark iteration solves every
// target once and records per-solve times for the median and 99th percentile.
//
//   ik_bench [--targets=N] [google benchmark flags]

#include <benchmark/benchmark.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/arm_ik.h"

namespace {

using namespace prehend;

constexpr double kPositionTolerance = 1e-4;
constexpr double kOrientationTolerance = 0.1 * 3.14159265358979323846 / 180.0;
int g_target_count = 10000;

struct Setup {
  Body body = make_body();
  BodyState state{body};
  const Chain& arm = body.chain("r_arm");
  ArmIk ik{body, arm};
  Eigen::Isometry3d base;              // world_from_chain_parent
  std::vector<Eigen::Isometry3d> targets;  // world frame
  KDL::Chain kdl;

  Setup() {
    forward_kinematics(body, state);
    base = state.world_from_joint[body.parent(arm.joints.front())];
    std::mt19937_64 rng(20261212);
    for (int i = 0; i < g_target_count; ++i) {
      Eigen::VectorXd q = state.q;
      for (DofId d : arm.dofs) q[d] = std::uniform_real_distribution<double>(body.dof_min(d), body.dof_max(d))(rng);
      targets.push_back(ik.tool_pose(state, q));
    }
    // The same chain for KDL: a fixed segment per joint offset, then one
    // revolute segment per DOF about its axis.
    for (JointId j : arm.joints) {
      const Eigen::Vector3d o = body.offset(j);
      kdl.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Vector(o.x(), o.y(), o.z()))));
      for (int k = 0; k < body.joint_dof_count(j); ++k) {
        const Eigen::Vector3d a = body.dof_axis(body.first_dof(j) + k);
        kdl.addSegment(KDL::Segment(
            KDL::Joint(body.dof_name(body.first_dof(j) + k), KDL::Vector::Zero(), KDL::Vector(a.x(), a.y(), a.z()),
                       KDL::Joint::RotAxis),
            KDL::Frame::Identity()));
      }
    }
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

struct Summary {
  double success = 0, median_us = 0, p99_us = 0;
};
Summary g_prehend, g_kdl;

Summary summarize(std::vector<double>& times, int ok) {
  std::sort(times.begin(), times.end());
  return {100.0 * ok / times.size(), times[times.size() / 2], times[times.size() * 99 / 100]};
}

void report(benchmark::State& st, const Summary& s) {
  st.counters["success_pct"] = s.success;
  st.counters["median_us"] = s.median_us;
  st.counters["p99_us"] = s.p99_us;
  st.counters["solves"] = benchmark::Counter(static_cast<double>(setup().targets.size()),
                                             benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ArmIk_Prehend_DLS(benchmark::State& st) {
  Setup& s = setup();
  std::vector<double> times(s.targets.size());
  int ok = 0;
  for (auto _ : st) {
    ok = 0;
    for (std::size_t i = 0; i < s.targets.size(); ++i) {
      Eigen::VectorXd q = s.state.q;
      for (int k = 0; k < s.ik.dof_count(); ++k) q[s.arm.dofs[k]] = s.ik.comfort_posture()[k];
      const auto t0 = std::chrono::steady_clock::now();
      const IkResult r = s.ik.solve(s.state, s.targets[i], q);
      const auto t1 = std::chrono::steady_clock::now();
      times[i] = std::chrono::duration<double, std::micro>(t1 - t0).count();
      benchmark::DoNotOptimize(q.data());
      const PoseError e = pose_error(s.ik.tool_pose(s.state, q), s.targets[i]);
      ok += r.converged() && e.position <= kPositionTolerance && e.orientation <= kOrientationTolerance &&
            s.body.count_limit_violations(q) == 0;
    }
  }
  g_prehend = summarize(times, ok);
  report(st, g_prehend);
}

void BM_ArmIk_KDL_LMA(benchmark::State& st) {
  Setup& s = setup();
  KDL::ChainIkSolverPos_LMA lma(s.kdl, 1e-5, 500, 1e-15);
  KDL::ChainFkSolverPos_recursive fk(s.kdl);
  const Eigen::Isometry3d base_inv = s.base.inverse();
  std::vector<KDL::Frame> goals;
  for (const auto& t : s.targets) {
    const Eigen::Isometry3d local = base_inv * t;
    KDL::Frame f;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) f.M(r, c) = local.linear()(r, c);
      f.p(r) = local.translation()(r);
    }
    goals.push_back(f);
  }
  KDL::JntArray start(s.kdl.getNrOfJoints()), out(s.kdl.getNrOfJoints());
  for (int k = 0; k < s.ik.dof_count(); ++k) start(k) = s.ik.comfort_posture()[k];
  std::vector<double> times(goals.size());
  int ok = 0;
  for (auto _ : st) {
    ok = 0;
    for (std::size_t i = 0; i < goals.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      lma.CartToJnt(start, goals[i], out);
      const auto t1 = std::chrono::steady_clock::now();
      times[i] = std::chrono::duration<double, std::micro>(t1 - t0).count();
      KDL::Frame got;
      fk.JntToCart(out, got);
      ok += (got.p - goals[i].p).Norm() <= kPositionTolerance && KDL::diff(got.M, goals[i].M).Norm() <= kOrientationTolerance;
    }
  }
  g_kdl = summarize(times, ok);
  report(st, g_kdl);
}

BENCHMARK(BM_ArmIk_Prehend_DLS)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ArmIk_KDL_LMA)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--targets=", 10) == 0) g_target_count = std::max(1, std::atoi(argv[i] + 10));
    else args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\nArm IK, %d targets, tolerance 0.1 mm and 0.1 deg (KDL LMA ignores joint limits):\n", g_target_count);
  std::printf("  %-18s success %7.2f %%  median %8.2f us  p99 %8.2f us\n", "prehend DLS", g_prehend.success,
              g_prehend.median_us, g_prehend.p99_us);
  std::printf("  %-18s success %7.2f %%  median %8.2f us  p99 %8.2f us\n", "KDL LMA", g_kdl.success, g_kdl.median_us,
              g_kdl.p99_us);
  if (g_prehend.median_us > 0)
    std::printf("  prehend/KDL speed ratio (median): %.1fx faster\n", g_kdl.median_us / g_prehend.median_us);
  return 0;
}
