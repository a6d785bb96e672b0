#include "prehend/engine/grasp_holding.h"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/error.h"
#include "prehend/engine/text_format.h"

namespace prehend {

namespace {

/// Mathiowetz et al. (1985), dominant hand, the means of their age groups
/// from 20 to 59: tip pinch 17.9 lb (men) and 12.0 lb (women), 80 and 53 N;
/// grip 115.6 lb and 69.2 lb, 514 and 308 N. The means of men and women.
constexpr double kReferenceTipPinch = 66.0;
constexpr double kReferenceGrip = 410.0;

/// Coefficients below this are rounding (an edge's cos 90 deg): left out.
/// The forces are of order 1, the torques (N m per N) of order 0.01-0.1,
/// so the matrix needs no scaling.
constexpr double kNegligible = 1e-12;

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/// N: a load this large stands for "any": contacts in no force limit may
/// press without end, and a bounded LP keeps the simplex off rays.
constexpr double kAnyLoad = 1e7;

/// The contact-force LP. Columns: the contacts' edge wrenches of
/// contact_wrenches() (each with a unit normal component, so a contact's
/// normal force is the sum of its columns), then a lift w straight up.
/// Rows 1-6: the balance of forces and of torques about the centre of mass
/// (contacts' wrench - w up = the load's); then one row per force limit.
/// (A soft contact's torsion as two twist columns and a row bounding them
/// by its normal force is the same set, but measured slower: 1.26 against
/// 0.78 ms for 16 contacts.) The questions differ only in the balance's
/// right-hand side, bounds and objective, so each starts from the last
/// one's basis: after a change of the right-hand side alone, the dual
/// simplex from an optimal basis takes a few pivots.
class ContactForceLp {
 public:
  ContactForceLp(const std::vector<WrenchContact>& contacts, const Eigen::Vector3d& centre_of_mass,
                 const std::vector<ForceLimit>& limits, const Eigen::Vector3d& up)
      : lp_(glp_create_prob(), glp_delete_prob) {
    glp_prob* lp = lp_.get();
    const std::vector<std::vector<Wrench>> wrenches = contact_wrenches(contacts, centre_of_mass, 1.0);
    std::vector<int> first_column;
    int columns = 0;
    for (const std::vector<Wrench>& w : wrenches) {
      first_column.push_back(columns + 1);
      columns += static_cast<int>(w.size());
    }
    first_column.push_back(columns + 1);
    lift_ = columns + 1;
    glp_add_rows(lp, 6 + static_cast<int>(limits.size()));
    glp_add_cols(lp, lift_);
    std::vector<int> rows{0}, cols{0};
    std::vector<double> values{0.0};
    auto add = [&](int row, int col, double value) {
      if (std::abs(value) <= kNegligible) return;
      rows.push_back(row);
      cols.push_back(col);
      values.push_back(value);
    };
    for (std::size_t c = 0; c < wrenches.size(); ++c)
      for (std::size_t e = 0; e < wrenches[c].size(); ++e)
        for (int r = 0; r < 6; ++r) add(r + 1, first_column[c] + static_cast<int>(e), wrenches[c][e](r));
    for (int r = 0; r < 3; ++r) add(r + 1, lift_, -up(r));
    for (std::size_t l = 0; l < limits.size(); ++l) {
      const int row = 7 + static_cast<int>(l);
      glp_set_row_bnds(lp, row, GLP_UP, 0.0, limits[l].max_normal_force);
      for (int c : limits[l].contacts)
        for (int col = first_column[c]; col < first_column[c + 1]; ++col) add(row, col, 1.0);
    }
    for (int col = 1; col < lift_; ++col) glp_set_col_bnds(lp, col, GLP_LO, 0.0, 0.0);
    glp_load_matrix(lp, static_cast<int>(values.size()) - 1, rows.data(), cols.data(), values.data());
    glp_init_smcp(&params_);
    params_.msg_lev = GLP_MSG_OFF;
  }

  /// The largest lift w the contacts give with nothing else on the object
  /// (+infinity if it has no bound).
  double largest_lift() {
    glp_prob* lp = lp_.get();
    set_balance(Wrench::Zero());
    glp_set_col_bnds(lp, lift_, GLP_DB, 0.0, kAnyLoad);
    set_objective(0.0, 1.0, GLP_MAX);
    if (solve(GLP_PRIMAL) != GLP_OPT) return 0.0;
    const double w = glp_get_obj_val(lp);
    return w >= 0.999 * kAnyLoad ? kUnbounded : w;
  }

  /// The least sum of normal forces whose wrench is `load` (+infinity if
  /// none). The primal simplex after another objective; the dual after the
  /// same one, for a new right-hand side.
  double least_normal_force(const Wrench& load) {
    glp_prob* lp = lp_.get();
    const bool same_objective = objective_ == 1.0;
    set_balance(load);
    glp_set_col_bnds(lp, lift_, GLP_FX, 0.0, 0.0);
    set_objective(1.0, 0.0, GLP_MIN);
    return solve(same_objective ? GLP_DUALP : GLP_PRIMAL) == GLP_OPT ? glp_get_obj_val(lp) : kUnbounded;
  }

 private:
  void set_balance(const Wrench& load) {
    for (int r = 0; r < 6; ++r) glp_set_row_bnds(lp_.get(), r + 1, GLP_FX, load(r), load(r));
  }
  void set_objective(double per_edge, double per_lift, int direction) {
    glp_prob* lp = lp_.get();
    if (objective_ != per_edge)
      for (int col = 1; col < lift_; ++col) glp_set_obj_coef(lp, col, per_edge);
    objective_ = per_edge;
    glp_set_obj_coef(lp, lift_, per_lift);
    glp_set_obj_dir(lp, direction);
  }
  /// The simplex from the last basis; from a fresh one if that fails.
  int solve(int method) {
    glp_prob* lp = lp_.get();
    params_.meth = method;
    if (glp_simplex(lp, &params_) != 0) {
      glp_std_basis(lp);
      if (glp_simplex(lp, &params_) != 0) return GLP_UNDEF;
    }
    return glp_get_status(lp);
  }

  std::unique_ptr<glp_prob, decltype(&glp_delete_prob)> lp_;
  glp_smcp params_{};
  int lift_ = 0;
  double objective_ = 0.0;
};

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

WrenchContact pad_contact(const CollisionWorld& world, const SensorContact& c, const SceneObject& object) {
  constexpr double kPatchShare = 0.5;  // of the sensor's radius
  return {c.point, c.normal, object.friction, 8, soft_finger_torsion(object.friction, kPatchShare * world.sensor(c.sensor).radius)};
}

void DigitLimits::add(char side, int digit, int index) {
  const auto [it, added] = of_.try_emplace({side, digit}, limits_.size());
  if (added) limits_.push_back({{}, digit == 0 ? strength_.palm : strength_.digit});
  limits_[it->second].contacts.push_back(index);
}

HoldingLoad holding_load(const CollisionWorld& world, ObjectId id, const SceneObject& object) {
  HoldingLoad load;
  load.mass = object.mass;
  load.centre_of_mass = world.object_pose(id) * object.local_bounds().center();
  return load;
}

GripStrength grip_strength(double hand_length) {
  if (!std::isfinite(hand_length) || !(hand_length > 0.0))
    throw InputError("grip strength: the hand length must be a positive length, got " + format_text("%g", hand_length));
  const double scale = std::pow(hand_length / kReferenceHandLength, 2);
  return {kReferenceTipPinch * scale, kReferenceGrip * scale};
}

const std::vector<Eigen::Vector3d>& holding_directions() {
  static const std::vector<Eigen::Vector3d> directions = [] {
    std::vector<Eigen::Vector3d> d;
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : {1.0, -1.0}) d.push_back(sign * Eigen::Vector3d::Unit(axis));
    return d;
  }();
  return directions;
}

namespace {

void check_input(const std::vector<WrenchContact>& contacts, const std::vector<ForceLimit>& limits,
                 const HoldingLoad& load) {
  for (const WrenchContact& c : contacts)
    if (!finite(c.position) || !finite(c.normal) || c.normal.norm() == 0.0 || !std::isfinite(c.mu) || c.mu < 0.0 ||
        !std::isfinite(c.torsion) || c.torsion < 0.0)
      throw InputError("holding check: a contact has a non-finite or invalid position, normal, friction or torsion");
  // (GLPK aborts the process on a matrix entry given twice: each contact in one limit at most.)
  std::vector<bool> limited(contacts.size(), false);
  for (const ForceLimit& l : limits) {
    if (!std::isfinite(l.max_normal_force) || l.max_normal_force < 0.0)
      throw InputError("holding check: a force limit is not a finite, non-negative force");
    for (int c : l.contacts) {
      if (c < 0 || c >= static_cast<int>(contacts.size()))
        throw InputError("holding check: a force limit names contact " + std::to_string(c) + " of " +
                         std::to_string(contacts.size()));
      if (limited[static_cast<std::size_t>(c)])
        throw InputError("holding check: contact " + std::to_string(c) + " is in more than one force limit");
      limited[static_cast<std::size_t>(c)] = true;
    }
  }
  if (!std::isfinite(load.mass) || load.mass < 0.0 || !finite(load.centre_of_mass) || !finite(load.gravity) ||
      !std::isfinite(load.disturbance) || load.disturbance < 0.0)
    throw InputError("holding check: the load's mass, centre of mass, gravity or disturbance is invalid");
}

}  // namespace

bool holds_weight(const std::vector<WrenchContact>& contacts, const std::vector<ForceLimit>& limits,
                  const HoldingLoad& load) {
  check_input(contacts, limits, load);
  const double g = load.gravity.norm();
  const double weight = load.mass * g;
  if (contacts.empty() || weight <= 0.0) return false;
  const Eigen::Vector3d up = -load.gravity / g;
  ContactForceLp lp(contacts, load.centre_of_mass, limits, up);
  Wrench balance = Wrench::Zero();
  balance.head<3>() = weight * up;
  return std::isfinite(lp.least_normal_force(balance));
}

HoldingCheck check_holding(const std::vector<WrenchContact>& contacts, const std::vector<ForceLimit>& limits,
                           const HoldingLoad& load) {
  check_input(contacts, limits, load);
  HoldingCheck check;
  check.required_margin = load.disturbance;
  const double g = load.gravity.norm();
  check.weight = load.mass * g;
  if (contacts.empty() || check.weight <= 0.0) return check;
  const Eigen::Vector3d up = -load.gravity / g;

  // Torques about the centre of mass in N m: the balance is of real forces.
  ContactForceLp lp(contacts, load.centre_of_mass, limits, up);
  Wrench weight = Wrench::Zero();
  weight.head<3>() = check.weight * up;
  // The weight first: where it cannot be held, its grip LP is infeasible.
  check.grip_force = lp.least_normal_force(weight);
  check.weight_held = std::isfinite(check.grip_force);
  check.holds = check.weight_held;
  if (!check.weight_held) check.grip_force = 0.0;
  for (const Eigen::Vector3d& u : holding_directions()) {
    if (!check.holds || load.disturbance == 0.0) break;
    // A push of the disturbance's size along u on the object: the contacts give weight - push.
    Wrench pushed = weight;
    pushed.head<3>() -= load.disturbance * check.weight * u;
    if (std::isinf(lp.least_normal_force(pushed))) {
      check.holds = false;
      check.weakest = u;
    }
  }
  check.capacity = lp.largest_lift();
  // (Held, the weight is within the capacity: a lift LP that ended short of
  // it by the solver's tolerance does not say otherwise.)
  if (check.weight_held) check.capacity = std::max(check.capacity, check.weight);
  check.extra_load = check.capacity - check.weight;
  check.margin = check.extra_load / check.weight;
  return check;
}

void release_holding_solver() { glp_free_env(); }

std::string describe_holding(const HoldingCheck& check, std::size_t contacts, const std::string& object) {
  const std::string on = std::to_string(contacts) + (contacts == 1 ? " contact" : " contacts") + " on '" + object + "'";
  if (!check.weight_held)
    return "would slip: the " + on + " can hold at most " + format_text("%.3g", check.capacity) + " N of the " +
           format_text("%.3g", check.weight) + " N it weighs";
  if (!check.holds)
    return "would slip when pushed: the " + on + " hold its " + format_text("%.3g", check.weight) +
           " N but not a push of " + format_text("%.2g", check.required_margin * check.weight) + " N (" +
           format_text("%.0f", 100.0 * check.required_margin) + " % of its weight) along (" +
           format_text("%.2f, %.2f, %.2f", check.weakest.x(), check.weakest.y(), check.weakest.z()) + ")";
  const std::string held = "holds its " + format_text("%.3g", check.weight) + " N with a grip of " +
                           format_text("%.3g", check.grip_force) + " N";
  if (std::isinf(check.extra_load)) return held + ", and any more";
  return held + ", and could hold " + format_text("%.3g", check.extra_load) + " N more";
}

}  // namespace prehend
