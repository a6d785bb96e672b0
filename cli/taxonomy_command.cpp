// prehend taxonomy: the grasp types the program knows (assets/grasps/taxonomy.xml).

#include <cstdio>
#include <memory>

#include "commands.h"
#include "prehend/behaviors/grasp_types.h"

namespace prehend::cli {

Action add_taxonomy_command(CLI::App& app) {
  app.add_subcommand("taxonomy", "List the grasp taxonomy: class, opposition, virtual fingers, reference point");
  return [] {
    std::printf("%-26s %-15s %-10s %-5s %-22s %-10s %-5s %s\n", "type", "class", "shape", "opp.", "virtual fingers", "fingers",
                "palm", "reference point");
    for (const GraspType& t : grasp_taxonomy()) {
      std::string vf, fingers;
      // Appended piece by piece: GCC 12 warns (-Wrestrict, wrongly) on chains of +.
      for (const std::string& g : t.virtual_fingers) {
        if (!vf.empty()) vf += " / ";
        vf += g;
      }
      for (int f : t.active_fingers) {
        char n[4];
        std::snprintf(n, sizeof n, fingers.empty() ? "%d" : " %d", f);
        fingers += n;
      }
      std::string name = t.name;
      for (const std::string& a : t.aliases) {
        name += " (";
        name += a;
        name += ")";
      }
      std::printf("%-26s %-15s %-10s %-5s %-22s %-10s %-5s %s\n", name.c_str(), to_string(t.grasp_class), t.shape.c_str(),
                  t.opposition.c_str(), vf.c_str(), fingers.empty() ? "-" : fingers.c_str(), t.palm ? "yes" : "no",
                  t.reference_point.c_str());
    }
    return 0;
  };
}

}  // namespace prehend::cli
