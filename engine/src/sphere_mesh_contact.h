// A sensor sphere against a triangle mesh, the deepest point only.
//
// Bullet's own path for a sphere against a btBvhTriangleMeshShape
// (btConvexConcaveCollisionAlgorithm) makes, for every triangle the BVH
// reports, a triangle shape, a collision-object wrapper and a pooled
// sphere-triangle algorithm, and feeds each point through a persistent
// manifold that the pass then searches for the deepest one: most of a
// tick's collision time went there, not into the geometry. This walks the
// same Bullet BVH (processAllTriangles) and takes each triangle's point
// nearest the centre (Ericson 2005, §5.1.5), keeping the deepest: the
// answers of Bullet's SphereTriangleDetector, without its per-triangle
// plane and edge tests (the scenario suite's tracks are byte-identical).

#pragma once

#include <btBulletCollisionCommon.h>

namespace prehend::detail {

struct SphereMeshContact {
  btVector3 point;   ///< on the mesh, world frame
  btVector3 into;    ///< unit, from the sphere into the mesh, world frame
  btScalar depth;    ///< how far the sphere overlaps the mesh (>= 0)
};

/// The contact threshold Bullet's dispatcher gives a manifold between two
/// shapes (the smaller of their relative thresholds): the sphere-triangle
/// test reports separations up to it. A shape's is a virtual walk to its
/// bounds, so callers work it out once per shape.
btScalar contact_threshold(const btCollisionShape& shape);

/// The deepest point where `sphere`, centred at `centre` (world), touches
/// or overlaps `mesh` placed at `world_from_mesh`; false when it does not
/// (distance > 0). Triangles count from either side, as in Bullet: a sphere
/// across the surface is as deep as it overlaps it. A sphere wholly inside a
/// closed mesh (no triangle within its radius) is in contact too, as deep as
/// its radius plus its centre's distance to the nearest surface: deeper than
/// any overlap, so a planner never takes a fingertip sunk into a thick table
/// top for one clear of it.
/// `threshold`: the smaller of the two shapes' contact_threshold().
bool deepest_sphere_mesh_contact(const btBvhTriangleMeshShape& mesh, const btTransform& world_from_mesh,
                                 const btSphereShape& sphere, const btVector3& centre, btScalar threshold,
                                 SphereMeshContact& out);

}  // namespace prehend::detail
