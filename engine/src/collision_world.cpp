// Design note. Needs: classify 42 sensor spheres against a few objects every
// tick, fast and deterministic, plus the held object against the rest.
// Approach: one btCollisionWorld; sensors, objects and (while an object is
// held) a convex proxy of the held object are collision objects whose filter
// groups say who may touch whom:
//   object (free)  group kObject      mask kSensor | kHeldProxy
//   object (held)  group kHeldExact   mask kSensor            (fingers keep feeling it)
//   held proxy     group kHeldProxy   mask kObject            (the glass against the table)
//   sensor         group kSensor      mask kObject | kHeldExact
// The broadphase keeps far-apart pairs out of the narrow phase. Each pass
// clears the persistent manifolds first, so every point is this tick's, then
// keeps the deepest point of each manifold with distance <= 0 (Bullet also
// reports positive distances up to its breaking threshold, and a mesh gives
// a point per overlapping triangle).
// A sensor is a sphere: what it meets in an object depends only on where its
// centre is in the object's frame. The pass remembers that, per pair, with
// the result in the object's frame, and skips the narrow phase of a pair
// whose centre has not moved (1 nm) since: the fingers that have stopped on
// a part, and every sensor against the object the hand holds (the held
// phase walked the glass's triangle tree 40 times a tick for the same answer).

#include "prehend/engine/collision_world.h"

#include <btBulletCollisionCommon.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <tuple>

#include "prehend/engine/error.h"
#include "sphere_mesh_contact.h"

namespace prehend {
namespace {

enum Group : int { kObject = 1, kSensor = 2, kHeldProxy = 4, kHeldExact = 8 };
enum Role : int { kRoleObject = 1, kRoleSensor = 2, kRoleProxy = 3 };
constexpr btScalar kShapeMargin = btScalar(0.0005);
constexpr btScalar kBoundsMargin = btScalar(0.001);  // broadphase boxes: the shape's, this much larger

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btTransform bt(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  btMatrix3x3 basis(btScalar(r(0, 0)), btScalar(r(0, 1)), btScalar(r(0, 2)), btScalar(r(1, 0)), btScalar(r(1, 1)),
                    btScalar(r(1, 2)), btScalar(r(2, 0)), btScalar(r(2, 1)), btScalar(r(2, 2)));
  return btTransform(basis, bt(Eigen::Vector3d(t.translation())));
}

Eigen::Isometry3d eig(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = t.getBasis()[r][c];
  out.translation() = eig(t.getOrigin());
  return out;
}

std::unique_ptr<btCollisionShape> primitive_shape(const Primitive& p) {
  std::unique_ptr<btConvexInternalShape> s;
  switch (p.kind) {
    case PrimitiveKind::Box: s = std::make_unique<btBoxShape>(bt(p.half_extents)); break;
    case PrimitiveKind::Cylinder:
      s = std::make_unique<btCylinderShape>(btVector3(btScalar(p.radius), btScalar(p.half_height), btScalar(p.radius)));
      break;
    case PrimitiveKind::Sphere: return std::make_unique<btSphereShape>(btScalar(p.radius));
    case PrimitiveKind::Capsule:
      return std::make_unique<btCapsuleShape>(btScalar(p.radius), btScalar(2.0 * p.half_height));
  }
  // Box and cylinder keep their outer size; a small margin only rounds edges.
  s->setMargin(kShapeMargin);
  return s;
}

// Bullet's shapes for one mesh: the triangle BVH (for the sensors) and the
// convex hull (for a held object against the others). Building them takes
// milliseconds, so worlds made from the same scene share them: the cache
// keeps them as long as somebody else (a Scene) still holds the mesh.
// Shapes are immutable once built.
struct MeshShapes {
  std::shared_ptr<const TriangleMesh> mesh;  // keeps the key alive
  btTriangleMesh triangles{true, false};
  std::unique_ptr<btBvhTriangleMeshShape> bvh;
  btConvexHullShape hull;
  btScalar threshold = 0;  // detail::contact_threshold of the BVH shape
};

std::shared_ptr<MeshShapes> mesh_shapes(const std::shared_ptr<const TriangleMesh>& mesh) {
  static std::mutex mutex;
  static std::map<const TriangleMesh*, std::shared_ptr<MeshShapes>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  // Forget meshes nobody but the cache holds any more.
  for (auto it = cache.begin(); it != cache.end();)
    it = it->second->mesh.use_count() == 1 && it->second.use_count() == 1 ? cache.erase(it) : std::next(it);
  if (auto it = cache.find(mesh.get()); it != cache.end()) return it->second;
  auto shapes = std::make_shared<MeshShapes>();
  shapes->mesh = mesh;
  for (const auto& t : mesh->triangles)
    shapes->triangles.addTriangle(bt(mesh->vertices[t[0]]), bt(mesh->vertices[t[1]]), bt(mesh->vertices[t[2]]));
  shapes->bvh = std::make_unique<btBvhTriangleMeshShape>(&shapes->triangles, true);
  shapes->threshold = detail::contact_threshold(*shapes->bvh);
  // The hull of all vertices, then reduced to its corners (btShapeHull,
  // at most a few dozen): a held object's support mapping runs every tick.
  btConvexHullShape full;
  for (const auto& v : mesh->vertices) full.addPoint(bt(v), false);
  full.setMargin(0);
  btShapeHull reduced(&full);
  reduced.buildHull(0);
  for (int i = 0; i < reduced.numVertices(); ++i) shapes->hull.addPoint(reduced.getVertexPointer()[i], false);
  // The margin first: the cached box includes it (with Bullet's default
  // 4 cm, a held glass's box was 15 cm wide and met the counter it had left).
  shapes->hull.setMargin(kShapeMargin);
  shapes->hull.recalcLocalAabb();
  cache[mesh.get()] = shapes;
  return shapes;
}

}  // namespace

const char* to_string(ContactState state) {
  switch (state) {
    case ContactState::NotCollide: return "not-collide";
    case ContactState::Contact: return "contact";
    case ContactState::Collide: return "collide";
  }
  return "?";
}

const char* to_string(ContactEventKind kind) {
  switch (kind) {
    case ContactEventKind::ContactBegin: return "contact-begin";
    case ContactEventKind::CollideBegin: return "collide-begin";
    case ContactEventKind::CollideEnd: return "collide-end";
    case ContactEventKind::ContactEnd: return "contact-end";
  }
  return "?";
}

struct CollisionWorld::Impl {
  struct Body {
    std::shared_ptr<MeshShapes> mesh;               // meshes only, shared between worlds
    std::unique_ptr<btCollisionShape> primitive;    // primitives only
    btCollisionShape* shape = nullptr;              // exact shape
    btCollisionShape* proxy_shape = nullptr;        // convex: the hull of a mesh, or the primitive
    btCollisionObject exact;
    btCollisionObject proxy;                        // in the world only while held
    std::string name;
  };
  struct Sensor {
    std::unique_ptr<btSphereShape> shape;
    btCollisionObject object;
    btScalar threshold;  // detail::contact_threshold of the shape
  };

  // What a sensor met in an object, in the object's frame, and where the
  // sensor's centre was then.
  struct PairMemo {
    int object;
    Eigen::Vector3d centre;
    bool touching;
    Eigen::Vector3d point, normal;  // object frame
    double depth;
  };
  // One sensor's memos, one per object it has met.
  struct PairMemos {
    std::vector<PairMemo> pairs;
    /// The memo of `object` when the centre (object frame) has not moved by more than 1 nm.
    const PairMemo* find(int object, const Eigen::Vector3d& centre) const {
      for (const PairMemo& m : pairs)
        if (m.object == object) return (m.centre - centre).squaredNorm() <= 1e-18 ? &m : nullptr;
      return nullptr;
    }
    /// Its answer again, carried to where the object is now (nothing when it did not touch).
    static void recall(const PairMemo& m, SensorId sensor, const btTransform& object_pose, double tolerance,
                       std::vector<SensorContact>& out) {
      if (!m.touching) return;
      const Eigen::Isometry3d pose = eig(object_pose);
      const ContactState state = m.depth > tolerance ? ContactState::Collide : ContactState::Contact;
      out.push_back({sensor, m.object, state, pose * m.point, pose.linear() * m.normal, m.depth});
    }
    /// Keeps what the narrow phase found (`contact`, or nothing) for `object`.
    void remember(int object, const Eigen::Vector3d& centre, const SensorContact* contact, const btTransform& object_pose) {
      PairMemo m{object, centre, contact != nullptr, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0};
      if (contact) {
        const Eigen::Isometry3d object_from_world = eig(object_pose).inverse();
        m.point = object_from_world * contact->point;
        m.normal = object_from_world.linear() * contact->normal;
        m.depth = contact->depth;
      }
      for (PairMemo& e : pairs)
        if (e.object == object) {
          e = m;
          return;
        }
      pairs.push_back(m);
    }
  };
  struct Pending {
    int sensor, object;
    Eigen::Vector3d centre;
  };
  /// A sensor against a mesh object, answered without Bullet's per-triangle
  /// algorithms (sphere_mesh_contact.h); false when the object is not a
  /// mesh. `found` tells whether they touch, and then `out` is the contact.
  bool mesh_contact(SensorId id, const btCollisionObject& object, double tol, bool& found, SensorContact& out) const {
    const Body& body = *objects[object.getUserIndex2()];
    if (!body.mesh) return false;
    const Sensor& sensor = *sensors[id];
    detail::SphereMeshContact c;
    found = detail::deepest_sphere_mesh_contact(*body.mesh->bvh, object.getWorldTransform(), *sensor.shape,
                                                sensor.object.getWorldTransform().getOrigin(),
                                                btMin(sensor.threshold, body.mesh->threshold), c);
    if (found) {
      const ContactState state = c.depth > tol ? ContactState::Collide : ContactState::Contact;
      out = {id, object.getUserIndex2(), state, eig(c.point), eig(c.into).normalized(), double(c.depth)};
    }
    return true;
  }
  // Runs the narrow phase only for sensor-object pairs whose relative
  // placement changed; the others' results come from the memo.
  struct Dispatcher : btCollisionDispatcher {
    Impl* impl;
    Dispatcher(btCollisionConfiguration* c, Impl* i) : btCollisionDispatcher(c), impl(i) { setNearCallback(&near); }
    static void near(btBroadphasePair& pair, btCollisionDispatcher& d, const btDispatcherInfo& info);
  };

  // Bullet's default pools hold 4,096 manifolds and algorithms (about 5 MB,
  // every page touched when the world is made, a third of a short run's
  // set-up); a few hundred sensor-object pairs are what a scene has, and the
  // pools grow from the heap beyond that.
  static btDefaultCollisionConstructionInfo pool_sizes() {
    btDefaultCollisionConstructionInfo info;
    info.m_defaultMaxPersistentManifoldPoolSize = 256;
    info.m_defaultMaxCollisionAlgorithmPoolSize = 256;
    return info;
  }
  btDefaultCollisionConfiguration configuration{pool_sizes()};
  Dispatcher dispatcher{&configuration, this};
  btDbvtBroadphase broadphase;
  // Bounds are refreshed here, for what moved, instead of Bullet's pass over
  // every active object, which also grows each box by its 2 cm contact
  // breaking threshold: a sensor 2 cm from an object would meet it in the
  // narrow phase every tick, though only touching points (distance <= 0)
  // are kept.
  struct World : btCollisionWorld {
    using btCollisionWorld::btCollisionWorld;
    void updateAabbs() override {}
  };
  World world{&dispatcher, &broadphase, &configuration};
  void refresh_bounds(btCollisionObject& object) {
    btVector3 lo, hi;
    object.getCollisionShape()->getAabb(object.getWorldTransform(), lo, hi);
    const btVector3 margin(kBoundsMargin, kBoundsMargin, kBoundsMargin);
    broadphase.setAabb(object.getBroadphaseHandle(), lo - margin, hi + margin, &dispatcher);
  }
  std::vector<std::unique_ptr<Body>> objects;
  std::vector<std::unique_ptr<Sensor>> sensors;
  std::vector<PairMemos> memo;        // per sensor, for detect()
  std::vector<PairMemos> query_memo;  // per sensor, for query()
  std::vector<btCollisionObject*> overlapping;    // query() scratch
  std::vector<SensorContact> answered;      // this pass: pairs answered from the memo or without manifolds
  std::vector<Pending> computed;            // this pass: pairs sent to the narrow phase
  double tolerance = 0.0;                   // the world's, for the near callback
};

void CollisionWorld::Impl::Dispatcher::near(btBroadphasePair& pair, btCollisionDispatcher& d, const btDispatcherInfo& info) {
  // btDbvtBroadphase drops the pairs whose boxes have parted only a few per
  // pass, so the cache holds stale ones for many ticks (a lifted glass and
  // the counter it left, 120 ticks of hull-triangle tests finding nothing):
  // a pair whose boxes do not overlap has nothing to find.
  if (!TestAabbAgainstAabb2(pair.m_pProxy0->m_aabbMin, pair.m_pProxy0->m_aabbMax, pair.m_pProxy1->m_aabbMin,
                            pair.m_pProxy1->m_aabbMax))
    return;
  Impl& impl = *static_cast<Dispatcher&>(d).impl;
  const auto* a = static_cast<const btCollisionObject*>(pair.m_pProxy0->m_clientObject);
  const auto* b = static_cast<const btCollisionObject*>(pair.m_pProxy1->m_clientObject);
  if (a->getUserIndex() == kRoleSensor) std::swap(a, b);
  if (b->getUserIndex() == kRoleSensor && a->getUserIndex() == kRoleObject) {
    const int sensor = b->getUserIndex2(), object = a->getUserIndex2();
    const Eigen::Vector3d centre = eig(a->getWorldTransform().invXform(b->getWorldTransform().getOrigin()));
    if (const PairMemo* m = impl.memo[sensor].find(object, centre)) {
      PairMemos::recall(*m, sensor, a->getWorldTransform(), impl.tolerance, impl.answered);
      return;
    }
    impl.computed.push_back({sensor, object, centre});
    bool touching = false;
    SensorContact contact;
    if (impl.mesh_contact(sensor, *a, impl.tolerance, touching, contact)) {
      if (touching) impl.answered.push_back(contact);
      return;
    }
  }
  btCollisionDispatcher::defaultNearCallback(pair, d, info);
}

CollisionWorld::CollisionWorld(const Scene& scene) : impl_(std::make_unique<Impl>()), tolerance_(scene.tolerance) {
  impl_->tolerance = tolerance_;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    auto body = std::make_unique<Impl::Body>();
    body->name = o.name;
    if (const auto* prim = std::get_if<Primitive>(&o.shape)) {
      body->primitive = primitive_shape(*prim);
      body->shape = body->proxy_shape = body->primitive.get();
    } else {
      body->mesh = mesh_shapes(std::get<std::shared_ptr<const TriangleMesh>>(o.shape));
      body->shape = body->mesh->bvh.get();
      body->proxy_shape = &body->mesh->hull;
    }
    body->exact.setCollisionShape(body->shape);
    body->exact.setWorldTransform(bt(o.world_from_object));
    body->exact.setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT | btCollisionObject::CF_NO_CONTACT_RESPONSE);
    body->exact.setActivationState(ISLAND_SLEEPING);
    body->exact.setUserIndex(kRoleObject);
    body->exact.setUserIndex2(static_cast<int>(i));
    body->proxy.setCollisionShape(body->proxy_shape);
    body->proxy.setCollisionFlags(btCollisionObject::CF_NO_CONTACT_RESPONSE);
    body->proxy.setUserIndex(kRoleProxy);
    body->proxy.setUserIndex2(static_cast<int>(i));
    impl_->world.addCollisionObject(&body->exact, kObject, kSensor | kHeldProxy);
    impl_->refresh_bounds(body->exact);
    impl_->objects.push_back(std::move(body));
  }
  attachments_.resize(scene.objects.size());
  const std::size_t pairs = 64 * (scene.objects.size() + 1);
  contacts_.reserve(pairs);
  previous_.reserve(pairs);
  events_.reserve(2 * pairs);
  object_contacts_.reserve(pairs);
}

CollisionWorld::~CollisionWorld() {
  for (auto& s : impl_->sensors) impl_->world.removeCollisionObject(&s->object);
  for (std::size_t i = 0; i < impl_->objects.size(); ++i) {
    impl_->world.removeCollisionObject(&impl_->objects[i]->exact);
    if (attachments_[i].active) impl_->world.removeCollisionObject(&impl_->objects[i]->proxy);
  }
}

int CollisionWorld::object_count() const { return static_cast<int>(impl_->objects.size()); }

ObjectId CollisionWorld::object_id(std::string_view name) const {
  for (std::size_t i = 0; i < impl_->objects.size(); ++i)
    if (impl_->objects[i]->name == name) return static_cast<ObjectId>(i);
  throw InputError("no object '" + std::string(name) + "' in the scene");
}

const std::string& CollisionWorld::object_name(ObjectId id) const { return impl_->objects.at(id)->name; }

Eigen::Isometry3d CollisionWorld::object_pose(ObjectId id) const {
  return eig(impl_->objects.at(id)->exact.getWorldTransform());
}

SensorId CollisionWorld::add_sensors(int human, std::span<const SensorDef> defs) {
  const SensorId first = sensor_count();
  for (const SensorDef& def : defs) {
    if (!(def.radius > 0.0)) throw InputError("sensor '" + def.name + "' needs a positive radius");
    auto s = std::make_unique<Impl::Sensor>();
    s->shape = std::make_unique<btSphereShape>(btScalar(def.radius));
    s->threshold = detail::contact_threshold(*s->shape);
    s->object.setCollisionShape(s->shape.get());
    s->object.setCollisionFlags(btCollisionObject::CF_NO_CONTACT_RESPONSE);
    s->object.setActivationState(DISABLE_DEACTIVATION);
    s->object.setUserIndex(kRoleSensor);
    s->object.setUserIndex2(sensor_count());
    impl_->world.addCollisionObject(&s->object, kSensor, kObject | kHeldExact);
    impl_->refresh_bounds(s->object);
    impl_->sensors.push_back(std::move(s));
    impl_->memo.emplace_back();
    impl_->query_memo.emplace_back();
    sensors_.push_back({def, human, ContactState::NotCollide});
  }
  contacts_.reserve(contacts_.capacity() + 4 * defs.size());
  previous_.reserve(contacts_.capacity());
  events_.reserve(2 * contacts_.capacity());
  return first;
}

Eigen::Vector3d CollisionWorld::sensor_position(SensorId id) const {
  return eig(impl_->sensors.at(id)->object.getWorldTransform().getOrigin());
}

void CollisionWorld::update_human(int human, const BodyState& state) {
  for (std::size_t i = 0; i < sensors_.size(); ++i) {
    if (sensors_[i].human != human) continue;
    const SensorDef& d = sensors_[i].def;
    const btVector3 centre = bt(Eigen::Vector3d(state.world_from_joint[d.joint] * d.joint_point));
    btCollisionObject& object = impl_->sensors[i]->object;
    if (object.getWorldTransform().getOrigin() == centre) continue;  // this sensor's segment did not move
    btTransform t = btTransform::getIdentity();
    t.setOrigin(centre);
    object.setWorldTransform(t);
    impl_->refresh_bounds(object);
  }
  for (std::size_t i = 0; i < attachments_.size(); ++i) {
    const Attachment& a = attachments_[i];
    if (!a.active || a.human != human) continue;
    const btTransform t = bt(state.world_from_joint[a.joint] * a.joint_from_object);
    impl_->objects[i]->exact.setWorldTransform(t);
    impl_->objects[i]->proxy.setWorldTransform(t);
    impl_->refresh_bounds(impl_->objects[i]->exact);
    impl_->refresh_bounds(impl_->objects[i]->proxy);
  }
}

void CollisionWorld::attach(ObjectId object, int human, JointId joint, const BodyState& state) {
  Attachment& a = attachments_.at(object);
  Impl::Body& b = *impl_->objects[object];
  if (a.active) detach(object);
  a = {true, human, joint, state.world_from_joint[joint].inverse() * eig(b.exact.getWorldTransform())};
  // Re-file the object: sensors still feel it, and its proxy meets the rest.
  impl_->world.removeCollisionObject(&b.exact);
  b.exact.setCollisionFlags(btCollisionObject::CF_KINEMATIC_OBJECT | btCollisionObject::CF_NO_CONTACT_RESPONSE);
  b.exact.setActivationState(DISABLE_DEACTIVATION);
  impl_->world.addCollisionObject(&b.exact, kHeldExact, kSensor);
  b.proxy.setWorldTransform(b.exact.getWorldTransform());
  b.proxy.setActivationState(DISABLE_DEACTIVATION);
  impl_->world.addCollisionObject(&b.proxy, kHeldProxy, kObject);
  impl_->refresh_bounds(b.exact);
  impl_->refresh_bounds(b.proxy);
}

void CollisionWorld::detach(ObjectId object) {
  Attachment& a = attachments_.at(object);
  if (!a.active) return;
  Impl::Body& b = *impl_->objects[object];
  impl_->world.removeCollisionObject(&b.proxy);
  impl_->world.removeCollisionObject(&b.exact);
  b.exact.setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT | btCollisionObject::CF_NO_CONTACT_RESPONSE);
  b.exact.setActivationState(ISLAND_SLEEPING);
  impl_->world.addCollisionObject(&b.exact, kObject, kSensor | kHeldProxy);
  impl_->refresh_bounds(b.exact);
  a = Attachment{};
}

void CollisionWorld::set_object_pose(ObjectId object, const Eigen::Isometry3d& pose) {
  if (attachments_.at(object).active) throw InputError("object '" + object_name(object) + "' is held; detach it first");
  Impl::Body& b = *impl_->objects[object];
  b.exact.setWorldTransform(bt(pose));
  impl_->refresh_bounds(b.exact);
}

bool CollisionWorld::is_attached(ObjectId object) const { return attachments_.at(object).active; }

void CollisionWorld::detect() {
  std::swap(previous_, contacts_);
  contacts_.clear();
  events_.clear();
  object_contacts_.clear();

  btDispatcher& dispatcher = impl_->dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) dispatcher.getManifoldByIndexInternal(m)->clearManifold();
  impl_->answered.clear();
  impl_->computed.clear();
  impl_->world.performDiscreteCollisionDetection();

  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const auto* a = static_cast<const btCollisionObject*>(manifold->getBody0());
    const auto* b = static_cast<const btCollisionObject*>(manifold->getBody1());
    // Deepest point with distance <= 0.
    int deepest = -1;
    btScalar best = 0;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btScalar d = manifold->getContactPoint(p).getDistance();
      if (d <= 0 && (deepest < 0 || d < best)) {
        deepest = p;
        best = d;
      }
    }
    if (deepest < 0) continue;
    const btManifoldPoint& cp = manifold->getContactPoint(deepest);
    const double depth = -double(best);
    const ContactState state = depth > tolerance_ ? ContactState::Collide : ContactState::Contact;
    // normalWorldOnB points out of B towards A.
    const bool sensor_is_a = a->getUserIndex() == kRoleSensor;
    const bool sensor_is_b = b->getUserIndex() == kRoleSensor;
    if (sensor_is_a || sensor_is_b) {
      const btCollisionObject* sensor = sensor_is_a ? a : b;
      const btCollisionObject* object = sensor_is_a ? b : a;
      const Eigen::Vector3d into = sensor_is_a ? eig(-cp.m_normalWorldOnB) : eig(cp.m_normalWorldOnB);
      const Eigen::Vector3d point = sensor_is_a ? eig(cp.getPositionWorldOnB()) : eig(cp.getPositionWorldOnA());
      contacts_.push_back({sensor->getUserIndex2(), object->getUserIndex2(), state, point, into.normalized(), depth});
    } else {
      const bool held_is_a = a->getUserIndex() == kRoleProxy;
      const btCollisionObject* held = held_is_a ? a : b;
      const btCollisionObject* other = held_is_a ? b : a;
      const Eigen::Vector3d into = held_is_a ? eig(-cp.m_normalWorldOnB) : eig(cp.m_normalWorldOnB);
      const Eigen::Vector3d point = held_is_a ? eig(cp.getPositionWorldOnB()) : eig(cp.getPositionWorldOnA());
      object_contacts_.push_back({held->getUserIndex2(), other->getUserIndex2(), state, point, into.normalized(), depth});
    }
  }
  // The memo's and the meshes' answers join the narrow phase's (a pair has one or the other).
  contacts_.insert(contacts_.end(), impl_->answered.begin(), impl_->answered.end());
  auto by_pair = [](const auto& x, const auto& y) { return std::tie(x.sensor, x.object) < std::tie(y.sensor, y.object); };
  std::sort(contacts_.begin(), contacts_.end(), by_pair);
  // Remember what the narrow phase found (or did not) for the pairs it ran.
  for (const Impl::Pending& p : impl_->computed) {
    const SensorContact key{p.sensor, p.object, ContactState::NotCollide, {}, {}, 0.0};
    const auto found = std::lower_bound(contacts_.begin(), contacts_.end(), key, by_pair);
    const bool touching = found != contacts_.end() && found->sensor == p.sensor && found->object == p.object;
    impl_->memo[p.sensor].remember(p.object, p.centre, touching ? &*found : nullptr,
                                   impl_->objects[p.object]->exact.getWorldTransform());
  }

  std::sort(object_contacts_.begin(), object_contacts_.end(),
            [](const auto& x, const auto& y) { return std::tie(x.held, x.other) < std::tie(y.held, y.other); });

  // Events: merge the sorted lists of the previous and this pass.
  auto emit = [&](SensorId s, ObjectId o, ContactState before, ContactState after) {
    using K = ContactEventKind;
    if (before == ContactState::NotCollide && after != ContactState::NotCollide) events_.push_back({K::ContactBegin, s, o});
    if (before != ContactState::Collide && after == ContactState::Collide) events_.push_back({K::CollideBegin, s, o});
    if (before == ContactState::Collide && after != ContactState::Collide) events_.push_back({K::CollideEnd, s, o});
    if (before != ContactState::NotCollide && after == ContactState::NotCollide) events_.push_back({K::ContactEnd, s, o});
  };
  std::size_t i = 0, j = 0;
  while (i < previous_.size() || j < contacts_.size()) {
    if (j == contacts_.size() || (i < previous_.size() && by_pair(previous_[i], contacts_[j]))) {
      emit(previous_[i].sensor, previous_[i].object, previous_[i].state, ContactState::NotCollide);
      ++i;
    } else if (i == previous_.size() || by_pair(contacts_[j], previous_[i])) {
      emit(contacts_[j].sensor, contacts_[j].object, ContactState::NotCollide, contacts_[j].state);
      ++j;
    } else {
      emit(contacts_[j].sensor, contacts_[j].object, previous_[i].state, contacts_[j].state);
      ++i;
      ++j;
    }
  }
  for (SensorSlot& s : sensors_) s.state = ContactState::NotCollide;
  for (const SensorContact& c : contacts_) sensors_[c.sensor].state = std::max(sensors_[c.sensor].state, c.state);
}

namespace {

// Collects the deepest point per object for one sensor (contactTest).
struct DeepestPerObject : btCollisionWorld::ContactResultCallback {
  const btCollisionObject* sensor;
  SensorId sensor_id;
  double tolerance;
  std::vector<SensorContact>* out;
  std::size_t first;  // this sensor's entries start here in *out

  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int,
                           const btCollisionObjectWrapper* w1, int, int) override {
    if (cp.getDistance() > 0) return 0;
    const bool sensor_is_a = w0->getCollisionObject() == sensor;
    const btCollisionObject* object = sensor_is_a ? w1->getCollisionObject() : w0->getCollisionObject();
    if (object->getUserIndex() != kRoleObject) return 0;
    const double depth = -double(cp.getDistance());
    const ContactState state = depth > tolerance ? ContactState::Collide : ContactState::Contact;
    const Eigen::Vector3d into = sensor_is_a ? eig(-cp.m_normalWorldOnB) : eig(cp.m_normalWorldOnB);
    const Eigen::Vector3d point = sensor_is_a ? eig(cp.getPositionWorldOnB()) : eig(cp.getPositionWorldOnA());
    const ObjectId id = object->getUserIndex2();
    for (std::size_t k = first; k < out->size(); ++k) {
      SensorContact& c = (*out)[k];
      if (c.object != id) continue;
      if (depth > c.depth) c = {sensor_id, id, state, point, into.normalized(), depth};
      return 0;
    }
    out->push_back({sensor_id, id, state, point, into.normalized(), depth});
    return 0;
  }
};

}  // namespace

// The objects whose bounds overlap a sensor's, that a sensor may touch.
struct SensorOverlaps : btBroadphaseAabbCallback {
  std::vector<btCollisionObject*>* out;
  bool process(const btBroadphaseProxy* proxy) override {
    if ((proxy->m_collisionFilterGroup & (kObject | kHeldExact)) && (proxy->m_collisionFilterMask & kSensor))
      out->push_back(static_cast<btCollisionObject*>(proxy->m_clientObject));
    return true;
  }
};

void CollisionWorld::query(std::span<const SensorId> ids, const BodyState& state, std::vector<SensorContact>& out) const {
  // As contactTest() does (broadphase bounds, then each pair's narrow
  // phase), but a pair whose sphere centre in the object's frame is where it
  // was at this pair's last query gives that query's answer: a finger's
  // look-ahead moves only its distal segments, a hand's thumb placements
  // leave the other fingers where they were.
  out.clear();
  if (ids.empty()) return;
  // One broadphase test for the box around all the spheres first: a hand in
  // the air (most of a reach's path samples) meets nothing, and that costs
  // one test instead of one per sensor.
  btVector3 all_lo(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT), all_hi = -all_lo;
  for (SensorId id : ids) {
    const SensorDef& d = sensors_.at(id).def;
    const btVector3 centre = bt(Eigen::Vector3d(state.world_from_joint[d.joint] * d.joint_point));
    const btScalar r = btScalar(d.radius);
    all_lo.setMin(centre - btVector3(r, r, r));
    all_hi.setMax(centre + btVector3(r, r, r));
  }
  impl_->overlapping.clear();
  SensorOverlaps near_any;
  near_any.out = &impl_->overlapping;
  impl_->broadphase.aabbTest(all_lo, all_hi, near_any);
  if (impl_->overlapping.empty()) return;
  for (SensorId id : ids) {
    btCollisionObject& object = impl_->sensors.at(id)->object;
    const SensorDef& d = sensors_[id].def;
    const btTransform saved = object.getWorldTransform();
    btTransform t = btTransform::getIdentity();
    t.setOrigin(bt(Eigen::Vector3d(state.world_from_joint[d.joint] * d.joint_point)));
    object.setWorldTransform(t);
    btVector3 lo, hi;
    object.getCollisionShape()->getAabb(t, lo, hi);
    impl_->overlapping.clear();
    SensorOverlaps overlaps;
    overlaps.out = &impl_->overlapping;
    impl_->broadphase.aabbTest(lo, hi, overlaps);
    Impl::PairMemos& memo = impl_->query_memo[id];
    for (btCollisionObject* other : impl_->overlapping) {
      const int oid = other->getUserIndex2();
      const Eigen::Vector3d centre = eig(other->getWorldTransform().invXform(t.getOrigin()));
      if (const Impl::PairMemo* m = memo.find(oid, centre)) {
        Impl::PairMemos::recall(*m, id, other->getWorldTransform(), tolerance_, out);
        continue;
      }
      bool touching = false;
      SensorContact contact;
      if (impl_->mesh_contact(id, *other, tolerance_, touching, contact)) {
        if (touching) out.push_back(contact);
        memo.remember(oid, centre, touching ? &out.back() : nullptr, other->getWorldTransform());
        continue;
      }
      DeepestPerObject callback;
      callback.m_collisionFilterGroup = kSensor;
      callback.m_collisionFilterMask = kObject | kHeldExact;
      callback.sensor = &object;
      callback.sensor_id = id;
      callback.tolerance = tolerance_;
      callback.out = &out;
      callback.first = out.size();
      impl_->world.contactPairTest(&object, other, callback);
      memo.remember(oid, centre, out.size() > callback.first ? &out.back() : nullptr, other->getWorldTransform());
    }
    object.setWorldTransform(saved);
  }
  std::sort(out.begin(), out.end(),
            [](const auto& x, const auto& y) { return std::tie(x.sensor, x.object) < std::tie(y.sensor, y.object); });
}

}  // namespace prehend
