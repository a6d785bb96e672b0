#include "prehend/engine/primitive_fit.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "prehend/engine/error.h"

namespace prehend {
namespace {

constexpr double kMinHalfSize = 0.0005;  // m

struct Sample {
  Eigen::Vector3d point;
  double weight;  // triangle area
};

// Oriented box around the vertices with the given axes (columns).
struct Obb {
  Eigen::Matrix3d axes;
  Eigen::Vector3d centre;  // mesh frame
  Eigen::Vector3d half;
};

Obb box_around(const TriangleMesh& mesh, Eigen::Matrix3d axes) {
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& v : mesh.vertices) {
    const Eigen::Vector3d p = axes.transpose() * v;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {axes, axes * (0.5 * (lo + hi)), 0.5 * (hi - lo)};
}

double rms_error(const Primitive& prim, const Eigen::Isometry3d& mesh_from_primitive, const std::vector<Sample>& samples) {
  const Eigen::Isometry3d primitive_from_mesh = mesh_from_primitive.inverse();
  double sum = 0.0, weight = 0.0;
  for (const Sample& s : samples) {
    const double d = prim.signed_distance(primitive_from_mesh * s.point);
    sum += s.weight * d * d;
    weight += s.weight;
  }
  return std::sqrt(sum / weight);
}

}  // namespace

PrimitiveFit fit_primitive(const TriangleMesh& mesh) {
  // Surface samples: triangle centroids weighted by area, so that the fit
  // follows the surface and not the vertex density.
  std::vector<Sample> samples;
  samples.reserve(mesh.triangles.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const double w = 0.5 * (b - a).cross(c - a).norm();
    if (!(w > 0.0)) continue;
    samples.push_back({(a + b + c) / 3.0, w});
    mean += w * samples.back().point;
    area += w;
  }
  if (!(area > 0.0)) throw InputError("mesh '" + mesh.file + "' has no surface area to fit a primitive to");
  mean /= area;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Sample& s : samples) cov += s.weight * (s.point - mean) * (s.point - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov / area);

  // The principal-axes box, or the mesh's own axes when those give a smaller
  // box (modelled objects are usually axis-aligned, and symmetric ones have
  // no unique principal axes).
  const Obb principal = box_around(mesh, eig.eigenvectors());
  const Obb own = box_around(mesh, Eigen::Matrix3d::Identity());
  Obb obb = own.half.prod() <= principal.half.prod() * (1.0 + 1e-6) ? own : principal;
  // A flat mesh (a card, a sheet) still gets a solid part: at least 1 mm thick.
  obb.half = obb.half.cwiseMax(kMinHalfSize);

  PrimitiveFit fit;
  auto add = [&](const Primitive& prim, const Eigen::Matrix3d& axes) {
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    frame.linear() = axes;
    frame.translation() = obb.centre;
    fit.candidates.push_back({prim, frame, rms_error(prim, frame, samples)});
  };
  add(Primitive::box(2.0 * obb.half), obb.axes);
  for (int k = 0; k < 3; ++k) {
    // The cylinder's axis (primitive +Y) along box axis k.
    Eigen::Matrix3d axes;
    axes.col(1) = obb.axes.col(k);
    axes.col(2) = obb.axes.col((k + 1) % 3);
    axes.col(0) = axes.col(1).cross(axes.col(2));
    double radius = 0.0;
    for (const auto& v : mesh.vertices) {
      const Eigen::Vector3d d = v - obb.centre;
      radius = std::max(radius, (d - d.dot(axes.col(1)) * axes.col(1)).norm());
    }
    add(Primitive::cylinder(std::max(radius, kMinHalfSize), 2.0 * obb.half[k]), axes);
  }
  double radius = 0.0;
  for (const auto& v : mesh.vertices) radius = std::max(radius, (v - obb.centre).norm());
  add(Primitive::sphere(radius), obb.axes);

  fit.best = *std::min_element(fit.candidates.begin(), fit.candidates.end(),
                               [](const auto& a, const auto& b) { return a.error < b.error; });
  return fit;
}

}  // namespace prehend
