#include "xml_reader.h"

#include <sstream>
#include <vector>

namespace prehend::xml {

void Reader::parse(tinyxml2::XMLDocument& doc, std::string_view text) const {
  if (doc.Parse(text.data(), text.size()) == tinyxml2::XML_SUCCESS) return;
  std::string what = doc.ErrorName();
  // tinyxml2's ErrorStr() repeats the line; keep the part after it.
  if (const char* detail = doc.ErrorStr()) {
    std::string d = detail;
    const auto pos = d.find(": ");
    if (pos != std::string::npos) what += " (" + d.substr(pos + 2) + ")";
  }
  throw InputError(SourceLocation{file_, doc.ErrorLineNum()}, "malformed XML: " + what);
}

const tinyxml2::XMLElement& Reader::root(const tinyxml2::XMLDocument& doc, const char* name, int version) const {
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root) throw InputError(SourceLocation{file_, 1}, "the document has no root element");
  if (std::string_view(root->Name()) != name)
    fail(*root, std::string("expected <") + name + "> as the root element, got <" + root->Name() + ">");
  const std::string v = required_text(*root, "version");
  if (v != std::to_string(version))
    fail(*root, "unsupported " + std::string(name) + " version '" + v + "' (this program reads version " +
                    std::to_string(version) + ")");
  return *root;
}

void Reader::check_attributes(const tinyxml2::XMLElement& e, std::span<const std::string_view> allowed) const {
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
    bool ok = false;
    for (std::string_view name : allowed) ok = ok || name == a->Name();
    if (ok) continue;
    std::string list;
    for (std::string_view name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
    fail(e, "unknown attribute '" + std::string(a->Name()) + "' on <" + e.Name() + ">" +
                (list.empty() ? " (it takes none)" : " (allowed: " + list + ")"));
  }
}

std::optional<std::string> Reader::text(const tinyxml2::XMLElement& e, const char* name) const {
  const char* v = e.Attribute(name);
  if (!v) return std::nullopt;
  return std::string(v);
}

std::string Reader::required_text(const tinyxml2::XMLElement& e, const char* name) const {
  auto v = text(e, name);
  if (!v) fail(e, std::string("<") + e.Name() + "> needs the attribute '" + name + "'");
  if (v->empty()) fail(e, std::string("<") + e.Name() + "> attribute '" + name + "' is empty");
  return *v;
}

std::optional<double> Reader::quantity(const tinyxml2::XMLElement& e, const char* name, Quantity q) const {
  auto v = text(e, name);
  if (!v) return std::nullopt;
  std::string problem;
  if (auto x = parse_quantity(*v, q, &problem)) return x;
  fail(e, std::string("attribute '") + name + "': " + problem);
}

double Reader::required_quantity(const tinyxml2::XMLElement& e, const char* name, Quantity q) const {
  if (!e.Attribute(name)) fail(e, std::string("<") + e.Name() + "> needs the attribute '" + name + "'");
  return *quantity(e, name, q);
}

std::optional<double> Reader::positive(const tinyxml2::XMLElement& e, const char* name, Quantity q) const {
  auto v = quantity(e, name, q);
  if (v && !(*v > 0.0)) fail(e, std::string("attribute '") + name + "' must be positive, got '" + *text(e, name) + "'");
  return v;
}

double Reader::required_positive(const tinyxml2::XMLElement& e, const char* name, Quantity q) const {
  if (!e.Attribute(name)) fail(e, std::string("<") + e.Name() + "> needs the attribute '" + name + "'");
  return *positive(e, name, q);
}

std::optional<bool> Reader::boolean(const tinyxml2::XMLElement& e, const char* name) const {
  auto v = text(e, name);
  if (!v) return std::nullopt;
  if (*v == "true" || *v == "1") return true;
  if (*v == "false" || *v == "0") return false;
  fail(e, std::string("attribute '") + name + "' must be true or false, got '" + *v + "'");
}

std::optional<Eigen::Vector3d> Reader::vector(const tinyxml2::XMLElement& e, const char* name, Quantity q,
                                              bool allow_scalar) const {
  auto v = text(e, name);
  if (!v) return std::nullopt;
  std::istringstream in(*v);
  std::vector<std::string> parts;
  for (std::string p; in >> p;) parts.push_back(p);
  if (!(parts.size() == 3 || (allow_scalar && parts.size() == 1)))
    fail(e, std::string("attribute '") + name + "' needs " + (allow_scalar ? "one or three" : "three") +
                " values separated by spaces, got '" + *v + "'");
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    std::string problem;
    const auto x = parse_quantity(parts[parts.size() == 1 ? 0 : i], q, &problem);
    if (!x) fail(e, std::string("attribute '") + name + "': " + problem);
    out[i] = *x;
  }
  return out;
}

Eigen::Isometry3d Reader::pose(const tinyxml2::XMLElement& e) const {
  check_attributes(e, {"position", "rotation"});
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (auto p = vector(e, "position", Quantity::Length)) t.translation() = *p;
  if (auto r = vector(e, "rotation", Quantity::Angle))
    t.linear() = (Eigen::AngleAxisd((*r)[0], Eigen::Vector3d::UnitX()) *
                  Eigen::AngleAxisd((*r)[1], Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd((*r)[2], Eigen::Vector3d::UnitZ()))
                     .toRotationMatrix();
  return t;
}

}  // namespace prehend::xml
