#include <algorithm>
#include <cstdio>

#include "hand_support.h"
#include "prehend/behaviors/grasp_choice.h"
#include "prehend/behaviors/grasp_frames.h"
#include "prehend/behaviors/behaviors.h"
#include "prehend/engine/text_format.h"
#include "prehend/motor/programs.h"

namespace prehend {

namespace {
constexpr double kThumbOpening = 0.2;  // s
}  // namespace

void GraspBehavior::on_start(BehaviorContext& ctx) {
  const SceneObject* object = ctx.scene.find_object(p_.object);
  if (!object) return fail(ctx, OutcomeKind::ClosedOnNothing, "no object '" + p_.object + "' in the scene");
  object_ = ctx.world.object_id(p_.object);
  Hand& hand = ctx.actor.hand(p_.side);
  if (hand.held) return fail(ctx, OutcomeKind::Collides, "the hand already holds '" + ctx.world.object_name(*hand.held) + "'");
  const GraspType& type = find_grasp_type(p_.type);
  type_ = type;
  if (const GraspPart* part = object->find_part(p_.part); part && type.holds)
    if (const std::string why = detail::cannot_hold(ctx.actor, *object, *part, p_.bimanual); !why.empty())
      return fail(ctx, OutcomeKind::CannotHold, why);
  // A grasp with the palm on the part, from the side, draws the palm on
  // first, the fingers still open and the thumb opened out of its way
  // (beside the palm, it would be pushed into the part), then closes them
  // round it. From above (a handle lying on a bench), the fingers close
  // first, round the part down to the bench, then the palm comes on and
  // they close the rest of the way (palm down first, they would meet the bench).
  palm_first_ = type_.palm && !p_.bimanual && !palm_touches(ctx) && !detail::palm_faces_down(ctx, p_.side);
  if (palm_first_) return open_thumb(ctx);
  close_fingers(ctx, p_.duration);
}

void GraspBehavior::open_thumb(BehaviorContext& ctx) {
  Hand& hand = ctx.actor.hand(p_.side);
  const HandPostures postures = hand_postures(*ctx.actor.body, p_.side, type_, hand.thumb_variant);
  const std::vector<DofId>& thumb = hand.fingers[0]->dofs;
  std::vector<double> open(postures.wide.begin(), postures.wide.begin() + thumb.size());
  thumb_open_ = run(ctx, MoveJointsProgram::to("open " + hand.fingers[0]->name, thumb, open, kThumbOpening, priority::kGrasp));
  phase_ = Phase::ThumbOpen;
}

namespace {
// What a hand may rest on beside the part it grasps (the table).
std::vector<ObjectId> supports(const BehaviorContext& ctx) {
  std::vector<ObjectId> out;
  for (std::size_t o = 0; o < ctx.scene.objects.size(); ++o)
    if (ctx.scene.objects[o].support) out.push_back(static_cast<ObjectId>(o));
  return out;
}
}  // namespace

void GraspBehavior::close_fingers(BehaviorContext& ctx, double duration) {
  Hand& hand = ctx.actor.hand(p_.side);
  const Body& body = *ctx.actor.body;
  const HandPostures postures = hand_postures(body, p_.side, type_, hand.thumb_variant);
  fingers_.clear();
  const SceneObject& object = ctx.scene.objects[object_];
  const GraspPart* part = object.find_part(p_.part);
  const bool slides = part && fingertips_slide(body, p_.side, object, *part, type_);
  for (int f : type_.active_fingers) {
    const Chain& chain = *hand.fingers[f - 1];
    // The finger's sensors with the chain joint each is on (the tip: the last).
    const std::array<SensorId, 4> ids = detail::finger_sensors(hand, f);
    const std::vector<std::pair<SensorId, int>> sensors{{ids[0], 0}, {ids[1], 1}, {ids[2], 2}, {ids[3], 2}};
    // This finger's slice of the hand's closed posture.
    const std::size_t first_dof = detail::finger_first_dof(hand, f);
    const std::vector<double> closed(postures.closed.begin() + first_dof,
                                     postures.closed.begin() + first_dof + chain.dofs.size());
    auto close = std::make_unique<CloseFingerProgram>("close " + chain.name, body, chain, closed, sensors, duration, object_);
    close->stop_on_neighbours(supports(ctx));
    // A pinch's fingertips meet the table beside a thin part and slide
    // along it onto its edges.
    if (slides) close->slide_on_supports();
    fingers_.emplace_back(f, run(ctx, std::move(close)));
  }
}

bool GraspBehavior::palm_touches(BehaviorContext& ctx) const {
  const SensorId palm = detail::palm_sensor(ctx.actor.hand(p_.side));
  for (const SensorContact& c : ctx.world.contacts())
    if (c.sensor == palm && c.object == object_) return true;
  return false;
}

void GraspBehavior::draw_palm_in(BehaviorContext& ctx) {
  Hand& hand = ctx.actor.hand(p_.side);
  // Along the palm's normal onto the part, 3 cm/s, no sensor deeper than the tolerance.
  const Body& body = *ctx.actor.body;
  const Eigen::Isometry3d wrist_from_tool = palm_frame(body, p_.side);
  const Eigen::Isometry3d tool = ctx.actor.state->world_from_joint[hand.arm->tip] * wrist_from_tool;
  const Eigen::Vector3d normal = detail::palm_normal(tool, p_.side);
  // The gap the reach left, and 5 mm more (a part that is not where its
  // primitive says, a mesh a little inside it).
  const double reach = hand.palm_gap + 0.005;
  auto palm_in = std::make_unique<ApproachProgram>("palm onto " + p_.object, body, *hand.arm, wrist_from_tool, normal,
                                                   reach, 0.03, ctx.actor.sensors(hand), detail::palm_sensor(hand), object_);
  palm_in->keep_off_neighbours(supports(ctx));
  palm_in_ = run(ctx, std::move(palm_in));
  phase_ = Phase::PalmIn;
}

void GraspBehavior::on_update(BehaviorContext& ctx) {
  if (phase_ == Phase::ThumbOpen) {
    if (ctx.actor.motor->program(thumb_open_)->running()) return;
    return draw_palm_in(ctx);
  }
  if (phase_ == Phase::PalmIn) {
    const auto* in = static_cast<const ApproachProgram*>(ctx.actor.motor->program(palm_in_));
    if (in->running()) return;
    set_detail(format_text("palm drawn %.1f mm onto the part%s, %s", 1000 * in->travelled(),
                           in->status() == ProgramStatus::ReachedGoal ? "" : (" (" + in->reason() + ")").c_str(),
                           palm_first_ ? "then the fingers closed" : "fingers closed again"));
    phase_ = Phase::Closing;
    // After the first closing, the fingers are nearly there.
    close_fingers(ctx, palm_first_ ? p_.duration : 0.5 * p_.duration);
    return;
  }
  for (const auto& [f, id] : fingers_)
    if (ctx.actor.motor->program(id)->running()) return;
  if (!palm_first_ && !reclosed_ && type_.palm && !p_.bimanual && !palm_touches(ctx)) {
    reclosed_ = true;
    return open_thumb(ctx);
  }
  finish(ctx);
}

namespace detail {

std::string cannot_hold(const Actor& actor, const SceneObject& object, const GraspPart& part, bool bimanual) {
  if (object.fixed || object.support) return {};
  const Measurements& m = actor.body->measurements();
  const GraspChoice choice = choose_grasp(object, part, HandSize{m.hand_length, m.hand_breadth}, GraspTask::Any);
  if (!choice.non_prehensile && (!choice.two_hands || bimanual)) return {};
  // The choice's reason ends with why, in parentheses.
  const std::size_t open = choice.reason.rfind(" (");
  std::string why = open == std::string::npos ? choice.reason : choice.reason.substr(open + 2, choice.reason.size() - open - 3);
  if (const std::size_t said = why.rfind(" for one hand"); said != std::string::npos) why.erase(said);
  if (choice.non_prehensile) {
    if (const std::size_t colon = why.find(':'); colon != std::string::npos) why.erase(colon);
    return "'" + object.name + "' is too heavy to lift (" + why + "): it is pushed, not lifted";
  }
  return "'" + object.name + "' is " + choice.rule + " for one hand (" + why + "): take it with both hands";
}

bool palm_faces_down(const BehaviorContext& ctx, char side) {
  const Hand& hand = ctx.actor.hand(side);
  const Eigen::Isometry3d tool = ctx.actor.state->world_from_joint[hand.arm->tip] * palm_frame(*ctx.actor.body, side);
  return palm_normal(tool, side).y() < -kFacingDown;
}

GraspRecord grasp_record(BehaviorContext& ctx, const Hand& hand, ObjectId object_id, const std::string& part,
                         const GraspType& type, bool bimanual) {
  GraspRecord record;
  record.side = hand.side;
  record.object = ctx.world.object_name(object_id);
  record.part = part;
  record.type = type.name;
  record.time = ctx.time;
  const SceneObject& obj = ctx.scene.objects[object_id];
  for (const SensorContact& c : ctx.world.contacts()) {
    if (c.object != object_id || !is_hand_sensor(hand, c.sensor)) continue;
    const SensorDef& def = ctx.world.sensor(c.sensor);
    record.contacts.push_back({def.name, ctx.actor.body->segment_name(def.joint), def.finger, c, pad_contact(ctx.world, c, obj).torsion});
    if (def.finger > 0 && std::find(record.touching_fingers.begin(), record.touching_fingers.end(), def.finger) ==
                              record.touching_fingers.end())
      record.touching_fingers.push_back(def.finger);
  }
  std::sort(record.touching_fingers.begin(), record.touching_fingers.end());
  // What its quality is computed from (evaluate_grasp() runs after the
  // simulation: it costs milliseconds): the centre of the object's bounds
  // stands in for the centre of mass; the torque scale is the largest radius
  // from there.
  const Eigen::Isometry3d pose = ctx.world.object_pose(object_id);
  const Eigen::AlignedBox3d local = obj.local_bounds();
  // A two-handed grasp is judged on both hands' contacts together; each
  // digit's (and palm's) contacts share its strength.
  DigitLimits limits(ctx.actor.body->measurements().hand_length);
  for (const SensorContact& c : ctx.world.contacts()) {
    if (c.object != object_id) continue;
    const Hand* on = is_hand_sensor(hand, c.sensor) ? &hand : nullptr;
    if (!on && bimanual) {
      const Hand& other = ctx.actor.hand(hand.side == 'l' ? 'r' : 'l');
      if (is_hand_sensor(other, c.sensor)) on = &other;
    }
    if (!on) continue;
    limits.add(on->side, ctx.world.sensor(c.sensor).finger, static_cast<int>(record.wrench.size()));
    record.wrench.push_back(pad_contact(ctx.world, c, obj));
  }
  record.force_limits = limits.limits();
  record.mass = obj.mass;
  record.centre_of_mass = pose * local.center();
  record.torque_scale = obj.max_radius();
  for (int f : type.active_fingers) record.active_fingers.push_back(f);
  return record;
}

bool holds(const GraspRecord& record, const GraspType& type, bool bimanual) {
  const bool palm = std::any_of(record.contacts.begin(), record.contacts.end(), [](const GraspContact& g) { return g.finger == 0; });
  const bool thumb = std::count(record.touching_fingers.begin(), record.touching_fingers.end(), 1) > 0;
  const int fingers = static_cast<int>(record.touching_fingers.size()) - (thumb ? 1 : 0);
  // Held when the thumb or the palm opposes at least two touching fingers;
  // a pinch, when thumb and index both touch. With two hands, each presses
  // on its side and the other opposes it: the palm or two fingers on the
  // part are enough. A hook holds on two hooked fingers without the thumb
  // or the palm; a push or a press needs only its fingers (or palm) on the
  // part, and holds nothing.
  bool all_active = true;
  for (int f : type.active_fingers)
    all_active = all_active && std::count(record.touching_fingers.begin(), record.touching_fingers.end(), f) > 0;
  const bool hook = !type.palm && std::find(type.active_fingers.begin(), type.active_fingers.end(), 1) == type.active_fingers.end();
  return !type.holds ? (all_active && (!type.palm || palm))
         : bimanual ? (palm || static_cast<int>(record.touching_fingers.size()) >= 2)
         : hook ? fingers >= 2
         : type.reference == GraspReference::Pinch ? (thumb && fingers >= 1)
                                                    : ((thumb || palm) && fingers >= 2);
}

std::string would_slip(BehaviorContext& ctx, GraspRecord& record, ObjectId object_id, char side, bool bimanual) {
  const SceneObject& object = ctx.scene.objects[object_id];
  if (object.fixed || object.support) return {};
  // A two-handed grasp is judged once the other hand is on it too.
  if (bimanual && ctx.actor.hand(side == 'l' ? 'r' : 'l').held != object_id) return {};
  record.holding = check_holding(record.wrench, record.force_limits, holding_load(ctx.world, object_id, object));
  return record.holding->holds ? std::string() : describe_holding(*record.holding, record.wrench.size(), object.name);
}

void take_hold(BehaviorContext& ctx, Hand& hand, ObjectId object_id, const std::string& part, const GraspType& type) {
  const JointId wrist = ctx.actor.body->joint(std::string(1, hand.side) + "_radiocarpal");
  ctx.world.attach(object_id, ctx.actor.index, wrist, *ctx.actor.state);
  hand.held = object_id;
  hand.held_part = part;
  hand.grasp_type = type.name;
  hand.hold = ctx.actor.motor->start(std::make_unique<HoldProgram>("hold " + ctx.world.object_name(object_id),
                                                                   detail::finger_dofs(hand)),
                                     ctx.motor());
}

}  // namespace detail

void GraspBehavior::finish(BehaviorContext& ctx) {
  // Every finger has stopped: which ones touch the object?
  Hand& hand = ctx.actor.hand(p_.side);
  GraspRecord record = detail::grasp_record(ctx, hand, object_, p_.part, type_, p_.bimanual);
  record.active_fingers.clear();
  for (const auto& [f, id] : fingers_) record.active_fingers.push_back(f);
  const bool palm = std::any_of(record.contacts.begin(), record.contacts.end(), [](const GraspContact& g) { return g.finger == 0; });
  if (!detail::holds(record, type_, p_.bimanual)) {
    ctx.actor.grasps.push_back(record);
    return fail(ctx, OutcomeKind::ClosedOnNothing,
                "the hand closed with " + std::to_string(record.touching_fingers.size()) + " finger(s)" +
                    (palm ? " and the palm" : "") + " on '" + p_.object + "': not enough to hold it");
  }
  if (type_.holds) {  // pressed or pushed on: touching, not holding
    if (const std::string why = detail::would_slip(ctx, record, object_, p_.side, p_.bimanual); !why.empty()) {
      if (ctx.grasps_must_hold) {
        ctx.actor.grasps.push_back(record);
        return fail(ctx, OutcomeKind::CannotHold, why);
      }
      set_detail((detail().empty() ? "" : detail() + "; ") + why + " (lifted all the same: slip=\"report\")");
    }
    detail::take_hold(ctx, hand, object_, p_.part, type_);
  }
  ctx.actor.grasps.push_back(record);
  succeed(ctx);
}

}  // namespace prehend
