#pragma once
// What to draw, apart from drawing it (MuJoCo's mjv_updateScene / mjr_render
// split): build_draw_list() turns a body pose and the scene's objects into
// shaded primitives and meshes with their transforms and colours. It needs no
// GL, so it is testable on its own; the renderer only rasterises it.

#include <Eigen/Geometry>

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "prehend/engine/body.h"
#include "prehend/engine/body_mesh.h"
#include "prehend/engine/collision_world.h"
#include "prehend/engine/kinematics.h"
#include "prehend/engine/scene.h"

namespace prehend {

/// A triangle mesh ready to draw: positions and per-vertex normals.
struct DrawMesh {
  std::vector<Eigen::Vector3f> positions, normals;
  std::vector<unsigned> indices;
};

struct DrawItem {
  std::shared_ptr<const DrawMesh> mesh;  ///< kept on the GPU while it lives, unless `dynamic`
  Eigen::Matrix4f world_from_mesh = Eigen::Matrix4f::Identity();  ///< may scale
  Eigen::Vector4f color{0.8f, 0.8f, 0.8f, 1.0f};                 ///< RGBA, linear 0..1
  bool dynamic = false;  ///< a mesh made for this frame only (the posed skin): streamed, not kept
  bool overlay = false;  ///< drawn last, over everything (the sensors inside the skinned fingers)
};

struct Camera {
  Eigen::Vector3f eye{0.0f, 1.4f, -1.6f};
  Eigen::Vector3f target{0.0f, 1.0f, 0.3f};
  float fov_y_deg = 40.0f;
};

/// Front and Side frame the whole human at the table; Hand is a close-up of
/// the grasping hand; Follow keeps that hand and the upper body in view.
enum class CameraPreset { Front, Side, Hand, Follow };
/// "front", "side", "hand", "follow"; throws InputError otherwise.
CameraPreset parse_camera(std::string_view name);
/// The names parse_camera() takes, in CameraPreset order.
const std::vector<std::string>& camera_names();

struct DrawOptions {
  /// Overlay the hands' sensor spheres coloured by contact state (grey: free,
  /// green: CONTACT, red: COLLIDE), with each contact's point and normal;
  /// states from `world` when given, else from `contacts` (a recorded frame's).
  bool sensors = false;
  std::span<const SensorContact> contacts;
  CameraPreset camera = CameraPreset::Front;
  char hand = 'r';       ///< the hand the Hand and Follow cameras look at
  /// The human's skinned mesh (make_body_mesh), posed every frame; without
  /// it the body is drawn as capsules along its segments.
  const SkinnedMesh* skin = nullptr;
};

struct DrawList {
  std::vector<DrawItem> items;
  Camera camera;
};

/// The body (its skinned mesh posed as `state`, or capsules along its
/// segments), the objects at `object_poses` (world; one per scene object), a
/// floor; with the sensors of `world` when asked.
DrawList build_draw_list(const Body& body, const BodyState& state, const Scene& scene,
                         const std::vector<Eigen::Isometry3d>& object_poses, const DrawOptions& options,
                         const CollisionWorld* world = nullptr);

/// Shared unit meshes: a sphere of radius 1, a cylinder of radius 1 from y=0 to y=1, a box of size 1.
std::shared_ptr<const DrawMesh> unit_sphere_mesh();
std::shared_ptr<const DrawMesh> unit_cylinder_mesh();
std::shared_ptr<const DrawMesh> unit_box_mesh();
/// A primitive as unit meshes placed in its own frame (a capsule is a
/// cylinder and two spheres).
struct PrimitivePiece {
  std::shared_ptr<const DrawMesh> mesh;
  Eigen::Matrix4f shape_from_mesh;
};
std::vector<PrimitivePiece> primitive_pieces(const Primitive& primitive);
/// A scene mesh with per-face normals (flat shading), cached per mesh.
std::shared_ptr<const DrawMesh> draw_mesh(const std::shared_ptr<const TriangleMesh>& mesh);

}  // namespace prehend
