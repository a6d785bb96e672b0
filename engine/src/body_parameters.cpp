#include "prehend/engine/body_parameters.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <vector>

#include "prehend/engine/error.h"

namespace prehend {
namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

// Split a CSV row on commas; the last field keeps any further commas (a note).
std::vector<std::string> split_fields(const std::string& line, std::size_t max_fields) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (fields.size() + 1 < max_fields) {
    const auto comma = line.find(',', start);
    if (comma == std::string::npos) break;
    fields.push_back(trim(std::string_view(line).substr(start, comma - start)));
    start = comma + 1;
  }
  fields.push_back(trim(std::string_view(line).substr(start)));
  return fields;
}

double parse_number(const std::string& text, const SourceLocation& where, const char* what) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    throw InputError(where, std::string("expected a number for ") + what + ", got '" + text + "'");
  return value;
}

// Calls row(fields, location) for every non-comment, non-empty line.
template <typename Row>
void read_csv(const std::string& path, std::size_t max_fields, Row row) {
  std::ifstream in(path);
  if (!in) throw InputError(SourceLocation{path, 0}, "cannot open the file");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    row(split_fields(t, max_fields), SourceLocation{path, number});
  }
}

}  // namespace

const RangeOfMotion& BodyParameters::range(std::string_view key) const {
  auto it = ranges.find(key);
  if (it == ranges.end())
    throw InputError(SourceLocation{range_of_motion_file, 0}, "no range of motion for DOF '" + std::string(key) + "'");
  return it->second;
}

const Proportion& BodyParameters::proportion(std::string_view key) const {
  auto it = proportions.find(key);
  if (it == proportions.end())
    throw InputError(SourceLocation{anthropometry_file, 0}, "no proportion '" + std::string(key) + "'");
  return it->second;
}

std::string asset_dir() {
  if (const char* env = std::getenv("PREHEND_ASSET_DIR"); env && *env) return env;
  return PREHEND_DEFAULT_ASSET_DIR;
}

BodyParameters load_body_parameters(const std::string& dir) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  BodyParameters p;
  p.range_of_motion_file = dir + "/body/range_of_motion.csv";
  p.anthropometry_file = dir + "/body/anthropometry.csv";

  read_csv(p.range_of_motion_file, 5, [&](const std::vector<std::string>& f, const SourceLocation& at) {
    if (f.size() < 4) throw InputError(at, "expected 'dof, min_deg, max_deg, source[, note]'");
    RangeOfMotion r{parse_number(f[1], at, "min_deg") * kDeg, parse_number(f[2], at, "max_deg") * kDeg, f[3]};
    if (r.min > r.max) throw InputError(at, "min_deg is greater than max_deg for '" + f[0] + "'");
    if (f[3].empty()) throw InputError(at, "no source for '" + f[0] + "'");
    if (!p.ranges.emplace(f[0], r).second) throw InputError(at, "duplicate DOF '" + f[0] + "'");
  });
  read_csv(p.anthropometry_file, 4, [&](const std::vector<std::string>& f, const SourceLocation& at) {
    if (f.size() != 4) throw InputError(at, "expected 'name, value, of, source'");
    if (f[2] != "S" && f[2] != "L" && f[2] != "B")
      throw InputError(at, "'of' must be S (stature), L (hand length) or B (hand breadth), got '" + f[2] + "'");
    if (f[3].empty()) throw InputError(at, "no source for '" + f[0] + "'");
    Proportion q{parse_number(f[1], at, "value"), f[2][0], f[3]};
    if (!p.proportions.emplace(f[0], q).second) throw InputError(at, "duplicate name '" + f[0] + "'");
  });
  return p;
}

const BodyParameters& default_body_parameters() {
  static const BodyParameters parameters = load_body_parameters(asset_dir());
  return parameters;
}

}  // namespace prehend
