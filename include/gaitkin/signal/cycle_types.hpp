/// @file signal/cycle_types.hpp
/// Gait events, gait cycles, spatiotemporal parameters and cycle statistics as data: the types
/// that statistics, norms and reports read, with the small functions on them (a side's cycles
/// from its events, the mean and SD across cycles), without event detection or any trial
/// access. signal/events.hpp and signal/cycles.hpp include it; a header that only carries
/// their results (stats/norms.hpp, io/report.hpp) includes this one alone, and does not
/// compile the detection, the filters or the gap fill (docs/performance.md, "Header compile
/// cost").
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/side.hpp"

namespace gaitkin {

/// The two gait events.
enum class GaitEventType { FootStrike, FootOff };

/// Where a gait event came from.
enum class EventSource {
  Markers,     ///< detected from the markers (detect_gait_events(), Zeni et al. 2008)
  Stored,      ///< the trial's EVENT group
  Plate,       ///< a force plate's vertical force crossing a threshold (force_plate_events())
  Propagated,  ///< matched from another event's foot-marker pattern (propagate_events())
  Switch,      ///< an analog foot switch changing state (foot_switch_events())
};

/// "markers", "stored", "plate": the `source` column of `gaitkin events`.
inline const char* event_source_name(EventSource s) {
  return s == EventSource::Stored       ? "stored"
         : s == EventSource::Plate      ? "plate"
         : s == EventSource::Propagated ? "propagated"
         : s == EventSource::Switch     ? "switch"
                                        : "markers";
}

/// One gait event.
struct GaitEvent {
  Side side = Side::Left;
  GaitEventType type = GaitEventType::FootStrike;
  double frame = 0;  ///< file frame number, possibly fractional
  EventSource source = EventSource::Markers;
};

/// "Foot Strike" / "Foot Off", as Vicon writes the event label.
inline const char* event_label(GaitEventType t) {
  return t == GaitEventType::FootStrike ? "Foot Strike" : "Foot Off";
}

/// Time of a frame number on the C3D EVENT clock: (frame - 1) / rate seconds, frame 1 at 0 s.
/// Not the tables' `time` column, which starts at the trial's first frame
/// (Trial::time_since_first_frame()).
inline double c3d_event_time(double frame, double rate) { return (frame - 1.0) / rate; }
/// Frame number of a C3D EVENT time: time * rate + 1.
inline double frame_of_c3d_event_time(double time_s, double rate) { return time_s * rate + 1.0; }

namespace detail {
inline void sort_events(std::vector<GaitEvent>& e) {
  std::stable_sort(e.begin(), e.end(),
                   [](const GaitEvent& a, const GaitEvent& b) { return a.frame < b.frame; });
}
}  // namespace detail

/// A gait cycle of one side: from a foot strike to the next foot strike of the same side,
/// with the events inside it (NaN where the trial has none).
struct GaitCycle {
  Side side = Side::Left;
  double start_frame = 0;                                                     ///< foot strike
  double end_frame = 0;                                                       ///< next foot strike
  double foot_off_frame = std::numeric_limits<double>::quiet_NaN();           ///< same side
  double opposite_foot_off_frame = std::numeric_limits<double>::quiet_NaN();  ///< first
  double opposite_foot_strike_frame = std::numeric_limits<double>::quiet_NaN();  ///< first
  /// Cycle length in frames.
  double frames() const { return end_frame - start_frame; }
};

/// The cycles of one side: each pair of consecutive foot strikes of that side, with the first
/// foot off of that side between them and the first opposite foot off and foot strike after
/// the start (inside the cycle). Events need not be sorted.
inline std::vector<GaitCycle> gait_cycles(const std::vector<GaitEvent>& events, Side side) {
  std::vector<GaitEvent> e(events);
  detail::sort_events(e);
  std::vector<double> strikes;
  for (const auto& g : e)
    if (g.side == side && g.type == GaitEventType::FootStrike) strikes.push_back(g.frame);
  std::vector<GaitCycle> out;
  for (std::size_t k = 0; k + 1 < strikes.size(); ++k) {
    GaitCycle c;
    c.side = side;
    c.start_frame = strikes[k];
    c.end_frame = strikes[k + 1];
    if (!(c.end_frame > c.start_frame)) continue;  // two strikes in one frame: no cycle
    auto first_in = [&](Side s, GaitEventType t, double from) {
      for (const auto& g : e)
        if (g.side == s && g.type == t && g.frame > from && g.frame < c.end_frame) return g.frame;
      return std::numeric_limits<double>::quiet_NaN();
    };
    c.foot_off_frame = first_in(side, GaitEventType::FootOff, c.start_frame);
    c.opposite_foot_off_frame = first_in(opposite(side), GaitEventType::FootOff, c.start_frame);
    c.opposite_foot_strike_frame =
        first_in(opposite(side), GaitEventType::FootStrike, c.start_frame);
    out.push_back(c);
  }
  return out;
}

/// Spatiotemporal parameters of one cycle (lengths in mm, times in s).
struct SpatiotemporalCycle {
  Side side = Side::Left;
  double start_frame = 0, end_frame = 0;
  double stride_time_s = 0, cadence_steps_per_min = 0;
  double stride_length_mm = 0, walking_speed_mm_s = 0;
  double step_length_mm = 0, step_time_s = 0;
  double stance_pct = 0, swing_pct = 0;
  double double_support_s = 0, double_support_pct = 0;
};

/// The parameters of a side's cycles and their means (NaN skipped; NaN when none).
struct SpatiotemporalSide {
  std::vector<SpatiotemporalCycle> cycles;
  SpatiotemporalCycle mean;  ///< start_frame/end_frame of the mean are NaN
};

/// Spatiotemporal parameters of both sides.
struct Spatiotemporal {
  SpatiotemporalSide left, right;
  std::string left_marker, right_marker;  ///< the heel (or ankle) markers used for lengths
  Eigen::Vector3d progression = Eigen::Vector3d::Zero();
};

/// The spatiotemporal parameters by the names gaitkin writes them under (`gaitkin cycles
/// --summary`, the batch database, norms), in report order.
inline constexpr std::size_t kSpatiotemporalParameterCount = 10;
inline const std::array<std::pair<const char*, double SpatiotemporalCycle::*>,
                        kSpatiotemporalParameterCount>&
spatiotemporal_parameters() {
  static const std::array<std::pair<const char*, double SpatiotemporalCycle::*>,
                          kSpatiotemporalParameterCount>
      p = {{
          {"walking_speed_mm_per_s", &SpatiotemporalCycle::walking_speed_mm_s},
          {"cadence_steps_per_min", &SpatiotemporalCycle::cadence_steps_per_min},
          {"stride_length_mm", &SpatiotemporalCycle::stride_length_mm},
          {"stride_time_s", &SpatiotemporalCycle::stride_time_s},
          {"step_length_mm", &SpatiotemporalCycle::step_length_mm},
          {"step_time_s", &SpatiotemporalCycle::step_time_s},
          {"stance_pct", &SpatiotemporalCycle::stance_pct},
          {"swing_pct", &SpatiotemporalCycle::swing_pct},
          {"double_support_s", &SpatiotemporalCycle::double_support_s},
          {"double_support_pct", &SpatiotemporalCycle::double_support_pct},
      }};
  return p;
}

/// Mean and SD per normalised point.
struct CurveStats {
  std::vector<double> mean;    ///< NaN where no curve has a value
  std::vector<double> sd;      ///< sample SD (n - 1); NaN where fewer than two values
  std::vector<std::size_t> n;  ///< curves with a value at the point
};

/// Mean and sample SD across curves (cycles), point by point, skipping NaN. All curves must
/// have the same length (InvalidArgument otherwise).
inline CurveStats curve_stats(const std::vector<std::vector<double>>& curves) {
  CurveStats s;
  if (curves.empty()) return s;
  const std::size_t m = curves.front().size();
  s.mean.assign(m, 0.0);
  s.sd.assign(m, 0.0);
  s.n.assign(m, 0);
  for (const auto& c : curves) detail::check_size("curve_stats curve length", m, c.size());
  for (std::size_t k = 0; k < m; ++k) {
    double sum = 0;
    for (const auto& c : curves)
      if (std::isfinite(c[k])) {
        sum += c[k];
        ++s.n[k];
      }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.mean[k] = s.n[k] ? sum / static_cast<double>(s.n[k]) : nan;
    double ss = 0;
    for (const auto& c : curves)
      if (std::isfinite(c[k])) ss += (c[k] - s.mean[k]) * (c[k] - s.mean[k]);
    s.sd[k] = s.n[k] > 1 ? std::sqrt(ss / static_cast<double>(s.n[k] - 1)) : nan;
  }
  return s;
}

/// Statistics across trials, as the thesis averages ten trials per subject: the mean of the
/// trials' mean curves and the SD between them (each trial weighs the same whatever its
/// cycle count); n counts the trials with a value at the point.
inline CurveStats across_trials(const std::vector<CurveStats>& trials) {
  std::vector<std::vector<double>> means;
  for (const auto& t : trials) means.push_back(t.mean);
  return curve_stats(means);
}

/// Which side's cycles cut a column, by Plug-in-Gait's names: an L or R followed by an
/// upper-case letter is that side's ("LHipAngles_X", "RKneeMoment_Y"); any other name
/// ("CentreOfMass_X") is cut by both sides' cycles.
enum class ColumnSide { Left, Right, Both };

inline ColumnSide column_side(const std::string& name) {
  if (name.size() >= 2 && (name[0] == 'L' || name[0] == 'R') && name[1] >= 'A' && name[1] <= 'Z')
    return name[0] == 'L' ? ColumnSide::Left : ColumnSide::Right;
  return ColumnSide::Both;
}

/// One side's cycles of a table (cut_cycles()).
struct SideCycles {
  std::vector<GaitCycle> cycles;
  /// [cycle][column][point]: the columns normalised onto each cycle; all NaN for a column of
  /// the other side
  std::vector<std::vector<std::vector<double>>> curves;
  std::vector<CurveStats> stats;  ///< [column]: mean and SD over the cycles (NaN: no cycle)
};

}  // namespace gaitkin
