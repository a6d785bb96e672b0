#include "sphere_mesh_contact.h"

#include <BulletCollision/CollisionDispatch/SphereTriangleDetector.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

namespace prehend::detail {

namespace {

// Per triangle, Bullet's sphere-triangle test (the one
// btSphereTriangleCollisionAlgorithm runs), in the mesh's frame; keeps the
// deepest point. One triangle shape and one detector serve every triangle.
struct DeepestTriangle : btTriangleCallback {
  btVector3 centre;  // mesh frame
  btScalar threshold;
  btTriangleShape triangle{btVector3(0, 0, 0), btVector3(0, 0, 0), btVector3(0, 0, 0)};
  SphereTriangleDetector detector;
  bool found = false;
  btVector3 point, normal;  // mesh frame; normal from the mesh towards the centre
  btScalar distance = 0;    // < 0: overlap

  DeepestTriangle(btSphereShape* sphere, const btVector3& c, btScalar t)
      : centre(c), threshold(t), detector(sphere, &triangle, t) {}

  void processTriangle(btVector3* v, int, int) override {
    triangle.m_vertices1[0] = v[0];
    triangle.m_vertices1[1] = v[1];
    triangle.m_vertices1[2] = v[2];
    btVector3 p, n;
    btScalar d = 0, time_of_impact = 1;
    if (!detector.collide(centre, p, n, d, time_of_impact, threshold)) return;
    if (d > 0 || (found && !(d < distance))) return;  // only touching points; the first of equals
    found = true;
    point = p;
    normal = n;
    distance = d;
  }
};

}  // namespace

btScalar contact_threshold(const btCollisionShape& shape) {
  return shape.getContactBreakingThreshold(gContactBreakingThreshold);
}

bool deepest_sphere_mesh_contact(const btBvhTriangleMeshShape& mesh, const btTransform& world_from_mesh,
                                 const btSphereShape& sphere, const btVector3& centre, btScalar threshold,
                                 SphereMeshContact& out) {
  // Separations up to the threshold are reported by the test and dropped
  // here, as the manifold path dropped them.
  const btVector3 local = world_from_mesh.invXform(centre);
  // SphereTriangleDetector reads the radius through a non-const pointer
  // but does not change the shape.
  DeepestTriangle deepest(const_cast<btSphereShape*>(&sphere), local, threshold);
  const btScalar reach = sphere.getRadius() + threshold;
  const btVector3 half(reach, reach, reach);
  mesh.processAllTriangles(&deepest, local - half, local + half);
  if (!deepest.found) return false;
  out.point = world_from_mesh * deepest.point;
  out.into = -(world_from_mesh.getBasis() * deepest.normal);
  out.depth = -deepest.distance;
  return true;
}

}  // namespace prehend::detail
