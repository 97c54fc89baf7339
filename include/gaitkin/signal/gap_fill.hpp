/// @file signal/gap_fill.hpp
/// Filling gaps in marker trajectories: a cubic spline through the valid samples around a
/// short gap, and the rigid-body fill from three or more other markers of the same segment
/// (the two fills Vicon Nexus users know), with a per-marker report of what was filled.
///
/// A gap is a run of frames in which a marker is missing (any coordinate NaN). Only interior
/// gaps are filled (valid samples on both sides); gaps touching the first or last frame are
/// never extrapolated and are reported as left.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/rigid_fit.hpp"
#include "gaitkin/signal/spline.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin {

/// A run of missing frames: frame indices [first, first + length) (0-based).
struct Gap {
  std::size_t first = 0;
  std::size_t length = 0;
};

/// How a gap was filled, or why it was left.
enum class GapOutcome {
  SplineFilled,  ///< filled by the cubic spline through the neighbouring valid samples
  RigidFilled,   ///< filled from the other markers of the segment (Soderkvist & Wedin 1993)
  TooLong,       ///< longer than the maximum gap length: left as NaN
  AtEdge,        ///< touches the first or last frame: never extrapolated, left as NaN
  NoDonors       ///< rigid fill: some frames lack a donor marker or a reference frame
};

/// One gap of a marker and what happened to it.
struct GapRecord {
  Gap gap;
  GapOutcome outcome = GapOutcome::TooLong;
  std::size_t filled_frames = 0;  ///< frames of this gap that now hold a value
};

/// What was done to one marker.
struct MarkerFillReport {
  std::string label;
  std::vector<GapRecord> gaps;  ///< every gap the marker had, in frame order
  /// Frames filled, over all gaps.
  std::size_t filled_frames() const {
    std::size_t n = 0;
    for (const auto& g : gaps) n += g.filled_frames;
    return n;
  }
  /// Frames still missing, over all gaps.
  std::size_t missing_frames() const {
    std::size_t n = 0;
    for (const auto& g : gaps) n += g.gap.length - g.filled_frames;
    return n;
  }
};

/// What a fill did, marker by marker (markers without gaps are not listed).
struct GapFillReport {
  std::vector<MarkerFillReport> markers;
  /// Frames filled over all markers.
  std::size_t filled_frames() const {
    std::size_t n = 0;
    for (const auto& m : markers) n += m.filled_frames();
    return n;
  }
};

/// Options of the spline fill.
struct SplineFillOptions {
  std::size_t max_gap_frames = 10;  ///< longer gaps are left as NaN (Vicon's default is 10)
  std::size_t context_frames = 10;  ///< valid samples taken on each side of a gap as knots
  SplineBoundary boundary = SplineBoundary::NotAKnot;
};

/// The runs of non-finite samples of a signal, in order.
inline std::vector<Gap> find_gaps(const std::vector<double>& x) {
  std::vector<Gap> gaps;
  for (std::size_t i = 0; i < x.size();) {
    if (std::isfinite(x[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < x.size() && !std::isfinite(x[j])) ++j;
    gaps.push_back({i, j - i});
    i = j;
  }
  return gaps;
}

namespace detail {

/// Frames in which point `p` is missing (any coordinate non-finite), as 1 / NaN per frame.
inline std::vector<double> visibility(const Trial& trial, std::size_t p) {
  std::vector<double> v(trial.frame_count());
  for (std::size_t f = 0; f < v.size(); ++f)
    v[f] = trial.point(f, p).allFinite() ? 1.0 : std::numeric_limits<double>::quiet_NaN();
  return v;
}

/// Knot indices for a gap: up to `context` valid samples before it and after it, nearest
/// first, skipping over other missing samples (which then do not become knots).
inline std::vector<std::size_t> context_knots(const std::vector<double>& valid, const Gap& g,
                                              std::size_t context) {
  std::vector<std::size_t> before, after;
  for (std::size_t i = g.first; i-- > 0 && before.size() < context;)
    if (std::isfinite(valid[i])) before.push_back(i);
  for (std::size_t i = g.first + g.length; i < valid.size() && after.size() < context; ++i)
    if (std::isfinite(valid[i])) after.push_back(i);
  std::reverse(before.begin(), before.end());
  before.insert(before.end(), after.begin(), after.end());
  return before;
}

}  // namespace detail

/// Fills the short interior gaps of one signal by a cubic spline (CubicSpline, scipy's
/// not-a-knot by default) through up to `context_frames` valid samples on each side of the
/// gap, sample i at time i. Gaps longer than `max_gap_frames` and gaps at either end stay NaN;
/// no valid sample is changed. Returns one record per gap.
inline std::vector<GapRecord> spline_fill(std::vector<double>& x,
                                          const SplineFillOptions& options = {}) {
  if (options.context_frames < 1)
    detail::throw_expected("spline fill context", "at least 1 frame per side", 0);
  std::vector<GapRecord> records;
  const std::vector<double> original(x);
  for (const Gap& g : find_gaps(original)) {
    GapRecord r{g, GapOutcome::SplineFilled, 0};
    if (g.first == 0 || g.first + g.length == x.size()) {
      r.outcome = GapOutcome::AtEdge;
    } else if (g.length > options.max_gap_frames) {
      r.outcome = GapOutcome::TooLong;
    } else {
      const auto knots = detail::context_knots(original, g, options.context_frames);
      std::vector<double> t, y;
      for (std::size_t k : knots) {
        t.push_back(static_cast<double>(k));
        y.push_back(original[k]);
      }
      const CubicSpline s(t, y, options.boundary);
      for (std::size_t i = g.first; i < g.first + g.length; ++i) x[i] = s(static_cast<double>(i));
      r.filled_frames = g.length;
    }
    records.push_back(r);
  }
  return records;
}

/// Spline fill of every marker of a trial (PointKind::Marker), coordinate by coordinate over
/// the frames where the marker is missing; model outputs are left alone. A marker missing in
/// a frame has all three coordinates NaN afterwards or all three filled.
inline GapFillReport spline_fill_gaps(Trial& trial, const SplineFillOptions& options = {}) {
  trial.validate();
  GapFillReport report;
  const std::size_t frames = trial.frame_count();
  for (std::size_t p = 0; p < trial.point_count(); ++p) {
    if (trial.kinds[p] != PointKind::Marker) continue;
    const std::vector<double> valid = detail::visibility(trial, p);
    MarkerFillReport m;
    m.label = trial.labels[p];
    for (int a = 0; a < 3; ++a) {
      std::vector<double> x(frames);
      for (std::size_t f = 0; f < frames; ++f)
        x[f] = std::isfinite(valid[f]) ? trial.point(f, p)[a]
                                       : std::numeric_limits<double>::quiet_NaN();
      auto records = spline_fill(x, options);
      for (std::size_t f = 0; f < frames; ++f)
        if (!std::isfinite(valid[f])) trial.point(f, p)[a] = x[f];
      if (a == 0) m.gaps = std::move(records);
    }
    if (!m.gaps.empty()) report.markers.push_back(std::move(m));
  }
  return report;
}

/// Options of the rigid-body fill.
struct RigidFillOptions {
  /// Longer gaps are left as NaN; the default fills gaps of any length.
  std::size_t max_gap_frames = std::numeric_limits<std::size_t>::max();
};

/// Rigid-body fill of marker `target` from `donors` (three or more other markers of the same
/// segment). Reference frames are those where the target and every donor are visible. For a
/// frame of a gap with all donors visible, the nearest reference frame before the gap and the
/// nearest after it each give a prediction: the target carried by the donors' rigid motion
/// from that reference frame to this one (fit_rigid_transform). With both, the predictions
/// are blended linearly in time (weight of the earlier one falls from 1 to 0 across the
/// gap), so the fill meets the measured trajectory at both ends; with one, that one is used.
/// Frames without every donor or without a reference frame stay NaN (GapOutcome::NoDonors;
/// filled_frames says how many were filled). On an exactly rigid cluster the fill is exact.
inline MarkerFillReport rigid_fill(Trial& trial, const std::string& target,
                                   const std::vector<std::string>& donors,
                                   const RigidFillOptions& options = {}) {
  trial.validate();
  if (donors.size() < 3)
    detail::throw_expected("rigid fill donors for " + target, "at least 3 markers", donors.size());
  const std::size_t pt = trial.index_of(target);
  std::vector<std::size_t> pd;
  for (const auto& d : donors) {
    pd.push_back(trial.index_of(d));
    if (pd.back() == pt)
      throw InvalidArgument("rigid fill of '" + target + "': the target cannot be its own donor");
  }
  const std::size_t frames = trial.frame_count(), n = pd.size();
  auto donors_visible = [&](std::size_t f) {
    for (std::size_t p : pd)
      if (!trial.point(f, p).allFinite()) return false;
    return true;
  };
  auto cluster = [&](std::size_t f) {
    Eigen::Matrix3Xd c(3, static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) c.col(static_cast<Eigen::Index>(k)) = trial.point(f, pd[k]);
    return c;
  };
  std::vector<bool> reference(frames);
  for (std::size_t f = 0; f < frames; ++f)
    reference[f] = trial.point(f, pt).allFinite() && donors_visible(f);
  MarkerFillReport report;
  report.label = trial.labels[pt];
  const std::vector<Gap> gaps = find_gaps(detail::visibility(trial, pt));
  for (const Gap& g : gaps) {
    GapRecord r{g, GapOutcome::RigidFilled, 0};
    if (g.length > options.max_gap_frames) {
      r.outcome = GapOutcome::TooLong;
      report.gaps.push_back(r);
      continue;
    }
    // Nearest reference frames before and after the gap.
    long before = -1, after = -1;
    for (std::size_t f = g.first; f-- > 0;)
      if (reference[f]) {
        before = static_cast<long>(f);
        break;
      }
    for (std::size_t f = g.first + g.length; f < frames; ++f)
      if (reference[f]) {
        after = static_cast<long>(f);
        break;
      }
    for (std::size_t f = g.first; f < g.first + g.length; ++f) {
      if (!donors_visible(f) || (before < 0 && after < 0)) continue;
      const Eigen::Matrix3Xd now = cluster(f);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double weight = 0;
      for (long ref : {before, after}) {
        if (ref < 0) continue;
        const auto fr = static_cast<std::size_t>(ref);
        const RigidTransform T = fit_rigid_transform(cluster(fr), now);
        if (!T.valid()) continue;
        const double dist = std::abs(static_cast<double>(f) - static_cast<double>(fr));
        const double span = before >= 0 && after >= 0 ? static_cast<double>(after - before) : 1.0;
        const double w = before >= 0 && after >= 0 ? 1.0 - dist / span : 1.0;
        sum += w * (T.R * trial.point(fr, pt) + T.t);
        weight += w;
      }
      if (!(weight > 0)) continue;
      trial.point(f, pt) = sum / weight;
      ++r.filled_frames;
    }
    if (r.filled_frames < g.length) r.outcome = GapOutcome::NoDonors;
    report.gaps.push_back(r);
  }
  return report;
}

/// Name of a gap outcome for reports: "spline", "rigid", "too long", "at edge", "no donors".
inline const char* gap_outcome_name(GapOutcome o) {
  switch (o) {
    case GapOutcome::SplineFilled:
      return "spline";
    case GapOutcome::RigidFilled:
      return "rigid";
    case GapOutcome::TooLong:
      return "too long";
    case GapOutcome::AtEdge:
      return "at edge";
    case GapOutcome::NoDonors:
      return "no donors";
  }
  return "?";
}

}  // namespace gaitkin
