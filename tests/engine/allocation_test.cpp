// After warm-up, a collision pass allocates nothing (Box2D's rule: no per-frame
// allocations after the first steps). Counted with a replaced global operator
// new, so this test is its own executable.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/collision_world.h"
#include "prehend/engine/kinematics.h"
#include "prehend/engine/mesh_import.h"

namespace {
std::atomic<long> g_allocations{0};
bool g_trap = false;
}

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (g_trap && std::getenv("PREHEND_TRAP_ALLOC")) __builtin_trap();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace prehend {
namespace {

TEST(Allocation, CollisionPassAllocatesNothingAfterWarmUp) {
  const Body body = make_body();
  Scene scene;
  SceneObject table, glass, ball;
  table.name = "table";
  table.shape = Primitive::box(Eigen::Vector3d(1.2, 0.04, 0.8));
  table.world_from_object.translation() = Eigen::Vector3d(0, 0.88, 0.5);
  glass.name = "glass";
  glass.shape = std::make_shared<const TriangleMesh>(load_mesh(PREHEND_SOURCE_DIR "/assets/objects/glass.obj"));
  glass.world_from_object.translation() = Eigen::Vector3d(-0.18, 0.90, 0.30);
  ball.name = "ball";
  ball.shape = Primitive::sphere(0.035);
  ball.world_from_object.translation() = Eigen::Vector3d(0.05, 0.935, 0.45);
  scene.objects = {table, glass, ball};
  CollisionWorld world(scene);
  world.add_sensors(0, hand_sensor_layout(body, 'r'));
  world.add_sensors(0, hand_sensor_layout(body, 'l'));
  BodyState state(body);
  // Sweep the right hand, arm raised, through the glass and back.
  const DofId shoulder = body.dof("r_shoulder.flexion"), elbow = body.dof("r_elbow.flexion");
  auto pose = [&](int tick) {
    state.q[shoulder] = 0.9;
    state.q[elbow] = 0.2;
    state.world_from_body.translation() = Eigen::Vector3d(0.05 * std::sin(tick * 0.05), -0.25, 0.02 * (tick % 20));
    forward_kinematics(body, state);
    world.update_human(0, state);
  };
  int contacts = 0;
  for (int tick = 0; tick < 3; ++tick) {
    pose(tick);
    world.detect();
  }
  const long before = g_allocations.load();
  g_trap = true;
  for (int tick = 3; tick < 200; ++tick) {
    pose(tick);
    world.detect();
    contacts += static_cast<int>(world.contacts().size());
  }
  g_trap = false;
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(contacts, 0);  // the sweep really touched things
}

}  // namespace
}  // namespace prehend
