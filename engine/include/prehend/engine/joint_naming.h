#pragma once
// Joint names for export. Prehend's joints carry H-Anim 2.0 names
// (ISO/IEC 19774-1:2019: r_radiocarpal, r_metacarpophalangeal_2, ...).
// Exporters can rename them to the short names of H-Anim 1.1 (r_wrist,
// r_index1, ...) or to the names common game and film rigs use (the Mixamo
// convention: Hips, Spine, RightForeArm, RightHandIndex1, ...).

#include <string>
#include <string_view>
#include <vector>

namespace prehend {

enum class JointNaming { HAnim, HAnimShort, Rig };

/// "hanim" (default), "hanim-short" or "rig"; throws InputError otherwise.
JointNaming parse_joint_naming(std::string_view name);
/// The spellings parse_joint_naming() takes.
std::vector<std::string> joint_naming_names();

/// The exported name of an H-Anim 2.0 joint name (also of the skin's twist
/// helpers, "r_forearm_twist"). Names without a counterpart are kept.
std::string export_joint_name(std::string_view hanim_name, JointNaming naming);

}  // namespace prehend
