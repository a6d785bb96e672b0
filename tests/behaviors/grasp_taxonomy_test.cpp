// The grasp taxonomy data file: what it holds, that the compiled-in copy is
// the file, and that a broken file is refused with its line.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "prehend/behaviors/grasp_types.h"
#include "prehend/engine/anthropometry.h"

namespace prehend {
namespace {

bool has(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

TEST(GraspTaxonomy, HoldsTheExtendedCutkoskyTypes) {
  const std::vector<GraspType>& all = grasp_taxonomy();
  std::set<std::string> names;
  for (const GraspType& t : all) names.insert(t.name);
  for (const char* n : {"large-diameter-wrap", "medium-wrap", "small-diameter-wrap", "adducted-thumb-wrap", "light-tool-wrap",
                        "power-sphere", "power-disk", "lateral-pinch", "precision-disk", "precision-sphere", "tripod",
                        "thumb-4-finger", "thumb-3-finger", "thumb-2-finger", "thumb-index-pinch", "hook", "platform-push",
                        "button-press"})
    EXPECT_TRUE(names.count(n)) << n;
  EXPECT_EQ(all.size(), 18u);
  for (const GraspType& t : all) {
    EXPECT_FALSE(t.virtual_fingers.empty()) << t.name;
    EXPECT_FALSE(t.reference_point.empty()) << t.name;
    for (int f = 0; f < 5; ++f) {
      EXPECT_EQ(t.wide[f].size(), 4u) << t.name;
      EXPECT_EQ(t.closed[f].size(), 4u) << t.name;
    }
  }
}

TEST(GraspTaxonomy, TypesStateWhatThePapersSay) {
  const GraspType& wrap = find_grasp_type("medium-wrap");
  EXPECT_EQ(wrap.grasp_class, GraspClass::Power);
  EXPECT_EQ(wrap.opposition, "palm");
  EXPECT_TRUE(wrap.palm);
  EXPECT_EQ(wrap.reference_point, "index-mcp");  // paper 001 §4.3
  EXPECT_EQ(&find_grasp_type("cylindrical"), &wrap) << "the old name is an alias";

  const GraspType& pinch = find_grasp_type("pinch");
  EXPECT_EQ(pinch.name, "thumb-index-pinch");
  EXPECT_EQ(pinch.grasp_class, GraspClass::Precision);
  EXPECT_EQ(pinch.opposition, "pad");
  EXPECT_EQ(pinch.reference, GraspReference::Pinch);
  EXPECT_EQ(pinch.active_fingers, (std::vector<int>{1, 2}));
  EXPECT_FALSE(pinch.palm);

  const GraspType& tripod = find_grasp_type("tripod");
  EXPECT_EQ(tripod.active_fingers, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(tripod.reference_point, "tripod-centre");
  EXPECT_EQ(find_grasp_type("lateral-pinch").opposition, "side");
  EXPECT_EQ(find_grasp_type("power-sphere").reference_point, "open-hand-centre");
  const GraspType& hook = find_grasp_type("hook");
  EXPECT_EQ(hook.grasp_class, GraspClass::NonPrehensile);
  EXPECT_FALSE(has(hook.active_fingers, 1)) << "a hook has no thumb";
  EXPECT_FALSE(find_grasp_type("button-press").holds);
  EXPECT_FALSE(find_grasp_type("platform-push").holds);
  EXPECT_TRUE(find_grasp_type("platform-push").active_fingers.empty());
}

TEST(GraspTaxonomy, CompiledInCopyIsTheDataFile) {
  const std::vector<GraspType> file = load_grasp_taxonomy(PREHEND_SOURCE_DIR "/assets/grasps/taxonomy.xml");
  const std::vector<GraspType>& built_in = grasp_taxonomy();
  ASSERT_EQ(file.size(), built_in.size());
  for (std::size_t i = 0; i < file.size(); ++i) {
    EXPECT_EQ(file[i].name, built_in[i].name);
    EXPECT_EQ(file[i].closed, built_in[i].closed) << file[i].name;
    EXPECT_EQ(file[i].where.line, built_in[i].where.line);
  }
}

TEST(GraspTaxonomy, UnknownTypeListsTheKnownOnes) {
  try {
    (void)find_grasp_type("lasso");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown grasp type 'lasso' (known: large-diameter-wrap, medium-wrap,"),
              std::string::npos)
        << e.what();
  }
}

TEST(GraspTaxonomy, BrokenFilesNameTheLine) {
  auto error_of = [](const std::string& xml) {
    try {
      (void)parse_grasp_taxonomy(xml, "t.xml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string head = "<taxonomy version=\"1\">\n";
  const std::string type =
      "<type name=\"w\" class=\"power\" shape=\"prismatic\" opposition=\"palm\" virtual-fingers=\"palm / 2\" fingers=\"2\" "
      "palm=\"true\" holds=\"true\" reference=\"index-mcp\" frame=\"palm\">\n";
  std::string fingers;
  for (int n = 1; n <= 5; ++n)
    fingers += "<finger n=\"" + std::to_string(n) + "\" wide=\"0 0 0 0\" preshape=\"0 0 0 0\" closed=\"0 0 0 0\"/>\n";
  EXPECT_EQ(error_of(head + type + fingers + "</type>\n</taxonomy>"), "no error");
  EXPECT_EQ(error_of(head + type + "<finger n=\"1\" wide=\"0 0 0\" preshape=\"0 0 0 0\" closed=\"0 0 0 0\"/>\n</type></taxonomy>"),
            "t.xml:3: attribute 'wide' needs 4 angles (deg), got 3");
  EXPECT_EQ(error_of(head + type + fingers.substr(0, fingers.rfind("<finger")) + "</type>\n</taxonomy>"),
            "t.xml:2: type 'w' has no <finger n=\"5\">");
  EXPECT_EQ(error_of(head + type + fingers + "</type>\n" + type + fingers + "</type>\n</taxonomy>"),
            "t.xml:9: the name 'w' is used twice (first at line 2)");
  EXPECT_EQ(error_of("<taxonomy version=\"2\"/>"), "t.xml:1: taxonomy version '2' is not supported (1 is)");
  EXPECT_NE(error_of(head + "<type").find("t.xml:2: not well-formed XML"), std::string::npos) << error_of(head + "<type");
}

// Every type's postures can be made for hands of any size; a pinch's thumb
// closes onto what it meets.
TEST(GraspTaxonomy, PosturesForEveryTypeAndHandSize) {
  for (double stature : {1.5, 1.75, 2.0}) {
    const Body body = make_body(Measurements{stature, 0.0, 0.0});
    for (const GraspType& t : grasp_taxonomy()) {
      const HandPostures p = hand_postures(body, 'r', t);
      EXPECT_EQ(p.closed.size(), 23u - 3u) << t.name;  // 4 + 4 x 4 finger DOFs
      for (double v : p.closed) EXPECT_TRUE(std::isfinite(v)) << t.name;
      if (t.reference == GraspReference::Pinch) {
        EXPECT_GT(p.pinch_point.norm(), 0.02) << t.name;
      }
    }
  }
}

}  // namespace
}  // namespace prehend
