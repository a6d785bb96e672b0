// Sweeps: every hand × product cell is a real run on a generated scene, and
// the results do not depend on how many threads ran them.

#include "prehend/plans/sweep.h"

#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>

#include "prehend/engine/error.h"
#include "prehend/plans/scene_file.h"

namespace prehend {
namespace {

namespace fs = std::filesystem;

SweepOptions small(int jobs) {
  SweepOptions o;
  o.hand_lengths = {0.17, 0.20};
  o.products = {{"cylinder_60", "cylinder", 0.060}, {"prism_75", "prism", 0.075}};
  o.jobs = jobs;
  // One folder a test and thread count: ctest runs these tests in parallel.
  o.scene_dir = (fs::temp_directory_path() / ("prehend_sweep_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                              "_" + std::to_string(jobs)))
                    .string();
  return o;
}

TEST(Sweep, EveryCellIsARunOnItsOwnScene) {
  const SweepOptions o = small(2);
  const std::vector<SweepCell> cells = run_sweep(o);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[1].hand_length, 0.17);  // hand-major
  EXPECT_EQ(cells[1].product.name, "prism_75");
  for (const SweepCell& c : cells) {
    EXPECT_NEAR(c.hand_breadth / c.hand_length, 0.0875 / 0.189, 1e-9);
    const Scene scene = load_scene(c.scene_file);
    const SceneHuman* h = scene.find_human("subject");
    ASSERT_NE(h, nullptr);
    EXPECT_NEAR(h->measurements.hand_length, c.hand_length, 1e-6);
    const SceneObject* product = scene.find_object("product");
    ASSERT_NE(product, nullptr);
    EXPECT_NEAR(product->friction, 1.0, 1e-9);  // paper 002 §5.1
    EXPECT_NEAR(product->world_from_object.translation().y(), 0.90 + 0.205 / 2, 1e-6);  // standing on the table
    // Each grasp was carried out and evaluated.
    EXPECT_TRUE(c.success) << c.outcome;
    EXPECT_GE(c.touching_fingers.size(), 3u);
    EXPECT_EQ(c.force_closure, c.epsilon > 0.0);
    // And checked for holding the product: a margin for every cell, a grip wherever it holds.
    EXPECT_FALSE(std::isnan(c.margin));
    EXPECT_EQ(c.holds, c.margin >= 0.2);
    if (c.holds) {
      EXPECT_GT(c.grip_force, 0.0);
    }
  }
  const std::string csv = sweep_csv(cells);
  EXPECT_EQ(csv.rfind("hand_length_m,hand_breadth_m,stature_m,product,shape,dimension_mm,grasp_type,outcome,force_closure,epsilon,volume,fingers,"
                      "holds,margin,grip_force_N\n", 0),
            0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_NE(csv.find("0.1700,0.0787,1.574,cylinder_60,cylinder,60.0,medium-wrap,\"success\","), std::string::npos) << csv;
  const std::string svg = sweep_svg(cells);
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '\n') > 10, true);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find("hand 200 mm"), std::string::npos);
  fs::remove_all(o.scene_dir);
}

TEST(Sweep, ThreadsDoNotChangeTheResults) {
  const std::vector<SweepCell> one = run_sweep(small(1)), two = run_sweep(small(2));
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].epsilon, two[i].epsilon) << i;
    EXPECT_EQ(one[i].volume, two[i].volume) << i;
    EXPECT_EQ(one[i].touching_fingers, two[i].touching_fingers) << i;
    EXPECT_EQ(one[i].margin, two[i].margin) << i;
  }
  fs::remove_all(small(1).scene_dir);
  fs::remove_all(small(2).scene_dir);
}

TEST(Sweep, CellsCloserThanTheirNamesGetFilesOfTheirOwn) {
  SweepOptions o = small(1);
  o.hand_lengths = {0.18661, 0.18664};  // the same to 0.1 mm
  o.products = {{"cylinder_60", "cylinder", 0.060}};
  const std::vector<SweepCell> cells = run_sweep(o);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_NE(cells[0].scene_file, cells[1].scene_file);
  EXPECT_NEAR(load_scene(cells[1].scene_file).find_human("subject")->measurements.hand_length, 0.18664, 1e-6);
  fs::remove_all(o.scene_dir);
}

TEST(Sweep, RefusesHandsNoBodyHas) {
  SweepOptions o = small(1);
  o.hand_lengths = {0.30};
  try {
    (void)run_sweep(o);
    FAIL() << "a 0.30 m hand was swept";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a hand 0.300 m long gives a stature of 2.78 m, outside 1.20 .. 2.30 m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace prehend
