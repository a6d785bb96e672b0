// prehend posture: a grasp posture from point pairs (paper 002 §4), its
// outcome, contacts and grasp quality; optionally rendered.

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_support.h"
#include "prehend/plans/run.h"
#include "commands.h"
#include "outputs.h"
#include "prehend/behaviors/grasp_types.h"
#include "prehend/behaviors/posture_generation.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/engine/grasp_holding.h"
#include "prehend/engine/grasp_quality.h"
#include "prehend/engine/hand_sensors.h"
#include "prehend/engine/recording.h"
#include "prehend/plans/scene_file.h"

namespace prehend::cli {
namespace {

struct PostureOptions {
  std::string scene, object, human, hand = "right", type = "medium-wrap", palm_target, finger = "index", finger_target;
  std::string correct, out;
  bool no_perturbation = false, render = false;
};

int finger_of(const std::string& name, const char* option) {
  const int f = finger_number(name);
  if (f == 0) throw InputError(std::string(option) + ": unknown finger '" + name + "' (thumb, index, middle, ring, little or 1-5)");
  return f;
}

}  // namespace

Action add_posture_command(CLI::App& app) {
  auto o = std::make_shared<PostureOptions>();
  auto* c = app.add_subcommand("posture", "Grasp posture from a palm point and an active finger's point on a product (paper 002 §4)");
  c->add_option("--scene", o->scene, "Scene file")->required();
  c->add_option("--object", o->object, "The product")->required();
  c->add_option("--human", o->human, "Whose hand (default: the scene's first human)");
  c->add_option("--hand", o->hand, "right or left")->check(CLI::IsMember({"right", "left"}));
  c->add_option("--type", o->type, "Grasp type whose closing paths are the natural grasping motion")->default_str("medium-wrap");
  c->add_option("--palm-target", o->palm_target, "X,Y,Z: the product point the palm goes to (world)")->required();
  c->add_option("--finger", o->finger, "The active finger: index, middle, ring or little")->default_str("index");
  c->add_option("--finger-target", o->finger_target, "X,Y,Z: the product point the active finger's pad goes to")->required();
  c->add_option("--correct", o->correct, "FINGER:X,Y,Z: move that fingertip there by CCD afterwards (paper 002 §4.4)");
  c->add_flag("--no-perturbation", o->no_perturbation, "Skip the contact maximisation by joint perturbation (§4.5)");
  c->add_option("--out", o->out, "Folder for posture.json (and posture.png with --render)");
  c->add_flag("--render", o->render, "Also render the posture, seen from the hand camera");
  return [o] {
    const Scene scene = load_scene(o->scene);
    const SceneHuman* human = o->human.empty() ? (scene.humans.empty() ? nullptr : &scene.humans.front())
                                               : scene.find_human(o->human);
    if (!human) throw InputError(o->scene + ": no human " + (o->human.empty() ? "in the scene" : "'" + o->human + "'"));
    const SceneObject* product = scene.find_object(o->object);
    if (!product) throw InputError(o->scene + ": no object '" + o->object + "'");
    PointPairRequest req;
    req.object = o->object;
    req.side = o->hand == "left" ? 'l' : 'r';
    req.type = o->type;
    req.palm_target = parse_triple(o->palm_target, false, "--palm-target");
    req.active_finger = finger_of(o->finger, "--finger");
    req.active_target = parse_triple(o->finger_target, false, "--finger-target");
    req.maximise_contacts = !o->no_perturbation;
    if (!o->correct.empty()) {
      const auto colon = o->correct.find(':');
      if (colon == std::string::npos) throw InputError("--correct needs FINGER:X,Y,Z, got '" + o->correct + "'");
      req.correction = std::make_pair(finger_of(o->correct.substr(0, colon), "--correct"),
                                      parse_triple(o->correct.substr(colon + 1), false, "--correct"));
    }

    const Body body = make_body(human->measurements);
    BodyState state(body);
    state.world_from_body = human->world_from_body;
    forward_kinematics(body, state);
    CollisionWorld world(scene);
    const SensorId right = world.add_sensors(0, hand_sensor_layout(body, 'r'));
    const SensorId left = world.add_sensors(0, hand_sensor_layout(body, 'l'));
    const GeneratedPosture g = generate_grasp_posture(body, state, world, req.side == 'l' ? left : right, scene, req);

    // The hand's contacts as soft pads, each digit with its strength, as a run judges them.
    std::vector<WrenchContact> wrench;
    DigitLimits limits(body.measurements().hand_length);
    for (const SensorContact& s : g.contacts) {
      limits.add(req.side, world.sensor(s.sensor).finger, static_cast<int>(wrench.size()));
      wrench.push_back(pad_contact(world, s, *product));
    }
    const Eigen::Vector3d com = product->world_from_object * product->local_bounds().center();
    const GraspQuality q = evaluate_grasp(wrench, com, product->max_radius());
    const ObjectId product_id = world.object_id(o->object);
    const HoldingCheck holding = check_holding(wrench, limits.limits(), holding_load(world, product_id, *product));

    std::printf("%s: %s (%s)\n", o->object.c_str(), to_string(g.outcome), g.reason.c_str());
    std::printf("  %zu contacts, %s (epsilon %.4f, volume %.3g); %s\n", g.contacts.size(),
                q.force_closure ? "force closure" : "not force closure", q.epsilon, q.volume,
                describe_holding(holding, wrench.size(), o->object).c_str());
    if (!o->out.empty()) {
      nlohmann::ordered_json j;
      j["object"] = o->object;
      j["hand"] = o->hand;
      j["type"] = find_grasp_type(o->type).name;
      j["outcome"] = to_string(g.outcome);
      j["reason"] = g.reason;
      j["active_finger"] = req.active_finger;
      j["active_residual_m"] = rounded(g.active_residual);
      j["roll_deg"] = degrees(g.roll);
      j["contacts_before_perturbation"] = g.contacts_before_perturbation;
      nlohmann::ordered_json cs = nlohmann::ordered_json::array();
      for (const SensorContact& s : g.contacts)
        cs.push_back({{"sensor", world.sensor(s.sensor).name},
                      {"state", s.state == ContactState::Collide ? "collide" : "contact"},
                      {"point", {rounded(s.point.x()), rounded(s.point.y()), rounded(s.point.z())}},
                      {"normal", {rounded(s.normal.x()), rounded(s.normal.y()), rounded(s.normal.z())}},
                      {"depth_m", rounded(s.depth)}});
      j["contacts"] = cs;
      j["quality"] = {{"force_closure", q.force_closure}, {"epsilon", q.epsilon}, {"volume", q.volume}};
      j["holding"] = holding_json(holding);
      const std::filesystem::path dir(o->out);
      std::filesystem::create_directories(dir);
      write_file_atomically((dir / "posture.json").string(), j.dump(2) + "\n");
      if (o->render) {
        Recording rec;
        RecordedFrame frame;
        frame.q = g.q;
        frame.world_from_body = g.world_from_body;
        for (const SceneObject& obj : scene.objects) frame.objects.push_back(obj.world_from_object);
        frame.contacts = g.contacts;
        rec.frames.push_back(frame);
        RenderOptions r;
        r.frames = true;
        r.quiet = true;
        r.camera = "hand";
        r.sensors = true;
        const SkinnedMesh skin = make_body_mesh(body);
        render_run(scene, body, skin, rec, r, "hand", dir);
      }
      std::printf("  wrote %s\n", (dir / "posture.json").string().c_str());
    }
    return g.outcome == GeneratedPosture::Outcome::Success ? 0 : 1;
  };
}

}  // namespace prehend::cli
