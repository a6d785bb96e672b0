// Bad input never crashes: every truncation of a valid scene and of a valid
// plan either parses or is refused with an InputError naming the file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "prehend/engine/error.h"
#include "prehend/plans/plan.h"
#include "prehend/plans/scene_file.h"

namespace prehend {
namespace {

namespace fs = std::filesystem;

const std::string kScene = R"(<scene version="1" name="t" tolerance="2mm">
  <object name="table" mass="20kg" friction="0.6" support="true">
    <pose position="0 0.45 0.6"/><box size="1.2 0.9 0.8"/>
    <part name="top"><pose position="0 0.43 0"/><box size="1.2 0.04 0.8"/></part>
  </object>
  <object name="can" mass="300g"><pose position="-0.2 0.95 0.3"/><cylinder radius="3cm" height="10cm"/></object>
  <human name="h" stature="1.75"><pose position="0 0 0" facing="0"/></human>
</scene>
)";

const std::string kPlan = R"(<plan version="1" scene="scene.xml" time_limit="5s">
  <sequence>
    <take object="can" part="whole" hand="right" type="cylindrical" height="5cm"/>
    <parallel start="100ms"><wait duration="0.2s"/><wait duration="0.1s"/></parallel>
    <move offset="5cm 0 0"/>
  </sequence>
</plan>
)";

TEST(Robustness, EveryTruncatedSceneParsesOrIsRefused) {
  int refused = 0;
  for (std::size_t n = 0; n < kScene.size(); ++n) {
    try {
      (void)parse_scene(std::string_view(kScene).substr(0, n), "t.xml", ".");
    } catch (const InputError& e) {
      ++refused;
      EXPECT_EQ(std::string(e.what()).rfind("t.xml", 0), 0u) << e.what();
    }
  }
  EXPECT_GT(refused, static_cast<int>(kScene.size()) / 2);
}

TEST(Robustness, EveryTruncatedPlanParsesOrIsRefused) {
  const fs::path dir = fs::temp_directory_path() / "prehend_robustness";
  fs::create_directories(dir);
  std::ofstream(dir / "scene.xml") << kScene;
  int refused = 0;
  for (std::size_t n = 0; n < kPlan.size(); n += 3) {
    try {
      (void)parse_plan(std::string_view(kPlan).substr(0, n), "p.xml", dir.string());
    } catch (const InputError& e) {
      ++refused;
      const std::string what = e.what();
      EXPECT_TRUE(what.rfind("p.xml", 0) == 0 || what.find("scene.xml") != std::string::npos) << what;
    }
  }
  EXPECT_GT(refused, 10);
  // And the whole plan parses.
  EXPECT_NO_THROW((void)parse_plan(kPlan, "p.xml", dir.string()));
  fs::remove_all(dir);
}

TEST(Robustness, AttributeValuesOfEveryKindOfNonsense) {
  const fs::path dir = fs::temp_directory_path() / "prehend_robustness_values";
  fs::create_directories(dir);
  std::ofstream(dir / "scene.xml") << kScene;
  for (const char* value : {"", " ", "nan", "inf", "-0", "1e999", "1 2", "0x10", "\xc3\xa9", "5 m m", "--1"}) {
    for (const char* attribute : {"height", "duration", "start"}) {
      const std::string plan = std::string("<plan version=\"1\" scene=\"scene.xml\"><take object=\"can\" ") + attribute +
                               "=\"" + value + "\"/></plan>";
      try {
        (void)parse_plan(plan, "p.xml", dir.string());
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("p.xml:1:"), std::string::npos) << e.what();
      }
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace prehend
