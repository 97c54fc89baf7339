/// @file signal/events.hpp
/// Gait events (foot strike, foot off per side) read from a trial's C3D EVENT group or
/// detected from the foot markers relative to the sacrum along the direction of progression
/// (Zeni, Richards & Higginson 2008, Gait & Posture 27(4):710-714), from force plates and
/// foot switches, and propagated between trials. The event and cycle types, and gait_cycles()
/// (one foot strike to the next of the same side), are in signal/cycle_types.hpp.
///
/// Frames are the file's own frame numbers (Trial::first_frame for the first sample) and may
/// be fractional; times follow the C3D EVENT convention, seconds with frame 1 at 0 s:
/// frame = time * rate + 1.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "gaitkin/detail/ascii.hpp"
#include "gaitkin/error.hpp"
#include "gaitkin/lab_vertical.hpp"
#include "gaitkin/side.hpp"
#include "gaitkin/signal/cycle_types.hpp"
#include "gaitkin/signal/filter.hpp"
#include "gaitkin/signal/gap_fill.hpp"
#include "gaitkin/travel_direction.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin {

/// The foot strikes and foot offs a trial stores (Trial::events, from the C3D EVENT group):
/// context "Left"/"Right" and label "Foot Strike"/"Foot Off" (case-insensitive); other events
/// ("General", "Event", ...) are skipped. Frame = time * rate + 1. Sorted by frame.
inline std::vector<GaitEvent> gait_events_from_trial(const Trial& trial) {
  trial.validate();
  std::vector<GaitEvent> out;
  for (const Event& e : trial.events) {
    const std::string c = detail::ascii_lower(e.context), l = detail::ascii_lower(e.label);
    if ((c != "left" && c != "right") || (l != "foot strike" && l != "foot off")) continue;
    GaitEvent g;
    g.side = c == "left" ? Side::Left : Side::Right;
    g.type = l == "foot strike" ? GaitEventType::FootStrike : GaitEventType::FootOff;
    g.frame = frame_of_c3d_event_time(e.time_s, trial.rate);
    g.source = EventSource::Stored;
    out.push_back(g);
  }
  detail::sort_events(out);
  return out;
}

/// Gait events as C3D EVENT entries (context, label, time = (frame - 1) / rate, Vicon's icon
/// ids 1 for a foot strike and 2 for a foot off, and its descriptions).
inline std::vector<Event> trial_events_from(const std::vector<GaitEvent>& events, double rate,
                                            const std::string& subject = {}) {
  std::vector<Event> out;
  for (const GaitEvent& g : events) {
    Event e;
    e.context = side_name(g.side);
    e.label = event_label(g.type);
    e.time_s = c3d_event_time(g.frame, rate);
    e.subject = subject;
    e.icon_id = g.type == GaitEventType::FootStrike ? 1 : 2;
    e.description = g.type == GaitEventType::FootStrike ? "The instant the heel strikes the ground"
                                                        : "The instant the toe leaves the ground";
    out.push_back(e);
  }
  return out;
}

/// Options of detect_gait_events().
struct EventDetectionOptions {
  /// Low-pass cut-off (Hz) applied to the foot-minus-sacrum signals before the extrema are
  /// sought (Butterworth, design order 2, zero phase, run by run); 0 for none. Skipped when
  /// the rate is too low for it (cut-off at or above 0.4 x rate).
  double cutoff_hz = 6.0;
  /// Gaps up to this many frames in the foot and sacrum signals are bridged by the spline
  /// fill before detection (the trial itself is not changed).
  std::size_t fill_gap_frames = 10;
  /// An extremum counts only if it is the largest (smallest) within this many seconds either
  /// side: shorter than half a stride of walking or running (strides last 0.7-1.4 s).
  double window_s = 0.25;
  /// ... and rises this far (mm) above the lowest (highest) value in that window, which
  /// rejects the noise of a standing subject.
  double min_excursion_mm = 40.0;
  /// The sacrum must travel this far (mm, horizontally) for its displacement to set the
  /// progression direction; otherwise (treadmill, walking on the spot) the pelvis's anterior
  /// direction is used.
  double min_travel_mm = 300.0;
  /// The lab's vertical as the caller knows it; nullopt: the trial's (Trial::up), else the
  /// data's (lab_vertical()). Checked against the pelvis and the force plates either way.
  std::optional<LabAxis> up;
};

/// How detect_gait_events() found its events: markers used and the progression direction.
struct EventDetectionInfo {
  std::string sacrum;                                     ///< "SACR" or "LPSI+RPSI"
  std::string left_strike_marker, left_off_marker;        ///< e.g. "LHEE" (or "LANK"), "LTOE"
  std::string right_strike_marker, right_off_marker;      ///< e.g. "RHEE" (or "RANK"), "RTOE"
  Eigen::Vector3d progression = Eigen::Vector3d::Zero();  ///< unit, horizontal
  bool from_travel = true;  ///< true: from the sacrum's travel; false: from the pelvis axis
  LabVertical vertical;     ///< the lab's vertical (progression is perpendicular to it)
};

/// Events detected by detect_gait_events().
struct EventDetection {
  std::vector<GaitEvent> events;  ///< sorted by frame
  EventDetectionInfo info;
};

namespace detail {

/// Position of point `p` per frame index, NaN where missing.
inline std::vector<Eigen::Vector3d> track(const Trial& t, std::size_t p) {
  std::vector<Eigen::Vector3d> v(t.frame_count());
  for (std::size_t f = 0; f < v.size(); ++f) v[f] = t.point(f, p);
  return v;
}

inline std::size_t visible_frames(const std::vector<Eigen::Vector3d>& v) {
  std::size_t n = 0;
  for (const auto& x : v) n += x.allFinite();
  return n;
}

/// Finds a marker by name, returning nullopt when absent or never visible.
inline std::optional<std::size_t> visible_marker(const Trial& t, const std::string& name) {
  const auto i = t.find(name);
  if (!i) return std::nullopt;
  for (std::size_t f = 0; f < t.frame_count(); ++f)
    if (t.point(f, *i).allFinite()) return i;
  return std::nullopt;
}

/// Local extrema (maxima of x) that dominate a window of +-w samples and rise `excursion`
/// above its lowest value, refined to a fractional index by the parabola through the
/// extremum and its two neighbours.
inline std::vector<double> dominant_maxima(const std::vector<double>& x, std::size_t w,
                                           double excursion) {
  std::vector<double> out;
  const std::size_t n = x.size();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (!std::isfinite(x[i - 1]) || !std::isfinite(x[i]) || !std::isfinite(x[i + 1])) continue;
    if (!(x[i] > x[i - 1] && x[i] >= x[i + 1])) continue;
    bool dominant = true;
    double lowest = x[i];
    for (std::size_t j = i >= w ? i - w : 0; j <= std::min(n - 1, i + w) && dominant; ++j) {
      if (!std::isfinite(x[j])) continue;
      if (x[j] > x[i] || (x[j] == x[i] && j < i)) dominant = false;
      lowest = std::min(lowest, x[j]);
    }
    if (!dominant || !(x[i] - lowest >= excursion)) continue;
    const double a = x[i - 1], b = x[i], c = x[i + 1];
    const double den = a - 2 * b + c;
    const double offset = den != 0 ? 0.5 * (a - c) / den : 0.0;
    out.push_back(static_cast<double>(i) + std::clamp(offset, -0.5, 0.5));
  }
  return out;
}

}  // namespace detail

/// The horizontal direction of walking in a trial, as detect_gait_events() uses it (see there).
/// Throws InvalidArgument when the trial has neither SACR nor both PSIS markers.
inline EventDetectionInfo progression_direction(const Trial& trial,
                                                const EventDetectionOptions& options = {}) {
  trial.validate();
  EventDetectionInfo info;
  const auto sacr = detail::visible_marker(trial, "SACR");
  const auto lpsi = detail::visible_marker(trial, "LPSI"),
             rpsi = detail::visible_marker(trial, "RPSI");
  std::vector<Eigen::Vector3d> s;
  std::vector<Eigen::Vector3d> psis;
  if (lpsi && rpsi) {
    const auto l = detail::track(trial, *lpsi), r = detail::track(trial, *rpsi);
    for (std::size_t f = 0; f < l.size(); ++f) psis.push_back(0.5 * (l[f] + r[f]));
  }
  if (sacr && (psis.empty() || detail::visible_frames(detail::track(trial, *sacr)) >=
                                   detail::visible_frames(psis))) {
    s = detail::track(trial, *sacr);
    info.sacrum = "SACR";
  } else if (!psis.empty()) {
    s = psis;
    info.sacrum = "LPSI+RPSI";
  } else {
    throw InvalidArgument(
        "gait event detection: expected a SACR marker or both LPSI and RPSI, got neither");
  }
  const auto lasi = detail::visible_marker(trial, "LASI"),
             rasi = detail::visible_marker(trial, "RASI");
  const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  const auto facing = [&](std::size_t f) -> Eigen::Vector3d {
    if (!lasi || !rasi) return nan;
    return 0.5 * (trial.point(f, *lasi) + trial.point(f, *rasi)) - s[f];
  };
  LabVerticalOptions vertical;
  vertical.stated = options.up;
  info.vertical = lab_vertical(trial, vertical);
  TravelDirectionOptions opt;
  opt.min_travel_mm = options.min_travel_mm;
  opt.up = info.vertical.up.vector();
  const TravelDirection w = travel_direction(
      s.size(), [&](std::size_t f) { return s[f]; }, facing, opt);
  if (!(w.direction.norm() > 0))
    throw InvalidArgument(detail::concat(
        "gait event detection: expected the sacrum to travel more than ", options.min_travel_mm,
        " mm or LASI and RASI to give the pelvis's direction, got ",
        std::isfinite(w.travel_mm) ? w.travel_mm : 0.0, " mm and no ASIS markers"));
  info.progression = w.direction.normalized();
  info.from_travel = w.from_travel;
  return info;
}

/// Detects foot strikes and foot offs from the markers after Zeni et al. (2008): with S the
/// sacrum (SACR, or the midpoint of LPSI and RPSI when that is visible in more frames) and d
/// the horizontal unit direction of progression,
///   foot strike = maximum of (heel - S) . d (the heel furthest ahead of the pelvis),
///   foot off    = minimum of (toe - S) . d  (the toe furthest behind).
/// The heel marker is LHEE/RHEE, or LANK/RANK on a side whose trial has no visible heel
/// marker (older Plug-in-Gait marker sets); the toe marker LTOE/RTOE. d is the horizontal
/// part of the sacrum's displacement from its first to its last visible frame when it
/// travels more than `min_travel_mm`, else the mean horizontal direction from the sacrum to
/// the ASIS midpoint (treadmill); horizontal and vertical as lab_vertical() decides them.
/// The signals are gap-bridged and low-passed as `options` say; an extremum must dominate
/// +-window_s and exceed min_excursion_mm; its frame is refined by a parabola through three
/// samples. A side without its toe or heel/ankle marker gets no events of that kind.
inline EventDetection detect_gait_events(const Trial& trial,
                                         const EventDetectionOptions& options = {}) {
  EventDetection out;
  out.info = progression_direction(trial, options);
  const Eigen::Vector3d d = out.info.progression;
  std::vector<Eigen::Vector3d> s;
  if (out.info.sacrum == "SACR") {
    s = detail::track(trial, trial.index_of("SACR"));
  } else {
    const auto l = detail::track(trial, trial.index_of("LPSI"));
    const auto r = detail::track(trial, trial.index_of("RPSI"));
    for (std::size_t f = 0; f < l.size(); ++f) s.push_back(0.5 * (l[f] + r[f]));
  }
  const std::size_t frames = trial.frame_count();
  const bool filter = options.cutoff_hz > 0 && options.cutoff_hz < 0.4 * trial.rate;
  const auto w = static_cast<std::size_t>(std::max(1.0, std::round(options.window_s * trial.rate)));
  SplineFillOptions fill;
  fill.max_gap_frames = options.fill_gap_frames;
  // sign = +1: maxima of (marker - S).d; -1: minima.
  auto extrema = [&](std::size_t marker, double sign) {
    const auto m = detail::track(trial, marker);
    std::vector<double> x(frames);
    for (std::size_t f = 0; f < frames; ++f) x[f] = sign * (m[f] - s[f]).dot(d);
    if (options.fill_gap_frames > 0) spline_fill(x, fill);
    if (filter) x = filter_runs(butterworth_sos(2, options.cutoff_hz, trial.rate), x);
    return detail::dominant_maxima(x, w, options.min_excursion_mm);
  };
  for (Side side : {Side::Left, Side::Right}) {
    const std::string p = side == Side::Left ? "L" : "R";
    auto strike = detail::visible_marker(trial, p + "HEE");
    std::string strike_name = p + "HEE";
    if (!strike) {
      strike = detail::visible_marker(trial, p + "ANK");
      strike_name = p + "ANK";
    }
    const auto toe = detail::visible_marker(trial, p + "TOE");
    if (strike)
      for (double i : extrema(*strike, +1.0))
        out.events.push_back({side, GaitEventType::FootStrike,
                              static_cast<double>(trial.first_frame) + i, EventSource::Markers});
    if (toe)
      for (double i : extrema(*toe, -1.0))
        out.events.push_back({side, GaitEventType::FootOff,
                              static_cast<double>(trial.first_frame) + i, EventSource::Markers});
    (side == Side::Left ? out.info.left_strike_marker : out.info.right_strike_marker) =
        strike ? strike_name : std::string();
    (side == Side::Left ? out.info.left_off_marker : out.info.right_off_marker) =
        toe ? p + "TOE" : std::string();
  }
  detail::sort_events(out.events);
  return out;
}

/// The foot strike and foot off of one contact on a force plate, as Vicon detects them: on the
/// analog samples of the plate's vertical (normal) force, the strike is the first sample above
/// `threshold_N` of the run of samples above it that holds `peak_sample`, the foot off the first
/// sample at or below it after the run; a sample k of the trial is at frame first_frame +
/// k / samples_per_frame (no interpolation). No strike when the run starts at the first sample,
/// no foot off when it lasts to the last (the foot was already, or still, on the plate). With
/// 20 N this reproduces the four plate events of c3d.org's gait-pig.c3d exactly, to the analog
/// sample; docs/kinetics.md has the evidence and the other files.
inline std::vector<GaitEvent> force_plate_events(const std::vector<double>& normal_force_N,
                                                 std::size_t peak_sample,
                                                 std::size_t samples_per_frame, int first_frame,
                                                 Side side, double threshold_N = 20.0) {
  std::vector<GaitEvent> out;
  const std::size_t n = normal_force_N.size();
  if (samples_per_frame == 0 || peak_sample >= n || !(normal_force_N[peak_sample] > threshold_N))
    return out;
  std::size_t a = peak_sample, b = peak_sample;
  while (a > 0 && normal_force_N[a - 1] > threshold_N) --a;
  while (b + 1 < n && normal_force_N[b + 1] > threshold_N) ++b;
  const auto frame = [&](std::size_t k) {
    return static_cast<double>(first_frame) +
           static_cast<double>(k) / static_cast<double>(samples_per_frame);
  };
  if (a > 0) out.push_back({side, GaitEventType::FootStrike, frame(a), EventSource::Plate});
  if (b + 1 < n) out.push_back({side, GaitEventType::FootOff, frame(b + 1), EventSource::Plate});
  return out;
}

/// What foot_switch_events() found in a channel.
struct FootSwitchReading {
  std::vector<GaitEvent> events;
  double low = 0, high = 0;  ///< the channel's two levels (5th and 95th percentiles)
  double noise = 0;          ///< robust sample-to-sample noise (SD units of the channel)
  bool contact_high = true;  ///< which level is the foot on the ground
  std::string problem;       ///< why the channel gives no events (empty when it does)
};

/// Gait events from an analog foot switch (`samples`: one channel at `samples_per_frame` per
/// frame). The channel must have two levels: low and high are its 5th and 95th percentiles,
/// and their difference must exceed 20 times the sample-to-sample noise (the median absolute
/// difference of consecutive samples x 1.4826 / sqrt 2), else `problem` says the channel carries
/// no contact signal. Contact is the level the channel spends more samples at (stance is about
/// 60 % of a walking cycle), so either wiring works; a state changes when the signal crosses the
/// far third of the range (hysteresis), and the event is the first sample of the new state, at
/// frame first_frame + sample / samples_per_frame. Checked on synthetic switches
/// (tests/test_events.cpp); c3d.org's gait-pig.c3d has LFS and RFS channels that hold constant
/// levels with no edge at any event (docs/signals.md).
inline FootSwitchReading foot_switch_events(const std::vector<double>& samples,
                                            std::size_t samples_per_frame, int first_frame,
                                            Side side) {
  FootSwitchReading r;
  std::vector<double> v;
  for (double x : samples)
    if (std::isfinite(x)) v.push_back(x);
  if (v.size() < 10 || samples_per_frame == 0) {
    r.problem = "too few finite samples";
    return r;
  }
  auto pct = [&](double q) {
    std::vector<double> w = v;
    const auto k = static_cast<std::size_t>(q * static_cast<double>(w.size() - 1));
    std::nth_element(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(k), w.end());
    return w[k];
  };
  r.low = pct(0.05);
  r.high = pct(0.95);
  std::vector<double> d;
  for (std::size_t k = 1; k < samples.size(); ++k)
    if (std::isfinite(samples[k]) && std::isfinite(samples[k - 1]))
      d.push_back(std::abs(samples[k] - samples[k - 1]));
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  r.noise = d.empty() ? 0.0 : d[d.size() / 2] * 1.4826 / std::sqrt(2.0);
  const double range = r.high - r.low;
  if (!(range > 20.0 * r.noise) || !(range > 0)) {
    r.problem = detail::concat("no contact signal: its levels differ by ", range,
                               " against a sample-to-sample noise of ", r.noise);
    return r;
  }
  const double mid = 0.5 * (r.low + r.high);
  std::size_t above = 0;
  for (double x : v) above += x > mid;
  r.contact_high = 2 * above >= v.size();
  const double on = r.contact_high ? r.low + 2 * range / 3 : r.high - 2 * range / 3;
  const double off = r.contact_high ? r.low + range / 3 : r.high - range / 3;
  const auto in_contact = [&](double x) { return r.contact_high ? x >= on : x <= on; };
  const auto left_contact = [&](double x) { return r.contact_high ? x <= off : x >= off; };
  // The state of the first finite sample.
  std::size_t k0 = 0;
  while (k0 < samples.size() && !std::isfinite(samples[k0])) ++k0;
  bool contact = r.contact_high ? samples[k0] > mid : samples[k0] < mid;
  for (std::size_t k = k0 + 1; k < samples.size(); ++k) {
    const double x = samples[k];
    if (!std::isfinite(x)) continue;
    const double frame = static_cast<double>(first_frame) +
                         static_cast<double>(k) / static_cast<double>(samples_per_frame);
    if (!contact && in_contact(x)) {
      contact = true;
      r.events.push_back({side, GaitEventType::FootStrike, frame, EventSource::Switch});
    } else if (contact && left_contact(x)) {
      contact = false;
      r.events.push_back({side, GaitEventType::FootOff, frame, EventSource::Switch});
    }
  }
  return r;
}

/// `primary` events with those of `secondary` that no primary event of the same side and type
/// lies within `tolerance_frames` of, sorted by frame: how `gaitkin events` lets force-plate
/// events replace the marker rule's events of the same steps.
inline std::vector<GaitEvent> merge_events(std::vector<GaitEvent> primary,
                                           const std::vector<GaitEvent>& secondary,
                                           double tolerance_frames) {
  const std::size_t n = primary.size();
  for (const GaitEvent& e : secondary) {
    bool covered = false;
    for (std::size_t i = 0; i < n && !covered; ++i)
      covered = primary[i].side == e.side && primary[i].type == e.type &&
                std::abs(primary[i].frame - e.frame) <= tolerance_frames;
    if (!covered) primary.push_back(e);
  }
  detail::sort_events(primary);
  return primary;
}

/// Options of propagate_events().
struct EventPropagationOptions {
  double half_window_s = 0.16;  ///< the template: the foot markers +-this around the event
  double max_cost = 0.05;       ///< a match's mean squared difference (signals in SD units)
  double min_lag_s = 0.4;       ///< a match this far from its source at least (not the event)
  double min_present = 0.5;     ///< the fraction of the template both signals must have
  /// Also search each source's pattern on the other foot's markers (gait-pig-nz's left foot
  /// offs have no left source).
  bool cross_side = false;
  /// Keep a propagated event only after the first source strike of its own side (Nexus's
  /// "only after existing"), else after the first source strike of either side.
  bool after_same_side = true;
  /// Match the markers' vertical velocity instead of their height: on stairs the height
  /// changes by a step from cycle to cycle and nothing matches (Movement_trial).
  bool vertical_velocity = false;
  std::string prefix;  ///< subject prefix of the foot markers
};

namespace detail {

/// Linear interpolation of x at fractional index t; NaN outside or next to a gap.
inline double sample_at(const std::vector<double>& x, double t) {
  if (!(t >= 0) || !(t <= static_cast<double>(x.size() - 1))) return std::nan("");
  const auto i = static_cast<std::size_t>(std::floor(t));
  if (i + 1 >= x.size()) return x[i];
  const double u = t - static_cast<double>(i);
  return (1 - u) * x[i] + u * x[i + 1];
}

/// A side's foot signals for matching: for each of HEE, ANK, TOE present, its height and its
/// forward velocity (central differences along `forward`), each in SD units over the trial.
inline std::vector<std::vector<double>> foot_signals(const Trial& trial, Side side,
                                                     const std::string& prefix,
                                                     const Eigen::Vector3d& up,
                                                     const Eigen::Vector3d& forward,
                                                     bool vertical_velocity) {
  std::vector<std::vector<double>> out;
  const std::size_t n = trial.frame_count();
  const std::string p = prefix + (side == Side::Left ? "L" : "R");
  for (const char* m : {"HEE", "ANK", "TOE"}) {
    const std::optional<std::size_t> i = trial.find(p + m);
    if (!i) continue;
    std::vector<double> z(n, std::nan("")), v(n, std::nan(""));
    if (!vertical_velocity)
      for (std::size_t f = 0; f < n; ++f) z[f] = up.dot(trial.point(f, *i));
    for (std::size_t f = 1; f + 1 < n; ++f) {
      const Eigen::Vector3d d =
          Eigen::Vector3d(trial.point(f + 1, *i)) - Eigen::Vector3d(trial.point(f - 1, *i));
      v[f] = forward.dot(d) * 0.5 * trial.rate;
      if (vertical_velocity) z[f] = up.dot(d) * 0.5 * trial.rate;
    }
    for (std::vector<double>* x : {&z, &v}) {
      double sum = 0, sum2 = 0;
      std::size_t k = 0;
      for (double a : *x)
        if (std::isfinite(a)) {
          sum += a;
          sum2 += a * a;
          ++k;
        }
      if (k < 2) continue;
      const double mean = sum / static_cast<double>(k);
      const double sd = std::sqrt(std::max(0.0, sum2 / static_cast<double>(k) - mean * mean));
      if (!(sd > 0)) continue;
      for (double& a : *x) a = (a - mean) / sd;
      out.push_back(*x);
    }
  }
  return out;
}

}  // namespace detail

/// Events propagated from `sources` (force-plate events, typically) to the other cycles of the
/// trial, as Nexus's "autocorrelate events" does: each source's pattern, the height and forward
/// velocity of the foot's markers (HEE, ANK, TOE, whichever exist; each in SD units over the
/// trial) within +-half_window_s of it, is slid over the trial frame by frame; a local minimum
/// of the mean squared difference below max_cost, at least min_lag_s from the source and with
/// min_present of the samples, refined by a parabola, is an event of the source's side and
/// kind. Matches of several sources for the same event (within 0.25 s) keep the lowest cost.
/// On c3d.org's gait-pig.c3d, from its four plate events, this finds its five stored off-plate
/// events within 10.4 ms and nothing else (docs/signals.md). The progression and the vertical
/// are progression_direction()'s.
inline std::vector<GaitEvent> propagate_events(const Trial& trial,
                                               const std::vector<GaitEvent>& sources,
                                               const EventPropagationOptions& options = {},
                                               const EventDetectionOptions& detection = {}) {
  std::vector<GaitEvent> out;
  if (sources.empty()) return out;
  const EventDetectionInfo info = progression_direction(trial, detection);
  const Eigen::Vector3d up = info.vertical.up.vector();
  const std::vector<std::vector<double>> signals[2] = {
      detail::foot_signals(trial, Side::Left, options.prefix, up, info.progression,
                           options.vertical_velocity),
      detail::foot_signals(trial, Side::Right, options.prefix, up, info.progression,
                           options.vertical_velocity)};
  const double first = trial.first_frame;
  const auto W = static_cast<long>(std::lround(options.half_window_s * trial.rate));
  const double min_lag = options.min_lag_s * trial.rate;
  const auto n = static_cast<long>(trial.frame_count());
  // The earliest source strike per side (and of either side).
  double first_strike[2] = {INFINITY, INFINITY};
  for (const GaitEvent& e : sources)
    if (e.type == GaitEventType::FootStrike)
      first_strike[static_cast<int>(e.side)] =
          std::min(first_strike[static_cast<int>(e.side)], e.frame);
  const double any_strike = std::min(first_strike[0], first_strike[1]);
  std::vector<double> cost_of;  // the kept events' costs, parallel to out
  for (const GaitEvent& src : sources) {
    const std::vector<std::vector<double>>& tmpl_sig = signals[static_cast<int>(src.side)];
    for (int target = 0; target < 2; ++target) {
      const Side side = target == 0 ? Side::Left : Side::Right;
      if (side != src.side && !options.cross_side) continue;
      const std::vector<std::vector<double>>& sig = signals[target];
      if (sig.size() != tmpl_sig.size() || sig.empty()) continue;
      const double t0 = src.frame - first;  // frame index of the source, fractional
      std::vector<double> cost(static_cast<std::size_t>(2 * n + 1), INFINITY);
      const auto at = [&](long lag) -> double& { return cost[static_cast<std::size_t>(lag + n)]; };
      for (long lag = -n; lag <= n; ++lag) {
        const double t = t0 + static_cast<double>(lag);
        if (t - static_cast<double>(W) < 0 ||
            t + static_cast<double>(W) > static_cast<double>(n - 1))
          continue;
        double sum = 0;
        std::size_t present = 0, total = 0;
        for (std::size_t c = 0; c < sig.size(); ++c)
          for (long j = -W; j <= W; ++j) {
            ++total;
            const double a = detail::sample_at(tmpl_sig[c], t0 + static_cast<double>(j));
            const double b = detail::sample_at(sig[c], t + static_cast<double>(j));
            if (!std::isfinite(a) || !std::isfinite(b)) continue;
            sum += (a - b) * (a - b);
            ++present;
          }
        if (static_cast<double>(present) < options.min_present * static_cast<double>(total))
          continue;
        at(lag) = sum / static_cast<double>(present);
      }
      for (long lag = -n + 1; lag < n; ++lag) {
        const double c = at(lag), cl = at(lag - 1), cr = at(lag + 1);
        if (!(c < options.max_cost) || !(c <= cl) || !(c < cr)) continue;
        if (std::abs(static_cast<double>(lag)) <= min_lag) continue;
        double shift = 0;
        if (std::isfinite(cl) && std::isfinite(cr)) {
          const double den = cl - 2 * c + cr;
          if (den > 0) shift = std::clamp(0.5 * (cl - cr) / den, -0.5, 0.5);
        }
        GaitEvent e{side, src.type, src.frame + static_cast<double>(lag) + shift,
                    EventSource::Propagated};
        const double limit = options.after_same_side ? first_strike[target] : any_strike;
        if (!(e.frame > limit)) continue;
        // The same event found from another source: keep the better match.
        bool merged = false;
        for (std::size_t k = 0; k < out.size() && !merged; ++k)
          if (out[k].side == e.side && out[k].type == e.type &&
              std::abs(out[k].frame - e.frame) <= 0.25 * trial.rate) {
            merged = true;
            if (c < cost_of[k]) {
              out[k] = e;
              cost_of[k] = c;
            }
          }
        if (!merged) {
          out.push_back(e);
          cost_of.push_back(c);
        }
      }
    }
  }
  detail::sort_events(out);
  return out;
}

/// The trial's stored gait events, or, when it stores none, those detect_gait_events() finds.
inline std::vector<GaitEvent> gait_events(const Trial& trial,
                                          const EventDetectionOptions& options = {}) {
  std::vector<GaitEvent> e = gait_events_from_trial(trial);
  if (!e.empty()) return e;
  return detect_gait_events(trial, options).events;
}

}  // namespace gaitkin
