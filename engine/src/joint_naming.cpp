#include "prehend/engine/joint_naming.h"

#include <array>

#include "prehend/engine/error.h"

namespace prehend {
namespace {

struct Names {
  std::string_view hanim, short_name, rig;
};

// Side-free names; "r_"/"l_" (short) and "Right"/"Left" (rig) are added.
constexpr std::array<Names, 23> kSided = {{
    {"hip", "hip", "UpLeg"},
    {"knee", "knee", "Leg"},
    {"talocrural", "ankle", "Foot"},
    {"sternoclavicular", "sternoclavicular", "Shoulder"},
    {"shoulder", "shoulder", "Arm"},
    {"elbow", "elbow", "ForeArm"},
    {"forearm_twist", "forearm_twist", "ForeArmTwist"},
    {"radiocarpal", "wrist", "Hand"},
    {"carpometacarpal_1", "thumb1", "HandThumb1"},
    {"metacarpophalangeal_1", "thumb2", "HandThumb2"},
    {"carpal_interphalangeal_1", "thumb3", "HandThumb3"},
    {"metacarpophalangeal_2", "index1", "HandIndex1"},
    {"carpal_proximal_interphalangeal_2", "index2", "HandIndex2"},
    {"carpal_distal_interphalangeal_2", "index3", "HandIndex3"},
    {"metacarpophalangeal_3", "middle1", "HandMiddle1"},
    {"carpal_proximal_interphalangeal_3", "middle2", "HandMiddle2"},
    {"carpal_distal_interphalangeal_3", "middle3", "HandMiddle3"},
    {"metacarpophalangeal_4", "ring1", "HandRing1"},
    {"carpal_proximal_interphalangeal_4", "ring2", "HandRing2"},
    {"carpal_distal_interphalangeal_4", "ring3", "HandRing3"},
    {"metacarpophalangeal_5", "pinky1", "HandPinky1"},
    {"carpal_proximal_interphalangeal_5", "pinky2", "HandPinky2"},
    {"carpal_distal_interphalangeal_5", "pinky3", "HandPinky3"},
}};

constexpr std::array<Names, 6> kCentral = {{
    {"humanoid_root", "HumanoidRoot", "Hips"},
    {"sacroiliac", "sacroiliac", "Pelvis"},
    {"vl1", "vl1", "Spine"},
    {"vt6", "vt6", "Spine1"},
    {"vc7", "vc7", "Neck"},
    {"skullbase", "skullbase", "Head"},
}};

}  // namespace

JointNaming parse_joint_naming(std::string_view name) {
  if (name == "hanim") return JointNaming::HAnim;
  if (name == "hanim-short") return JointNaming::HAnimShort;
  if (name == "rig") return JointNaming::Rig;
  throw InputError("unknown joint naming '" + std::string(name) + "' (known: hanim, hanim-short, rig)");
}

std::vector<std::string> joint_naming_names() { return {"hanim", "hanim-short", "rig"}; }

std::string export_joint_name(std::string_view name, JointNaming naming) {
  if (naming == JointNaming::HAnim) return std::string(name);
  for (const Names& n : kCentral)
    if (n.hanim == name) return std::string(naming == JointNaming::Rig ? n.rig : n.short_name);
  if (name.size() > 2 && (name[0] == 'r' || name[0] == 'l') && name[1] == '_') {
    const std::string_view rest = name.substr(2);
    for (const Names& n : kSided)
      if (n.hanim == rest) {
        if (naming == JointNaming::Rig) return std::string(name[0] == 'r' ? "Right" : "Left") + std::string(n.rig);
        return std::string(name.substr(0, 2)) + std::string(n.short_name);
      }
  }
  return std::string(name);
}

}  // namespace prehend
