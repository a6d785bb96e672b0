#pragma once
// The world the virtual humans act in: objects with their shapes, poses,
// masses, friction and graspable parts, and the humans with their sizes and
// where they stand. Plain data, filled by the scene parser (plans/) or by
// code; validate_scene() checks what the parser cannot see alone.

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "prehend/engine/error.h"
#include "prehend/engine/measurements.h"
#include "prehend/engine/shape.h"

namespace prehend {

/// A graspable part of an object, described by a primitive (paper 001 §4).
struct GraspPart {
  std::string name;
  Primitive primitive;
  Eigen::Isometry3d object_from_part = Eigen::Isometry3d::Identity();
  bool fitted = false;     ///< fitted automatically rather than annotated
  double fit_error = 0.0;  ///< RMS distance of the shape's surface to the primitive (m), when fitted
  SourceLocation where;
};

struct SceneObject {
  std::string name;
  Shape shape = Primitive::box(Eigen::Vector3d::Constant(0.1));
  Eigen::Isometry3d world_from_object = Eigen::Isometry3d::Identity();
  double mass = 1.0;      ///< kg
  double friction = 1.0;  ///< Coulomb coefficient
  bool support = false;   ///< other objects may be put on it (a table)
  bool fixed = false;     ///< mounted (a switch panel, a door): pressed or pushed, never lifted
  std::vector<GraspPart> parts;
  SourceLocation where;

  const GraspPart* find_part(std::string_view name) const;
  /// Axis-aligned bounds in the object's frame.
  Eigen::AlignedBox3d local_bounds() const { return shape_bounds(shape); }
  /// The largest distance from the centre of its bounds to its surface (a
  /// mesh: to a vertex): GraspIt's torque scale for grasp quality (m, > 0).
  double max_radius() const;
};

struct SceneHuman {
  std::string name;
  Measurements measurements;  ///< as given; zero hand sizes are derived from the stature
  Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();  ///< on the floor, facing its +Z
  SourceLocation where;
};

struct Scene {
  std::string name;
  std::string file;         ///< where it was read from, if anywhere
  double tolerance = 0.002;  ///< contact tolerance t (m), paper 002 §4.2
  std::vector<SceneObject> objects;
  std::vector<SceneHuman> humans;

  const SceneObject* find_object(std::string_view name) const;
  const SceneHuman* find_human(std::string_view name) const;
};

/// Gives every object without an annotated part one fitted part named
/// "whole" (primitive_fit.h for meshes; the primitive itself otherwise).
void fit_missing_parts(Scene& scene);

/// Checks a scene: unique names, positive sizes, masses and friction, parts
/// inside their object's bounds (with a margin of 2 mm or 2% of the object's
/// size). Throws InputError at the offending element's location.
void validate_scene(const Scene& scene);

}  // namespace prehend
