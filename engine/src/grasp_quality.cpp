#include "prehend/engine/grasp_quality.h"

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullVertex.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "grasp_wrench_space.h"
#include "prehend/engine/error.h"

namespace prehend {

namespace {

using wrench_space::HullResult;

/// Force closure: the origin at least this far inside every facet (qhull's
/// offsets and the support search's distances alike).
constexpr double kInsideMargin = 1e-9;

/// The L-infinity hull with qhull (HullMethod::Qhull, and the fallback):
/// candidates per contact added, i.e. vertices so far x (edges + 1). Four
/// frictional contacts of 8 edges are 5,517 candidates (3,411 vertices, ~4 s
/// of qhull merging); five would be ~31,000 (a minute).
constexpr std::size_t kMinkowskiCandidateLimit = 10'000;

/// Live facets the support-point hull may reach for an L-infinity volume
/// (128 bytes each): four frictional contacts of 8 edges need ~370,000, five
/// more than a million.
constexpr std::size_t kLInfFacetLimit = 500'000;

/// Rank of a wrench set: of the differences from its mean for the L1 space
/// (the affine hull of the edge wrenches), of the wrenches themselves for
/// L-infinity (every contact may also push with nothing, so the space spans
/// their linear hull).
int wrench_rank(const std::vector<Wrench>& wrenches, bool about_mean) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> w(6, static_cast<Eigen::Index>(wrenches.size()));
  for (std::size_t i = 0; i < wrenches.size(); ++i) w.col(static_cast<Eigen::Index>(i)) = wrenches[i];
  if (about_mean) w.colwise() -= w.rowwise().mean();
  return static_cast<int>(Eigen::FullPivLU<Eigen::MatrixXd>(w).rank());
}

struct QhullAnswer {
  bool inside = false;
  double epsilon = 0.0;
  double volume = 0.0;
};

/// qhull's whole hull of 6-D points (option Qt: simplicial facets, coplanar
/// ones merged first, so no facet is lost to rounding; Pp: no precision
/// warnings on stderr). The volume (qh_getarea) only when asked: ~5 % more.
/// Throws QhullError for flat input.
QhullAnswer qhull_hull(std::vector<double>& coordinates, bool volume, const char* qhull_options = "Qt Pp") {
  orgQhull::Qhull hull;
  hull.runQhull("", 6, static_cast<int>(coordinates.size() / 6), coordinates.data(), qhull_options);
  QhullAnswer a;
  a.inside = true;
  double closest = std::numeric_limits<double>::infinity();
  for (const orgQhull::QhullFacet& f : hull.facetList()) {
    const double offset = f.hyperplane().offset();  // < 0 when the origin is inside
    if (!(offset < -kInsideMargin)) a.inside = false;
    closest = std::min(closest, -offset);
  }
  a.epsilon = a.inside ? closest : 0.0;
  if (volume) a.volume = hull.volume();
  return a;
}

/// The points' hull vertices, found with qhull in the linear span of the
/// points (which contains the origin, one of them): partial Minkowski sums
/// of a few contacts span only 3 or 5 dimensions, which qhull refuses in 6.
std::vector<Wrench> hull_vertices(const std::vector<Wrench>& points) {
  Eigen::MatrixXd m(6, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = points[i];
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinU);
  // A direction counts when the points spread along it by more than 1e-10
  // of their largest spread: far above rounding, far below any real width.
  const auto& spread = svd.singularValues();
  int rank = 0;
  while (rank < static_cast<int>(spread.size()) && spread(rank) > 1e-10 * spread(0)) ++rank;
  if (rank == 0) return {points.front()};
  if (static_cast<std::size_t>(rank) + 1 >= points.size()) return points;  // a simplex at most: all vertices
  const Eigen::MatrixXd basis = svd.matrixU().leftCols(rank);
  if (rank == 1) {  // a segment: its two ends
    const auto along = [&](const Wrench& a, const Wrench& b) { return basis.col(0).dot(a) < basis.col(0).dot(b); };
    return {*std::min_element(points.begin(), points.end(), along), *std::max_element(points.begin(), points.end(), along)};
  }
  std::vector<double> coordinates;
  coordinates.reserve(points.size() * static_cast<std::size_t>(rank));
  for (const Wrench& p : points) {
    const Eigen::VectorXd c = basis.transpose() * p;
    coordinates.insert(coordinates.end(), c.data(), c.data() + rank);
  }
  try {
    orgQhull::Qhull hull;
    hull.runQhull("", rank, static_cast<int>(points.size()), coordinates.data(), "Pp");  // Pp: no precision warnings on stderr
    std::vector<Wrench> out;
    for (const orgQhull::QhullVertex& v : hull.vertexList())
      out.push_back(points[static_cast<std::size_t>(v.point().id())]);
    return out;
  } catch (const orgQhull::QhullError&) {
    return points;  // flatter than qhull can handle: keep them all (the same hull, unpruned)
  }
}

/// Vertices of the L-infinity space: the sum of the contacts' sets
/// conv({0} and edges) one contact at a time, pruned to hull vertices after
/// each (the Minkowski sum of polytopes is the hull of the sums of their
/// vertices). GraspIt enumerates all (edges + 1)^contacts sums instead.
std::vector<Wrench> minkowski_vertices(const std::vector<std::vector<Wrench>>& contact_wrenches) {
  std::vector<Wrench> sum{Wrench::Zero()};
  int contact = 0;
  for (const std::vector<Wrench>& edges : contact_wrenches) {
    ++contact;
    if (edges.empty()) continue;
    if (sum.size() * (edges.size() + 1) > kMinkowskiCandidateLimit) {
      char message[320];
      std::snprintf(message, sizeof message,
                    "the L-infinity wrench space's hull with qhull needs %zu candidate points at contact %d of %zu "
                    "(more than %zu): out of reach; use the support-point method for epsilon, or the L1 space",
                    sum.size() * (edges.size() + 1), contact, contact_wrenches.size(), kMinkowskiCandidateLimit);
      throw InputError(message);
    }
    std::vector<Wrench> candidates = sum;
    for (const Wrench& s : sum)
      for (const Wrench& e : edges) candidates.push_back(s + e);
    sum = hull_vertices(candidates);
  }
  return sum;
}

GraspQuality with_qhull(const std::vector<std::vector<Wrench>>& contact_wrenches, const std::vector<Wrench>& all,
                        const GraspQualityOptions& options, GraspQuality q) {
  const std::vector<Wrench> points = options.space == WrenchSpace::L1 ? all : minkowski_vertices(contact_wrenches);
  std::vector<double> coordinates;
  coordinates.reserve(6 * points.size());
  for (const Wrench& p : points) coordinates.insert(coordinates.end(), p.data(), p.data() + 6);
  // Where the merging of near-coplanar points leaves qhull with a flat
  // "hull" of what the rank test found 6-D, once more with the input
  // joggled (option QJ: a simplicial hull, its figures off by about 1e-10).
  for (const char* qhull_options : {"Qt Pp", "QJ Pp"}) {
    try {
      const QhullAnswer a = qhull_hull(coordinates, options.volume, qhull_options);
      q.force_closure = a.inside;
      q.epsilon = a.epsilon;
      q.volume = a.volume;
      return q;
    } catch (const orgQhull::QhullError&) {
    }
  }
  return GraspQuality{false, 0.0, 0.0, q.dimension};  // qhull found it flat after all
}

GraspQuality from_search(const HullResult& r, GraspQuality q) {
  q.force_closure = r.outcome == HullResult::Outcome::OriginInside;
  q.epsilon = q.force_closure ? r.distance : 0.0;
  q.volume = r.volume;
  return q;
}

GraspQuality with_support_points(const std::vector<std::vector<Wrench>>& contact_wrenches,
                                 const std::vector<Wrench>& all, const GraspQualityOptions& options,
                                 const GraspQuality& q) {
  std::unique_ptr<const wrench_space::SupportFunction> support;
  if (options.space == WrenchSpace::L1)
    support = std::make_unique<const wrench_space::HullOfWrenches>(all);
  else
    support = std::make_unique<const wrench_space::MinkowskiSumOfContacts>(contact_wrenches);
  const wrench_space::SupportFunction& space = *support;
  wrench_space::HullSearchOptions search;
  search.inside_margin = kInsideMargin;
  if (options.space == WrenchSpace::LInf) search.max_facets = kLInfFacetLimit;
  // Where qhull takes over the whole hull for the volume, force closure and
  // epsilon still come from the nearest-facet search when it succeeds: it is
  // exact, and qhull on many near-degenerate wrenches is not (two flat palms
  // on a box, 14 soft contacts, 224 wrenches: option Qt found them flat,
  // though the search shows the origin well inside, epsilon 0.0514).
  auto volume_by_qhull = [&]() {
    GraspQuality hull = with_qhull(contact_wrenches, all, options, q);
    if (!options.volume) return hull;
    wrench_space::HullSearchOptions nearest = search;
    const HullResult e = wrench_space::nearest_facet(space, nearest);
    if (e.outcome == HullResult::Outcome::OriginInside || e.outcome == HullResult::Outcome::OriginNotInside) {
      const GraspQuality s = from_search(e, q);
      hull.force_closure = s.force_closure;
      hull.epsilon = s.epsilon;
    }
    return hull;
  };
  HullResult r = options.volume ? wrench_space::whole_hull(space, search) : wrench_space::nearest_facet(space, search);
  if (r.outcome == HullResult::Outcome::Failed) {
    // Rounding met a configuration the bookkeeping could not place: once
    // more with planes counted as supporting within 1e-10 of the wrench
    // scale instead of 1e-12 (fewer near-coplanar points to place).
    search.relative_tolerance = 1e-10;
    r = options.volume ? wrench_space::whole_hull(space, search) : wrench_space::nearest_facet(space, search);
  }
  switch (r.outcome) {
    case HullResult::Outcome::OriginInside:
    case HullResult::Outcome::OriginNotInside:
      return from_search(r, q);
    case HullResult::Outcome::Flat:
      // Flatter than 1e-9 of its size in some direction although the rank
      // test found 6 dimensions: qhull judges (L1); an L-infinity space that
      // thin has no volume or epsilon worth the name.
      if (options.space == WrenchSpace::L1) return volume_by_qhull();
      return q;
    case HullResult::Outcome::TooLarge:
      if (options.space == WrenchSpace::L1) return volume_by_qhull();  // as before: no limit
      {
        char message[320];
        if (options.volume)
          std::snprintf(message, sizeof message,
                        "the L-infinity wrench space of %zu contacts has more than %zu facets: its volume is out of "
                        "reach (about 4 frictional contacts are); ask for epsilon alone, or use the L1 space",
                        contact_wrenches.size(), kLInfFacetLimit);
        else
          std::snprintf(message, sizeof message,
                        "the L-infinity wrench space of %zu contacts needs more than %zu facets to find the one "
                        "nearest the origin (symmetric grasps have very many at that distance): out of reach; use "
                        "the L1 space",
                        contact_wrenches.size(), kLInfFacetLimit);
        throw InputError(message);
      }
    case HullResult::Outcome::Failed:
      break;
  }
  return volume_by_qhull();
}

}  // namespace

double soft_finger_torsion(double mu, double contact_radius) {
  return 3.0 * 3.14159265358979323846 / 16.0 * mu * contact_radius;
}

std::vector<Eigen::Vector3d> friction_edges(const WrenchContact& c) {
  const Eigen::Vector3d n = c.normal.normalized();
  const Eigen::Vector3d t1 = (std::abs(n.dot(Eigen::Vector3d::UnitX())) > 1.0 - 1e-9 ? n.cross(Eigen::Vector3d::UnitZ())
                                                                                     : n.cross(Eigen::Vector3d::UnitX()))
                                 .normalized();
  const Eigen::Vector3d t2 = n.cross(t1).normalized();
  std::vector<Eigen::Vector3d> out;
  const int edges = std::max(1, c.edges);
  for (int j = 0; j < edges; ++j) {
    const double theta = 2.0 * 3.14159265358979323846 * j / edges;
    out.push_back(n + c.mu * (std::cos(theta) * t1 + std::sin(theta) * t2));
  }
  if (c.mu == 0.0) out.resize(1);  // a frictionless contact pushes along its normal only
  return out;
}

std::vector<std::vector<Wrench>> contact_wrenches(const std::vector<WrenchContact>& contacts, const Eigen::Vector3d& com,
                                                  double torque_scale) {
  std::vector<std::vector<Wrench>> out;
  out.reserve(contacts.size());
  for (const WrenchContact& c : contacts) {
    std::vector<Wrench>& wrenches = out.emplace_back();
    const Eigen::Vector3d twist = c.torsion * c.normal.normalized();
    for (const Eigen::Vector3d& f : friction_edges(c)) {
      const Eigen::Vector3d moment = (c.position - com).cross(f);
      Wrench w;
      if (c.torsion <= 0.0) {
        w << f, moment / torque_scale;
        wrenches.push_back(w);
        continue;
      }
      for (double side : {1.0, -1.0}) {
        w << f, (moment + side * twist) / torque_scale;
        wrenches.push_back(w);
      }
    }
  }
  return out;
}

GraspQuality evaluate_wrench_space(const std::vector<std::vector<Wrench>>& contact_wrenches,
                                   const GraspQualityOptions& options) {
  GraspQuality q;
  std::vector<Wrench> all;
  for (const std::vector<Wrench>& edges : contact_wrenches) all.insert(all.end(), edges.begin(), edges.end());
  if (all.empty()) return q;
  q.dimension = wrench_rank(all, options.space == WrenchSpace::L1);
  if (q.dimension < 6) return q;  // flat: no 6-D hull, the origin cannot be strictly inside
  if (options.method == HullMethod::Qhull) return with_qhull(contact_wrenches, all, options, q);
  return with_support_points(contact_wrenches, all, options, q);
}

GraspQuality evaluate_grasp(const std::vector<WrenchContact>& contacts, const Eigen::Vector3d& com, double torque_scale,
                            const GraspQualityOptions& options) {
  return evaluate_wrench_space(contact_wrenches(contacts, com, torque_scale), options);
}

GraspQuality evaluate_grasp(const std::vector<WrenchContact>& contacts, const Eigen::Vector3d& com, double torque_scale) {
  return evaluate_grasp(contacts, com, torque_scale, GraspQualityOptions{});
}

}  // namespace prehend
