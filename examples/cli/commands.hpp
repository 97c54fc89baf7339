// The subcommands of the gaitkin command, one file each (cmd_<name>.cpp), and the code they
// share (common.cpp).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "angles_options.hpp"
#include "gaitkin/lab_vertical.hpp"
#include "gaitkin/pig.hpp"
#include "gaitkin/signal/events.hpp"
#include "gaitkin/stats/scores.hpp"
#include "gaitkin/subject.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"
#include "usage_error.hpp"

namespace CLI {
class App;
}

namespace gaitkin::cli {

struct Command;

/// Each adds its subcommand with its options to `app` and returns what runs it.
Command add_agree(CLI::App& app);
Command add_batch(CLI::App& app);
Command add_angles(CLI::App& app);
Command add_convert(CLI::App& app);
Command add_cycles(CLI::App& app);
Command add_events(CLI::App& app);
Command add_filter(CLI::App& app);
Command add_info(CLI::App& app);
Command add_kinect(CLI::App& app);
Command add_norms(CLI::App& app);
Command add_plates(CLI::App& app);
Command add_report(CLI::App& app);

/// Checks the value of --smooth (angles, report; `smooth` in --config): "auto" or a weight
/// >= 0, else a UsageError; in common.cpp.
void check_smooth_value(const std::string& value);

/// `v` with `decimals` decimals, trailing zeros dropped ("377", "29.5"); in cmd_events.cpp.
std::string short_decimal(double v, int decimals);

/// The marker pre-processing of `filter` and `angles` (cmd_filter.cpp): spline gap filling
/// (fill_gaps > 0) then zero-phase Butterworth filtering (cutoff_hz > 0) of the markers, or of
/// every point with `all_points`; one line per step on stderr, starting with `who` (none when
/// `who` is null).
struct MarkerSteps {
  long fill_gaps = 0;
  double cutoff_hz = 0;
  int order = 2;
  bool high_pass = false;
  bool all_points = false;
};
void process_markers(Trial& trial, const MarkerSteps& steps, const char* who);

/// What pig_of_trial() runs: the subject (file, static trial, marker prefix), the vertical,
/// the body, and the kinetics when the trial has force plates.
struct PigOfTrialOptions {
  std::string subject, static_path, prefix, up;
  PigBody body = PigBody::Lower;
  bool kinetics = false;  ///< append the kinetics columns (a trial without plates: a warning)
};
/// Plug-in-Gait of `trial` (read from `path`) as `norms build`, `report` and `batch` run it,
/// with the subject rules of `gaitkin angles` (`subject`: a file, or empty for the trial's
/// PROCESSING group; `static_path`: the static calibration, or empty; `prefix`: empty for the
/// file's one subject prefix); quiet. With `kinetics` the kinetics columns are appended to the
/// table; `warnings` receives what was left out and why.
PigTrialResult pig_of_trial(const std::string& path, const Trial& trial,
                            const PigOfTrialOptions& options,
                            std::vector<std::string>* warnings = nullptr);
/// The `gaitkin angles` options of `options` for the trial at `path` (subject, static trial,
/// prefix, vertical): what pig_of_trial() runs, and what report and batch give the gom path.
AnglesOptions angles_options_of(const std::string& path, const PigOfTrialOptions& options);

/// A trial's gait events as `cycles`, `batch` and `norms build` take them: the stored ones,
/// else those detected from the markers (with the vertical the detection decided).
struct TrialEvents {
  std::vector<GaitEvent> events;
  bool detected = false;
  std::optional<LabVertical> vertical;  ///< when detected
};
TrialEvents trial_gait_events(const Trial& trial, const EventDetectionOptions& detection);

/// The GVS and GPS (stats/scores.hpp) of a table's Plug-in-Gait angles (columns named
/// LPelvisAngles_X ...), each side's mean over its cycles of `events` at the norms' points.
GaitProfile trial_gait_profile(const Table& table, int first_frame,
                               const std::vector<GaitEvent>& events, const Norms& norms);

/// A row of a trial manifest (manifest.cpp): a CSV with a header naming `trial` and optionally
/// `subject`, `static`, `visit`, `condition`; other columns are the trial's attributes. Paths
/// are resolved against the manifest's folder and made absolute.
struct ManifestRow {
  std::string trial, subject, static_path, visit, condition;
  std::vector<std::pair<std::string, std::string>> attributes;  // the extra columns, in order
  std::string source;                                           // "manifest.csv line 3"
};

/// `p` against `base` when relative, made absolute and lexically normal.
std::string resolve_path(const std::string& p, const std::filesystem::path& base);

/// Whether two paths name the same file: by name, by path ("./a.csv" and "a.csv", existing or
/// not), or, existing, by identity (a hard link, a symlink). The check every command makes
/// before it writes, so that no output overwrites an input or another output.
bool same_file(const std::string& a, const std::string& b);
/// The rows of a manifest; FormatError for a malformed one (no `trial` column, a repeated or
/// empty column name, a row with more cells than the header, an empty trial cell).
std::vector<ManifestRow> read_manifest(const std::string& path);

// ---- cmd_angles_gom.cpp: the gom path (no Ceres: the analytic and per-segment solvers) ------

/// `gaitkin angles TRIAL --method gom|segment` on the (pre-processed) trial.
int run_angles_gom(const AnglesOptions& o, const Trial& trial);
/// Global optimisation of the Plug-in-Gait lower body (`--method gom` of `gaitkin report` and
/// `gaitkin batch`); `o` needs --static (and the subject), as `gaitkin angles --method gom`.
GomPigAngles gom_pig_angles(const AnglesOptions& o, const Trial& trial);

// ---- common.cpp --------------------------------------------------------------------------

/// The subject of `gaitkin angles`: --subject, else TRIAL's PROCESSING group; with --static,
/// the static calibration run, reported on stderr (unless `quiet`) and applied.
struct AnglesSubject {
  SubjectMeasurements measurements;
  std::optional<Trial> static_trial;  ///< the --static trial, when given
};
AnglesSubject angles_subject(const AnglesOptions& o, const Trial& trial, bool quiet = false);
/// The subject prefix markers are looked up with in `trial`: --prefix when given, else the
/// one prefix of a single-subject C3D file (SUBJECTS:LABEL_PREFIXES), else none (common.cpp).
std::string marker_prefix(const AnglesOptions& o, const Trial& trial);
/// Reads a trial (io::read_trial()) and says on stderr what the reader tolerated in it
/// (Trial::warnings), one "warning: PATH: ..." line each (none when `quiet`).
Trial read_input(const std::string& path, bool quiet = false);
/// Writes a trial (io::write_trial()) and says on stderr, one "WHO: ..." line each, which
/// points a CSV, TRC or MOT output renamed (duplicate or empty labels).
void write_output(const Trial& trial, const std::string& path, const char* who);
/// The vertical --up states (empty: none).
std::optional<LabAxis> stated_up(const std::string& up);
/// Says on stderr how the lab's vertical was decided when neither the file nor --up stated it.
void report_vertical(const LabVertical& v);
/// Says on stderr, one "WHO: ..." line per distinct note, what reading the force plates assumed
/// (ForcePlate::notes, with the plates each applies to) and why a plate cannot be used.
void report_plate_notes(const std::vector<ForcePlate>& plates, const char* who);
/// Names on stderr the measurements that took Plug-in-Gait's defaults.
void report_defaults(const PigModel& model);
/// Warns on stderr when the trial has no progression frame.
void warn_no_progression(const PigProgression& p);
/// Writes angles (pig_column_names() layout) as CSV, or as a copy of `trial` with POINT:ANGLES
/// when `out_path` ends in .c3d.
void write_angles(const Trial& trial, const Table& t, const std::string& out_path);
/// write_angles() of a table whose columns from `segment_col` on are pig_run_trial()'s segment
/// columns: a .c3d output stores the segments as Vicon does, as the points xxxO, xxxA, xxxL,
/// xxxP (from `bones`, its first `segments` segments), instead of those columns.
void write_angles(const Trial& trial, const Table& t, const std::string& out_path,
                  std::size_t segment_col, std::size_t segment_columns,
                  const std::vector<PigBones>& bones, int segments);
/// Reports the upper body's measurements that took their default (0).
void report_upper_defaults(const PigModel& model);

/// The command line as one string, for the GAITKIN group of files gaitkin writes.
std::string command_line();
/// Set by main().
void set_command_line(const std::string& line);

}  // namespace gaitkin::cli
