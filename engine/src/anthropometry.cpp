#include "prehend/engine/anthropometry.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "prehend/engine/error.h"

namespace prehend {
namespace {

using Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;

std::string metres(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f m", v);
  return buf;
}

void check_range(const char* what, double value, MeasurementRange range) {
  if (!std::isfinite(value)) throw InputError(std::string(what) + " is not a number");
  if (value <= 0.0) throw InputError(std::string(what) + " must be positive, got " + metres(value));
  if (value < range.min || value > range.max)
    throw InputError(std::string(what) + " " + metres(value) + " is outside the supported range " +
                     metres(range.min) + " to " + metres(range.max));
}

// Builds the joint list of one body. Positions are absolute rest positions in
// the body frame (origin on the floor between the feet); joints are stored
// with offsets relative to their parent.
class BodyBuilder {
 public:
  BodyBuilder(const Measurements& m, const BodyParameters& p) : m_(m), p_(p) {}

  double len(const char* name) const {
    const Proportion& q = p_.proportion(name);
    const double base = q.of == 'S' ? m_.stature : q.of == 'L' ? m_.hand_length : m_.hand_breadth;
    return q.value * base;
  }

  DofDef dof(const std::string& joint, const char* motion, Vector3d axis) const {
    // Range keys have no side prefix ("r_elbow" -> "elbow").
    std::string key = joint;
    if (key.size() > 2 && (key[0] == 'r' || key[0] == 'l') && key[1] == '_') key = key.substr(2);
    const RangeOfMotion& r = p_.range(key + "." + motion);
    return DofDef{motion, axis.normalized(), r.min, r.max};
  }

  // Adds a joint at absolute rest position `at`; its segment ends at `end` (absolute).
  void add(const std::string& name, const std::string& parent, const Vector3d& at, const std::string& segment,
           const Vector3d& end, double radius, std::vector<std::pair<const char*, Vector3d>> dofs) {
    JointDef j;
    j.name = name;
    j.parent = parent;
    j.offset = parent.empty() ? at : Vector3d(at - position(parent));
    j.segment = segment;
    j.segment_end = end - at;
    j.segment_radius = radius;
    for (auto& [motion, axis] : dofs) j.dofs.push_back(dof(name, motion, axis));
    positions_.emplace_back(name, at);
    def_.joints.push_back(std::move(j));
  }

  Vector3d position(const std::string& name) const {
    for (const auto& [n, at] : positions_)
      if (n == name) return at;
    throw InputError("internal: joint '" + name + "' placed before its parent");
  }

  void build_trunk_and_legs() {
    const double S = m_.stature;
    const double hip_y = len("hip_height");
    const Vector3d root(0, hip_y, 0);
    // The root's flexion tilts the pelvis and trunk forward about the line
    // through the hip centres (at the root's height); the hips flex with it
    // (a coupling below), so the legs and feet stay where they are.
    add("humanoid_root", "", root, "", root, 0.0, {{"flexion", Vector3d::UnitX()}});
    add("sacroiliac", "humanoid_root", root, "pelvis", Vector3d(0, len("lumbar_height"), 0), 0.06 * S, {});
    // Spine: +flexion bends forward (+Z), +side_bend to the left (+X), +twist turns to the left.
    const std::vector<std::pair<const char*, Vector3d>> spine{
        {"flexion", Vector3d::UnitX()}, {"side_bend", -Vector3d::UnitZ()}, {"twist", Vector3d::UnitY()}};
    add("vl1", "humanoid_root", Vector3d(0, len("lumbar_height"), 0), "l1", Vector3d(0, len("chest_height"), 0),
        0.058 * S, spine);
    add("vt6", "vl1", Vector3d(0, len("chest_height"), 0), "t6", Vector3d(0, len("neck_height"), 0), 0.065 * S, spine);
    add("vc7", "vt6", Vector3d(0, len("neck_height"), 0), "c7", Vector3d(0, len("chin_height") + 0.01 * S, 0),
        0.03 * S, {});
    add("skullbase", "vc7", Vector3d(0, len("chin_height") + 0.01 * S, 0), "skull", Vector3d(0, S, 0), 0.055 * S,
        spine);

    for (char side : {'r', 'l'}) {
      CouplingDef hinge;
      hinge.kind = CouplingKind::Proportional;
      hinge.driver = "humanoid_root.flexion";
      hinge.dependent = std::string(1, side) + "_hip.flexion";
      hinge.ratio = 1.0;
      hinge.source = "this model: a hip hinge keeps the thighs where they stand";
      def_.couplings.push_back(hinge);
    }
    for (char side : {'r', 'l'}) {
      const double sx = side == 'r' ? -1.0 : 1.0;  // the right side is at -X
      const std::string s(1, side);
      const double hx = sx * 0.5 * len("hip_joint_spacing");
      const Vector3d hip(hx, hip_y, 0), knee(hx, len("knee_height"), 0), ankle(hx, len("ankle_height"), 0);
      const Vector3d toes = ankle + Vector3d(0, -len("ankle_height"), 0.75 * len("foot_length"));
      add(s + "_hip", "sacroiliac", hip, s + "_thigh", knee, 0.045 * S,
          side_axes(side, {{"flexion", -Vector3d::UnitX()}, {"abduction", -Vector3d::UnitZ()},
                           {"rotation", Vector3d::UnitY()}}));
      add(s + "_knee", s + "_hip", knee, s + "_calf", ankle, 0.03 * S,
          side_axes(side, {{"flexion", Vector3d::UnitX()}}));
      add(s + "_talocrural", s + "_knee", ankle, s + "_talus", toes, 0.5 * len("foot_breadth"),
          side_axes(side, {{"flexion", -Vector3d::UnitX()}}));
    }
  }

  // Mirrors a right-side axis for the left side: reflect x, and negate since an
  // axis is a pseudovector, so +angle keeps its anatomical meaning on both sides.
  static std::vector<std::pair<const char*, Vector3d>> side_axes(char side,
                                                                 std::vector<std::pair<const char*, Vector3d>> axes) {
    if (side == 'l')
      for (auto& [motion, a] : axes) a = Vector3d(a.x(), -a.y(), -a.z());
    return axes;
  }
  static Vector3d side_point(char side, Vector3d v) {
    if (side == 'l') v.x() = -v.x();
    return v;
  }

  void build_arm_and_hand(char side) {
    const double S = m_.stature;
    const std::string s(1, side);
    auto P = [&](Vector3d v) { return side_point(side, v); };
    auto A = [&](std::vector<std::pair<const char*, Vector3d>> a) { return side_axes(side, std::move(a)); };

    const double shoulder_x = -(0.5 * len("shoulder_breadth") - 0.01 * S);
    const Vector3d sc = P(Vector3d(-0.012 * S, len("shoulder_height") - 0.006 * S, len("sternum_forward")));
    const Vector3d shoulder = P(Vector3d(shoulder_x, len("shoulder_height"), 0));
    const Vector3d elbow = shoulder - Vector3d(0, len("upper_arm_length"), 0);
    const Vector3d wrist = elbow - Vector3d(0, len("forearm_length"), 0);

    add(s + "_sternoclavicular", "vt6", sc, s + "_clavicle", shoulder, 0.012 * S,
        A({{"elevation", -Vector3d::UnitZ()}, {"protraction", Vector3d::UnitY()}}));
    add(s + "_shoulder", s + "_sternoclavicular", shoulder, s + "_upperarm", elbow, 0.022 * S,
        A({{"flexion", -Vector3d::UnitX()}, {"abduction", -Vector3d::UnitZ()}, {"rotation", Vector3d::UnitY()}}));
    add(s + "_elbow", s + "_shoulder", elbow, s + "_forearm", wrist, 0.015 * S, A({{"flexion", -Vector3d::UnitX()}}));

    // Hand frame at rest (right hand): fingers point -Y, the palm faces +X
    // (towards the thigh), the thumb side is +Z.
    const double c = len("carpal_length");
    const char* names[] = {"", "thumb", "index", "middle", "ring", "little"};
    auto key = [&](int f, const char* what) { return std::string(names[f]) + "_" + what; };
    auto mcp_at = [&](int f) -> Vector3d {
      return wrist + P(Vector3d(0, -(c + len(key(f, "metacarpal").c_str())), len(key(f, "mcp_across").c_str())));
    };
    add(s + "_radiocarpal", s + "_elbow", wrist, s + "_carpal", mcp_at(3), 0.5 * len("palm_thickness"),
        A({{"twist", Vector3d::UnitY()}, {"flexion", Vector3d::UnitZ()}, {"deviation", -Vector3d::UnitX()}}));

    const double r = len("finger_radius");
    for (int f = 2; f <= 5; ++f) {
      const std::string n = std::to_string(f);
      const Vector3d mcp = mcp_at(f);
      const Vector3d pip = mcp - Vector3d(0, len(key(f, "proximal").c_str()), 0);
      const Vector3d dip = pip - Vector3d(0, len(key(f, "middle").c_str()), 0);
      const Vector3d tip = dip - Vector3d(0, len(key(f, "distal").c_str()), 0);
      // Abduction spreads away from the middle finger; the middle finger's + is radial.
      const Vector3d spread = f <= 3 ? Vector3d(-Vector3d::UnitX()) : Vector3d(Vector3d::UnitX());
      add(s + "_metacarpophalangeal_" + n, s + "_radiocarpal", mcp, s + "_carpal_proximal_phalanx_" + n, pip, r,
          A({{"flexion", Vector3d::UnitZ()}, {"abduction", spread}}));
      add(s + "_carpal_proximal_interphalangeal_" + n, s + "_metacarpophalangeal_" + n, pip,
          s + "_carpal_middle_phalanx_" + n, dip, 0.9 * r, A({{"flexion", Vector3d::UnitZ()}}));
      add(s + "_carpal_distal_interphalangeal_" + n, s + "_carpal_proximal_interphalangeal_" + n, dip,
          s + "_carpal_distal_phalanx_" + n, tip, 0.8 * r, A({{"flexion", Vector3d::UnitZ()}}));
    }

    // Thumb: the relaxed thumb points distally, radially and a little palmar.
    // CMC flexion sweeps it across the palm towards the little finger (axis
    // about the palm normal), CMC abduction lifts it off the palm. The thumb is
    // pronated against the fingers, so MCP and IP flex nearly in the plane of
    // the palm: about the same palm normal, tilted 20 deg so that flexing also
    // brings the tip palmar, towards the fingers (opposition).
    const Vector3d d = Vector3d(0.3, -0.8, 0.5).normalized();
    const Vector3d palm_normal = (Vector3d::UnitX() - Vector3d::UnitX().dot(d) * d).normalized();
    const Vector3d lift = d.cross(palm_normal);  // rotation about it moves d towards the palm normal
    const double tilt = 20.0 * kDeg;
    const Vector3d thumb_flexion = (std::cos(tilt) * palm_normal + std::sin(tilt) * lift).normalized();
    const Vector3d cmc = wrist + P(Vector3d(len("thumb_cmc_palmar"), -len("thumb_cmc_along"), len("thumb_cmc_across")));
    const Vector3d dd = P(d);
    const Vector3d mcp1 = cmc + len("thumb_metacarpal") * dd;
    const Vector3d ip1 = mcp1 + len("thumb_proximal") * dd;
    const Vector3d tip1 = ip1 + len("thumb_distal") * dd;
    add(s + "_carpometacarpal_1", s + "_radiocarpal", cmc, s + "_metacarpal_1", mcp1, r,
        A({{"flexion", palm_normal}, {"abduction", lift}}));
    add(s + "_metacarpophalangeal_1", s + "_carpometacarpal_1", mcp1, s + "_carpal_proximal_phalanx_1", ip1, 1.05 * r,
        A({{"flexion", thumb_flexion}}));
    add(s + "_carpal_interphalangeal_1", s + "_metacarpophalangeal_1", ip1, s + "_carpal_distal_phalanx_1", tip1,
        0.95 * r, A({{"flexion", thumb_flexion}}));

    // Chains and couplings of this side.
    def_.chains.push_back({s + "_arm", s + "_shoulder", s + "_radiocarpal"});
    def_.chains.push_back({s + "_thumb", s + "_carpometacarpal_1", s + "_carpal_interphalangeal_1"});
    for (int f = 2; f <= 5; ++f) {
      const std::string n = std::to_string(f);
      def_.chains.push_back({s + "_" + names[f], s + "_metacarpophalangeal_" + n, s + "_carpal_distal_interphalangeal_" + n});
      CouplingDef dip;
      dip.kind = CouplingKind::Proportional;
      dip.driver = s + "_carpal_proximal_interphalangeal_" + n + ".flexion";
      dip.dependent = s + "_carpal_distal_interphalangeal_" + n + ".flexion";
      dip.ratio = 2.0 / 3.0;
      dip.source = "paper 002 §3.3, paper 001 §3.2: DIP flexion = 2/3 PIP flexion";
      def_.couplings.push_back(dip);
      CouplingDef abd;
      abd.kind = CouplingKind::AbductionNarrowing;
      abd.driver = s + "_metacarpophalangeal_" + n + ".flexion";
      abd.dependent = s + "_metacarpophalangeal_" + n + ".abduction";
      abd.full_flexion = 90.0 * kDeg;
      abd.narrowing = 0.8;
      abd.source = "paper 001 §3.2 fig. 5: MCP abduction reduced as the fingers flex (80% at 90 deg, this model)";
      def_.couplings.push_back(abd);
    }
  }

  BodyDef finish() {
    def_.measurements = m_;
    return std::move(def_);
  }

 private:
  Measurements m_;
  const BodyParameters& p_;
  BodyDef def_;
  std::vector<std::pair<std::string, Vector3d>> positions_;
};

}  // namespace

Measurements resolve_measurements(const Measurements& requested, const BodyParameters& parameters) {
  Measurements m = requested;
  check_range("stature", m.stature, kStatureRange);
  const double length_per_stature = parameters.proportion("hand_length").value;
  const double breadth_per_stature = parameters.proportion("hand_breadth").value;
  if (m.hand_length < 0.0 || std::isnan(m.hand_length)) check_range("hand length", m.hand_length, kHandLengthRange);
  if (m.hand_breadth < 0.0 || std::isnan(m.hand_breadth))
    check_range("hand breadth", m.hand_breadth, kHandBreadthRange);
  if (m.hand_length == 0.0) m.hand_length = length_per_stature * m.stature;
  if (m.hand_breadth == 0.0) {
    m.hand_breadth = requested.hand_length > 0.0 ? m.hand_length * breadth_per_stature / length_per_stature
                                                 : breadth_per_stature * m.stature;
  }
  check_range("hand length", m.hand_length, kHandLengthRange);
  check_range("hand breadth", m.hand_breadth, kHandBreadthRange);
  const double aspect = m.hand_breadth / m.hand_length;
  if (aspect < kHandAspectRange.min || aspect > kHandAspectRange.max) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "hand breadth %.3f m over hand length %.3f m is %.2f; hands lie between %.2f and %.2f",
                  m.hand_breadth, m.hand_length, aspect, kHandAspectRange.min, kHandAspectRange.max);
    throw InputError(buf);
  }
  return m;
}

BodyDef make_body_def(const Measurements& requested, const BodyParameters& parameters) {
  BodyBuilder builder(resolve_measurements(requested, parameters), parameters);
  builder.build_trunk_and_legs();
  builder.build_arm_and_hand('r');
  builder.build_arm_and_hand('l');
  return builder.finish();
}

Body make_body(const Measurements& requested, const BodyParameters& parameters) {
  return Body::build(make_body_def(requested, parameters));
}

std::vector<std::string> finger_chain_names(char side) {
  const std::string s(1, side);
  return {s + "_thumb", s + "_index", s + "_middle", s + "_ring", s + "_little"};
}

std::vector<DofId> trunk_flexion_dofs(const Body& body, bool with_hinge) {
  std::vector<DofId> dofs{body.dof("vl1.flexion"), body.dof("vt6.flexion")};
  if (std::optional<DofId> hinge = body.find_dof("humanoid_root.flexion"); hinge && with_hinge) dofs.push_back(*hinge);
  return dofs;
}

Measurements measurements_for_hand_length(double hand_length) {
  Measurements m;
  m.hand_length = hand_length;
  m.stature = hand_length / kReferenceHandLength * kReferenceStature;
  m.hand_breadth = hand_length / kReferenceHandLength * kReferenceHandBreadth;
  return m;
}

int finger_number(std::string_view name) {
  static constexpr std::string_view kNames[] = {"thumb", "index", "middle", "ring", "little"};
  static constexpr std::string_view kNumbers[] = {"1", "2", "3", "4", "5"};
  for (int i = 0; i < 5; ++i)
    if (name == kNames[i] || name == kNumbers[i]) return i + 1;
  return 0;
}

}  // namespace prehend
