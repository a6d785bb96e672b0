#include "prehend/behaviors/grasp_types.h"

#include <numbers>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/error.h"
#include "prehend/engine/finger_ik.h"
#include "prehend/engine/kinematics.h"

namespace prehend {
namespace {

const std::vector<GraspType>& types() {
  static const std::vector<GraspType> all = [] {
    std::vector<GraspType> t;
    GraspType wrap;
    wrap.name = "cylindrical";
    wrap.description = "medium wrap: palm on the part, fingers around it, thumb opposing (Cutkosky power grasp)";
    wrap.active_fingers = {1, 2, 3, 4, 5};
    wrap.palm = true;
    wrap.wide = {{{-20, -10, -10, -10}, {-20, 8, 0, 0}, {-20, 0, 0, 0}, {-20, 8, 0, 0}, {-20, 12, 0, 0}}};
    wrap.preshape = {{{-20, -10, 0, 0}, {-5, 4, 10, 7}, {-5, 0, 10, 7}, {-5, 4, 10, 7}, {-5, 6, 10, 7}}};
    wrap.closed = {{{50, 40, 40, 60}, {90, 0, 100, 67}, {90, 0, 100, 67}, {90, 0, 100, 67}, {90, 0, 100, 67}}};
    wrap.thumb_variants = {{{0, 65, 0, 0}, {0, 60, 0, 0}, {20, 65, 40, 60}},      // abducted, round the far side
                           {{-10, 30, 0, 0}, {-10, 30, 0, 0}, {45, 45, 40, 60}}};  // half way
    t.push_back(wrap);

    GraspType pinch;
    pinch.name = "pinch";
    pinch.description = "thumb-index pinch: the pads of thumb and index meet across the part (Cutkosky precision grasp)";
    pinch.active_fingers = {1, 2};
    pinch.palm = false;
    pinch.reference = GraspReference::Pinch;
    // Thumb and index: their closed rows are solved per hand (hand_postures).
    pinch.wide = {{{-10, 20, 0, 0}, {0, 0, 5, 3}, {60, 0, 80, 53}, {65, 0, 85, 57}, {70, 0, 85, 57}}};
    pinch.preshape = {{{0, 25, 5, 5}, {25, 0, 30, 20}, {60, 0, 80, 53}, {65, 0, 85, 57}, {70, 0, 85, 57}}};
    pinch.closed = {{{0, 0, 0, 0}, {50, 0, 60, 40}, {60, 0, 80, 53}, {65, 0, 85, 57}, {70, 0, 85, 57}}};
    t.push_back(pinch);
    return t;
  }();
  return all;
}

}  // namespace

const GraspType& find_grasp_type(std::string_view name) {
  for (const GraspType& g : types())
    if (g.name == name) return g;
  std::string known;
  for (const GraspType& g : types()) known += (known.empty() ? "" : ", ") + g.name;
  throw InputError("unknown grasp type '" + std::string(name) + "' (known: " + known + ")");
}

std::vector<std::string> grasp_type_names() {
  std::vector<std::string> names;
  for (const GraspType& g : types()) names.push_back(g.name);
  return names;
}

}  // namespace prehend

namespace prehend {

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

  // The thumb's closing path ends on the index tip at the index's closed
  // posture (solved by CCD for this hand); the pre-shape opens both halfway
  // back towards wide, so both tips converge on the meeting point, which is
  // where the reach puts the part.
  const auto names = finger_chain_names(side);
  const Chain& thumb = body.chain(names[0]);
  const Chain& index = body.chain(names[1]);
  BodyState s(body);
  std::size_t k = 0;
  for (const std::string& n : names)
    for (DofId d : body.chain(n).dofs) s.q[d] = p.closed[k++];
  body.constrain(s.q);
  forward_kinematics(body, s);
  FingerIkOptions options;
  options.tolerance = 1e-3;
  (void)solve_finger_ccd(body, thumb, s, world_point(s, index.tip, index.tip_point), options);
  const Eigen::Vector3d meet =
      0.5 * (world_point(s, thumb.tip, thumb.tip_point) + world_point(s, index.tip, index.tip_point));
  p.pinch_point = s.world_from_joint[body.chain(std::string(1, side) + "_arm").tip].inverse() * meet;
  for (std::size_t i = 0; i < thumb.dofs.size(); ++i) p.closed[i] = s.q[thumb.dofs[i]];
  for (std::size_t i = 0; i < thumb.dofs.size() + index.dofs.size(); ++i)
    p.preshape[i] = p.wide[i] + 0.5 * (p.closed[i] - p.wide[i]);
  return p;
}

}  // namespace prehend
