#include "sphere_mesh_contact.h"

#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>

namespace prehend::detail {

namespace {

// The point of triangle abc nearest p (Ericson, Real-Time Collision
// Detection, 2005, §5.1.5: by the Voronoi region of p).
btVector3 closest_on_triangle(const btVector3& p, const btVector3& a, const btVector3& b, const btVector3& c) {
  const btVector3 ab = b - a, ac = c - a, ap = p - a;
  const btScalar d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const btVector3 bp = p - b;
  const btScalar d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const btScalar vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const btVector3 cp = p - c;
  const btScalar d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const btScalar vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const btScalar va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const btScalar denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Per triangle, the nearest point to the sphere's centre, in the mesh's
// frame; keeps the deepest overlap (the triangles count from either side,
// as Bullet's SphereTriangleDetector counts them).
struct DeepestTriangle : btTriangleCallback {
  btVector3 centre;  // mesh frame
  btScalar radius;
  bool found = false;
  btVector3 point, normal;  // mesh frame; normal from the mesh towards the centre
  btScalar distance = 0;    // < 0: overlap

  DeepestTriangle(btScalar r, const btVector3& c) : centre(c), radius(r) {}

  void processTriangle(btVector3* v, int, int) override {
    const btVector3 p = closest_on_triangle(centre, v[0], v[1], v[2]);
    const btVector3 to_centre = centre - p;
    const btScalar d2 = to_centre.length2();
    if (d2 > radius * radius) return;  // only touching points
    const btScalar length = btSqrt(d2);
    const btScalar d = length - radius;
    if (found && !(d < distance)) return;  // the first of equals
    found = true;
    point = p;
    if (length > SIMD_EPSILON) {
      normal = to_centre / length;
    } else {  // the centre on the triangle: its face normal
      normal = (v[1] - v[0]).cross(v[2] - v[0]).normalized();
    }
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
    DeepestTriangle deepest(r, local);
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
  DeepestTriangle deepest(sphere.getRadius(), local);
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
