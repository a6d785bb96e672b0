#include "prehend/engine/body_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <iterator>
#include <unordered_map>
#include <utility>

namespace prehend {
namespace {

using Eigen::Vector3d;
using Box = Eigen::AlignedBox3d;

// The body the default cells are given for (anthropometry.csv: hand length
// 0.108 S, breadth 0.050 S).
constexpr double kRefStature = 1.75;
constexpr double kRefHandLength = 0.108 * kRefStature;
constexpr double kRefHandBreadth = 0.050 * kRefStature;

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// 1 at t = 0, 0 from t = 1 on, smooth in between.
double bump(double t) {
  if (t >= 1.0) return 0.0;
  const double u = 1.0 - t * t;
  return u * u;
}

// Polynomial smooth minimum (Quilez): the two surfaces are filleted over a
// band k wide and never bulge by more than k/4. `share` is the part of the
// result that comes from `a` (1: a alone); the weights are blended with it.
double smooth_min(double a, double b, double k, double& share) {
  if (k <= 0.0) {
    share = a <= b ? 1.0 : 0.0;
    return std::min(a, b);
  }
  share = std::clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
  return b + (a - b) * share - k * share * (1.0 - share);
}

// ---------------------------------------------------------------------------
// Skin weights carried through the field: a few (bone, weight) pairs.

constexpr int kCarried = 8;

struct Influences {
  std::array<int, kCarried> bone{};
  std::array<double, kCarried> weight{};
  int count = 0;

  void add(int b, double w) {
    if (w <= 0.0) return;
    for (int i = 0; i < count; ++i)
      if (bone[i] == b) {
        weight[i] += w;
        return;
      }
    if (count < kCarried) {
      bone[count] = b;
      weight[count++] = w;
      return;
    }
    int smallest = 0;  // full (never seen at these blend radii): keep the largest
    for (int i = 1; i < count; ++i)
      if (weight[i] < weight[smallest]) smallest = i;
    if (w > weight[smallest]) bone[smallest] = b, weight[smallest] = w;
  }
};

// t * a + (1 - t) * b.
Influences mix(const Influences& a, double t, const Influences& b) {
  if (t >= 1.0) return a;
  if (t <= 0.0) return b;
  Influences r;
  for (int i = 0; i < a.count; ++i) r.add(a.bone[i], t * a.weight[i]);
  for (int i = 0; i < b.count; ++i) r.add(b.bone[i], (1.0 - t) * b.weight[i]);
  return r;
}

// ---------------------------------------------------------------------------
// The shapes.

// Where the hand's piece of forearm (the cuff) runs under the body's
// forearm, it is set `depth` inside it (deeper than the body grid's facets
// sag), back on it by sigma = to (sigma: distance past the wrist).
struct Inset {
  bool on = false;
  Vector3d origin = Vector3d::Zero(), dir = Vector3d::Zero();  // the wrist centre, distal
  double depth = 0.0, from = 0.0, to = 0.0;

  double offset(const Vector3d& p) const {
    return on ? depth * (1.0 - smoothstep(from, to, (p - origin).dot(dir))) : 0.0;
  }
};

struct Station {
  double s;  // distance along the axis (m)
  int bone;
};

// A sweep's cross-section along its axis: half widths (along u and v) and
// centre offsets, keyed at distances along the axis and joined by monotone
// cubic Hermite curves (Fritsch-Butland slopes: smooth, no overshoot), so
// that a torso or a finger has no rings at its keys.
struct Profile {
  std::vector<double> s;
  std::vector<std::array<double, 4>> y, slope;  // ru, rv, cu, cv

  void add(double at, std::array<double, 4> value) {
    s.push_back(at);
    y.push_back(value);
  }
  void finish() {
    const std::size_t n = s.size();
    slope.assign(n, {0.0, 0.0, 0.0, 0.0});
    for (int c = 0; c < 4 && n > 1; ++c) {
      auto secant = [&](std::size_t i) { return (y[i + 1][c] - y[i][c]) / (s[i + 1] - s[i]); };
      // Flat at both ends, so the end caps join without a crease.
      for (std::size_t i = 1; i + 1 < n; ++i) {
        const double d0 = secant(i - 1), d1 = secant(i), h0 = s[i] - s[i - 1], h1 = s[i + 1] - s[i];
        slope[i][c] = d0 * d1 <= 0.0 ? 0.0 : 3.0 * (h0 + h1) / ((2.0 * h1 + h0) / d0 + (h1 + 2.0 * h0) / d1);
      }
    }
  }
  std::array<double, 4> at(double x) const {
    if (x <= s.front()) return y.front();
    if (x >= s.back()) return y.back();
    std::size_t i = 0;
    while (s[i + 1] < x) ++i;
    const double h = s[i + 1] - s[i], t = (x - s[i]) / h, t2 = t * t, t3 = t2 * t;
    std::array<double, 4> r;
    for (int c = 0; c < 4; ++c)
      r[c] = (2 * t3 - 3 * t2 + 1) * y[i][c] + (t3 - 2 * t2 + t) * h * slope[i][c] + (-2 * t3 + 3 * t2) * y[i + 1][c] +
             (t3 - t2) * h * slope[i + 1][c];
    return r;
  }
};

// An elliptical cross-section swept along a segment (its profile keyed
// along the axis), closed by half ellipsoids. A single station: the sweep
// belongs to one bone; several: its weight ramps from each station's bone to
// the next along the axis.
struct Sweep {
  Vector3d a = Vector3d::Zero(), w = Vector3d::UnitY(), u = Vector3d::UnitX(), v = Vector3d::UnitZ();
  double length = 0.0;
  Profile profile;
  double cap_a = 0.0, cap_b = 0.0;
  std::vector<Station> stations;
  double start = 0.0;  // the sweep begins this far along its axis (cap_a rounds it there)
  Inset inset;

  // Quilez's ellipsoid distance estimate k0 (k0 - 1) / k1 on the cross-section
  // (and on the end caps): exact on the axes, close elsewhere.
  double distance(const Vector3d& p) const {
    const Vector3d q = p - a;
    const double h = q.dot(w), s = std::clamp(h, start, length), e = h - s;
    const auto [ru, rv, cu, cv] = profile.at(s);
    const double rw = e < 0.0 ? cap_a : cap_b;
    const double x = (q.dot(u) - cu) / ru, y = (q.dot(v) - cv) / rv, z = e / rw;
    const double k0 = std::sqrt(x * x + y * y + z * z);
    const double k1 = std::sqrt(x * x / (ru * ru) + y * y / (rv * rv) + z * z / (rw * rw));
    const double d = k1 > 1e-12 ? k0 * (k0 - 1.0) / k1 : -std::min({ru, rv, rw});
    return d + inset.offset(p);
  }

  void influences(const Vector3d& p, Influences& out) const {
    if (stations.size() == 1) {
      out.add(stations[0].bone, 1.0);
      return;
    }
    const double s = (p - a).dot(w);
    if (s <= stations.front().s) return out.add(stations.front().bone, 1.0);
    if (s >= stations.back().s) return out.add(stations.back().bone, 1.0);
    std::size_t i = 0;
    while (stations[i + 1].s < s) ++i;
    const double t = smoothstep(stations[i].s, stations[i + 1].s, s);
    out.add(stations[i].bone, 1.0 - t);
    out.add(stations[i + 1].bone, t);
  }

  Box box() const {
    double r = std::max(cap_a, cap_b);
    for (const auto& k : profile.y) r = std::max(r, std::max(k[0], k[1]) + std::abs(k[2]) + std::abs(k[3]));
    Box b(a);
    b.extend(Vector3d(a + length * w));
    b.min().array() -= r;
    b.max().array() += r;
    return b;
  }
};

// Orthonormal cross-section axes for axis w: v as close to `toward` as possible.
void set_frame(Sweep& s, const Vector3d& w, const Vector3d& toward) {
  s.w = w.normalized();
  Vector3d v = toward - toward.dot(s.w) * s.w;
  if (v.norm() < 1e-9) v = s.w.unitOrthogonal();
  s.v = v.normalized();
  s.u = s.v.cross(s.w);
}

// From a to b; keys {fraction of the length, half width along u, along v,
// centre offset along u, along v}; v towards `toward`, u = v x w.
Sweep sweep(const Vector3d& a, const Vector3d& b, const Vector3d& toward, std::initializer_list<std::array<double, 5>> keys,
            double cap_a, double cap_b, int bone) {
  Sweep s;
  s.a = a;
  s.length = (b - a).norm();
  set_frame(s, b - a, toward);
  for (const auto& k : keys) s.profile.add(k[0] * s.length, {k[1], k[2], k[3], k[4]});
  s.profile.finish();
  s.cap_a = cap_a;
  s.cap_b = cap_b;
  s.stations = {{0.0, bone}};
  return s;
}

// An ellipsoid: half axes ru, rv across axis w (v towards `toward`) and rw along it.
Sweep ellipsoid(const Vector3d& centre, const Vector3d& w, const Vector3d& toward, double ru, double rv, double rw,
                int bone) {
  Sweep s;
  s.a = centre;
  set_frame(s, w, toward);
  s.profile.add(0.0, {ru, rv, 0.0, 0.0});
  s.profile.finish();
  s.cap_a = s.cap_b = rw;
  s.stations = {{0.0, bone}};
  return s;
}

// A finger (or the thumb past its metacarpal) from its first joint to the
// tip in one sweep, since it is straight at the bind pose: no rings at the
// joints. `radius`: the section at each joint and mid-shaft, then at the tip
// (2n + 1 values for n phalanges), scaled by `across` and `deep`; joints a
// little thicker than the shafts beside them show as knuckles; the skin ends
// at the tip, rounded. Weights: each phalanx's bone, blended over +-band
// about each joint.
Sweep digit(const std::vector<Vector3d>& joints, const std::vector<int>& bones, const std::vector<double>& radius,
            double across, double deep, const Vector3d& palmar, double band) {
  const std::size_t n = bones.size();
  const Vector3d dir = (joints[n] - joints[0]).normalized();
  const Vector3d end = joints[n] - radius[2 * n] * deep * dir;
  std::vector<double> at(n + 1);
  for (std::size_t i = 0; i < n; ++i) at[i] = (joints[i] - joints[0]).norm();
  at[n] = (end - joints[0]).norm();
  Sweep d = sweep(joints[0], end, palmar, {{0.0, radius[0] * across, radius[0] * deep}}, radius[0] * deep,
                  radius[2 * n] * deep, bones[0]);
  d.profile = Profile{};
  for (std::size_t i = 0; i < n; ++i) {
    d.profile.add(at[i], {radius[2 * i] * across, radius[2 * i] * deep, 0.0, 0.0});
    d.profile.add(0.5 * (at[i] + at[i + 1]), {radius[2 * i + 1] * across, radius[2 * i + 1] * deep, 0.0, 0.0});
  }
  d.profile.add(at[n], {radius[2 * n] * across, radius[2 * n] * deep, 0.0, 0.0});
  d.profile.finish();
  d.stations = {{0.0, bones[0]}};
  for (std::size_t i = 1; i < n; ++i) {
    d.stations.push_back({at[i] - band, bones[i - 1]});
    d.stations.push_back({at[i] + band, bones[i]});
  }
  return d;
}

// How a part is blended into the union before it: the shape over k, the
// weights over weight_k (0: k; wider where two segments meet end to end, so
// the joint bends over a band without the shape bulging there); both fade
// out at `radius` from `centre` if given (so a limb blends into the trunk
// only near the joint it hangs from) and towards the midline (side = -1:
// the right, x < 0; a right part then never blends with anything at x >= 0).
struct Blend {
  double k = 0.0;
  Vector3d centre = Vector3d::Zero();
  double radius = 0.0;
  double side = 0.0, side_width = 0.0;
  double weight_k = 0.0;

  double fade(const Vector3d& p) const {
    double r = 1.0;
    if (radius > 0.0) r *= bump((p - centre).norm() / radius);
    if (side != 0.0) r *= smoothstep(0.0, side_width, side * p.x());
    return r;
  }
};

Blend joint_blend(double k, double weight_k) {
  Blend b;
  b.k = k;
  b.weight_k = weight_k;
  return b;
}

// A tree of smooth unions over sweeps. Parts farther than `cap` from a
// node's box are not evaluated (their distance is taken as `cap`): only the
// sign matters there, and it is still right.
class Field {
 public:
  int add(Sweep s) {
    Node n;
    n.sweep = static_cast<int>(sweeps_.size());
    n.box = s.box();
    sweeps_.push_back(std::move(s));
    nodes_.push_back(std::move(n));
    return static_cast<int>(nodes_.size()) - 1;
  }

  // A smooth union in order: each part blends with the union of those before
  // it. parts[0]'s blend is not used.
  int group(std::vector<std::pair<int, Blend>> parts) { return make_group(std::move(parts), false); }
  // Limbs on a trunk: each part blends with parts[0] alone, then the results
  // are combined by a plain minimum, so a limb never takes the shape or the
  // weights of another limb it passes near (a leg's hip fillet, the arm).
  int branches(std::vector<std::pair<int, Blend>> parts) { return make_group(std::move(parts), true); }

  void finish(int root, double cell) {
    root_ = root;
    cap_ = max_k_ + 6.0 * cell;
    gate_ = 0.5 * cell;
  }

  double distance(const Vector3d& p) const { return eval<false>(root_, p, nullptr); }
  double influences(const Vector3d& p, Influences& w) const { return eval<true>(root_, p, &w); }
  Vector3d gradient(const Vector3d& p, double h) const {
    Vector3d g;
    for (int i = 0; i < 3; ++i) {
      Vector3d e = Vector3d::Zero();
      e[i] = h;
      g[i] = (distance(p + e) - distance(p - e)) / (2.0 * h);
    }
    return g;
  }
  const Box& box() const { return nodes_[root_].box; }
  const Box& box(int node) const { return nodes_[node].box; }
  const Sweep& sweep_of(int node) const { return sweeps_[nodes_[node].sweep]; }

 private:
  struct Node {
    int sweep = -1;
    bool branches = false;
    std::vector<std::pair<int, Blend>> parts;
    Box box;
  };

  int make_group(std::vector<std::pair<int, Blend>> parts, bool branches) {
    Node n;
    n.branches = branches;
    n.box = nodes_[parts[0].first].box;
    for (std::size_t i = 1; i < parts.size(); ++i) {
      Box b = nodes_[parts[i].first].box;
      b.min().array() -= 0.25 * parts[i].second.k;  // the fillet's largest bulge
      b.max().array() += 0.25 * parts[i].second.k;
      n.box.extend(b);
      max_k_ = std::max({max_k_, parts[i].second.k, parts[i].second.weight_k});
    }
    n.parts = std::move(parts);
    nodes_.push_back(std::move(n));
    return static_cast<int>(nodes_.size()) - 1;
  }

  template <bool kWeights>
  double eval(int id, const Vector3d& p, Influences* w) const {
    const Node& n = nodes_[id];
    if (n.box.exteriorDistance(p) > cap_) return cap_;
    if (n.sweep >= 0) {
      const Sweep& s = sweeps_[n.sweep];
      if constexpr (kWeights) s.influences(p, *w);
      return s.distance(p);
    }
    Influences w0;
    const double d0 = eval<kWeights>(n.parts[0].first, p, kWeights ? &w0 : nullptr);
    double d = d0;
    if constexpr (kWeights) *w = w0;
    if (!n.branches) {
      for (std::size_t i = 1; i < n.parts.size(); ++i) {
        Influences wi;
        const double di = eval<kWeights>(n.parts[i].first, p, kWeights ? &wi : nullptr);
        const Blend& blend = n.parts[i].second;
        const double fade = blend.radius > 0.0 || blend.side != 0.0 ? blend.fade(p) : 1.0;
        double share;
        const double blended = smooth_min(d, di, blend.k * fade, share);
        if constexpr (kWeights) {
          if (blend.weight_k > 0.0) smooth_min(d, di, blend.weight_k * fade, share);
          *w = mix(*w, share * share * (3.0 - 2.0 * share), wi);
        }
        d = blended;
      }
      return d;
    }
    // Branches: each part blends with parts[0] alone; the shape is the
    // nearest. A branch's weights count where its child's share (over the
    // weight band) is not zero and the branch is the surface here, so a
    // limb's weights never reach another limb lying close to it.
    constexpr std::size_t kMaxBranches = 8;
    std::array<double, kMaxBranches> blended{}, child{};
    std::array<Influences, kMaxBranches> wb;
    const std::size_t count = std::min(n.parts.size(), kMaxBranches);
    for (std::size_t i = 1; i < count; ++i) {
      const double di = eval<kWeights>(n.parts[i].first, p, kWeights ? &wb[i] : nullptr);
      const Blend& blend = n.parts[i].second;
      const double fade = blend.radius > 0.0 || blend.side != 0.0 ? blend.fade(p) : 1.0;
      double share;
      blended[i] = smooth_min(d0, di, blend.k * fade, share);
      d = std::min(d, blended[i]);
      if constexpr (kWeights) {
        if (blend.weight_k > 0.0) smooth_min(d0, di, blend.weight_k * fade, share);
        child[i] = 1.0 - share * share * (3.0 - 2.0 * share);
      }
    }
    if constexpr (kWeights) {
      double total = 0.0;
      for (std::size_t i = 1; i < count; ++i) {
        // Is this branch the surface here (as low as the nearest, within half a cell)?
        const double gate = std::clamp(1.0 - (blended[i] - d) / gate_, 0.0, 1.0);
        child[i] *= gate;
        total += child[i];
      }
      if (total > 0.0) {
        const double scale = total > 1.0 ? 1.0 / total : 1.0;
        Influences sum;
        for (int j = 0; j < w0.count; ++j) sum.add(w0.bone[j], (1.0 - total * scale) * w0.weight[j]);
        for (std::size_t i = 1; i < count; ++i)
          for (int j = 0; j < wb[i].count; ++j) sum.add(wb[i].bone[j], child[i] * scale * wb[i].weight[j]);
        *w = sum;
      }
    }
    return d;
  }

  std::vector<Sweep> sweeps_;
  std::vector<Node> nodes_;
  int root_ = -1;
  double cap_ = 0.0, max_k_ = 0.0, gate_ = 1.0;
};

// ---------------------------------------------------------------------------
// Marching cubes without a case table: every face with four sign changes is
// resolved by the sign of its bilinear saddle (the same answer for both cubes
// that share it), each face contributes directed segments (inside on a fixed
// side), and each cube's segments close into loops that are triangulated.
// Every segment is used by exactly the two cubes sharing its face, in
// opposite directions, so the surface is closed, 2-manifold and oriented.

struct CubeTables {
  std::array<std::array<int, 2>, 12> edge_corners{};  // lower corner first
  std::array<int, 12> edge_axis{};
  std::array<std::array<int, 4>, 6> face_corners{};  // counter-clockwise seen from outside the cube
  std::array<std::array<int, 4>, 6> face_edges{};    // edge m joins face corners m and m + 1
  std::array<std::array<bool, 12>, 12> share_face{};
};

const CubeTables& cube_tables() {
  static const CubeTables tables = [] {
    CubeTables t;
    int edge_of[8][8];
    int e = 0;
    for (int axis = 0; axis < 3; ++axis)
      for (int c = 0; c < 8; ++c)
        if (!(c >> axis & 1)) {
          t.edge_corners[e] = {c, c | 1 << axis};
          t.edge_axis[e] = axis;
          edge_of[c][c | 1 << axis] = edge_of[c | 1 << axis][c] = e;
          ++e;
        }
    int f = 0;
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side, ++f) {
        const int b1 = (axis + 1) % 3, b2 = (axis + 2) % 3;
        // (0,0) (1,0) (1,1) (0,1) in (b1, b2) turns about +axis: right for the +axis face, reversed for -axis.
        const int square[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int m = 0; m < 4; ++m) {
          const int k = side ? m : (4 - m) % 4;
          t.face_corners[f][m] = side << axis | square[k][0] << b1 | square[k][1] << b2;
        }
        for (int m = 0; m < 4; ++m) t.face_edges[f][m] = edge_of[t.face_corners[f][m]][t.face_corners[f][(m + 1) % 4]];
        for (int a : t.face_edges[f])
          for (int b : t.face_edges[f]) t.share_face[a][b] = true;
      }
    return t;
  }();
  return tables;
}

struct Grid {
  Vector3d origin = Vector3d::Zero();
  double cell = 0.0;
  int nx = 0, ny = 0, nz = 0;
};

Grid grid_around(const Box& box, double cell, double margin) {
  Grid g;
  g.cell = cell;
  g.origin = box.min().array() - margin;
  const Vector3d size = box.sizes().array() + 2.0 * margin;
  g.nx = static_cast<int>(std::ceil(size.x() / cell)) + 1;
  g.ny = static_cast<int>(std::ceil(size.y() / cell)) + 1;
  g.nz = static_cast<int>(std::ceil(size.z() / cell)) + 1;
  return g;
}

struct RawSurface {
  std::vector<Vector3d> positions;
  std::vector<std::array<unsigned, 3>> triangles;
};

double triangle_quality(const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const double area2 = (b - a).cross(c - a).norm();
  const double l = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return l > 0.0 ? 2.0 * std::sqrt(3.0) * area2 / l : 0.0;  // 1 for an equilateral triangle
}

// The field's value at every grid point, or a value of the right sign where
// no cell can hold the surface. The grid is taken in blocks of 2^3 cells; a
// block whose centre is outside by more than twice its half diagonal, or
// inside by more than four times, has one sign throughout, and its points
// that no other block needs take the centre's value. The bounds are the
// field's steepest slopes, measured over the default body's grids: 1.2 from
// a cell inside the surface outwards (Quilez's estimate is exact on the axes
// and close elsewhere; smooth unions only lower it, caps only cut it), 3.7
// deep inside thin ellipses. The grid then takes about 2.7x fewer
// evaluations, for the same surface as a full evaluation.
std::vector<double> grid_values(const Field& field, const Grid& g) {
  constexpr std::int64_t kBlock = 2;
  constexpr double kOutside = 2.0, kInside = 4.0;
  const std::int64_t nx = g.nx, ny = g.ny, nz = g.nz;
  const std::int64_t bx = (nx - 2) / kBlock + 1, by = (ny - 2) / kBlock + 1, bz = (nz - 2) / kBlock + 1;
  auto block_index = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return i + bx * (j + by * k); };
  // Per block: NaN where every point is needed, else the centre's value.
  std::vector<double> block(static_cast<std::size_t>(bx * by * bz));
  for (std::int64_t k = 0; k < bz; ++k)
    for (std::int64_t j = 0; j < by; ++j)
      for (std::int64_t i = 0; i < bx; ++i) {
        const Vector3d lo(double(i * kBlock), double(j * kBlock), double(k * kBlock));
        const Vector3d hi(double(std::min((i + 1) * kBlock, nx - 1)), double(std::min((j + 1) * kBlock, ny - 1)),
                          double(std::min((k + 1) * kBlock, nz - 1)));
        const double centre = field.distance(g.origin + g.cell * 0.5 * (lo + hi));
        const double half_diagonal = 0.5 * g.cell * (hi - lo).norm();
        block[block_index(i, j, k)] = centre > kOutside * half_diagonal || -centre > kInside * half_diagonal ? centre : std::nan("");
      }
  // The blocks holding grid index i along one axis: i / kBlock, and the one
  // before where i is on a block boundary.
  auto blocks_of = [&](std::int64_t i, std::int64_t count, std::int64_t out[2]) {
    int n = 0;
    if (i / kBlock < count) out[n++] = i / kBlock;
    if (i % kBlock == 0 && i > 0) out[n++] = i / kBlock - 1;
    return n;
  };
  std::vector<double> value(static_cast<std::size_t>(nx * ny * nz));
  for (std::int64_t k = 0; k < nz; ++k) {
    std::int64_t ks[2];
    const int nk = blocks_of(k, bz, ks);
    for (std::int64_t j = 0; j < ny; ++j) {
      std::int64_t js[2];
      const int nj = blocks_of(j, by, js);
      for (std::int64_t i = 0; i < nx; ++i) {
        std::int64_t is[2];
        const int ni = blocks_of(i, bx, is);
        double known = 0.0;
        bool needed = false;
        for (int c = 0; c < nk && !needed; ++c)
          for (int b = 0; b < nj && !needed; ++b)
            for (int a = 0; a < ni && !needed; ++a) {
              known = block[block_index(is[a], js[b], ks[c])];
              needed = std::isnan(known);
            }
        value[i + nx * (j + ny * k)] =
            needed ? field.distance(g.origin + g.cell * Vector3d(double(i), double(j), double(k))) : known;
      }
    }
  }
  return value;
}

RawSurface polygonize(const Field& field, const Grid& g) {
  const CubeTables& T = cube_tables();
  const std::int64_t nx = g.nx, ny = g.ny, nz = g.nz;
  auto index = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return i + nx * (j + ny * k); };
  auto point = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    return Vector3d(g.origin + g.cell * Vector3d(double(i), double(j), double(k)));
  };

  const std::vector<double> value = grid_values(field, g);

  RawSurface out;
  std::unordered_map<std::int64_t, unsigned> edge_vertex;
  edge_vertex.reserve(1 << 16);
  for (std::int64_t k = 0; k + 1 < nz; ++k)
    for (std::int64_t j = 0; j + 1 < ny; ++j)
      for (std::int64_t i = 0; i + 1 < nx; ++i) {
        double f[8];
        int inside = 0;
        for (int c = 0; c < 8; ++c) {
          f[c] = value[index(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1))];
          if (f[c] < 0.0) inside |= 1 << c;
        }
        if (inside == 0 || inside == 255) continue;

        // Directed segments: from where the face boundary (counter-clockwise)
        // enters the inside to where it leaves it.
        int next[12];
        std::fill(std::begin(next), std::end(next), -1);
        for (int face = 0; face < 6; ++face) {
          double fv[4];
          bool in[4];
          int crossings = 0;
          for (int m = 0; m < 4; ++m) fv[m] = f[T.face_corners[face][m]], in[m] = fv[m] < 0.0;
          for (int m = 0; m < 4; ++m) crossings += in[m] != in[(m + 1) % 4];
          if (crossings == 0) continue;
          // Four: is the inside joined across the face? The bilinear interpolant's saddle says.
          const bool joined =
              crossings == 4 && (fv[0] * fv[2] - fv[1] * fv[3]) / (fv[0] + fv[2] - fv[1] - fv[3]) < 0.0;
          for (int m = 0; m < 4; ++m) {
            if (in[m] || !in[(m + 1) % 4]) continue;  // not entering here
            int leave = (m + 1) % 4;                  // separated: the leave that follows
            if (crossings == 4) {
              if (joined) leave = (m + 3) % 4;        // joined: the leave before
            } else {
              while (!(in[leave] && !in[(leave + 1) % 4])) leave = (leave + 1) % 4;
            }
            next[T.face_edges[face][m]] = T.face_edges[face][leave];
          }
        }

        auto vertex_on = [&](int e) {
          const int a = T.edge_corners[e][0], b = T.edge_corners[e][1], axis = T.edge_axis[e];
          const std::int64_t gi = i + (a & 1), gj = j + (a >> 1 & 1), gk = k + (a >> 2 & 1);
          const auto [it, added] = edge_vertex.try_emplace(index(gi, gj, gk) * 3 + axis, 0u);
          if (added) {
            // Keep vertices off the grid corners so that no triangle degenerates.
            const double t = std::clamp(f[a] / (f[a] - f[b]), 1e-3, 1.0 - 1e-3);
            Vector3d p = point(gi, gj, gk);
            p[axis] += t * g.cell;
            it->second = static_cast<unsigned>(out.positions.size());
            out.positions.push_back(p);
          }
          return it->second;
        };

        bool used[12] = {};
        for (int e0 = 0; e0 < 12; ++e0) {
          if (next[e0] < 0 || used[e0]) continue;
          int edges[12];
          unsigned loop[12];
          int n = 0;
          for (int e = e0; !used[e]; e = next[e]) {
            used[e] = true;
            edges[n] = e;
            loop[n++] = vertex_on(e);
          }
          if (n == 3) {
            out.triangles.push_back({loop[0], loop[1], loop[2]});
            continue;
          }
          // A fan from the apex that makes the best triangles, with no
          // diagonal between two points of one cube face (a neighbouring cube
          // could use the same pair) and no triangle turned against the loop.
          Vector3d normal = Vector3d::Zero();
          for (int m = 0; m < n; ++m) normal += out.positions[loop[m]].cross(out.positions[loop[(m + 1) % n]]);
          int best = -1;
          double best_quality = 0.0;
          for (int apex = 0; apex < n; ++apex) {
            double worst = 1.0;
            for (int m = 1; m + 1 < n && worst > 0.0; ++m) {
              const int b = (apex + m) % n, c = (apex + m + 1) % n;
              if (m >= 2 && T.share_face[edges[apex]][edges[b]]) worst = 0.0;
              const Vector3d &pa = out.positions[loop[apex]], &pb = out.positions[loop[b]], &pc = out.positions[loop[c]];
              if ((pb - pa).cross(pc - pa).dot(normal) <= 0.0) worst = 0.0;
              worst = std::min(worst, triangle_quality(pa, pb, pc));
            }
            if (worst > best_quality) best = apex, best_quality = worst;
          }
          if (best >= 0) {
            for (int m = 1; m + 1 < n; ++m)
              out.triangles.push_back({loop[best], loop[(best + m) % n], loop[(best + m + 1) % n]});
            continue;
          }
          // Otherwise a fan around the loop's centre, pulled onto the surface.
          Vector3d c = Vector3d::Zero();
          for (int m = 0; m < n; ++m) c += out.positions[loop[m]];
          c /= double(n);
          for (int step = 0; step < 2; ++step) {
            const Vector3d gr = field.gradient(c, 0.05 * g.cell);
            if (gr.squaredNorm() < 1e-6) break;
            c -= std::clamp(field.distance(c), -0.5 * g.cell, 0.5 * g.cell) * gr / gr.squaredNorm();
          }
          const unsigned centre = static_cast<unsigned>(out.positions.size());
          out.positions.push_back(c);
          for (int m = 0; m < n; ++m) out.triangles.push_back({loop[m], loop[(m + 1) % n], centre});
        }
      }
  return out;
}

// Marching cubes leaves slivers where the surface passes near a grid
// corner. Edges shorter than `shortest` are collapsed, shortest first, each
// only if the surface stays a closed 2-manifold (the link condition: the two
// ends share exactly the two neighbours of the edge's triangles) and no
// triangle around it turns over or becomes a sliver; the merged vertex goes
// back onto the surface. Each pass collapses an independent set (no two
// collapses touch the same one-ring), in a fixed order: deterministic.
void simplify(RawSurface& mesh, const Field& field, double shortest, double cell) {
  for (int pass = 0; pass < 4; ++pass) {
    const std::size_t nv = mesh.positions.size(), nt = mesh.triangles.size();
    std::vector<unsigned> first(nv + 1, 0), incident(3 * nt);
    for (const auto& t : mesh.triangles)
      for (unsigned v : t) ++first[v + 1];
    for (std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
    {
      std::vector<unsigned> fill(first.begin(), first.end() - 1);
      for (unsigned t = 0; t < nt; ++t)
        for (unsigned v : mesh.triangles[t]) incident[fill[v]++] = t;
    }
    struct Edge {
      double length;
      unsigned a, b;
    };
    std::vector<Edge> edges;
    for (const auto& t : mesh.triangles)
      for (int e = 0; e < 3; ++e) {
        const unsigned a = t[e], b = t[(e + 1) % 3];
        const double l = (mesh.positions[a] - mesh.positions[b]).norm();
        if (a < b && l < shortest) edges.push_back({l, a, b});
      }
    std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
      return x.length != y.length ? x.length < y.length : x.a != y.a ? x.a < y.a : x.b < y.b;
    });

    std::vector<char> locked(nv, 0), dead_vertex(nv, 0), dead_triangle(nt, 0);
    std::vector<unsigned> ring_a, ring_b, shared;
    auto ring = [&](unsigned v, std::vector<unsigned>& out) {
      out.clear();
      for (unsigned i = first[v]; i < first[v + 1]; ++i)
        for (unsigned w : mesh.triangles[incident[i]])
          if (w != v) out.push_back(w);
      std::sort(out.begin(), out.end());
      out.erase(std::unique(out.begin(), out.end()), out.end());
    };
    int collapsed = 0;
    for (const Edge& e : edges) {
      if (locked[e.a] || locked[e.b]) continue;
      ring(e.a, ring_a);
      ring(e.b, ring_b);
      shared.clear();
      std::set_intersection(ring_a.begin(), ring_a.end(), ring_b.begin(), ring_b.end(), std::back_inserter(shared));
      if (shared.size() != 2 || ring_a.size() < 4 || ring_b.size() < 4) continue;
      // The merged vertex: the midpoint, pulled onto the surface.
      Vector3d p = 0.5 * (mesh.positions[e.a] + mesh.positions[e.b]);
      for (int step = 0; step < 2; ++step) {
        const Vector3d g = field.gradient(p, 0.05 * cell);
        if (g.squaredNorm() < 1e-6) break;
        p -= std::clamp(field.distance(p), -0.25 * cell, 0.25 * cell) * g / g.squaredNorm();
      }
      bool ok = true;
      for (unsigned end : {e.a, e.b})
        for (unsigned i = first[end]; i < first[end + 1] && ok; ++i) {
          const auto& t = mesh.triangles[incident[i]];
          if ((t[0] == e.a || t[1] == e.a || t[2] == e.a) && (t[0] == e.b || t[1] == e.b || t[2] == e.b)) continue;
          std::array<Vector3d, 3> q;
          for (int k = 0; k < 3; ++k) q[k] = t[k] == end ? p : mesh.positions[t[k]];
          const Vector3d before = (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
          const Vector3d after = (q[1] - q[0]).cross(q[2] - q[0]);
          ok = after.dot(before) > 0.5 * after.norm() * before.norm() && triangle_quality(q[0], q[1], q[2]) > 0.15;
        }
      if (!ok) continue;
      mesh.positions[e.a] = p;
      for (unsigned i = first[e.b]; i < first[e.b + 1]; ++i) {
        auto& t = mesh.triangles[incident[i]];
        bool has_a = false;
        for (unsigned& v : t) has_a |= v == e.a;
        if (has_a) dead_triangle[incident[i]] = 1;
        for (unsigned& v : t)
          if (v == e.b) v = e.a;
      }
      dead_vertex[e.b] = 1;
      for (unsigned v : ring_a) locked[v] = 1;
      for (unsigned v : ring_b) locked[v] = 1;
      locked[e.a] = locked[e.b] = 1;
      ++collapsed;
    }
    // Compact, keeping the order.
    std::vector<unsigned> renumber(nv, 0);
    std::vector<Vector3d> positions;
    for (std::size_t v = 0; v < nv; ++v)
      if (!dead_vertex[v]) renumber[v] = static_cast<unsigned>(positions.size()), positions.push_back(mesh.positions[v]);
    std::vector<std::array<unsigned, 3>> triangles;
    for (std::size_t t = 0; t < nt; ++t)
      if (!dead_triangle[t])
        triangles.push_back({renumber[mesh.triangles[t][0]], renumber[mesh.triangles[t][1]], renumber[mesh.triangles[t][2]]});
    mesh.positions = std::move(positions);
    mesh.triangles = std::move(triangles);
    if (collapsed == 0) break;
  }
}

// Cuts a closed surface at a plane: keeps the part where
// (p - origin) . dir <= 0 among the vertices `region` selects (the others are
// kept whole), splitting the triangles that cross the plane. Vertices within
// `snap` of the plane are moved onto it first, so that no sliver is made.
// Returns the boundary loop this opens, in the direction the kept triangles
// run its edges. Unreferenced vertices stay until compact().
std::vector<unsigned> cut(RawSurface& mesh, const Vector3d& origin, const Vector3d& dir, const std::vector<char>& region,
                          double snap) {
  std::vector<double> side(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    side[v] = (mesh.positions[v] - origin).dot(dir);
    if (region[v] && std::abs(side[v]) < snap) mesh.positions[v] -= side[v] * dir, side[v] = 0.0;
  }
  std::unordered_map<std::uint64_t, unsigned> split;
  auto split_vertex = [&](unsigned a, unsigned b) {
    const std::uint64_t key = std::uint64_t(std::min(a, b)) << 32 | std::max(a, b);
    const auto [it, added] = split.try_emplace(key, 0u);
    if (added) {
      const double t = side[a] / (side[a] - side[b]);
      it->second = static_cast<unsigned>(mesh.positions.size());
      mesh.positions.push_back(mesh.positions[a] + t * (mesh.positions[b] - mesh.positions[a]));
      side.push_back(0.0);
    }
    return it->second;
  };
  std::vector<std::array<unsigned, 3>> kept;
  for (const auto& t : mesh.triangles) {
    if (!region[t[0]] || !region[t[1]] || !region[t[2]]) {
      kept.push_back(t);
      continue;
    }
    unsigned polygon[4];
    int n = 0;
    for (int e = 0; e < 3; ++e) {  // Sutherland-Hodgman against one plane
      const unsigned a = t[e], b = t[(e + 1) % 3];
      if (side[a] <= 0.0) polygon[n++] = a;
      if ((side[a] < 0.0 && side[b] > 0.0) || (side[a] > 0.0 && side[b] < 0.0)) polygon[n++] = split_vertex(a, b);
    }
    for (int k = 1; k + 1 < n; ++k) kept.push_back({polygon[0], polygon[k], polygon[k + 1]});
  }
  mesh.triangles = std::move(kept);

  // The new boundary: directed edges on the plane whose reverse no kept
  // triangle has (an earlier cut's boundary is not this one's).
  std::vector<char> on_plane(mesh.positions.size(), 0);
  for (std::size_t v = 0; v < on_plane.size(); ++v) on_plane[v] = side[v] == 0.0 && (v >= region.size() || region[v]);
  std::unordered_map<std::uint64_t, unsigned> directed;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) directed[std::uint64_t(t[e]) << 32 | t[(e + 1) % 3]] = t[(e + 1) % 3];
  std::unordered_map<unsigned, unsigned> next;
  unsigned start = ~0u;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) {
      const unsigned a = t[e], b = t[(e + 1) % 3];
      if (on_plane[a] && on_plane[b] && !directed.count(std::uint64_t(b) << 32 | a)) {
        next[a] = b;
        start = std::min(start, a);
      }
    }
  std::vector<unsigned> loop;
  if (next.empty()) return loop;
  for (unsigned v = start; loop.size() <= next.size();) {
    loop.push_back(v);
    const auto it = next.find(v);
    if (it == next.end()) break;
    v = it->second;
    if (v == start) break;
  }
  if (loop.size() != next.size())
    throw std::logic_error("body mesh: the wrist cut did not open a single loop");  // not seen at any size
  return loop;
}

// Drops unreferenced vertices, keeping the order; `loops` are renumbered.
void compact(RawSurface& mesh, std::vector<std::vector<unsigned>*> loops) {
  std::vector<unsigned> renumber(mesh.positions.size(), ~0u);
  for (const auto& t : mesh.triangles)
    for (unsigned v : t) renumber[v] = 0;
  std::vector<Vector3d> positions;
  for (std::size_t v = 0; v < renumber.size(); ++v)
    if (renumber[v] == 0) renumber[v] = static_cast<unsigned>(positions.size()), positions.push_back(mesh.positions[v]);
  for (auto& t : mesh.triangles)
    for (unsigned& v : t) v = renumber[v];
  for (auto* loop : loops)
    for (unsigned& v : *loop) v = renumber[v];
  mesh.positions = std::move(positions);
}

// Closes a cut with a fan round a new vertex at `centre` (on the plane);
// returns that vertex.
unsigned cap(RawSurface& mesh, const std::vector<unsigned>& loop, const Vector3d& centre) {
  const unsigned c = static_cast<unsigned>(mesh.positions.size());
  mesh.positions.push_back(centre);
  for (std::size_t i = 0; i < loop.size(); ++i) mesh.triangles.push_back({loop[(i + 1) % loop.size()], loop[i], c});
  return c;
}

// Joins two boundary loops round the same tube (`a` cut from one side, `b`
// from the other) with a strip of triangles that advances round the axis by
// angle, taking the next vertex of whichever loop comes first. Every loop
// edge is used once, in the opposite direction to its triangle, so the
// surface is closed again.
void zip(const std::vector<Vector3d>& positions, std::vector<unsigned> a, std::vector<unsigned> b, const Vector3d& centre,
         const Vector3d& axis, std::vector<std::array<unsigned, 3>>& out) {
  const Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  const double two_pi = 2.0 * 3.14159265358979323846;
  auto angle = [&](unsigned v) {
    const Vector3d d = positions[v] - centre;
    const double t = std::atan2(d.dot(e2), d.dot(e1));
    return t < 0.0 ? t + two_pi : t;
  };
  const std::vector<unsigned> a_as_cut = a;
  // Both loops counter-clockwise about the axis, from their smallest angle.
  for (auto* loop : {&a, &b}) {
    double area = 0.0;
    for (std::size_t i = 0; i < loop->size(); ++i) {
      const Vector3d p = positions[(*loop)[i]] - centre, q = positions[(*loop)[(i + 1) % loop->size()]] - centre;
      area += p.cross(q).dot(axis);
    }
    if (area < 0.0) std::reverse(loop->begin(), loop->end());
    std::size_t first = 0;
    for (std::size_t i = 1; i < loop->size(); ++i)
      if (angle((*loop)[i]) < angle((*loop)[first])) first = i;
    std::rotate(loop->begin(), loop->begin() + first, loop->end());
  }
  const std::size_t na = a.size(), nb = b.size(), first_new = out.size();
  auto unwrapped = [&](const std::vector<unsigned>& loop, std::size_t i) {
    return i >= loop.size() ? angle(loop[i % loop.size()]) + two_pi : angle(loop[i]);
  };
  for (std::size_t i = 0, j = 0; i < na || j < nb;) {
    if (j >= nb || (i < na && unwrapped(a, i + 1) <= unwrapped(b, j + 1))) {
      out.push_back({a[i % na], a[(i + 1) % na], b[j % nb]});
      ++i;
    } else {
      out.push_back({a[i % na], b[(j + 1) % nb], b[j % nb]});
      ++j;
    }
  }
  // Orient the strip against the cut triangles: a's edges must run backwards in it.
  const unsigned from = a_as_cut[0], to = a_as_cut[1];
  bool same = false;
  for (std::size_t t = first_new; t < out.size(); ++t)
    for (int e = 0; e < 3; ++e) same |= out[t][e] == from && out[t][(e + 1) % 3] == to;
  if (same)
    for (std::size_t t = first_new; t < out.size(); ++t) std::swap(out[t][1], out[t][2]);
}

// ---------------------------------------------------------------------------
// The virtual human's shape.

struct Parts {
  const Body& body;
  BodyState bind;
  int helper_base;  // bone id of r_forearm_twist_1; then _2, _3, l_..._1, ...

  explicit Parts(const Body& b) : body(b), bind(b), helper_base(b.joint_count()) { forward_kinematics(body, bind); }
  int bone(const std::string& joint) const { return body.joint(joint); }
  int twist_helper(char side, int i) const { return helper_base + (side == 'r' ? 0 : 3) + i - 1; }
  Vector3d at(const std::string& joint) const { return bind.world_from_joint[body.joint(joint)].translation(); }
  Vector3d end_of(const std::string& joint) const {
    const JointId j = body.joint(joint);
    return bind.world_from_joint[j] * body.segment_end(j);
  }
  double stature() const { return body.measurements().stature; }
  double hand_length() const { return body.measurements().hand_length; }
  double hand_breadth() const { return body.measurements().hand_breadth; }
  // The forearm's half thickness (palm to back) and half breadth at the
  // wrist: in proportion to the hand, but not so thick that a large hand's
  // wrist reaches the thigh of a small body.
  double wrist_rx() const { return std::min(0.21 * hand_breadth(), 0.016 * stature()); }
  double wrist_rz() const { return std::min(0.31 * hand_breadth(), 0.024 * stature()); }
  // Where the body's forearm is cut (sigma, m past the wrist; before it,
  // where the body's field is the arm sweep alone): capped, over the hand's
  // inset cuff; or, joining the wrists, a little further back, with the
  // hand's cuff cut at hand_cut and a strip between them.
  double body_cut(bool join) const { return (join ? -1.0 : -0.5) * wrist_rx(); }
  double hand_cut() const { return -0.7 * wrist_rx(); }
  double cuff_inset() const { return 0.1 * wrist_rx(); }

  // Shoulder to a little past the wrist, in one sweep (the arm hangs
  // straight at the bind pose), so the elbow has no ring; its weights go from
  // the upper arm through the elbow and the twist helpers to the wrist. The
  // same sweep is the body's arm and the hand's cuff.
  Sweep arm(char side) const {
    const std::string s(1, side);
    const double S = stature(), rx = wrist_rx(), rz = wrist_rz();
    const Vector3d shoulder = at(s + "_shoulder"), elbow = at(s + "_elbow"), wrist = at(s + "_radiocarpal");
    const Vector3d dir = (wrist - elbow).normalized();
    const double upper = (elbow - shoulder).norm(), fore = (wrist - elbow).norm(), past = 1.6 * rx;
    const double total = upper + fore + past;
    auto at_s = [&](double d) { return d / total; };
    Sweep f = sweep(shoulder, wrist + past * dir, Vector3d::UnitZ(),
                    {{0.0, 0.024 * S, 0.026 * S},
                     {at_s(0.45 * upper), 0.023 * S, 0.026 * S},
                     {at_s(upper), 0.020 * S, 0.019 * S},
                     {at_s(upper + 0.25 * fore), 0.021 * S, 0.022 * S},
                     {at_s(upper + fore), rx, rz},
                     {1.0, 0.85 * rx, 1.05 * rz}},
                    0.020 * S, 0.85 * rx, bone(s + "_shoulder"));
    const double band = 0.025 * S;  // the elbow bends over twice this
    f.stations = {{0.0, bone(s + "_shoulder")},
                  {upper - band, bone(s + "_shoulder")},
                  {upper + band, bone(s + "_elbow")},
                  {upper + fore / 3.0, twist_helper(side, 1)},
                  {upper + 2.0 * fore / 3.0, twist_helper(side, 2)},
                  {upper + fore, twist_helper(side, 3)}};
    return f;
  }
};

// Sizes are fractions of the stature S (trunk and limbs) or of the hand's
// length L and breadth B, placed on the bind-pose joints, so that every body
// gets its own proportions. Right side at -X; sx = -1 there.
int build_body(Field& f, const Parts& P) {
  const double S = P.stature();
  const Vector3d Y = Vector3d::UnitY(), Z = Vector3d::UnitZ();
  auto at_height = [&](double x, double y, double z) { return Vector3d(x * S, y * S, z * S); };

  // Trunk: one loft from the crotch to the shoulders, wider than deep, the
  // buttocks back and the chest forward; its weight ramps from pelvis to
  // lumbar to thoracic spine. The trapezius runs from the neck to each
  // shoulder (its weight from the chest to the clavicle).
  const double y0 = 0.495, y1 = 0.790;
  auto level = [&](double y) { return (y - y0) / (y1 - y0); };
  Sweep torso = sweep(at_height(0, y0, 0), at_height(0, y1, 0), Z,
                      {{level(0.495), 0.074 * S, 0.054 * S, 0, -0.010 * S},
                       {level(0.530), 0.085 * S, 0.062 * S, 0, -0.010 * S},
                       {level(0.565), 0.086 * S, 0.060 * S, 0, -0.006 * S},
                       {level(0.615), 0.079 * S, 0.054 * S, 0, -0.001 * S},
                       {level(0.680), 0.082 * S, 0.057 * S, 0, 0.004 * S},
                       {level(0.735), 0.087 * S, 0.061 * S, 0, 0.007 * S},
                       {level(0.765), 0.086 * S, 0.059 * S, 0, 0.006 * S},
                       {level(0.790), 0.083 * S, 0.056 * S, 0, 0.004 * S}},
                      0.035 * S, 0.050 * S, P.bone("sacroiliac"));
  torso.stations = {{(0.550 - y0) * S, P.bone("sacroiliac")},
                    {(0.655 - y0) * S, P.bone("vl1")},
                    {(0.765 - y0) * S, P.bone("vt6")}};
  std::vector<std::pair<int, Blend>> trunk{{f.add(std::move(torso)), {}}};
  for (char side : {'r', 'l'}) {
    const double sx = side == 'r' ? -1.0 : 1.0;
    Sweep t = sweep(at_height(0, 0.832, -0.010), at_height(sx * 0.098, 0.826, -0.004), Y,
                    {{0, 0.030 * S, 0.022 * S}, {1, 0.026 * S, 0.018 * S}}, 0.022 * S, 0.020 * S, P.bone("vt6"));
    t.stations = {{0.3 * t.length, P.bone("vt6")}, {t.length, P.bone(std::string(1, side) + "_sternoclavicular")}};
    trunk.push_back({f.add(std::move(t)), {0.030 * S}});
  }
  // Neck and head: cranium, jaw, nose.
  const int neck = f.add(sweep(at_height(0, 0.800, -0.010), at_height(0, 0.890, 0.002), Z,
                               {{0, 0.031 * S, 0.034 * S}, {1, 0.029 * S, 0.031 * S}}, 0.030 * S, 0.030 * S, P.bone("vc7")));
  const int skull = P.bone("skullbase");
  const int cranium = f.add(ellipsoid(at_height(0, 0.938, 0.002), Y, Z, 0.046 * S, 0.056 * S, 0.062 * S, skull));
  const int jaw = f.add(ellipsoid(at_height(0, 0.900, 0.020), Y, Z, 0.037 * S, 0.042 * S, 0.036 * S, skull));
  const int nose = f.add(sweep(at_height(0, 0.935, 0.054), at_height(0, 0.918, 0.062), Z, {{0, 0.0060 * S, 0.0065 * S}},
                               0.0065 * S, 0.0065 * S, skull));
  const int head = f.group({{cranium, {}}, {jaw, {0.015 * S}}, {nose, {0.006 * S}}});
  trunk.push_back({neck, joint_blend(0.020 * S, 0.030 * S)});
  trunk.push_back({head, joint_blend(0.015 * S, 0.030 * S)});
  std::vector<std::pair<int, Blend>> whole{{f.group(std::move(trunk)), {}}};

  for (char side : {'r', 'l'}) {
    const std::string s(1, side);
    const double sx = side == 'r' ? -1.0 : 1.0;
    // Arm: deltoid and the arm sweep (ending inside the hand).
    const Vector3d shoulder = P.at(s + "_shoulder");
    const int deltoid =
        f.add(ellipsoid(shoulder - 0.006 * S * Y, Y, Z, 0.024 * S, 0.030 * S, 0.034 * S, P.bone(s + "_shoulder")));
    const int arm = f.group({{deltoid, {}}, {f.add(P.arm(side)), {0.012 * S}}});
    // Into the trunk only around the shoulder: the arm hangs 2 cm from the chest.
    whole.push_back({arm, {0.012 * S, shoulder - 0.020 * S * Y, 0.085 * S, sx, 0.020 * S, 0.045 * S}});
  }
  for (char side : {'r', 'l'}) {
    const std::string s(1, side);
    const double sx = side == 'r' ? -1.0 : 1.0;
    // Leg: thigh, calf with its gastrocnemius, foot (heel to ball, ball to toes) flat on the floor.
    const Vector3d hip = P.at(s + "_hip"), knee = P.at(s + "_knee"), ankle = P.at(s + "_talocrural");
    // Hip to ankle in one sweep (straight at the bind pose): no ring at the knee.
    const Vector3d top = hip + S * Vector3d(0, 0.010, -0.004);
    const double thigh_length = (knee - top).norm(), total = thigh_length + (ankle - knee).norm();
    const double at_knee = thigh_length / total, calf = 1.0 - at_knee;
    Sweep limb = sweep(top, ankle, Z,
                       {{0.0, 0.040 * S, 0.046 * S},
                        {0.3 * at_knee, 0.039 * S, 0.044 * S},
                        {at_knee, 0.030 * S, 0.031 * S},
                        {at_knee + 0.12 * calf, 0.027 * S, 0.029 * S},
                        {at_knee + 0.35 * calf, 0.026 * S, 0.029 * S},
                        {1.0, 0.0135 * S, 0.015 * S}},
                       0.030 * S, 0.014 * S, P.bone(s + "_hip"));
    const int calf_bone = P.bone(s + "_knee"), foot_bone = P.bone(s + "_talocrural");
    limb.stations = {{thigh_length - 0.03 * S, P.bone(s + "_hip")}, {thigh_length + 0.03 * S, calf_bone}};
    const int thigh = f.add(std::move(limb));
    const int gastrocnemius =
        f.add(ellipsoid(knee + S * Vector3d(0, -0.080, -0.010), Y, Z, 0.022 * S, 0.024 * S, 0.065 * S, calf_bone));
    const Vector3d heel(ankle.x(), 0.018 * S, -0.024 * S);
    const Vector3d ball(ankle.x() + sx * 0.004 * S, 0.013 * S, 0.072 * S);
    const Vector3d toe(ball.x(), 0.009 * S, 0.104 * S);
    const int foot = f.add(sweep(heel, ball, Y, {{0, 0.017 * S, 0.018 * S}, {1, 0.026 * S, 0.013 * S}}, 0.018 * S,
                                 0.013 * S, foot_bone));
    const int toes = f.add(sweep(ball, toe, Y, {{0, 0.026 * S, 0.013 * S}, {1, 0.022 * S, 0.009 * S}}, 0.013 * S,
                                 0.010 * S, foot_bone));
    const int leg = f.group({{thigh, {}},
                             {gastrocnemius, {0.014 * S}},
                             {foot, joint_blend(0.010 * S, 0.020 * S)},
                             {toes, {0.008 * S}}});
    // Into the pelvis only around the hip, and not across the midline.
    whole.push_back({leg, {0.020 * S, hip, 0.130 * S, sx, 0.006 * S, 0.040 * S}});
  }
  return f.branches(std::move(whole));
}

// One hand, on its own grid: the cuff, palm (carpus, four metacarpals,
// hypothenar), thumb (metacarpal in the thenar, two phalanges) and four
// fingers of three phalanges. Each finger blends into the palm only within
// two finger radii of its knuckle, so neighbours stay apart.
struct HandBuild {
  int root = -1;
  Box grid_box;  // the hand without the forearm beyond the cuff
};

HandBuild build_hand(Field& f, const Parts& P, char side, double cell, bool join) {
  const std::string s(1, side);
  const double sx = side == 'r' ? -1.0 : 1.0;
  const double L = P.hand_length(), B = P.hand_breadth();
  const double rf = P.body.segment_radius(P.body.joint(s + "_metacarpophalangeal_2"));
  const Vector3d D = -Vector3d::UnitY(), R = Vector3d::UnitZ(), palmar(-sx, 0.0, 0.0);
  const Vector3d wrist = P.at(s + "_radiocarpal");
  const int carpal_bone = P.bone(s + "_radiocarpal");
  Box box;
  auto add = [&](Sweep sw) {
    const int id = f.add(std::move(sw));
    box.extend(f.box(id));
    return id;
  };

  Sweep cuff_sweep = P.arm(side);
  // The cuff: the arm sweep from a little behind the cut (or, under the
  // capped forearm, a finger radius behind it), rounded off there.
  const double rx = P.wrist_rx();
  const Vector3d distal = (wrist - P.at(s + "_elbow")).normalized();
  const double back = join ? P.hand_cut() - 3.0 * cell : P.body_cut(false) - 0.6 * rx;
  cuff_sweep.start = (wrist + back * distal - cuff_sweep.a).dot(cuff_sweep.w);
  cuff_sweep.cap_a = 0.8 * rx;
  if (!join) cuff_sweep.inset = {true, wrist, distal, P.cuff_inset(), P.body_cut(false), P.body_cut(false) + 0.6 * rx};
  const int cuff = f.add(std::move(cuff_sweep));
  {  // the cuff's extent, for the grid
    const Sweep& c = f.sweep_of(cuff);
    const auto section = c.profile.at(c.start);
    const double r = std::max({section[0], section[1], c.profile.y.back()[0], c.profile.y.back()[1]});
    Box b(Vector3d(c.a + (c.start - c.cap_a) * c.w));
    b.extend(Vector3d(c.a + (c.length + c.cap_b) * c.w));
    b.min().array() -= r;
    b.max().array() += r;
    box.extend(b);
  }

  const Vector3d lift = 0.01 * B * palmar;  // the palm's pad: thicker on the palmar side
  std::vector<std::pair<int, Blend>> palm{
      {add(sweep(wrist + 0.6 * P.wrist_rx() * D + lift, wrist + 0.156 * L * D + lift, palmar,
                 {{0, 0.28 * B, 0.17 * B}, {1, 0.34 * B, 0.16 * B}}, 0.5 * P.wrist_rx(), 0.10 * B, carpal_bone)),
       {}}};
  for (int n = 2; n <= 5; ++n) {
    const Vector3d mcp = P.at(s + "_metacarpophalangeal_" + std::to_string(n));
    const double along = (mcp - wrist).dot(D), across = (mcp - wrist).dot(R);
    palm.push_back({add(sweep(wrist + 0.16 * along * D + 0.65 * across * R + lift, mcp - 0.55 * rf * D + lift, palmar,
                              {{0, 0.14 * B, 0.165 * B}, {1, 0.135 * B, 0.125 * B}}, 0.10 * B, 0.9 * rf, carpal_bone)),
                    {0.09 * B}});
  }
  {
    const Vector3d mcp5 = P.at(s + "_metacarpophalangeal_5");
    const Vector3d centre = wrist + 0.45 * (mcp5 - wrist).dot(D) * D - 0.30 * B * R + 0.05 * B * palmar;
    palm.push_back({add(ellipsoid(centre, D, palmar, 0.10 * B, 0.11 * B, 0.17 * L, carpal_bone)), {0.09 * B}});
  }
  // The wrist bends over a band wider than the cuff's fillet.
  std::vector<std::pair<int, Blend>> wrist_and_palm{{cuff, {}}, {f.group(std::move(palm)), joint_blend(0.08 * B, 0.12 * B)}};

  // Thumb.
  {
    const Vector3d cmc = P.at(s + "_carpometacarpal_1"), mcp = P.at(s + "_metacarpophalangeal_1");
    const Vector3d ip = P.at(s + "_carpal_interphalangeal_1"), tip = P.end_of(s + "_carpal_interphalangeal_1");
    // The metacarpal starts slim (the CMC lies at the wrist's radial edge)
    // and fills out into the thenar eminence.
    const int meta = add(sweep(cmc, mcp, palmar,
                               {{0, 0.80 * rf, 0.80 * rf}, {0.5, 1.10 * rf, 1.05 * rf}, {1, 1.05 * rf, 1.0 * rf}},
                               0.6 * rf, 1.0 * rf, P.bone(s + "_carpometacarpal_1")));
    const int thenar = add(ellipsoid(cmc + 0.5 * (mcp - cmc) + 0.07 * B * palmar - 0.10 * B * R, mcp - cmc, palmar,
                                     0.16 * B, 0.12 * B, 0.36 * (mcp - cmc).norm(), P.bone(s + "_carpometacarpal_1")));
    const int phalanges = add(digit({mcp, ip, tip}, {P.bone(s + "_metacarpophalangeal_1"), P.bone(s + "_carpal_interphalangeal_1")},
                                    {1.12 * rf, 0.98 * rf, 1.02 * rf, 0.97 * rf, 0.92 * rf}, 1.05, 0.90, palmar, 0.6 * rf));
    const int thumb = f.group({{meta, {}}, {thenar, {0.05 * B}}, {phalanges, joint_blend(0.1 * rf, 0.8 * rf)}});
    // Blended with the palm (not a branch): the thenar's weights spread over
    // the radial palm, wider than its fillet.
    Blend blend{0.10 * B, cmc + 0.3 * (mcp - cmc), 0.7 * B};
    blend.weight_k = 0.15 * B;
    wrist_and_palm.push_back({thumb, blend});
  }
  std::vector<std::pair<int, Blend>> hand{{f.group(std::move(wrist_and_palm)), {}}};
  // Fingers 2-5 (the little finger is the slimmest).
  const double girth[] = {0, 0, 1.0, 1.03, 0.96, 0.84};
  for (int n = 2; n <= 5; ++n) {
    const std::string k = std::to_string(n);
    const std::string mcp_name = s + "_metacarpophalangeal_" + k, pip_name = s + "_carpal_proximal_interphalangeal_" + k,
                      dip_name = s + "_carpal_distal_interphalangeal_" + k;
    const Vector3d mcp = P.at(mcp_name), pip = P.at(pip_name), dip = P.at(dip_name), tip = P.end_of(dip_name);
    const double r = rf * girth[n];
    const int finger = add(digit({mcp, pip, dip, tip}, {P.bone(mcp_name), P.bone(pip_name), P.bone(dip_name)},
                                 {1.0 * r, 0.88 * r, 0.90 * r, 0.80 * r, 0.81 * r, 0.75 * r, 0.72 * r}, 0.92, 1.0, palmar,
                                 0.6 * r));
    // A branch of the palm, blended within two finger radii of its knuckle;
    // the knuckle's skin takes the MCP's weight over a wider band.
    hand.push_back({finger, {0.07 * B, mcp, 2.0 * r, 0.0, 0.0, 1.2 * r}});
  }
  HandBuild out;
  out.root = f.branches(std::move(hand));
  out.grid_box = box;
  out.grid_box.min().array() -= 0.025 * B;  // the largest fillet bulge
  out.grid_box.max().array() += 0.025 * B;
  return out;
}

std::vector<SkinBone> make_bones(const Body& body) {
  std::vector<SkinBone> bones;
  for (JointId j = 0; j < body.joint_count(); ++j) {
    SkinBone b;
    b.name = body.joint_name(j);
    b.joint = j;
    bones.push_back(std::move(b));
  }
  for (char side : {'r', 'l'}) {
    const std::string s(1, side);
    const JointId wrist = body.joint(s + "_radiocarpal");
    const DofId twist = body.dof(s + "_radiocarpal.twist");
    for (int i = 1; i <= 3; ++i) {
      SkinBone b;
      b.name = s + "_forearm_twist_" + std::to_string(i);
      b.joint = wrist;
      b.twist = twist;
      b.twist_share = i / 3.0;
      b.twist_axis = body.dof_axis(twist).normalized();  // the twist turns first, in the elbow's frame
      b.origin = body.offset(wrist) * (i / 3.0);
      bones.push_back(std::move(b));
    }
  }
  return bones;
}

// Up to four influences, largest first, summing to 1 in float.
void store_weights(Influences w, std::array<int, 4>& ids, std::array<float, 4>& weights) {
  std::array<int, kCarried> order{};
  for (int i = 0; i < w.count; ++i) {  // insertion sort: heaviest first, ties by bone id
    int j = i;
    for (; j > 0; --j) {
      const int o = order[j - 1];
      if (w.weight[o] > w.weight[i] || (w.weight[o] == w.weight[i] && w.bone[o] < w.bone[i])) break;
      order[j] = o;
    }
    order[j] = i;
  }
  const int n = std::min(w.count, 4);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += w.weight[order[i]];
  ids = {0, 0, 0, 0};
  weights = {0.0f, 0.0f, 0.0f, 0.0f};
  float rest = 0.0f;
  for (int i = 1; i < n; ++i) {
    ids[i] = w.bone[order[i]];
    weights[i] = static_cast<float>(w.weight[order[i]] / sum);
    rest += weights[i];
  }
  ids[0] = w.bone[order[0]];
  weights[0] = 1.0f - rest;
}

}  // namespace

SkinnedMesh make_body_mesh(const Body& body, const BodyMeshOptions& options) {
  const Parts parts(body);
  const Measurements& m = body.measurements();
  const double body_cell = options.scale_with_body ? options.body_cell * m.stature / kRefStature : options.body_cell;
  const double hand_cell =
      options.scale_with_body
          ? options.hand_cell * std::min(m.hand_length / kRefHandLength, m.hand_breadth / kRefHandBreadth)
          : options.hand_cell;

  Field body_field;
  body_field.finish(build_body(body_field, parts), body_cell);
  RawSurface body_raw = polygonize(body_field, grid_around(body_field.box(), body_cell, 2.0 * body_cell));
  simplify(body_raw, body_field, 0.5 * body_cell, body_cell);

  // Each hand on its own grid. Each forearm is cut before the wrist and
  // capped over the hand's cuff or, joining the wrists, joined to the
  // hand's cut cuff by a strip.
  const bool join = options.join_wrists;
  std::array<Field, 2> hand_field;
  std::array<RawSurface, 2> hand_raw;
  std::array<std::vector<unsigned>, 2> body_loop, hand_loop;
  std::vector<unsigned> caps;
  std::array<Vector3d, 2> wrist, distal;
  for (int h = 0; h < 2; ++h) {
    const char side = h == 0 ? 'r' : 'l';
    const std::string s(1, side);
    const HandBuild built = build_hand(hand_field[h], parts, side, hand_cell, join);
    hand_field[h].finish(built.root, hand_cell);
    hand_raw[h] = polygonize(hand_field[h], grid_around(built.grid_box, hand_cell, 2.0 * hand_cell));
    simplify(hand_raw[h], hand_field[h], 0.5 * hand_cell, hand_cell);

    wrist[h] = parts.at(s + "_radiocarpal");
    distal[h] = (wrist[h] - parts.at(s + "_elbow")).normalized();
    // The body's forearm: the vertices near this arm's axis past the cut.
    const Sweep arm = parts.arm(side);
    const Vector3d plane = wrist[h] + parts.body_cut(join) * distal[h];
    std::vector<char> forearm(body_raw.positions.size());
    for (std::size_t v = 0; v < forearm.size(); ++v) {
      const Vector3d q = body_raw.positions[v] - arm.a;
      const auto section = arm.profile.at(std::clamp(q.dot(arm.w), 0.0, arm.length));
      forearm[v] = std::hypot(q.dot(arm.u) / section[0], q.dot(arm.v) / section[1]) < 1.15 &&
                   (body_raw.positions[v] - plane).dot(distal[h]) > -3.0 * body_cell;
    }
    body_loop[h] = cut(body_raw, plane, distal[h], forearm, 0.1 * body_cell);
    if (join) {
      hand_loop[h] = cut(hand_raw[h], wrist[h] + parts.hand_cut() * distal[h], -distal[h],
                         std::vector<char>(hand_raw[h].positions.size(), 1), 0.1 * hand_cell);
      compact(hand_raw[h], {&hand_loop[h]});
    } else {
      caps.push_back(cap(body_raw, body_loop[h], plane));
    }
  }
  compact(body_raw, {&body_loop[0], &body_loop[1], &caps});

  SkinnedMesh mesh;
  mesh.bones = make_bones(body);
  auto append = [&](const std::string& name, const Field& field, const RawSurface& raw, double cell) {
    SkinSurface surface;
    surface.name = name;
    surface.first_vertex = static_cast<unsigned>(mesh.positions.size());
    surface.vertex_count = static_cast<unsigned>(raw.positions.size());
    surface.first_triangle = static_cast<unsigned>(mesh.triangles.size());
    surface.triangle_count = static_cast<unsigned>(raw.triangles.size());
    // Area-weighted face normals stand in where the gradient vanishes.
    std::vector<Vector3d> face_normal(raw.positions.size(), Vector3d::Zero());
    for (const auto& t : raw.triangles) {
      const Vector3d n = (raw.positions[t[1]] - raw.positions[t[0]]).cross(raw.positions[t[2]] - raw.positions[t[0]]);
      for (unsigned v : t) face_normal[v] += n;
    }
    for (std::size_t v = 0; v < raw.positions.size(); ++v) {
      const Vector3d& p = raw.positions[v];
      Vector3d n = field.gradient(p, 0.05 * cell);
      if (n.norm() < 0.1) n = face_normal[v];
      mesh.positions.push_back(p.cast<float>());
      mesh.normals.push_back(n.normalized().cast<float>());
      std::array<int, 4> ids;
      std::array<float, 4> weights;
      Influences w;
      field.influences(p, w);
      if (w.count == 0) w.add(0, 1.0);  // not reached: every skin point is on some sweep
      store_weights(w, ids, weights);
      mesh.bone_ids.push_back(ids);
      mesh.weights.push_back(weights);
    }
    for (const auto& t : raw.triangles)
      mesh.triangles.push_back({t[0] + surface.first_vertex, t[1] + surface.first_vertex, t[2] + surface.first_vertex});
    mesh.surfaces.push_back(surface);
  };
  append("body", body_field, body_raw, body_cell);
  for (std::size_t c = 0; c < caps.size(); ++c) mesh.normals[caps[c]] = distal[c].cast<float>();  // inside the arm
  for (int h = 0; h < 2; ++h) {
    if (!join) {
      append(h == 0 ? "r_hand" : "l_hand", hand_field[h], hand_raw[h], hand_cell);
      continue;
    }
    // The hand takes its wrist strip, made on its own copy of the body's
    // cut loop (so that the surfaces partition the vertices and each indexes
    // only its own), listed in `welds`. Both cuts lie where both fields are
    // the arm sweep alone, so a copy has its original's point and weights,
    // and the strip lies on the forearm's surface and moves with it.
    RawSurface& hand = hand_raw[h];
    const unsigned copies = static_cast<unsigned>(hand.positions.size());
    std::vector<unsigned> ring;
    for (unsigned v : body_loop[h]) {
      ring.push_back(static_cast<unsigned>(hand.positions.size()));
      hand.positions.push_back(body_raw.positions[v]);
    }
    zip(hand.positions, ring, hand_loop[h], wrist[h], distal[h], hand.triangles);
    append(h == 0 ? "r_hand" : "l_hand", hand_field[h], hand, hand_cell);
    const unsigned first = mesh.surfaces.back().first_vertex;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const unsigned from = body_loop[h][i], to = first + copies + static_cast<unsigned>(i);
      mesh.normals[to] = mesh.normals[from];
      mesh.welds.push_back({from, to});
    }
  }

  for (const Eigen::Isometry3d& t : bone_transforms(body, mesh, parts.bind)) mesh.inverse_bind.push_back(t.inverse());
  return mesh;
}

std::vector<Eigen::Isometry3d> bone_transforms(const Body& body, const SkinnedMesh& mesh, const BodyState& state) {
  std::vector<Eigen::Isometry3d> out;
  out.reserve(mesh.bones.size());
  for (const SkinBone& b : mesh.bones) {
    if (b.twist < 0) {
      out.push_back(state.world_from_joint[b.joint]);
      continue;
    }
    Eigen::Isometry3d t = state.world_from_joint[body.parent(b.joint)];
    t.translate(b.origin);
    t.rotate(Eigen::AngleAxisd(b.twist_share * state.q[b.twist], b.twist_axis));
    out.push_back(t);
  }
  return out;
}

void pose_mesh(const Body& body, const SkinnedMesh& mesh, const BodyState& state, std::vector<Eigen::Vector3f>& positions,
               std::vector<Eigen::Vector3f>& normals) {
  const std::vector<Eigen::Isometry3d> posed = bone_transforms(body, mesh, state);
  std::vector<Eigen::Matrix<double, 3, 4>> skin(posed.size());
  for (std::size_t b = 0; b < posed.size(); ++b) skin[b] = (posed[b] * mesh.inverse_bind[b]).matrix().topRows<3>();
  positions.resize(mesh.positions.size());
  normals.resize(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    Eigen::Matrix<double, 3, 4> m = Eigen::Matrix<double, 3, 4>::Zero();
    for (int i = 0; i < 4; ++i)
      if (mesh.weights[v][i] > 0.0f) m += double(mesh.weights[v][i]) * skin[mesh.bone_ids[v][i]];
    positions[v] = (m.leftCols<3>() * mesh.positions[v].cast<double>() + m.col(3)).cast<float>();
    normals[v] = (m.leftCols<3>() * mesh.normals[v].cast<double>()).normalized().cast<float>();
  }
}

}  // namespace prehend
