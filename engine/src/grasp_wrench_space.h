#pragma once
// The geometry behind grasp_quality.cpp: support functions of the two grasp
// wrench spaces and a convex hull built from support points only, either
// just far enough to know the facet nearest the origin (the epsilon quality,
// paper 002 §5) or whole (the volume).
//
// Why not qhull's whole hull for epsilon: the L1 space of 16 contacts x 8
// edges has about 13,800 facets, which qhull builds in ~60 ms; epsilon only
// needs the nearest. The search keeps an inner polytope P = conv(some
// support points of W) and repeatedly takes P's facet nearest the origin,
// with outward unit normal u and offset d. If W's support in u is on that
// facet's plane (h_W(u) <= d + tolerance), the plane supports W, so the
// Ferrari-Canny radius is at most d; P is inside W and every facet of P is at
// least d from the origin, so the radius is at least d: it is d. Otherwise
// the support point is added to P (beneath-beyond) and the search goes on,
// so only facets nearer than the answer are ever refined (the "expanding
// polytope" of collision detection, in 6-D). Run until every facet's plane
// supports W, the same construction gives all of W, and its volume.
//
// Why support functions: the L-infinity space is a Minkowski sum with up to
// 9^16 candidate points, but its support is a sum of per-contact supports.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace prehend::wrench_space {

using Wrench = Eigen::Matrix<double, 6, 1>;

/// A point of the wrench space maximising u . w, and a key naming it (the
/// wrench's index, or a hash of the edge chosen at each contact) so the
/// search can tell when it is offered a point it already has.
struct SupportPoint {
  Wrench point;
  std::uint64_t key = 0;
};

/// h_W(u) = max over w in W of u . w, with the maximiser.
class SupportFunction {
 public:
  virtual ~SupportFunction() = default;
  virtual SupportPoint support(const Wrench& direction) const = 0;
  /// An upper bound on |w| over W: the scale of the rounding tolerances.
  virtual double extent() const = 0;
};

/// L1 grasp wrench space: the convex hull of all edge wrenches (GraspIt's
/// L1GWS); its support is the best single wrench.
class HullOfWrenches final : public SupportFunction {
 public:
  explicit HullOfWrenches(const std::vector<Wrench>& wrenches);
  SupportPoint support(const Wrench& direction) const override;
  double extent() const override { return extent_; }

 private:
  Eigen::Matrix<double, 6, Eigen::Dynamic> wrenches_;
  double extent_ = 0.0;
};

/// L-infinity grasp wrench space (GraspIt's LInfGWS): the Minkowski sum over
/// contacts of conv({0} and the contact's edge wrenches), i.e. every contact
/// pushes with a normal force of at most 1, independently. The support of a
/// Minkowski sum is the sum of the supports, each contact choosing its best
/// edge or nothing: h(u) = sum_i max(0, max_j u . w_ij).
class MinkowskiSumOfContacts final : public SupportFunction {
 public:
  explicit MinkowskiSumOfContacts(const std::vector<std::vector<Wrench>>& contact_wrenches);
  SupportPoint support(const Wrench& direction) const override;
  double extent() const override { return extent_; }

 private:
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> contacts_;
  double extent_ = 0.0;
};

struct HullResult {
  enum class Outcome {
    OriginInside,     ///< distance is epsilon
    OriginNotInside,  ///< a supporting plane of W has the origin on it or outside
    Flat,             ///< no 6-D simplex of support points: W is not full-dimensional
    TooLarge,         ///< more facets (or vertices) than allowed would be needed
    Failed,           ///< the bookkeeping met a rounding problem it cannot resolve
  };
  Outcome outcome = Outcome::Failed;
  double distance = 0.0;  ///< of the nearest facet's plane from the origin
  Wrench normal = Wrench::Zero();
  double volume = 0.0;       ///< whole_hull only
  int vertices = 0;          ///< support points the polytope ended with
  std::size_t facets = 0;    ///< live facets at the end (simplices: coplanar ones are not merged)
  std::size_t facets_made = 0;  ///< facets created on the way: the work done
};

struct HullSearchOptions {
  /// Distances at or below this mean "origin not strictly inside" (the
  /// nearest-facet search stops at the first such supporting plane).
  double inside_margin = 1e-9;
  /// A plane supports W when h_W(u) <= d + relative_tolerance * extent(): the
  /// answers are within that of the exact ones.
  double relative_tolerance = 1e-12;
  /// Either search gives up (TooLarge) beyond this many live facets (128 bytes each).
  std::size_t max_facets = 1'000'000;
};

/// The facet of W nearest the origin, building only what it takes to know it.
HullResult nearest_facet(const SupportFunction& space, const HullSearchOptions& options = {});

/// All of W: the nearest facet as above, and the volume.
HullResult whole_hull(const SupportFunction& space, const HullSearchOptions& options = {});

}  // namespace prehend::wrench_space
