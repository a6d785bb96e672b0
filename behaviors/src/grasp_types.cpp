#include "prehend/behaviors/grasp_types.h"

#include <algorithm>
#include <numbers>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/error.h"
#include "prehend/engine/finger_ik.h"
#include "prehend/engine/kinematics.h"

namespace prehend {

const GraspType& find_grasp_type(std::string_view name) {
  for (const GraspType& g : grasp_taxonomy()) {
    if (g.name == name) return g;
    for (const std::string& a : g.aliases)
      if (a == name) return g;
  }
  std::string known;
  for (const GraspType& g : grasp_taxonomy()) known += (known.empty() ? "" : ", ") + g.name;
  throw InputError("unknown grasp type '" + std::string(name) + "' (known: " + known + ")");
}

std::vector<std::string> grasp_type_names() {
  std::vector<std::string> names;
  for (const GraspType& g : grasp_taxonomy()) names.push_back(g.name);
  return names;
}

}  // namespace prehend

namespace prehend {

BodyState hand_in_posture(const Body& body, char side, const std::vector<double>& row) {
  BodyState s(body);
  std::size_t k = 0;
  for (const std::string& n : finger_chain_names(side))
    for (DofId d : body.chain(n).dofs) s.q[d] = row.at(k++);
  body.constrain(s.q);
  forward_kinematics(body, s);
  return s;
}

HandPostures hand_postures(const Body& body, char side, const GraspType& type, int thumb_variant, double opening) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  auto table = [](const std::array<std::vector<double>, 5>& t) {
    std::vector<double> out;
    for (const auto& finger : t)
      for (double deg : finger) out.push_back(deg * kDeg);
    return out;
  };
  HandPostures p{table(type.wide), table(type.preshape), table(type.closed)};
  if (thumb_variant > 0 && thumb_variant <= static_cast<int>(type.thumb_variants.size())) {
    const GraspType::ThumbVariant& v = type.thumb_variants[thumb_variant - 1];
    for (std::size_t i = 0; i < v.wide.size(); ++i) {
      p.wide[i] = v.wide[i] * kDeg;
      p.preshape[i] = v.preshape[i] * kDeg;
      p.closed[i] = v.closed[i] * kDeg;
    }
  }
  for (std::size_t i = 0; i < p.preshape.size(); ++i) p.preshape[i] += opening * (p.wide[i] - p.preshape[i]);
  if (type.reference != GraspReference::Pinch) return p;

  // The thumb's closing path ends on what it meets (the index tip, the
  // active fingertips' centroid, the index's side) at the fingers' closed
  // posture, solved by CCD for this hand; the pre-shape opens the thumb and
  // the active fingers halfway back towards wide, so the tips converge on
  // the meeting point, which is where the reach puts the part.
  const auto names = finger_chain_names(side);
  const Chain& thumb = body.chain(names[0]);
  const Chain& index = body.chain(names[1]);
  BodyState s = hand_in_posture(body, side, p.closed);
  Eigen::Vector3d target = world_point(s, index.tip, index.tip_point);
  if (type.meets == PinchMeets::Fingertips) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (int f : type.active_fingers)
      if (f > 1) {
        const Chain& c = body.chain(names[f - 1]);
        sum += world_point(s, c.tip, c.tip_point);
        ++count;
      }
    if (count > 0) target = sum / count;
  } else if (type.meets == PinchMeets::IndexSide) {
    // The middle of the index's middle phalanx (its PIP and DIP joints).
    target = 0.5 * (s.world_from_joint[index.joints[1]].translation() + s.world_from_joint[index.joints[2]].translation());
  }
  Eigen::Vector3d meet = target;
  if (type.meets != PinchMeets::None) {
    FingerIkOptions options;
    options.tolerance = 1e-3;
    (void)solve_finger_ccd(body, thumb, s, target, options);
    meet = 0.5 * (world_point(s, thumb.tip, thumb.tip_point) + target);
    for (std::size_t i = 0; i < thumb.dofs.size(); ++i) p.closed[i] = s.q[thumb.dofs[i]];
  }
  p.pinch_point = s.world_from_joint[body.chain(std::string(1, side) + "_arm").tip].inverse() * meet;
  // Thumb (if it meets anything) and active fingers start halfway.
  std::size_t first = 0;
  for (int f = 1; f <= 5; ++f) {
    const std::size_t count = body.chain(names[f - 1]).dofs.size();
    const bool converges = std::find(type.active_fingers.begin(), type.active_fingers.end(), f) != type.active_fingers.end() &&
                           (f > 1 || type.meets != PinchMeets::None);
    if (converges)
      for (std::size_t i = first; i < first + count; ++i) p.preshape[i] = p.wide[i] + 0.5 * (p.closed[i] - p.wide[i]);
    first += count;
  }
  return p;
}

}  // namespace prehend
