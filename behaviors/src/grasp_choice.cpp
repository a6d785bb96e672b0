// Automatic grasp choice. Paper 001's Table 2 (Cutkosky & Howe's taxonomy
// mapped onto the primitives) did not survive in our copy; its prose does:
// a pinch when the part is too small for more than two fingers, two hands
// when it is too large for one, the mass against a user threshold, sizes
// against this hand's. The rules below follow that prose and Cutkosky's tree
// (power or precision, then the shape: prismatic or circular, then the size),
// first match wins, and every rule says why it matched.

#include "prehend/behaviors/grasp_choice.h"

#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "prehend/engine/error.h"
#include "prehend/engine/text_format.h"

namespace prehend {
namespace {

struct Threshold {
  const char* name;
  double GraspChoiceConfig::*field;
};

constexpr std::array<Threshold, 15> kThresholds{{
    {"power-mass", &GraspChoiceConfig::power_mass},
    {"two-hands-mass", &GraspChoiceConfig::two_hands_mass},
    {"fixed-mass", &GraspChoiceConfig::fixed_mass},
    {"pinch-max-length", &GraspChoiceConfig::pinch_max_length},
    {"thin-max-diameter", &GraspChoiceConfig::thin_max_diameter},
    {"flat-max-thickness", &GraspChoiceConfig::flat_max_thickness},
    {"small-wrap-max-diameter", &GraspChoiceConfig::small_wrap_max_diameter},
    {"large-wrap-min-diameter", &GraspChoiceConfig::large_wrap_min_diameter},
    {"disk-max-height", &GraspChoiceConfig::disk_max_height},
    {"tripod-max-diameter", &GraspChoiceConfig::tripod_max_diameter},
    {"precision-sphere-max-diameter", &GraspChoiceConfig::precision_sphere_max_diameter},
    {"one-hand-max-diameter", &GraspChoiceConfig::one_hand_max_diameter},
    {"one-hand-max-width", &GraspChoiceConfig::one_hand_max_width},
    {"button-max-size", &GraspChoiceConfig::button_max_size},
    {"hook-max-diameter", &GraspChoiceConfig::hook_max_diameter},
}};

// The part as the rules see it (m).
struct PartSize {
  std::string kind;    // cylinder, sphere, box
  double diameter = 0; // cylinder, sphere; a box: its narrowest width
  double height = 0;   // cylinder: along its axis
  double largest = 0;  // the largest extent (room along the fingers)
  double thickness = 0;  // box: the smallest extent
  std::string text;
};

PartSize measure(const Primitive& p) {
  PartSize s;
  switch (p.kind) {
    case PrimitiveKind::Sphere:
      s.kind = "sphere";
      s.diameter = s.largest = s.thickness = 2 * p.radius;
      s.text = format_text("sphere Ø %.0f mm", 1000 * s.diameter);
      break;
    case PrimitiveKind::Cylinder:
    case PrimitiveKind::Capsule:
      s.kind = "cylinder";
      s.diameter = 2 * p.radius;
      s.height = 2 * p.half_height + (p.kind == PrimitiveKind::Capsule ? 2 * p.radius : 0.0);
      s.largest = std::max(s.diameter, s.height);
      s.thickness = std::min(s.diameter, s.height);
      s.text = format_text("cylinder Ø %.0f mm, height %.0f mm", 1000 * s.diameter, 1000 * s.height);
      break;
    case PrimitiveKind::Box: {
      s.kind = "box";
      std::array<double, 3> e{2 * p.half_extents.x(), 2 * p.half_extents.y(), 2 * p.half_extents.z()};
      std::sort(e.begin(), e.end());
      s.thickness = s.diameter = e[0];
      s.largest = e[2];
      s.height = e[1];
      s.text = format_text("box %.0f × %.0f × %.0f mm", 1000 * e[0], 1000 * e[1], 1000 * e[2]);
      break;
    }
  }
  return s;
}

// Whether a box's thinnest axis is within 30° of the vertical: a thin part
// lying on something.
bool lies_flat(const SceneObject& object, const GraspPart& part) {
  const Primitive& p = part.primitive;
  if (p.kind != PrimitiveKind::Box) return false;
  int thinnest = 0;
  for (int k = 1; k < 3; ++k)
    if (p.half_extents[k] < p.half_extents[thinnest]) thinnest = k;
  const Eigen::Matrix3d r = (object.world_from_object * part.object_from_part).linear();
  return std::abs(r.col(thinnest).y()) > 0.866;
}

// A cylinder lying down: its axis within 30 deg of the horizontal.
bool lies_along(const SceneObject& object, const GraspPart& part) {
  if (part.primitive.kind != PrimitiveKind::Cylinder) return false;
  const Eigen::Matrix3d r = (object.world_from_object * part.object_from_part).linear();
  return std::abs(r.col(1).y()) < 0.5;
}

}  // namespace

GraspChoiceConfig GraspChoiceConfig::parse(const std::string& xml, const std::string& file_name) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(SourceLocation{file_name, doc.ErrorLineNum()},
                     std::string("not well-formed XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : "?"));
  const tinyxml2::XMLElement* root = doc.RootElement();
  auto fail = [&](const std::string& problem) {
    throw InputError(SourceLocation{file_name, root ? root->GetLineNum() : 0}, problem);
  };
  if (!root || std::string(root->Name()) != "grasp-choice") fail("the root element must be <grasp-choice>");
  const char* version = root->Attribute("version");
  if (!version || std::string(version) != "1") fail("<grasp-choice> needs version=\"1\"");
  GraspChoiceConfig c;
  for (const tinyxml2::XMLAttribute* a = root->FirstAttribute(); a; a = a->Next()) {
    const std::string name = a->Name();
    if (name == "version") continue;
    const auto t = std::find_if(kThresholds.begin(), kThresholds.end(), [&](const Threshold& x) { return name == x.name; });
    if (t == kThresholds.end()) {
      std::string known;
      for (const Threshold& x : kThresholds) known += (known.empty() ? "" : ", ") + std::string(x.name);
      fail("unknown threshold '" + name + "' (known: " + known + ")");
    }
    char* end = nullptr;
    const double v = std::strtod(a->Value(), &end);
    if (end == a->Value() || *end != '\0' || !(v > 0.0) || !std::isfinite(v))
      fail("threshold '" + name + "' must be a positive number, got '" + a->Value() + "'");
    c.*(t->field) = v;
  }
  return c;
}

GraspChoiceConfig GraspChoiceConfig::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0}, "cannot read the grasp choice configuration");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

GraspChoice choose_grasp(const SceneObject& object, const GraspPart& part, const HandSize& hand, GraspTask task,
                         const GraspChoiceConfig& c) {
  const PartSize s = measure(part.primitive);
  const double B = hand.breadth, L = hand.length, m = object.mass;
  const std::string given = s.text + format_text(", mass %.2f kg, hand %.0f × %.0f mm", m, 1000 * L, 1000 * B);
  GraspChoice out;
  auto decide = [&](const char* type, const char* rule, const std::string& why) {
    out.type = type;
    out.rule = rule;
    out.reason = given + " → " + type + (out.two_hands ? ", both hands" : "") + " (" + why + ")";
    return out;
  };

  // Not liftable (a support, or too heavy): press, hook or push.
  if (object.fixed || object.support || m >= c.fixed_mass) {
    out.non_prehensile = true;
    const std::string fixed = object.fixed     ? std::string("mounted")
                              : object.support ? std::string("a support")
                                               : format_text("%.1f kg ≥ %.1f kg", m, c.fixed_mass);
    if (s.largest <= c.button_max_size * B)
      return decide("button-press", "fixed, small", fixed + format_text(", largest %.2f B ≤ %.2f B", s.largest / B, c.button_max_size));
    if (s.kind == "cylinder" && s.diameter <= c.hook_max_diameter * B && s.height >= B)
      return decide("hook", "fixed, bar", fixed + format_text(", Ø %.2f B ≤ %.2f B", s.diameter / B, c.hook_max_diameter));
    return decide("platform-push", "fixed", fixed + ": it is pushed, not lifted");
  }

  // Too large (or heavy) for one hand: both, on opposite sides (paper 001 §4.1).
  const bool round = s.kind != "box";
  if (round ? s.diameter > c.one_hand_max_diameter * L : s.diameter > c.one_hand_max_width * L) {
    out.two_hands = true;
    const std::string why = round ? format_text("Ø %.2f L > %.2f L for one hand", s.diameter / L, c.one_hand_max_diameter)
                                  : format_text("narrowest width %.2f L > %.2f L for one hand", s.diameter / L, c.one_hand_max_width);
    return decide(s.kind == "sphere" ? "power-sphere" : "large-diameter-wrap", "too large", why);
  }
  if (m >= c.two_hands_mass) {
    out.two_hands = true;
    return decide(s.kind == "sphere" ? "power-sphere" : "large-diameter-wrap", "too heavy",
                  format_text("%.1f kg ≥ %.1f kg for one hand", m, c.two_hands_mass));
  }

  // Too small for more than two fingers: a pinch (paper 001 §4.2).
  if (s.largest < c.pinch_max_length * B)
    return decide("thumb-index-pinch", "too small",
                  format_text("largest extent %.2f B < %.2f B: room for two fingers only", s.largest / B, c.pinch_max_length));

  // Thin and flat (a card, a key): lying flat on something, pinched by its
  // edges from above, the fingertips meeting the table beside it; held up or
  // standing on edge, between the thumb and the index's side.
  if (s.kind == "box" && s.thickness < c.flat_max_thickness * B) {
    const std::string thin = format_text("thickness %.3f B < %.2f B", s.thickness / B, c.flat_max_thickness);
    if (lies_flat(object, part)) return decide("thumb-index-pinch", "flat, lying", thin + ", lying flat: pinched by its edges");
    return decide("lateral-pinch", "flat", thin);
  }

  const bool power = task == GraspTask::Power || (task == GraspTask::Any && m >= c.power_mass);
  const std::string by_mass = task == GraspTask::Power       ? std::string("power: the task asks for it")
                              : task == GraspTask::Precision ? std::string("precision: the task asks for it")
                              : power ? format_text("power: %.2f kg ≥ %.2f kg", m, c.power_mass)
                                      : format_text("precision: %.2f kg < %.2f kg", m, c.power_mass);

  if (s.kind == "cylinder" && s.diameter < c.thin_max_diameter * B && !power)
    return decide("thumb-index-pinch", "thin", by_mass + format_text("; Ø %.2f B < %.2f B", s.diameter / B, c.thin_max_diameter));
  // A light handle lying on the table (a marker) is picked up by the pads
  // from above, not wrapped: the fingers cannot get under it.
  if (s.kind == "cylinder" && !power && lies_along(object, part) && s.diameter <= c.small_wrap_max_diameter * B)
    return decide("thumb-2-finger", "light, lying",
                  by_mass + format_text("; Ø %.2f B ≤ %.2f B, lying: pinched from above", s.diameter / B, c.small_wrap_max_diameter));

  if (s.kind == "sphere") {
    if (power) return decide("power-sphere", "sphere", by_mass);
    if (s.diameter <= c.tripod_max_diameter * B)
      return decide("tripod", "small sphere", by_mass + format_text("; Ø %.2f B ≤ %.2f B", s.diameter / B, c.tripod_max_diameter));
    if (s.diameter <= c.precision_sphere_max_diameter * B)
      return decide("precision-sphere", "sphere", by_mass + format_text("; Ø %.2f B ≤ %.2f B", s.diameter / B,
                                                                   c.precision_sphere_max_diameter));
    return decide("power-sphere", "sphere fills the hand",
                  by_mass + format_text(", but Ø %.2f B > %.2f B fills the hand", s.diameter / B, c.precision_sphere_max_diameter));
  }

  if (s.kind == "cylinder" && s.height < c.disk_max_height * s.diameter)
    return decide(power ? "power-disk" : "precision-disk", "disk",
                  by_mass + format_text("; height %.2f × Ø < %.2f × Ø", s.height / s.diameter, c.disk_max_height));

  // Prismatic: wraps by diameter (power), thumb and fingers by length (precision).
  const double d = s.diameter / B;
  const char* across = s.kind == "box" ? "; width" : "; Ø";
  if (power) {
    if (d <= c.small_wrap_max_diameter)
      return decide("small-diameter-wrap", "power, thin", by_mass + across + format_text(" %.2f B ≤ %.2f B", d, c.small_wrap_max_diameter));
    if (d >= c.large_wrap_min_diameter)
      return decide("large-diameter-wrap", "power, thick", by_mass + across + format_text(" %.2f B ≥ %.2f B", d, c.large_wrap_min_diameter));
    return decide("medium-wrap", "power", by_mass + across + format_text(" %.2f B between %.2f and %.2f B", d, c.small_wrap_max_diameter,
                                                                      c.large_wrap_min_diameter));
  }
  if (s.kind == "cylinder" && d <= c.small_wrap_max_diameter)
    return decide("light-tool-wrap", "light handle", by_mass + format_text("; Ø %.2f B ≤ %.2f B", d, c.small_wrap_max_diameter));
  // Precision: as many fingers as fit along the part, a finger a quarter of B.
  const double along = s.kind == "cylinder" ? s.height : s.largest;
  const int fingers = std::clamp(static_cast<int>(along / (0.25 * B)), 1, 4);
  static constexpr const char* kByFingers[] = {"thumb-index-pinch", "thumb-2-finger", "thumb-3-finger", "thumb-4-finger"};
  return decide(kByFingers[fingers - 1], "precision, by length",
                by_mass + format_text("; %.0f mm along the part: room for %d finger(s)", 1000 * along, fingers));
}

}  // namespace prehend
