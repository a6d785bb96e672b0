#include "prehend/plans/scene_file.h"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "prehend/engine/error.h"

namespace prehend {
namespace {

namespace fs = std::filesystem;

Scene parse(const std::string& xml, const std::string& dir = ".") { return parse_scene(xml, "test.xml", dir); }

// Expects parsing to fail at `line` with a message containing `words`.
void expect_error(const std::string& xml, int line, const std::string& words, const std::string& dir = ".") {
  try {
    (void)parse(xml, dir);
    FAIL() << "expected an error containing '" << words << "'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "test.xml");
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    const std::string prefix = line > 0 ? "test.xml:" + std::to_string(line) + ": " : "test.xml: ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

TEST(SceneFile, ReadsPrimitivesPosesUnitsAndHumans) {
  const Scene s = parse(R"(<scene version="1" name="t" tolerance="1.5mm">
  <object name="table" mass="20kg" friction="0.6" support="true">
    <pose position="0 0.36 55cm" rotation="0 90 0"/>
    <box size="1.2 0.72 800mm"/>
    <part name="top"><pose position="0 0.34 0"/><box size="1.2 0.04 0.8"/></part>
  </object>
  <object name="ball" mass="60g"><sphere radius="35mm"/></object>
  <object name="can"><cylinder radius="3cm" height="0.1"/></object>
  <human name="alice" stature="165cm"><pose position="0.5 0 0" facing="90"/></human>
</scene>)");
  EXPECT_EQ(s.name, "t");
  EXPECT_DOUBLE_EQ(s.tolerance, 0.0015);
  ASSERT_EQ(s.objects.size(), 3u);
  const SceneObject& table = s.objects[0];
  EXPECT_DOUBLE_EQ(table.mass, 20.0);
  EXPECT_DOUBLE_EQ(table.friction, 0.6);
  EXPECT_TRUE(table.support);
  EXPECT_NEAR(table.world_from_object.translation().z(), 0.55, 1e-12);
  EXPECT_NEAR((table.world_from_object.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-12);
  const auto& box = std::get<Primitive>(table.shape);
  EXPECT_NEAR(box.half_extents.z(), 0.4, 1e-12);
  ASSERT_EQ(table.parts.size(), 1u);
  EXPECT_FALSE(table.parts[0].fitted);
  EXPECT_EQ(table.parts[0].where.line, 5);
  EXPECT_DOUBLE_EQ(s.objects[1].mass, 0.06);
  EXPECT_DOUBLE_EQ(s.objects[2].friction, 1.0);  // the default
  // Objects without parts get a fitted one: the primitive itself.
  ASSERT_EQ(s.objects[1].parts.size(), 1u);
  EXPECT_EQ(s.objects[1].parts[0].name, "whole");
  EXPECT_TRUE(s.objects[1].parts[0].fitted);
  EXPECT_EQ(s.objects[1].parts[0].fit_error, 0.0);
  ASSERT_EQ(s.humans.size(), 1u);
  EXPECT_DOUBLE_EQ(s.humans[0].measurements.stature, 1.65);
  EXPECT_NEAR((s.humans[0].world_from_body.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(), 0,
              1e-12);
}

TEST(SceneFile, MalformedXml) {
  expect_error("<scene version=\"1\">\n  <object name=\"a\">\n    <sphere radius=\"1\"/>\n  </objekt>\n</scene>", 2,
               "malformed XML: XML_ERROR_MISMATCHED_ELEMENT");
}

TEST(SceneFile, EmptyDocument) { expect_error("", 0, "malformed XML: XML_ERROR_EMPTY_DOCUMENT"); }

TEST(SceneFile, WrongRoot) { expect_error("<plan version=\"1\"/>", 1, "expected <scene> as the root element, got <plan>"); }

TEST(SceneFile, MissingVersion) { expect_error("<scene>\n</scene>", 1, "<scene> needs the attribute 'version'"); }

TEST(SceneFile, UnsupportedVersion) {
  expect_error("<scene version=\"2\"/>", 1, "unsupported scene version '2' (this program reads version 1)");
}

TEST(SceneFile, UnknownElement) {
  expect_error("<scene version=\"1\">\n\n  <lamp name=\"x\"/>\n</scene>", 3,
               "unknown element <lamp> in <scene> (allowed: object, human)");
}

TEST(SceneFile, UnknownAttribute) {
  expect_error("<scene version=\"1\">\n  <object name=\"a\" colour=\"red\"><sphere radius=\"1\"/></object>\n</scene>", 2,
               "unknown attribute 'colour' on <object> (allowed: name, mass, friction, support, fixed)");
}

TEST(SceneFile, MissingName) {
  expect_error("<scene version=\"1\">\n  <object mass=\"1\"><sphere radius=\"1\"/></object>\n</scene>", 2,
               "<object> needs the attribute 'name'");
}

TEST(SceneFile, WrongUnit) {
  expect_error("<scene version=\"1\">\n  <object name=\"a\" mass=\"35 m\"><sphere radius=\"1\"/></object>\n</scene>", 2,
               "attribute 'mass': expected a mass, got '35 m' (m is a unit of length)");
}

TEST(SceneFile, NegativeRadius) {
  expect_error("<scene version=\"1\">\n  <object name=\"a\">\n    <sphere radius=\"-2cm\"/>\n  </object>\n</scene>", 3,
               "attribute 'radius' must be positive, got '-2cm'");
}

TEST(SceneFile, ZeroBoxSize) {
  expect_error("<scene version=\"1\">\n  <object name=\"a\"><box size=\"1 0 1\"/></object>\n</scene>", 2,
               "box size must be positive in x, y and z, got '1 0 1'");
}

TEST(SceneFile, ZeroMass) {
  expect_error("<scene version=\"1\">\n  <object name=\"a\" mass=\"0\"><sphere radius=\"1\"/></object>\n</scene>", 2,
               "attribute 'mass' must be positive");
}

TEST(SceneFile, BadVector) {
  expect_error("<scene version=\"1\">\n  <object name=\"a\"><pose position=\"1 2\"/><sphere radius=\"1\"/></object>\n</scene>",
               2, "attribute 'position' needs three values separated by spaces, got '1 2'");
}

TEST(SceneFile, DuplicateObjectName) {
  expect_error(
      "<scene version=\"1\">\n  <object name=\"a\"><sphere radius=\"1\"/></object>\n"
      "  <object name=\"a\"><sphere radius=\"1\"/></object>\n</scene>",
      3, "duplicate object name 'a'");
}

TEST(SceneFile, TwoShapes) {
  expect_error("<scene version=\"1\">\n  <object name=\"a\">\n<sphere radius=\"1\"/>\n<box size=\"1 1 1\"/></object>\n</scene>",
               4, "object 'a' has more than one shape");
}

TEST(SceneFile, NoShape) {
  expect_error("<scene version=\"1\">\n  <object name=\"a\"/>\n</scene>", 2, "object 'a' has no shape");
}

TEST(SceneFile, PartOutsideItsObject) {
  expect_error(
      "<scene version=\"1\">\n  <object name=\"mug\"><cylinder radius=\"4cm\" height=\"10cm\"/>\n"
      "    <part name=\"handle\"><pose position=\"0.09 0 0\"/><box size=\"0.02 0.06 0.01\"/></part>\n"
      "  </object>\n</scene>",
      3, "part 'handle' of object 'mug' reaches 60.0 mm outside the object's bounds");
}

TEST(SceneFile, PartWithAnUnsupportedPrimitive) {
  expect_error(
      "<scene version=\"1\">\n  <object name=\"a\"><sphere radius=\"1\"/>\n"
      "    <part name=\"p\"><capsule radius=\"0.1\" height=\"0.1\"/></part>\n  </object>\n</scene>",
      3, "unknown element <capsule> in <part> (allowed: pose, box, cylinder, sphere)");
}

TEST(SceneFile, HumanOutOfRange) {
  expect_error("<scene version=\"1\">\n  <human name=\"giant\" stature=\"5\"/>\n</scene>", 2,
               "human 'giant': stature 5.000 m is outside the supported range");
}

TEST(SceneFile, HumanOffTheFloor) {
  expect_error("<scene version=\"1\">\n  <human name=\"h\">\n    <pose position=\"0 1 0\"/>\n  </human>\n</scene>", 3,
               "a human stands on the floor: position y must be 0");
}

TEST(SceneFile, MissingMeshFile) {
  expect_error("<scene version=\"1\">\n  <object name=\"a\">\n    <mesh file=\"nope.obj\"/>\n  </object>\n</scene>", 3,
               "mesh file 'nope.obj' not found");
}

class SceneMeshFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("prehend_scene_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name, std::ios::binary) << text; }
  fs::path dir_;
};

// A 0.1 m cube centred on the origin, as OBJ, ASCII STL and glTF (embedded buffer).
const char* kCubeObj = R"(v -0.05 -0.05 -0.05
v 0.05 -0.05 -0.05
v 0.05 0.05 -0.05
v -0.05 0.05 -0.05
v -0.05 -0.05 0.05
v 0.05 -0.05 0.05
v 0.05 0.05 0.05
v -0.05 0.05 0.05
f 1 4 3
f 1 3 2
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 4 8 7
f 4 7 3
f 1 5 8
f 1 8 4
f 2 3 7
f 2 7 6
)";

std::string cube_stl() {
  // Re-express the OBJ's triangles as ASCII STL facets.
  const double v[8][3] = {{-.05, -.05, -.05}, {.05, -.05, -.05}, {.05, .05, -.05}, {-.05, .05, -.05},
                          {-.05, -.05, .05},  {.05, -.05, .05},  {.05, .05, .05},  {-.05, .05, .05}};
  const int f[12][3] = {{1, 4, 3}, {1, 3, 2}, {5, 6, 7}, {5, 7, 8}, {1, 2, 6}, {1, 6, 5},
                        {4, 8, 7}, {4, 7, 3}, {1, 5, 8}, {1, 8, 4}, {2, 3, 7}, {2, 7, 6}};
  std::string s = "solid cube\n";
  for (const auto& t : f) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k : t)
      s += "   vertex " + std::to_string(v[k - 1][0]) + " " + std::to_string(v[k - 1][1]) + " " +
           std::to_string(v[k - 1][2]) + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid cube\n";
}

// One triangle in glTF 2.0 with an embedded base64 buffer: 3 float3 positions + 3 uint16 indices.
const char* kTriangleGltf = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
"buffers":[{"byteLength":44,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAzczMPQAAAAAAAAAAAAAAAM3MzD0AAAAAAAABAAIAAAA="}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[0.1,0.1,0]},
{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";

TEST_F(SceneMeshFiles, LoadsObjStlAndGltfAndFitsABox) {
  write("cube.obj", kCubeObj);
  write("cube.stl", cube_stl());
  write("tri.gltf", kTriangleGltf);
  const Scene s = parse(R"(<scene version="1">
  <object name="a"><mesh file="cube.obj"/></object>
  <object name="b"><mesh file="cube.stl" scale="2"/></object>
  <object name="c"><mesh file="tri.gltf"/></object>
</scene>)",
                        dir_.string());
  const auto& a = *std::get<std::shared_ptr<const TriangleMesh>>(s.objects[0].shape);
  const auto& b = *std::get<std::shared_ptr<const TriangleMesh>>(s.objects[1].shape);
  const auto& c = *std::get<std::shared_ptr<const TriangleMesh>>(s.objects[2].shape);
  EXPECT_EQ(a.triangles.size(), 12u);
  EXPECT_EQ(b.triangles.size(), 12u);
  EXPECT_EQ(c.triangles.size(), 1u);
  EXPECT_NEAR(b.bounds().sizes().x(), 0.2, 1e-6);
  EXPECT_NEAR(c.bounds().max().x(), 0.1, 1e-6);
  // The cube's fitted part is the cube itself.
  const GraspPart& part = s.objects[0].parts.at(0);
  EXPECT_TRUE(part.fitted);
  EXPECT_EQ(part.primitive.kind, PrimitiveKind::Box);
  EXPECT_NEAR(part.primitive.half_extents.x(), 0.05, 1e-6);
  EXPECT_LT(part.fit_error, 1e-6);
}

TEST_F(SceneMeshFiles, MeshWithNoTriangles) {
  write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n");
  expect_error("<scene version=\"1\">\n  <object name=\"a\">\n    <mesh file=\"points.obj\"/>\n  </object>\n</scene>", 3,
               "has no triangles", dir_.string());
}

TEST_F(SceneMeshFiles, UnreadableMesh) {
  write("broken.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n");
  expect_error("<scene version=\"1\">\n  <object name=\"a\"><mesh file=\"broken.stl\"/></object>\n</scene>", 2,
               "broken.stl", dir_.string());
}

TEST_F(SceneMeshFiles, LoadSceneNamesTheFile) {
  write("s.xml", "<scene version=\"1\">\n  <object name=\"a\"><sphere radius=\"0\"/></object>\n</scene>\n");
  try {
    (void)load_scene((dir_ / "s.xml").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, (dir_ / "s.xml").string());
    EXPECT_EQ(e.where().line, 2);
  }
  EXPECT_THROW((void)load_scene((dir_ / "missing.xml").string()), InputError);
}

// The XSD and the parser accept the same elements and attributes.
TEST(SceneSchema, MatchesTheParserGrammar) {
  tinyxml2::XMLDocument xsd;
  ASSERT_EQ(xsd.LoadFile(PREHEND_SOURCE_DIR "/plans/schema/scene.xsd"), tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* schema = xsd.RootElement();
  std::map<std::string, std::set<std::string>> type_attributes, type_required;
  auto read_attributes = [&](const tinyxml2::XMLElement* type, const std::string& key) {
    for (const auto* a = type->FirstChildElement("xs:attribute"); a; a = a->NextSiblingElement("xs:attribute")) {
      type_attributes[key].insert(a->Attribute("name"));
      if (a->Attribute("use", "required")) type_required[key].insert(a->Attribute("name"));
    }
  };
  for (const auto* t = schema->FirstChildElement("xs:complexType"); t; t = t->NextSiblingElement("xs:complexType"))
    read_attributes(t, t->Attribute("name"));
  read_attributes(schema->FirstChildElement("xs:element")->FirstChildElement("xs:complexType"), "scene");
  for (const ElementGrammar& g : scene_grammar()) {
    const std::string e(g.element);
    ASSERT_TRUE(type_attributes.count(e)) << "the XSD has no type for <" << e << ">";
    EXPECT_EQ(type_attributes[e], std::set<std::string>(g.attributes.begin(), g.attributes.end())) << e;
    EXPECT_EQ(type_required[e], std::set<std::string>(g.required.begin(), g.required.end())) << e;
  }
  EXPECT_EQ(type_attributes.size(), scene_grammar().size());
}

}  // namespace
}  // namespace prehend

namespace prehend {
namespace {

// The asset library's scenes load, with meshes of every format the library uses.
TEST(SceneAssets, KitchenAndWorkshopLoad) {
  const Scene kitchen = load_scene(PREHEND_SOURCE_DIR "/assets/scenes/kitchen.xml");
  const SceneObject* glass = kitchen.find_object("glass");
  ASSERT_NE(glass, nullptr);
  const auto& mesh = *std::get<std::shared_ptr<const TriangleMesh>>(glass->shape);
  EXPECT_GE(mesh.triangles.size(), 2000u);
  EXPECT_LE(mesh.triangles.size(), 3000u);
  EXPECT_NEAR(mesh.bounds().max().y(), 0.120, 1e-4);  // a 120 mm tumbler
  EXPECT_EQ(glass->find_part("body")->primitive.kind, PrimitiveKind::Cylinder);
  ASSERT_NE(kitchen.find_human("alice"), nullptr);
  EXPECT_TRUE(kitchen.find_object("counter")->support);
  EXPECT_EQ(std::get<std::shared_ptr<const TriangleMesh>>(kitchen.find_object("bottle")->shape)->file.substr(
                std::get<std::shared_ptr<const TriangleMesh>>(kitchen.find_object("bottle")->shape)->file.size() - 4),
            ".stl");

  const Scene workshop = load_scene(PREHEND_SOURCE_DIR "/assets/scenes/workshop.xml");
  const SceneObject* hammer = workshop.find_object("hammer");  // glTF binary
  ASSERT_NE(hammer, nullptr);
  EXPECT_GT(std::get<std::shared_ptr<const TriangleMesh>>(hammer->shape)->triangles.size(), 100u);
  EXPECT_NE(hammer->find_part("handle"), nullptr);
  EXPECT_NE(hammer->find_part("head"), nullptr);
  EXPECT_NE(workshop.find_object("racket")->find_part("frame"), nullptr);
  EXPECT_NE(workshop.find_object("panel")->find_part("button"), nullptr);  // PLY
  // The appliance has no annotated part: a fitted box, 55 x 150 x 30 mm.
  const GraspPart& fitted = workshop.find_object("appliance")->parts.at(0);
  EXPECT_TRUE(fitted.fitted);
  EXPECT_EQ(fitted.primitive.kind, PrimitiveKind::Box);
  const Eigen::Vector3d size = 2.0 * fitted.primitive.half_extents;
  EXPECT_NEAR(size.maxCoeff(), 0.150, 1e-4);
  EXPECT_NEAR(size.minCoeff(), 0.030, 1e-4);
  EXPECT_LT(fitted.fit_error, 0.003);
}

}  // namespace
}  // namespace prehend
