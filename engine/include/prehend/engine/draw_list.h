#pragma once
// What to draw, apart from drawing it (MuJoCo's mjv_updateScene / mjr_render
// split): build_draw_list() turns a body pose and the scene's objects into
// shaded primitives and meshes with their transforms and colours. It needs no
// GL, so it is testable on its own; the renderer only rasterises it.

#include <Eigen/Geometry>

#include <memory>
#include <vector>

#include "prehend/engine/body.h"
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
  std::shared_ptr<const DrawMesh> mesh;
  Eigen::Matrix4f world_from_mesh = Eigen::Matrix4f::Identity();  ///< may scale
  Eigen::Vector4f color{0.8f, 0.8f, 0.8f, 1.0f};                 ///< RGBA, linear 0..1
};

struct Camera {
  Eigen::Vector3f eye{0.0f, 1.4f, -1.6f};
  Eigen::Vector3f target{0.0f, 1.0f, 0.3f};
  float fov_y_deg = 40.0f;
};

enum class CameraPreset { Front, Side, Hand };

struct DrawOptions {
  bool sensors = false;  ///< draw the sensor spheres, coloured by contact state
  CameraPreset camera = CameraPreset::Front;
};

struct DrawList {
  std::vector<DrawItem> items;
  Camera camera;
};

/// The body as capsules along its segments (hands finer than the rest), the
/// objects at `object_poses` (world; one per scene object), a floor; with
/// the sensors of `world` when asked. `focus` is where the hand camera looks.
DrawList build_draw_list(const Body& body, const BodyState& state, const Scene& scene,
                         const std::vector<Eigen::Isometry3d>& object_poses, const DrawOptions& options,
                         const CollisionWorld* world = nullptr);

/// Shared unit meshes: a sphere of radius 1, a cylinder of radius 1 from y=0 to y=1, a box of size 1.
std::shared_ptr<const DrawMesh> unit_sphere_mesh();
std::shared_ptr<const DrawMesh> unit_cylinder_mesh();
std::shared_ptr<const DrawMesh> unit_box_mesh();
/// A scene mesh with per-face normals (flat shading), cached per mesh.
std::shared_ptr<const DrawMesh> draw_mesh(const std::shared_ptr<const TriangleMesh>& mesh);

}  // namespace prehend
