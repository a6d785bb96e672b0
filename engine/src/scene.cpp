#include "prehend/engine/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "prehend/engine/primitive_fit.h"

namespace prehend {
namespace {

bool primitive_is_positive(const Primitive& p) {
  switch (p.kind) {
    case PrimitiveKind::Box: return (p.half_extents.array() > 0.0).all();
    case PrimitiveKind::Cylinder:
    case PrimitiveKind::Capsule: return p.radius > 0.0 && p.half_height > 0.0;
    case PrimitiveKind::Sphere: return p.radius > 0.0;
  }
  return false;
}

std::string mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", metres * 1e3);
  return buf;
}

}  // namespace

const GraspPart* SceneObject::find_part(std::string_view n) const {
  for (const GraspPart& p : parts)
    if (p.name == n) return &p;
  return nullptr;
}

double SceneObject::max_radius() const {
  const Eigen::Vector3d c = local_bounds().center();
  double r = 0.0;
  if (const auto* mesh = std::get_if<std::shared_ptr<const TriangleMesh>>(&shape)) {
    for (const Eigen::Vector3d& v : (*mesh)->vertices) r = std::max(r, (v - c).norm());
  } else {
    r = std::get<Primitive>(shape).max_radius();
  }
  return std::max(r, 1e-6);
}

const SceneObject* Scene::find_object(std::string_view n) const {
  for (const SceneObject& o : objects)
    if (o.name == n) return &o;
  return nullptr;
}

const SceneHuman* Scene::find_human(std::string_view n) const {
  for (const SceneHuman& h : humans)
    if (h.name == n) return &h;
  return nullptr;
}

void fit_missing_parts(Scene& scene) {
  for (SceneObject& object : scene.objects) {
    if (!object.parts.empty()) continue;
    GraspPart part;
    part.name = "whole";
    part.fitted = true;
    part.where = object.where;
    if (const auto* prim = std::get_if<Primitive>(&object.shape)) {
      // A capsule is graspable as the cylinder around it.
      part.primitive = prim->kind == PrimitiveKind::Capsule
                           ? Primitive::cylinder(prim->radius, 2.0 * (prim->half_height + prim->radius))
                           : *prim;
      if (prim->kind == PrimitiveKind::Capsule) {
        double sum = 0.0;  // RMS gap between the capsule's caps and the cylinder's: analytic enough to sample
        const int n = 64;
        for (int i = 0; i < n; ++i) {
          const double a = (i + 0.5) / n * 3.14159265358979 / 2;
          const Eigen::Vector3d p(prim->radius * std::cos(a), prim->half_height + prim->radius * std::sin(a), 0);
          const double d = part.primitive.signed_distance(p);
          sum += d * d;
        }
        part.fit_error = std::sqrt(sum / n);
      }
    } else {
      const PrimitiveFit fit = fit_primitive(*std::get<std::shared_ptr<const TriangleMesh>>(object.shape));
      part.primitive = fit.best.primitive;
      part.object_from_part = fit.best.mesh_from_primitive;
      part.fit_error = fit.best.error;
    }
    object.parts.push_back(part);
  }
}

void validate_scene(const Scene& scene) {
  if (!(scene.tolerance > 0.0)) throw InputError(SourceLocation{scene.file, 0}, "tolerance must be positive");
  std::set<std::string, std::less<>> names;
  for (const SceneObject& o : scene.objects) {
    if (o.name.empty()) throw InputError(o.where, "object has no name");
    if (!names.insert(o.name).second) throw InputError(o.where, "duplicate object name '" + o.name + "'");
    if (!(o.mass > 0.0)) throw InputError(o.where, "object '" + o.name + "': mass must be positive");
    if (!(o.friction > 0.0)) throw InputError(o.where, "object '" + o.name + "': friction must be positive");
    if (const auto* p = std::get_if<Primitive>(&o.shape); p && !primitive_is_positive(*p))
      throw InputError(o.where, "object '" + o.name + "': " + to_string(p->kind) + " sizes must be positive");
    const Eigen::AlignedBox3d bounds = o.local_bounds();
    const double margin = std::max(0.002, 0.02 * bounds.sizes().maxCoeff());
    std::set<std::string, std::less<>> part_names;
    for (const GraspPart& part : o.parts) {
      if (!part_names.insert(part.name).second)
        throw InputError(part.where, "object '" + o.name + "' has two parts named '" + part.name + "'");
      if (!primitive_is_positive(part.primitive))
        throw InputError(part.where, "part '" + part.name + "': " + to_string(part.primitive.kind) +
                                         " sizes must be positive");
      // Every corner of the part's own bounding box must lie within the object.
      const Eigen::Vector3d h = part.primitive.bounding_half_extents();
      double outside = 0.0;
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner((c & 1 ? 1 : -1) * h.x(), (c & 2 ? 1 : -1) * h.y(), (c & 4 ? 1 : -1) * h.z());
        const Eigen::Vector3d p = part.object_from_part * corner;
        outside = std::max(outside, (bounds.min() - p).cwiseMax(p - bounds.max()).maxCoeff());
      }
      if (outside > margin)
        throw InputError(part.where, "part '" + part.name + "' of object '" + o.name + "' reaches " + mm(outside) +
                                         " outside the object's bounds");
    }
  }
  std::set<std::string, std::less<>> humans;
  for (const SceneHuman& h : scene.humans) {
    if (!humans.insert(h.name).second) throw InputError(h.where, "duplicate human name '" + h.name + "'");
    if (names.count(h.name)) throw InputError(h.where, "'" + h.name + "' names both an object and a human");
  }
}

}  // namespace prehend
