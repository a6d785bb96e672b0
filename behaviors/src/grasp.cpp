#include <algorithm>

#include "hand_support.h"
#include "prehend/behaviors/behaviors.h"
#include "prehend/motor/programs.h"

namespace prehend {

void GraspBehavior::on_start(BehaviorContext& ctx) {
  const SceneObject* object = ctx.scene.find_object(p_.object);
  if (!object) return fail(ctx, OutcomeKind::ClosedOnNothing, "no object '" + p_.object + "' in the scene");
  object_ = ctx.world.object_id(p_.object);
  Hand& hand = ctx.actor.hand(p_.side);
  if (hand.held) return fail(ctx, OutcomeKind::Collides, "the hand already holds '" + ctx.world.object_name(*hand.held) + "'");
  const GraspType& type = find_grasp_type(p_.type);
  type_ = type;
  const Body& body = *ctx.actor.body;
  const HandPostures postures = hand_postures(body, p_.side, type, hand.thumb_variant);
  for (int f : type.active_fingers) {
    const Chain& chain = *hand.fingers[f - 1];
    // The finger's sensors (hand_sensors.h order): three segments, then the tip.
    std::vector<std::pair<SensorId, int>> sensors;
    const SensorId first = hand.first_sensor + 4 * (f - 1);
    for (int k = 0; k < 3; ++k) sensors.emplace_back(first + k, k);
    sensors.emplace_back(first + 3, 2);
    // This finger's slice of the hand's closed posture.
    std::size_t first_dof = 0;
    for (int g = 1; g < f; ++g) first_dof += hand.fingers[g - 1]->dofs.size();
    const std::vector<double> closed(postures.closed.begin() + first_dof,
                                     postures.closed.begin() + first_dof + chain.dofs.size());
    fingers_.emplace_back(f, run(ctx, std::make_unique<CloseFingerProgram>("close " + chain.name, body, chain, closed,
                                                                           sensors, p_.duration, object_)));
  }
}

void GraspBehavior::on_update(BehaviorContext& ctx) {
  for (const auto& [f, id] : fingers_)
    if (ctx.actor.motor->program(id)->running()) return;
  // Every finger has stopped: which ones touch the object?
  Hand& hand = ctx.actor.hand(p_.side);
  GraspRecord record;
  record.side = p_.side;
  record.object = p_.object;
  record.part = p_.part;
  record.type = p_.type;
  record.time = ctx.time;
  for (const SensorContact& c : ctx.world.contacts()) {
    if (c.object != object_ || c.sensor < hand.first_sensor || c.sensor >= hand.first_sensor + 21) continue;
    const SensorDef& def = ctx.world.sensor(c.sensor);
    record.contacts.push_back({def.name, ctx.actor.body->segment_name(def.joint), def.finger, c});
    if (def.finger > 0 && std::find(record.touching_fingers.begin(), record.touching_fingers.end(), def.finger) ==
                              record.touching_fingers.end())
      record.touching_fingers.push_back(def.finger);
  }
  std::sort(record.touching_fingers.begin(), record.touching_fingers.end());
  // What its quality is computed from (evaluate_grasp() runs after the
  // simulation: it costs milliseconds): the centre of the object's bounds
  // stands in for the centre of mass; the torque scale is the largest radius
  // from there.
  {
    const SceneObject& obj = ctx.scene.objects[object_];
    const Eigen::Isometry3d pose = ctx.world.object_pose(object_);
    const Eigen::AlignedBox3d local = obj.local_bounds();
    const Eigen::Vector3d com = pose * local.center();
    double radius = 0.5 * local.sizes().norm();
    if (const auto* mesh = std::get_if<std::shared_ptr<const TriangleMesh>>(&obj.shape)) {
      radius = 0.0;
      for (const Eigen::Vector3d& v : (*mesh)->vertices) radius = std::max(radius, (v - local.center()).norm());
    } else {
      radius = std::get<Primitive>(obj.shape).max_radius();
    }
    // A two-handed grasp is judged on both hands' contacts together.
    std::vector<WrenchContact> wrench;
    for (const SensorContact& c : ctx.world.contacts()) {
      const bool mine = c.sensor >= hand.first_sensor && c.sensor < hand.first_sensor + 21;
      if (c.object == object_ && (mine || p_.bimanual)) wrench.push_back({c.point, c.normal, obj.friction, 8});
    }
    record.wrench = std::move(wrench);
    record.centre_of_mass = com;
    record.torque_scale = std::max(radius, 1e-6);
  }
  for (const auto& [f, id] : fingers_) record.active_fingers.push_back(f);
  const bool palm = std::any_of(record.contacts.begin(), record.contacts.end(), [](const GraspContact& g) { return g.finger == 0; });
  const bool thumb = std::count(record.touching_fingers.begin(), record.touching_fingers.end(), 1) > 0;
  const int fingers = static_cast<int>(record.touching_fingers.size()) - (thumb ? 1 : 0);
  // Held when the thumb or the palm opposes at least two touching fingers;
  // a pinch, when thumb and index both touch.
  // With two hands, each presses on its side and the other opposes it: the
  // palm or two fingers on the part are enough.
  const bool held = p_.bimanual ? (palm || static_cast<int>(record.touching_fingers.size()) >= 2)
                    : type_.reference == GraspReference::Pinch ? (thumb && fingers >= 1)
                                                                : ((thumb || palm) && fingers >= 2);
  if (!held) {
    ctx.actor.grasps.push_back(record);
    return fail(ctx, OutcomeKind::ClosedOnNothing,
                "the hand closed with " + std::to_string(record.touching_fingers.size()) + " finger(s)" +
                    (palm ? " and the palm" : "") + " on '" + p_.object + "': not enough to hold it");
  }
  const JointId wrist = ctx.actor.body->joint(std::string(1, p_.side) + "_radiocarpal");
  ctx.world.attach(object_, ctx.actor.index, wrist, *ctx.actor.state);
  hand.held = object_;
  hand.held_part = p_.part;
  hand.grasp_type = p_.type;
  hand.hold = ctx.actor.motor->start(std::make_unique<HoldProgram>("hold " + p_.object, detail::finger_dofs(hand)),
                                     ctx.motor());
  ctx.actor.grasps.push_back(record);
  succeed(ctx);
}

}  // namespace prehend
