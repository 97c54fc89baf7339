/// @file parameters.hpp
/// A C3D-style parameter set (groups of typed, multi-dimensional parameters) held in memory.
///
/// Readers keep every group they find here, so a writer can put back what gaitkin does not
/// interpret: converting a file never loses a parameter the user had. Values are stored in the
/// host's representation; the file's byte order and float format are the reader's business.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gaitkin/detail/ascii.hpp"

namespace gaitkin {

/// The element type of a parameter, with the C3D type codes as values.
enum class ParameterType : std::int8_t { Char = -1, Byte = 1, Int16 = 2, Float = 4 };

/// One parameter: a name, a type, dimensions (first varies fastest, as in C3D) and values.
struct Parameter {
  std::string name;         ///< as stored, upper case in files gaitkin writes
  std::string description;  ///< free text
  ParameterType type = ParameterType::Float;
  bool locked = false;          ///< C3D's "locked" flag (negative name length)
  std::vector<int> dimensions;  ///< empty for a scalar
  std::vector<double> numbers;  ///< Byte, Int16 and Float values, in storage order
  std::vector<std::string>
      strings;  ///< Char values: one string per column (first dim = length),
                ///< trailing blanks removed; a 1-D char parameter is one string

  /// Number of elements, product of the dimensions (1 for a scalar).
  std::size_t element_count() const {
    std::size_t n = 1;
    for (int d : dimensions) n *= static_cast<std::size_t>(d < 0 ? 0 : d);
    return n;
  }
};

/// A named group of parameters.
struct ParameterGroup {
  std::string name;
  std::string description;
  int id = 0;  ///< the C3D group number (positive), kept so a rewrite keeps the order
  bool locked = false;
  std::vector<Parameter> parameters;

  /// The parameter called `name` (case-insensitive), or nullptr.
  const Parameter* find(const std::string& name) const;
  /// The parameter called `name` (case-insensitive), or nullptr.
  Parameter* find(const std::string& name);
};

/// All groups of a file, in the order they were read.
struct ParameterSet {
  std::vector<ParameterGroup> groups;

  /// The group called `name` (case-insensitive), or nullptr.
  const ParameterGroup* group(const std::string& name) const;
  /// The group called `name` (case-insensitive), or nullptr.
  ParameterGroup* group(const std::string& name);
  /// `GROUP:PARAM`, or nullptr when either is absent.
  const Parameter* find(const std::string& group_name, const std::string& param) const {
    const ParameterGroup* g = group(group_name);
    return g ? g->find(param) : nullptr;
  }
};

inline const Parameter* ParameterGroup::find(const std::string& n) const {
  for (const Parameter& p : parameters)
    if (detail::iequals(p.name, n)) return &p;
  return nullptr;
}
inline Parameter* ParameterGroup::find(const std::string& n) {
  for (Parameter& p : parameters)
    if (detail::iequals(p.name, n)) return &p;
  return nullptr;
}
inline const ParameterGroup* ParameterSet::group(const std::string& n) const {
  for (const ParameterGroup& g : groups)
    if (detail::iequals(g.name, n)) return &g;
  return nullptr;
}
inline ParameterGroup* ParameterSet::group(const std::string& n) {
  for (ParameterGroup& g : groups)
    if (detail::iequals(g.name, n)) return &g;
  return nullptr;
}

}  // namespace gaitkin
