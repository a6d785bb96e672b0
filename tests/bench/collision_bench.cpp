// One collision pass for two hands (42 sensors) against the kitchen scene
// (counter, a 2,432-triangle glass, mug, bottle, pen, ball, coin). The right
// hand's palm rests on the glass and its fingers close over 240 ticks (2 s at
// 120 Hz), each finger stopping where one of its sensors first touches the
// glass (as the grasp's motor programs will); the left hand hangs. Each pass
// moves both hands' sensors and runs detect(). Passes remember each pair's
// answer while the sphere has not moved relative to the object (stopped
// fingers, the hanging hand): the "Moving" case shifts the whole body by a
// micrometre every pass, so every pair's narrow phase runs, as when nothing
// is at rest. query() is the same pass for poses other than the world's.
// The peer in the same run is Bullet's own pipeline doing the same job as
// documented: the 42 spheres as collision objects in a btDbvtBroadphase
// with the scene's shapes, btCollisionWorld::performDiscreteCollisionDetection
// and the deepest touching point of each manifold (what Prehend did up to
// session 4).

#include <benchmark/benchmark.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <vector>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/arm_ik.h"
#include "prehend/engine/collision_world.h"
#include "prehend/plans/scene_file.h"

namespace {

using namespace prehend;

struct Kitchen {
  Scene scene = load_scene(PREHEND_SOURCE_DIR "/assets/scenes/kitchen.xml");
  Body body = make_body(scene.find_human("alice")->measurements);
  std::vector<BodyState> poses, moving;  // moving: each shifted 1 um further than the last
  CollisionWorld world{scene};
  std::vector<SensorId> all;

  Kitchen() {
    BodyState state(body);
    state.world_from_body = scene.find_human("alice")->world_from_body;
    forward_kinematics(body, state);
    const auto right = hand_sensor_layout(body, 'r'), left = hand_sensor_layout(body, 'l');
    world.add_sensors(0, right);
    world.add_sensors(0, left);
    for (int i = 0; i < world.sensor_count(); ++i) all.push_back(i);
    // Palm on the glass: the tool is the palm surface point, fingers pointing
    // forward and 30 deg down (level fingers would need more radial deviation
    // than the wrist has, with the forearm sloping down to the counter).
    const SensorDef& palm = right.back();
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    tool.translation() = palm.joint_point + Eigen::Vector3d(palm.radius, 0, 0);
    const ArmIk ik(body, body.chain("r_arm"), tool);
    const SceneObject& glass = *scene.find_object("glass");
    const Eigen::Vector3d axis = glass.world_from_object * glass.find_part("body")->object_from_part.translation();
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = axis - Eigen::Vector3d(glass.find_part("body")->primitive.radius, 0, 0);
    target.linear() = Eigen::AngleAxisd(-EIGEN_PI / 3, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const IkResult r = ik.solve(state, target, state.q);
    if (!r.converged()) std::fprintf(stderr, "warning: palm placement %s\n", r.describe().c_str());
    std::vector<bool> stopped(6, false);
    std::vector<SensorContact> touching;
    for (int tick = 0; tick < 240; ++tick) {
      const double k = tick / 239.0;
      BodyState next = state;
      for (int f = 1; f <= 5; ++f) {
        if (stopped[f]) continue;
        const std::string n = std::to_string(f);
        if (f == 1) {
          next.q[body.dof("r_carpometacarpal_1.flexion")] = k * 0.6;
          next.q[body.dof("r_carpometacarpal_1.abduction")] = k * 0.5;
        } else {
          next.q[body.dof("r_metacarpophalangeal_" + n + ".flexion")] = k * 1.2;
          next.q[body.dof("r_carpal_proximal_interphalangeal_" + n + ".flexion")] = k * 1.2;
        }
      }
      body.constrain(next.q);
      forward_kinematics(body, next);
      for (int f = 1; f <= 5; ++f) {
        if (stopped[f]) continue;
        std::vector<SensorId> finger;
        for (int i = 0; i < 21; ++i)
          if (right[i].finger == f) finger.push_back(i);
        world.query(finger, next, touching);
        if (!touching.empty()) {
          stopped[f] = true;  // keep this finger where it was
          if (std::getenv("PREHEND_BENCH_VERBOSE")) std::fprintf(stderr, "finger %d stops at tick %d\n", f, tick);
          for (DofId d : body.chain(finger_chain_names('r')[f - 1]).dofs) next.q[d] = state.q[d];
        }
      }
      forward_kinematics(body, next);
      state = next;
      poses.push_back(state);
    }
    for (std::size_t i = 0; i < 4 * poses.size(); ++i) {
      BodyState shifted = poses[i % poses.size()];
      shifted.world_from_body.translation().x() += 1e-6 * double(i);
      forward_kinematics(body, shifted);
      moving.push_back(std::move(shifted));
    }
  }
};

Kitchen& kitchen() {
  static Kitchen k;
  return k;
}

void report_percentiles(benchmark::State& st, std::vector<double>& us) {
  std::sort(us.begin(), us.end());
  st.counters["median_us"] = us[us.size() / 2];
  st.counters["p99_us"] = us[us.size() * 99 / 100];
}

void collision_pass(benchmark::State& st, const std::vector<BodyState>& poses) {
  Kitchen& k = kitchen();
  std::vector<double> us;
  us.reserve(1 << 20);
  std::size_t tick = 0, contacts = 0;
  for (auto _ : st) {
    const BodyState& pose = poses[tick++ % poses.size()];
    const auto t0 = std::chrono::steady_clock::now();
    k.world.update_human(0, pose);
    k.world.detect();
    const auto t1 = std::chrono::steady_clock::now();
    contacts += k.world.contacts().size();
    if (us.size() < us.capacity()) us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  st.counters["contacts_per_pass"] = double(contacts) / double(tick);
  report_percentiles(st, us);
}

void BM_CollisionPass_TwoHands(benchmark::State& st) { collision_pass(st, kitchen().poses); }
void BM_CollisionPass_TwoHands_Moving(benchmark::State& st) { collision_pass(st, kitchen().moving); }

void BM_CollisionPass_QueryPerPose(benchmark::State& st) {
  Kitchen& k = kitchen();
  std::vector<SensorContact> out;
  out.reserve(1024);
  std::vector<double> us;
  us.reserve(1 << 20);
  std::size_t tick = 0;
  for (auto _ : st) {
    const BodyState& pose = k.moving[tick++ % k.moving.size()];
    const auto t0 = std::chrono::steady_clock::now();
    k.world.query(k.all, pose, out);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(out.data());
    if (us.size() < us.capacity()) us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  report_percentiles(st, us);
}

// Bullet's pipeline on the same scene and poses: spheres in the dynamic
// tree, Bullet's bounds update and pair dispatch, one manifold per pair.
struct BulletPipeline {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects, spheres;

  explicit BulletPipeline(const Kitchen& k) {
    for (const SceneObject& o : k.scene.objects) {
      std::unique_ptr<btCollisionShape> shape;
      if (const auto* p = std::get_if<Primitive>(&o.shape)) {
        const btScalar r = btScalar(p->radius), h = btScalar(p->half_height);
        switch (p->kind) {
          case PrimitiveKind::Box:
            shape = std::make_unique<btBoxShape>(btVector3(btScalar(p->half_extents.x()), btScalar(p->half_extents.y()),
                                                           btScalar(p->half_extents.z())));
            break;
          case PrimitiveKind::Cylinder: shape = std::make_unique<btCylinderShape>(btVector3(r, h, r)); break;
          case PrimitiveKind::Sphere: shape = std::make_unique<btSphereShape>(r); break;
          case PrimitiveKind::Capsule: shape = std::make_unique<btCapsuleShape>(r, 2 * h); break;
        }
      } else {
        const TriangleMesh& m = *std::get<std::shared_ptr<const TriangleMesh>>(o.shape);
        auto tm = std::make_unique<btTriangleMesh>(true, false);
        auto v = [&](int i) { return btVector3(m.vertices[i].x(), m.vertices[i].y(), m.vertices[i].z()); };
        for (const auto& t : m.triangles) tm->addTriangle(v(t[0]), v(t[1]), v(t[2]));
        shape = std::make_unique<btBvhTriangleMeshShape>(tm.get(), true);
        meshes.push_back(std::move(tm));
      }
      auto object = std::make_unique<btCollisionObject>();
      object->setCollisionShape(shape.get());
      object->setWorldTransform(transform(o.world_from_object));
      object->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
      world.addCollisionObject(object.get(), 1, 2);
      shapes.push_back(std::move(shape));
      objects.push_back(std::move(object));
    }
    for (int i = 0; i < k.world.sensor_count(); ++i) {
      auto shape = std::make_unique<btSphereShape>(btScalar(k.world.sensor(i).radius));
      auto sphere = std::make_unique<btCollisionObject>();
      sphere->setCollisionShape(shape.get());
      sphere->setCollisionFlags(btCollisionObject::CF_NO_CONTACT_RESPONSE);
      sphere->setActivationState(DISABLE_DEACTIVATION);
      world.addCollisionObject(sphere.get(), 2, 1);
      shapes.push_back(std::move(shape));
      spheres.push_back(std::move(sphere));
    }
  }
  static btTransform transform(const Eigen::Isometry3d& t) {
    const Eigen::Matrix3d& r = t.linear();
    return btTransform(btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                       btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
  }
  /// One pass; returns the number of touching sphere-object pairs.
  int pass(const Kitchen& k, const BodyState& pose) {
    for (int i = 0; i < k.world.sensor_count(); ++i) {
      const SensorDef& d = k.world.sensor(i);
      Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
      t.translation() = pose.world_from_joint[d.joint] * d.joint_point;
      spheres[i]->setWorldTransform(transform(t));
    }
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) dispatcher.getManifoldByIndexInternal(m)->clearManifold();
    world.performDiscreteCollisionDetection();
    int touching = 0;
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      btScalar deepest = 1;
      for (int p = 0; p < manifold->getNumContacts(); ++p) deepest = std::min(deepest, manifold->getContactPoint(p).getDistance());
      touching += deepest <= 0;
    }
    return touching;
  }
};

void BM_CollisionPass_BulletPipeline_Moving(benchmark::State& st) {
  Kitchen& k = kitchen();
  BulletPipeline bullet(k);
  std::vector<double> us;
  us.reserve(1 << 20);
  std::size_t tick = 0, contacts = 0;
  for (auto _ : st) {
    const BodyState& pose = k.moving[tick++ % k.moving.size()];
    const auto t0 = std::chrono::steady_clock::now();
    contacts += bullet.pass(k, pose);
    const auto t1 = std::chrono::steady_clock::now();
    if (us.size() < us.capacity()) us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  st.counters["contacts_per_pass"] = double(contacts) / double(tick);
  report_percentiles(st, us);
}

BENCHMARK(BM_CollisionPass_TwoHands)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CollisionPass_TwoHands_Moving)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CollisionPass_QueryPerPose)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CollisionPass_BulletPipeline_Moving)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
