// prehend analyze RECORDING.csv --scene S --object O [--calibration C] --out DIR:
// grasp analysis of a data-glove recording (paper 000 §4, docs/glove-analysis.md).
// Writes DIR/analysis.json (features per level, the class, its confidence
// and the rule that decided) and DIR/grasp.xml (a plan snippet), each file
// complete or absent; bad input exits 2 naming the file and line, before
// anything is written.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.h"
#include "prehend/analysis/glove.h"
#include "prehend/analysis/grasp_analysis.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/engine/recording.h"
#include "prehend/plans/scene_file.h"
#include "prehend/plans/units.h"

namespace prehend::cli {
namespace {

struct AnalyzeOptions {
  std::string recording, scene, object, calibration, out, hand_length;
};

// Without a calibration file the recording holds angles in degrees already.
GloveCalibration identity_calibration() {
  GloveCalibration c;
  c.gain.fill(1.0);
  c.offset.fill(0.0);
  return c;
}

int analyze(const AnalyzeOptions& o) {
  const GloveCalibration calibration = o.calibration.empty() ? identity_calibration() : load_glove_calibration(o.calibration);
  GloveRecording recording = load_glove_recording(o.recording, calibration);
  if (!o.hand_length.empty()) {
    recording.hand_length = parse_length(o.hand_length);
    if (recording.hand_length < kHandLengthRange.min || recording.hand_length > kHandLengthRange.max)
      throw InputError(SourceLocation{"--hand-length", 0}, "a hand length must lie within 0.12 .. 0.26 m");
  }
  const Scene scene = load_scene(o.scene);
  const GraspAnalysis a = analyze_glove_recording(recording, calibration, scene, o.object);
  // Both texts first, then the files: neither is written when making one fails.
  // No snippet for a grasp no rule matched: type="unknown" is no plan.
  const std::string json = analysis_json(a);
  const bool known = a.grasp_type != "unknown";
  const std::string snippet = known ? grasp_snippet_xml(a) : std::string();
  std::filesystem::create_directories(o.out);
  write_file_atomically((std::filesystem::path(o.out) / "analysis.json").string(), json);
  if (known) write_file_atomically((std::filesystem::path(o.out) / "grasp.xml").string(), snippet);
  std::printf("%s: %s grasp of '%s' part '%s' (%s, %s; confidence %.2f)\n", o.recording.c_str(), a.grasp_type.c_str(),
              a.object.c_str(), a.part.c_str(), a.grasp_class.c_str(), a.prehensile ? "prehensile" : "non-prehensile",
              a.confidence);
  std::printf("  held %.2f-%.2f s (lines %d-%d); rule: %s\n", a.held_from, a.held_to, a.held_first_line, a.held_last_line,
              a.rule.c_str());
  return a.grasp_type == "unknown" ? 1 : 0;
}

}  // namespace

Action add_analyze_command(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = app.add_subcommand("analyze", "Classify a data-glove grasp recording (docs/glove-analysis.md)");
  cmd->add_option("RECORDING", o->recording, "Glove recording (CSV)")->required();
  cmd->add_option("--scene", o->scene, "Scene file the grasp was performed in")->required();
  cmd->add_option("--object", o->object, "The grasped object")->required();
  cmd->add_option("--calibration", o->calibration, "Glove calibration (CSV: sensor,gain,offset); without it the values are degrees");
  cmd->add_option("--hand-length", o->hand_length, "The performer's hand length (else the recording's, else 0.189 m)");
  cmd->add_option("--out", o->out, "Output folder")->required();
  return [o] { return analyze(*o); };
}

}  // namespace prehend::cli
