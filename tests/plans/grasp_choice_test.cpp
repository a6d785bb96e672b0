// The automatic grasp choice (paper 001 §4.2) on the asset library's objects
// and variants, one table: the expected type, whether two hands, and the
// rule that decided, for hands of three sizes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <set>

#include "prehend/behaviors/grasp_choice.h"
#include "prehend/behaviors/grasp_types.h"
#include "prehend/plans/plan.h"
#include "prehend/plans/run.h"
#include "prehend/plans/scene_file.h"

namespace prehend {
namespace {

const HandSize kMedium{0.189, 0.088};  // the default 1.75 m human
const HandSize kSmall{0.165, 0.077};   // about the 5th percentile female
const HandSize kLarge{0.205, 0.095};   // about the 95th percentile male

SceneObject variant(const std::string& name, double mass, const Primitive& p, bool fixed = false) {
  SceneObject o;
  o.name = name;
  o.mass = mass;
  o.fixed = fixed;
  o.shape = p;
  o.parts.push_back({"whole", p, Eigen::Isometry3d::Identity(), false, 0.0, {}});
  return o;
}

struct Row {
  std::string object, part;
  HandSize hand;
  std::string type;
  bool two_hands;
  std::string rule;
};

TEST(GraspChoice, TableOfObjects) {
  const Scene kitchen = load_scene(PREHEND_SOURCE_DIR "/assets/scenes/kitchen.xml");
  const Scene workshop = load_scene(PREHEND_SOURCE_DIR "/assets/scenes/workshop.xml");
  std::vector<SceneObject> variants{
      variant("marble", 0.005, Primitive::sphere(0.0075)),
      variant("golf ball", 0.046, Primitive::sphere(0.0215)),
      variant("small light ball", 0.02, Primitive::sphere(0.0275)),
      variant("tennis ball", 0.057, Primitive::sphere(0.0325)),
      variant("jar lid", 0.05, Primitive::cylinder(0.04, 0.015)),
      variant("weight plate", 1.0, Primitive::cylinder(0.045, 0.02)),
      variant("wall rail", 2.0, Primitive::cylinder(0.0125, 0.4), true),
      variant("door", 12.0, Primitive::box({0.8, 0.04, 0.4}), true),
      variant("plastic cup", 0.03, Primitive::cylinder(0.035, 0.095)),
      variant("small box", 0.02, Primitive::box({0.03, 0.04, 0.06})),
      variant("tea box", 0.02, Primitive::box({0.03, 0.04, 0.07})),
      variant("screwdriver", 0.08, Primitive::cylinder(0.015, 0.1)),
      variant("steel bar", 1.5, Primitive::cylinder(0.006, 0.3)),
      variant("big jar", 1.2, Primitive::cylinder(0.05, 0.15)),
      variant("water jug", 8.0, Primitive::cylinder(0.075, 0.25)),
      variant("crate", 40.0, Primitive::box({0.5, 0.3, 0.4})),
      variant("card on edge", 0.005, Primitive::box({0.0856, 0.054, 0.00076})),
      variant("lying marker", 0.02, Primitive::cylinder(0.009, 0.135)),
  };
  // Lying on the desk, pointing left: its axis horizontal.
  variants.back().world_from_object = Eigen::Isometry3d(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
  auto find = [&](const std::string& name) -> const SceneObject& {
    for (const Scene* s : {&kitchen, &workshop})
      if (const SceneObject* o = s->find_object(name)) return *o;
    for (const SceneObject& o : variants)
      if (o.name == name) return o;
    throw std::runtime_error("no object " + name);
  };
  const std::vector<Row> rows{
      // the asset library
      {"glass", "body", kMedium, "medium-wrap", false, "power"},
      {"glass", "body", kSmall, "medium-wrap", false, "power"},
      {"mug", "body", kMedium, "medium-wrap", false, "power"},
      {"mug", "handle", kMedium, "small-diameter-wrap", false, "power, thin"},
      {"bottle", "body", kMedium, "medium-wrap", false, "power"},
      {"bottle", "neck", kMedium, "small-diameter-wrap", false, "power, thin"},
      {"pen", "barrel", kMedium, "thumb-index-pinch", false, "thin"},
      {"ball", "whole", kMedium, "power-sphere", false, "sphere fills the hand"},
      {"coin", "whole", kMedium, "thumb-index-pinch", false, "too small"},
      {"hammer", "handle", kMedium, "small-diameter-wrap", false, "power, thin"},
      {"hammer", "head", kMedium, "small-diameter-wrap", false, "power, thin"},
      {"racket", "handle", kMedium, "small-diameter-wrap", false, "power, thin"},
      {"card", "whole", kMedium, "thumb-index-pinch", false, "flat, lying"},
      {"panel", "button", kMedium, "button-press", false, "fixed, small"},
      {"table", "top", kMedium, "platform-push", false, "fixed"},
      {"large_ball", "whole", kSmall, "power-sphere", true, "too large"},
      {"large_ball", "whole", kMedium, "power-sphere", true, "too large"},
      {"large_ball", "whole", kLarge, "power-sphere", false, "sphere"},
      {"large_box", "whole", kMedium, "large-diameter-wrap", true, "too large"},
      // variants
      {"marble", "whole", kMedium, "thumb-index-pinch", false, "too small"},
      {"golf ball", "whole", kMedium, "tripod", false, "small sphere"},
      {"small light ball", "whole", kMedium, "precision-sphere", false, "sphere"},
      {"tennis ball", "whole", kMedium, "power-sphere", false, "sphere fills the hand"},
      {"tennis ball", "whole", kLarge, "precision-sphere", false, "sphere"},
      {"jar lid", "whole", kMedium, "precision-disk", false, "disk"},
      {"weight plate", "whole", kMedium, "power-disk", false, "disk"},
      {"wall rail", "whole", kMedium, "hook", false, "fixed, bar"},
      {"door", "whole", kMedium, "platform-push", false, "fixed"},
      {"plastic cup", "whole", kMedium, "thumb-4-finger", false, "precision, by length"},
      {"small box", "whole", kMedium, "thumb-2-finger", false, "precision, by length"},
      {"tea box", "whole", kMedium, "thumb-3-finger", false, "precision, by length"},
      {"screwdriver", "whole", kMedium, "light-tool-wrap", false, "light handle"},
      {"lying marker", "whole", kMedium, "thumb-2-finger", false, "light, lying"},
      {"steel bar", "whole", kMedium, "small-diameter-wrap", false, "power, thin"},
      {"big jar", "whole", kMedium, "large-diameter-wrap", false, "power, thick"},
      {"water jug", "whole", kMedium, "large-diameter-wrap", true, "too heavy"},
      {"crate", "whole", kMedium, "platform-push", false, "fixed"},
      {"card on edge", "whole", kMedium, "lateral-pinch", false, "flat"},
  };
  std::printf("%-18s %-7s %-6s %-22s %-10s %s\n", "object", "part", "hand", "type", "hands", "reason");
  int distinct_types = 0;
  std::set<std::string> types;
  for (const Row& r : rows) {
    const SceneObject& o = find(r.object);
    const GraspPart* part = o.find_part(r.part);
    ASSERT_NE(part, nullptr) << r.object << " has no part " << r.part;
    const GraspChoice c = choose_grasp(o, *part, r.hand);
    std::printf("%-18s %-7s %4.0fmm %-22s %-10s %s\n", r.object.c_str(), r.part.c_str(), 1000 * r.hand.length, c.type.c_str(),
                c.two_hands ? "both" : "one", c.reason.c_str());
    EXPECT_EQ(c.type, r.type) << r.object << "/" << r.part << ": " << c.reason;
    EXPECT_EQ(c.two_hands, r.two_hands) << r.object << "/" << r.part << ": " << c.reason;
    EXPECT_EQ(c.rule, r.rule) << r.object << "/" << r.part << ": " << c.reason;
    EXPECT_NO_THROW((void)find_grasp_type(c.type)) << "the choice names a type the taxonomy has";
    EXPECT_NE(c.reason.find("→ " + c.type), std::string::npos) << c.reason;
    types.insert(c.type);
  }
  distinct_types = static_cast<int>(types.size());
  EXPECT_GE(rows.size(), 20u);
  EXPECT_GE(distinct_types, 15) << "the table exercises most of the taxonomy";
}

TEST(GraspChoice, ReasonSaysWhatWasCompared) {
  const Scene kitchen = load_scene(PREHEND_SOURCE_DIR "/assets/scenes/kitchen.xml");
  const SceneObject& glass = *kitchen.find_object("glass");
  const GraspChoice c = choose_grasp(glass, glass.parts.front(), kMedium);
  EXPECT_EQ(c.reason,
            "cylinder Ø 67 mm, height 120 mm, mass 0.25 kg, hand 189 × 88 mm → medium-wrap (power: 0.25 kg ≥ 0.20 kg; "
            "Ø 0.76 B between 0.45 and 1.00 B)");
}

TEST(GraspChoice, TaskAndThresholdsChangeTheChoice) {
  const Scene kitchen = load_scene(PREHEND_SOURCE_DIR "/assets/scenes/kitchen.xml");
  const SceneObject& glass = *kitchen.find_object("glass");
  EXPECT_EQ(choose_grasp(glass, glass.parts.front(), kMedium, GraspTask::Precision).type, "thumb-4-finger");
  GraspChoiceConfig heavier;
  heavier.power_mass = 0.5;  // the glass is now "light"
  EXPECT_EQ(choose_grasp(glass, glass.parts.front(), kMedium, GraspTask::Any, heavier).type, "thumb-4-finger");
  EXPECT_EQ(choose_grasp(glass, glass.parts.front(), kMedium, GraspTask::Power, heavier).type, "medium-wrap");
}

TEST(GraspChoice, TheConfigurationFileHoldsTheDefaults) {
  const GraspChoiceConfig file = GraspChoiceConfig::load(PREHEND_SOURCE_DIR "/assets/grasps/grasp_choice.xml");
  const GraspChoiceConfig built_in;
  EXPECT_EQ(file.power_mass, built_in.power_mass);
  EXPECT_EQ(file.two_hands_mass, built_in.two_hands_mass);
  EXPECT_EQ(file.fixed_mass, built_in.fixed_mass);
  EXPECT_EQ(file.pinch_max_length, built_in.pinch_max_length);
  EXPECT_EQ(file.thin_max_diameter, built_in.thin_max_diameter);
  EXPECT_EQ(file.flat_max_thickness, built_in.flat_max_thickness);
  EXPECT_EQ(file.small_wrap_max_diameter, built_in.small_wrap_max_diameter);
  EXPECT_EQ(file.large_wrap_min_diameter, built_in.large_wrap_min_diameter);
  EXPECT_EQ(file.disk_max_height, built_in.disk_max_height);
  EXPECT_EQ(file.tripod_max_diameter, built_in.tripod_max_diameter);
  EXPECT_EQ(file.precision_sphere_max_diameter, built_in.precision_sphere_max_diameter);
  EXPECT_EQ(file.one_hand_max_diameter, built_in.one_hand_max_diameter);
  EXPECT_EQ(file.one_hand_max_width, built_in.one_hand_max_width);
  EXPECT_EQ(file.button_max_size, built_in.button_max_size);
  EXPECT_EQ(file.hook_max_diameter, built_in.hook_max_diameter);
}

TEST(GraspChoice, BadConfigurationNamesFileAndLine) {
  try {
    (void)GraspChoiceConfig::parse("<?xml version=\"1.0\"?>\n<grasp-choice version=\"1\"\n  power-mas=\"0.3\"/>", "c.xml");
    FAIL() << "an unknown threshold must be refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("c.xml:2: unknown threshold 'power-mas' (known: power-mass,"), std::string::npos)
        << e.what();
  }
  try {
    (void)GraspChoiceConfig::parse("<grasp-choice version=\"1\" power-mass=\"heavy\"/>", "c.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("threshold 'power-mass' must be a positive number, got 'heavy'"), std::string::npos);
  }
  EXPECT_THROW((void)GraspChoiceConfig::parse("<grasp-choice version=\"1\"", "c.xml"), InputError);
}

// In plans: type="auto" and hand="auto" become the chosen type and hand,
// with the reason in the node's note (the report's "choice").
TEST(GraspChoice, PlansUseTheChoice) {
  const std::string dir = PREHEND_SOURCE_DIR "/examples";
  auto take_note = [&](const std::string& body) {
    const Plan p = parse_plan("<plan version=\"1\" scene=\"../assets/scenes/workshop.xml\">\n" + body + "\n</plan>",
                              "t.xml", dir);
    return p.root.children.front();
  };
  const PlanNode box = take_note("<take object=\"large_box\"/>");
  EXPECT_EQ(box.kind, PlanNode::Kind::Sequence);
  ASSERT_EQ(box.children.front().kind, PlanNode::Kind::Parallel) << "two hands: the reach on both sides";
  EXPECT_NE(box.children.front().children.front().note.find("auto: both hands (box 350 × 400 × 500 mm"), std::string::npos)
      << box.children.front().children.front().note;
  // Bob's hand (194 mm) holds the 25 cm ball alone; the 189 mm hand of the table above needs two.
  EXPECT_EQ(take_note("<take object=\"large_ball\"/>").children.front().kind, PlanNode::Kind::Behavior);
  const PlanNode card = take_note("<take object=\"card\"/>");
  EXPECT_EQ(card.children.front().param("type").text, "thumb-index-pinch") << "lying flat: pinched by its edges";
  const PlanNode alias = take_note("<take object=\"hammer\" part=\"handle\" type=\"cylindrical\"/>");
  EXPECT_EQ(alias.children.front().param("type").text, "medium-wrap") << "an alias becomes the taxonomy's name";
  try {
    (void)take_note("<take object=\"card\" task=\"gentle\"/>");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.xml:2: attribute 'task' must be any, power or precision, got 'gentle'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace prehend

namespace prehend {
namespace {

// End to end: the example plans that leave the type (and some the hand) to
// the choice run with the chosen grasp, and every active finger touches.
struct AutoExample {
  const char* file;
  const char* type;
  std::vector<char> hands;
};

class AutoChoiceExamples : public ::testing::TestWithParam<AutoExample> {};

TEST_P(AutoChoiceExamples, RunWithTheChosenGrasp) {
  const AutoExample& x = GetParam();
  const Plan plan = load_plan(std::string(PREHEND_SOURCE_DIR "/examples/") + x.file);
  RunOptions options;
  options.evaluate_grasps = false;
  const RunResult r = run_plan(plan, options);
  ASSERT_TRUE(r.success) << r.failure;
  ASSERT_EQ(r.grasps.size(), x.hands.size());
  for (std::size_t i = 0; i < r.grasps.size(); ++i) {
    const GraspRecord& g = r.grasps[i];
    EXPECT_EQ(g.type, x.type) << x.file;
    EXPECT_EQ(g.side, x.hands[i]) << x.file;
    for (int f : find_grasp_type(g.type).active_fingers)
      EXPECT_NE(std::count(g.touching_fingers.begin(), g.touching_fingers.end(), f), 0) << x.file << ": finger " << f;
  }
  bool explained = false;
  for (const auto& b : r.behaviors) explained = explained || b.note.find(std::string("→ ") + x.type) != std::string::npos;
  EXPECT_TRUE(explained) << "the report says why " << x.type << " was chosen";
}

INSTANTIATE_TEST_SUITE_P(
    Examples, AutoChoiceExamples,
    ::testing::Values(AutoExample{"take_glass.xml", "medium-wrap", {'r'}}, AutoExample{"take_ball.xml", "power-sphere", {'r'}},
                      AutoExample{"take_mug.xml", "medium-wrap", {'l'}}, AutoExample{"take_bottle.xml", "medium-wrap", {'l'}},
                      AutoExample{"pinch_pen.xml", "thumb-index-pinch", {'r'}},
                      AutoExample{"take_hammer.xml", "small-diameter-wrap", {'r'}},
                      AutoExample{"carry_box.xml", "large-diameter-wrap", {'r', 'l'}},
                      AutoExample{"press_button.xml", "button-press", {'r'}}),
    [](const auto& info) {
      std::string n = info.param.file;
      return n.substr(0, n.find('.'));
    });

}  // namespace
}  // namespace prehend
