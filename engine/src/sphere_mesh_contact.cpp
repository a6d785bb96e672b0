#include "sphere_mesh_contact.h"

#include <BulletCollision/CollisionDispatch/SphereTriangleDetector.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>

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

// Counts the triangles a ray crosses (btTriangleRaycastCallback keeps only
// hits nearer than its hit fraction: leaving it at 1 keeps them all).
struct Crossings : btTriangleRaycastCallback {
  int count = 0;
  Crossings(const btVector3& from, const btVector3& to) : btTriangleRaycastCallback(from, to) {}
  btScalar reportHit(const btVector3&, btScalar, int, int) override {
    ++count;
    return m_hitFraction;
  }
};

// Whether a sphere (centre in the mesh frame) is wholly inside the mesh's
// volume, given that it touches no triangle: its centre at least its radius
// inside the mesh's box, and rays straight up and straight down from it
// both crossing the surface an odd number of times. (Two rays, so that an
// open mesh reads as outside where it is open: a point in a cup's mouth
// crosses nothing going up.)
bool inside(const btBvhTriangleMeshShape& mesh, const btVector3& local, btScalar radius) {
  const btVector3& lo = mesh.getLocalAabbMin();
  const btVector3& hi = mesh.getLocalAabbMax();
  for (int k = 0; k < 3; ++k)
    if (!(local[k] > lo[k] + radius && local[k] < hi[k] - radius)) return false;
  for (const btScalar end : {hi.y() + btScalar(0.01), lo.y() - btScalar(0.01)}) {
    Crossings crossings(local, btVector3(local.x(), end, local.z()));
    // performRaycast only walks the tree; it is not const in Bullet 3.24.
    const_cast<btBvhTriangleMeshShape&>(mesh).performRaycast(&crossings, crossings.m_from, crossings.m_to);
    if (crossings.count % 2 == 0) return false;
  }
  return true;
}

// For a sphere wholly inside the mesh: the nearest point of the surface to
// its centre (mesh frame), found by spheres doubling in radius from the
// sensor's until one reaches the surface.
bool nearest_surface(const btBvhTriangleMeshShape& mesh, const btVector3& local, btScalar radius, btVector3& point,
                     btScalar& distance) {
  const btScalar span = (mesh.getLocalAabbMax() - mesh.getLocalAabbMin()).length();
  for (btScalar r = 2 * radius; r < 2 * span; r *= 2) {
    btSphereShape probe(r);
    DeepestTriangle deepest(&probe, local, 0);
    const btVector3 half(r, r, r);
    mesh.processAllTriangles(&deepest, local - half, local + half);
    if (!deepest.found) continue;
    point = deepest.point;
    distance = r + deepest.distance;
    return true;
  }
  return false;
}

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
  if (!deepest.found) {
    // No triangle near the sphere: it is clear of the mesh, or wholly
    // inside it (a fingertip sunk into a thick table top), which is the
    // deepest contact of all.
    btVector3 point;
    btScalar distance = 0;
    if (!inside(mesh, local, sphere.getRadius()) || !nearest_surface(mesh, local, sphere.getRadius(), point, distance)) return false;
    out.point = world_from_mesh * point;
    out.into = world_from_mesh.getBasis() * (local - point).normalized();
    out.depth = sphere.getRadius() + distance;
    return true;
  }
  out.point = world_from_mesh * deepest.point;
  out.into = -(world_from_mesh.getBasis() * deepest.normal);
  out.depth = -deepest.distance;
  return true;
}

}  // namespace prehend::detail
