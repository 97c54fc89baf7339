// Comparison of gaitkin's angle columns with the Vicon outputs a trial stores as points of the
// same names (Plug-in-Gait's reference trials), shared by the lower- and upper-body tests.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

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

}  // namespace gaitkin::test
