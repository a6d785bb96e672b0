#include "prehend/engine/draw_list.h"

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>

#include "prehend/engine/error.h"
#include "prehend/engine/hand_sensors.h"

namespace prehend {
namespace {

using Eigen::Vector3f;
constexpr float kPi = std::numbers::pi_v<float>;

std::shared_ptr<DrawMesh> make_sphere(int rings, int segments) {
  auto m = std::make_shared<DrawMesh>();
  for (int i = 0; i <= rings; ++i) {
    const float t = kPi * float(i) / float(rings);
    for (int j = 0; j <= segments; ++j) {
      const float p = 2.0f * kPi * float(j) / float(segments);
      const Vector3f v(std::sin(t) * std::cos(p), std::cos(t), std::sin(t) * std::sin(p));
      m->positions.push_back(v);
      m->normals.push_back(v);
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const unsigned a = i * (segments + 1) + j, b = a + segments + 1;
      m->indices.insert(m->indices.end(), {a, a + 1, b, b, a + 1, b + 1});
    }
  return m;
}

std::shared_ptr<DrawMesh> make_cylinder(int segments) {
  auto m = std::make_shared<DrawMesh>();
  for (int j = 0; j <= segments; ++j) {
    const float p = 2.0f * kPi * float(j) / float(segments);
    const Vector3f n(std::cos(p), 0.0f, std::sin(p));
    m->positions.push_back(n);
    m->normals.push_back(n);
    m->positions.push_back(n + Vector3f(0, 1, 0));
    m->normals.push_back(n);
  }
  for (int j = 0; j < segments; ++j) {
    const unsigned a = 2 * j;
    m->indices.insert(m->indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  for (float y : {0.0f, 1.0f}) {  // caps
    const unsigned centre = static_cast<unsigned>(m->positions.size());
    const Vector3f n(0, y > 0.5f ? 1.0f : -1.0f, 0);
    m->positions.push_back(Vector3f(0, y, 0));
    m->normals.push_back(n);
    for (int j = 0; j <= segments; ++j) {
      const float p = 2.0f * kPi * float(j) / float(segments);
      m->positions.push_back(Vector3f(std::cos(p), y, std::sin(p)));
      m->normals.push_back(n);
    }
    for (int j = 0; j < segments; ++j)
      if (y > 0.5f) m->indices.insert(m->indices.end(), {centre, centre + 2 + j, centre + 1 + j});
      else m->indices.insert(m->indices.end(), {centre, centre + 1 + j, centre + 2 + j});
  }
  return m;
}

std::shared_ptr<DrawMesh> make_box() {
  auto m = std::make_shared<DrawMesh>();
  for (int axis = 0; axis < 3; ++axis)
    for (float s : {-1.0f, 1.0f}) {
      Vector3f n = Vector3f::Zero();
      n[axis] = s;
      const Vector3f u = Vector3f::Unit((axis + 1) % 3), v = Vector3f::Unit((axis + 2) % 3);
      const unsigned base = static_cast<unsigned>(m->positions.size());
      for (int k = 0; k < 4; ++k) {
        const float a = (k & 1) ? 0.5f : -0.5f, b = (k & 2) ? 0.5f : -0.5f;
        m->positions.push_back(0.5f * n + a * u + b * v);
        m->normals.push_back(n);
      }
      if (s > 0) m->indices.insert(m->indices.end(), {base, base + 1, base + 3, base, base + 3, base + 2});
      else m->indices.insert(m->indices.end(), {base, base + 3, base + 1, base, base + 2, base + 3});
    }
  return m;
}

Eigen::Matrix4f placed(const Eigen::Isometry3d& pose) { return pose.matrix().cast<float>(); }

// A unit cylinder stretched from a to b with radius r.
Eigen::Matrix4f cylinder_between(const Vector3f& a, const Vector3f& b, float r) {
  const Vector3f d = b - a;
  const float length = d.norm();
  Eigen::Matrix3f rot = Eigen::Quaternionf::FromTwoVectors(Vector3f::UnitY(), d / std::max(length, 1e-6f)).toRotationMatrix();
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = rot * Eigen::Vector3f(r, length, r).asDiagonal();
  m.block<3, 1>(0, 3) = a;
  return m;
}

Eigen::Matrix4f sphere_at(const Vector3f& c, float r) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) *= r;
  m.block<3, 1>(0, 3) = c;
  return m;
}

Eigen::Vector4f color_of(const std::string& segment) {
  if (segment.find("phalanx") != std::string::npos || segment.find("metacarpal") != std::string::npos ||
      segment.find("carpal") != std::string::npos || segment == "skull")
    return {0.87f, 0.67f, 0.55f, 1.0f};  // skin
  if (segment.find("thigh") != std::string::npos || segment.find("calf") != std::string::npos ||
      segment.find("talus") != std::string::npos || segment == "pelvis")
    return {0.22f, 0.26f, 0.38f, 1.0f};  // trousers
  return {0.35f, 0.55f, 0.75f, 1.0f};    // shirt
}

void add_primitive(DrawList& list, const Primitive& p, const Eigen::Isometry3d& pose, const Eigen::Vector4f& color) {
  const Eigen::Matrix4f world = placed(pose);
  for (const PrimitivePiece& piece : primitive_pieces(p)) list.items.push_back({piece.mesh, world * piece.shape_from_mesh, color});
}

}  // namespace

const std::vector<std::string>& camera_names() {
  static const std::vector<std::string> names{"front", "side", "hand", "follow"};
  return names;
}

CameraPreset parse_camera(std::string_view name) {
  const auto& names = camera_names();
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<CameraPreset>(k);
  throw InputError("unknown camera '" + std::string(name) + "' (known: front, side, hand, follow)");
}

std::vector<PrimitivePiece> primitive_pieces(const Primitive& p) {
  std::vector<PrimitivePiece> out;
  switch (p.kind) {
    case PrimitiveKind::Box: {
      Eigen::Matrix4f s = Eigen::Matrix4f::Identity();
      s.block<3, 3>(0, 0) = (2.0 * p.half_extents).cast<float>().asDiagonal();
      out.push_back({unit_box_mesh(), s});
      break;
    }
    case PrimitiveKind::Cylinder:
    case PrimitiveKind::Capsule: {
      const float r = float(p.radius), h = float(p.half_height);
      out.push_back({unit_cylinder_mesh(), cylinder_between(Vector3f(0, -h, 0), Vector3f(0, h, 0), r)});
      if (p.kind == PrimitiveKind::Capsule)
        for (float y : {-h, h}) out.push_back({unit_sphere_mesh(), sphere_at(Vector3f(0, y, 0), r)});
      break;
    }
    case PrimitiveKind::Sphere: out.push_back({unit_sphere_mesh(), sphere_at(Vector3f::Zero(), float(p.radius))}); break;
  }
  return out;
}

std::shared_ptr<const DrawMesh> unit_sphere_mesh() {
  static const std::shared_ptr<const DrawMesh> m = make_sphere(14, 20);
  return m;
}
std::shared_ptr<const DrawMesh> unit_cylinder_mesh() {
  static const std::shared_ptr<const DrawMesh> m = make_cylinder(20);
  return m;
}
std::shared_ptr<const DrawMesh> unit_box_mesh() {
  static const std::shared_ptr<const DrawMesh> m = make_box();
  return m;
}

std::shared_ptr<const DrawMesh> draw_mesh(const std::shared_ptr<const TriangleMesh>& mesh) {
  static std::mutex mutex;
  static std::map<const TriangleMesh*, std::pair<std::shared_ptr<const TriangleMesh>, std::shared_ptr<const DrawMesh>>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  if (auto it = cache.find(mesh.get()); it != cache.end()) return it->second.second;
  auto m = std::make_shared<DrawMesh>();
  for (const auto& t : mesh->triangles) {
    const Vector3f a = mesh->vertices[t[0]].cast<float>(), b = mesh->vertices[t[1]].cast<float>(),
                   c = mesh->vertices[t[2]].cast<float>();
    const Vector3f n = (b - a).cross(c - a).normalized();
    for (const Vector3f& p : {a, b, c}) {
      m->indices.push_back(static_cast<unsigned>(m->positions.size()));
      m->positions.push_back(p);
      m->normals.push_back(n);
    }
  }
  cache[mesh.get()] = {mesh, m};
  return m;
}

DrawList build_draw_list(const Body& body, const BodyState& state, const Scene& scene,
                         const std::vector<Eigen::Isometry3d>& object_poses, const DrawOptions& options,
                         const CollisionWorld* world) {
  DrawList list;
  // The floor.
  Eigen::Matrix4f floor = Eigen::Matrix4f::Identity();
  floor.block<3, 3>(0, 0) = Eigen::Vector3f(6.0f, 0.01f, 6.0f).asDiagonal();
  floor(1, 3) = -0.005f;
  list.items.push_back({unit_box_mesh(), floor, {0.62f, 0.60f, 0.56f, 1.0f}});

  // The body: its skin, posed (a mannequin's grey with skin-coloured hands),
  // or a capsule per segment.
  if (options.skin) {
    const SkinnedMesh& skin = *options.skin;
    std::vector<Vector3f> positions, normals;
    pose_mesh(body, skin, state, positions, normals);
    for (const SkinSurface& surface : skin.surfaces) {
      auto m = std::make_shared<DrawMesh>();
      m->positions.assign(positions.begin() + surface.first_vertex, positions.begin() + surface.first_vertex + surface.vertex_count);
      m->normals.assign(normals.begin() + surface.first_vertex, normals.begin() + surface.first_vertex + surface.vertex_count);
      m->indices.reserve(3 * surface.triangle_count);
      for (unsigned t = surface.first_triangle; t < surface.first_triangle + surface.triangle_count; ++t)
        for (unsigned v : skin.triangles[t]) m->indices.push_back(v - surface.first_vertex);
      const Eigen::Vector4f color = surface.name == "body" ? Eigen::Vector4f(0.58f, 0.64f, 0.74f, 1.0f)
                                                           : Eigen::Vector4f(0.87f, 0.67f, 0.55f, 1.0f);
      DrawItem item{m, Eigen::Matrix4f::Identity(), color};
      item.dynamic = true;
      list.items.push_back(std::move(item));
    }
  }
  for (JointId j = 0; j < body.joint_count() && !options.skin; ++j) {
    const double r = body.segment_radius(j);
    if (r <= 0.0 || body.segment_length(j) <= 1e-6) continue;
    const Vector3f a = state.world_from_joint[j].translation().cast<float>();
    const Vector3f b = (state.world_from_joint[j] * body.segment_end(j)).cast<float>();
    const Eigen::Vector4f color = color_of(body.segment_name(j));
    if (body.segment_name(j) == "skull") {
      list.items.push_back({unit_sphere_mesh(), sphere_at(0.5f * (a + b), 0.5f * (b - a).norm()), color});
      continue;
    }
    list.items.push_back({unit_cylinder_mesh(), cylinder_between(a, b, float(r)), color});
    list.items.push_back({unit_sphere_mesh(), sphere_at(a, float(r)), color});
    list.items.push_back({unit_sphere_mesh(), sphere_at(b, float(r)), color});
  }

  // The objects.
  const Eigen::Vector4f colors[] = {{0.75f, 0.62f, 0.45f, 1.0f}, {0.70f, 0.85f, 0.92f, 1.0f}, {0.85f, 0.35f, 0.30f, 1.0f},
                                    {0.35f, 0.65f, 0.40f, 1.0f}, {0.90f, 0.80f, 0.30f, 1.0f}};
  for (std::size_t o = 0; o < scene.objects.size() && o < object_poses.size(); ++o) {
    const SceneObject& obj = scene.objects[o];
    const Eigen::Vector4f color = obj.support ? colors[0] : colors[1 + o % 4];
    if (const auto* p = std::get_if<Primitive>(&obj.shape)) add_primitive(list, *p, object_poses[o], color);
    else list.items.push_back({draw_mesh(std::get<std::shared_ptr<const TriangleMesh>>(obj.shape)), placed(object_poses[o]), color});
  }

  // Sensors, coloured by their state, and the contacts' points and normals.
  if (options.sensors) {
    std::vector<SensorDef> defs = hand_sensor_layout(body, 'r');
    for (const SensorDef& d : hand_sensor_layout(body, 'l')) defs.push_back(d);
    std::vector<ContactState> states(defs.size(), ContactState::NotCollide);
    std::vector<SensorContact> contacts(options.contacts.begin(), options.contacts.end());
    if (world) contacts.assign(world->contacts().begin(), world->contacts().end());
    for (const SensorContact& c : contacts)
      if (c.sensor >= 0 && std::size_t(c.sensor) < states.size()) states[c.sensor] = std::max(states[c.sensor], c.state);
    for (std::size_t s = 0; s < defs.size(); ++s) {
      const Vector3f centre = (state.world_from_joint[defs[s].joint] * defs[s].joint_point).cast<float>();
      const Eigen::Vector4f c = states[s] == ContactState::Collide ? Eigen::Vector4f(0.9f, 0.1f, 0.1f, 1.0f)
                                : states[s] == ContactState::Contact ? Eigen::Vector4f(0.1f, 0.8f, 0.2f, 1.0f)
                                                                     : Eigen::Vector4f(0.6f, 0.6f, 0.65f, 1.0f);
      list.items.push_back({unit_sphere_mesh(), sphere_at(centre, 0.7f * float(defs[s].radius)), c, false, true});
    }
    const Eigen::Vector4f mark(0.1f, 0.1f, 0.45f, 1.0f);
    for (const SensorContact& c : contacts) {
      const Vector3f p = c.point.cast<float>(), n = c.normal.cast<float>();
      list.items.push_back({unit_sphere_mesh(), sphere_at(p, 0.0015f), mark, false, true});
      list.items.push_back({unit_cylinder_mesh(), cylinder_between(p, p - 0.012f * n, 0.0005f), mark, false, true});  // out of the object
    }
  }

  // The camera, relative to where the human stands and faces.
  const Eigen::Isometry3f body_frame = state.world_from_body.cast<float>();
  auto at = [&](float x, float y, float z) { return Vector3f(body_frame * Vector3f(x, y, z)); };
  const float s = float(body.measurements().stature);
  switch (options.camera) {
    case CameraPreset::Front:
      list.camera = {at(0.9f, 1.0f * s, 1.9f), at(-0.05f, 0.62f * s, 0.2f), 40.0f};
      break;
    case CameraPreset::Side:
      list.camera = {at(-1.8f, 0.8f * s, 0.35f), at(0.0f, 0.55f * s, 0.3f), 40.0f};
      break;
    case CameraPreset::Hand:
    case CameraPreset::Follow: {
      const char side = options.hand == 'l' ? 'l' : 'r';
      const auto wrist = body.find_joint(std::string(1, side) + "_radiocarpal");
      const Vector3f hand = wrist ? Vector3f(state.world_from_joint[*wrist].translation().cast<float>()) : at(0, s * 0.5f, 0.3f);
      // From the front and the hand's outer side (mirrored for the left hand).
      const float outward = side == 'l' ? 1.0f : -1.0f;
      if (options.camera == CameraPreset::Hand) {
        list.camera = {hand + body_frame.linear() * Vector3f(-0.25f * outward, 0.12f, 0.32f), hand, 40.0f};
      } else {
        const Vector3f chest = at(0.0f, 0.78f * s, 0.0f);
        const Vector3f target = 0.5f * hand + 0.5f * chest;
        list.camera = {target + body_frame.linear() * Vector3f(-0.6f * outward, 0.45f, 1.45f), target, 40.0f};
      }
      break;
    }
  }
  return list;
}

}  // namespace prehend
