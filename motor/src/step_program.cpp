#include "prehend/motor/step_program.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "prehend/engine/error.h"
#include "prehend/engine/leg_ik.h"
#include "prehend/motor/programs.h"

namespace prehend {

namespace {

// A smooth rise and fall over 0..1: 0 with zero slope at both ends, 1 at 0.5.
double bump(double u) {
  if (u <= 0.0 || u >= 1.0) return 0.0;
  const double s = std::sin(std::numbers::pi * u);
  return s * s;
}

// The shares of a step in which each foot swings: the lead foot first, the
// other after it has been set down.
constexpr double kLeadSwing[2] = {0.05, 0.5};
constexpr double kTrailSwing[2] = {0.5, 0.95};
constexpr double kLiftShare = 0.05;     // of the leg's length: how high a swinging foot rises (~4 cm)
constexpr double kKneeSlack = 0.002;    // of the leg's length the legs stop short of straight while the feet are apart
constexpr int kDipSamples = 200;        // per step, to find the dip the planted legs need

}  // namespace

StepProgram::StepProgram(std::string name, const Body& body, const Eigen::Vector3d& displacement, int steps,
                         double step_time, char lead)
    : MotorProgram(std::move(name), {}, priority::kMove),
      steps_(steps),
      step_time_(step_time),
      lead_(lead == 'l' ? 1 : 0) {
  if (steps < 1) throw InputError("motor program '" + this->name() + "': a step needs at least 1 step");
  if (!(step_time > 0.0)) throw InputError("motor program '" + this->name() + "': a step needs a positive time");
  displacement_ = Eigen::Vector3d(displacement.x(), 0.0, displacement.z());
  step_ = displacement_ / steps;
  leg_length_ = std::min(LegIk(body, 'r').length(), LegIk(body, 'l').length());
  lift_ = kLiftShare * leg_length_;
  for (int k = 0; k < 2; ++k) hips_[k] = body.offset(body.joint(k == 0 ? "r_hip" : "l_hip"));
}

void StepProgram::start(const MotorContext& ctx) {
  start_time_ = ctx.time;
  start_.world_from_body = ctx.state.world_from_body;
  const char* ankles[2] = {"r_talocrural", "l_talocrural"};
  for (int k = 0; k < 2; ++k) start_.ankles[k] = ctx.state.world_from_joint[ctx.body.joint(ankles[k])].translation();
  // The hips' centres relative to where the body stands: on the hip
  // hinge's axis, so a trunk bent over a table leaves them where they are.
  const char* hips[2] = {"r_hip", "l_hip"};
  for (int k = 0; k < 2; ++k)
    hips_[k] = ctx.state.world_from_body.inverse() * ctx.state.world_from_joint[ctx.body.joint(hips[k])].translation();
  // The dip: the least that keeps every planted or swinging foot within the
  // slightly bent leg's reach at every moment of a step.
  dip_ = 0.0;
  double dip = 0.0;
  for (int i = 1; i < kDipSamples; ++i) {
    const double u = static_cast<double>(i) / kDipSamples;
    const BodyPlacement p = at(u * step_time_);  // with dip_ 0
    double need = 0.0;
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d hip = p.world_from_body * hips_[k];
      const Eigen::Vector3d d = hip - p.ankles[k];
      const double across = std::hypot(d.x(), d.z());
      // Straight under the hip at rest; a little short of straight once
      // the foot is a few centimetres out, so the knee never locks mid-step.
      const double reach = leg_length_ * (1.0 - kKneeSlack * std::min(1.0, across / 0.05));
      const double height = across < reach ? std::sqrt(reach * reach - across * across) : 0.0;
      need = std::max(need, d.y() - height);
    }
    if (need > 0.0) dip = std::max(dip, need / bump(u));
  }
  dip_ = dip;
}

BodyPlacement StepProgram::at(double t) const {
  BodyPlacement p = start_;
  const double total = duration();
  if (t >= total) {
    p.world_from_body.translation() += displacement_;
    for (Eigen::Vector3d& a : p.ankles) a += displacement_;
    return p;
  }
  t = std::max(t, 0.0);
  const int i = std::min(static_cast<int>(t / step_time_), steps_ - 1);
  const double u = std::clamp((t - i * step_time_) / step_time_, 0.0, 1.0);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  p.world_from_body.translation() += (i + min_jerk(u)) * step_ - dip_ * bump(u) * up;
  for (int k = 0; k < 2; ++k) {
    const double* swing = k == lead_ ? kLeadSwing : kTrailSwing;
    const double v = std::clamp((u - swing[0]) / (swing[1] - swing[0]), 0.0, 1.0);
    p.ankles[k] += (i + min_jerk(v)) * step_ + lift_ * bump(v) * up;
  }
  return p;
}

void StepProgram::update(const MotorContext&, std::span<double>) {}

bool StepProgram::place(const MotorContext& ctx, BodyPlacement& placement) {
  const double t = ctx.time + ctx.dt - start_time_;
  const bool last = t >= duration() - 1e-9;
  placement = at(last ? duration() : t);
  if (last) finish();
  return true;
}

}  // namespace prehend
