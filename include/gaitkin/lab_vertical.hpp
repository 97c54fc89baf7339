/// @file lab_vertical.hpp
/// Which lab axis is vertical in a trial, and whether the data agree.
///
/// Plug-in-Gait's progression frame and the gait-event detector need the lab's vertical; a
/// lab that is Y-up (OpenSim's TRC files, OptiTrack and Cortex exports) read as Z-up gives
/// plausible hip and knee angles and a pelvis tilted by 90 deg. lab_vertical() decides the
/// vertical from, in this order, what the user states, what the file states (Trial::up, from
/// C3D POINT:Y_SCREEN), and otherwise the data (the signed lab axis nearest the pelvis's up
/// axis); then checks it against the data it has:
/// - each force plate's surface (FORCE_PLATFORM:CORNERS) must be horizontal: its normal within
///   `max_plate_angle_deg` (10) of the vertical;
/// - the pelvis's up axis (Plug-in-Gait's pelvis Z: (ASIS midpoint - sacrum) x (LASI - RASI),
///   normalised per frame, averaged over the frames with all pelvis markers) must lie within
///   `max_pelvis_angle_deg` (45: halfway between the right axis and a wrong one; Plug-in-Gait
///   pelvic tilt is 5-35 deg, Movement_trial's 25) of the vertical; where level force plates
///   have confirmed the axis, within 90 deg (up, not down), so a pelvis tilted past 45 deg is
///   refused only in a lab without plates.
/// A disagreement throws InvalidArgument with the figures and what to state instead.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>

#include "gaitkin/error.hpp"
#include "gaitkin/lab_axes.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin {

/// Where lab_vertical() took the vertical from.
enum class VerticalSource {
  Stated,    ///< the caller (LabVerticalOptions::stated, the command line's --up)
  File,      ///< the trial (Trial::up: C3D POINT:Y_SCREEN)
  Inferred,  ///< the signed lab axis nearest the pelvis's up axis
  Assumed,   ///< +Z, the C3D convention: nothing stated and no pelvis to infer from
};

/// "stated", "file", "inferred", "assumed".
inline const char* vertical_source_name(VerticalSource s) {
  switch (s) {
    case VerticalSource::Stated:
      return "stated";
    case VerticalSource::File:
      return "file";
    case VerticalSource::Inferred:
      return "inferred";
    case VerticalSource::Assumed:
      return "assumed";
  }
  return "?";
}

/// Options of lab_vertical().
struct LabVerticalOptions {
  std::optional<LabAxis> stated;       ///< the user's vertical; wins over the file's
  std::string prefix;                  ///< subject prefix of the pelvis markers ("Test:")
  double max_pelvis_angle_deg = 45.0;  ///< largest angle pelvis up axis - vertical
  double max_plate_angle_deg = 10.0;   ///< largest angle plate normal - vertical
};

/// What lab_vertical() decided and measured.
struct LabVertical {
  LabAxis up;                                       ///< the vertical
  VerticalSource source = VerticalSource::Assumed;  ///< where it came from
  /// The pelvis's mean up axis (unit, lab coordinates); NaN without pelvis markers.
  Eigen::Vector3d pelvis_up = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double pelvis_angle_deg = std::numeric_limits<double>::quiet_NaN();  ///< pelvis_up to up
  std::size_t pelvis_frames = 0;  ///< frames the pelvis axis was averaged over
  std::size_t plates = 0;         ///< force plates checked
  double plate_angle_deg = std::numeric_limits<double>::quiet_NaN();  ///< largest, plate normal
};

namespace detail {

inline double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / 3.14159265358979323846;
}

/// Mean unit pelvis up axis over the frames where LASI, RASI and a sacrum (SACR, or the
/// midpoint of LPSI and RPSI) are valid; NaN when there is none.
inline Eigen::Vector3d pelvis_up_axis(const Trial& trial, const std::string& prefix,
                                      std::size_t& frames) {
  frames = 0;
  const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  const auto lasi = trial.find(prefix + "LASI"), rasi = trial.find(prefix + "RASI");
  if (!lasi || !rasi) return nan;
  const auto sacr = trial.find(prefix + "SACR");
  const auto lpsi = trial.find(prefix + "LPSI"), rpsi = trial.find(prefix + "RPSI");
  if (!sacr && !(lpsi && rpsi)) return nan;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t f = 0; f < trial.frame_count(); ++f) {
    Eigen::Vector3d back = nan;
    if (sacr) back = trial.point(f, *sacr);
    if (!back.allFinite() && lpsi && rpsi)
      back = 0.5 * (trial.point(f, *lpsi) + trial.point(f, *rpsi));
    const Eigen::Vector3d l = trial.point(f, *lasi), r = trial.point(f, *rasi);
    const Eigen::Vector3d z = (0.5 * (l + r) - back).cross(l - r);
    const double n = z.norm();
    if (!(n > 0) || !std::isfinite(n)) continue;
    sum += z / n;
    ++frames;
  }
  return sum.norm() > 0 ? Eigen::Vector3d(sum.normalized()) : nan;
}

}  // namespace detail

/// The lab's vertical for `trial` (see the file comment): options.stated, else trial.up, else
/// the signed axis nearest the pelvis's up axis, else +Z; checked against the pelvis and the
/// force plates. Throws InvalidArgument when the data contradict the vertical, or when it must
/// be inferred and the pelvis's up axis is not within max_pelvis_angle_deg of any lab axis.
inline LabVertical lab_vertical(const Trial& trial, const LabVerticalOptions& options = {}) {
  LabVertical out;
  out.pelvis_up = detail::pelvis_up_axis(trial, options.prefix, out.pelvis_frames);
  const bool pelvis = out.pelvis_up.allFinite();
  if (options.stated) {
    out.up = *options.stated;
    out.source = VerticalSource::Stated;
  } else if (trial.up) {
    out.up = *trial.up;
    out.source = VerticalSource::File;
  } else if (pelvis) {
    out.up = nearest_lab_axis(out.pelvis_up);
    out.source = VerticalSource::Inferred;
  }
  const auto said = [&] {
    switch (out.source) {
      case VerticalSource::Stated:
        return std::string("as stated");
      case VerticalSource::File:
        return std::string("as the file states (POINT:Y_SCREEN)");
      case VerticalSource::Inferred:
        return std::string("the lab axis nearest the pelvis's");
      case VerticalSource::Assumed:
        break;
    }
    return std::string("assumed");
  }();
  // The force plates first: mounted in the floor, they fix the vertical's axis exactly.
  if (const Parameter* corners = trial.parameters.find("FORCE_PLATFORM", "CORNERS")) {
    const std::size_t n = corners->numbers.size() / 12;
    for (std::size_t k = 0; k < n; ++k) {
      const double* c = corners->numbers.data() + 12 * k;
      const Eigen::Vector3d a(c[0], c[1], c[2]), b(c[3], c[4], c[5]), d(c[6], c[7], c[8]);
      const Eigen::Vector3d normal = (b - a).cross(d - b);
      if (!(normal.norm() > 0) || !normal.allFinite()) continue;  // no plate described
      const double angle = detail::angle_deg(normal, out.up.vector());
      const double tilt = std::min(angle, 180.0 - angle);
      ++out.plates;
      if (!(out.plate_angle_deg >= tilt)) out.plate_angle_deg = tilt;
      if (!(tilt <= options.max_plate_angle_deg)) {
        // The axis the plate is level for, signed by the pelvis when there is one.
        LabAxis level = nearest_lab_axis(normal);
        const std::string name(1, "XYZ"[level.axis]);
        if (pelvis && out.pelvis_up[level.axis] < 0) level.sign = -1;
        if (pelvis && out.pelvis_up[level.axis] >= 0) level.sign = 1;
        const std::string hint = pelvis
                                     ? "the data look " + level.name() +
                                           "-up; state the vertical (--up " + level.name() + ")"
                                     : "the plate is level for a vertical along " + name +
                                           "; state it (--up +" + name + " or --up -" + name + ")";
        throw InvalidArgument(detail::concat(
            "lab vertical: the vertical is ", out.up.name(), " (", said, "), but force plate ",
            k + 1, " (FORCE_PLATFORM:CORNERS) is tilted ", tilt, " deg from horizontal (at most ",
            options.max_plate_angle_deg, " expected): ", hint, " or check the file"));
      }
    }
  }
  // The pelvis: within max_pelvis_angle_deg of the vertical; when level force plates have
  // confirmed the axis, it only has to point up rather than down (within 90 deg).
  if (pelvis) {
    out.pelvis_angle_deg = detail::angle_deg(out.pelvis_up, out.up.vector());
    const double limit = out.plates > 0 ? 90.0 : options.max_pelvis_angle_deg;
    if (!(out.pelvis_angle_deg < limit || (out.plates == 0 && out.pelvis_angle_deg == limit))) {
      const LabAxis near = nearest_lab_axis(out.pelvis_up);
      throw InvalidArgument(detail::concat(
          "lab vertical: the vertical is ", out.up.name(), " (", said,
          "), but the pelvis's up axis (", out.pelvis_up.x(), ", ", out.pelvis_up.y(), ", ",
          out.pelvis_up.z(), ") is ", out.pelvis_angle_deg, " deg from it (",
          out.plates > 0 ? "below 90 expected: the force plates are level, the pelvis points down"
                         : detail::concat("at most ", options.max_pelvis_angle_deg, " expected"),
          ")",
          out.source == VerticalSource::Inferred
              ? std::string(": no lab axis is near it; state the vertical")
              : ": the data look " + near.name() + "-up; state the vertical (--up " + near.name() +
                    ") or check the markers"));
    }
  }
  return out;
}

}  // namespace gaitkin
