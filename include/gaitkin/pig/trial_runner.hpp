/// @file pig/trial_runner.hpp
/// Plug-in-Gait over a whole trial: the markers looked up once per trial, the trial's
/// progression frames (docs/plugin_gait_method.md sections 8 and 16.2) and pig_run_trial(), which
/// runs pig_compute_frame() (and, for the full body, pig_compute_upper_frame()) over every frame
/// into a Table.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/lab_vertical.hpp"
#include "gaitkin/pig/joint_centres.hpp"
#include "gaitkin/pig/lower_body.hpp"
#include "gaitkin/pig/segments.hpp"
#include "gaitkin/pig/upper_body.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/travel_direction.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin {

/// Where each Plug-in-Gait marker sits in a trial's points; -1 when the trial has no such point.
/// A default-constructed index has every marker absent (-1), never "point 0".
struct PigMarkerIndex {
  std::array<int, kPigMarkerCount> index = absent();

 private:
  static std::array<int, kPigMarkerCount> absent() {
    std::array<int, kPigMarkerCount> a{};
    a.fill(-1);
    return a;
  }
};

/// True when both PSIS markers were found (else the pelvis uses SACR).
inline bool pig_has_psis(const PigMarkerIndex& ix) {
  return ix.index[kLPSI] >= 0 && ix.index[kRPSI] >= 0;
}

/// Looks the Plug-in-Gait markers up once per trial, by `prefix` + name ("Test:LASI") when a
/// prefix is given, else by name with or without the trial's subject prefix (Trial::find()).
/// Throws InvalidArgument naming the first marker the trial lacks among those `foot_mode`
/// needs: LASI, RASI, LPSI and RPSI (or SACR), THI KNE TIB ANK TOE of both sides, and HEE for
/// PigFoot::Static.
inline PigMarkerIndex pig_find_markers(const Trial& trial, const std::string& prefix = {},
                                       PigFoot foot_mode = PigFoot::Corrected) {
  PigMarkerIndex ix;
  for (int m = 0; m < kPigMarkerCount; ++m) {
    const std::optional<std::size_t> i = trial.find(prefix + kPigMarkerNames[m]);
    ix.index[m] = i ? static_cast<int>(*i) : -1;
  }
  const bool psis = pig_has_psis(ix);
  for (int m = 0; m < kPigMarkerCount; ++m) {
    if (ix.index[m] >= 0) continue;
    if ((m == kLPSI || m == kRPSI) && ix.index[kSACR] >= 0) continue;
    if (m == kSACR && psis) continue;
    if ((m == kLHEE || m == kRHEE) && foot_mode != PigFoot::Static) continue;
    throw InvalidArgument("Plug-in-Gait: the trial has no marker '" + prefix + kPigMarkerNames[m] +
                          "'" + (m == kSACR ? " (nor LPSI and RPSI)" : ""));
  }
  return ix;
}

/// The progression frame of a trial (section 8).
struct PigProgression {
  Eigen::Matrix3d R_lab_progression = Eigen::Matrix3d::Constant(
      std::numeric_limits<double>::quiet_NaN());  ///< columns: forward, left, up
  Eigen::Vector3d direction =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< the vector snapped
  bool from_displacement = false;  ///< true: LASI displacement; false: mid-trial pelvis facing
  LabVertical vertical;            ///< the lab's vertical, its source and its check
};

namespace detail {
/// Copies frame `f` (0-based) of the points `index` names into `out` (NaN for index -1).
template <std::size_t N>
void pig_read_points(const Trial& trial, const std::array<int, N>& index, std::size_t f,
                     std::array<Eigen::Vector3d, N>& out) {
  const std::size_t n = trial.point_count();
  const double* base = trial.positions.data() + 3 * f * n;
  for (std::size_t m = 0; m < N; ++m) {
    if (index[m] < 0)
      out[m].setConstant(std::numeric_limits<double>::quiet_NaN());
    else
      out[m] = Eigen::Map<const Eigen::Vector3d>(base + 3 * static_cast<std::size_t>(index[m]));
  }
}

/// The progression rule of sections 8 and 16.2 on any point: `moving(f)` the point whose travel
/// decides (LASI, C7), `facing(f)` the segment's forward vector, used over a 10 % block centred
/// in the trial when the travel is `threshold_mm` or less; snapped in the lab whose vertical is
/// `up`.
template <typename Moving, typename Facing>
PigProgression pig_progression_rule(std::size_t frames, Moving&& moving, Facing&& facing,
                                    const LabAxis& up, double threshold_mm) {
  PigProgression out;
  TravelDirectionOptions opt;
  opt.min_travel_mm = threshold_mm;
  opt.horizontal = false;
  const std::size_t k = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(0.1 * static_cast<double>(frames))));
  opt.facing_begin = (frames - std::min(k, frames)) / 2;
  opt.facing_end = opt.facing_begin + k;
  const TravelDirection w = travel_direction(frames, moving, facing, opt);
  if (!w.direction.allFinite()) return out;
  out.direction = w.direction;
  out.from_displacement = w.from_travel;
  out.R_lab_progression = pig_progression_frame(w.direction, up);
  return out;
}
}  // namespace detail

/// Copies frame `f` (0-based) of the markers into `mk` (NaN for a marker the trial lacks).
inline void pig_read_markers(const Trial& trial, const PigMarkerIndex& ix, std::size_t f,
                             PigMarkers& mk) {
  detail::pig_read_points(trial, ix.index, f, mk);
}

/// The progression frame of a trial (section 8, after the Vicon FAQ "What is the Plug-in Gait
/// progression frame"): d = LASI at its last valid frame - LASI at its first; if |d| > 800 mm
/// the direction is d, else the mean of (ASIS midpoint - sacrum) over the frames of a block of
/// 10 % of the trial (at least 1 frame) centred in it, where all pelvis markers are valid;
/// then pig_progression_frame() in the lab whose vertical lab_vertical(trial, vertical) decides
/// (it throws InvalidArgument when the data contradict it). NaN when LASI is never valid or
/// the block has no valid frame.
inline PigProgression pig_progression(const Trial& trial, const PigMarkerIndex& ix,
                                      double threshold_mm = 800.0,
                                      const LabVerticalOptions& vertical = {}) {
  const LabVertical lab = lab_vertical(trial, vertical);
  const auto lasi = [&](std::size_t f) -> Eigen::Vector3d {
    return trial.point(f, static_cast<std::size_t>(ix.index[kLASI]));
  };
  PigMarkers mk;
  const auto facing = [&](std::size_t f) -> Eigen::Vector3d {
    pig_read_markers(trial, ix, f, mk);
    const bool sacr = mk[kSACR].allFinite();
    const Eigen::Vector3d back = sacr ? mk[kSACR] : sacrum_from_psis(mk[kLPSI], mk[kRPSI]);
    return (mk[kLASI] + mk[kRASI]) / 2.0 - back;
  };
  PigProgression out =
      detail::pig_progression_rule(trial.frame_count(), lasi, facing, lab.up, threshold_mm);
  out.vertical = lab;
  return out;
}

/// Where each upper-body marker sits in a trial's points; -1 when the trial has no such point.
struct PigUpperMarkerIndex {
  std::array<int, kPigUpperMarkerCount> index = absent();
  /// True when the trial has at least one upper-body marker.
  bool any() const {
    for (int i : index)
      if (i >= 0) return true;
    return false;
  }

 private:
  static std::array<int, kPigUpperMarkerCount> absent() {
    std::array<int, kPigUpperMarkerCount> a{};
    a.fill(-1);
    return a;
  }
};

/// Looks the upper-body markers up once per trial (as pig_find_markers()). None is required: a
/// marker the trial lacks is NaN in every frame, and so is every output that depends on it.
inline PigUpperMarkerIndex pig_find_upper_markers(const Trial& trial,
                                                  const std::string& prefix = {}) {
  PigUpperMarkerIndex ix;
  for (int m = 0; m < kPigUpperMarkerCount; ++m) {
    const std::optional<std::size_t> i = trial.find(prefix + kPigUpperMarkerNames[m]);
    ix.index[m] = i ? static_cast<int>(*i) : -1;
  }
  return ix;
}

/// Copies frame `f` (0-based) of the upper-body markers into `mk` (NaN where absent).
inline void pig_read_upper_markers(const Trial& trial, const PigUpperMarkerIndex& ix, std::size_t f,
                                   PigUpperMarkers& mk) {
  detail::pig_read_points(trial, ix.index, f, mk);
}

/// The upper body's progression frame (section 16.2): the lower body's rule applied to C7, d =
/// C7 at its last valid frame - C7 at its first; if |d| > 800 mm the direction is d, else the
/// mean thorax forward direction (CLAV + STRN)/2 - (C7 + T10)/2 over the frames of a 10 % block
/// centred in the trial where the four thorax markers are valid; snapped in the lab whose
/// vertical is `up` (the lower body's, pig_progression()). NaN when C7 is never valid or the
/// block has no valid frame.
inline PigProgression pig_upper_progression(const Trial& trial, const PigUpperMarkerIndex& ix,
                                            const LabAxis& up, double threshold_mm = 800.0) {
  if (ix.index[kC7] < 0) return PigProgression{};
  const auto c7 = [&](std::size_t f) -> Eigen::Vector3d {
    return trial.point(f, static_cast<std::size_t>(ix.index[kC7]));
  };
  PigUpperMarkers mk;
  const auto facing = [&](std::size_t f) -> Eigen::Vector3d {
    pig_read_upper_markers(trial, ix, f, mk);
    return (mk[kCLAV] + mk[kSTRN]) / 2.0 - (mk[kC7] + mk[kT10]) / 2.0;
  };
  return detail::pig_progression_rule(trial.frame_count(), c7, facing, up, threshold_mm);
}

/// The per-trial lengths the segments use, each recomputed from the trial itself as Nexus does.
struct PigTrialLengths {
  /// Foot length per side [Left, Right] (mm): pig_foot_length().
  std::array<double, 2> foot_length_mm = {std::numeric_limits<double>::quiet_NaN(),
                                          std::numeric_limits<double>::quiet_NaN()};
  /// Head size (mm): pig_head_size().
  double head_size_mm = std::numeric_limits<double>::quiet_NaN();
};

namespace detail {
/// Mean over the frames where both points are valid of |a - b| (mm); NaN when there is none.
inline double mean_point_distance(const Trial& trial, int a, int b) {
  if (a < 0 || b < 0) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < trial.frame_count(); ++f) {
    const Eigen::Vector3d d =
        trial.point(f, static_cast<std::size_t>(a)) - trial.point(f, static_cast<std::size_t>(b));
    if (!d.allFinite()) continue;
    sum += d.norm();
    ++n;
  }
  return n == 0 ? std::numeric_limits<double>::quiet_NaN() : sum / static_cast<double>(n);
}
}  // namespace detail

/// Plug-in-Gait's foot length (mm) in a trial: the mean over its frames of the heel-to-toe
/// marker distance |HEE - TOE|, less half the marker diameter (Nexus 2.6 computes it in each
/// trial from that trial's markers; reproduces Vicon's foot segment of Movement_trial and
/// Static_trial to 1e-5 mm, docs/analysis/kinetics/foot_length.md; pyCGM2's corrected-foot
/// calibration has the same formula on the static trial's mean markers). NaN when the trial
/// has no frame with both markers. The foot segment's length in the kinetics and the bones.
inline double pig_foot_length(const Trial& trial, const PigMarkerIndex& ix, Side side,
                              double marker_diameter_mm) {
  return detail::mean_point_distance(trial, ix.index[pig_marker(side, PigLegMarker::HEE)],
                                     ix.index[pig_marker(side, PigLegMarker::TOE)]) -
         marker_diameter_mm / 2.0;
}

/// Plug-in-Gait's head size s (mm) in a trial: 2 (mean over the trial's frames of |LFHD - RFHD|
/// - the marker diameter) (reproduces Vicon's HED segment of Movement_trial and Static_trial to
/// 1e-6 mm, docs/analysis/head_size/; pyCGM2's head calibration has the same formula on the
/// static trial's mean markers). NaN when the trial has no frame with both markers.
inline double pig_head_size(const Trial& trial, const PigUpperMarkerIndex& ix,
                            double marker_diameter_mm) {
  return 2.0 * (detail::mean_point_distance(trial, ix.index[kLFHD], ix.index[kRFHD]) -
                marker_diameter_mm);
}

/// How far the pelvis (the midpoint of the points `lasi` and `rasi`) moved over
/// `static_trial`: its largest distance from its mean position (mm; 0 without a valid frame).
/// Throws InvalidArgument with the distance when it is above `max_mm`: a walking trial given as
/// the static one, whose calibration would bias every angle that uses it. `what` starts the
/// message.
inline double pig_check_static_pelvis(const Trial& static_trial, std::size_t lasi, std::size_t rasi,
                                      double max_mm = 100.0,
                                      const char* what = "static calibration") {
  const auto mid = [&](std::size_t f) -> Eigen::Vector3d {
    return 0.5 * (static_trial.point(f, lasi) + static_trial.point(f, rasi));
  };
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (std::size_t f = 0; f < static_trial.frame_count(); ++f)
    if (mid(f).allFinite()) {
      sum += mid(f);
      ++n;
    }
  double travel = 0.0;
  if (n > 0) {
    const Eigen::Vector3d mean = sum / static_cast<double>(n);
    for (std::size_t f = 0; f < static_trial.frame_count(); ++f)
      if (mid(f).allFinite()) travel = std::max(travel, (mid(f) - mean).norm());
  }
  if (!(travel <= max_mm))
    throw InvalidArgument(detail::concat(what, ": expected a static trial (the pelvis within ",
                                         max_mm,
                                         " mm of its mean position), got a pelvis that moved ",
                                         travel, " mm: is this a walking trial?"));
  return travel;
}

/// Which part of the body pig_run_trial() computes.
enum class PigBody {
  Lower,  ///< the lower body (the default)
  Full,   ///< the lower body, then the upper body where its markers are
};

/// Options of pig_run_trial().
struct PigTrialOptions {
  PigFoot foot = PigFoot::Corrected;  ///< PigFoot::Static for a static (calibration) trial: refused
                                      ///< when the pelvis moves > 100 mm
  std::string subject_prefix;         ///< e.g. "Test:"; empty: labels with or without prefix
  /// Use this progression frame instead of the trial's own (pig_progression()).
  std::optional<Eigen::Matrix3d> R_lab_progression;
  /// The lab's vertical as the caller knows it; nullopt: the trial's (Trial::up), else the
  /// data's (lab_vertical()). Checked against the pelvis and the force plates either way.
  std::optional<LabAxis> up;
  /// Keep every frame's pig_compute_frame() result in PigTrialResult::frames (segment frames
  /// and joint centres: what pig_run_kinetics() needs, so it need not compute them again).
  bool keep_frames = false;
  /// PigBody::Full adds the upper body's angles and centres and the whole-body centre of mass
  /// to the table (pig_column_names()).
  PigBody body = PigBody::Lower;
  /// Add the segments (the lower body's, and with PigBody::Full the upper body's) to the table
  /// in Vicon's CSV form; with keep_frames, keep every frame's in PigTrialResult::bones.
  bool segments = false;
  /// PigBody::Full: the thorax's C7 point (thorax frame, mm) for the centre of mass and the neck
  /// kinetics, instead of the trial mean of the C7 marker (docs/plugin_gait_method.md section
  /// 18: Nexus's own rule for it is not identified).
  std::optional<Eigen::Vector3d> c7_thorax;
};

/// The progression frame pig_run_trial() uses: options.R_lab_progression when given (with the
/// vertical checked), else pig_progression() of the trial.
inline PigProgression pig_trial_progression(const Trial& trial, const PigMarkerIndex& ix,
                                            const PigTrialOptions& options) {
  LabVerticalOptions vertical;
  vertical.stated = options.up;
  vertical.prefix = options.subject_prefix;
  if (!options.R_lab_progression) return pig_progression(trial, ix, 800.0, vertical);
  PigProgression p;
  p.vertical = lab_vertical(trial, vertical);
  p.R_lab_progression = *options.R_lab_progression;
  return p;
}

/// What pig_run_trial() returns.
struct PigTrialResult {
  /// Columns: frame, time, then `<angle>_X,_Y,_Z` for the ten angles in PigAngle order (deg),
  /// then `<centre>_X,_Y,_Z` for LHJC RHJC LKJC RKJC LAJC RAJC (mm); NaN where undefined.
  Table table;
  PigProgression progression;   ///< the progression frame used
  std::vector<PigData> frames;  ///< every frame's model data, with PigTrialOptions::keep_frames
  /// PigBody::Full: the upper body's progression frame (from C7; NaN without C7).
  PigProgression upper_progression;
  /// PigBody::Full with keep_frames: every frame's upper-body data.
  std::vector<PigUpperData> upper_frames;
  /// With PigTrialOptions::segments and keep_frames: every frame's segments (the upper body's
  /// NaN for PigBody::Lower).
  std::vector<PigBones> bones;
  /// The trial's foot lengths and head size (NaN where not computed: the head size for
  /// PigBody::Lower, both without segments or the full body).
  PigTrialLengths lengths;
  /// PigBody::Full: the thorax's C7 and L5 points (thorax frame, mm) the centre of mass uses,
  /// the means over the trial's frames.
  Eigen::Vector3d c7_thorax = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d l5_thorax = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// PigBody::Full: every frame's centre-of-mass parts (pig_com_parts()), from which the
  /// CentreOfMass columns follow once the trial's C7 and L5 points are known.
  std::vector<PigComParts> com_parts;
};

/// The segments a trial's table holds: the lower body's, or all of them for PigBody::Full.
inline int pig_segment_count(PigBody body) {
  return body == PigBody::Full ? kPigSegmentCount : kPigFirstUpperSegment;
}

/// The column names of PigTrialResult::table: frame, time, the twelve lower-body angles, the six
/// lower-body joint centres; for PigBody::Full then the fourteen upper-body angles, the eight
/// upper-body centres (PigUpperAngle, PigUpperCentre order), CentreOfMass and
/// CentreOfMassFloor, each as `<name>_X,_Y,_Z`; with `segments`, then per segment (PigSegment
/// order) `<SEG>_RX,_RY,_RZ` (helical vector, deg), `_TX,_TY,_TZ` (origin), `_SX,_SY,_SZ`
/// (size, mm), as Vicon's CSV export.
inline std::vector<std::string> pig_column_names(PigBody body = PigBody::Lower,
                                                 bool segments = false) {
  std::vector<std::string> names = {"frame", "time"};
  const auto add = [&](const char* name, const char* const* axes) {
    for (int x = 0; x < 3; ++x) names.push_back(std::string(name) + axes[x]);
  };
  static const char* const kXyz[3] = {"_X", "_Y", "_Z"};
  for (const char* a : kPigAngleNames) add(a, kXyz);
  for (const char* c : kPigCentreNames) add(c, kXyz);
  if (body == PigBody::Full) {
    for (const char* a : kPigUpperAngleNames) add(a, kXyz);
    for (const char* c : kPigUpperCentreNames) add(c, kXyz);
    add("CentreOfMass", kXyz);
    add("CentreOfMassFloor", kXyz);
  }
  if (segments) {
    static const char* const kR[3] = {"_RX", "_RY", "_RZ"};
    static const char* const kT[3] = {"_TX", "_TY", "_TZ"};
    static const char* const kS[3] = {"_SX", "_SY", "_SZ"};
    for (int g = 0; g < pig_segment_count(body); ++g) {
      add(kPigSegmentNames[g], kR);
      add(kPigSegmentNames[g], kT);
      add(kPigSegmentNames[g], kS);
    }
  }
  return names;
}

/// Writes one frame's angles (deg) and joint centres (mm) into row `f` of pig_column_names()'s
/// columns from the third on (after frame and time).
inline void pig_store_row(std::vector<std::vector<double>>& col, std::size_t f,
                          const std::array<Eigen::Vector3d, kPigAngleCount>& angles_deg,
                          const std::array<Eigen::Vector3d, kPigCentreCount>& centres) {
  std::size_t c = 2;
  for (int a = 0; a < kPigAngleCount; ++a)
    for (int x = 0; x < 3; ++x) col[c++][f] = angles_deg[a][x];
  for (int j = 0; j < kPigCentreCount; ++j)
    for (int x = 0; x < 3; ++x) col[c++][f] = centres[j][x];
}

/// Writes one frame's upper-body angles and centres into row `f`, from column `c` on.
inline void pig_store_upper_row(std::vector<std::vector<double>>& col, std::size_t f, std::size_t c,
                                const PigUpperData& up) {
  for (int a = 0; a < kPigUpperAngleCount; ++a)
    for (int x = 0; x < 3; ++x) col[c++][f] = up.angles_deg[a][x];
  for (int j = 0; j < kPigUpperCentreCount; ++j)
    for (int x = 0; x < 3; ++x) col[c++][f] = up.centres[j][x];
}

namespace detail {
/// pig_column_names(body, segments), built once for each of the four combinations.
inline const std::vector<std::string>& pig_column_names_cached(PigBody body, bool segments) {
  static const std::vector<std::string> names[2][2] = {
      {pig_column_names(PigBody::Lower, false), pig_column_names(PigBody::Lower, true)},
      {pig_column_names(PigBody::Full, false), pig_column_names(PigBody::Full, true)}};
  return names[body == PigBody::Full ? 1 : 0][segments ? 1 : 0];
}
}  // namespace detail

/// pig_run_trial() into `result`, reusing its storage: the table's columns and the per-frame
/// vectors keep their capacity, so a loop over trials of similar length allocates them once
/// (with glibc, a fresh result of the full body costs a third of the run in allocation and page
/// faults: docs/performance.md, "Full body"). Everything in `result` is replaced; the values
/// equal those of a fresh result. When the trial is refused (validation, missing markers, the
/// vertical or the progression), `result` is left as it was; when memory runs out
/// (std::bad_alloc), its contents are unspecified (its columns may differ in length).
inline void pig_run_trial(const PigModel& model, const Trial& trial, const PigTrialOptions& options,
                          PigTrialResult& result) {
  trial.validate();
  const PigMarkerIndex ix = pig_find_markers(trial, options.subject_prefix, options.foot);
  // The static foot of a walking trial gives plausible, wrong foot and ankle angles.
  if (options.foot == PigFoot::Static)
    pig_check_static_pelvis(trial, static_cast<std::size_t>(ix.index[kLASI]),
                            static_cast<std::size_t>(ix.index[kRASI]), 100.0,
                            "PigFoot::Static (--static-trial)");
  PigProgression progression = pig_trial_progression(trial, ix, options);
  const bool full = options.body == PigBody::Full;
  const bool bones_needed = full || options.segments;
  PigUpperMarkerIndex uix;
  PigProgression upper_progression;
  PigTrialLengths lengths;
  const double diameter = 2.0 * model.marker_radius();
  if (bones_needed)
    for (int i = 0; i < 2; ++i)
      lengths.foot_length_mm[static_cast<std::size_t>(i)] =
          pig_foot_length(trial, ix, i == 0 ? Side::Left : Side::Right, diameter);
  if (full) {
    uix = pig_find_upper_markers(trial, options.subject_prefix);
    upper_progression = pig_upper_progression(trial, uix, progression.vertical.up);
    lengths.head_size_mm = pig_head_size(trial, uix, diameter);
  }
  // The trial is accepted: from here `result` is overwritten (only std::bad_alloc can follow).
  result.progression = progression;
  result.upper_progression = upper_progression;
  result.lengths = lengths;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  result.c7_thorax.setConstant(nan);
  result.l5_thorax.setConstant(nan);
  const std::size_t n = trial.frame_count();
  const std::vector<std::string>& names =
      detail::pig_column_names_cached(options.body, options.segments);
  if (result.table.names != names) result.table.names = names;
  std::vector<std::vector<double>>& col = result.table.columns;
  col.resize(names.size());
  for (std::vector<double>& c : col) c.resize(n);  // every value is written below
  const std::size_t upper_col = detail::pig_column_names_cached(PigBody::Lower, false).size();
  const std::size_t com_col = upper_col + 3 * (kPigUpperAngleCount + kPigUpperCentreCount);
  const std::size_t segment_col = detail::pig_column_names_cached(options.body, false).size();
  const int segments = pig_segment_count(options.body);
  PigMarkers mk;
  PigUpperMarkers umk;
  PigData data;
  PigUpperData up;
  PigBones bones;
  std::vector<PigComParts>& com = result.com_parts;
  com.clear();
  result.frames.clear();
  result.upper_frames.clear();
  result.bones.clear();
  if (full) com.reserve(n);
  if (options.keep_frames) result.frames.reserve(n);
  if (options.keep_frames && full) result.upper_frames.reserve(n);
  const bool keep_bones = options.segments && options.keep_frames;
  if (keep_bones) result.bones.reserve(n);
  const Eigen::Matrix3d Rprog = result.progression.R_lab_progression;
  const Eigen::Matrix3d Rup = result.upper_progression.R_lab_progression;
  for (std::size_t f = 0; f < n; ++f) {
    pig_read_markers(trial, ix, f, mk);
    pig_compute_frame(model, data, mk, Rprog, options.foot);
    if (options.keep_frames) result.frames.push_back(data);
    col[0][f] = trial.frame_number(f);
    col[1][f] = trial.time_since_first_frame(f);
    pig_store_row(col, f, data.angles_deg, data.centres);
    if (bones_needed)
      pig_lower_bones(model, data, result.lengths.foot_length_mm, options.foot, bones);
    if (full) {
      pig_read_upper_markers(trial, uix, f, umk);
      pig_compute_upper_frame(model, up, umk, Rup, data.pelvis.R_lab_seg);
      if (options.keep_frames) result.upper_frames.push_back(up);
      pig_store_upper_row(col, f, upper_col, up);
      pig_upper_bones(up, result.lengths.head_size_mm, bones);
      com.push_back(pig_com_parts(data, up, bones, umk[kC7]));
    }
    if (options.segments) {
      std::size_t c = segment_col;
      for (int g = 0; g < segments; ++g) {
        const Eigen::Vector3d r = pig_helical_deg(bones[g].axes);
        for (int x = 0; x < 3; ++x) col[c++][f] = r[x];
        for (int x = 0; x < 3; ++x) col[c++][f] = bones[g].origin[x];
        for (int x = 0; x < 3; ++x) col[c++][f] = bones[g].size;
      }
      if (keep_bones) result.bones.push_back(bones);
    }
  }
  if (full) {
    // The thorax's C7 and L5 points: their means in the thorax frame over the trial's frames
    // (section 18), then the centre of mass and its projection on the floor in every frame.
    Eigen::Vector3d c7 = Eigen::Vector3d::Zero(), l5 = Eigen::Vector3d::Zero();
    std::size_t nc7 = 0, nl5 = 0;
    for (const PigComParts& p : com) {
      if (p.c7_thorax.allFinite()) c7 += p.c7_thorax, ++nc7;
      if (p.l5_thorax.allFinite()) l5 += p.l5_thorax, ++nl5;
    }
    result.c7_thorax = options.c7_thorax ? *options.c7_thorax
                       : nc7             ? Eigen::Vector3d(c7 / static_cast<double>(nc7))
                                         : Eigen::Vector3d::Constant(nan);
    result.l5_thorax =
        nl5 ? Eigen::Vector3d(l5 / static_cast<double>(nl5)) : Eigen::Vector3d::Constant(nan);
    const Eigen::Vector3d vertical = result.progression.vertical.up.vector();
    for (std::size_t f = 0; f < n; ++f) {
      const Eigen::Vector3d c = pig_centre_of_mass(com[f], result.c7_thorax, result.l5_thorax);
      const Eigen::Vector3d floor = c - c.dot(vertical) * vertical;
      for (std::size_t x = 0; x < 3; ++x) {
        col[com_col + x][f] = c[static_cast<int>(x)];
        col[com_col + 3 + x][f] = floor[static_cast<int>(x)];
      }
    }
  }
}

/// Runs the model over every frame of `trial`: markers looked up once (pig_find_markers()),
/// the progression frame computed once (pig_progression()), then pig_compute_frame() per frame
/// into preallocated columns. The overload taking a PigTrialResult& reuses its storage.
inline PigTrialResult pig_run_trial(const PigModel& model, const Trial& trial,
                                    const PigTrialOptions& options = {}) {
  PigTrialResult result;
  pig_run_trial(model, trial, options, result);
  return result;
}

}  // namespace gaitkin
