#include "prehend/plans/scene_file.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/mesh_import.h"
#include "xml_reader.h"

namespace prehend {
namespace {

using tinyxml2::XMLElement;

const std::vector<ElementGrammar>& grammar() {
  static const std::vector<ElementGrammar> g{
      {"scene", {"version", "name", "tolerance"}, {"version"}},
      {"object", {"name", "mass", "friction", "support", "fixed"}, {"name"}},
      {"part", {"name"}, {"name"}},
      {"human", {"name", "stature", "hand_length", "hand_breadth"}, {"name"}},
      {"pose", {"position", "rotation", "facing"}, {}},
      {"box", {"size"}, {"size"}},
      {"cylinder", {"radius", "height"}, {"radius", "height"}},
      {"capsule", {"radius", "height"}, {"radius", "height"}},
      {"sphere", {"radius"}, {"radius"}},
      {"mesh", {"file", "scale"}, {"file"}},
  };
  return g;
}

class SceneParser {
 public:
  SceneParser(std::string file, std::string base_dir) : r_(std::move(file)), base_dir_(std::move(base_dir)) {}

  Scene parse(std::string_view text) {
    tinyxml2::XMLDocument doc;
    r_.parse(doc, text);
    const XMLElement* root = &r_.root(doc, "scene", kSceneFormatVersion);
    attributes(*root);
    Scene scene;
    scene.file = r_.file();
    scene.name = r_.text(*root, "name").value_or("");
    if (auto t = r_.positive(*root, "tolerance", Quantity::Length)) scene.tolerance = *t;
    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string_view name = e->Name();
      if (name == "object") scene.objects.push_back(object(*e));
      else if (name == "human") scene.humans.push_back(human(*e));
      else unknown(*e, "scene", "object, human");
    }
    return scene;
  }

 private:
  // Checks attributes against the grammar table: unknown ones and missing required ones.
  void attributes(const XMLElement& e) const {
    for (const ElementGrammar& g : grammar()) {
      if (g.element != e.Name()) continue;
      r_.check_attributes(e, g.attributes);
      for (std::string_view n : g.required) (void)r_.required_text(e, std::string(n).c_str());
      return;
    }
  }

  [[noreturn]] void unknown(const XMLElement& e, const char* parent, const char* allowed) const {
    r_.fail(e, std::string("unknown element <") + e.Name() + "> in <" + parent + "> (allowed: " + allowed + ")");
  }

  Eigen::Isometry3d pose(const XMLElement& e) const {
    attributes(e);
    if (e.Attribute("facing")) r_.fail(e, "'facing' is for a human's <pose>; objects use 'rotation'");
    return r_.pose(e);
  }

  std::optional<Primitive> primitive(const XMLElement& e) const {
    const std::string_view name = e.Name();
    if (name == "box") {
      attributes(e);
      const Eigen::Vector3d size = *r_.vector(e, "size", Quantity::Length);
      if (!(size.array() > 0.0).all()) r_.fail(e, "box size must be positive in x, y and z, got '" + *r_.text(e, "size") + "'");
      return Primitive::box(size);
    }
    if (name == "cylinder" || name == "capsule") {
      attributes(e);
      const double radius = r_.required_positive(e, "radius", Quantity::Length);
      const double height = r_.required_positive(e, "height", Quantity::Length);
      return name == "cylinder" ? Primitive::cylinder(radius, height) : Primitive::capsule(radius, height);
    }
    if (name == "sphere") {
      attributes(e);
      return Primitive::sphere(r_.required_positive(e, "radius", Quantity::Length));
    }
    return std::nullopt;
  }

  std::shared_ptr<const TriangleMesh> mesh(const XMLElement& e) {
    attributes(e);
    const std::string file = r_.required_text(e, "file");
    const Eigen::Vector3d scale = r_.vector(e, "scale", Quantity::Number, true).value_or(Eigen::Vector3d::Ones());
    if ((scale.array() == 0.0).any()) r_.fail(e, "mesh scale must not be zero");
    const std::string path = (std::filesystem::path(base_dir_) / file).lexically_normal().string();
    std::ostringstream key;
    key << path << '|' << scale.x() << ' ' << scale.y() << ' ' << scale.z();
    if (auto it = meshes_.find(key.str()); it != meshes_.end()) return it->second;
    try {
      auto m = std::make_shared<const TriangleMesh>(load_mesh(path, scale));
      meshes_.emplace(key.str(), m);
      return m;
    } catch (const InputError& error) {
      r_.fail(e, error.problem());
    }
  }

  SceneObject object(const XMLElement& e) {
    attributes(e);
    SceneObject o;
    o.where = r_.at(e);
    o.name = r_.required_text(e, "name");
    o.mass = r_.positive(e, "mass", Quantity::Mass).value_or(1.0);
    o.friction = r_.positive(e, "friction", Quantity::Number).value_or(1.0);
    o.support = r_.boolean(e, "support").value_or(false);
    o.fixed = r_.boolean(e, "fixed").value_or(false);
    bool has_pose = false, has_shape = false;
    for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view name = c->Name();
      if (name == "pose") {
        if (has_pose) r_.fail(*c, "object '" + o.name + "' has more than one <pose>");
        has_pose = true;
        o.world_from_object = pose(*c);
      } else if (name == "part") {
        o.parts.push_back(part(*c, o.name));
      } else if (auto p = primitive(*c); p || name == "mesh") {
        if (has_shape) r_.fail(*c, "object '" + o.name + "' has more than one shape");
        has_shape = true;
        if (p) o.shape = *p;
        else o.shape = mesh(*c);
      } else {
        unknown(*c, "object", "pose, box, cylinder, sphere, capsule, mesh, part");
      }
    }
    if (!has_shape) r_.fail(e, "object '" + o.name + "' has no shape (box, cylinder, sphere, capsule or mesh)");
    return o;
  }

  GraspPart part(const XMLElement& e, const std::string& object) const {
    attributes(e);
    GraspPart p;
    p.where = r_.at(e);
    p.name = r_.required_text(e, "name");
    bool has_pose = false, has_shape = false;
    for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view name = c->Name();
      if (name == "pose") {
        if (has_pose) r_.fail(*c, "part '" + p.name + "' has more than one <pose>");
        has_pose = true;
        p.object_from_part = pose(*c);
      } else if (name == "box" || name == "cylinder" || name == "sphere") {
        if (has_shape) r_.fail(*c, "part '" + p.name + "' has more than one primitive");
        has_shape = true;
        p.primitive = *primitive(*c);
      } else {
        unknown(*c, "part", "pose, box, cylinder, sphere");
      }
    }
    if (!has_shape) r_.fail(e, "part '" + p.name + "' of object '" + object + "' has no primitive (box, cylinder or sphere)");
    return p;
  }

  SceneHuman human(const XMLElement& e) const {
    attributes(e);
    SceneHuman h;
    h.where = r_.at(e);
    h.name = r_.required_text(e, "name");
    h.measurements.stature = r_.quantity(e, "stature", Quantity::Length).value_or(h.measurements.stature);
    h.measurements.hand_length = r_.positive(e, "hand_length", Quantity::Length).value_or(0.0);
    h.measurements.hand_breadth = r_.positive(e, "hand_breadth", Quantity::Length).value_or(0.0);
    try {
      (void)resolve_measurements(h.measurements);
    } catch (const InputError& error) {
      r_.fail(e, "human '" + h.name + "': " + error.problem());
    }
    bool has_pose = false;
    for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::string_view(c->Name()) != "pose") unknown(*c, "human", "pose");
      if (has_pose) r_.fail(*c, "human '" + h.name + "' has more than one <pose>");
      has_pose = true;
      attributes(*c);
      if (c->Attribute("rotation")) r_.fail(*c, "a human's <pose> takes 'facing' (an angle about +Y), not 'rotation'");
      if (auto p = r_.vector(*c, "position", Quantity::Length)) {
        if (std::abs((*p)[1]) > 1e-9) r_.fail(*c, "a human stands on the floor: position y must be 0");
        h.world_from_body.translation() = *p;
      }
      if (auto f = r_.quantity(*c, "facing", Quantity::Angle))
        h.world_from_body.linear() = Eigen::AngleAxisd(*f, Eigen::Vector3d::UnitY()).toRotationMatrix();
    }
    return h;
  }

  xml::Reader r_;
  std::string base_dir_;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes_;
};

}  // namespace

std::span<const ElementGrammar> scene_grammar() { return grammar(); }

Scene parse_scene(std::string_view xml, const std::string& file, const std::string& base_dir) {
  Scene scene = SceneParser(file, base_dir).parse(xml);
  fit_missing_parts(scene);
  validate_scene(scene);
  return scene;
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0}, "cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_scene(text.str(), path, dir.empty() ? "." : dir);
}

}  // namespace prehend
