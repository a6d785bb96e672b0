#include "prehend/behaviors/grasp_types.h"

#include "prehend/engine/error.h"

namespace prehend {
namespace {

const std::vector<GraspType>& types() {
  static const std::vector<GraspType> all = [] {
    std::vector<GraspType> t;
    GraspType wrap;
    wrap.name = "cylindrical";
    wrap.description = "medium wrap: palm on the part, fingers around it, thumb opposing (Cutkosky power grasp)";
    wrap.active_fingers = {1, 2, 3, 4, 5};
    wrap.palm = true;
    wrap.wide = {{{-20, -10, -10, -10}, {-20, 8, 0, 0}, {-20, 0, 0, 0}, {-20, 8, 0, 0}, {-20, 12, 0, 0}}};
    wrap.preshape = {{{-20, -10, 0, 0}, {-5, 4, 10, 7}, {-5, 0, 10, 7}, {-5, 4, 10, 7}, {-5, 6, 10, 7}}};
    wrap.closed = {{{50, 40, 40, 60}, {90, 0, 100, 67}, {90, 0, 100, 67}, {90, 0, 100, 67}, {90, 0, 100, 67}}};
    t.push_back(wrap);
    return t;
  }();
  return all;
}

}  // namespace

const GraspType& find_grasp_type(std::string_view name) {
  for (const GraspType& g : types())
    if (g.name == name) return g;
  std::string known;
  for (const GraspType& g : types()) known += (known.empty() ? "" : ", ") + g.name;
  throw InputError("unknown grasp type '" + std::string(name) + "' (known: " + known + ")");
}

std::vector<std::string> grasp_type_names() {
  std::vector<std::string> names;
  for (const GraspType& g : types()) names.push_back(g.name);
  return names;
}

}  // namespace prehend
