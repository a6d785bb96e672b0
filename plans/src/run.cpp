#include "prehend/plans/run.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "prehend/behaviors/behaviors.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/engine/collision_world.h"
#include "prehend/engine/hand_sensors.h"

namespace prehend {
namespace {

char side_of(const PlanNode& n) { return n.params.count("hand") && n.param("hand").text == "left" ? 'l' : 'r'; }

std::unique_ptr<Behavior> make_behavior(const PlanNode& n) {
  const std::string& e = n.element;
  auto d = [&](const char* name) { return n.param(name).number; };
  if (e == "reach") {
    return std::make_unique<ReachBehavior>(ReachBehavior::Params{n.param("object").text, n.param("part").text,
                                                                 side_of(n), n.param("type").text, d("duration"),
                                                                 d("approach"), n.params.count("to_hold") > 0,
                                                                 n.params.count("bimanual") > 0});
  }
  if (e == "grasp")
    return std::make_unique<GraspBehavior>(GraspBehavior::Params{n.param("object").text, n.param("part").text, side_of(n),
                                                                 n.param("type").text, d("duration"),
                                                                 n.params.count("bimanual") > 0});
  if (e == "posture") {
    const int finger = finger_number(n.param("finger").text);  // the parser checked the name
    return std::make_unique<PostureBehavior>(PostureBehavior::Params{n.param("object").text, side_of(n), n.param("type").text,
                                                                     n.param("palm_target").vector, finger,
                                                                     n.param("finger_target").vector, d("duration")});
  }
  if (e == "lift")
    return std::make_unique<CarryBehavior>("lift", CarryBehavior::Params{side_of(n), Eigen::Vector3d(0, d("height"), 0), d("duration")});
  if (e == "move")
    return std::make_unique<CarryBehavior>("move", CarryBehavior::Params{side_of(n), n.param("offset").vector, d("duration")});
  if (e == "place") return std::make_unique<PlaceBehavior>(PlaceBehavior::Params{side_of(n), d("duration")});
  if (e == "release") return std::make_unique<ReleaseBehavior>(ReleaseBehavior::Params{side_of(n), d("duration")});
  if (e == "retract") return std::make_unique<RetractBehavior>(RetractBehavior::Params{side_of(n), d("duration")});
  if (e == "wait") return std::make_unique<WaitBehavior>(d("duration"));
  throw InputError(n.where, "no behaviour '" + e + "'");
}

// The executor's view of a plan node while the plan runs.
struct RunNode {
  const PlanNode* node;
  std::string path;
  BehaviorStatus status = BehaviorStatus::Idle;
  double ready_at = 0.0;  // may start from then on
  Outcome outcome;
  std::unique_ptr<Behavior> behavior;
  std::vector<RunNode> children;
  std::size_t current = 0;  // a sequence's running child
  double start = 0.0, end = 0.0;
  bool started = false;
};

RunNode build(const PlanNode& n, const std::string& parent) {
  RunNode r;
  r.node = &n;
  r.path = parent.empty() ? n.label : parent + "/" + n.label;
  for (const PlanNode& c : n.children) r.children.push_back(build(c, r.path));
  return r;
}

class Executor {
 public:
  explicit Executor(const PlanNode& root) : root_(build(root, "")) {}

  RunNode& root() { return root_; }

  // Starts what is ready and updates what runs (tick phases 1 and 2).
  void tick(RunNode& n, BehaviorContext& ctx) {
    if (n.status == BehaviorStatus::Done) return;
    if (n.status == BehaviorStatus::Idle) {
      if (ctx.time + 1e-9 < n.ready_at + n.node->start_delay) return;
      n.status = BehaviorStatus::Running;
      n.started = true;
      n.start = ctx.time;
      if (n.node->kind == PlanNode::Kind::Behavior) {
        n.behavior = make_behavior(*n.node);
        n.behavior->start(ctx);
      } else if (n.node->kind == PlanNode::Kind::Parallel) {
        for (RunNode& c : n.children) c.ready_at = ctx.time;
      } else if (!n.children.empty()) {
        n.children[0].ready_at = ctx.time;
      }
    }
    switch (n.node->kind) {
      case PlanNode::Kind::Behavior:
        n.behavior->update(ctx);
        if (n.behavior->status() == BehaviorStatus::Done) finish(n, ctx, n.behavior->outcome());
        break;
      case PlanNode::Kind::Sequence:
        while (n.current < n.children.size()) {
          RunNode& c = n.children[n.current];
          tick(c, ctx);
          if (c.status != BehaviorStatus::Done) break;
          if (!c.outcome.ok()) return finish(n, ctx, c.outcome);
          if (++n.current < n.children.size()) n.children[n.current].ready_at = ctx.time;
        }
        if (n.current == n.children.size()) finish(n, ctx, {});
        break;
      case PlanNode::Kind::Parallel: {
        bool all = true;
        for (RunNode& c : n.children) {
          tick(c, ctx);
          all = all && c.status == BehaviorStatus::Done;
        }
        if (!all) break;
        Outcome o;
        for (RunNode& c : n.children)
          if (!c.outcome.ok()) {
            o = c.outcome;
            break;
          }
        finish(n, ctx, o);
        break;
      }
    }
  }

  // Something went deeper than the tolerance: the behaviours running now
  // (the ones that drove it there) fail with `outcome`, and the plan ends.
  bool fail_running(RunNode& n, BehaviorContext& ctx, const Outcome& outcome) {
    bool any = false;
    for (RunNode& c : n.children) any = fail_running(c, ctx, outcome) || any;
    if (n.status != BehaviorStatus::Running) return any;
    if (n.behavior) {
      n.behavior->halt(ctx, outcome.reason);
      finish(n, ctx, outcome);
      return true;
    }
    finish(n, ctx, any ? outcome : Outcome{OutcomeKind::Stopped, outcome.reason});
    return any;
  }

  // Time limit or a failed sibling: everything still running stops.
  void halt(RunNode& n, BehaviorContext& ctx, const std::string& reason) {
    for (RunNode& c : n.children) halt(c, ctx, reason);
    if (n.status != BehaviorStatus::Running) return;
    if (n.behavior) n.behavior->halt(ctx, reason);
    finish(n, ctx, Outcome{OutcomeKind::Stopped, reason});
  }

  // Reports of the behaviours, in plan order; the first failure's message.
  void collect(const RunNode& n, const std::string& file, std::vector<BehaviorReport>& out, std::string& failure) const {
    if (n.node->kind == PlanNode::Kind::Behavior) {
      BehaviorReport r;
      r.path = n.path;
      r.type = n.node->element;
      r.where = n.node->where;
      r.started = n.started;
      r.start = n.start;
      r.end = n.end;
      r.outcome = n.started ? n.outcome : Outcome{OutcomeKind::Stopped, "not started"};
      r.note = n.node->note;
      if (n.behavior) {
        r.detail = n.behavior->detail();
        const Behavior::Subject subject = n.behavior->subject();
        r.hand = subject.hand;
        r.object = subject.object;
      }
      if (n.started && n.status == BehaviorStatus::Done && !n.outcome.ok() && failure.empty())
        failure = file + ":" + std::to_string(n.node->where.line) + ": " + n.path + ": " + n.outcome.describe();
      out.push_back(std::move(r));
    }
    for (const RunNode& c : n.children) collect(c, file, out, failure);
  }

 private:
  static void finish(RunNode& n, BehaviorContext& ctx, const Outcome& o) {
    n.status = BehaviorStatus::Done;
    n.outcome = o;
    n.end = ctx.time + ctx.dt;
  }
  RunNode root_;
};

using Clock = std::chrono::steady_clock;

// The worst breach of the contact tolerance in the last pass: a sensor or a
// held object deeper than t in anything ("right hand's r_fingertip_2 5.2 mm
// into 'counter' at 7.20 s"), or empty. A run with one is not a success
// (paper 002 §4.3: reaches but collides).
std::string deepest_breach(const CollisionWorld& world, double time) {
  double deepest = world.tolerance() + kBreachSlack;
  std::string what, into;
  for (const SensorContact& c : world.contacts())
    if (c.state == ContactState::Collide && c.depth > deepest) {
      deepest = c.depth;
      const SensorDef& s = world.sensor(c.sensor);
      what = std::string(s.side == 'l' ? "left" : "right") + " hand's " + s.name;
      into = world.object_name(c.object);
    }
  for (const ObjectContact& c : world.object_contacts())
    if (c.state == ContactState::Collide && c.depth > deepest) {
      deepest = c.depth;
      what = "held '" + world.object_name(c.held) + "'";
      into = world.object_name(c.other);
    }
  if (what.empty()) return {};
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s %.1f mm into '%s' at %.2f s (tolerance %.1f mm)", what.c_str(), deepest * 1e3,
                into.c_str(), time, world.tolerance() * 1e3);
  return buf;
}

}  // namespace

RunResult run_plan(const Plan& plan, const RunOptions& options) {
  const SceneHuman& human = *plan.scene.find_human(plan.human);
  RunResult result{make_body(human.measurements), {}, {}, {}, false, false, 0.0, {}, {}};
  const Body& body = result.body;
  BodyState state(body);
  state.world_from_body = human.world_from_body;
  forward_kinematics(body, state);

  CollisionWorld world(plan.scene);
  MotorControl motor(body);
  Actor actor;
  actor.name = human.name;
  actor.body = &body;
  actor.state = &state;
  actor.motor = &motor;
  for (char side : {'r', 'l'}) {
    Hand& hand = actor.hand(side);
    hand.side = side;
    hand.arm = &body.chain(std::string(1, side) + "_arm");
    const auto names = finger_chain_names(side);
    for (int f = 0; f < 5; ++f) hand.fingers[f] = &body.chain(names[f]);
    hand.first_sensor = world.add_sensors(0, hand_sensor_layout(body, side));
  }
  world.update_human(0, state);
  world.detect();

  Recording& rec = result.recording;
  rec.frame_time = plan.dt;
  auto record = [&](double t) {
    if (!options.record) return;
    RecordedFrame f;
    f.time = t;
    f.q = state.q;
    f.world_from_body = state.world_from_body;
    for (int o = 0; o < world.object_count(); ++o) f.objects.push_back(world.object_pose(o));
    f.contacts.assign(world.contacts().begin(), world.contacts().end());
    for (const SensorContact& c : world.contacts())
      if (c.depth > f.max_depth) {
        f.max_depth = c.depth;
        f.deepest_sensor = c.sensor;
        f.deepest_object = c.object;
      }
    rec.frames.push_back(std::move(f));
  };
  record(0.0);

  Executor executor(plan.root);
  const long max_ticks = static_cast<long>(std::ceil(plan.time_limit / plan.dt - 1e-9));
  long tick = 0;
  auto lap = [&](double& slot, Clock::time_point& t0) {
    if (!options.profile) return;
    const Clock::time_point t1 = Clock::now();
    slot += std::chrono::duration<double>(t1 - t0).count();
    t0 = t1;
  };
  for (; tick < max_ticks && executor.root().status != BehaviorStatus::Done; ++tick) {
    const double t = tick * plan.dt;
    BehaviorContext ctx{plan.scene, world, actor, t, plan.dt, plan.grasps_must_hold};
    Clock::time_point t0 = options.profile ? Clock::now() : Clock::time_point{};
    // 1-2. The plan starts what is due; behaviours update and start or stop programs.
    executor.tick(executor.root(), ctx);
    lap(result.profile.plan, t0);
    // 3. Motor control: every running program's targets, merged by priority, constrained;
    // where the body stands, and the legs onto its feet.
    motor.compute(ctx.motor(), state.q);
    motor.stand(ctx.motor(), state);
    lap(result.profile.motor, t0);
    // 4. Kinematics: world transforms; sensors and held objects follow their segments.
    forward_kinematics(body, state);
    world.update_human(0, state);
    lap(result.profile.kinematics, t0);
    // 5. Collision pass; 6. the programs sense this tick's contacts.
    world.detect();
    motor.sense(MotorContext{body, state, world, t + plan.dt, plan.dt});
    lap(result.profile.collision, t0);
    // 7. Record.
    record(t + plan.dt);
    lap(result.profile.record, t0);
    // Nothing may go deeper than the tolerance: the behaviour that drove it fails.
    if (const std::string breach = deepest_breach(world, t + plan.dt); !breach.empty()) {
      ++tick;
      executor.fail_running(executor.root(), ctx, Outcome{OutcomeKind::Collides, breach});
      break;
    }
  }
  result.profile.ticks = tick;
  result.simulated_time = tick * plan.dt;
  if (executor.root().status != BehaviorStatus::Done) {
    result.timed_out = true;
    BehaviorContext ctx{plan.scene, world, actor, result.simulated_time, 0.0, plan.grasps_must_hold};
    executor.halt(executor.root(), ctx, "time limit of " + std::to_string(plan.time_limit) + " s reached");
  }
  executor.collect(executor.root(), plan.file, result.behaviors, result.failure);
  if (result.timed_out && result.failure.empty())
    result.failure = plan.file + ": time limit reached before the plan finished";
  result.grasps = actor.grasps;
  // How the reaches moved, from the recording (docs/motion.md).
  for (BehaviorReport& r : result.behaviors)
    if (r.type == "reach" && r.outcome.ok() && r.hand != 0 && result.recording.frames.size() > 3 && r.end - r.start > 3 * plan.dt)
      r.motion = measure_reach(result.body, result.recording, r.hand, r.start, r.end, world.object_id(r.object));
  // Grasp quality is analysis of the result, not part of the tick.
  if (options.evaluate_grasps)
    for (GraspRecord& g : result.grasps) {
      const GraspQuality q = evaluate_grasp(g.wrench, g.centre_of_mass, g.torque_scale);
      g.force_closure = q.force_closure;
      g.epsilon = q.epsilon;
      g.volume = q.volume;
    }
  result.success = !result.timed_out && executor.root().outcome.ok();
  return result;
}

}  // namespace prehend
