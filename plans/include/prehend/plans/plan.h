#pragma once
// Plans (docs/plan-language.md, schema plans/schema/plan.xsd): XML that
// composes behaviours in <sequence> and <parallel> and gives them their
// parameters. One registry of behaviour types drives the parser, the schema
// and the documentation. Every node keeps its file and line, so even a
// run-time failure can say "take_glass.xml:7: reach: cannot reach".

#include <Eigen/Core>

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "prehend/engine/scene.h"

namespace prehend {

inline constexpr int kPlanFormatVersion = 1;

enum class ParamKind { Object, Part, Hand, GraspType, Task, Finger, Length, Duration, Vector };

struct ParamSpec {
  std::string name;
  ParamKind kind;
  bool required = false;
  std::string default_value;  ///< as it would be written in a plan; empty: none
  std::string description;
};

struct BehaviorSpec {
  std::string element;  ///< XML element, e.g. "reach"
  std::string description;
  std::vector<ParamSpec> params;  ///< besides the common "start"
};

/// Every behaviour a plan can name.
std::span<const BehaviorSpec> behavior_registry();

/// A parameter's value after parsing (text as written, with the SI number or
/// vector where the kind has one).
struct ParamValue {
  std::string text;
  double number = 0.0;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();
};

struct PlanNode {
  enum class Kind { Sequence, Parallel, Behavior };
  Kind kind = Kind::Sequence;
  std::string element;                       ///< "sequence", "parallel", or a behaviour
  std::string label;                         ///< for paths: "take[glass]"
  std::map<std::string, ParamValue> params;  ///< every parameter, defaults filled
  double start_delay = 0.0;                  ///< s after the node may start
  std::string note;                          ///< why an automatic choice was made ("auto: right hand ...")
  SourceLocation where;
  std::vector<PlanNode> children;

  const ParamValue& param(const std::string& name) const { return params.at(name); }
};

struct Plan {
  std::string file;
  std::string name;
  Scene scene;
  std::string human;        ///< the scene's human who carries the plan out
  double time_limit = 60.0;  ///< s
  double dt = 1.0 / 120.0;   ///< s
  std::string camera;        ///< the plan's choice of camera for rendering (draw_list.h camera_names()); empty: front
  /// slip="fail" (the default): a grasp whose contacts cannot hold its
  /// object up fails; slip="report": it lifts it, and the report says it
  /// would slip (an animation wanted all the same).
  bool grasps_must_hold = true;
  PlanNode root;             ///< a sequence holding the plan's top-level nodes
};

/// Reads and checks a plan and its scene: structure (known elements and
/// attributes, required parameters, values), then meaning (the objects,
/// parts and human exist, hands and grasp types are known, durations
/// positive). Throws InputError "file:line: problem".
Plan load_plan(const std::string& path);
Plan parse_plan(std::string_view xml, const std::string& file, const std::string& base_dir);

/// The XML schema of the plan language, generated from the registry.
std::string plan_schema();

}  // namespace prehend
