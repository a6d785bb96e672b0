#pragma once
// Reading values from XML elements with the file and line in every error
// (internal to plans/). One place formats the errors; the scene and plan
// parsers share it.

#include <tinyxml2.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "prehend/engine/error.h"
#include "prehend/plans/units.h"

namespace prehend::xml {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  SourceLocation at(const tinyxml2::XMLElement& e) const { return {file_, e.GetLineNum()}; }
  [[noreturn]] void fail(const tinyxml2::XMLElement& e, const std::string& message) const {
    throw InputError(at(e), message);
  }

  /// Parses the document; malformed XML is reported with tinyxml2's line.
  void parse(tinyxml2::XMLDocument& doc, std::string_view text) const;

  /// The root element, checked to be <name version="...">: the format and
  /// version are the first thing a reader must agree on.
  const tinyxml2::XMLElement& root(const tinyxml2::XMLDocument& doc, const char* name, int version) const;

  /// Every attribute of e must be one of `allowed`; else "unknown attribute
  /// 'x' on <e> (allowed: a, b)".
  void check_attributes(const tinyxml2::XMLElement& e, std::span<const std::string_view> allowed) const;
  void check_attributes(const tinyxml2::XMLElement& e, std::initializer_list<std::string_view> allowed) const {
    check_attributes(e, std::span<const std::string_view>(allowed.begin(), allowed.size()));
  }

  std::optional<std::string> text(const tinyxml2::XMLElement& e, const char* name) const;
  std::string required_text(const tinyxml2::XMLElement& e, const char* name) const;
  std::optional<double> quantity(const tinyxml2::XMLElement& e, const char* name, Quantity q) const;
  double required_quantity(const tinyxml2::XMLElement& e, const char* name, Quantity q) const;
  /// A value that must be > 0.
  std::optional<double> positive(const tinyxml2::XMLElement& e, const char* name, Quantity q) const;
  double required_positive(const tinyxml2::XMLElement& e, const char* name, Quantity q) const;
  std::optional<bool> boolean(const tinyxml2::XMLElement& e, const char* name) const;
  /// "x y z", each its own quantity; `count` may be 1 (broadcast) when allow_scalar.
  std::optional<Eigen::Vector3d> vector(const tinyxml2::XMLElement& e, const char* name, Quantity q,
                                        bool allow_scalar = false) const;
  /// <pose position="x y z" rotation="rx ry rz"/> (intrinsic X-Y-Z angles).
  Eigen::Isometry3d pose(const tinyxml2::XMLElement& e) const;

 private:
  std::string file_;
};

}  // namespace prehend::xml
