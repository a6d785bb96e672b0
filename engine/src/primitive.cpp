#include <algorithm>
#include <cmath>
#include <numbers>

#include "prehend/engine/shape.h"

namespace prehend {

const char* to_string(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Box: return "box";
    case PrimitiveKind::Cylinder: return "cylinder";
    case PrimitiveKind::Sphere: return "sphere";
    case PrimitiveKind::Capsule: return "capsule";
  }
  return "?";
}

Primitive Primitive::box(const Eigen::Vector3d& size) {
  Primitive p;
  p.kind = PrimitiveKind::Box;
  p.half_extents = 0.5 * size;
  return p;
}

Primitive Primitive::cylinder(double radius, double height) {
  Primitive p;
  p.kind = PrimitiveKind::Cylinder;
  p.radius = radius;
  p.half_height = 0.5 * height;
  return p;
}

Primitive Primitive::sphere(double radius) {
  Primitive p;
  p.kind = PrimitiveKind::Sphere;
  p.radius = radius;
  return p;
}

Primitive Primitive::capsule(double radius, double height) {
  Primitive p;
  p.kind = PrimitiveKind::Capsule;
  p.radius = radius;
  p.half_height = 0.5 * height;
  return p;
}

Eigen::Vector3d Primitive::bounding_half_extents() const {
  switch (kind) {
    case PrimitiveKind::Box: return half_extents;
    case PrimitiveKind::Cylinder: return {radius, half_height, radius};
    case PrimitiveKind::Sphere: return Eigen::Vector3d::Constant(radius);
    case PrimitiveKind::Capsule: return {radius, half_height + radius, radius};
  }
  return Eigen::Vector3d::Zero();
}

double Primitive::signed_distance(const Eigen::Vector3d& p) const {
  switch (kind) {
    case PrimitiveKind::Box: {
      const Eigen::Vector3d q = p.cwiseAbs() - half_extents;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case PrimitiveKind::Cylinder: {
      const double dr = std::hypot(p.x(), p.z()) - radius;
      const double dy = std::abs(p.y()) - half_height;
      return std::hypot(std::max(dr, 0.0), std::max(dy, 0.0)) + std::min(std::max(dr, dy), 0.0);
    }
    case PrimitiveKind::Sphere: return p.norm() - radius;
    case PrimitiveKind::Capsule: {
      const double y = std::clamp(p.y(), -half_height, half_height);
      return (p - Eigen::Vector3d(0, y, 0)).norm() - radius;
    }
  }
  return 0.0;
}

double Primitive::max_radius() const {
  switch (kind) {
    case PrimitiveKind::Box: return half_extents.norm();
    case PrimitiveKind::Cylinder: return std::hypot(radius, half_height);
    case PrimitiveKind::Sphere: return radius;
    case PrimitiveKind::Capsule: return half_height + radius;
  }
  return 0.0;
}

double Primitive::volume() const {
  constexpr double pi = std::numbers::pi;
  switch (kind) {
    case PrimitiveKind::Box: return 8.0 * half_extents.prod();
    case PrimitiveKind::Cylinder: return pi * radius * radius * 2.0 * half_height;
    case PrimitiveKind::Sphere: return 4.0 / 3.0 * pi * radius * radius * radius;
    case PrimitiveKind::Capsule: return pi * radius * radius * (2.0 * half_height + 4.0 / 3.0 * radius);
  }
  return 0.0;
}

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

Eigen::AlignedBox3d shape_bounds(const Shape& shape) {
  if (const auto* p = std::get_if<Primitive>(&shape)) {
    const Eigen::Vector3d h = p->bounding_half_extents();
    return Eigen::AlignedBox3d(-h, h);
  }
  return std::get<std::shared_ptr<const TriangleMesh>>(shape)->bounds();
}

Eigen::AlignedBox3d transformed_bounds(const Eigen::AlignedBox3d& box, const Eigen::Isometry3d& pose) {
  Eigen::AlignedBox3d out;
  for (int c = 0; c < 8; ++c) out.extend(pose * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  return out;
}

Eigen::AlignedBox3d placed_bounds(const Shape& shape, const Eigen::Isometry3d& pose) {
  if (const auto* mesh = std::get_if<std::shared_ptr<const TriangleMesh>>(&shape)) {
    Eigen::AlignedBox3d out;
    for (const Eigen::Vector3d& v : (*mesh)->vertices) out.extend(pose * v);
    return out;
  }
  const Primitive& p = std::get<Primitive>(shape);
  // The extent along world axis k: the support function of the primitive
  // in the direction R^T e_k (R's row k).
  const Eigen::Matrix3d& r = pose.linear();
  Eigen::Vector3d half;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d d = r.row(k).transpose();
    const double across = std::sqrt(std::max(0.0, 1.0 - d.y() * d.y()));  // |d| off the Y axis
    switch (p.kind) {
      case PrimitiveKind::Box: half[k] = d.cwiseAbs().dot(p.half_extents); break;
      case PrimitiveKind::Sphere: half[k] = p.radius; break;
      case PrimitiveKind::Cylinder: half[k] = p.half_height * std::abs(d.y()) + p.radius * across; break;
      case PrimitiveKind::Capsule: half[k] = p.half_height * std::abs(d.y()) + p.radius; break;
    }
  }
  return Eigen::AlignedBox3d(pose.translation() - half, pose.translation() + half);
}

}  // namespace prehend
