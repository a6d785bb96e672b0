#include "prehend/engine/body.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "prehend/engine/error.h"

namespace prehend {
namespace {

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

// Multiplier applied to the dependent's range by an AbductionNarrowing coupling.
double narrowing_factor(const Coupling& c, double driver_value) {
  return 1.0 - c.narrowing * clamp01(driver_value / c.full_flexion);
}

}  // namespace

Body Body::build(const BodyDef& def) {
  Body body;
  body.measurements_ = def.measurements;
  const int n = static_cast<int>(def.joints.size());
  if (n == 0) throw InputError("body has no joints");

  // Index the definitions by name and find the root.
  std::unordered_map<std::string, int> def_index;
  int root = -1;
  for (int i = 0; i < n; ++i) {
    const JointDef& j = def.joints[i];
    if (j.name.empty()) throw InputError("joint " + std::to_string(i) + " has no name");
    if (!def_index.emplace(j.name, i).second) throw InputError("duplicate joint name '" + j.name + "'");
    if (j.parent.empty()) {
      if (root >= 0)
        throw InputError("joints '" + def.joints[root].name + "' and '" + j.name +
                         "' both have no parent; a body has one root");
      root = i;
    }
  }
  if (root < 0) throw InputError("no root joint (every joint has a parent)");
  std::vector<std::vector<int>> children(n);
  for (int i = 0; i < n; ++i) {
    const JointDef& j = def.joints[i];
    if (j.parent.empty()) continue;
    auto it = def_index.find(j.parent);
    if (it == def_index.end())
      throw InputError("joint '" + j.name + "' has unknown parent '" + j.parent + "'");
    children[it->second].push_back(i);
  }

  // Depth-first order, children in definition order (deterministic).
  std::vector<int> order;
  order.reserve(n);
  std::function<void(int)> visit = [&](int i) {
    order.push_back(i);
    for (int c : children[i]) visit(c);
  };
  visit(root);
  if (static_cast<int>(order.size()) != n) {
    for (int i = 0; i < n; ++i)
      if (std::find(order.begin(), order.end(), i) == order.end())
        throw InputError("joint '" + def.joints[i].name + "' is not connected to the root (cycle?)");
  }

  std::vector<int> new_index(n);
  for (int k = 0; k < n; ++k) new_index[order[k]] = k;
  body.joints_.resize(n);
  for (int k = 0; k < n; ++k) {
    const JointDef& j = def.joints[order[k]];
    JointData& out = body.joints_[k];
    out.name = j.name;
    out.parent = j.parent.empty() ? kNoParent : new_index[def_index.at(j.parent)];
    out.offset = j.offset;
    out.segment = j.segment;
    out.segment_end = j.segment_end;
    out.segment_radius = j.segment_radius;
    out.subtree_end = k + 1;
    if (!(j.segment_radius >= 0.0)) throw InputError("joint '" + j.name + "' has a negative segment radius");
    out.first_dof = static_cast<DofId>(body.dofs_.size());
    out.dof_count = static_cast<int>(j.dofs.size());
    for (const DofDef& d : j.dofs) {
      const std::string name = j.name + "." + d.motion;
      if (d.motion.empty()) throw InputError("joint '" + j.name + "' has a DOF with no motion name");
      const double len = d.axis.norm();
      if (!(len > 1e-12)) throw InputError("DOF '" + name + "' has a zero axis");
      if (!(d.min <= d.max)) throw InputError("DOF '" + name + "' has min > max");
      if (d.min > 0.0 || d.max < 0.0)
        throw InputError("DOF '" + name + "' limits exclude 0, so the rest pose would violate them");
      if (!body.dof_index_.emplace(name, static_cast<DofId>(body.dofs_.size())).second)
        throw InputError("duplicate DOF '" + name + "'");
      body.dofs_.push_back({name, d.motion, k, d.axis / len, d.min, d.max, false});
    }
    body.joint_index_.emplace(j.name, k);
  }
  // Subtree ends, from the leaves up.
  for (int k = n - 1; k >= 0; --k) {
    JointData& jd = body.joints_[k];
    if (jd.parent != kNoParent)
      body.joints_[jd.parent].subtree_end = std::max(body.joints_[jd.parent].subtree_end, jd.subtree_end);
  }

  for (const CouplingDef& c : def.couplings) {
    const auto drv = body.find_dof(c.driver);
    const auto dep = body.find_dof(c.dependent);
    if (!drv) throw InputError("coupling driver '" + c.driver + "' is not a DOF of the body");
    if (!dep) throw InputError("coupling dependent '" + c.dependent + "' is not a DOF of the body");
    if (*drv == *dep) throw InputError("coupling of '" + c.driver + "' with itself");
    if (c.kind == CouplingKind::Proportional) {
      if (body.dofs_[*dep].dependent)
        throw InputError("DOF '" + c.dependent + "' is driven by two couplings");
      body.dofs_[*dep].dependent = true;
    } else if (!(c.full_flexion > 0.0) || c.narrowing < 0.0 || c.narrowing > 1.0) {
      throw InputError("abduction narrowing of '" + c.dependent + "' needs full_flexion > 0 and narrowing in [0, 1]");
    }
    body.couplings_.push_back({c.kind, *drv, *dep, c.ratio, c.full_flexion, c.narrowing, c.source});
  }
  for (const Coupling& c : body.couplings_)
    if (c.kind == CouplingKind::Proportional && body.dofs_[c.driver].dependent)
      throw InputError("coupling chain: '" + body.dofs_[c.driver].name + "' is itself dependent");

  for (const ChainDef& c : def.chains) {
    const auto base = body.find_joint(c.base);
    const auto tip = body.find_joint(c.tip);
    if (!base || !tip) throw InputError("chain '" + c.name + "' names an unknown joint");
    Chain chain{c.name, {}, {}, *tip, body.joints_[*tip].segment_end};
    for (JointId j = *tip; j != kNoParent; j = body.parent(j)) {
      chain.joints.push_back(j);
      if (j == *base) break;
    }
    if (chain.joints.back() != *base)
      throw InputError("chain '" + c.name + "': '" + c.base + "' is not an ancestor of '" + c.tip + "'");
    std::reverse(chain.joints.begin(), chain.joints.end());
    for (JointId j : chain.joints)
      for (int k = 0; k < body.joint_dof_count(j); ++k) chain.dofs.push_back(body.first_dof(j) + k);
    if (body.find_chain(c.name)) throw InputError("duplicate chain '" + c.name + "'");
    body.chains_.push_back(std::move(chain));
  }
  return body;
}

std::optional<JointId> Body::find_joint(std::string_view name) const {
  auto it = joint_index_.find(name);
  if (it == joint_index_.end()) return std::nullopt;
  return it->second;
}

std::optional<DofId> Body::find_dof(std::string_view name) const {
  auto it = dof_index_.find(name);
  if (it == dof_index_.end()) return std::nullopt;
  return it->second;
}

const Chain* Body::find_chain(std::string_view name) const {
  for (const Chain& c : chains_)
    if (c.name == name) return &c;
  return nullptr;
}

JointId Body::joint(std::string_view name) const {
  if (auto j = find_joint(name)) return *j;
  throw InputError("no joint '" + std::string(name) + "' in the body");
}

DofId Body::dof(std::string_view name) const {
  if (auto d = find_dof(name)) return *d;
  throw InputError("no DOF '" + std::string(name) + "' in the body");
}

const Chain& Body::chain(std::string_view name) const {
  if (const Chain* c = find_chain(name)) return *c;
  throw InputError("no chain '" + std::string(name) + "' in the body");
}

void Body::constrain(Eigen::Ref<Eigen::VectorXd> q) const {
  for (DofId d = 0; d < dof_count(); ++d) q[d] = std::clamp(q[d], dofs_[d].min, dofs_[d].max);
  for (const Coupling& c : couplings_) {
    const DofData& dep = dofs_[c.dependent];
    if (c.kind == CouplingKind::Proportional) {
      q[c.dependent] = std::clamp(c.ratio * q[c.driver], dep.min, dep.max);
    } else {
      const double f = narrowing_factor(c, q[c.driver]);
      q[c.dependent] = std::clamp(q[c.dependent], dep.min * f, dep.max * f);
    }
  }
}

double Body::coupling_slope(const Coupling& c, const Eigen::Ref<const Eigen::VectorXd>& q) const {
  const DofData& dep = dofs_[c.dependent];
  if (c.kind == CouplingKind::Proportional) {
    const double v = c.ratio * q[c.driver];
    return (v > dep.min && v < dep.max) ? c.ratio : 0.0;
  }
  const double x = q[c.driver] / c.full_flexion;
  if (x <= 0.0 || x >= 1.0) return 0.0;
  const double f = narrowing_factor(c, q[c.driver]);
  const double df = -c.narrowing / c.full_flexion;
  constexpr double kOnBound = 1e-12;
  if (dep.max > 0.0 && q[c.dependent] >= dep.max * f - kOnBound) return dep.max * df;
  if (dep.min < 0.0 && q[c.dependent] <= dep.min * f + kOnBound) return dep.min * df;
  return 0.0;
}

std::pair<double, double> Body::effective_limits(DofId d, const Eigen::Ref<const Eigen::VectorXd>& q) const {
  double lo = dofs_[d].min, hi = dofs_[d].max;
  for (const Coupling& c : couplings_) {
    if (c.dependent != d || c.kind != CouplingKind::AbductionNarrowing) continue;
    const double f = narrowing_factor(c, q[c.driver]);
    lo *= f;
    hi *= f;
  }
  return {lo, hi};
}

int Body::count_limit_violations(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance) const {
  int count = 0;
  for (DofId d = 0; d < dof_count(); ++d) {
    const auto [lo, hi] = effective_limits(d, q);
    if (q[d] < lo - tolerance || q[d] > hi + tolerance) ++count;
  }
  return count;
}

}  // namespace prehend
