// What to draw is tested without GL; drawing once with OSMesa.

#include "prehend/engine/renderer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "prehend/engine/anthropometry.h"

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
