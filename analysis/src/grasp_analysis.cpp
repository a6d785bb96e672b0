#include "prehend/analysis/grasp_analysis.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "prehend/analysis/glove_mapping.h"
#include "prehend/analysis/synthesis.h"
#include "prehend/behaviors/dichotomy.h"
#include "prehend/behaviors/grasp_choice.h"
#include "prehend/behaviors/grasp_types.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/engine/collision_world.h"
#include "prehend/engine/hand_sensors.h"
#include "prehend/engine/kinematics.h"
#include "prehend/engine/text_format.h"

namespace prehend {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr char kSide = 'r';  // the glove is a right-hand glove

std::string finger_list(const std::vector<int>& fingers) {
  std::string s;
  for (int f : fingers) {
    if (!s.empty()) s += ' ';
    s += std::to_string(f);
  }
  return s;
}

// How sure a decision at a threshold is: 0.5 at the threshold, 1 once the
// feature is `scale` or more beyond it.
double margin_confidence(double value, double threshold, double scale) {
  return std::clamp(0.5 + std::abs(value - threshold) / (2.0 * scale), 0.5, 1.0);
}

// The virtual hand in the scene: one body, its pose, and its sensors twice:
// as they are (for penetration) and grown by the touch margin (for touch).
struct Replay {
  Body body;
  BodyState state;
  CollisionWorld world;
  HandDofs dofs;
  JointId wrist;
  ObjectId object;
  std::vector<SensorDef> layout;
  SensorId first_true = 0, first_touch = 0;
  Eigen::Isometry3d body_from_wrist = Eigen::Isometry3d::Identity();

  Replay(const Measurements& m, const Scene& scene, std::string_view object_name, double margin)
      : body(make_body(m)), state(body), world(scene), dofs(hand_dofs(body, kSide)), wrist(body.joint("r_radiocarpal")) {
    object = world.object_id(object_name);
    layout = hand_sensor_layout(body, kSide);
    std::vector<SensorDef> grown = layout;
    for (SensorDef& s : grown) s.radius += margin;
    first_true = world.add_sensors(0, layout);
    first_touch = world.add_sensors(1, grown);
    // The arm stays at rest and the wrist DOFs at zero: the tracker gives the
    // hand's wrist frame directly, wrist flexion and abduction included.
    state.q.setZero();
    forward_kinematics(body, state);
    body_from_wrist = state.world_from_joint[wrist];
  }

  void pose(const Eigen::Isometry3d& world_from_wrist) {
    state.q[dofs.wrist_flexion] = 0.0;
    state.q[dofs.wrist_deviation] = 0.0;
    state.world_from_body = world_from_wrist * body_from_wrist.inverse();
    forward_kinematics(body, state);
    world.update_human(0, state);
    world.update_human(1, state);
  }
  // Bit 0 the palm, bit f finger f: who touches the object.
  int touch_mask() {
    world.detect();
    int mask = 0;
    for (const SensorContact& c : world.contacts())
      if (c.object == object && world.sensor_human(c.sensor) == 1) mask |= 1 << world.sensor(c.sensor).finger;
    return mask;
  }
  // Whether a true sensor of `finger` touches the object (within the
  // tolerance or deeper).
  bool touches(int finger) {
    std::vector<SensorId> ids;
    for (int i = 0; i < static_cast<int>(layout.size()); ++i)
      if (layout[i].finger == finger) ids.push_back(first_true + i);
    std::vector<SensorContact> out;
    world.query(ids, state, out);
    for (const SensorContact& c : out)
      if (c.object == object) return true;
    return false;
  }
  // Deepest penetration of the true sensors of `finger` (-1: all) into the object.
  double depth(int finger, Eigen::Vector3d* normal = nullptr) {
    std::vector<SensorId> ids;
    for (int i = 0; i < static_cast<int>(layout.size()); ++i)
      if (finger < 0 || layout[i].finger == finger) ids.push_back(first_true + i);
    std::vector<SensorContact> out;
    world.query(ids, state, out);
    double deepest = 0.0;
    for (const SensorContact& c : out)
      if (c.object == object && c.depth > deepest) {
        deepest = c.depth;
        if (normal) *normal = c.normal;
      }
    return deepest;
  }
};

Eigen::Isometry3d mean_pose(const std::vector<GloveSample>& samples, std::size_t from, std::size_t to) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector4d q = Eigen::Vector4d::Zero();
  const Eigen::Quaterniond first(samples[from].world_from_wrist.rotation());
  for (std::size_t k = from; k <= to; ++k) {
    p += samples[k].world_from_wrist.translation();
    Eigen::Quaterniond r(samples[k].world_from_wrist.rotation());
    if (r.dot(first) < 0) r.coeffs() = -r.coeffs();  // the same hemisphere
    q += r.coeffs();
  }
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.normalized()).toRotationMatrix();
  out.translation() = p / static_cast<double>(to - from + 1);
  return out;
}

}  // namespace

GraspAnalysis analyze_glove_recording(const GloveRecording& rec, const GloveCalibration& calibration, const Scene& scene,
                                      std::string_view object_name, const AnalysisOptions& o) {
  GraspAnalysis a;
  a.file = rec.file;
  a.object = std::string(object_name);
  const SceneObject* scene_object = scene.find_object(object_name);
  if (!scene_object) throw InputError(SourceLocation{scene.file, 0}, "no object '" + a.object + "' in the scene");
  const Measurements m = measurements_for_hand_length(rec.hand_length > 0 ? rec.hand_length : 0.189);
  Replay replay(m, scene, object_name, o.touch_margin);
  a.hand_length = m.hand_length;
  a.hand_breadth = m.hand_breadth;
  if (rec.samples.empty()) throw InputError(SourceLocation{rec.file, 0}, "the recording has no samples");

  // 1. Replay every sample; who touches the object (paper 000 §4.1: the hand
  // model's sensors give touch information per segment).
  // The glove's sensors are noisy (a CyberGlove resolves about half a
  // degree): each sample's angles and tracker position are the mean over the
  // samples within 2 of it before the contacts are looked at.
  const std::size_t count = rec.samples.size();
  std::vector<std::array<double, kGloveSensorCount>> angles(count);
  for (std::size_t k = 0; k < count; ++k) angles[k] = calibrated_angles(calibration, rec.samples[k].raw);
  std::vector<int> masks(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t from = k < 2 ? 0 : k - 2, to = std::min(count - 1, k + 2);
    std::array<double, kGloveSensorCount> smooth{};
    for (std::size_t i = from; i <= to; ++i)
      for (int j = 0; j < kGloveSensorCount; ++j) smooth[j] += angles[i][j] / static_cast<double>(to - from + 1);
    replay.state.q.setZero();
    glove_to_posture(replay.body, kSide, smooth, replay.state.q);
    replay.pose(mean_pose(rec.samples, from, to));
    masks[k] = replay.touch_mask();
  }
  // Contacts de-bounced: a finger counts as touching at a sample when it
  // touches at most of the 5 samples around it (a single sample's glitch
  // neither makes nor breaks a contact).
  {
    const std::vector<int> raw_masks = masks;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t from = k < 2 ? 0 : k - 2, to = std::min(count - 1, k + 2);
      int mask = 0;
      for (int bit = 0; bit <= 5; ++bit) {
        int votes = 0;
        for (std::size_t i = from; i <= to; ++i) votes += (raw_masks[i] >> bit) & 1;
        if (2 * votes > static_cast<int>(to - from + 1)) mask |= 1 << bit;
      }
      masks[k] = mask;
    }
  }
  // 2. The held moment: of the runs of samples with the same non-empty set
  // of touching fingers (and palm) that last the stable window, the one
  // with the most touching (the grasp closed, not one on the way there),
  // then the longest; failing any, the longest run for the message.
  std::size_t best_from = 0, best_to = 0;
  double best_length = -1.0;
  int best_touching = -1;
  for (std::size_t from = 0; from < masks.size();) {
    std::size_t to = from;
    while (to + 1 < masks.size() && masks[to + 1] == masks[from]) ++to;
    const double length = rec.samples[to].time - rec.samples[from].time;
    const bool stable = length + 1e-9 >= o.stable_window;
    const int touching = stable ? std::popcount(static_cast<unsigned>(masks[from])) : 0;
    if (masks[from] != 0 && (touching > best_touching || (touching == best_touching && length > best_length))) {
      best_touching = touching;
      best_length = length;
      best_from = from;
      best_to = to;
    }
    from = to + 1;
  }
  if (best_length < 0)
    throw InputError(SourceLocation{rec.file, rec.samples.front().line},
                     "no grasp of '" + a.object + "': the hand never touches it (is the tracker in the scene's frame?)");
  if (best_length + 1e-9 < o.stable_window) {
    std::string message = "no grasp of '" + a.object + "' is held: the touching fingers never stay the same for ";
    message += format_text("%.2f s", o.stable_window);
    message += " (longest " + format_text("%.2f s", best_length);
    message += " up to line " + std::to_string(rec.samples[best_to].line) + ")";
    throw InputError(SourceLocation{rec.file, rec.samples[best_from].line}, message);
  }
  a.held_from = rec.samples[best_from].time;
  a.held_to = rec.samples[best_to].time;
  a.held_first_line = rec.samples[best_from].line;
  a.held_last_line = rec.samples[best_to].line;

  // 3. The held posture: the mean over the held run (it averages the sensor
  // noise out), within the joint limits.
  std::array<double, kGloveSensorCount> mean{};
  for (std::size_t k = best_from; k <= best_to; ++k)
    for (int i = 0; i < kGloveSensorCount; ++i) mean[i] += angles[k][i] / static_cast<double>(best_to - best_from + 1);
  replay.state.q.setZero();
  a.limit_corrections = glove_to_posture(replay.body, kSide, mean, replay.state.q);
  Eigen::Isometry3d world_from_wrist = mean_pose(rec.samples, best_from, best_to);
  replay.pose(world_from_wrist);
  a.penetration_before = replay.depth(-1);

  // 4. Correction (paper 000 §4.1: "the grasp posture of the virtual hand is
  // corrected, so that no intersections of hand and object occur"): the palm
  // first, moved out along the contact normal; then each finger opened
  // (all its flexions by the same angle, found by bisection, as the finger
  // programs back off, paper 001 §4.3 dichotomy) until none of its segments is deeper
  // than the tolerance t.
  const double t = replay.world.tolerance();
  for (int step = 0; step < 3; ++step) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    const double d = replay.depth(0, &n);
    if (d <= t) break;
    world_from_wrist.translation() -= n * (d - 0.5 * t);
    replay.pose(world_from_wrist);
  }
  const std::vector<std::string> chains = finger_chain_names(kSide);
  // Moves finger f's independent flexions by `delta` (rad) from `measured`,
  // abductions as they are; limits and couplings applied.
  auto flex = [&](int f, const std::array<double, 4>& measured, double delta) {
    for (int k = 0; k < 4; ++k) {
      const DofId d = replay.dofs.finger[4 * (f - 1) + k];
      const bool flexion = replay.body.dof_motion(d) == "flexion" && !replay.body.dof_is_dependent(d);
      replay.state.q[d] = measured[k] + (flexion ? delta : 0.0);
    }
    replay.body.constrain(replay.state.q);
    update_subtree(replay.body, replay.body.chain(chains[f - 1]).joints.front(), replay.state);
  };
  auto measured_angles = [&](int f) {
    std::array<double, 4> m{};
    for (int k = 0; k < 4; ++k) m[k] = replay.state.q[replay.dofs.finger[4 * (f - 1) + k]];
    return m;
  };
  constexpr double kMaxOpening = 30.0 * kDeg, kStep = 1.0 * kDeg;
  for (int f = 1; f <= 5; ++f) {
    if (replay.depth(f) <= t) continue;
    const std::array<double, 4> measured = measured_angles(f);
    auto out = [&](double delta) {
      flex(f, measured, -delta);
      return replay.depth(f) <= t;
    };
    // Open in 1 deg steps to the first that is out, then halve the step
    // before it to 0.001 deg.
    double free = -1.0, inside = 0.0;
    for (double delta = kStep; delta <= kMaxOpening + 1e-12; delta += kStep) {
      if (out(delta)) {
        free = delta;
        break;
      }
      inside = delta;
    }
    if (free < 0.0) {  // inside however far it opens: leave it as measured
      flex(f, measured, 0.0);
      continue;
    }
    free = *nearest_clear_offset(out, inside, free, kStep / 1024);
    flex(f, measured, -free);
    a.backed_off_fingers.push_back(f);
  }
  // A finger the glove puts just short of the object is closed onto it:
  // each flexion of the finger goes up by the same amount, at most
  // kMaxClosing (the calibration's error is a few degrees of offset and a
  // few percent of gain), until its first segment touches, found by
  // bisection. Further off, it did not touch.
  constexpr double kMaxClosing = 5.0 * kDeg;
  for (int f = 1; f <= 5; ++f) {
    if (replay.touches(f)) continue;
    const std::array<double, 4> measured = measured_angles(f);
    auto touches = [&](double delta) {
      flex(f, measured, delta);
      return replay.touches(f);
    };
    const std::optional<double> closing = nearest_clear_offset(touches, 0.0, kMaxClosing, kMaxClosing / 16384);
    if (!closing) {
      flex(f, measured, 0.0);
      continue;
    }
    const double touching = *closing;
    flex(f, measured, touching);
    if (replay.depth(f) > t) flex(f, measured, 0.0);  // it would only touch by going into the object
    else a.closed_fingers.push_back(f);
  }
  replay.world.update_human(0, replay.state);
  replay.world.update_human(1, replay.state);
  a.penetration_after = replay.depth(-1);
  for (int k = 0; k < 20; ++k) {
    const DofId d = replay.dofs.finger[k];
    a.joint_angles_deg.emplace_back(replay.body.dof_name(d), replay.state.q[d] / kDeg);
  }

  // 5. Basic features: one contact per touching segment (the deepest of its
  // sensors; a fingertip and its distal segment are one segment), in the
  // wrist frame.
  replay.world.detect();
  const Eigen::Isometry3d wrist_from_world = replay.state.world_from_joint[replay.wrist].inverse();
  std::map<JointId, SegmentContact> by_segment;
  std::map<JointId, double> deepest;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const SensorContact& c : replay.world.contacts()) {
    if (c.object != replay.object || replay.world.sensor_human(c.sensor) != 1) continue;
    const SensorDef& s = replay.world.sensor(c.sensor);
    auto it = deepest.find(s.joint);
    if (it != deepest.end() && it->second >= c.depth) continue;
    deepest[s.joint] = c.depth;
    SegmentContact sc;
    sc.segment = replay.body.segment_name(s.joint);
    sc.finger = s.finger;
    if (s.finger > 0) {
      const std::vector<JointId>& joints = replay.body.chain(chains[s.finger - 1]).joints;
      sc.phalanx = static_cast<int>(std::find(joints.begin(), joints.end(), s.joint) - joints.begin()) + 1;
    }
    sc.point_hand = wrist_from_world * c.point;
    sc.normal_hand = wrist_from_world.linear() * c.normal;
    sc.gap = o.touch_margin - c.depth;
    by_segment[s.joint] = sc;
  }
  for (auto& [joint, sc] : by_segment) {
    a.contacts.push_back(sc);
    centroid += sc.point_hand;
  }
  std::sort(a.contacts.begin(), a.contacts.end(), [](const SegmentContact& x, const SegmentContact& y) {
    return std::pair(x.finger == 0 ? 6 : x.finger, x.phalanx) < std::pair(y.finger == 0 ? 6 : y.finger, y.phalanx);
  });
  if (a.contacts.empty())
    throw InputError(SourceLocation{rec.file, a.held_first_line},
                     "no grasp of '" + a.object + "': after the correction no segment touches it");
  centroid /= static_cast<double>(a.contacts.size());

  // 6. Medium-level features (paper 000 §4.2). Each finger's effective force
  // direction: the mean of its contacts' normals (into the object).
  std::array<Eigen::Vector3d, 6> push;
  push.fill(Eigen::Vector3d::Zero());
  for (const SegmentContact& c : a.contacts) push[c.finger] += c.normal_hand;
  for (int f = 0; f <= 5; ++f)
    if (push[f].norm() > 1e-12) {
      push[f].normalize();
      if (f == 0) a.palm_touching = true;
      else a.touching_fingers.push_back(f);
    }
  // Virtual fingers (Arbib et al., via paper 000 §4.2): real fingers that
  // push in unison. As Kang and Ikeuchi [KI92] choose the mapping, we take
  // the grouping of neighbouring touching fingers that maximises the grasp
  // cohesive index, here GCI = (1/N) sum over virtual fingers of |sum of
  // their fingers' unit force directions| (1 when every virtual finger's
  // fingers push exactly alike), less 0.15 per extra virtual finger so that
  // fingers are only split when they really act differently.
  const std::vector<int>& touching = a.touching_fingers;
  std::vector<std::vector<int>> best_groups;
  double best_score = -1e9, best_gci = 0.0;
  if (!touching.empty()) {
    const int cuts = static_cast<int>(touching.size()) - 1;
    for (int pattern = 0; pattern < (1 << cuts); ++pattern) {
      std::vector<std::vector<int>> groups{{touching[0]}};
      for (int i = 1; i < static_cast<int>(touching.size()); ++i) {
        if (pattern & (1 << (i - 1))) groups.emplace_back();
        groups.back().push_back(touching[i]);
      }
      double sum = 0.0;
      for (const std::vector<int>& g : groups) {
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        for (int f : g) v += push[f];
        sum += v.norm();
      }
      const double gci = sum / static_cast<double>(touching.size());
      const double score = gci - 0.15 * static_cast<double>(groups.size() - 1);
      if (score > best_score + 1e-12) {
        best_score = score;
        best_gci = gci;
        best_groups = groups;
      }
    }
  }
  a.cohesive_index = best_gci;
  if (a.palm_touching) a.virtual_fingers.push_back({"palm", {}, push[0], 1.0});
  for (const std::vector<int>& g : best_groups) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int f : g) v += push[f];
    VirtualFinger vf{finger_list(g), g, v.norm() > 1e-12 ? Eigen::Vector3d(v.normalized()) : v, v.norm() / static_cast<double>(g.size())};
    a.virtual_fingers.push_back(vf);
  }
  auto touches = [&](int f) { return std::find(touching.begin(), touching.end(), f) != touching.end(); };
  std::vector<int> fingers;  // 2..5 touching
  for (int f : touching)
    if (f >= 2) fingers.push_back(f);
  // Opposition (Iberall, paper 000 §4.2): palm, pad or side.
  a.opposition = "none";
  auto opposes = [](const Eigen::Vector3d& x, const Eigen::Vector3d& y) { return x.dot(y) < -0.3; };
  if (a.palm_touching) {
    for (std::size_t i = 1; i < a.virtual_fingers.size(); ++i)
      if (a.virtual_fingers[i].force_direction.dot(push[0]) < 0.5) a.opposition = "palm";  // not pushing along with the palm
  } else if (touches(1) && !fingers.empty()) {
    bool opposed = false;
    for (int f : fingers) opposed = opposed || opposes(push[1], push[f]);
    if (opposed) {
      // Side (paper 000 §4.2, Iberall's side opposition; the taxonomy's
      // lateral pinch meets "index-side"): the thumb against the radial side
      // of the index alone, the index pushing across the hand (+-Z of the
      // wrist frame, |z| > 0.6) and touched along its length (its middle or
      // proximal phalanx), not only at its fingertip as in a tip pinch.
      bool index_shaft = false;
      for (const SegmentContact& c : a.contacts)
        if (c.finger == 2 && c.phalanx < 3) index_shaft = true;
      a.opposition = touches(2) && index_shaft && std::abs(push[2].z()) > 0.6 && fingers.size() == 1 ? "side" : "pad";
    }
  }
  // Shape cues from the contact web. Convergence: on a ball the outer
  // fingers push towards each other across the hand (the right hand's
  // wrist frame has the thumb side at +Z); along a prism they push alike.
  if (fingers.size() >= 2) a.convergence = 0.5 * (push[fingers.back()].z() - push[fingers.front()].z());
  // The diameter of the circle through the contacts, each contact's centre
  // lying along its normal: p = c - r n, least squares in the plane across
  // the axis the normals are all most nearly perpendicular to.
  if (a.contacts.size() >= 3) {
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const SegmentContact& c : a.contacts) scatter += c.normal_hand * c.normal_hand.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
    // Normals all (nearly) parallel, as on a flat face: no circle to fit.
    const bool curved = eigen.eigenvalues()(1) > 0.01 * eigen.eigenvalues()(2);
    const Eigen::Vector3d e1 = eigen.eigenvectors().col(2), e2 = eigen.eigenvectors().col(1);
    Eigen::MatrixXd A(2 * a.contacts.size(), 3);
    Eigen::VectorXd b(2 * a.contacts.size());
    for (std::size_t i = 0; i < a.contacts.size(); ++i) {
      const SegmentContact& c = a.contacts[i];
      A.row(2 * i) << 1, 0, -c.normal_hand.dot(e1);
      A.row(2 * i + 1) << 0, 1, -c.normal_hand.dot(e2);
      b(2 * i) = c.point_hand.dot(e1);
      b(2 * i + 1) = c.point_hand.dot(e2);
    }
    const Eigen::Vector3d x = A.colPivHouseholderQr().solve(b);
    if (curved && x(2) > 0) a.fitted_diameter = 2.0 * x(2);
  }

  // Disk cues: a disk held from above has its axis along the palm normal
  // (+X); the digits on its rim push across that axis, from all round it.
  {
    std::vector<double> angles;
    double axial = 0.0;
    for (int f : touching) {
      axial += std::abs(push[f].x());
      if (std::hypot(push[f].y(), push[f].z()) > 0.2) angles.push_back(std::atan2(push[f].z(), push[f].y()));
    }
    if (!touching.empty()) a.axial_push = axial / static_cast<double>(touching.size());
    double lo = 1e9, hi = -1e9, wide = 0.0;
    for (const SegmentContact& p : a.contacts) {
      if (p.finger == 0) continue;
      lo = std::min(lo, p.point_hand.x());
      hi = std::max(hi, p.point_hand.x());
      for (const SegmentContact& q : a.contacts)
        if (q.finger != 0) wide = std::max(wide, std::hypot(p.point_hand.y() - q.point_hand.y(), p.point_hand.z() - q.point_hand.z()));
    }
    if (wide > 1e-6) a.flatness = (hi - lo) / wide;
    // The span: 360 deg less the largest gap between neighbouring directions.
    if (angles.size() >= 2) {
      std::sort(angles.begin(), angles.end());
      double gap = angles.front() + 2.0 * std::numbers::pi - angles.back();
      for (std::size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
      a.spread_deg = (2.0 * std::numbers::pi - gap) / kDeg;
    }
  }

  // 7. Concept level (paper 000 §4.3): the contact web first (who touches:
  // palm, thumb, how many fingers), refined by the medium-level features.
  const bool palm = a.palm_touching, thumb = touches(1);
  const int n = static_cast<int>(fingers.size());
  const GraspChoiceConfig thresholds;  // the same diameter thresholds as the automatic choice
  constexpr double kConverging = 0.25;
  double confidence = 1.0;
  std::string type;
  constexpr double kFlat = 0.45;  // disk against ball: the digits' contacts' depth along the palm normal / their width
  auto by_convergence = [&] { confidence = std::min(confidence, margin_confidence(a.convergence, kConverging, 0.15)); };
  auto by_flatness = [&] { confidence = std::min(confidence, margin_confidence(a.flatness, kFlat, 0.15)); };
  if (palm && !thumb && n == 0) {
    type = "platform-push";
    a.rule = "only the palm touches: a flat push";
  } else if (palm && a.opposition == "none") {
    // Nothing opposes the palm: the hand pushes, it does not clamp (§4.3:
    // prehensile or not).
    type = "platform-push";
    a.rule = "the palm and the fingers push the same way, nothing opposes them: a flat push";
  } else if (!palm && !thumb && n == 1 && touches(2)) {
    type = "button-press";
    a.rule = "only the index touches";
  } else if (!palm && !thumb && n >= 2) {
    type = "hook";
    a.rule = "fingers without thumb or palm";
  } else if (palm && thumb && n >= 2 && a.convergence > kConverging && a.flatness < kFlat) {
    // Paper 000 §4.3: circular shape, and of the circular power grasps the
    // disk: the palm on its face, thumb and fingers converging round its rim
    // within a thin layer under the palm.
    type = "power-disk";
    a.rule = "palm opposition; thumb and fingers converge (" + format_text("%.2f", a.convergence) + " > 0.25) round a rim under the palm (flatness " +
             format_text("%.2f", a.flatness) + " < 0.45, spread " + format_text("%.0f deg", a.spread_deg) + "): a disk";
    by_convergence();
    by_flatness();
  } else if (palm && n >= 2 && a.convergence > kConverging) {
    type = "power-sphere";
    a.rule = "palm opposition; the fingers converge (" + format_text("%.2f", a.convergence) + " > 0.25): a ball";
    by_convergence();
    if (thumb) by_flatness();
  } else if (palm && n >= 1 && !thumb) {
    type = "adducted-thumb-wrap";
    a.rule = "palm and fingers round a prism, the thumb off it";
  } else if (palm && n >= 1) {
    const double d = a.fitted_diameter / m.hand_breadth;
    if (n >= 2) by_convergence();
    std::string why = "palm opposition round a prism (convergence " + format_text("%.2f", a.convergence);
    why += "), diameter " + format_text("%.2f", d) + " B";
    if (d < thresholds.small_wrap_max_diameter) {
      type = "small-diameter-wrap";
      why += " < " + format_text("%.2f", thresholds.small_wrap_max_diameter) + " B";
      confidence = std::min(confidence, margin_confidence(d, thresholds.small_wrap_max_diameter, 0.15));
    } else if (d >= thresholds.large_wrap_min_diameter) {
      type = "large-diameter-wrap";
      why += " >= " + format_text("%.2f", thresholds.large_wrap_min_diameter) + " B";
      confidence = std::min(confidence, margin_confidence(d, thresholds.large_wrap_min_diameter, 0.15));
    } else {
      type = "medium-wrap";
      why += " in " + format_text("%.2f", thresholds.small_wrap_max_diameter) + " .. " + format_text("%.2f B", thresholds.large_wrap_min_diameter);
      confidence = std::min({confidence, margin_confidence(d, thresholds.small_wrap_max_diameter, 0.15),
                             margin_confidence(d, thresholds.large_wrap_min_diameter, 0.15)});
    }
    a.rule = why;
  } else if (!palm && thumb && n >= 1 && a.opposition == "side") {
    type = "lateral-pinch";
    a.rule = "side opposition: the thumb against the side of the index";
  } else if (!palm && thumb && n == 1) {
    type = "thumb-index-pinch";
    a.rule = "pad opposition of the thumb and one finger";
  } else if (!palm && thumb && n >= 3 && a.convergence > kConverging && a.flatness < kFlat) {
    type = "precision-disk";
    a.rule = "pad opposition, " + std::to_string(n + 1) + " fingers converging (" + format_text("%.2f", a.convergence) +
             " > 0.25) round a rim, their contacts in a thin layer (flatness " + format_text("%.2f", a.flatness) + " < 0.45, spread " +
             format_text("%.0f deg", a.spread_deg) + "): a disk";
    by_convergence();
    by_flatness();
  } else if (!palm && thumb && n >= 2 && a.convergence > kConverging) {
    type = n == 2 ? "tripod" : "precision-sphere";
    a.rule = "pad opposition, " + std::to_string(n + 1) + " fingers converging (" + format_text("%.2f", a.convergence) + " > 0.25): round";
    by_convergence();
    if (n >= 3) by_flatness();
  } else if (!palm && thumb && n >= 2) {
    type = n == 2 ? "thumb-2-finger" : n == 3 ? "thumb-3-finger" : "thumb-4-finger";
    a.rule = "pad opposition of the thumb and " + std::to_string(n) + " fingers along a prism (convergence " +
             format_text("%.2f", a.convergence) + " <= 0.25)";
    by_convergence();
  }
  if (type.empty()) {
    a.grasp_type = "unknown";
    a.grasp_class = "unknown";
    a.rule = "no rule matches the contact web (palm " + std::string(palm ? "yes" : "no") + ", fingers " + finger_list(touching) + ")";
    a.confidence = 0.0;
  } else {
    const GraspType& g = find_grasp_type(type);
    a.grasp_type = g.name;
    a.grasp_class = to_string(g.grasp_class);
    a.prehensile = g.grasp_class != GraspClass::NonPrehensile;
    a.confidence = confidence;
  }
  // The grasped part: the one whose primitive's surface is nearest to the
  // contacts; its name hints at the purpose (paper 000 §4.3: a knife by its
  // grip to cut, by its blade to hand it over).
  const Eigen::Vector3d centroid_world = replay.state.world_from_joint[replay.wrist] * centroid;
  double nearest = 1e9;
  for (const GraspPart& p : scene_object->parts) {
    const Eigen::Vector3d local = (scene_object->world_from_object * p.object_from_part).inverse() * centroid_world;
    const double d = std::abs(p.primitive.signed_distance(local));
    if (d < nearest) {
      nearest = d;
      a.part = p.name;
    }
  }
  if (a.part.find("blade") != std::string::npos) a.purpose = "displacement (hand-over)";
  else if (a.part.find("handle") != std::string::npos || a.part.find("grip") != std::string::npos) a.purpose = "use";
  return a;
}

std::string analysis_json(const GraspAnalysis& a) {
  using nlohmann::ordered_json;
  auto vec = [](const Eigen::Vector3d& v) { return ordered_json::array({v.x(), v.y(), v.z()}); };
  ordered_json j;
  j["format"] = "prehend-grasp-analysis";
  j["version"] = 1;
  j["recording"] = a.file;
  j["object"] = a.object;
  j["part"] = a.part;
  j["hand"] = {{"length_m", a.hand_length}, {"breadth_m", a.hand_breadth}};
  j["held"] = {{"from_s", a.held_from}, {"to_s", a.held_to}, {"first_line", a.held_first_line}, {"last_line", a.held_last_line}};
  ordered_json basic;
  ordered_json angles = ordered_json::object();
  for (const auto& [name, deg] : a.joint_angles_deg) angles[name] = deg;
  basic["joint_angles_deg"] = angles;
  basic["limit_corrections"] = a.limit_corrections;
  basic["penetration_before_m"] = a.penetration_before;
  basic["penetration_after_m"] = a.penetration_after;
  basic["backed_off_fingers"] = a.backed_off_fingers;
  basic["closed_fingers"] = a.closed_fingers;
  ordered_json contacts = ordered_json::array();
  for (const SegmentContact& c : a.contacts)
    contacts.push_back({{"segment", c.segment}, {"finger", c.finger}, {"phalanx", c.phalanx}, {"point_m", vec(c.point_hand)},
                        {"normal", vec(c.normal_hand)}, {"gap_m", c.gap}});
  basic["contacts"] = contacts;
  basic["frame"] = "the right hand's wrist frame (fingers -Y, palm +X, thumb side +Z)";
  j["basic"] = basic;
  ordered_json medium;
  medium["touching_fingers"] = a.touching_fingers;
  medium["palm"] = a.palm_touching;
  ordered_json vfs = ordered_json::array();
  for (const VirtualFinger& v : a.virtual_fingers)
    vfs.push_back({{"name", v.name}, {"fingers", v.fingers}, {"force_direction", vec(v.force_direction)}, {"cohesion", v.cohesion}});
  medium["virtual_fingers"] = vfs;
  medium["opposition"] = a.opposition;
  medium["cohesive_index"] = a.cohesive_index;
  medium["convergence"] = a.convergence;
  medium["fitted_diameter_m"] = a.fitted_diameter;
  medium["axial_push"] = a.axial_push;
  medium["spread_deg"] = a.spread_deg;
  medium["flatness"] = a.flatness;
  j["medium"] = medium;
  ordered_json concept_level;
  concept_level["type"] = a.grasp_type;
  concept_level["class"] = a.grasp_class;
  concept_level["prehensile"] = a.prehensile;
  concept_level["confidence"] = a.confidence;
  concept_level["rule"] = a.rule;
  concept_level["purpose"] = a.purpose;
  j["concept"] = concept_level;
  return j.dump(2) + "\n";
}

namespace {

// Text as an XML attribute value, and as comment text (no "--" inside).
std::string xml_attribute(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string xml_comment(std::string text) {
  for (std::size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at)) text.replace(at, 2, "- -");
  return text;
}

}  // namespace

std::string grasp_snippet_xml(const GraspAnalysis& a) {
  std::string xml = "<!-- From the analysis of " + xml_comment(a.file + ": " + a.rule) + " -->\n";
  // The glove is a right-hand glove, so the grasp is the right hand's.
  xml += "<grasp object=\"" + xml_attribute(a.object) + "\" part=\"" + xml_attribute(a.part) + "\" hand=\"right\" type=\"" +
         xml_attribute(a.grasp_type) + "\"/>\n";
  return xml;
}

}  // namespace prehend
