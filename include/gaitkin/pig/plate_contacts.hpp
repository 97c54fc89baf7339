/// @file pig/plate_contacts.hpp
/// A trial's force plates over time: every plate's wrench per analog sample and per point
/// frame (trial_plate_wrenches()), the contacts on each plate (runs of frames with a vertical
/// force above a threshold) and which foot made each one, from the foot markers against the
/// centre of pressure and the plate's outline (plate_contacts()). docs/kinetics.md has the
/// rules and the files they were checked on.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/pig/force_plates.hpp"
#include "gaitkin/side.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin {

/// A trial's plates and their wrenches.
struct TrialPlates {
  std::vector<ForcePlate> plates;
  std::size_t samples_per_frame = 0;  ///< analog samples per point frame
  /// [plate][analog sample]; empty unless trial_plate_wrenches() was asked to keep them.
  std::vector<std::vector<PlateWrench>> per_sample;
  std::vector<std::vector<PlateWrench>> per_frame;  ///< [plate][point frame], frame_wrench()
};

/// Analog samples per point frame of `trial`: its analog rows over its frames. Throws
/// InvalidArgument when the trial has no analog samples or they are not a whole number of
/// samples per frame.
inline std::size_t analog_samples_per_frame(const Trial& trial) {
  const std::size_t frames = trial.frame_count();
  const auto rows = static_cast<std::size_t>(trial.analog.samples.rows());
  if (frames == 0 || rows == 0 || rows % frames != 0)
    throw InvalidArgument(
        detail::concat("expected a whole number of analog samples per frame, got ", rows,
                       " samples over ", frames, " frames"));
  return rows / frames;
}

/// Fills `tp`'s wrenches for its `plates` (per frame, and per sample when `keep_samples`),
/// reusing its storage: with the same trial size, no allocation after the first call.
inline void trial_plate_wrenches(const Trial& trial, TrialPlates& tp, bool keep_samples = false) {
  const std::size_t n = tp.plates.size();
  tp.per_frame.resize(n);
  tp.per_sample.resize(keep_samples ? n : 0);
  if (n == 0) return;
  tp.samples_per_frame = analog_samples_per_frame(trial);
  const std::size_t frames = trial.frame_count();
  const auto rows = static_cast<std::size_t>(trial.analog.samples.rows());
  for (std::size_t p = 0; p < n; ++p) {
    const ForcePlate& plate = tp.plates[p];
    std::vector<PlateWrench>& pf = tp.per_frame[p];
    pf.assign(frames, PlateWrench{});
    if (keep_samples) {
      std::vector<PlateWrench>& ps = tp.per_sample[p];
      ps.resize(rows);
      for (std::size_t s = 0; s < rows; ++s)
        ps[s] = plate_wrench(plate, trial.analog.samples.row(static_cast<Eigen::Index>(s)));
      for (std::size_t f = 0; f < frames; ++f) pf[f] = frame_wrench(ps, f, tp.samples_per_frame);
    } else {
      frame_wrenches(plate, trial.analog.samples, tp.samples_per_frame, pf);
    }
  }
}

/// Every plate's wrench per point frame, and per analog sample when `keep_samples` (plates as
/// io::read_force_plates() gives them). An unusable plate's wrenches are NaN.
inline TrialPlates trial_plate_wrenches(const Trial& trial, std::vector<ForcePlate> plates,
                                        bool keep_samples = false) {
  TrialPlates out;
  out.plates = std::move(plates);
  trial_plate_wrenches(trial, out, keep_samples);
  return out;
}

/// The force normal to the plate's working surface, positive when the plate pushes the
/// subject away from it (a foot standing on a floor plate): -z in plate axes.
inline double plate_normal_force(const ForcePlate& plate, const PlateWrench& w) {
  return -plate.R_lab_plate.col(2).dot(w.force);
}

/// A plate's foot setting, as Nexus keeps one per plate and trial ("Auto-detect", "Left",
/// "Right", "Invalid"): gaitkin's automatic rule, a foot stated by the user, or never used.
enum class PlateFoot { Auto, Left, Right, Invalid };

/// A plate's foot setting by name: auto, left, right, invalid (or A, L, R, X), in any case.
/// Throws InvalidArgument for another name.
inline PlateFoot plate_foot_from_string(std::string name) {
  for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (name == "auto" || name == "a") return PlateFoot::Auto;
  if (name == "left" || name == "l") return PlateFoot::Left;
  if (name == "right" || name == "r") return PlateFoot::Right;
  if (name == "invalid" || name == "x") return PlateFoot::Invalid;
  throw InvalidArgument("plate foot: expected auto, left, right or invalid (or A, L, R, X), got '" +
                        name + "'");
}

/// A plate's normal force at every analog sample (plate_normal_force() of TrialPlates's
/// per-sample wrenches, which trial_plate_wrenches() must have kept), and the sample of its
/// largest value within frames [first, last]: the input of force_plate_events().
struct PlateForceSamples {
  std::vector<double> normal_force_N;
  std::size_t peak_sample = 0;
};
inline PlateForceSamples plate_force_samples(const TrialPlates& tp, int plate, std::size_t first,
                                             std::size_t last) {
  const auto p = static_cast<std::size_t>(plate - 1);
  if (p >= tp.per_sample.size())
    throw InvalidArgument(detail::concat("plate_force_samples: plate ", plate,
                                         " has no per-sample wrenches (trial_plate_wrenches() "
                                         "with keep_samples)"));
  PlateForceSamples out;
  const std::vector<PlateWrench>& ws = tp.per_sample[p];
  out.normal_force_N.resize(ws.size());
  for (std::size_t k = 0; k < ws.size(); ++k)
    out.normal_force_N[k] = plate_normal_force(tp.plates[p], ws[k]);
  const std::size_t spf = tp.samples_per_frame;
  const std::size_t end = std::min(ws.size(), (last + 1) * spf);
  out.peak_sample = std::min(first * spf, ws.empty() ? 0 : ws.size() - 1);
  for (std::size_t k = first * spf; k < end; ++k)
    if (out.normal_force_N[k] > out.normal_force_N[out.peak_sample]) out.peak_sample = k;
  return out;
}

/// Options of plate_contacts().
struct PlateContactOptions {
  double threshold_N = 20.0;  ///< a frame is in contact when the normal force exceeds this
  std::string prefix;         ///< subject prefix of the foot markers ("Test:"), or none
  /// A foot is on the plate when its heel-to-toe line passes within this distance (mm, in the
  /// plate's plane) of the centre of pressure, on average over the contact.
  double max_foot_distance_mm = 150.0;
  /// Per plate (in FORCE_PLATFORM order); missing entries are Auto. A stated foot skips the
  /// automatic checks; Invalid makes every contact on that plate unused.
  std::vector<PlateFoot> feet;
  /// A foot is over a plate when its ankle (joint centre, else ANK marker) lies inside the
  /// plate's outline and less than this (mm) above its surface: Nexus 2.6 writes a plate's
  /// ground reaction for exactly those frames (docs/kinetics.md; any height from 295.4 to
  /// 303.2 mm reproduces Movement_trial and gait-pig-nz).
  double ankle_height_mm = 300.0;
};

/// Each side's ankle position per frame ([Left, Right], mm, lab), for the rules that need it;
/// plate_contacts() uses the ANK markers when not given. pig_run_kinetics() gives the ankle
/// joint centres.
using AnkleTracks = std::array<std::vector<Eigen::Vector3d>, 2>;

/// One contact: a run of point frames (at least two) in which one plate's normal force exceeds
/// the threshold, and the foot that made it.
struct PlateContact {
  int plate = 0;                    ///< 1-based plate number
  std::size_t first = 0, last = 0;  ///< frame indices (0-based), inclusive
  std::size_t peak = 0;             ///< frame index of the largest normal force
  double peak_force_N = 0.0;
  std::optional<Side> side;  ///< the foot on the plate; nullopt when no foot is near the COP
  /// Mean distance (mm, plate plane) of the centre of pressure from each foot's heel-to-toe
  /// line over the contact, [Left, Right]; NaN when that foot's markers are missing.
  double foot_distance_mm[2] = {std::numeric_limits<double>::quiet_NaN(),
                                std::numeric_limits<double>::quiet_NaN()};
  bool valid = false;  ///< usable for kinetics: one foot, on the plate
  std::string reason;  ///< why not, when !valid
  /// The frames whose ground reaction goes to the foot (frame indices, inclusive): the run of
  /// frames containing the peak in which the foot is over the plate (options.ankle_height_mm),
  /// as Nexus writes them; the contact's own frames when the ankle is unknown.
  std::size_t window_first = 0, window_last = 0;
};

namespace detail {

/// Index of `prefix + name` in `trial`, or -1.
inline long find_point(const Trial& trial, const std::string& prefix, const std::string& name) {
  const std::optional<std::size_t> i = trial.find(prefix + name);
  return i ? static_cast<long>(*i) : -1;
}

/// Distance from `q` to the segment a-b.
inline double segment_distance(const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                               const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double u = len2 > 0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + u * d - q).norm();
}

}  // namespace detail

namespace detail {

/// Whether `ankle` is over `plate`: inside its outline, less than `height_mm` above its surface
/// (and not below it by more than that).
inline bool ankle_over_plate(const ForcePlate& plate, const Eigen::Vector3d& ankle,
                             double height_mm) {
  if (!ankle.allFinite() || !plate_outline_contains(plate, ankle)) return false;
  const double h = -plate.R_lab_plate.col(2).dot(ankle - plate.centre_lab);
  return h < height_mm && h > -height_mm;
}

/// The automatic checks of a contact whose foot was found, and its window: invalid when the
/// other foot is over the plate too at the strike (two feet on one plate), or when the foot
/// leaves the plate (its ankle out of the volume) while the plate still carries more than a
/// fifth of the contact's peak force (the foot was partly off it, or another foot took over).
inline void check_contact(const ForcePlate& plate, const std::vector<PlateWrench>& w,
                          PlateContact& c, const AnkleTracks& ankle,
                          const PlateContactOptions& options) {
  const int me = static_cast<int>(*c.side), other = 1 - me;
  const std::vector<Eigen::Vector3d>& a = ankle[static_cast<std::size_t>(me)];
  const std::vector<Eigen::Vector3d>& b = ankle[static_cast<std::size_t>(other)];
  const double h = options.ankle_height_mm;
  c.window_first = c.first;
  c.window_last = c.last;
  if (a.empty()) return;
  if (!b.empty() && ankle_over_plate(plate, b[c.first], h) &&
      ankle_over_plate(plate, a[c.first], h)) {
    c.valid = false;
    c.reason = "both feet are over the plate at its strike";
    return;
  }
  if (!ankle_over_plate(plate, a[c.peak], h)) {
    c.valid = false;
    c.reason = concat("the ", side_name(*c.side), " ankle is not over the plate at its peak force");
    return;
  }
  std::size_t first = c.peak, last = c.peak;
  while (first > 0 && ankle_over_plate(plate, a[first - 1], h)) --first;
  while (last + 1 < a.size() && ankle_over_plate(plate, a[last + 1], h)) ++last;
  c.window_first = first;
  c.window_last = last;
  for (std::size_t k = c.first; k <= c.last; ++k)
    if ((k < first || k > last) && plate_normal_force(plate, w[k]) > 0.2 * c.peak_force_N) {
      c.valid = false;
      c.reason = concat("the ", side_name(*c.side), " foot leaves the plate while it carries ",
                        static_cast<long>(plate_normal_force(plate, w[k])), " N (frame index ", k,
                        "): partly off the plate");
      return;
    }
}

}  // namespace detail

/// The contacts on every usable plate, in plate then time order, with the foot that made each:
/// the plate's stated foot (options.feet), else the foot (heel, else ankle, to toe marker)
/// nearest the centre of pressure on average over the contact, when within
/// options.max_foot_distance_mm. An automatically assigned contact is not valid for kinetics
/// when both feet are over the plate at its strike, or the foot leaves the plate while it still
/// carries a fifth of the peak force (detail::check_contact()); the toe may overhang, as on
/// stair plates (Movement_trial). `ankles` gives each side's ankle per frame (joint centres);
/// empty: the ANK markers.
inline std::vector<PlateContact> plate_contacts(const Trial& trial, const TrialPlates& tp,
                                                const PlateContactOptions& options = {},
                                                const AnkleTracks& given_ankles = {}) {
  std::vector<PlateContact> out;
  const std::size_t frames = trial.frame_count();
  AnkleTracks from_markers;
  const bool given = !given_ankles[0].empty() || !given_ankles[1].empty();
  for (int s = 0; s < 2 && given; ++s)
    if (given_ankles[static_cast<std::size_t>(s)].size() != frames)
      throw InvalidArgument(detail::concat("plate_contacts: expected ", frames,
                                           " ankle positions per side, got ",
                                           given_ankles[static_cast<std::size_t>(s)].size()));
  for (int s = 0; s < 2 && !given; ++s) {
    const long ank = detail::find_point(trial, options.prefix, s == 0 ? "LANK" : "RANK");
    if (ank < 0) continue;
    std::vector<Eigen::Vector3d>& a = from_markers[static_cast<std::size_t>(s)];
    a.resize(frames);
    for (std::size_t f = 0; f < frames; ++f) a[f] = trial.point(f, static_cast<std::size_t>(ank));
  }
  const AnkleTracks& ankles = given ? given_ankles : from_markers;
  long heel[2], toe[2];
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "L" : "R";
    heel[s] = detail::find_point(trial, options.prefix, side + "HEE");
    if (heel[s] < 0) heel[s] = detail::find_point(trial, options.prefix, side + "ANK");
    toe[s] = detail::find_point(trial, options.prefix, side + "TOE");
  }
  for (std::size_t p = 0; p < tp.plates.size(); ++p) {
    const ForcePlate& plate = tp.plates[p];
    if (!plate.usable()) continue;
    const std::vector<PlateWrench>& w = tp.per_frame[p];
    std::size_t f = 0;
    while (f < frames) {
      if (!(plate_normal_force(plate, w[f]) > options.threshold_N)) {
        ++f;
        continue;
      }
      std::size_t e = f;
      while (e + 1 < frames && plate_normal_force(plate, w[e + 1]) > options.threshold_N) ++e;
      if (e > f) {
        PlateContact c;
        c.plate = plate.number;
        c.first = f;
        c.last = e;
        c.window_first = f;
        c.window_last = e;
        for (std::size_t k = f; k <= e; ++k) {
          const double fz = plate_normal_force(plate, w[k]);
          if (fz > c.peak_force_N) {
            c.peak_force_N = fz;
            c.peak = k;
          }
        }
        // Distances in the plate's plane (x, y in plate axes).
        const auto in_plate = [&](const Eigen::Vector3d& v) -> Eigen::Vector2d {
          return (plate.R_lab_plate.transpose() * v).head<2>();
        };
        for (int s = 0; s < 2; ++s) {
          if (heel[s] < 0 || toe[s] < 0) continue;
          double sum = 0;
          std::size_t n = 0;
          for (std::size_t k = f; k <= e; ++k) {
            const Eigen::Vector3d cop = centre_of_pressure(plate, w[k], options.threshold_N);
            const Eigen::Vector3d a = trial.point(k, static_cast<std::size_t>(heel[s]));
            const Eigen::Vector3d b = trial.point(k, static_cast<std::size_t>(toe[s]));
            if (!cop.allFinite() || !a.allFinite() || !b.allFinite()) continue;
            sum += detail::segment_distance(in_plate(cop), in_plate(a), in_plate(b));
            ++n;
          }
          if (n > 0) c.foot_distance_mm[s] = sum / static_cast<double>(n);
        }
        const double dl = c.foot_distance_mm[0], dr = c.foot_distance_mm[1];
        const PlateFoot setting = p < options.feet.size() ? options.feet[p] : PlateFoot::Auto;
        if (setting == PlateFoot::Invalid) {
          c.reason = "the plate is set Invalid";
        } else if (setting != PlateFoot::Auto) {
          c.side = setting == PlateFoot::Left ? Side::Left : Side::Right;
          c.valid = true;
          detail::check_contact(plate, w, c, ankles, options);  // for the window
          if (!c.valid) {  // a stated foot is used whatever the checks say
            c.valid = true;
            c.reason.clear();
            c.window_first = c.first;
            c.window_last = c.last;
          }
        } else if (std::isnan(dl) && std::isnan(dr)) {
          c.reason = "no heel (or ankle) and toe markers of either foot during the contact";
        } else {
          const Side nearest = std::isnan(dl)   ? Side::Right
                               : std::isnan(dr) ? Side::Left
                               : dl <= dr       ? Side::Left
                                                : Side::Right;
          const double d = c.foot_distance_mm[static_cast<int>(nearest)];
          if (d <= options.max_foot_distance_mm) {
            c.side = nearest;
            c.valid = true;
            detail::check_contact(plate, w, c, ankles, options);
          } else {
            c.reason = detail::concat("no foot within ", options.max_foot_distance_mm,
                                      " mm of the centre of pressure (nearest ", d, " mm)");
          }
        }
        out.push_back(std::move(c));
      }
      f = e + 1;
    }
  }
  return out;
}

}  // namespace gaitkin
