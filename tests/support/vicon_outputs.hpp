// Shared by the lower- and upper-body Plug-in-Gait tests: the comparison of gaitkin's angle
// columns with the Vicon outputs a trial stores as points of the same names, the
// specification's own YXZ decomposition, and the synthetic subject's lower-body measurements.
#pragma once

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "gaitkin/subject.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::test {

/// An angle difference wrapped to (-180, 180] degrees.
inline double wrap180(double d) {
  while (d > 180) d -= 360;
  while (d <= -180) d += 360;
  return d;
}

/// Max over all frames of |ours - Vicon| per component of output `name` (degrees, wrapped):
/// `table`'s `name_X, _Y, _Z` columns against the trial's point `name`. Every value on both
/// sides must be finite.
inline std::array<double, 3> max_angle_error(const Trial& trial, const Table& table,
                                             const std::string& name) {
  static const char* const kAxes[3] = {"_X", "_Y", "_Z"};
  std::array<double, 3> e{};
  const std::size_t p = trial.index_of(name);
  REQUIRE(table.row_count() == trial.frame_count());
  for (int x = 0; x < 3; ++x) {
    const auto& col = table.column(name + kAxes[x]);
    for (std::size_t f = 0; f < trial.frame_count(); ++f) {
      const double vicon = trial.point(f, p)[x];
      REQUIRE(std::isfinite(vicon));
      REQUIRE(std::isfinite(col[f]));
      e[static_cast<std::size_t>(x)] =
          std::max(e[static_cast<std::size_t>(x)], std::abs(wrap180(col[f] - vicon)));
    }
  }
  return e;
}

/// The YXZ decomposition of docs/plugin_gait_method.md section 0, written out independently of
/// the library (degrees): alpha = atan2(M13, M33), beta = asin(-M23), gamma = atan2(M21, M22).
inline Eigen::Vector3d spec_yxz_deg(const Eigen::Matrix3d& M) {
  return Eigen::Vector3d(std::atan2(M(0, 2), M(2, 2)), std::asin(-M(1, 2)),
                         std::atan2(M(1, 0), M(1, 1))) *
         (180 / 3.14159265358979323846);
}

/// The synthetic skeletons' lower-body measurements (mm).
inline SubjectMeasurements synthetic_lower_subject() {
  SubjectMeasurements m;
  m.set("LeftLegLength", 900);
  m.set("RightLegLength", 880);
  m.set("InterAsisDistance", 260);
  m.set("LeftKneeWidth", 110);
  m.set("RightKneeWidth", 104);
  m.set("LeftAnkleWidth", 72);
  m.set("RightAnkleWidth", 70);
  return m;
}

}  // namespace gaitkin::test
