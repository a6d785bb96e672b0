// What to draw is tested without GL; drawing once with OSMesa.

#include "prehend/engine/renderer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/error.h"

namespace prehend {
namespace {

TEST(DrawList, BodyObjectsFloorAndCamera) {
  const Body body = make_body();
  BodyState state(body);
  forward_kinematics(body, state);
  Scene scene;
  SceneObject ball;
  ball.name = "ball";
  ball.shape = Primitive::sphere(0.05);
  scene.objects.push_back(ball);
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  at.translation() = Eigen::Vector3d(0, 1, 0.4);
  const DrawList list = build_draw_list(body, state, scene, {at}, {});
  // The floor, three items per body segment (cylinder and two end spheres; one for the skull), the ball.
  int segments = 0;
  for (JointId j = 0; j < body.joint_count(); ++j)
    if (body.segment_radius(j) > 0.0 && body.segment_length(j) > 1e-6) ++segments;
  EXPECT_EQ(list.items.size(), 1u + 3u * (segments - 1) + 1u + 1u);
  // The ball is where the scene puts it, at its size.
  const DrawItem& last = list.items.back();
  EXPECT_NEAR(last.world_from_mesh(2, 3), 0.4f, 1e-6);
  EXPECT_NEAR(last.world_from_mesh(0, 0), 0.05f, 1e-6);
  // The front camera looks at the body from in front of it (+Z).
  EXPECT_GT(list.camera.eye.z(), list.camera.target.z());
}

TEST(DrawList, SkinnedBodySensorOverlayAndHandCamera) {
  const Body body = make_body();
  BodyState state(body);
  forward_kinematics(body, state);
  const SkinnedMesh skin = make_body_mesh(body);
  Scene scene;
  DrawOptions o;
  o.skin = &skin;
  o.sensors = true;
  o.camera = CameraPreset::Hand;
  o.hand = 'l';
  // The right index tip (sensor 7) touches, the left palm (21 + 20) is too deep.
  const std::vector<SensorContact> contacts{
      {7, 0, ContactState::Contact, Eigen::Vector3d(0.1, 1.0, 0.3), Eigen::Vector3d(0, -1, 0), 0.001},
      {41, 0, ContactState::Collide, Eigen::Vector3d(-0.1, 1.0, 0.3), Eigen::Vector3d(0, -1, 0), 0.003}};
  o.contacts = contacts;
  const DrawList list = build_draw_list(body, state, scene, {}, o);
  // The floor, the skin's three surfaces (posed this frame), 42 sensors, two marks per contact.
  ASSERT_EQ(list.items.size(), 1u + 3u + 42u + 4u);
  for (int k = 1; k <= 3; ++k) EXPECT_TRUE(list.items[k].dynamic);
  std::size_t vertices = 0;
  for (int k = 1; k <= 3; ++k) vertices += list.items[k].mesh->positions.size();
  EXPECT_EQ(vertices, skin.positions.size());
  const DrawItem& index_tip = list.items[4 + 7];
  const DrawItem& left_palm = list.items[4 + 41];
  EXPECT_TRUE(index_tip.overlay);
  EXPECT_GT(index_tip.color.y(), 0.7f);  // green: CONTACT
  EXPECT_GT(left_palm.color.x(), 0.8f);  // red: COLLIDE
  EXPECT_LT(list.items[4 + 8].color.y(), 0.7f);  // grey: free
  // The hand camera looks at the left wrist.
  const Eigen::Vector3f wrist = state.world_from_joint[body.joint("l_radiocarpal")].translation().cast<float>();
  EXPECT_LT((list.camera.target - wrist).norm(), 1e-5f);
  EXPECT_THROW(parse_camera("drone"), InputError);
  EXPECT_EQ(parse_camera("follow"), CameraPreset::Follow);
}

TEST(Renderer, DrawsARedSphereInFrontOfTheCamera) {
  Renderer renderer(160, 120);
  DrawList list;
  list.camera = {Eigen::Vector3f(0, 0, 2), Eigen::Vector3f(0, 0, 0), 40.0f};
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) *= 0.3f;
  list.items.push_back({unit_sphere_mesh(), m, {0.9f, 0.1f, 0.1f, 1.0f}});
  const Image image = renderer.render(list);
  ASSERT_EQ(image.rgba.size(), 160u * 120u * 4u);
  auto pixel = [&](int x, int y) { return &image.rgba[(std::size_t(y) * 160 + x) * 4]; };
  const std::uint8_t* centre = pixel(80, 60);
  EXPECT_GT(centre[0], 150);  // red
  EXPECT_LT(centre[1], 120);
  const std::uint8_t* corner = pixel(2, 2);
  EXPECT_GT(corner[1], 200);  // the light background
  const auto path = std::filesystem::temp_directory_path() / "prehend_render_test.png";
  write_png(path.string(), image);
  EXPECT_GT(std::filesystem::file_size(path), 100u);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace prehend
