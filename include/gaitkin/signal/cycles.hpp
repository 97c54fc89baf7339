/// @file signal/cycles.hpp
/// Per-cycle work on a trial with gait events: spatiotemporal parameters per side and cycle
/// and their means, time normalisation of a signal onto each cycle (0..100 %), and a table's
/// columns cut into each side's cycles with their statistics (cut_cycles()). The types and the
/// cycle statistics themselves (curve_stats(), across_trials()) are in signal/cycle_types.hpp.
///
/// Definitions (Vicon Nexus / Plug-in-Gait "Gait Cycle Parameters", Perry 1992): a cycle of
/// side X runs from a foot strike of X to the next foot strike of X (gait_cycles()).
/// - stride time: the cycle's duration; cadence: steps per minute, 2 x 60 / stride time;
/// - stride length: distance along the progression direction travelled by X's heel (or
///   ankle) marker from the cycle's foot strike to the next; walking speed: stride length /
///   stride time;
/// - step length: at X's foot strike, the distance along progression from the opposite
///   heel (ankle) to X's; step time: from the last opposite foot strike before to X's;
/// - stance %: foot strike to X's foot off, in % of the cycle; swing % = 100 - stance %;
/// - double support: (opposite foot off - X's foot strike) + (X's foot off - opposite foot
///   strike), both feet on the ground, in seconds and % of the cycle.
/// A parameter whose events are missing is NaN; the means skip NaN.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/signal/cycle_types.hpp"
#include "gaitkin/signal/events.hpp"
#include "gaitkin/signal/spline.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin {

namespace detail {

/// Position of point p at a fractional file frame, linear between the two frames (NaN
/// outside the trial or when either is missing).
inline Eigen::Vector3d point_at_frame(const Trial& t, std::size_t p, double frame) {
  const double i = frame - static_cast<double>(t.first_frame);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!(i >= 0) || i > static_cast<double>(t.frame_count() - 1))
    return Eigen::Vector3d::Constant(nan);
  const auto i0 = static_cast<std::size_t>(std::floor(i));
  const std::size_t i1 = std::min(i0 + 1, t.frame_count() - 1);
  const double w = i - static_cast<double>(i0);
  return (1 - w) * t.point(i0, p) + w * t.point(i1, p);
}

inline double nan_mean(const std::vector<double>& v) {
  double s = 0;
  std::size_t n = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      s += x;
      ++n;
    }
  return n ? s / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

/// The heel marker of a side, or its ankle marker when the trial has no visible heel marker.
inline std::optional<std::size_t> foot_marker(const Trial& t, Side side, std::string& name) {
  const std::string p = side == Side::Left ? "L" : "R";
  name = p + "HEE";
  if (auto i = visible_marker(t, name)) return i;
  name = p + "ANK";
  if (auto i = visible_marker(t, name)) return i;
  name.clear();
  return std::nullopt;
}

}  // namespace detail

/// Spatiotemporal parameters per side and cycle of `trial` with gait `events` (see the file
/// comment for the definitions). The progression direction is progression_direction()'s
/// with `options` (its vertical and travel threshold); lengths use the heel markers (ankle
/// where a side has no heel marker).
inline Spatiotemporal spatiotemporal(const Trial& trial, const std::vector<GaitEvent>& events,
                                     const EventDetectionOptions& options = {}) {
  Spatiotemporal out;
  out.progression = progression_direction(trial, options).progression;
  const Eigen::Vector3d d = out.progression;
  const auto lm = detail::foot_marker(trial, Side::Left, out.left_marker);
  const auto rm = detail::foot_marker(trial, Side::Right, out.right_marker);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double rate = trial.rate;
  for (Side side : {Side::Left, Side::Right}) {
    SpatiotemporalSide& s = side == Side::Left ? out.left : out.right;
    const auto me = side == Side::Left ? lm : rm;
    const auto other = side == Side::Left ? rm : lm;
    for (const GaitCycle& c : gait_cycles(events, side)) {
      SpatiotemporalCycle p;
      p.side = side;
      p.start_frame = c.start_frame;
      p.end_frame = c.end_frame;
      p.stride_time_s = c.frames() / rate;
      p.cadence_steps_per_min = 120.0 / p.stride_time_s;
      p.stride_length_mm = me ? (detail::point_at_frame(trial, *me, c.end_frame) -
                                 detail::point_at_frame(trial, *me, c.start_frame))
                                    .dot(d)
                              : nan;
      p.walking_speed_mm_s = p.stride_length_mm / p.stride_time_s;
      p.step_length_mm = me && other ? (detail::point_at_frame(trial, *me, c.start_frame) -
                                        detail::point_at_frame(trial, *other, c.start_frame))
                                           .dot(d)
                                     : nan;
      double last_opposite = nan;
      for (const GaitEvent& g : events)
        if (g.side == opposite(side) && g.type == GaitEventType::FootStrike &&
            g.frame < c.start_frame && !(g.frame <= last_opposite))
          last_opposite = g.frame;
      p.step_time_s = (c.start_frame - last_opposite) / rate;
      p.stance_pct = (c.foot_off_frame - c.start_frame) / c.frames() * 100;
      p.swing_pct = 100 - p.stance_pct;
      p.double_support_s = ((c.opposite_foot_off_frame - c.start_frame) +
                            (c.foot_off_frame - c.opposite_foot_strike_frame)) /
                           rate;
      if (!(c.opposite_foot_off_frame < c.opposite_foot_strike_frame &&
            c.opposite_foot_strike_frame < c.foot_off_frame))
        p.double_support_s = nan;  // events out of the usual order: no double support
      p.double_support_pct = p.double_support_s / p.stride_time_s * 100;
      s.cycles.push_back(p);
    }
    auto mean_of = [&](double SpatiotemporalCycle::*field) {
      std::vector<double> v;
      for (const auto& c : s.cycles) v.push_back(c.*field);
      return detail::nan_mean(v);
    };
    s.mean.side = side;
    s.mean.start_frame = s.mean.end_frame = nan;
    for (auto field :
         {&SpatiotemporalCycle::stride_time_s, &SpatiotemporalCycle::cadence_steps_per_min,
          &SpatiotemporalCycle::stride_length_mm, &SpatiotemporalCycle::walking_speed_mm_s,
          &SpatiotemporalCycle::step_length_mm, &SpatiotemporalCycle::step_time_s,
          &SpatiotemporalCycle::stance_pct, &SpatiotemporalCycle::swing_pct,
          &SpatiotemporalCycle::double_support_s, &SpatiotemporalCycle::double_support_pct})
      s.mean.*field = mean_of(field);
  }
  return out;
}

/// A signal sampled once per frame (y[i] at file frame first_frame + i) normalised onto
/// `points` evenly spaced points of cycle `c` (0 % at its foot strike, 100 % at the next):
/// normalise_cycle() over the frames around the cycle. NaN where the signal has a gap or the
/// cycle reaches outside the frames (resample() never bridges or extrapolates).
inline std::vector<double> normalise_to_cycle(const std::vector<double>& y, int first_frame,
                                              const GaitCycle& c, std::size_t points = 101) {
  if (points < 2) detail::throw_expected("points per cycle", "at least 2", points);
  const double i0 = c.start_frame - first_frame, i1 = c.end_frame - first_frame;
  if (!(i1 > i0)) detail::throw_expected("cycle", "an end after its start", c.end_frame);
  const long n = static_cast<long>(y.size());
  const long lo = std::max(0L, static_cast<long>(std::floor(i0)) - 3);
  const long hi = std::min(n - 1, static_cast<long>(std::ceil(i1)) + 3);
  if (hi - lo < 1 || i0 < 0 || i1 > static_cast<double>(n - 1))
    return std::vector<double>(points, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> t, v;
  for (long i = lo; i <= hi; ++i) {
    t.push_back(static_cast<double>(i));
    v.push_back(y[static_cast<std::size_t>(i)]);
  }
  return resample(t, v, linspace(i0, i1, points));
}

/// The columns `columns` of `table` (one row per frame, the first row frame `first_frame`) cut
/// into each side's gait cycles of `events` ([Left, Right]) and normalised onto `points`
/// points (normalise_to_cycle()), with their statistics. A column is cut by its own side's
/// cycles only (column_side()); the other side's curves of it are NaN.
inline std::array<SideCycles, 2> cut_cycles(const Table& table,
                                            const std::vector<std::size_t>& columns,
                                            int first_frame, const std::vector<GaitEvent>& events,
                                            std::size_t points) {
  std::array<SideCycles, 2> out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int s = 0; s < 2; ++s) {
    SideCycles& side = out[static_cast<std::size_t>(s)];
    side.cycles = gait_cycles(events, s == 0 ? Side::Left : Side::Right);
    const ColumnSide mine = s == 0 ? ColumnSide::Left : ColumnSide::Right;
    for (const GaitCycle& c : side.cycles) {
      std::vector<std::vector<double>> per_column;
      for (std::size_t k : columns) {
        const ColumnSide cs = column_side(table.names.at(k));
        per_column.push_back(cs == mine || cs == ColumnSide::Both
                                 ? normalise_to_cycle(table.columns[k], first_frame, c, points)
                                 : std::vector<double>(points, nan));
      }
      side.curves.push_back(std::move(per_column));
    }
    for (std::size_t k = 0; k < columns.size(); ++k) {
      std::vector<std::vector<double>> v;
      for (const auto& cyc : side.curves) v.push_back(cyc[k]);
      side.stats.push_back(v.empty() ? CurveStats{std::vector<double>(points, nan),
                                                  std::vector<double>(points, nan),
                                                  std::vector<std::size_t>(points, 0)}
                                     : curve_stats(v));
    }
  }
  return out;
}

}  // namespace gaitkin
