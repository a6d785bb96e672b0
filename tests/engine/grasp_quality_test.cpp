#include "prehend/engine/grasp_quality.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

namespace prehend {
namespace {

using Eigen::Vector3d;

// Contacts on the six faces of a cube of half size 1, four per face at
// (+-0.5, +-0.5) in the face: normals into the cube.
std::vector<WrenchContact> cube_contacts(double mu, double scale = 1.0) {
  std::vector<WrenchContact> out;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0})
      for (double a : {-0.5, 0.5})
        for (double b : {-0.5, 0.5}) {
          Vector3d p = Vector3d::Zero();
          p[axis] = side;
          p[(axis + 1) % 3] = a;
          p[(axis + 2) % 3] = b;
          out.push_back({scale * p, -side * Vector3d::Unit(axis), mu, 8});
        }
  return out;
}

TEST(GraspQuality, FrictionEdgesHaveAUnitNormalComponent) {
  const WrenchContact c{Vector3d::Zero(), Vector3d(0, 0, 1), 0.5, 8};
  const auto edges = friction_edges(c);
  ASSERT_EQ(edges.size(), 8u);
  for (const Vector3d& f : edges) {
    EXPECT_NEAR(f.dot(c.normal), 1.0, 1e-12);
    EXPECT_NEAR(f.norm(), std::sqrt(1.0 + 0.25), 1e-12);
  }
  // GraspIt's tangent frame: t1 = normalize(n x X) = (0, 1, 0) for n = Z.
  EXPECT_NEAR((edges[0] - Vector3d(0, 0.5, 1)).norm(), 0.0, 1e-12);
}

TEST(GraspQuality, TwoAntipodalFrictionalContactsAreNotForceClosure) {
  // They cannot resist a torque about the line through them.
  const std::vector<WrenchContact> c{{Vector3d(1, 0, 0), Vector3d(-1, 0, 0), 1.0, 8},
                                     {Vector3d(-1, 0, 0), Vector3d(1, 0, 0), 1.0, 8}};
  const GraspQuality q = evaluate_grasp(c, Vector3d::Zero(), 1.0);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.epsilon, 0.0);
  EXPECT_LT(q.dimension, 6);
}

TEST(GraspQuality, SixFrictionlessContactsNeverSuffice) {
  std::vector<WrenchContact> c = cube_contacts(0.0);
  c.resize(6);
  EXPECT_FALSE(evaluate_grasp(c, Vector3d::Zero(), 1.0).force_closure);
}

TEST(GraspQuality, FrictionlessContactsOnEveryFaceOfACubeAreForceClosure) {
  const GraspQuality q = evaluate_grasp(cube_contacts(0.0), Vector3d::Zero(), 1.0);
  EXPECT_TRUE(q.force_closure);
  EXPECT_EQ(q.dimension, 6);
  // The wrenches are (-s e_k, torque (0, -b, a) rotated to axis k) for the 24
  // contacts; the nearest facet of their hull is 1/sqrt(5) from the origin
  // (checked against a direct minimisation of the support function
  // max_i w_i . u over unit directions u).
  EXPECT_NEAR(q.epsilon, 1.0 / std::sqrt(5.0), 1e-9);
  EXPECT_GT(q.volume, 0.0);
}

TEST(GraspQuality, FrictionHelps) {
  // Three contacts round a sphere's equator: frictionless they cannot hold
  // it up; with mu = 1 they can.
  std::vector<WrenchContact> c;
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * 3.14159265358979 * i / 3.0;
    const Vector3d p(std::cos(a), 0.0, std::sin(a));
    c.push_back({p, -p, 1.0, 8});
  }
  const GraspQuality with = evaluate_grasp(c, Vector3d::Zero(), 1.0);
  for (auto& k : c) k.mu = 0.0;
  const GraspQuality without = evaluate_grasp(c, Vector3d::Zero(), 1.0);
  EXPECT_TRUE(with.force_closure);
  EXPECT_FALSE(without.force_closure);
  EXPECT_EQ(without.epsilon, 0.0);
}

TEST(GraspQuality, EpsilonIsUnchangedWhenObjectAndContactsScaleTogether) {
  const GraspQuality a = evaluate_grasp(cube_contacts(0.5, 1.0), Vector3d::Zero(), std::sqrt(3.0));
  const GraspQuality b = evaluate_grasp(cube_contacts(0.5, 0.04), Vector3d::Zero(), 0.04 * std::sqrt(3.0));
  ASSERT_TRUE(a.force_closure);
  EXPECT_NEAR(a.epsilon, b.epsilon, 1e-9);
  EXPECT_NEAR(a.volume, b.volume, 1e-9 * a.volume);
}

TEST(GraspQuality, FrictionlessEpsilonDoesNotDependOnOrientation) {
  std::vector<WrenchContact> c = cube_contacts(0.0);
  const GraspQuality a = evaluate_grasp(c, Vector3d::Zero(), 1.0);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (auto& k : c) {
    k.position = r * k.position;
    k.normal = r * k.normal;
  }
  EXPECT_NEAR(evaluate_grasp(c, Vector3d::Zero(), 1.0).epsilon, a.epsilon, 1e-9);
}

TEST(GraspQuality, DegenerateInputGivesZerosNotErrors) {
  EXPECT_FALSE(evaluate_grasp({}, Vector3d::Zero(), 1.0).force_closure);
  // All contacts in one plane with normals in it: a flat wrench set.
  std::vector<WrenchContact> flat;
  for (int i = 0; i < 10; ++i) flat.push_back({Vector3d(i, 0, 0), Vector3d(0, 1, 0), 0.0, 8});
  const GraspQuality q = evaluate_grasp(flat, Vector3d::Zero(), 1.0);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.volume, 0.0);
  EXPECT_EQ(q.epsilon, 0.0);
}

}  // namespace
}  // namespace prehend
