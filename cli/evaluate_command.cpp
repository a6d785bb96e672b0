// prehend evaluate CONTACTS.json: force closure, epsilon and volume of a set
// of contacts, in the L1 or the L-infinity wrench space, and, given the
// object's mass, whether they hold it (docs/grasp-quality.md).

#include <cmath>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <utility>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "prehend/plans/run.h"
#include "commands.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/engine/error.h"
#include "prehend/engine/grasp_holding.h"
#include "prehend/engine/grasp_quality.h"

namespace prehend::cli {
namespace {

using nlohmann::json;

Eigen::Vector3d vec3(const json& j, const std::string& what, const std::string& file) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throw InputError(SourceLocation{file, 0}, what + " must be an array of three numbers");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// Fields of the contacts file: absent, the fallback; of the wrong type or
// out of range, an InputError naming the field (never a JSON type error).
double number_field(const json& object, const char* key, double fallback, const std::string& where,
                    const std::string& file) {
  if (!object.contains(key)) return fallback;
  const json& v = object[key];
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw InputError(SourceLocation{file, 0}, where + key + " must be a number");
  return v.get<double>();
}

/// A friction pyramid of more sides than this is a cone to 0.1 %.
constexpr long long kMostEdges = 64;

int edges_field(const json& object, int fallback, const std::string& where, const std::string& file) {
  if (!object.contains("edges")) return fallback;
  const json& v = object["edges"];
  if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > kMostEdges)
    throw InputError(SourceLocation{file, 0}, where + "edges must be a whole number from 1 to " + std::to_string(kMostEdges));
  return static_cast<int>(v.get<long long>());
}

std::string text_field(const json& object, const char* key, const std::string& fallback, const std::string& where,
                       const std::string& file) {
  if (!object.contains(key)) return fallback;
  const json& v = object[key];
  if (!v.is_string()) throw InputError(SourceLocation{file, 0}, where + key + " must be a string");
  return v.get<std::string>();
}

int evaluate(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(SourceLocation{file, 0}, "cannot open the contacts file");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(SourceLocation{file, 0}, std::string("malformed JSON: ") + e.what());
  }
  if (!doc.is_object()) throw InputError(SourceLocation{file, 0}, "expected a JSON object");
  const Eigen::Vector3d com = doc.contains("com") ? vec3(doc["com"], "'com'", file) : Eigen::Vector3d::Zero();
  const double mu = number_field(doc, "mu", 1.0, "", file);
  const int edges = edges_field(doc, 8, "", file);
  GraspQualityOptions options;
  const std::string gws = text_field(doc, "gws", "L1", "", file);
  if (gws == "Linf") {
    options.space = WrenchSpace::LInf;
  } else if (gws != "L1") {
    throw InputError(SourceLocation{file, 0}, "gws must be \"L1\" or \"Linf\", got '" + gws + "'");
  }
  // The L-infinity volume needs the whole Minkowski sum, within reach for
  // about 4 frictional contacts: asked for, not assumed.
  options.volume = options.space == WrenchSpace::L1;
  if (doc.contains("volume")) {
    if (!doc["volume"].is_boolean()) throw InputError(SourceLocation{file, 0}, "'volume' must be true or false");
    options.volume = doc["volume"].get<bool>();
  }
  if (!doc.contains("contacts") || !doc["contacts"].is_array())
    throw InputError(SourceLocation{file, 0}, "'contacts' must be an array");
  // With "mass" (kg): the holding check, each contact on a "digit" (0 the
  // palm, 1 the thumb ... 5 the little finger) of a "hand" ("right", the
  // default, or "left"), whose strength follows "hand_length" (m).
  const bool holding = doc.contains("mass");
  auto number = [&](const char* key, double fallback, bool positive) {
    if (!doc.contains(key)) return fallback;
    const json& v = doc[key];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || (positive ? !(v.get<double>() > 0.0) : v.get<double>() < 0.0))
      throw InputError(SourceLocation{file, 0}, std::string("'") + key + "' must be a " + (positive ? "positive" : "non-negative") +
                                                  " number");
    return v.get<double>();
  };
  HoldingLoad load;
  load.centre_of_mass = com;
  load.mass = number("mass", 0.0, true);
  load.disturbance = number("disturbance", load.disturbance, false);
  const double hand_length = number("hand_length", kReferenceHandLength, true);
  std::vector<WrenchContact> contacts;
  std::map<std::pair<std::string, int>, std::size_t> limit_of;
  std::vector<ForceLimit> limits;
  const GripStrength strength = grip_strength(hand_length);
  int k = 0;
  for (const json& c : doc["contacts"]) {
    const std::string at = "contacts[" + std::to_string(k++) + "]";
    if (!c.is_object() || !c.contains("position") || !c.contains("normal"))
      throw InputError(SourceLocation{file, 0}, at + " needs 'position' and 'normal'");
    WrenchContact w{vec3(c["position"], at + ".position", file), vec3(c["normal"], at + ".normal", file),
                    number_field(c, "mu", mu, at + ".", file), edges_field(c, edges, at + ".", file)};
    if (!(w.normal.norm() > 1e-12)) throw InputError(SourceLocation{file, 0}, at + ".normal is zero");
    if (w.mu < 0 || w.edges < 1) throw InputError(SourceLocation{file, 0}, at + ": mu must be >= 0 and edges >= 1");
    // "model": "hard" (a point with friction, the default) or "soft" (a pad
    // that also resists twisting: "contact_radius", m, of its patch).
    const json model = c.value("model", json("hard"));
    if (!model.is_string() || (model != "hard" && model != "soft"))
      throw InputError(SourceLocation{file, 0}, at + ".model must be \"hard\" or \"soft\"");
    if (model == "soft") {
      const json radius = c.value("contact_radius", json());
      if (!radius.is_number() || !(radius.get<double>() > 0.0) || !std::isfinite(radius.get<double>()))
        throw InputError(SourceLocation{file, 0}, at + ": a soft contact needs a positive 'contact_radius' (m)");
      w.torsion = soft_finger_torsion(w.mu, radius.get<double>());
    }
    w.normal.normalize();
    if (holding) {
      const json digit = c.value("digit", json());
      if (!digit.is_number_integer() || digit.get<long long>() < 0 || digit.get<long long>() > 5)
        throw InputError(SourceLocation{file, 0}, at + ": with a 'mass', each contact needs a 'digit' from 0 (the palm) to 5");
      const json hand = c.value("hand", json("right"));
      if (!hand.is_string() || (hand != "right" && hand != "left"))
        throw InputError(SourceLocation{file, 0}, at + ".hand must be \"right\" or \"left\"");
      const auto [it, added] = limit_of.try_emplace({hand.get<std::string>(), digit.get<int>()}, limits.size());
      if (added) limits.push_back({{}, digit.get<int>() == 0 ? strength.palm : strength.digit});
      limits[it->second].contacts.push_back(static_cast<int>(contacts.size()));
    }
    contacts.push_back(w);
  }
  // Torque scale: a value, the largest distance of given vertices, or of the contacts, from the centre of mass.
  double scale = 1.0;
  if (doc.contains("torque_scale")) {
    const json& t = doc["torque_scale"];
    if (!t.is_object()) throw InputError(SourceLocation{file, 0}, "torque_scale must be an object with a 'mode'");
    const std::string mode = text_field(t, "mode", "value", "torque_scale.", file);
    if (mode == "value") {
      scale = number_field(t, "value", 1.0, "torque_scale.", file);
    } else if (mode == "vertices") {
      scale = 0.0;
      const json vertices = t.contains("vertices") ? t["vertices"] : json::array();
      if (!vertices.is_array()) throw InputError(SourceLocation{file, 0}, "torque_scale.vertices must be an array");
      for (const json& v : vertices) scale = std::max(scale, (vec3(v, "a vertex", file) - com).norm());
    } else if (mode == "max_contact_distance") {
      scale = 0.0;
      for (const WrenchContact& c : contacts) scale = std::max(scale, (c.position - com).norm());
    } else {
      throw InputError(SourceLocation{file, 0}, "torque_scale mode must be value, vertices or max_contact_distance, got '" + mode + "'");
    }
    if (!(scale > 0.0)) throw InputError(SourceLocation{file, 0}, "the torque scale must be positive");
  }
  GraspQuality q;
  try {
    q = evaluate_grasp(contacts, com, scale, options);
  } catch (const InputError& e) {  // an L-infinity volume out of reach: say which file, and what to do
    throw InputError(SourceLocation{file, 0}, e.problem() + " (\"volume\": false asks for epsilon alone)");
  }
  nlohmann::ordered_json out{{"force_closure", q.force_closure}, {"epsilon", q.epsilon}, {"volume", nullptr}};
  if (options.volume) out["volume"] = q.volume;
  if (holding) {
    const HoldingCheck h = check_holding(contacts, limits, load);
    out["holding"] = holding_json(h);
    out["holding_summary"] = describe_holding(h, contacts.size(), "the object");
  }
  std::cout << out.dump() << "\n";
  return 0;
}

}  // namespace

Action add_evaluate_command(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("evaluate", "Force closure, epsilon and volume of a set of contacts (JSON)");
  cmd->add_option("CONTACTS", *file, "Contacts file (JSON)")->required();
  return [file] { return evaluate(*file); };
}

}  // namespace prehend::cli
