/// @file travel_direction.hpp
/// The direction in which a subject walks in a trial: the travel of a pelvis point from its
/// first to its last valid frame when it is long enough, else the mean facing direction of the
/// pelvis (treadmill, walking on the spot, a static trial). One rule, two users with their own
/// settings: Plug-in-Gait's progression frame (LASI, 3-D travel over 800 mm, facing over the
/// middle 10 % of the trial; pig/trial_runner.hpp) and gait-event detection (the sacrum,
/// horizontal travel of at least 300 mm, facing over the whole trial; signal/events.hpp).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <limits>

namespace gaitkin {

/// Settings of travel_direction().
struct TravelDirectionOptions {
  /// The travel sets the direction when its length is above this (mm).
  double min_travel_mm = 300.0;
  /// true: the travel's length and both results are taken in the horizontal plane (the
  /// vertical part removed); false: the 3-D travel and facing vectors (Plug-in-Gait's rule).
  bool horizontal = true;
  /// The facing direction is averaged over frames [facing_begin, facing_end) (clamped to the
  /// trial).
  std::size_t facing_begin = 0;
  std::size_t facing_end = std::numeric_limits<std::size_t>::max();
  /// The lab's vertical (unit vector).
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
};

/// What travel_direction() found.
struct TravelDirection {
  /// The travel (from_travel) or the mean facing vector, not normalised; NaN when neither
  /// could be computed.
  Eigen::Vector3d direction = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  bool from_travel = false;  ///< true: from the travel; false: from the facing direction
  /// Length of the travel (mm, horizontal or 3-D as the options say); NaN when the moving
  /// point is never valid.
  double travel_mm = std::numeric_limits<double>::quiet_NaN();
};

/// The direction of travel over `frames` frames: `moving(f)` is the tracked point at frame f
/// (NaN when missing), `facing(f)` the pelvis's anterior vector (e.g. ASIS midpoint - sacrum,
/// NaN when missing). travel = moving(last valid) - moving(first valid); when its length
/// exceeds options.min_travel_mm the direction is the travel, else the mean of the valid
/// facing vectors over the facing frames (NaN when there is none).
template <typename Moving, typename Facing>
TravelDirection travel_direction(std::size_t frames, Moving&& moving, Facing&& facing,
                                 const TravelDirectionOptions& options = {}) {
  const auto flat = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d {
    return options.horizontal ? Eigen::Vector3d(v - v.dot(options.up) * options.up) : v;
  };
  TravelDirection out;
  std::size_t first = frames, last = frames;
  for (std::size_t f = 0; f < frames; ++f)
    if (moving(f).allFinite()) {
      if (first == frames) first = f;
      last = f;
    }
  if (first < frames) {
    const Eigen::Vector3d travel = flat(moving(last) - moving(first));
    out.travel_mm = travel.norm();
    if (out.travel_mm > options.min_travel_mm) {
      out.direction = travel;
      out.from_travel = true;
      return out;
    }
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  const std::size_t end = options.facing_end < frames ? options.facing_end : frames;
  for (std::size_t f = options.facing_begin; f < end; ++f) {
    const Eigen::Vector3d a = facing(f);
    if (!a.allFinite()) continue;
    sum += a;
    ++count;
  }
  if (count > 0) out.direction = flat(sum / static_cast<double>(count));
  return out;
}

}  // namespace gaitkin
