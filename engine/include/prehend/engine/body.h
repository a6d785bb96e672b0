#pragma once
// The virtual human's body model: an immutable description of the skeleton
// (H-Anim 2.0 joint names, ISO/IEC 19774-1), its rotational DOFs with limits,
// the natural couplings between finger DOFs, named kinematic chains and
// segment sizes. Per-run state (joint values, world transforms) lives in
// BodyState (kinematics.h), sized once from a Body.
//
// Two types and a builder: BodyDef is plain editable data (from the
// anthropometric generator, anthropometry.h); Body::build validates it once and
// stores flat arrays in depth-first order (parent(j) < j), so forward
// kinematics is one loop and a subtree is the contiguous range
// [j, subtree_end(j)).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "prehend/engine/measurements.h"

namespace prehend {

using JointId = int;
using DofId = int;
inline constexpr JointId kNoParent = -1;

/// One rotational degree of freedom of a joint.
struct DofDef {
  std::string motion;                               ///< "flexion", "abduction", "twist", ...
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit axis, joint frame; +angle = the named motion
  double min = 0.0;                                 ///< lower limit (rad)
  double max = 0.0;                                 ///< upper limit (rad)
};

/// One joint and the segment it moves.
struct JointDef {
  std::string name;                                   ///< H-Anim joint name, e.g. "r_elbow"
  std::string parent;                                 ///< parent joint name; empty for the root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();   ///< joint centre in the parent's frame at rest (m)
  std::string segment;                                ///< H-Anim segment name, e.g. "r_forearm"
  Eigen::Vector3d segment_end = Eigen::Vector3d::Zero();  ///< far end of the segment, joint frame (m)
  double segment_radius = 0.0;                        ///< half thickness of the segment (m)
  std::vector<DofDef> dofs;  ///< applied in order: parent_from_joint = T(offset) R(a0,q0) R(a1,q1) ...
};

/// How one DOF follows another (paper 001 §3.2, paper 002 §3.3).
enum class CouplingKind {
  /// dependent = ratio * driver (DIP flexion = 2/3 PIP flexion).
  Proportional,
  /// The dependent's limits shrink as the driver flexes:
  /// [min, max] * (1 - narrowing * clamp(driver / full_flexion, 0, 1))
  /// (MCP abduction reduced as the fingers flex together, paper 001 fig. 5).
  AbductionNarrowing,
};

struct CouplingDef {
  CouplingKind kind = CouplingKind::Proportional;
  std::string driver;          ///< full DOF name, e.g. "r_carpal_proximal_interphalangeal_2.flexion"
  std::string dependent;       ///< full DOF name
  double ratio = 0.0;          ///< Proportional only
  double full_flexion = 0.0;   ///< AbductionNarrowing: driver angle of full narrowing (rad)
  double narrowing = 0.0;      ///< AbductionNarrowing: fraction of the range removed at full flexion
  std::string source;          ///< where the rule comes from
};

/// A named serial chain: from `base` down to `tip`, each joint the parent of the next.
struct ChainDef {
  std::string name;  ///< "r_arm", "r_index", ...
  std::string base;  ///< first joint of the chain
  std::string tip;   ///< last joint; the chain's end point is its segment end
};

struct BodyDef {
  Measurements measurements;
  std::vector<JointDef> joints;
  std::vector<CouplingDef> couplings;
  std::vector<ChainDef> chains;
};

struct Coupling {
  CouplingKind kind;
  DofId driver;
  DofId dependent;
  double ratio;
  double full_flexion;
  double narrowing;
  std::string source;
};

struct Chain {
  std::string name;
  std::vector<JointId> joints;  ///< base to tip
  std::vector<DofId> dofs;      ///< all DOFs of those joints, in order
  JointId tip;
  Eigen::Vector3d tip_point;    ///< end point in the tip joint's frame (m)
};

class Body {
 public:
  /// Validates `def` and builds the body. Throws InputError naming the first
  /// problem (unknown parent, duplicate name, a limit range that excludes 0, ...).
  static Body build(const BodyDef& def);

  int joint_count() const { return static_cast<int>(joints_.size()); }
  int dof_count() const { return static_cast<int>(dofs_.size()); }

  // Joints, in depth-first order: parent(j) < j.
  const std::string& joint_name(JointId j) const { return joints_[j].name; }
  JointId parent(JointId j) const { return joints_[j].parent; }
  const Eigen::Vector3d& offset(JointId j) const { return joints_[j].offset; }
  DofId first_dof(JointId j) const { return joints_[j].first_dof; }
  int joint_dof_count(JointId j) const { return joints_[j].dof_count; }
  /// One past the last descendant of j: the subtree of j is [j, subtree_end(j)).
  JointId subtree_end(JointId j) const { return joints_[j].subtree_end; }
  bool is_ancestor_or_self(JointId ancestor, JointId j) const {
    return ancestor <= j && j < joints_[ancestor].subtree_end;
  }
  const std::string& segment_name(JointId j) const { return joints_[j].segment; }
  const Eigen::Vector3d& segment_end(JointId j) const { return joints_[j].segment_end; }
  double segment_length(JointId j) const { return joints_[j].segment_end.norm(); }
  double segment_radius(JointId j) const { return joints_[j].segment_radius; }

  // DOFs, grouped by joint in joint order.
  const std::string& dof_name(DofId d) const { return dofs_[d].name; }  ///< "<joint>.<motion>"
  const std::string& dof_motion(DofId d) const { return dofs_[d].motion; }
  JointId dof_joint(DofId d) const { return dofs_[d].joint; }
  const Eigen::Vector3d& dof_axis(DofId d) const { return dofs_[d].axis; }
  double dof_min(DofId d) const { return dofs_[d].min; }
  double dof_max(DofId d) const { return dofs_[d].max; }
  /// True when a Proportional coupling sets this DOF from another one.
  bool dof_is_dependent(DofId d) const { return dofs_[d].dependent; }

  std::optional<JointId> find_joint(std::string_view name) const;
  std::optional<DofId> find_dof(std::string_view name) const;
  const Chain* find_chain(std::string_view name) const;
  /// Like find_*, but throw InputError ("no joint 'x' in the body") when absent.
  JointId joint(std::string_view name) const;
  DofId dof(std::string_view name) const;
  const Chain& chain(std::string_view name) const;

  std::span<const Coupling> couplings() const { return couplings_; }
  std::span<const Chain> chains() const { return chains_; }
  const Measurements& measurements() const { return measurements_; }

  /// Clamp every DOF to its limits, then apply the couplings (which may narrow
  /// a range further). Idempotent. Every pose that is set goes through this.
  void constrain(Eigen::Ref<Eigen::VectorXd> q) const;
  /// d dependent / d driver at q, for folding a coupling into a Jacobian column
  /// (paper 001 §3.2): the ratio for Proportional, the slope of the narrowed
  /// bound when the abduction rests on it, else 0.
  double coupling_slope(const Coupling& c, const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Effective limits of DOF d at pose q (narrowed by couplings).
  std::pair<double, double> effective_limits(DofId d, const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Number of DOFs outside their effective limits by more than `tolerance` (rad).
  int count_limit_violations(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance = 1e-9) const;

 private:
  struct JointData {
    std::string name;
    JointId parent;
    Eigen::Vector3d offset;
    DofId first_dof;
    int dof_count;
    JointId subtree_end;
    std::string segment;
    Eigen::Vector3d segment_end;
    double segment_radius;
  };
  struct DofData {
    std::string name;
    std::string motion;
    JointId joint;
    Eigen::Vector3d axis;
    double min, max;
    bool dependent;
  };

  Measurements measurements_;
  std::vector<JointData> joints_;
  std::vector<DofData> dofs_;
  std::vector<Coupling> couplings_;
  std::vector<Chain> chains_;
  // Transparent hashing: look-ups by string_view do not build a std::string.
  struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, JointId, NameHash, std::equal_to<>> joint_index_;
  std::unordered_map<std::string, DofId, NameHash, std::equal_to<>> dof_index_;
};

}  // namespace prehend
