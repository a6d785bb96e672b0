#include "grasp_wrench_space.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <utility>

namespace prehend::wrench_space {

HullOfWrenches::HullOfWrenches(const std::vector<Wrench>& wrenches) : wrenches_(6, static_cast<Eigen::Index>(wrenches.size())) {
  for (std::size_t i = 0; i < wrenches.size(); ++i) {
    wrenches_.col(static_cast<Eigen::Index>(i)) = wrenches[i];
    extent_ = std::max(extent_, wrenches[i].norm());
  }
}

SupportPoint HullOfWrenches::support(const Wrench& direction) const {
  Eigen::Index best = 0;
  double best_dot = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < wrenches_.cols(); ++i) {
    const double dot = wrenches_.col(i).dot(direction);
    if (dot > best_dot) {
      best_dot = dot;
      best = i;
    }
  }
  return {wrenches_.col(best), static_cast<std::uint64_t>(best)};
}

MinkowskiSumOfContacts::MinkowskiSumOfContacts(const std::vector<std::vector<Wrench>>& contact_wrenches) {
  for (const std::vector<Wrench>& edges : contact_wrenches) {
    if (edges.empty()) continue;
    Eigen::Matrix<double, 6, Eigen::Dynamic> m(6, static_cast<Eigen::Index>(edges.size()));
    double longest = 0.0;
    for (std::size_t j = 0; j < edges.size(); ++j) {
      m.col(static_cast<Eigen::Index>(j)) = edges[j];
      longest = std::max(longest, edges[j].norm());
    }
    contacts_.push_back(std::move(m));
    extent_ += longest;  // |sum of one point per contact| <= sum of the longest
  }
}

SupportPoint MinkowskiSumOfContacts::support(const Wrench& direction) const {
  SupportPoint out{Wrench::Zero(), 14695981039346656037ull};  // FNV-1a of the choices
  for (const auto& edges : contacts_) {
    Eigen::Index best = -1;  // -1: this contact pushes with nothing
    double best_dot = 0.0;
    for (Eigen::Index j = 0; j < edges.cols(); ++j) {
      const double dot = edges.col(j).dot(direction);
      if (dot > best_dot) {
        best_dot = dot;
        best = j;
      }
    }
    if (best >= 0) out.point += edges.col(best);
    out.key = (out.key ^ static_cast<std::uint64_t>(best + 1)) * 1099511628211ull;
  }
  return out;
}

namespace {

constexpr int kNone = -1;
constexpr std::size_t kMaxVertices = 0xFFFF;  ///< vertex ids are 16-bit (ridge keys pack four)

/// Orthonormalises vector against the first count columns of basis (twice:
/// one classical Gram-Schmidt pass loses orthogonality to rounding when the
/// vector is nearly in their span) and returns the length of what is left,
/// which is the vector's distance from that span.
double orthogonalise(Wrench& vector, const Eigen::Matrix<double, 6, 6>& basis, int count) {
  for (int pass = 0; pass < 2; ++pass)
    for (int k = 0; k < count; ++k) vector -= basis.col(k).dot(vector) * basis.col(k);
  const double length = vector.norm();
  if (length > 0.0) vector /= length;
  return length;
}

/// Fills columns count..5 of basis (whose first count columns are
/// orthonormal) with an orthonormal basis of their complement, from the
/// coordinate axes that stick out of the span most.
void complete_basis(Eigen::Matrix<double, 6, 6>& basis, int count) {
  for (int k = count; k < 6; ++k) {
    Wrench best = Wrench::Zero();
    double best_length = -1.0;
    for (int axis = 0; axis < 6; ++axis) {
      Wrench candidate = Wrench::Unit(axis);
      const double length = orthogonalise(candidate, basis, k);
      if (length > best_length) {
        best_length = length;
        best = candidate;
      }
    }
    basis.col(k) = best;  // at least 1/sqrt(6) of some axis is left: never degenerate
  }
}

/// The unit normal of the hyperplane through six points, by Gaussian
/// elimination with full pivoting on their five edge vectors. False when a
/// pivot is at most sliver: the points are that close to a 4-flat and the
/// normal would be rounding noise.
bool normal_through(const std::array<const Wrench*, 6>& points, double sliver, Wrench& normal) {
  double a[5][6];
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 6; ++c) a[r][c] = (*points[static_cast<std::size_t>(r + 1)])[c] - (*points[0])[c];
  int column[6] = {0, 1, 2, 3, 4, 5};
  for (int r = 0; r < 5; ++r) {
    int best_row = r, best_column = r;
    double best = 0.0;
    for (int i = r; i < 5; ++i)
      for (int j = r; j < 6; ++j)
        if (std::abs(a[i][column[j]]) > best) {
          best = std::abs(a[i][column[j]]);
          best_row = i;
          best_column = j;
        }
    if (!(best > sliver)) return false;
    if (best_row != r)
      for (int c = 0; c < 6; ++c) std::swap(a[r][c], a[best_row][c]);
    std::swap(column[r], column[best_column]);
    for (int i = r + 1; i < 5; ++i) {
      const double factor = a[i][column[r]] / a[r][column[r]];
      for (int j = r; j < 6; ++j) a[i][column[j]] -= factor * a[r][column[j]];
    }
  }
  // The free unknown is the column left unpivoted; back-substitute with it = 1.
  normal = Wrench::Zero();
  normal[column[5]] = 1.0;
  for (int r = 4; r >= 0; --r) {
    double sum = 0.0;
    for (int j = r + 1; j < 6; ++j) sum += a[r][column[j]] * normal[column[j]];
    normal[column[r]] = -sum / a[r][column[r]];
  }
  normal.normalize();
  return true;
}

/// Determinant of a 6x6 matrix by Gaussian elimination with partial
/// pivoting (a simplex volume per hull facet: 13,800 of them for 16 contacts).
double determinant(double (&m)[6][6]) {
  double det = 1.0;
  for (int r = 0; r < 6; ++r) {
    int pivot = r;
    for (int i = r + 1; i < 6; ++i)
      if (std::abs(m[i][r]) > std::abs(m[pivot][r])) pivot = i;
    if (m[pivot][r] == 0.0) return 0.0;
    if (pivot != r) {
      std::swap(m[pivot], m[r]);
      det = -det;
    }
    det *= m[r][r];
    for (int i = r + 1; i < 6; ++i) {
      const double factor = m[i][r] / m[r][r];
      for (int j = r + 1; j < 6; ++j) m[i][j] -= factor * m[r][j];
    }
  }
  return det;
}

/// A simplicial facet: six vertices, the facet across the ridge opposite
/// each, and the outward unit normal and offset (points x of the polytope
/// have normal . x <= offset). Two cache lines: the plane and the height a
/// visibility test computes, then the marks and the adjacency.
struct alignas(64) Facet {
  Wrench normal = Wrench::Zero();
  double offset = 0.0;
  double height = 0.0;  ///< of the point being added, above the plane (valid while seen is this insertion's stamp)
  std::uint32_t seen = 0;
  std::uint32_t generation = 0;  ///< bumped when the slot is reused, so stale queue entries are known
  std::array<int, 6> neighbour{};
  std::array<std::uint16_t, 6> vertex{};  ///< sorted by id (ridge keys rely on it)
  bool alive = false;
  bool visible = false;
  bool supports = false;  ///< whole hull: the plane is known to support W, so it is final
  double slack = 0.0;     ///< bound on the distance of the vertices from the plane (rounding)
};
static_assert(sizeof(Facet) == 128);

struct QueueEntry {
  double offset;
  int facet;
  unsigned generation;
  bool operator>(const QueueEntry& o) const { return offset > o.offset; }
};

/// One side of a ridge through the new apex, waiting for the new facet on
/// its other side: 16 bytes, so the table of one insertion stays in cache.
struct RidgeEnd {
  static constexpr std::int32_t kEmpty = -1;
  static constexpr std::int32_t kMatched = 7;  ///< in the slot bits: both sides have been seen
  std::uint64_t key = 0;        ///< the ridge's four non-apex vertices, sorted, 16 bits each
  std::int32_t facet_slot = kEmpty;  ///< facet * 8 + slot
};

/// The hull's containers, kept between calls on a thread: a sweep or a
/// benchmark evaluates grasp after grasp, and fresh buffers of ~1 MB each
/// time cost page faults that were a quarter of the search's time.
struct HullWorkspace {
  std::vector<Wrench> vertices;
  std::unordered_map<std::uint64_t, int> keys;  // support choice hash -> vertex
  std::vector<Facet> facets;
  std::vector<int> free;
  /// Facets to examine: for the nearest facet a min-heap by offset; for
  /// the whole hull a stack (the newest first: they are still in cache,
  /// 9.5 ms instead of 14 for 16 contacts).
  std::vector<QueueEntry> queue;
  std::vector<int> visible;
  std::vector<std::pair<int, int>> horizon;  ///< (visible facet, slot of the ridge to a hidden one)
  std::vector<int> created;
  std::vector<RidgeEnd> ridge_ends;  ///< open-addressing table, by ridge key; empty between insertions
  std::vector<std::size_t> ridge_ends_used;
  std::uint32_t stamp = 0;           ///< of the current insertion, so old marks are stale

  void clear() {
    vertices.clear();
    keys.clear();
    facets.clear();
    free.clear();
    queue.clear();
  }
  /// A whole hull of a large L-infinity space takes tens of MB: not kept.
  void release_if_large() {
    if (facets.capacity() > 65536) *this = HullWorkspace{};
  }
};

/// A convex hull grown from support points by beneath-beyond insertion.
class SupportHull {
 public:
  SupportHull(const SupportFunction& space, const HullSearchOptions& options, bool whole, HullWorkspace& workspace)
      : space_(space),
        options_(options),
        whole_(whole),
        tolerance_(options.relative_tolerance * space.extent()),
        sliver_(1e-9 * space.extent()),
        residual_limit_(0.1 * tolerance_),
        repeat_tolerance_(1e-10 * space.extent()),
        rounding_(8.0 * std::numeric_limits<double>::epsilon() * space.extent()),
        vertices_(workspace.vertices),
        keys_(workspace.keys),
        facets_(workspace.facets),
        free_(workspace.free),
        queue_(workspace.queue),
        visible_(workspace.visible),
        horizon_(workspace.horizon),
        created_(workspace.created),
        ridge_ends_(workspace.ridge_ends),
        ridge_ends_used_(workspace.ridge_ends_used),
        stamp_(workspace.stamp) {
    workspace.clear();
  }

  HullResult run() {
    HullResult result;
    std::array<SupportPoint, 7> simplex;
    if (!first_simplex(simplex)) {
      result.outcome = HullResult::Outcome::Flat;
      return result;
    }
    if (!start(simplex)) return finish(result, HullResult::Outcome::Failed);
    double least_support = std::numeric_limits<double>::infinity();
    while (!queue_.empty()) {
      if (!whole_) std::pop_heap(queue_.begin(), queue_.end(), std::greater<>{});
      const QueueEntry next = queue_.back();
      queue_.pop_back();
      Facet& f = facets_[static_cast<std::size_t>(next.facet)];
      if (!f.alive || f.generation != next.generation || f.supports) continue;
      const SupportPoint s = space_.support(f.normal);
      const double support = f.normal.dot(s.point);
      const double height = support - f.offset;
      // A point beyond a facet of a convex polytope is never one of its
      // vertices. Meeting one again, a hair beyond, means rounding has made P
      // that much non-convex (points coplanar with facets, which the many
      // flat faces of a Minkowski sum are full of, are not added; their
      // slight misplacements add up): up to repeat_tolerance the plane still
      // supports W as well as the answers need. Beyond it, give up.
      // The same choices again (the hash says so, and the point is the very
      // same sum: a hash collision is not taken for a repeat).
      const auto seen = keys_.find(s.key);
      const bool repeated = seen != keys_.end() && vertices_[static_cast<std::size_t>(seen->second)] == s.point;
      if (repeated && height > repeat_tolerance_) return finish(result, HullResult::Outcome::Failed);
      const bool supporting = height <= tolerance_ || repeated;
      if (!whole_) {
        // Any direction with h_W(u) <= margin has W on one side of a plane
        // through (or beyond) the origin: not force closure, whatever P is.
        if (support <= options_.inside_margin) {
          result.distance = support;
          result.normal = f.normal;
          return finish(result, HullResult::Outcome::OriginNotInside);
        }
        least_support = std::min(least_support, support);
        push_limit_ = least_support;
        if (supporting) {
          result.distance = f.offset;
          result.normal = f.normal;
          return finish(result, f.offset > options_.inside_margin ? HullResult::Outcome::OriginInside
                                                                  : HullResult::Outcome::OriginNotInside);
        }
      } else if (supporting) {
        f.supports = true;
        continue;
      }
      if (vertices_.size() >= kMaxVertices) return finish(result, HullResult::Outcome::TooLarge);
      if (!add(s, next.facet, height)) return finish(result, HullResult::Outcome::Failed);
      if (alive_ > options_.max_facets) return finish(result, HullResult::Outcome::TooLarge);
    }
    if (!whole_) return finish(result, HullResult::Outcome::Failed);  // cannot happen: P always has facets
    // Every facet's plane supports W, so P = W.
    result.distance = std::numeric_limits<double>::infinity();
    for (const Facet& f : facets_) {
      if (!f.alive) continue;
      if (f.offset < result.distance) {
        result.distance = f.offset;
        result.normal = f.normal;
      }
      // The simplex from the interior point to the facet: |det| / 6!.
      double cone[6][6];
      for (std::size_t k = 0; k < 6; ++k)
        for (int c = 0; c < 6; ++c) cone[k][c] = vertices_[f.vertex[k]][c] - interior_[c];
      result.volume += std::abs(determinant(cone)) / 720.0;
    }
    return finish(result, result.distance > options_.inside_margin ? HullResult::Outcome::OriginInside
                                                                   : HullResult::Outcome::OriginNotInside);
  }

 private:
  HullResult& finish(HullResult& result, HullResult::Outcome outcome) const {
    result.outcome = outcome;
    result.vertices = static_cast<int>(vertices_.size());
    result.facets = alive_;
    result.facets_made = made_;
    return result;
  }

  /// Seven support points spanning 6-D, chosen greedily: each is the
  /// support, in one of the directions orthogonal to the flat of the points
  /// so far, farthest from that flat (a wide first simplex keeps the planes
  /// well conditioned). False when W is flatter than the tolerance in every
  /// remaining direction.
  bool first_simplex(std::array<SupportPoint, 7>& out) const {
    out[0] = space_.support(Wrench::Unit(0));
    Eigen::Matrix<double, 6, 6> basis;  // the first dim columns: orthonormal, along the flat so far
    for (int dim = 0; dim < 6; ++dim) {
      complete_basis(basis, dim);
      double farthest = 0.0;
      Wrench farthest_axis = Wrench::Zero();
      for (int c = dim; c < 6; ++c)
        for (double sign : {1.0, -1.0}) {
          const SupportPoint s = space_.support(sign * basis.col(c));
          Wrench axis = s.point - out[0].point;
          const double distance = orthogonalise(axis, basis, dim);
          if (distance > farthest) {
            farthest = distance;
            farthest_axis = axis;
            out[static_cast<std::size_t>(dim + 1)] = s;
          }
        }
      if (!(farthest > std::max(tolerance_, sliver_))) return false;
      basis.col(dim) = farthest_axis;
    }
    return true;
  }

  bool start(const std::array<SupportPoint, 7>& simplex) {
    for (const SupportPoint& p : simplex) add_vertex(p);
    interior_ = Wrench::Zero();
    for (const Wrench& v : vertices_) interior_ += v / 7.0;
    for (int omit = 0; omit < 7; ++omit) {
      const int id = new_facet();
      Facet& f = facets_[static_cast<std::size_t>(id)];
      for (int k = 0, slot = 0; k < 7; ++k)
        if (k != omit) {
          f.vertex[static_cast<std::size_t>(slot)] = static_cast<std::uint16_t>(k);
          f.neighbour[static_cast<std::size_t>(slot)] = k;  // the facet omitting vertex k shares the ridge without k
          ++slot;
        }
      if (!plane_from_vertices(f)) return false;
      push(f, id);
    }
    return true;
  }

  void push(const Facet& f, int id) {
    queue_.push_back({f.offset, id, f.generation});
    if (!whole_) std::push_heap(queue_.begin(), queue_.end(), std::greater<>{});
  }

  int add_vertex(const SupportPoint& p) {
    vertices_.push_back(p.point);
    keys_.emplace(p.key, static_cast<int>(vertices_.size()) - 1);
    return static_cast<int>(vertices_.size()) - 1;
  }

  int new_facet() {
    int id;
    if (!free_.empty()) {
      id = free_.back();
      free_.pop_back();
    } else {
      id = static_cast<int>(facets_.size());
      facets_.emplace_back();
    }
    Facet& f = facets_[static_cast<std::size_t>(id)];
    ++f.generation;
    f.alive = true;
    f.supports = false;
    f.seen = 0;
    ++alive_;
    ++made_;
    return id;
  }

  /// The plane through the facet's vertices, pointing away from the interior point.
  bool plane_from_vertices(Facet& f) const {
    std::array<const Wrench*, 6> points{};
    for (std::size_t k = 0; k < 6; ++k) points[k] = &vertices_[static_cast<std::size_t>(f.vertex[k])];
    if (!normal_through(points, sliver_, f.normal)) return false;
    f.offset = 0.0;
    for (const Wrench* p : points) f.offset += f.normal.dot(*p) / 6.0;
    if (f.normal.dot(interior_) > f.offset) {
      f.normal = -f.normal;
      f.offset = -f.offset;
    }
    f.slack = rounding_;
    for (const Wrench* p : points) f.slack = std::max(f.slack, std::abs(f.normal.dot(*p) - f.offset));
    return true;
  }

  /// The plane of a new facet: the ridge it shares with the gone facet g and
  /// the kept facet h lies on both their planes, so every plane through the
  /// ridge is a combination of the two; the one through the apex (heights
  /// a above g, b above h) is a phi_h - b phi_g, with phi(x) = n . x - d.
  /// Six multiply-adds per coordinate instead of an elimination. Rounding
  /// is tracked as a bound on the distance of the facet's vertices from its
  /// plane (the ridge's inherit a's and b's share of the parents' bounds,
  /// the apex's is measured); past residual_limit the plane is recomputed
  /// from the vertices.
  bool plane_about_ridge(Facet& f, const Facet& gone, const Facet& kept) const {
    const double a = gone.height, b = kept.height;
    f.normal = a * kept.normal - b * gone.normal;
    f.offset = a * kept.offset - b * gone.offset;
    const double length = f.normal.norm();
    if (length > 1e-6 * (std::abs(a) + std::abs(b))) {
      f.normal /= length;
      f.offset /= length;
      const double apex = std::abs(f.normal.dot(vertices_[static_cast<std::size_t>(f.vertex[5])]) - f.offset);
      f.slack = std::max(apex, (std::abs(a) * kept.slack + std::abs(b) * gone.slack) / length + rounding_);
      // With a > 0 >= b both parents' outward sides combine positively: the
      // orientation needs checking only when the apex is (barely) above h.
      if (f.slack <= residual_limit_ && (b <= 0.0 || f.normal.dot(interior_) < f.offset)) return true;
    }
    return plane_from_vertices(f);
  }

  /// Adds p, which lies height beyond facet seed: the facets p sees go, and
  /// each ridge on the boundary of what it sees (the horizon) is joined to
  /// p. False when the result would not be a consistent simplicial polytope
  /// (a sliver facet, an unmatched ridge): rounding has won.
  bool add(const SupportPoint& p, int seed, double height) {
    if (++stamp_ == 0) {  // wrapped (after 4e9 insertions on this thread): forget every mark
      for (Facet& f : facets_) f.seen = 0;
      stamp_ = 1;
    }
    const int apex = add_vertex(p);
    {
      Facet& s = facets_[static_cast<std::size_t>(seed)];
      s.seen = stamp_;
      s.visible = true;
      s.height = height;
    }
    visible_.assign(1, seed);
    horizon_.clear();
    for (std::size_t i = 0; i < visible_.size(); ++i) {
      const std::array<int, 6> neighbours = facets_[static_cast<std::size_t>(visible_[i])].neighbour;
      for (std::size_t k = 0; k < 6; ++k) {
        const int id = neighbours[k];
        Facet& n = facets_[static_cast<std::size_t>(id)];
        if (n.seen != stamp_) {
          n.seen = stamp_;
          n.height = n.normal.dot(p.point) - n.offset;
          n.visible = n.height > tolerance_;
          if (n.visible) visible_.push_back(id);
        }
        if (!n.visible) horizon_.push_back({visible_[i], static_cast<int>(k)});
      }
    }
    const std::size_t ends = 5 * horizon_.size();
    if (ridge_ends_.size() < 2 * ends) {  // at most half full: short probe runs
      const std::size_t size = std::bit_ceil(std::max<std::size_t>(2 * ends, 64));
      ridge_ends_.assign(size, RidgeEnd{});  // empty: every insertion clears what it used
      hash_shift_ = 64 - std::countr_zero(size);
    }
    const std::size_t mask = ridge_ends_.size() - 1;
    std::size_t open_ends = 0;
    created_.clear();
    for (const auto& [gone_id, slot_int] : horizon_) {
      const auto slot = static_cast<std::size_t>(slot_int);
      const int kept_id = facets_[static_cast<std::size_t>(gone_id)].neighbour[slot];
      const int id = new_facet();  // may reallocate facets_: references are taken after
      created_.push_back(id);
      Facet& f = facets_[static_cast<std::size_t>(id)];
      const Facet& gone = facets_[static_cast<std::size_t>(gone_id)];
      Facet& kept = facets_[static_cast<std::size_t>(kept_id)];
      // Vertices stay sorted by id; the apex, the newest, goes last, opposite
      // the kept facet.
      for (std::size_t j = 0, n = 0; j < 6; ++j)
        if (j != slot) f.vertex[n++] = gone.vertex[j];
      f.vertex[5] = static_cast<std::uint16_t>(apex);
      f.neighbour.fill(kNone);
      f.neighbour[5] = kept_id;
      if (!plane_about_ridge(f, gone, kept)) return clear_ridge_ends(false);
      // The kept facet's side of this ridge: its slot pointing at the gone
      // facet (two facets share at most one ridge, but check the vertex when
      // rounding has made them share two).
      int kept_slot = kNone, matches = 0;
      for (int j = 0; j < 6; ++j)
        if (kept.neighbour[static_cast<std::size_t>(j)] == gone_id) {
          ++matches;
          kept_slot = j;
        }
      if (matches > 1)
        for (std::size_t j = 0; j < 6; ++j)
          if (kept.neighbour[j] == gone_id && std::find(f.vertex.begin(), f.vertex.end(), kept.vertex[j]) == f.vertex.end())
            kept_slot = static_cast<int>(j);
      if (kept_slot == kNone) return clear_ridge_ends(false);
      kept.neighbour[static_cast<std::size_t>(kept_slot)] = id;
      // The other five ridges contain the apex and four of the horizon
      // ridge's vertices; the new facet on the neighbouring horizon ridge
      // shares each. Key: those four ids (sorted, as the vertices are).
      for (std::size_t m = 0; m < 5; ++m) {
        std::uint64_t key = 0;
        for (std::size_t j = 0; j < 5; ++j)
          if (j != m) key = (key << 16) | static_cast<std::uint64_t>(f.vertex[j]);
        for (std::size_t h = (key * 0x9E3779B97F4A7C15ull) >> hash_shift_;; h = (h + 1) & mask) {
          RidgeEnd& e = ridge_ends_[h];
          if (e.facet_slot == RidgeEnd::kEmpty) {
            e = RidgeEnd{key, id * 8 + static_cast<std::int32_t>(m)};
            ridge_ends_used_.push_back(h);
            ++open_ends;
            break;
          }
          if (e.key == key) {
            const std::int32_t other = e.facet_slot / 8, other_slot = e.facet_slot % 8;
            if (other_slot == RidgeEnd::kMatched) return clear_ridge_ends(false);  // a third facet on one ridge
            e.facet_slot = other * 8 + RidgeEnd::kMatched;
            --open_ends;
            f.neighbour[m] = other;
            facets_[static_cast<std::size_t>(other)].neighbour[static_cast<std::size_t>(other_slot)] = id;
            break;
          }
        }
      }
    }
    clear_ridge_ends(true);
    if (open_ends != 0) return false;  // the horizon was not a closed surface
    for (int id : visible_) {
      facets_[static_cast<std::size_t>(id)].alive = false;
      --alive_;
      free_.push_back(id);
    }
    for (int id : created_) {
      const Facet& f = facets_[static_cast<std::size_t>(id)];
      // Nearest-facet search: a facet farther than some h_W(u) already seen
      // is never the nearest one (epsilon <= h_W(u) for every unit u).
      if (whole_ || f.offset <= push_limit_) push(f, id);
    }
    return true;
  }

  bool clear_ridge_ends(bool result) {
    for (std::size_t h : ridge_ends_used_) ridge_ends_[h] = RidgeEnd{};
    ridge_ends_used_.clear();
    return result;
  }

  const SupportFunction& space_;
  HullSearchOptions options_;
  bool whole_;
  double tolerance_;
  double sliver_;
  double residual_limit_;
  double repeat_tolerance_;
  double rounding_;  ///< of one 6-D dot product at the extent's scale
  double push_limit_ = std::numeric_limits<double>::infinity();
  Wrench interior_ = Wrench::Zero();  ///< the first simplex's centroid: inside every later polytope
  std::vector<Wrench>& vertices_;
  std::unordered_map<std::uint64_t, int>& keys_;
  std::vector<Facet>& facets_;
  std::vector<int>& free_;
  std::vector<QueueEntry>& queue_;
  std::vector<int>& visible_;
  std::vector<std::pair<int, int>>& horizon_;
  std::vector<int>& created_;
  std::vector<RidgeEnd>& ridge_ends_;
  std::vector<std::size_t>& ridge_ends_used_;
  std::uint32_t& stamp_;
  std::size_t alive_ = 0;
  std::size_t made_ = 0;
  int hash_shift_ = 64 - std::countr_zero(std::max<std::size_t>(ridge_ends_.size(), 64));  ///< the hash's top bits index the table
};

}  // namespace

HullResult nearest_facet(const SupportFunction& space, const HullSearchOptions& options) {
  thread_local HullWorkspace workspace;
  const HullResult result = SupportHull(space, options, false, workspace).run();
  workspace.release_if_large();
  return result;
}

HullResult whole_hull(const SupportFunction& space, const HullSearchOptions& options) {
  thread_local HullWorkspace workspace;
  const HullResult result = SupportHull(space, options, true, workspace).run();
  workspace.release_if_large();
  return result;
}

}  // namespace prehend::wrench_space
