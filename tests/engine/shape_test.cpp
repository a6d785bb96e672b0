#include "prehend/engine/shape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace prehend {
namespace {

// Points on a primitive's surface, densely: its bounds in any pose are
// theirs, to the sampling's spacing.
std::vector<Eigen::Vector3d> surface_points(const Primitive& p) {
  std::vector<Eigen::Vector3d> out;
  constexpr int n = 120;
  const double pi = std::numbers::pi;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double u = double(i) / n, v = double(j) / n;
      switch (p.kind) {
        case PrimitiveKind::Box: {
          const Eigen::Vector3d h = p.half_extents;
          for (int face = 0; face < 3; ++face)
            for (double side : {-1.0, 1.0}) {
              Eigen::Vector3d q;
              q[face] = side * h[face];
              q[(face + 1) % 3] = (2 * u - 1) * h[(face + 1) % 3];
              q[(face + 2) % 3] = (2 * v - 1) * h[(face + 2) % 3];
              out.push_back(q);
            }
          break;
        }
        case PrimitiveKind::Cylinder:
          for (double y : {-p.half_height, p.half_height, (2 * v - 1) * p.half_height})
            out.emplace_back(p.radius * std::cos(2 * pi * u), y, p.radius * std::sin(2 * pi * u));
          break;
        case PrimitiveKind::Sphere:
        case PrimitiveKind::Capsule: {
          const double theta = pi * v, phi = 2 * pi * u;
          const Eigen::Vector3d s(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
          const double shift = p.kind == PrimitiveKind::Capsule ? (s.y() > 0 ? p.half_height : -p.half_height) : 0.0;
          out.push_back(p.radius * s + Eigen::Vector3d(0, shift, 0));
          break;
        }
      }
    }
  return out;
}

TEST(PlacedBounds, AreTheTightBoundsOfATurnedPrimitive) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  for (const Primitive& p : {Primitive::box({0.3, 0.02, 0.1}), Primitive::cylinder(0.03, 0.25), Primitive::sphere(0.04),
                             Primitive::capsule(0.02, 0.2)}) {
    const std::vector<Eigen::Vector3d> points = surface_points(p);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Isometry3d pose = Eigen::Translation3d(0.1, 0.8, -0.4) *
                                     Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(1, 2, 3).normalized()) *
                                     Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitX());
      Eigen::AlignedBox3d sampled;
      for (const Eigen::Vector3d& q : points) sampled.extend(pose * q);
      const Eigen::AlignedBox3d b = placed_bounds(p, pose);
      // As tight as the sampling (a 120-step circle is within 0.03 mm of the true one).
      EXPECT_LT((b.min() - sampled.min()).cwiseAbs().maxCoeff(), 1e-4) << to_string(p.kind) << " trial " << trial;
      EXPECT_LT((b.max() - sampled.max()).cwiseAbs().maxCoeff(), 1e-4) << to_string(p.kind) << " trial " << trial;
      EXPECT_TRUE(b.contains(sampled)) << to_string(p.kind);
    }
  }
}

TEST(PlacedBounds, OfATiltedCylinderSitLowerThanItsMovedBoundingBoxSays) {
  // A 4 cm thick 25 cm handle tilted 30 deg, about an axis off its
  // bounding box's: the corners of that box reach lower than its surface.
  const Primitive handle = Primitive::cylinder(0.02, 0.25);
  const double tilt = std::numbers::pi / 6;
  const Eigen::Isometry3d pose(Eigen::AngleAxisd(tilt, Eigen::Vector3d(1, 0, 1).normalized()));
  const double tight = placed_bounds(handle, pose).min().y();
  const double loose = transformed_bounds(shape_bounds(handle), pose).min().y();
  // Lowest point: the axis's end, then the rim down the steepest way.
  EXPECT_NEAR(tight, -(0.125 * std::cos(tilt) + 0.02 * std::sin(tilt)), 1e-12);
  EXPECT_LT(loose, tight - 0.003);  // 4.1 mm lower
}

TEST(PlacedBounds, OfAMeshAreItsMovedVertices) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {{0, 0, 0}, {0.2, 0, 0}, {0, 0.1, 0}, {0, 0, 0.05}};
  mesh->triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const Eigen::Isometry3d pose = Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY());
  Eigen::AlignedBox3d want;
  for (const Eigen::Vector3d& v : mesh->vertices) want.extend(pose * v);
  const Eigen::AlignedBox3d got = placed_bounds(Shape(std::shared_ptr<const TriangleMesh>(mesh)), pose);
  EXPECT_LT((got.min() - want.min()).norm(), 1e-15);
  EXPECT_LT((got.max() - want.max()).norm(), 1e-15);
}

}  // namespace
}  // namespace prehend
