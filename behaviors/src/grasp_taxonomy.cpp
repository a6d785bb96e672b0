// Reading the grasp taxonomy file (assets/grasps/taxonomy.xml, documented in
// its header comment). Every problem names the file and the line.

#include <tinyxml2.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "prehend/behaviors/grasp_types.h"

namespace prehend {

extern const char* const kBuiltInTaxonomy;  // generated from assets/grasps/taxonomy.xml

const char* to_string(GraspClass c) {
  switch (c) {
    case GraspClass::Power: return "power";
    case GraspClass::Precision: return "precision";
    case GraspClass::NonPrehensile: return "non-prehensile";
  }
  return "?";
}

namespace {

class TaxonomyReader {
 public:
  explicit TaxonomyReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const tinyxml2::XMLElement* e, const std::string& problem) const {
    throw InputError(SourceLocation{file_, e ? e->GetLineNum() : 0}, problem);
  }

  std::string text(const tinyxml2::XMLElement* e, const char* name, bool required = true) const {
    const char* v = e->Attribute(name);
    if (!v && required) fail(e, std::string("<") + e->Name() + "> needs attribute '" + name + "'");
    return v ? v : "";
  }

  bool flag(const tinyxml2::XMLElement* e, const char* name) const {
    const std::string v = text(e, name);
    if (v == "true") return true;
    if (v == "false") return false;
    fail(e, std::string("attribute '") + name + "' must be true or false, got '" + v + "'");
  }

  std::vector<double> numbers(const tinyxml2::XMLElement* e, const char* name, std::size_t count) const {
    std::istringstream in(text(e, name));
    std::vector<double> out;
    std::string word;
    while (in >> word) {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0')
        fail(e, std::string("attribute '") + name + "': '" + word + "' is not a number");
      out.push_back(v);
    }
    if (count && out.size() != count)
      fail(e, std::string("attribute '") + name + "' needs " + std::to_string(count) + " angles (deg), got " +
                  std::to_string(out.size()));
    return out;
  }

  double length(const tinyxml2::XMLElement* e, const char* name, double fallback) const {
    const char* v = e->Attribute(name);
    if (!v) return fallback;
    char* end = nullptr;
    const double x = std::strtod(v, &end);
    const std::string unit = end ? end : "";
    if (end == v || (unit != "mm" && unit != "m"))
      fail(e, std::string("attribute '") + name + "' must be a length in mm or m, got '" + v + "'");
    return unit == "mm" ? x / 1000.0 : x;
  }

  GraspType type(const tinyxml2::XMLElement* e) const {
    GraspType t;
    t.where = SourceLocation{file_, e->GetLineNum()};
    t.name = text(e, "name");
    {
      std::istringstream in(text(e, "aliases", false));
      for (std::string a; in >> a;) t.aliases.push_back(a);
    }
    const std::string cls = text(e, "class");
    if (cls == "power") t.grasp_class = GraspClass::Power;
    else if (cls == "precision") t.grasp_class = GraspClass::Precision;
    else if (cls == "non-prehensile") t.grasp_class = GraspClass::NonPrehensile;
    else fail(e, "class must be power, precision or non-prehensile, got '" + cls + "'");
    t.shape = text(e, "shape");
    if (t.shape != "prismatic" && t.shape != "circular" && t.shape != "flat" && t.shape != "none")
      fail(e, "shape must be prismatic, circular, flat or none, got '" + t.shape + "'");
    t.opposition = text(e, "opposition");
    if (t.opposition != "pad" && t.opposition != "palm" && t.opposition != "side")
      fail(e, "opposition must be pad, palm or side, got '" + t.opposition + "'");
    {
      std::string groups = text(e, "virtual-fingers");
      std::size_t start = 0;
      while (start <= groups.size()) {
        const std::size_t bar = std::min(groups.find('/', start), groups.size());
        std::string g = groups.substr(start, bar - start);
        g.erase(0, g.find_first_not_of(' '));
        g.erase(g.find_last_not_of(' ') + 1);
        if (g.empty()) fail(e, "virtual-fingers has an empty group");
        t.virtual_fingers.push_back(g);
        start = bar + 1;
      }
    }
    for (double f : numbers(e, "fingers", 0)) {
      if (f != static_cast<int>(f) || f < 1 || f > 5) fail(e, "fingers are numbered 1 (thumb) to 5 (little)");
      t.active_fingers.push_back(static_cast<int>(f));
    }
    t.palm = flag(e, "palm");
    t.holds = flag(e, "holds");
    t.reference_point = text(e, "reference");
    const std::string frame = text(e, "frame");
    if (frame == "palm") {
      t.reference = GraspReference::Palm;
    } else if (frame == "pinch") {
      t.reference = GraspReference::Pinch;
      const std::string meets = text(e, "meets");
      if (meets == "index-tip") t.meets = PinchMeets::IndexTip;
      else if (meets == "fingertips") t.meets = PinchMeets::Fingertips;
      else if (meets == "index-side") t.meets = PinchMeets::IndexSide;
      else if (meets == "none") t.meets = PinchMeets::None;
      else fail(e, "meets must be index-tip, fingertips, index-side or none, got '" + meets + "'");
    } else {
      fail(e, "frame must be palm or pinch, got '" + frame + "'");
    }
    t.palm_clearance = length(e, "palm-clearance", t.palm_clearance);
    if (const auto* d = e->FirstChildElement("description"); d && d->GetText()) t.description = d->GetText();
    std::array<bool, 5> seen{};
    for (const auto* f = e->FirstChildElement("finger"); f; f = f->NextSiblingElement("finger")) {
      const int n = f->IntAttribute("n", 0);
      if (n < 1 || n > 5) fail(f, "<finger n=...> is 1 (thumb) to 5 (little)");
      if (seen[n - 1]) fail(f, "finger " + std::to_string(n) + " is given twice");
      seen[n - 1] = true;
      t.wide[n - 1] = numbers(f, "wide", 4);
      t.preshape[n - 1] = numbers(f, "preshape", 4);
      t.closed[n - 1] = numbers(f, "closed", 4);
    }
    for (int n = 0; n < 5; ++n)
      if (!seen[n]) fail(e, "type '" + t.name + "' has no <finger n=\"" + std::to_string(n + 1) + "\">");
    for (const auto* v = e->FirstChildElement("thumb-variant"); v; v = v->NextSiblingElement("thumb-variant"))
      t.thumb_variants.push_back({numbers(v, "wide", 4), numbers(v, "preshape", 4), numbers(v, "closed", 4)});
    return t;
  }

  std::vector<GraspType> read(const std::string& xml) const {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
      throw InputError(SourceLocation{file_, doc.ErrorLineNum()},
                       std::string("not well-formed XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : "?"));
    const tinyxml2::XMLElement* root = doc.RootElement();
    if (!root || std::string(root->Name()) != "taxonomy") fail(root, "the root element must be <taxonomy>");
    if (text(root, "version") != "1") fail(root, "taxonomy version '" + text(root, "version") + "' is not supported (1 is)");
    std::vector<GraspType> out;
    for (const auto* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      if (std::string(e->Name()) != "type") fail(e, std::string("unknown element <") + e->Name() + "> (expected <type>)");
      GraspType t = type(e);
      for (const GraspType& other : out) {
        auto names = [](const GraspType& g) {
          std::vector<std::string> n = g.aliases;
          n.push_back(g.name);
          return n;
        };
        for (const std::string& a : names(t))
          for (const std::string& b : names(other))
            if (a == b) fail(e, "the name '" + a + "' is used twice (first at line " + std::to_string(other.where.line) + ")");
      }
      out.push_back(std::move(t));
    }
    if (out.empty()) fail(root, "the taxonomy has no <type>");
    return out;
  }

 private:
  std::string file_;
};

}  // namespace

std::vector<GraspType> parse_grasp_taxonomy(const std::string& xml, const std::string& file_name) {
  return TaxonomyReader(file_name).read(xml);
}

std::vector<GraspType> load_grasp_taxonomy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0}, "cannot read the grasp taxonomy file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_grasp_taxonomy(text.str(), path);
}

const std::vector<GraspType>& grasp_taxonomy() {
  static const std::vector<GraspType> all = parse_grasp_taxonomy(kBuiltInTaxonomy, "assets/grasps/taxonomy.xml");
  return all;
}

}  // namespace prehend
