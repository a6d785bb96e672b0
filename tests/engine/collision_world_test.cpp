#include "prehend/engine/collision_world.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <limits>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/primitive_fit.h"

namespace prehend {
namespace {

using Eigen::Vector3d;

// A closed cylinder mesh about +Y: radius r, height h, n segments.
std::shared_ptr<const TriangleMesh> cylinder_mesh(double r, double h, int n) {
  auto m = std::make_shared<TriangleMesh>();
  for (int i = 0; i < n; ++i) {
    const double a = 2 * EIGEN_PI * i / n;
    m->vertices.emplace_back(r * std::cos(a), -h / 2, r * std::sin(a));
    m->vertices.emplace_back(r * std::cos(a), h / 2, r * std::sin(a));
  }
  const int bottom = static_cast<int>(m->vertices.size());
  m->vertices.emplace_back(0, -h / 2, 0);
  m->vertices.emplace_back(0, h / 2, 0);
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * ((i + 1) % n);
    m->triangles.push_back({a, a + 1, b + 1});
    m->triangles.push_back({a, b + 1, b});
    m->triangles.push_back({bottom, a, b});
    m->triangles.push_back({bottom + 1, b + 1, a + 1});
  }
  return m;
}

Scene one_object(const Shape& shape, const Vector3d& at = Vector3d::Zero()) {
  Scene s;
  SceneObject o;
  o.name = "thing";
  o.shape = shape;
  o.world_from_object.translation() = at;
  s.objects.push_back(o);
  return s;
}

// A sensor at a free-standing "joint": one-joint body state holding its pose.
struct LoneSensor {
  BodyDef def;
  Body body;
  BodyState state;
  explicit LoneSensor()
      : def([] {
          BodyDef d;
          JointDef j;
          j.name = "root";
          d.joints.push_back(j);
          return d;
        }()),
        body(Body::build(def)),
        state(body) {}
  void place(const Vector3d& p) {
    state.world_from_body = Eigen::Isometry3d::Identity();
    state.world_from_body.translation() = p;
    forward_kinematics(body, state);
  }
};

// Moves a sensor of radius r along -dir towards `surface` and finds the
// centre distances from the surface at which it enters CONTACT and COLLIDE.
struct Crossings {
  double contact = NAN, collide = NAN;
  Vector3d normal = Vector3d::Zero();
  double depth_at_end = NAN;
};

Crossings sweep(const Scene& scene, const Vector3d& surface, const Vector3d& dir, double r) {
  const double t = scene.tolerance;
  CollisionWorld world(scene);
  LoneSensor s;
  const SensorDef def{"probe", 0, Vector3d::Zero(), r, SensorKind::Fingertip, 1, 'r'};
  world.add_sensors(0, std::span(&def, 1));
  Crossings out;
  const double step = 2e-5;  // 0.02 mm
  for (double d = r + 0.002; d > r - t - 0.002; d -= step) {
    s.place(surface + d * dir);
    world.update_human(0, s.state);
    world.detect();
    const ContactState st = world.sensor_state(0);
    if (st != ContactState::NotCollide && std::isnan(out.contact)) {
      out.contact = d;
      out.normal = world.contacts()[0].normal;
    }
    if (st == ContactState::Collide && std::isnan(out.collide)) out.collide = d;
    if (!world.contacts().empty()) out.depth_at_end = world.contacts()[0].depth - (r - d);
  }
  return out;
}

void expect_crossings(const Crossings& c, double r, double t, const Vector3d& into) {
  EXPECT_NEAR(c.contact, r, 1e-4);      // touching: centre one radius from the surface
  EXPECT_NEAR(c.collide, r - t, 1e-4);  // deeper than the tolerance
  EXPECT_GT(c.normal.dot(into), 0.999) << c.normal.transpose();
  EXPECT_NEAR(c.depth_at_end, 0.0, 1e-4);  // reported depth = how far the sphere is in
}

TEST(SensorContactStates, BoxFace) {
  const Scene s = one_object(Primitive::box(Vector3d(0.2, 0.1, 0.3)), Vector3d(0.5, 0.8, 0.2));
  // Approach the +X face.
  expect_crossings(sweep(s, Vector3d(0.6, 0.8, 0.2), Vector3d::UnitX(), 0.009), 0.009, s.tolerance, -Vector3d::UnitX());
  // And the top face, off-centre.
  expect_crossings(sweep(s, Vector3d(0.55, 0.85, 0.25), Vector3d::UnitY(), 0.006), 0.006, s.tolerance,
                   -Vector3d::UnitY());
}

TEST(SensorContactStates, CylinderSide) {
  const Scene s = one_object(Primitive::cylinder(0.035, 0.12));
  const Vector3d out = Vector3d(1, 0, 1).normalized();
  expect_crossings(sweep(s, 0.035 * out + Vector3d(0, 0.02, 0), out, 0.008), 0.008, s.tolerance, -out);
}

TEST(SensorContactStates, Sphere) {
  const Scene s = one_object(Primitive::sphere(0.035), Vector3d(0, 1, 0));
  const Vector3d out = Vector3d(0.3, 1, -0.2).normalized();
  expect_crossings(sweep(s, Vector3d(0, 1, 0) + 0.035 * out, out, 0.01), 0.01, s.tolerance, -out);
}

TEST(SensorContactStates, TriangleMesh) {
  // 256 segments: the flat facets lie within 0.01 mm of the true circle.
  Scene s = one_object(cylinder_mesh(0.035, 0.12, 256));
  const Vector3d out = Vector3d(1, 0, 0);
  expect_crossings(sweep(s, 0.035 * out, out, 0.008), 0.008, s.tolerance, -out);
  // The same with a 5 mm tolerance set on the scene.
  s.tolerance = 0.005;
  expect_crossings(sweep(s, 0.035 * out, out, 0.008), 0.008, 0.005, -out);
}

TEST(SensorContactStates, ManyTrianglesGiveOneContactPerObject) {
  const Scene s = one_object(cylinder_mesh(0.035, 0.12, 128));
  CollisionWorld world(s);
  LoneSensor probe;
  const SensorDef def{"probe", 0, Vector3d::Zero(), 0.01, SensorKind::Segment, 2, 'r'};
  world.add_sensors(0, std::span(&def, 1));
  probe.place(Vector3d(0.035 + 0.009, 0.0, 0.0));  // overlaps several facets
  world.update_human(0, probe.state);
  world.detect();
  ASSERT_EQ(world.contacts().size(), 1u);
  EXPECT_EQ(world.contacts()[0].state, ContactState::Contact);
  EXPECT_NEAR(world.contacts()[0].depth, 0.001, 2e-4);
  EXPECT_NEAR(world.contacts()[0].point.x(), 0.035, 2e-4);
}

// Closest point of segment ab to p.
Vector3d closest_on_segment(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return a + t * (b - a);
}

// Closest point of triangle (a, b, c) to p: its projection on the plane
// when that falls inside (all barycentric coordinates >= 0), else the
// nearest point of the three edges. The oracle for the sensor-mesh answers
// below, worked out another way than the engine's (Ericson's Voronoi
// regions, sphere_mesh_contact.cpp).
Vector3d closest_on_triangle(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d n = (b - a).cross(c - a);
  const Vector3d q = p - (p - a).dot(n) / n.squaredNorm() * n;
  const double area = n.squaredNorm();
  const double u = (c - b).cross(q - b).dot(n) / area, v = (a - c).cross(q - c).dot(n) / area;
  if (u >= 0 && v >= 0 && u + v <= 1) return q;
  Vector3d best = closest_on_segment(p, a, b);
  for (const Vector3d& e : {closest_on_segment(p, b, c), closest_on_segment(p, c, a)})
    if ((e - p).squaredNorm() < (best - p).squaredNorm()) best = e;
  return best;
}

// Every triangle of the mesh, by brute force: a sensor touches a mesh when
// its centre is within one radius of some triangle, and the answer is the
// nearest point (the deepest overlap), whichever of the pass and the query
// gives it.
// A sensor of radius 8 mm near a closed cylinder mesh turned off every axis,
// and a repeatable stream of uniform numbers for placing it.
struct ProbeNearTurnedCylinder {
  std::shared_ptr<const TriangleMesh> mesh = cylinder_mesh(0.035, 0.12, 48);
  Eigen::Isometry3d pose = [] {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = Vector3d(0.1, 0.9, 0.3);
    p.linear() = Eigen::AngleAxisd(0.4, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    return p;
  }();
  Scene s = [this] {
    Scene scene = one_object(mesh);
    scene.objects[0].world_from_object = pose;
    return scene;
  }();
  CollisionWorld world{s};
  LoneSensor probe;
  double r = 0.008;
  SensorDef def{"probe", 0, Vector3d::Zero(), r, SensorKind::Segment, 2, 'r'};
  SensorId id = world.add_sensors(0, std::span(&def, 1));
  std::uint32_t seed;
  explicit ProbeNearTurnedCylinder(std::uint32_t seed_) : seed(seed_) {}
  double uniform() {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) / double(1 << 24);
  }
  // Puts the probe's centre at a random point (mesh frame, returned) at
  // height within ±half_height and from rho_from to rho_to off the axis.
  Vector3d place_at_random(double half_height, double rho_from, double rho_to) {
    const double a = 2 * EIGEN_PI * uniform(), y = half_height * (2.0 * uniform() - 1.0);
    const double rho = rho_from + (rho_to - rho_from) * uniform();
    const Vector3d local(rho * std::cos(a), y, rho * std::sin(a));
    probe.place(pose * local);
    return local;
  }
  // The nearest point of any triangle to `local` (mesh frame) and its distance.
  std::pair<Vector3d, double> nearest(const Vector3d& local) const {
    double best = 1e9;
    Vector3d at = Vector3d::Zero();
    for (const auto& t : mesh->triangles) {
      const Vector3d q = closest_on_triangle(local, mesh->vertices[t[0]], mesh->vertices[t[1]], mesh->vertices[t[2]]);
      if ((q - local).norm() < best) {
        best = (q - local).norm();
        at = q;
      }
    }
    return {at, best};
  }
};

TEST(SensorContactStates, MeshAnswersAreTheNearestPointOfAnyTriangle) {
  ProbeNearTurnedCylinder f(20261212);
  const double r = f.r;
  std::vector<SensorContact> queried;
  int touching = 0, embedded = 0;
  for (int k = 0; k < 400; ++k) {
    // Centres in a shell around the surface, from inside the wall to 1 cm out.
    const Vector3d local = f.place_at_random(0.07, 0.024, 0.044);
    f.world.update_human(0, f.probe.state);
    f.world.detect();
    f.world.query(std::span(&f.id, 1), f.probe.state, queried);
    const auto [at, nearest] = f.nearest(local);
    if (std::abs(nearest - r) < 1e-9) continue;  // grazing: either answer is right
    // Inside the 48-sided prism (between its inscribed and circumscribed
    // circles the side is ambiguous here: left out).
    const double rho = std::hypot(local.x(), local.z());
    if (std::abs(local.y()) < 0.06 && rho > 0.035 * std::cos(EIGEN_PI / 48) && rho < 0.035) continue;
    const bool inside = std::abs(local.y()) < 0.06 && rho < 0.035;
    // Across the surface (from either side) it is as deep as it overlaps;
    // wholly inside, it touches no triangle and is deeper than any overlap.
    const bool wholly_inside = inside && nearest > r;
    const bool expected = nearest < r || wholly_inside;
    ASSERT_EQ(f.world.contacts().size(), expected ? 1u : 0u) << "centre " << local.transpose() << ", nearest " << nearest;
    ASSERT_EQ(queried.size(), expected ? 1u : 0u);
    if (!expected) continue;
    ++touching;
    embedded += wholly_inside;
    const double depth = wholly_inside ? r + nearest : r - nearest;
    for (const SensorContact& c : {f.world.contacts()[0], queried[0]}) {
      EXPECT_NEAR(c.depth, depth, 1e-9);
      EXPECT_LT((c.point - f.pose * at).norm(), 1e-9);
      EXPECT_EQ(c.state, depth > f.s.tolerance ? ContactState::Collide : ContactState::Contact);
      if (nearest > 1e-6) {
        const Vector3d into =
            wholly_inside ? Vector3d(f.pose * local - f.pose * at) : Vector3d(f.pose * at - f.pose * local);
        EXPECT_GT(c.normal.dot(into.normalized()), 1 - 1e-9);
      }
    }
  }
  EXPECT_GT(touching, 100);  // the shell is mostly within reach of the wall
  EXPECT_GT(embedded, 20);   // and a part of it is deep inside
}

// clearance() is a lower bound on how far a sensor's surface is from the
// object (so a path may move it that far untested), 0 once the sensor
// reaches into the object's box, and close to the true gap far away.
TEST(SensorContactStates, ClearanceNeverExceedsTheTrueGap) {
  ProbeNearTurnedCylinder f(20261218);
  const double r = f.r;
  std::vector<SensorContact> queried;
  int free = 0;
  for (int k = 0; k < 400; ++k) {
    // Centres from inside the wall to 30 cm out.
    const Vector3d local = f.place_at_random(0.2, 0.02, 0.32);
    const double nearest = f.nearest(local).second;
    const double c = f.world.clearance(std::span(&f.id, 1), f.probe.state);
    ASSERT_GE(c, 0.0);
    EXPECT_LE(c, std::max(0.0, nearest - r) + 1e-12) << "centre " << local.transpose();
    if (c > 0.0) {
      ++free;
      f.world.query(std::span(&f.id, 1), f.probe.state, queried);
      EXPECT_TRUE(queried.empty());
    }
    if (nearest < r) {
      EXPECT_EQ(c, 0.0);
    }
  }
  EXPECT_GT(free, 200);  // most of the shell is clear of the object's box
  f.probe.place(f.pose * Vector3d(0, 1.0, 0));  // 1 m above the top, along the axis
  EXPECT_NEAR(f.world.clearance(std::span(&f.id, 1), f.probe.state), 1.0 - 0.06 - r, 0.1);
  EXPECT_EQ(f.world.clearance(std::span(&f.id, 1), f.probe.state, 0), std::numeric_limits<double>::infinity())
      << "nothing but the ignored object";
}

// A pass remembers each sensor-object answer with the sensor's centre in
// the object's frame: the same relative placement must give the same answer
// carried along with the object, any other placement a fresh one.
TEST(SensorContactStates, RememberedAnswersFollowTheObjectAndExpireWhenTheSensorMoves) {
  const Scene s = one_object(cylinder_mesh(0.035, 0.12, 64));
  CollisionWorld world(s);
  LoneSensor probe;
  const SensorDef def{"probe", 0, Vector3d::Zero(), 0.01, SensorKind::Segment, 2, 'r'};
  world.add_sensors(0, std::span(&def, 1));
  auto pass = [&](const Vector3d& at) {
    probe.place(at);
    world.update_human(0, probe.state);
    world.detect();
    std::vector<SensorContact> q;
    const SensorId id = 0;
    world.query(std::span(&id, 1), probe.state, q);
    EXPECT_EQ(q.size(), world.contacts().size());
    if (!q.empty()) {
      EXPECT_NEAR(q[0].depth, world.contacts()[0].depth, 1e-6);  // query and detect agree
    }
    return std::vector<SensorContact>(world.contacts().begin(), world.contacts().end());
  };
  const Vector3d at(0.035 + 0.0095, 0.01, 0.0);  // 0.5 mm in
  const auto first = pass(at);
  ASSERT_EQ(first.size(), 1u);
  const auto again = pass(at);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].point, first[0].point);
  EXPECT_EQ(again[0].depth, first[0].depth);
  // Object and sensor moved together (what a held object does): same answer, moved.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Vector3d(0.1, 0.2, 0.3);
  world.set_object_pose(0, pose);
  const auto carried = pass(at + pose.translation());
  ASSERT_EQ(carried.size(), 1u);
  EXPECT_NEAR((carried[0].point - pose.translation() - first[0].point).norm(), 0.0, 1e-12);
  EXPECT_NEAR(carried[0].depth, first[0].depth, 1e-12);
  // The sensor 2 mm deeper: a new answer (deeper than the tolerance now).
  const auto deeper = pass(at + pose.translation() - Vector3d(0.002, 0, 0));
  ASSERT_EQ(deeper.size(), 1u);
  EXPECT_NEAR(deeper[0].depth, first[0].depth + 0.002, 2e-4);
  EXPECT_EQ(deeper[0].state, ContactState::Collide);
  // And clear of it: nothing.
  EXPECT_TRUE(pass(at + pose.translation() + Vector3d(0.01, 0, 0)).empty());
}

class HandInScene : public ::testing::Test {
 protected:
  HandInScene() : body_(make_body()), state_(body_) {
    forward_kinematics(body_, state_);
    layout_ = hand_sensor_layout(body_, 'r');
  }
  // World centre of sensor k at the current state.
  Vector3d centre(int k) const { return state_.world_from_joint[layout_[k].joint] * layout_[k].joint_point; }
  Scene ball_at_palm_over_table() const;
  Body body_;
  BodyState state_;
  std::vector<SensorDef> layout_;
};

TEST_F(HandInScene, TwentyOneSensorsSizedToTheHand) {
  ASSERT_EQ(layout_.size(), 21u);
  int segments = 0, tips = 0, palms = 0;
  for (const SensorDef& s : layout_) {
    EXPECT_GT(s.radius, 0.003) << s.name;
    EXPECT_LT(s.radius, 0.02) << s.name;
    segments += s.kind == SensorKind::Segment;
    tips += s.kind == SensorKind::Fingertip;
    palms += s.kind == SensorKind::Palm;
  }
  EXPECT_EQ(segments, 15);
  EXPECT_EQ(tips, 5);
  EXPECT_EQ(palms, 1);
  // The index fingertip sensor touches the end of the distal phalanx.
  const Chain& index = body_.chain("r_index");
  const SensorDef& tip = layout_[7];
  EXPECT_EQ(tip.name, "r_fingertip_2");
  EXPECT_NEAR((tip.joint_point - index.tip_point).norm(), tip.radius, 1e-12);
  // A larger hand gets larger sensors.
  const Body big = make_body({1.75, 0.22, 0.10});
  EXPECT_GT(hand_sensor_layout(big, 'r')[1].radius, layout_[1].radius);
}

TEST_F(HandInScene, EventsComeSortedAndRepeatExactly) {
  // Two boxes, the hand's fingertips pushed into both in steps.
  Scene scene;
  for (int i = 0; i < 2; ++i) {
    SceneObject o;
    o.name = i ? "right_box" : "left_box";
    o.shape = Primitive::box(Vector3d(0.2, 0.05, 0.2));
    scene.objects.push_back(o);
  }
  const double tip_y = centre(7).y();
  scene.objects[0].world_from_object.translation() = Vector3d(centre(7).x(), tip_y - 0.035, 0.1);
  scene.objects[1].world_from_object.translation() = Vector3d(centre(7).x(), tip_y - 0.035, -0.1);
  auto run = [&] {
    CollisionWorld world(scene);
    world.add_sensors(0, layout_);
    std::vector<std::tuple<int, int, int, int>> log;  // tick, kind, sensor, object
    BodyState s = state_;
    for (int tick = 0; tick < 40; ++tick) {
      s.world_from_body.translation() = Vector3d(0, -0.001 * tick, 0);  // lower the whole body 1 mm a tick
      forward_kinematics(body_, s);
      world.update_human(0, s);
      world.detect();
      for (std::size_t k = 1; k < world.contacts().size(); ++k) {
        const auto& a = world.contacts()[k - 1];
        const auto& b = world.contacts()[k];
        EXPECT_TRUE(std::tie(a.sensor, a.object) < std::tie(b.sensor, b.object));
      }
      for (const ContactEvent& e : world.events())
        log.emplace_back(tick, static_cast<int>(e.kind), e.sensor, e.object);
    }
    return log;
  };
  const auto first = run();
  EXPECT_FALSE(first.empty());
  bool saw_collide = false;
  for (const auto& [tick, kind, sensor, object] : first)
    saw_collide = saw_collide || kind == static_cast<int>(ContactEventKind::CollideBegin);
  EXPECT_TRUE(saw_collide);
  EXPECT_EQ(first, run());
}

// A 35 mm ball against the right palm (object 1) and a table (object 0,
// a support) 50 mm below it.
Scene HandInScene::ball_at_palm_over_table() const {
  Scene scene;
  SceneObject table;
  table.name = "table";
  table.support = true;
  table.shape = Primitive::box(Vector3d(1.0, 0.04, 1.0));
  SceneObject ball;
  ball.name = "ball";
  ball.shape = Primitive::sphere(0.035);
  const JointId wrist = body_.joint("r_radiocarpal");
  const Vector3d palm = state_.world_from_joint[wrist] * layout_[20].joint_point;
  ball.world_from_object.translation() = palm + Vector3d(0.013 + 0.035, 0, 0);  // against the palm
  table.world_from_object.translation() = Vector3d(0, ball.world_from_object.translation().y() - 0.035 - 0.02 - 0.05, 0);
  scene.objects = {table, ball};
  return scene;
}

TEST_F(HandInScene, HeldObjectFollowsItsSegmentAndFeelsTheTable) {
  const Scene scene = ball_at_palm_over_table();
  const JointId wrist = body_.joint("r_radiocarpal");
  CollisionWorld world(scene);
  world.add_sensors(0, layout_);
  world.attach(world.object_id("ball"), 0, wrist, state_);
  EXPECT_TRUE(world.is_attached(1));
  BodyState s = state_;
  int touched_at = -1;
  for (int tick = 0; tick < 80 && touched_at < 0; ++tick) {
    s.world_from_body.translation() = Vector3d(0, -0.001 * tick, 0);
    forward_kinematics(body_, s);
    world.update_human(0, s);
    world.detect();
    // The ball keeps its place relative to the wrist.
    const Eigen::Isometry3d expected = s.world_from_joint[wrist] * state_.world_from_joint[wrist].inverse() *
                                       scene.objects[1].world_from_object;
    EXPECT_TRUE(world.object_pose(1).isApprox(expected, 1e-5));
    if (!world.object_contacts().empty()) touched_at = tick;
  }
  // The gap to the table was 50 mm: contact shows up within a tick of it.
  EXPECT_NEAR(touched_at, 50, 1);
  ASSERT_FALSE(world.object_contacts().empty());
  const ObjectContact& c = world.object_contacts()[0];
  EXPECT_EQ(c.held, 1);
  EXPECT_EQ(c.other, 0);
  EXPECT_GT(c.normal.dot(-Vector3d::UnitY()), 0.99);  // into the table: down
  world.detach(1);
  EXPECT_FALSE(world.is_attached(1));
  world.detect();
  EXPECT_TRUE(world.object_contacts().empty());
}

// query_held() answers what detect() would for the held ball with the body
// posed elsewhere, and leaves the world as it was.
TEST_F(HandInScene, QueryHeldAnswersAsDetectWouldForAnotherPose) {
  const Scene scene = ball_at_palm_over_table();
  const JointId wrist = body_.joint("r_radiocarpal");
  CollisionWorld world(scene);
  world.add_sensors(0, layout_);
  std::vector<ObjectContact> out;
  world.query_held(1, state_, out);
  EXPECT_TRUE(out.empty()) << "not held yet";
  world.attach(1, 0, wrist, state_);
  world.query_held(1, state_, out);
  EXPECT_TRUE(out.empty()) << "50 mm above the table";
  BodyState lowered = state_;
  lowered.world_from_body.translation() = Vector3d(0, -0.053, 0);  // 3 mm into the table
  forward_kinematics(body_, lowered);
  world.query_held(1, lowered, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].other, 0);
  EXPECT_EQ(out[0].state, ContactState::Collide);
  EXPECT_NEAR(out[0].depth, 0.003, 2e-4);
  // The same as a pass at that pose reports.
  world.detect();
  EXPECT_TRUE(world.object_contacts().empty()) << "the world was not moved";
  world.update_human(0, lowered);
  world.detect();
  ASSERT_EQ(world.object_contacts().size(), 1u);
  EXPECT_NEAR(world.object_contacts()[0].depth, out[0].depth, 1e-9);
}

TEST_F(HandInScene, QueryAnswersForAnotherPoseWithoutChangingTheWorld) {
  const Scene scene = one_object(Primitive::box(Vector3d(0.1, 0.1, 0.1)), centre(7) + Vector3d(0.05 + 0.02, 0, 0));
  CollisionWorld world(scene);
  const SensorId first = world.add_sensors(0, layout_);
  world.update_human(0, state_);
  world.detect();
  EXPECT_TRUE(world.contacts().empty());
  // Flex the index MCP: the fingertip swings towards the box at +X.
  BodyState bent = state_;
  const Chain& index = body_.chain("r_index");
  bent.q[body_.dof("r_metacarpophalangeal_2.flexion")] = 0.5;
  update_subtree(body_, index.joints.front(), bent);
  std::vector<SensorContact> answer;
  const std::vector<SensorId> ids{first + 5, first + 6, first + 7};  // index segments and tip
  world.query(ids, bent, answer);
  ASSERT_FALSE(answer.empty());
  EXPECT_EQ(answer.back().sensor, first + 7);
  EXPECT_EQ(answer.back().state, ContactState::Collide);
  // The world still says what the last pass said.
  EXPECT_TRUE(world.contacts().empty());
  EXPECT_EQ(world.sensor_state(first + 7), ContactState::NotCollide);
  world.detect();
  EXPECT_TRUE(world.contacts().empty());
}

TEST(PrimitiveFit, PicksTheShapeOfTheMesh) {
  const auto cyl = cylinder_mesh(0.03, 0.15, 64);
  const PrimitiveFit fit = fit_primitive(*cyl);
  EXPECT_EQ(fit.best.primitive.kind, PrimitiveKind::Cylinder);
  EXPECT_NEAR(fit.best.primitive.radius, 0.03, 1e-6);
  EXPECT_NEAR(fit.best.primitive.half_height, 0.075, 1e-6);
  EXPECT_NEAR(std::abs(fit.best.mesh_from_primitive.linear().col(1).y()), 1.0, 1e-9);  // axis along Y
  EXPECT_LT(fit.best.error, 5e-4);
  ASSERT_EQ(fit.candidates.size(), 5u);
  for (const auto& c : fit.candidates) EXPECT_GE(c.error, fit.best.error);
  // A flat, wide cylinder (a coin) is still a cylinder.
  EXPECT_EQ(fit_primitive(*cylinder_mesh(0.012, 0.002, 64)).best.primitive.kind, PrimitiveKind::Cylinder);
}

}  // namespace
}  // namespace prehend
