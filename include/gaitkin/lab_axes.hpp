/// @file lab_axes.hpp
/// A signed axis of the lab ("+Z", "-Y"), the way a file or a user names the lab's vertical,
/// and the C3D parameters that state it (POINT:X_SCREEN, POINT:Y_SCREEN: the lab axes shown
/// along the screen's horizontal and vertical; the C3D specification's front view, so Y_SCREEN
/// is the lab's vertical: "+Z" in Vicon files, "+Y" in many Y-up systems).
///
/// Which axis the data say is vertical, and whether the file or the user is right about it, is
/// lab_vertical.hpp's business; docs/conventions.md lists the axis conventions in gaitkin.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>

#include "gaitkin/error.hpp"
#include "gaitkin/parameters.hpp"

namespace gaitkin {

/// A lab axis with a sign: axis 0, 1, 2 for X, Y, Z; sign +1 or -1. The default is +Z, the
/// vertical of C3D files and of Vicon labs.
struct LabAxis {
  int axis = 2;
  int sign = 1;

  /// The unit vector along the axis.
  Eigen::Vector3d vector() const {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    v[axis] = static_cast<double>(sign);
    return v;
  }
  /// "+X", "-Y", ...
  std::string name() const { return std::string(sign < 0 ? "-" : "+") + "XYZ"[axis]; }

  friend bool operator==(const LabAxis& a, const LabAxis& b) {
    return a.axis == b.axis && a.sign == b.sign;
  }
  friend bool operator!=(const LabAxis& a, const LabAxis& b) { return !(a == b); }
};

/// The signed lab axis nearest the direction `v` (its largest component; the first of a tie).
inline LabAxis nearest_lab_axis(const Eigen::Vector3d& v) {
  Eigen::Index axis = 0;
  v.cwiseAbs().maxCoeff(&axis);
  return LabAxis{static_cast<int>(axis), v[axis] < 0 ? -1 : 1};
}

/// Reads "+X", "-y", "Z" (no sign: +), surrounding blanks allowed; nullopt for anything else.
inline std::optional<LabAxis> parse_lab_axis(const std::string& text) {
  std::size_t b = 0, e = text.size();
  while (b < e && text[b] == ' ') ++b;
  while (e > b && text[e - 1] == ' ') --e;
  int sign = 1;
  if (b < e && (text[b] == '+' || text[b] == '-')) sign = text[b++] == '-' ? -1 : 1;
  if (e - b != 1) return std::nullopt;
  const char c = text[b];
  const int axis = c == 'X' || c == 'x'   ? 0
                   : c == 'Y' || c == 'y' ? 1
                   : c == 'Z' || c == 'z' ? 2
                                          : -1;
  if (axis < 0) return std::nullopt;
  return LabAxis{axis, sign};
}

/// Like parse_lab_axis(), but throws InvalidArgument naming `what` and the text.
inline LabAxis lab_axis_from_string(const std::string& text, const std::string& what = "lab axis") {
  if (auto a = parse_lab_axis(text)) return *a;
  throw InvalidArgument(what + ": expected one of +X -X +Y -Y +Z -Z, got '" + text + "'");
}

/// The vertical a C3D parameter set states: POINT:Y_SCREEN when it names an axis and
/// POINT:X_SCREEN (when present) names a different one; nullopt otherwise (absent, blank or
/// contradictory parameters say nothing).
inline std::optional<LabAxis> lab_up_from_parameters(const ParameterSet& parameters) {
  const auto axis_of = [&](const char* name) -> std::optional<LabAxis> {
    const Parameter* p = parameters.find("POINT", name);
    if (!p || p->type != ParameterType::Char || p->strings.size() != 1) return std::nullopt;
    return parse_lab_axis(p->strings[0]);
  };
  const std::optional<LabAxis> y = axis_of("Y_SCREEN");
  if (!y) return std::nullopt;
  const std::optional<LabAxis> x = axis_of("X_SCREEN");
  if (x && x->axis == y->axis) return std::nullopt;
  return y;
}

/// The screen axes a C3D writer records for the vertical `up`: Y_SCREEN = up, X_SCREEN = the
/// file's own X_SCREEN when it is perpendicular to up, else the first positive lab axis that
/// is (+X for a Z-up or Y-up lab, +Y for an X-up one).
inline LabAxis lab_screen_x_for(const LabAxis& up, const ParameterSet& parameters) {
  if (const Parameter* p = parameters.find("POINT", "X_SCREEN"))
    if (p->type == ParameterType::Char && p->strings.size() == 1)
      if (auto x = parse_lab_axis(p->strings[0]))
        if (x->axis != up.axis) return *x;
  return LabAxis{up.axis == 0 ? 1 : 0, 1};
}

}  // namespace gaitkin
