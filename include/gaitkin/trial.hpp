/// @file trial.hpp
/// The in-memory trial every reader produces and every writer takes: point labels, a
/// frames x points x 3 block of positions (NaN where a sample is missing), the rate, the first
/// frame number, events, analog channels and the file's other parameters.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/lab_axes.hpp"
#include "gaitkin/parameters.hpp"

namespace gaitkin {

/// What a point holds. Markers are positions in millimetres; model outputs keep their own
/// units (angles in degrees, forces, moments, powers as Vicon stores them) and are never
/// rescaled by POINT:UNITS.
enum class PointKind { Marker, Angle, Force, Moment, Power, Scalar, Reaction, ModelOutput };

/// A gait event, as stored in a C3D EVENT group: `time_s` is seconds with frame 1 at 0 s,
/// so the (possibly fractional) frame number is time_s * rate + 1.
struct Event {
  std::string context;      ///< "Left", "Right" or "General"
  std::string label;        ///< "Foot Strike", "Foot Off", ...
  double time_s = 0.0;      ///< seconds, frame 1 at 0 s
  std::string description;  ///< free text
  std::string subject;      ///< subject name, may be empty
  int icon_id = 0;          ///< Vicon's icon: 1 foot strike, 2 foot off, 0 other
};

/// Analog channels, in physical units ((raw - offset) * scale * general scale).
struct AnalogData {
  double rate = 0.0;  ///< samples per second (a multiple of the point rate in C3D)
  std::vector<std::string> labels;
  std::vector<std::string> descriptions;
  std::vector<std::string> units;
  Eigen::MatrixXd samples;  ///< samples x channels
};

/// A trial: points over frames (row-major [frame][point][axis], millimetres for markers).
struct Trial {
  std::vector<std::string> labels;        ///< as stored, possibly with a subject prefix
  std::vector<std::string> descriptions;  ///< one per point, may be empty strings
  std::vector<PointKind> kinds;           ///< one per point
  double rate = 0.0;                      ///< frames per second
  int first_frame = 1;                    ///< number of the first frame (C3D counts from 1)
  std::string source_units = "mm";        ///< the unit the source file gave for marker positions
  std::vector<double> positions;          ///< frames * points * 3, NaN for a missing sample
  std::vector<Event> events;
  AnalogData analog;
  ParameterSet parameters;  ///< every parameter group the source file held, kept for writing
  /// The lab's vertical as the source states it (C3D POINT:Y_SCREEN; CSV and TRC files state
  /// none), or as the caller sets it; nullopt when unknown. lab_vertical() decides and checks
  /// the vertical from this, the user's statement and the data; the C3D writer records it.
  std::optional<LabAxis> up;
  /// The frame count of a trial without points (an analog-only C3D file: POINT:USED = 0);
  /// unused once the trial has points, whose positions give the count.
  std::size_t frames_without_points = 0;
  /// What the reader tolerated in the source file, one sentence each naming the quirk and
  /// what was done (a header that disagrees with the parameters, zero samples read as gaps,
  /// ...); empty for a file that follows its format. `gaitkin info` prints them.
  std::vector<std::string> warnings;

  /// Number of points (markers and model outputs).
  std::size_t point_count() const noexcept { return labels.size(); }
  /// Number of frames: from the positions, or frames_without_points in a trial without points.
  std::size_t frame_count() const noexcept {
    return labels.empty() ? frames_without_points : positions.size() / (3 * labels.size());
  }
  /// gaitkin has two clocks, named apart so they are not mixed:
  /// - the tables' and CSV files' `time` column: seconds since the trial's first frame,
  ///   time_since_first_frame(i) = i / rate for frame index `i` (0-based);
  /// - the C3D EVENT clock (Event::time_s): seconds since frame number 1, whatever the first
  ///   frame is: c3d_event_time(frame_number(i), rate) = (first_frame + i - 1) / rate
  ///   (signal/events.hpp). Movement_trial starts at frame 695: its first row has time 0 and
  ///   event-clock time 5.783 s.
  double time_since_first_frame(std::size_t i) const noexcept {
    return static_cast<double>(i) / rate;
  }
  /// The file's frame number of frame index `i` (0-based): first_frame + i (the tables'
  /// `frame` column, and the frame numbers of gait events).
  double frame_number(std::size_t i) const noexcept {
    return static_cast<double>(first_frame) + static_cast<double>(i);
  }

  /// Position of point `p` in frame index `f` (0-based), writable.
  Eigen::Map<Eigen::Vector3d> point(std::size_t f, std::size_t p) {
    return Eigen::Map<Eigen::Vector3d>(positions.data() + 3 * (f * labels.size() + p));
  }
  /// Position of point `p` in frame index `f` (0-based).
  Eigen::Map<const Eigen::Vector3d> point(std::size_t f, std::size_t p) const {
    return Eigen::Map<const Eigen::Vector3d>(positions.data() + 3 * (f * labels.size() + p));
  }

  /// Index of the point called `name`, never another subject's:
  /// - a label equal to `name` wins (the first in file order when a file repeats a label);
  /// - a `name` with a subject prefix ("B:LKNE") never matches another prefix: nullopt when
  ///   the trial has no "B:LKNE", even if it has "A:LKNE". In a trial whose labels carry no
  ///   prefix at all (a file that does not use prefixes, as Nexus writes SUBJECTS:USES_PREFIXES
  ///   = 0), it matches the unprefixed "LKNE": the file has one subject's names only;
  /// - a `name` without one ("LKNE") also matches a prefixed label ("Test:LKNE") when exactly
  ///   one subject has it (the first in file order when that subject repeats it); when several
  ///   do ("A:LKNE", "B:LKNE") it throws InvalidArgument naming them (say which subject:
  ///   "A:LKNE").
  /// nullopt when absent.
  std::optional<std::size_t> find(const std::string& name) const {
    for (std::size_t i = 0; i < labels.size(); ++i)
      if (labels[i] == name) return i;
    if (name.find(':') != std::string::npos) {
      for (const std::string& l : labels)
        if (l.find(':') != std::string::npos) return std::nullopt;
      const std::string bare = strip_subject_prefix(name);
      for (std::size_t i = 0; i < labels.size(); ++i)
        if (labels[i] == bare) return i;
      return std::nullopt;
    }
    // No label equals `name`, so every label that matches it here carries a prefix.
    std::optional<std::size_t> found;
    std::size_t count = 0;
    std::string candidates;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (strip_subject_prefix(labels[i]) != name) continue;
      if (found && labels[i] == labels[*found]) continue;  // one subject's repeated label
      candidates += (count++ ? ", '" : "'") + labels[i] + "'";
      if (!found) found = i;
    }
    if (count > 1)
      throw InvalidArgument("point '" + name + "' is ambiguous: the trial has " + candidates +
                            " (name the subject, e.g. '" + labels[*found] + "')");
    return found;
  }
  /// Like find(), but throws InvalidArgument naming the point when it is absent.
  std::size_t index_of(const std::string& name) const {
    if (auto i = find(name)) return *i;
    throw InvalidArgument("trial has no point called '" + name + "'");
  }

  /// Appends a point filled with NaN in every frame; returns its index. `frames` must be the
  /// trial's frame count (which it sets in a trial without points and frames_without_points 0).
  std::size_t add_point(const std::string& label, PointKind kind, std::size_t frames,
                        const std::string& description = {}) {
    const std::size_t old_points = labels.size();
    if ((old_points != 0 || frames_without_points != 0) && frames != frame_count())
      detail::throw_expected("Trial::add_point frame count", frame_count(), frames);
    std::vector<double> grown(frames * (old_points + 1) * 3,
                              std::numeric_limits<double>::quiet_NaN());
    for (std::size_t f = 0; f < frames; ++f)
      for (std::size_t k = 0; k < 3 * old_points; ++k)
        grown[3 * f * (old_points + 1) + k] = positions[3 * f * old_points + k];
    positions.swap(grown);
    labels.push_back(label);
    descriptions.push_back(description);
    kinds.push_back(kind);
    return old_points;
  }

  /// Checks the invariants (sizes agree, positive rate); throws InvalidArgument otherwise.
  void validate() const {
    detail::check_size("Trial descriptions", labels.size(), descriptions.size());
    detail::check_size("Trial kinds", labels.size(), kinds.size());
    if (!labels.empty() && positions.size() % (3 * labels.size()) != 0)
      detail::throw_expected("Trial positions size", "a multiple of 3 x points", positions.size());
    if (labels.empty() && !positions.empty())
      detail::throw_expected("Trial positions size without points", 0, positions.size());
    if (!(rate > 0.0) || !std::isfinite(rate))
      detail::throw_expected("Trial rate", "a positive finite number", rate);
  }

  /// "Test:LASI" -> "LASI"; a label without ':' is returned unchanged.
  static std::string strip_subject_prefix(const std::string& label) {
    const auto colon = label.rfind(':');
    return colon == std::string::npos ? label : label.substr(colon + 1);
  }
};

}  // namespace gaitkin
