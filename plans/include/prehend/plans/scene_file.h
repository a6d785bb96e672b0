#pragma once
// Scene files (docs/scene-format.md, schema plans/schema/scene.xsd): XML with
// objects, their shapes and graspable parts, and the virtual humans.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "prehend/engine/scene.h"

namespace prehend {

inline constexpr int kSceneFormatVersion = 1;

/// Reads, checks and completes a scene: meshes are loaded (relative to the
/// file), parts fitted where none is annotated, and everything validated.
/// Throws InputError with "file:line: problem".
Scene load_scene(const std::string& path);

/// The same from XML text; `file` names it in messages and mesh paths are
/// relative to `base_dir`.
Scene parse_scene(std::string_view xml, const std::string& file, const std::string& base_dir);

/// The elements and attributes the parser accepts (checked against the XSD in
/// the tests, so the two cannot drift apart).
struct ElementGrammar {
  std::string_view element;
  std::vector<std::string_view> attributes;
  std::vector<std::string_view> required;
};
std::span<const ElementGrammar> scene_grammar();

}  // namespace prehend
