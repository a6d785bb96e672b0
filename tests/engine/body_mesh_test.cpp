// The skinned body mesh: closed, outward-facing 2-manifold skin (body and
// hands, or one surface with join_wrists), to scale, with valid weights that
// follow the skeleton (and do not collapse the forearm when it pronates),
// for any size of body and hand.

#include "prehend/engine/body_mesh.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "prehend/engine/anthropometry.h"
#include "test_support.h"

namespace prehend {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using test::kDeg;

struct Built {
  Body body;
  SkinnedMesh mesh;
};

// Building takes a few tenths of a second: once per size.
const Built& built(const Measurements& m = {}) {
  static std::map<std::array<double, 3>, std::unique_ptr<Built>> cache;
  auto& entry = cache[{m.stature, m.hand_length, m.hand_breadth}];
  if (!entry) {
    Body body = make_body(m);
    SkinnedMesh mesh = make_body_mesh(body);
    entry = std::make_unique<Built>(Built{std::move(body), std::move(mesh)});
  }
  return *entry;
}

BodyState bind_state(const Body& body) {
  BodyState state(body);
  forward_kinematics(body, state);
  return state;
}

Vector3d at(const Body& body, const BodyState& state, const std::string& joint) {
  return state.world_from_joint[body.joint(joint)].translation();
}

std::uint64_t edge_key(unsigned a, unsigned b) { return std::uint64_t(a) << 32 | b; }

// The mesh's triangles with each wrist copy welded to its body vertex.
std::vector<std::array<unsigned, 3>> welded(const SkinnedMesh& m) {
  std::vector<unsigned> to(m.positions.size());
  for (unsigned v = 0; v < to.size(); ++v) to[v] = v;
  for (const auto& [body, hand] : m.welds) to[hand] = body;
  std::vector<std::array<unsigned, 3>> out = m.triangles;
  for (auto& t : out)
    for (unsigned& v : t) v = to[v];
  return out;
}

// Once welded: every directed edge once and its reverse once (closed,
// consistently oriented, no edge shared by more than two triangles); every
// vertex but the welded copies used, its triangles one fan (no pinched
// vertex). Returns "" or the first problem.
std::string manifold_problem(const SkinnedMesh& m) {
  const std::vector<std::array<unsigned, 3>> triangles = welded(m);
  const std::size_t nv = m.positions.size();
  std::vector<char> copy(nv, 0);
  for (const auto& w : m.welds) copy[w[1]] = 1;
  std::unordered_map<std::uint64_t, int> directed;
  std::vector<std::vector<std::pair<unsigned, unsigned>>> fan(nv);  // (next, next-next) around each vertex
  for (const auto& t : triangles) {
    for (unsigned v : t)
      if (v >= nv) return "index out of range";
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return "degenerate triangle";
    for (int e = 0; e < 3; ++e) {
      ++directed[edge_key(t[e], t[(e + 1) % 3])];
      fan[t[e]].push_back({t[(e + 1) % 3], t[(e + 2) % 3]});
    }
  }
  for (const auto& [key, count] : directed) {
    if (count != 1) return "a directed edge used twice (orientation or non-manifold edge)";
    const auto reverse = directed.find((key << 32) | (key >> 32));
    if (reverse == directed.end() || reverse->second != 1) return "an edge without its opposite (a hole)";
  }
  for (std::size_t v = 0; v < nv; ++v) {
    if (copy[v]) continue;
    if (fan[v].empty()) return "an unused vertex";
    std::unordered_map<unsigned, unsigned> next;
    for (const auto& [a, b] : fan[v]) next[a] = b;
    std::size_t steps = 0;
    for (unsigned w = fan[v][0].first; steps <= fan[v].size();) {
      ++steps;
      w = next[w];
      if (w == fan[v][0].first) break;
    }
    if (steps != fan[v].size()) return "a vertex whose triangles make more than one fan";
  }
  return "";
}

// V - E + F once welded (2 for a sphere; closed surfaces add up).
long euler_characteristic(const SkinnedMesh& m) {
  return long(m.positions.size() - m.welds.size()) - long(3 * m.triangles.size() / 2) + long(m.triangles.size());
}

long euler_characteristic(const SkinSurface& s) {
  return long(s.vertex_count) - long(3 * s.triangle_count / 2) + long(s.triangle_count);
}

double signed_volume(const std::vector<Vector3f>& p, const SkinnedMesh& m) {
  double v = 0.0;
  for (const auto& t : m.triangles)
    v += p[t[0]].cast<double>().dot(p[t[1]].cast<double>().cross(p[t[2]].cast<double>())) / 6.0;
  return v;
}

// "" or the first problem with a vertex's weights.
std::string weight_problem(const SkinnedMesh& m) {
  if (m.bone_ids.size() != m.positions.size() || m.weights.size() != m.positions.size()) return "sizes";
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    double sum = 0.0;
    for (int i = 0; i < 4; ++i) {
      const float w = m.weights[v][i];
      if (!(w >= 0.0f && w <= 1.0f)) return "a weight outside [0, 1]";
      if (m.bone_ids[v][i] < 0 || m.bone_ids[v][i] >= int(m.bones.size())) return "a bone id out of range";
      if (i > 0 && w > m.weights[v][i - 1]) return "weights not largest first";
      sum += w;
    }
    if (std::abs(sum - 1.0) > 1e-5) return "weights not summing to 1";
  }
  return "";
}

char side_of(const std::string& bone) {
  return bone.size() > 2 && bone[1] == '_' && (bone[0] == 'r' || bone[0] == 'l') ? bone[0] : 0;
}

// 1-5 for the bones of a finger (thumb 1: CMC, MCP, IP), 0 otherwise.
int finger_of(const std::string& bone) {
  for (const char* joint : {"metacarpophalangeal_", "interphalangeal_", "carpometacarpal_"})
    if (bone.find(joint) != std::string::npos) return bone.back() - '0';
  return 0;
}

// "" or the first vertex influenced across the midline, or, on a finger
// (past the web: a third of the proximal phalanx beyond the MCP), by another
// finger's bones. The web and the skin over the knuckles may follow two
// neighbouring fingers, as real skin does.
std::string separation_problem(const Body& body, const SkinnedMesh& m) {
  BodyState bind(body);
  forward_kinematics(body, bind);
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const float x = m.positions[v].x();
    const std::string& heaviest = m.bones[m.bone_ids[v][0]].name;
    bool on_finger = false;
    if (const int f = finger_of(heaviest); f != 0) {
      const std::string first = std::string(1, heaviest[0]) + "_metacarpophalangeal_" + std::to_string(f);
      const JointId mcp = body.joint(first);
      const Vector3d base = bind.world_from_joint[mcp].translation();
      const Vector3d along = body.segment_end(mcp).normalized();  // joint frames are parallel to the body's at rest
      on_finger = (m.positions[v].cast<double>() - base).dot(along) > body.segment_length(mcp) / 3.0;
    }
    for (int i = 0; i < 4; ++i) {
      if (m.weights[v][i] <= 0.0f) continue;
      const std::string& bone = m.bones[m.bone_ids[v][i]].name;
      if ((x < 0.0f && side_of(bone) == 'l') || (x > 0.0f && side_of(bone) == 'r'))
        return "vertex at x = " + std::to_string(x) + " influenced by " + bone;
      if (on_finger && finger_of(bone) != 0 && finger_of(bone) != finger_of(heaviest))
        return "a vertex of " + heaviest + " influenced by " + bone;
    }
  }
  return "";
}

// Area of the mesh's cross-section by the plane through c normal to n,
// counting only triangles within `radius` of the line (c, n): each crossing
// triangle gives a segment, oriented by the triangle, and Green's theorem
// sums them without chaining them into loops.
double section_area(const std::vector<Vector3f>& p, const SkinnedMesh& m, const Vector3d& c, const Vector3d& n,
                    double radius) {
  double area = 0.0;
  for (const auto& t : m.triangles) {
    Vector3d q[3];
    double s[3];
    bool near = true;
    for (int k = 0; k < 3; ++k) {
      q[k] = p[t[k]].cast<double>();
      s[k] = (q[k] - c).dot(n);
      near = near && ((q[k] - c) - s[k] * n).norm() < radius;
    }
    if (!near) continue;
    Vector3d ends[2];
    int count = 0;
    for (int e = 0; e < 3; ++e) {
      const int a = e, b = (e + 1) % 3;
      if ((s[a] < 0.0) != (s[b] < 0.0)) ends[count++] = q[a] + s[a] / (s[a] - s[b]) * (q[b] - q[a]);
    }
    if (count != 2) continue;
    const Vector3d face = (q[1] - q[0]).cross(q[2] - q[0]);
    if ((ends[1] - ends[0]).dot(n.cross(face)) < 0.0) std::swap(ends[0], ends[1]);
    area += 0.5 * (ends[0] - c).cross(ends[1] - c).dot(n);
  }
  return area;
}

TEST(BodyMesh, IsThreeClosedConsistentlyOrientedTwoManifolds) {
  const SkinnedMesh& m = built().mesh;
  EXPECT_EQ(manifold_problem(m), "");
  EXPECT_TRUE(m.welds.empty());
  // Body and hands each one sphere: no handle (no arm grown onto the hip, no
  // fingers grown together), no stray piece.
  ASSERT_EQ(m.surfaces.size(), 3u);
  for (const SkinSurface& s : m.surfaces) EXPECT_EQ(euler_characteristic(s), 2) << s.name;
  EXPECT_EQ(euler_characteristic(m), 6);
  EXPECT_EQ(m.normals.size(), m.positions.size());
}

TEST(BodyMesh, SurfacesPartitionTheMeshAndEachIndexesItsOwnVertices) {
  const SkinnedMesh& m = built().mesh;
  ASSERT_EQ(m.surfaces.size(), 3u);
  EXPECT_EQ(m.surfaces[0].name, "body");
  EXPECT_EQ(m.surfaces[1].name, "r_hand");
  EXPECT_EQ(m.surfaces[2].name, "l_hand");
  unsigned vertices = 0, triangles = 0;
  for (const SkinSurface& s : m.surfaces) {
    EXPECT_EQ(s.first_vertex, vertices);
    EXPECT_EQ(s.first_triangle, triangles);
    vertices += s.vertex_count;
    triangles += s.triangle_count;
    for (unsigned t = s.first_triangle; t < s.first_triangle + s.triangle_count; ++t)
      for (unsigned v : m.triangles[t]) ASSERT_TRUE(v >= s.first_vertex && v < s.first_vertex + s.vertex_count) << s.name;
  }
  EXPECT_EQ(vertices, m.positions.size());
  EXPECT_EQ(triangles, m.triangles.size());
}

TEST(BodyMesh, JoiningTheWristsMakesOneClosedSurfaceOnceWelded) {
  const Body& body = built().body;
  BodyMeshOptions options;
  options.join_wrists = true;
  const SkinnedMesh m = make_body_mesh(body, options);
  EXPECT_EQ(manifold_problem(m), "");
  EXPECT_EQ(euler_characteristic(m), 2);  // one sphere
  EXPECT_EQ(weight_problem(m), "");
  // Each weld: a body vertex and its copy at the end of a hand's range, the
  // same point, normal and weights (so they stay together in every pose);
  // a loop of a few dozen round each wrist.
  std::size_t right = 0;
  for (const auto& [b, h] : m.welds) {
    ASSERT_LT(b, m.surfaces[0].vertex_count);
    ASSERT_GE(h, m.surfaces[1].first_vertex);
    right += h < m.surfaces[2].first_vertex;
    EXPECT_EQ(m.positions[b], m.positions[h]);
    EXPECT_EQ(m.normals[b], m.normals[h]);
    EXPECT_EQ(m.bone_ids[b], m.bone_ids[h]);
    EXPECT_EQ(m.weights[b], m.weights[h]);
  }
  EXPECT_GT(right, 10u);
  EXPECT_LT(right, 100u);
  EXPECT_EQ(m.welds.size(), 2 * right);  // mirror images
  // Surfaces still index only their own vertices.
  for (const SkinSurface& s : m.surfaces)
    for (unsigned t = s.first_triangle; t < s.first_triangle + s.triangle_count; ++t)
      for (unsigned v : m.triangles[t]) ASSERT_TRUE(v >= s.first_vertex && v < s.first_vertex + s.vertex_count) << s.name;
  // Posed, each copy stays on its original.
  BodyState state(body);
  state.q[body.dof("r_radiocarpal.twist")] = 70 * kDeg;
  state.q[body.dof("l_radiocarpal.flexion")] = 60 * kDeg;
  state.q[body.dof("r_elbow.flexion")] = 90 * kDeg;
  forward_kinematics(body, state);
  std::vector<Vector3f> p, n;
  pose_mesh(body, m, state, p, n);
  for (const auto& [b, h] : m.welds) EXPECT_EQ(p[b], p[h]);
}

TEST(BodyMesh, NormalsPointOutwards) {
  const SkinnedMesh& m = built().mesh;
  // Counter-clockwise from outside: a positive volume, about that of a slim
  // 1.75 m adult (the body's density is about 1 kg/l).
  const double volume = signed_volume(m.positions, m);
  EXPECT_GT(volume, 0.045);
  EXPECT_LT(volume, 0.085);
  // The vertex normals (the field's gradient) agree with the faces; not
  // counting the two flat caps closing the forearms at the wrist cut (hidden
  // under the hand's cuff), whose rims carry the forearm's normals. A cap is
  // a fan round a hub whose triangles all face its own normal.
  std::vector<int> fan_size(m.positions.size(), 0), flat(m.positions.size(), 0);
  for (const auto& t : m.triangles) {
    const Vector3f face = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).normalized();
    for (unsigned v : t) ++fan_size[v], flat[v] += face.dot(m.normals[v]) > 0.9999f;
  }
  int caps = 0;
  for (std::size_t v = 0; v < m.positions.size(); ++v) caps += fan_size[v] >= 8 && flat[v] == fan_size[v];
  EXPECT_EQ(caps, 2);
  std::size_t weak = 0, compared = 0;
  for (const auto& t : m.triangles) {
    const Vector3f face = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
    bool on_cap = false;
    for (unsigned v : t) on_cap |= fan_size[v] >= 8 && flat[v] == fan_size[v];
    if (face.norm() < 1e-10f || on_cap) continue;
    for (unsigned v : t) {
      ++compared;
      const float cosine = face.normalized().dot(m.normals[v]);
      EXPECT_GT(cosine, -0.1f) << "vertex " << v;
      weak += cosine < 0.5f;
    }
  }
  EXPECT_LT(weak, compared / 500) << "vertex normals more than 60 deg off their faces";
  for (const Vector3f& n : m.normals) ASSERT_NEAR(n.norm(), 1.0f, 1e-4f);
  // Along +Z (the front) of the chest the normal points forwards.
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const Vector3f& p = m.positions[v];
    if (std::abs(p.x()) < 0.03f && std::abs(p.y() - 1.30f) < 0.02f && p.z() > 0.0f) {
      EXPECT_GT(m.normals[v].z(), 0.9f);
    }
  }
}

TEST(BodyMesh, TriangleBudgetAtTheDefaults) {
  const SkinnedMesh& m = built().mesh;
  EXPECT_GE(m.surfaces[0].triangle_count, 20000u);
  EXPECT_LE(m.surfaces[0].triangle_count, 60000u);
  for (int h = 1; h <= 2; ++h) {
    EXPECT_GE(m.surfaces[h].triangle_count, 5000u) << m.surfaces[h].name;
    EXPECT_LE(m.surfaces[h].triangle_count, 15000u) << m.surfaces[h].name;
  }
}

TEST(BodyMesh, BonesAreTheJointsThenTheTwistHelpers) {
  const Built& b = built();
  const SkinnedMesh& m = b.mesh;
  ASSERT_EQ(m.bones.size(), std::size_t(b.body.joint_count()) + 6);
  for (JointId j = 0; j < b.body.joint_count(); ++j) {
    EXPECT_EQ(m.bones[j].name, b.body.joint_name(j));
    EXPECT_EQ(m.bones[j].joint, j);
    EXPECT_EQ(m.bones[j].twist, -1);
  }
  for (int i = 0; i < 6; ++i) {
    const SkinBone& h = m.bones[b.body.joint_count() + i];
    const std::string side(1, i < 3 ? 'r' : 'l');
    EXPECT_EQ(h.name, side + "_forearm_twist_" + std::to_string(i % 3 + 1));
    EXPECT_EQ(h.joint, b.body.joint(side + "_radiocarpal"));
    EXPECT_EQ(h.twist, b.body.dof(side + "_radiocarpal.twist"));
    EXPECT_NEAR(h.twist_share, (i % 3 + 1) / 3.0, 1e-12);
    EXPECT_NEAR(h.twist_axis.norm(), 1.0, 1e-12);
  }
  EXPECT_EQ(m.inverse_bind.size(), m.bones.size());
}

TEST(BodyMesh, TwistHelpersTurnWithTheirShareOfThePronationOnly) {
  const Built& b = built();
  const Body& body = b.body;
  BodyState state(body);
  state.q[body.dof("r_radiocarpal.twist")] = 60 * kDeg;
  state.q[body.dof("r_radiocarpal.flexion")] = 50 * kDeg;  // the helpers ignore it
  state.q[body.dof("r_elbow.flexion")] = 70 * kDeg;
  state.q[body.dof("r_shoulder.abduction")] = 40 * kDeg;
  forward_kinematics(body, state);
  const std::vector<Eigen::Isometry3d> bones = bone_transforms(body, b.mesh, state);
  const Eigen::Isometry3d& elbow = state.world_from_joint[body.joint("r_elbow")];
  const Vector3d wrist = at(body, state, "r_radiocarpal");
  for (int i = 1; i <= 3; ++i) {
    const Eigen::Isometry3d& helper = bones[body.joint_count() + i - 1];
    EXPECT_LT((helper.translation() - (elbow.translation() + i / 3.0 * (wrist - elbow.translation()))).norm(), 1e-12);
    const Eigen::AngleAxisd turn(elbow.linear().transpose() * helper.linear());
    EXPECT_NEAR(turn.angle(), i * 20 * kDeg, 1e-9) << i;
    EXPECT_NEAR(std::abs(turn.axis().dot(body.dof_axis(body.dof("r_radiocarpal.twist")))), 1.0, 1e-9);
  }
  // An ordinary bone is its joint.
  EXPECT_TRUE(bones[body.joint("r_elbow")].isApprox(elbow, 1e-12));
}

TEST(BodyMesh, WeightsAreValid) {
  const SkinnedMesh& m = built().mesh;
  EXPECT_EQ(weight_problem(m), "");
  // Every helper and every finger bone moves some skin.
  std::vector<double> total(m.bones.size(), 0.0);
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    for (int i = 0; i < 4; ++i) total[m.bone_ids[v][i]] += m.weights[v][i];
  for (std::size_t b = 0; b < m.bones.size(); ++b)
    if (m.bones[b].twist >= 0 || finger_of(m.bones[b].name) != 0) {
      EXPECT_GT(total[b], 5.0) << m.bones[b].name;
    }
}

TEST(BodyMesh, NoInfluenceAcrossTheMidlineOrBetweenFingers) {
  EXPECT_EQ(separation_problem(built().body, built().mesh), "");
}

TEST(BodyMesh, FingersStayApartAtRest) {
  // Nothing of the hand lies in the middle of the gap between two neighbouring
  // fingers, from a third of the way along the proximal phalanx (past any web)
  // to the shorter fingertip.
  const Built& b = built();
  const Body& body = b.body;
  const BodyState bind = bind_state(body);
  const SkinnedMesh& m = b.mesh;
  for (const char* s : {"r", "l"}) {
    const std::string side(s);
    const SkinSurface& hand = m.surfaces[side == "r" ? 1 : 2];
    for (int f = 2; f <= 4; ++f) {
      auto joint = [&](const char* name, int finger) { return at(body, bind, side + name + std::to_string(finger)); };
      const Vector3d mcp_a = joint("_metacarpophalangeal_", f), mcp_b = joint("_metacarpophalangeal_", f + 1);
      const Vector3d pip_a = joint("_carpal_proximal_interphalangeal_", f);
      const Vector3d tip_a = bind.world_from_joint[body.joint(side + "_carpal_distal_interphalangeal_" + std::to_string(f))] *
                             body.segment_end(body.joint(side + "_carpal_distal_interphalangeal_" + std::to_string(f)));
      const Vector3d tip_b =
          bind.world_from_joint[body.joint(side + "_carpal_distal_interphalangeal_" + std::to_string(f + 1))] *
          body.segment_end(body.joint(side + "_carpal_distal_interphalangeal_" + std::to_string(f + 1)));
      const double top = std::min(mcp_a.y(), mcp_b.y()) - (mcp_a.y() - pip_a.y()) / 3.0;  // fingers hang along -Y
      const double bottom = std::max(tip_a.y(), tip_b.y());
      const double middle = 0.5 * (mcp_a.z() + mcp_b.z());  // neighbours are side by side along Z
      const double clear = 0.05 * std::abs(mcp_a.z() - mcp_b.z());  // the middle 2 mm of a 4-5 mm gap
      int inside = 0;
      for (unsigned v = hand.first_vertex; v < hand.first_vertex + hand.vertex_count; ++v) {
        const Vector3f& p = m.positions[v];
        inside += p.y() < top && p.y() > bottom && std::abs(p.z() - middle) < clear &&
                  std::abs(p.x() - mcp_a.x()) < 0.5 * std::abs(mcp_a.z() - mcp_b.z());
      }
      EXPECT_EQ(inside, 0) << side << " fingers " << f << " and " << f + 1;
    }
  }
}

TEST(BodyMesh, BindPoseGivesBackTheBindMesh) {
  const Built& b = built();
  const BodyState bind = bind_state(b.body);
  std::vector<Vector3f> p, n;
  pose_mesh(b.body, b.mesh, bind, p, n);
  ASSERT_EQ(p.size(), b.mesh.positions.size());
  ASSERT_EQ(n.size(), b.mesh.normals.size());
  float worst = 0.0f, worst_normal = 0.0f;
  for (std::size_t v = 0; v < p.size(); ++v) {
    worst = std::max(worst, (p[v] - b.mesh.positions[v]).norm());
    worst_normal = std::max(worst_normal, (n[v] - b.mesh.normals[v]).norm());
  }
  EXPECT_LT(worst, 1e-5f);
  EXPECT_LT(worst_normal, 1e-5f);
}

TEST(BodyMesh, MovingTheBodyMovesEveryVertexRigidly) {
  const Built& b = built();
  const Body& body = b.body;
  BodyState state(body);
  std::mt19937_64 rng(7);
  std::vector<DofId> all(body.dof_count());
  for (DofId d = 0; d < body.dof_count(); ++d) all[d] = d;
  test::randomize(body, all, rng, state.q);
  forward_kinematics(body, state);
  std::vector<Vector3f> here, here_n, there, there_n;
  pose_mesh(body, b.mesh, state, here, here_n);
  Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
  move.rotate(Eigen::AngleAxisd(1.1, Vector3d(0.3, 1.0, -0.2).normalized()));
  move.translation() = Vector3d(2.0, -0.5, 3.0);
  state.world_from_body = move;
  forward_kinematics(body, state);
  pose_mesh(body, b.mesh, state, there, there_n);
  const Eigen::Isometry3f movef = move.cast<float>();
  float worst = 0.0f, worst_normal = 0.0f;
  for (std::size_t v = 0; v < here.size(); ++v) {
    worst = std::max(worst, (there[v] - movef * here[v]).norm());
    worst_normal = std::max(worst_normal, (there_n[v] - movef.linear() * here_n[v]).norm());
  }
  EXPECT_LT(worst, 1e-5f);
  EXPECT_LT(worst_normal, 1e-4f);
}

TEST(BodyMesh, FingertipsFollowTheirLastJoint) {
  const Built& b = built();
  const Body& body = b.body;
  const BodyState bind = bind_state(body);
  BodyState state(body);
  state.q[body.dof("r_metacarpophalangeal_2.flexion")] = 60 * kDeg;
  state.q[body.dof("r_carpal_proximal_interphalangeal_2.flexion")] = 80 * kDeg;
  state.q[body.dof("r_carpal_interphalangeal_1.flexion")] = 60 * kDeg;
  state.q[body.dof("r_radiocarpal.flexion")] = 30 * kDeg;
  body.constrain(state.q);  // the DIP follows the PIP
  ASSERT_GT(state.q[body.dof("r_carpal_distal_interphalangeal_2.flexion")], 50 * kDeg);
  forward_kinematics(body, state);
  std::vector<Vector3f> p, n;
  pose_mesh(body, b.mesh, state, p, n);
  for (const char* last : {"r_carpal_distal_interphalangeal_2", "r_carpal_interphalangeal_1"}) {
    const JointId j = body.joint(last);
    const Vector3d base = bind.world_from_joint[j].translation(), tip = bind.world_from_joint[j] * body.segment_end(j);
    const Vector3d along = (tip - base).normalized();
    const Eigen::Isometry3d follow = state.world_from_joint[j] * bind.world_from_joint[j].inverse();
    int checked = 0;
    for (std::size_t v = 0; v < p.size(); ++v) {
      const Vector3d q = b.mesh.positions[v].cast<double>();
      const double s = (q - base).dot(along);
      // The last 35 % of the distal phalanx, within the finger's thickness.
      if (s < 0.65 * (tip - base).norm() || ((q - base) - s * along).norm() > 1.5 * body.segment_radius(j)) continue;
      ++checked;
      EXPECT_LT((p[v].cast<double>() - follow * q).norm(), 1e-4) << last << " vertex " << v;
      EXPECT_GT((p[v].cast<double>() - q).norm(), 0.02) << last << " vertex " << v;
    }
    EXPECT_GT(checked, 20) << last;
  }
}

TEST(BodyMesh, PronatedForearmKeepsItsCrossSections) {
  // The arm held out sideways (clear of the body), the forearm turned 80 deg
  // each way: every section along the forearm, and the wrist, keeps at least
  // 90 % of its area untwisted (no candy wrapper).
  const Built& b = built();
  const Body& body = b.body;
  for (const char* s : {"r", "l"}) {
    const std::string side(s);
    auto posed = [&](double twist, std::vector<Vector3f>& p, Vector3d& elbow, Vector3d& wrist) {
      BodyState state(body);
      state.q[body.dof(side + "_shoulder.abduction")] = 90 * kDeg;
      state.q[body.dof(side + "_radiocarpal.twist")] = twist;
      forward_kinematics(body, state);
      std::vector<Vector3f> n;
      pose_mesh(body, b.mesh, state, p, n);
      elbow = at(body, state, side + "_elbow");
      wrist = at(body, state, side + "_radiocarpal");
    };
    std::vector<Vector3f> straight;
    Vector3d elbow, wrist;
    posed(0.0, straight, elbow, wrist);
    const Vector3d axis = (wrist - elbow).normalized();
    for (double twist : {80 * kDeg, -80 * kDeg}) {
      std::vector<Vector3f> turned;
      Vector3d e, w;
      posed(twist, turned, e, w);
      ASSERT_LT((e - elbow).norm() + (w - wrist).norm(), 1e-12);  // the twist turns the forearm about its own axis
      for (double t : {0.1, 0.25, 0.4, 0.5, 0.6, 0.75, 0.9, 1.0, 1.05}) {
        const Vector3d c = elbow + t * (wrist - elbow);
        const double before = section_area(straight, b.mesh, c, axis, 0.06);
        const double after = section_area(turned, b.mesh, c, axis, 0.06);
        EXPECT_GT(before, 5e-4) << side << " at " << t;  // a real forearm section, a few cm across
        EXPECT_GE(after, 0.9 * before) << side << " twist " << twist / kDeg << " at " << t;
        EXPECT_LE(after, 1.02 * before) << side << " twist " << twist / kDeg << " at " << t;
      }
    }
  }
}

TEST(BodyMesh, IsDeterministic) {
  const Body body = make_body();
  const SkinnedMesh a = make_body_mesh(body), b = make_body_mesh(body);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  EXPECT_EQ(std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(Vector3f)), 0);
  EXPECT_EQ(std::memcmp(a.normals.data(), b.normals.data(), a.normals.size() * sizeof(Vector3f)), 0);
  EXPECT_EQ(std::memcmp(a.triangles.data(), b.triangles.data(), a.triangles.size() * sizeof(a.triangles[0])), 0);
  EXPECT_EQ(std::memcmp(a.bone_ids.data(), b.bone_ids.data(), a.bone_ids.size() * sizeof(a.bone_ids[0])), 0);
  EXPECT_EQ(std::memcmp(a.weights.data(), b.weights.data(), a.weights.size() * sizeof(a.weights[0])), 0);
}

// Any body the anthropometry accepts: the smallest and largest statures,
// and the smallest, largest, narrowest and widest hands.
class BodyMeshSizes : public ::testing::TestWithParam<Measurements> {};

TEST_P(BodyMeshSizes, IsClosedWeightedAndToScale) {
  const Built& b = built(GetParam());
  const Body& body = b.body;
  const SkinnedMesh& m = b.mesh;
  const Measurements& size = body.measurements();
  EXPECT_EQ(manifold_problem(m), "");
  for (const SkinSurface& s : m.surfaces) EXPECT_EQ(euler_characteristic(s), 2) << s.name;
  EXPECT_GT(signed_volume(m.positions, m), 0.0);
  EXPECT_EQ(weight_problem(m), "");
  EXPECT_EQ(separation_problem(body, m), "");
  // Height: floor to the top of the head.
  float low = 1e9f, high = -1e9f;
  for (const Vector3f& p : m.positions) low = std::min(low, p.y()), high = std::max(high, p.y());
  EXPECT_NEAR(high - low, size.stature, 0.03 * size.stature);
  EXPECT_NEAR(low, 0.0, 0.01 * size.stature);
  // Hand length: wrist crease (the wrist joint) to the tip of the middle finger.
  const BodyState bind = bind_state(body);
  for (int h = 1; h <= 2; ++h) {
    const SkinSurface& hand = m.surfaces[h];
    const Vector3d wrist = at(body, bind, std::string(1, hand.name[0]) + "_radiocarpal");
    float tip = 1e9f;
    for (unsigned v = hand.first_vertex; v < hand.first_vertex + hand.vertex_count; ++v) tip = std::min(tip, m.positions[v].y());
    EXPECT_NEAR(wrist.y() - tip, size.hand_length, 0.10 * size.hand_length) << hand.name;
  }
  // Left and right mirror each other (to within a grid cell).
  Eigen::AlignedBox3f box;
  for (const Vector3f& p : m.positions) box.extend(p);
  EXPECT_NEAR(box.min().x(), -box.max().x(), 0.006 * size.stature);
  EXPECT_NEAR(m.surfaces[1].vertex_count, m.surfaces[2].vertex_count, 0.03 * m.surfaces[1].vertex_count);
}

INSTANTIATE_TEST_SUITE_P(BodyMesh, BodyMeshSizes,
                         ::testing::Values(Measurements{1.20, 0.0, 0.0}, Measurements{1.75, 0.0, 0.0},
                                           Measurements{2.30, 0.0, 0.0}, Measurements{1.20, 0.26, 0.13},
                                           Measurements{2.30, 0.12, 0.05}, Measurements{1.75, 0.26, 0.078},
                                           Measurements{1.75, 0.20, 0.13}));

}  // namespace
}  // namespace prehend
