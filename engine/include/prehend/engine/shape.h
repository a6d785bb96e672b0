#pragma once
// Object shapes: the primitives objects and graspable parts are described by
// (paper 001 §4: box, cylinder, sphere; objects may also be capsules) and
// triangle meshes read from files. Primitives are centred on their frame's
// origin, with the axis of revolution along +Y.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace prehend {

enum class PrimitiveKind { Box, Cylinder, Sphere, Capsule };

const char* to_string(PrimitiveKind kind);

struct Primitive {
  PrimitiveKind kind = PrimitiveKind::Box;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  ///< Box: half sizes (m)
  double radius = 0.0;       ///< Cylinder, Sphere, Capsule (m)
  double half_height = 0.0;  ///< Cylinder, Capsule: half the straight length along Y (m)

  static Primitive box(const Eigen::Vector3d& size);
  static Primitive cylinder(double radius, double height);
  static Primitive sphere(double radius);
  static Primitive capsule(double radius, double height);

  /// Half sizes of the axis-aligned box around the primitive, in its frame.
  Eigen::Vector3d bounding_half_extents() const;
  /// Signed distance from a point (primitive frame) to the surface: < 0 inside.
  double signed_distance(const Eigen::Vector3d& p) const;
  /// Largest distance from the centre to the surface.
  double max_radius() const;
  double volume() const;
};

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;         ///< object frame (m)
  std::vector<std::array<int, 3>> triangles;     ///< counter-clockwise seen from outside
  std::string file;                              ///< where it was read from

  /// Axis-aligned bounds of the vertices.
  Eigen::AlignedBox3d bounds() const;
};

/// An object's shape: a primitive, or a mesh shared between users.
using Shape = std::variant<Primitive, std::shared_ptr<const TriangleMesh>>;

/// Axis-aligned bounds of a shape in its own frame.
Eigen::AlignedBox3d shape_bounds(const Shape& shape);

/// The axis-aligned box around `box` placed at `pose` (its 8 corners moved).
Eigen::AlignedBox3d transformed_bounds(const Eigen::AlignedBox3d& box, const Eigen::Isometry3d& pose);

/// The tight axis-aligned bounds of a shape placed at `pose`: a mesh's
/// vertices moved, a primitive's extent along each world axis. (The box
/// round its own bounds, moved, is looser once the shape is turned: a
/// tilted hammer's would float above the table it is set on.)
Eigen::AlignedBox3d placed_bounds(const Shape& shape, const Eigen::Isometry3d& pose);

}  // namespace prehend
