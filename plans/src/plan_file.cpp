#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "prehend/behaviors/grasp_choice.h"
#include "prehend/behaviors/grasp_types.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/engine/draw_list.h"
#include "prehend/plans/plan.h"
#include "prehend/plans/scene_file.h"
#include "xml_reader.h"

namespace prehend {
namespace {

using tinyxml2::XMLElement;

constexpr const char* kReachDuration =
    "of the reach; auto: from the way (1.2 s, longer where an arm or trunk joint would turn faster than 250 deg/s)";

const std::vector<BehaviorSpec>& registry() {
  using K = ParamKind;
  const ParamSpec object{"object", K::Object, true, "", "the scene object to act on"};
  const ParamSpec part{"part", K::Part, false, "", "its graspable part (default: its first part)"};
  const ParamSpec hand{"hand", K::Hand, false, "auto",
                       "right, left, both or auto (the object's side for reach, grasp and take; else the hand used last)"};
  const ParamSpec type{"type", K::GraspType, false, "auto", "grasp type of the taxonomy (or an alias), or auto"};
  const ParamSpec task{"task", K::Task, false, "any", "any, power or precision: what the automatic choice should favour"};
  auto duration = [](const char* value, const char* what) {
    return ParamSpec{"duration", K::Duration, false, value, what};
  };
  static const std::vector<BehaviorSpec> r{
      {"take", "reach for the part, grasp it and lift it: \"take the glass on the table\"",
       {object, part, hand, type, task, {"height", K::Length, false, "10cm", "how high to lift it"},
        duration("auto", kReachDuration)}},
      {"reach", "move the hand to a grasp pose on the part, opening it wider than the part on the way",
       {object, part, hand, type, task, duration("auto", kReachDuration),
        {"approach", K::Length, false, "8cm", "distance of the pre-grasp pose along the approach"}}},
      {"grasp", "close the grasp type's fingers until they touch; then the object is held",
       {object, part, hand, type, task, duration("0.8s", "of a finger's whole closing path")}},
      {"posture", "grasp with a posture from point pairs (paper 002 §4): the palm on one point of the object, a finger's pad on another",
       {object, hand, {"type", K::GraspType, false, "medium-wrap", "grasp type whose closing paths are the natural grasping motion"},
        {"palm_target", K::Vector, true, "", "x y z in the world (lengths): where the palm goes"},
        {"finger", K::Finger, false, "index", "the active finger: index, middle, ring or little"},
        {"finger_target", K::Vector, true, "", "x y z in the world (lengths): where its pad goes"},
        duration("1.2s", "of the reach")}},
      {"lift", "raise the held object", {hand, {"height", K::Length, false, "10cm", "how high"}, duration("1s", "")}},
      {"move", "carry the held object by an offset",
       {hand, {"offset", K::Vector, true, "", "x y z in the world (lengths)"}, duration("1.5s", "")}},
      {"place", "lower the held object onto the support under it and let go", {hand, duration("1.2s", "of the descent")}},
      {"release", "open the hand and let go of the held object", {hand, duration("0.5s", "")}},
      {"retract", "bring the arm and hand back to the rest posture", {hand, duration("1.2s", "")}},
      {"wait", "do nothing for a while", {{"duration", K::Duration, true, "", "how long"}}},
  };
  return r;
}

const BehaviorSpec* find_spec(std::string_view element) {
  for (const BehaviorSpec& s : registry())
    if (s.element == element) return &s;
  return nullptr;
}

std::string known_elements() {
  std::string list = "sequence, parallel";
  for (const BehaviorSpec& s : registry()) list += ", " + s.element;
  return list;
}

class PlanParser {
 public:
  PlanParser(std::string file, std::string base_dir) : r_(std::move(file)), base_dir_(std::move(base_dir)) {}

  Plan parse(std::string_view text) {
    tinyxml2::XMLDocument doc;
    r_.parse(doc, text);
    const XMLElement* root = &r_.root(doc, "plan", kPlanFormatVersion);
    r_.check_attributes(*root, {"version", "name", "scene", "human", "time_limit", "camera", "grasp_config", "slip"});
    if (auto config = r_.text(*root, "grasp_config")) {
      // Thresholds of the automatic grasp choice (assets/grasps/grasp_choice.xml documents them).
      const std::filesystem::path path = std::filesystem::path(base_dir_) / *config;
      try {
        choice_config_ = GraspChoiceConfig::load(path.string());
      } catch (const InputError& error) {
        if (error.where().line > 0) throw;
        r_.fail(*root, "grasp_config '" + *config + "': " + error.problem());
      }
    }
    Plan plan;
    plan.file = r_.file();
    plan.name = r_.text(*root, "name").value_or("");
    plan.time_limit = r_.positive(*root, "time_limit", Quantity::Duration).value_or(60.0);
    if (auto camera = r_.text(*root, "camera")) {
      try {
        (void)parse_camera(*camera);
      } catch (const InputError&) {
        r_.fail(*root, "camera must be one of front, side, hand, follow; got '" + *camera + "'");
      }
      plan.camera = *camera;
    }
    if (auto slip = r_.text(*root, "slip")) {
      if (*slip != "fail" && *slip != "report")
        r_.fail(*root, "slip must be 'fail' (a grasp that cannot hold its object fails) or 'report' (it lifts and "
                       "the report says it would slip); got '" + *slip + "'");
      plan.grasps_must_hold = *slip == "fail";
    }
    const std::string scene_file = r_.required_text(*root, "scene");
    const std::string scene_path = (std::filesystem::path(base_dir_) / scene_file).lexically_normal().string();
    if (!std::filesystem::is_regular_file(scene_path)) r_.fail(*root, "scene file '" + scene_path + "' not found");
    plan.scene = load_scene(scene_path);  // its own errors name its own file and line
    scene_ = &plan.scene;
    if (auto h = r_.text(*root, "human")) {
      if (!plan.scene.find_human(*h)) r_.fail(*root, "no human '" + *h + "' in scene '" + scene_path + "'");
      plan.human = *h;
    } else {
      if (plan.scene.humans.empty()) r_.fail(*root, "scene '" + scene_path + "' has no human to carry out the plan");
      plan.human = plan.scene.humans.front().name;
    }
    human_ = plan.scene.find_human(plan.human);
    plan.root.kind = PlanNode::Kind::Sequence;
    plan.root.element = "plan";
    plan.root.label = "plan";
    plan.root.where = r_.at(*root);
    children(*root, plan.root);
    if (plan.root.children.empty()) r_.fail(*root, "the plan has no behaviours");
    return plan;
  }

 private:
  void children(const XMLElement& e, PlanNode& parent) {
    for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) parent.children.push_back(node(*c));
  }

  PlanNode node(const XMLElement& e) {
    PlanNode n;
    n.where = r_.at(e);
    n.element = e.Name();
    if (n.element == "sequence" || n.element == "parallel") {
      r_.check_attributes(e, {"start"});
      n.kind = n.element == "sequence" ? PlanNode::Kind::Sequence : PlanNode::Kind::Parallel;
      n.label = n.element;
      n.start_delay = start(e);
      children(e, n);
      if (n.children.empty()) r_.fail(e, "<" + n.element + "> is empty");
      return n;
    }
    const BehaviorSpec* spec = find_spec(n.element);
    if (!spec) r_.fail(e, "unknown element <" + n.element + "> (allowed: " + known_elements() + ")");
    if (e.FirstChildElement()) r_.fail(*e.FirstChildElement(), "<" + n.element + "> takes no child elements");
    n.kind = PlanNode::Kind::Behavior;
    std::vector<std::string_view> allowed{"start"};
    for (const ParamSpec& p : spec->params) allowed.push_back(p.name);
    r_.check_attributes(e, allowed);
    n.start_delay = start(e);
    for (const ParamSpec& p : spec->params) n.params[p.name] = value(e, p);
    meaning(e, n);
    n.label = n.element + (n.params.count("object") ? "[" + n.params.at("object").text + "]" : "");
    if (n.element == "take") expand_take(n);
    split_hands(n);
    return n;
  }

  double start(const XMLElement& e) const {
    const auto v = r_.quantity(e, "start", Quantity::Duration);
    if (v && *v < 0.0) r_.fail(e, "attribute 'start' must not be negative");
    return v.value_or(0.0);
  }

  ParamValue value(const XMLElement& e, const ParamSpec& p) const {
    ParamValue v;
    const auto text = r_.text(e, p.name.c_str());
    if (!text && p.required) r_.fail(e, "<" + std::string(e.Name()) + "> needs the attribute '" + p.name + "'");
    v.text = text.value_or(p.default_value);
    if (v.text.empty() && !p.required && p.default_value.empty()) return v;
    std::string problem;
    switch (p.kind) {
      case ParamKind::Length:
      case ParamKind::Duration: {
        if (p.kind == ParamKind::Duration && p.default_value == "auto" && v.text == "auto") break;  // number 0: auto
        const Quantity q = p.kind == ParamKind::Length ? Quantity::Length : Quantity::Duration;
        const auto x = parse_quantity(v.text, q, &problem);
        if (!x) r_.fail(e, "attribute '" + p.name + "': " + problem);
        if (p.kind == ParamKind::Duration && !(*x > 0.0))
          r_.fail(e, "attribute '" + p.name + "' must be a positive duration, got '" + v.text + "'");
        v.number = *x;
        break;
      }
      case ParamKind::Vector: {
        std::istringstream in(v.text);
        std::vector<std::string> parts;
        for (std::string s; in >> s;) parts.push_back(s);
        if (parts.size() != 3) r_.fail(e, "attribute '" + p.name + "' needs three lengths, got '" + v.text + "'");
        for (int i = 0; i < 3; ++i) {
          const auto x = parse_quantity(parts[i], Quantity::Length, &problem);
          if (!x) r_.fail(e, "attribute '" + p.name + "': " + problem);
          v.vector[i] = *x;
        }
        break;
      }
      default: break;
    }
    return v;
  }

  // The semantic checks: names that must exist, choices that must be known.
  void meaning(const XMLElement& e, PlanNode& n) {
    const SceneObject* object = nullptr;
    if (n.params.count("object")) {
      const std::string& name = n.params.at("object").text;
      object = scene_->find_object(name);
      if (!object) {
        std::string list;
        for (const SceneObject& o : scene_->objects) list += (list.empty() ? "" : ", ") + o.name;
        r_.fail(e, "no object '" + name + "' in the scene (objects: " + list + ")");
      }
    }
    if (n.params.count("part") && object) {
      ParamValue& part = n.params.at("part");
      if (part.text.empty()) {
        part.text = object->parts.front().name;
      } else if (!object->find_part(part.text)) {
        std::string list;
        for (const GraspPart& p : object->parts) list += (list.empty() ? "" : ", ") + p.name;
        r_.fail(e, "object '" + object->name + "' has no part '" + part.text + "' (parts: " + list + ")");
      }
    }
    // The automatic grasp choice (paper 001 §4.2), when the type or the hand
    // is left to it: both follow from the part, the mass and this hand.
    std::optional<GraspChoice> choice;
    if (n.params.count("finger")) {
      const std::string& f = n.params.at("finger").text;
      if (f != "index" && f != "middle" && f != "ring" && f != "little")
        r_.fail(e, "attribute 'finger' must be index, middle, ring or little, got '" + f + "'");
    }
    if (n.params.count("task")) {
      const std::string& task = n.params.at("task").text;
      if (task != "any" && task != "power" && task != "precision")
        r_.fail(e, "attribute 'task' must be any, power or precision, got '" + task + "'");
    }
    const bool auto_type = n.params.count("type") && n.params.at("type").text == "auto";
    const bool auto_hand = n.params.count("hand") && n.params.at("hand").text == "auto";
    if (object && (auto_type || auto_hand) && n.params.count("part")) {
      const GraspPart* part = object->find_part(n.params.at("part").text);
      const std::string task = n.params.count("task") ? n.params.at("task").text : "any";
      const Measurements m = resolve_measurements(human_->measurements);
      if (part)
        choice = choose_grasp(*object, *part, HandSize{m.hand_length, m.hand_breadth},
                              task == "power" ? GraspTask::Power : task == "precision" ? GraspTask::Precision : GraspTask::Any,
                              choice_config_);
    }
    if (n.params.count("hand")) {
      ParamValue& hand = n.params.at("hand");
      if (hand.text != "right" && hand.text != "left" && hand.text != "auto" && hand.text != "both")
        r_.fail(e, "attribute 'hand' must be right, left, both or auto, got '" + hand.text + "'");
      if (hand.text == "both" && n.element == "place")
        r_.fail(e, "<place> with both hands is not supported yet: release, or place with one hand");
      if (hand.text == "auto") {
        // Two hands only when the type is the choice's too: a type the plan
        // names is for one hand.
        if (choice && choice->two_hands && auto_type) {
          hand.text = "both";
          n.note = "auto: both hands (" + choice->reason + ")";
        } else if (object) {
          // The object's side of the body (+X is the body's left), when it
          // is clearly there and nearer that shoulder (paper 001 §4.1: the
          // right hand by default).
          const Eigen::Vector3d local =
              human_->world_from_body.inverse() * (object->world_from_object * object->parts.front().object_from_part).translation();
          hand.text = local.x() > 0.15 ? "left" : "right";
          char buf[160];
          std::snprintf(buf, sizeof buf, "auto: %s hand ('%s' is %.2f m to the body's %s)", hand.text.c_str(),
                        object->name.c_str(), std::abs(local.x()), local.x() > 0 ? "left" : "right");
          n.note = buf;
        } else {
          hand.text = last_hand_;
        }
      }
      last_hand_ = hand.text;
    }
    if (n.params.count("type")) {
      ParamValue& type = n.params.at("type");
      if (type.text == "auto") {
        if (!choice) r_.fail(e, "type=\"auto\" needs an object with a part to choose from");
        type.text = choice->type;
        if (!(auto_hand && choice->two_hands))  // said once: "auto: both hands (...)" has the reason
          n.note += std::string(n.note.empty() ? "" : "; ") + "auto: " + choice->reason;
      }
      try {
        type.text = find_grasp_type(type.text).name;  // an alias ("cylindrical") becomes the taxonomy's name
      } catch (const InputError& error) {
        r_.fail(e, error.problem());
      }
    }
  }

  // hand="both": the behaviour twice, right and left, in parallel (a
  // two-handed grasp: each hand presses on its side of the part).
  static void split_hands(PlanNode& n) {
    if (n.kind != PlanNode::Kind::Behavior) {
      for (PlanNode& c : n.children) split_hands(c);
      return;
    }
    if (!n.params.count("hand") || n.param("hand").text != "both") return;
    PlanNode right = n, left = n;
    right.params["hand"].text = "right";
    left.params["hand"].text = "left";
    right.label = "right";
    left.label = "left";
    left.note.clear();
    if (n.element == "grasp" || n.element == "reach") right.params["bimanual"] = left.params["bimanual"] = ParamValue{"true", 1.0, {}};
    n.kind = PlanNode::Kind::Parallel;
    n.children = {right, left};
  }

  // take = reach -> grasp -> lift, with the same object, part, hand and type.
  static void expand_take(PlanNode& n) {
    n.kind = PlanNode::Kind::Sequence;
    auto step = [&](const char* element, std::vector<std::pair<std::string, ParamValue>> params) {
      PlanNode c;
      c.kind = PlanNode::Kind::Behavior;
      c.element = element;
      c.label = element;
      c.where = n.where;
      for (auto& [k, v] : params) c.params[k] = v;
      return c;
    };
    const BehaviorSpec& reach = *find_spec("reach");
    PlanNode r = step("reach", {{"object", n.param("object")}, {"part", n.param("part")}, {"hand", n.param("hand")},
                                {"type", n.param("type")}, {"duration", n.param("duration")}});
    for (const ParamSpec& p : reach.params)
      if (!r.params.count(p.name)) r.params[p.name] = ParamValue{p.default_value, parse_quantity(p.default_value, Quantity::Length).value_or(0), {}};
    PlanNode g = step("grasp", {{"object", n.param("object")}, {"part", n.param("part")}, {"hand", n.param("hand")},
                                {"type", n.param("type")}, {"duration", ParamValue{"0.8s", 0.8, {}}}});
    PlanNode l = step("lift", {{"hand", n.param("hand")}, {"height", n.param("height")}, {"duration", ParamValue{"1s", 1.0, {}}}});
    r.params["to_hold"] = ParamValue{"true", 1.0, {}};  // internal: a take holds what it reaches for
    r.note = n.note;  // the take's automatic choices, reported with its first step
    n.children = {r, g, l};
  }

  xml::Reader r_;
  std::string base_dir_;
  const Scene* scene_ = nullptr;
  const SceneHuman* human_ = nullptr;
  std::string last_hand_ = "right";
  GraspChoiceConfig choice_config_;
};

const char* xsd_type(ParamKind k) {
  switch (k) {
    case ParamKind::Length:
    case ParamKind::Duration: return "quantity";  // "auto" where that is the default: see plan_schema
    case ParamKind::Vector: return "vector";
    case ParamKind::Hand: return "hand";
    case ParamKind::Task: return "task";
    case ParamKind::Finger: return "finger";
    default: return "xs:string";
  }
}

}  // namespace

std::span<const BehaviorSpec> behavior_registry() { return registry(); }

Plan parse_plan(std::string_view xml, const std::string& file, const std::string& base_dir) {
  return PlanParser(file, base_dir).parse(xml);
}

Plan load_plan(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0}, "cannot open the plan file");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_plan(text.str(), path, dir.empty() ? "." : dir);
}

std::string plan_schema() {
  std::string x;
  x += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<!-- Prehend plans, format version 1. Generated by `prehend schema plan` from the\n"
       "     behaviour registry (plans/src/plan_file.cpp); do not edit by hand. -->\n";
  x += "<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\" elementFormDefault=\"qualified\">\n";
  x += "  <xs:simpleType name=\"quantity\">\n    <xs:restriction base=\"xs:string\">\n"
       "      <xs:pattern value=\"\\s*[-+]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][-+]?[0-9]+)?\\s*(m|cm|mm|s|ms)?\\s*\"/>\n"
       "    </xs:restriction>\n  </xs:simpleType>\n";
  x += "  <xs:simpleType name=\"quantity_or_auto\">\n    <xs:union memberTypes=\"quantity\">\n"
       "      <xs:simpleType><xs:restriction base=\"xs:string\"><xs:enumeration value=\"auto\"/></xs:restriction></xs:simpleType>\n"
       "    </xs:union>\n  </xs:simpleType>\n";
  x += "  <xs:simpleType name=\"vector\">\n    <xs:restriction base=\"xs:string\">\n"
       "      <xs:pattern value=\"\\s*\\S+\\s+\\S+\\s+\\S+\\s*\"/>\n    </xs:restriction>\n  </xs:simpleType>\n";
  x += "  <xs:simpleType name=\"hand\">\n    <xs:restriction base=\"xs:string\">\n"
       "      <xs:enumeration value=\"right\"/>\n      <xs:enumeration value=\"left\"/>\n"
       "      <xs:enumeration value=\"both\"/>\n      <xs:enumeration value=\"auto\"/>\n    </xs:restriction>\n  </xs:simpleType>\n";
  x += "  <xs:simpleType name=\"finger\">\n    <xs:restriction base=\"xs:string\">\n"
       "      <xs:enumeration value=\"index\"/>\n      <xs:enumeration value=\"middle\"/>\n"
       "      <xs:enumeration value=\"ring\"/>\n      <xs:enumeration value=\"little\"/>\n    </xs:restriction>\n  </xs:simpleType>\n";
  x += "  <xs:simpleType name=\"task\">\n    <xs:restriction base=\"xs:string\">\n"
       "      <xs:enumeration value=\"any\"/>\n      <xs:enumeration value=\"power\"/>\n"
       "      <xs:enumeration value=\"precision\"/>\n    </xs:restriction>\n  </xs:simpleType>\n";
  x += "  <xs:group name=\"node\">\n    <xs:choice>\n";
  x += "      <xs:element name=\"sequence\" type=\"container\"/>\n      <xs:element name=\"parallel\" type=\"container\"/>\n";
  for (const BehaviorSpec& s : registry()) x += "      <xs:element name=\"" + s.element + "\" type=\"" + s.element + "\"/>\n";
  x += "    </xs:choice>\n  </xs:group>\n";
  x += "  <xs:complexType name=\"container\">\n    <xs:group ref=\"node\" minOccurs=\"1\" maxOccurs=\"unbounded\"/>\n"
       "    <xs:attribute name=\"start\" type=\"quantity\"/>\n  </xs:complexType>\n";
  for (const BehaviorSpec& s : registry()) {
    x += "  <xs:complexType name=\"" + s.element + "\">\n";
    x += "    <xs:annotation><xs:documentation>" + s.description + "</xs:documentation></xs:annotation>\n";
    x += "    <xs:attribute name=\"start\" type=\"quantity\"/>\n";
    for (const ParamSpec& p : s.params) {
      const bool or_auto = p.kind == ParamKind::Duration && p.default_value == "auto";
      x += "    <xs:attribute name=\"" + p.name + "\" type=\"" + (or_auto ? "quantity_or_auto" : xsd_type(p.kind)) + "\"" +
           (p.required ? " use=\"required\"" : "") + "/>\n";
    }
    x += "  </xs:complexType>\n";
  }
  x += "  <xs:element name=\"plan\">\n    <xs:complexType>\n"
       "      <xs:group ref=\"node\" minOccurs=\"1\" maxOccurs=\"unbounded\"/>\n"
       "      <xs:attribute name=\"version\" type=\"xs:string\" use=\"required\" fixed=\"1\"/>\n"
       "      <xs:attribute name=\"name\" type=\"xs:string\"/>\n"
       "      <xs:attribute name=\"scene\" type=\"xs:string\" use=\"required\"/>\n"
       "      <xs:attribute name=\"human\" type=\"xs:string\"/>\n"
       "      <xs:attribute name=\"time_limit\" type=\"quantity\"/>\n"
       "      <xs:attribute name=\"camera\" type=\"camera\"/>\n"
       "      <xs:attribute name=\"grasp_config\" type=\"xs:string\"/>\n"
       "      <xs:attribute name=\"slip\">\n        <xs:simpleType><xs:restriction base=\"xs:string\">"
       "<xs:enumeration value=\"fail\"/><xs:enumeration value=\"report\"/></xs:restriction></xs:simpleType>\n"
       "      </xs:attribute>\n"
       "    </xs:complexType>\n  </xs:element>\n"
       "  <xs:simpleType name=\"camera\">\n    <xs:restriction base=\"xs:string\">\n";
  for (const std::string& c : camera_names()) x += "      <xs:enumeration value=\"" + c + "\"/>\n";
  x += "    </xs:restriction>\n  </xs:simpleType>\n</xs:schema>\n";
  return x;
}

}  // namespace prehend
