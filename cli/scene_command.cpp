// prehend scene validate FILE | prehend scene info FILE [--json]

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "commands.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/plans/scene_file.h"

namespace prehend::cli {
namespace {

using nlohmann::ordered_json;

ordered_json vec(const Eigen::Vector3d& v) { return {rounded(v.x()), rounded(v.y()), rounded(v.z())}; }

// A rotation as intrinsic X-Y-Z angles (deg), the form scene files use.
Eigen::Vector3d xyz_degrees(const Eigen::Matrix3d& r) {
  const Eigen::Vector3d a = r.eulerAngles(0, 1, 2);
  return {degrees(a.x()), degrees(a.y()), degrees(a.z())};
}

ordered_json pose_json(const Eigen::Isometry3d& t) {
  return {{"position", vec(t.translation())}, {"rotation_deg", vec(xyz_degrees(t.linear()))}};
}

ordered_json primitive_json(const Primitive& p) {
  ordered_json j{{"kind", to_string(p.kind)}};
  switch (p.kind) {
    case PrimitiveKind::Box: j["size"] = vec(2.0 * p.half_extents); break;
    case PrimitiveKind::Cylinder:
    case PrimitiveKind::Capsule:
      j["radius"] = rounded(p.radius);
      j["height"] = rounded(2.0 * p.half_height);
      break;
    case PrimitiveKind::Sphere: j["radius"] = rounded(p.radius); break;
  }
  return j;
}

ordered_json box_json(const Eigen::AlignedBox3d& b) { return {{"min", vec(b.min())}, {"max", vec(b.max())}}; }

ordered_json scene_json(const Scene& s) {
  ordered_json out;
  out["name"] = s.name;
  out["file"] = s.file;
  out["tolerance"] = s.tolerance;
  ordered_json objects = ordered_json::array();
  for (const SceneObject& o : s.objects) {
    ordered_json j;
    j["name"] = o.name;
    if (const auto* p = std::get_if<Primitive>(&o.shape)) {
      j["shape"] = primitive_json(*p);
    } else {
      const TriangleMesh& m = *std::get<std::shared_ptr<const TriangleMesh>>(o.shape);
      j["shape"] = {{"kind", "mesh"}, {"file", m.file}, {"vertices", m.vertices.size()}, {"triangles", m.triangles.size()}};
    }
    j["pose"] = pose_json(o.world_from_object);
    j["mass"] = o.mass;
    j["friction"] = o.friction;
    j["support"] = o.support;
    j["local_bounds"] = box_json(o.local_bounds());
    j["world_bounds"] = box_json(transformed_bounds(o.local_bounds(), o.world_from_object));
    ordered_json parts = ordered_json::array();
    for (const GraspPart& p : o.parts) {
      ordered_json pj{{"name", p.name}, {"primitive", primitive_json(p.primitive)}, {"pose", pose_json(p.object_from_part)},
                      {"fitted", p.fitted}};
      if (p.fitted) pj["fit_error"] = rounded(p.fit_error);
      parts.push_back(std::move(pj));
    }
    j["parts"] = std::move(parts);
    objects.push_back(std::move(j));
  }
  out["objects"] = std::move(objects);
  ordered_json humans = ordered_json::array();
  for (const SceneHuman& h : s.humans) {
    const Measurements m = resolve_measurements(h.measurements);
    const Eigen::Vector3d f = h.world_from_body.linear() * Eigen::Vector3d::UnitZ();
    humans.push_back({{"name", h.name},
                      {"stature", rounded(m.stature)},
                      {"hand_length", rounded(m.hand_length)},
                      {"hand_breadth", rounded(m.hand_breadth)},
                      {"position", vec(h.world_from_body.translation())},
                      {"facing_deg", degrees(std::atan2(f.x(), f.z()))}});
  }
  out["humans"] = std::move(humans);
  return out;
}

void print_text(const Scene& s) {
  std::printf("Scene '%s' (%s): %zu objects, %zu humans, contact tolerance %.1f mm\n", s.name.c_str(), s.file.c_str(),
              s.objects.size(), s.humans.size(), s.tolerance * 1e3);
  for (const SceneObject& o : s.objects) {
    std::string shape;
    if (const auto* p = std::get_if<Primitive>(&o.shape)) shape = to_string(p->kind);
    else {
      const TriangleMesh& m = *std::get<std::shared_ptr<const TriangleMesh>>(o.shape);
      shape = "mesh " + m.file + " (" + std::to_string(m.triangles.size()) + " triangles)";
    }
    const Eigen::Vector3d p = o.world_from_object.translation();
    std::printf("  %-12s %s at (%.3f, %.3f, %.3f) m, %.3f kg, mu %.2f%s\n", o.name.c_str(), shape.c_str(), p.x(), p.y(),
                p.z(), o.mass, o.friction, o.support ? ", support" : "");
    for (const GraspPart& part : o.parts) {
      const Eigen::Vector3d h = part.primitive.bounding_half_extents() * 2e3;
      std::printf("      part %-10s %-8s %.1f x %.1f x %.1f mm%s", part.name.c_str(), to_string(part.primitive.kind), h.x(),
                  h.y(), h.z(), part.fitted ? " (fitted" : "");
      if (part.fitted) std::printf(", RMS error %.2f mm)", part.fit_error * 1e3);
      std::printf("\n");
    }
  }
  for (const SceneHuman& h : s.humans) {
    const Measurements m = resolve_measurements(h.measurements);
    const Eigen::Vector3d p = h.world_from_body.translation();
    std::printf("  human %-6s stature %.3f m, hand %.3f x %.3f m, at (%.3f, %.3f, %.3f)\n", h.name.c_str(), m.stature,
                m.hand_length, m.hand_breadth, p.x(), p.y(), p.z());
  }
}

}  // namespace

Action add_scene_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("scene", "Check a scene file or list what it holds");
  cmd->require_subcommand(1);
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  CLI::App* validate = cmd->add_subcommand("validate", "Check a scene file; print nothing but errors");
  validate->add_option("FILE", *file, "Scene file (XML)")->required();
  CLI::App* info = cmd->add_subcommand("info", "List the objects, their parts and bounds, and the humans");
  info->add_option("FILE", *file, "Scene file (XML)")->required();
  info->add_flag("--json", *json, "Print JSON");
  return [file, json, info] {
    const Scene scene = load_scene(*file);
    if (info->parsed()) {
      if (*json) std::cout << scene_json(scene).dump(2) << "\n";
      else print_text(scene);
    } else {
      std::printf("%s: ok (%zu objects, %zu humans)\n", file->c_str(), scene.objects.size(), scene.humans.size());
    }
    return 0;
  };
}

}  // namespace prehend::cli
