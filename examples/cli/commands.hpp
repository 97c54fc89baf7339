// The subcommands of the gaitkin command, one file each (cmd_<name>.cpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gaitkin/pig.hpp"
#include "gaitkin/subject.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::cli {

struct Args;

/// `gaitkin convert IN OUT`.
int run_convert(const std::vector<std::string>& args);
/// `gaitkin info FILE [--json]`.
int run_info(const std::vector<std::string>& args);
/// `gaitkin kinect RECORDING --out FILE [--markers ...] [--intrinsics ...] [--frame ...]`.
int run_kinect(const std::vector<std::string>& args);
/// `gaitkin agree REFERENCE TEST [...]`.
int run_agree(const std::vector<std::string>& args);
/// `gaitkin angles TRIAL [...]`.
int run_angles(const std::vector<std::string>& args);
/// `gaitkin filter IN OUT --cutoff HZ [...]`.
int run_filter(const std::vector<std::string>& args);
/// `gaitkin events TRIAL [--detect] [--out FILE]`.
int run_events(const std::vector<std::string>& args);
/// `gaitkin cycles ANGLES.csv --trial TRIAL [...]`.
int run_cycles(const std::vector<std::string>& args);
/// `v` with `decimals` decimals, trailing zeros dropped ("377", "29.5"); in cmd_events.cpp.
std::string short_decimal(double v, int decimals);

/// `gaitkin angles TRIAL --method gom|segment ...` (built only with Ceres).
int run_angles_gom(const Args& args);

/// The subject of `gaitkin angles` (cmd_angles.cpp): --subject, else TRIAL's PROCESSING group;
/// with --static, the static calibration run, reported on stderr and applied.
struct AnglesSubject {
  SubjectMeasurements measurements;
  std::optional<Trial> static_trial;  ///< the --static trial, when given
};
AnglesSubject angles_subject(const Args& a, const Trial& trial, const std::string& trial_path);
/// Throws UsageError unless `out_path` is '-', a .csv or a .c3d name (before any work is done).
void check_angles_out(const std::string& out_path);
/// Names on stderr the measurements that took Plug-in-Gait's defaults.
void report_defaults(const PigModel& model);
/// Warns on stderr when the trial has no progression frame.
void warn_no_progression(const PigProgression& p);
/// Writes angles (pig_column_names() layout) as CSV, or as a copy of `trial` with POINT:ANGLES
/// when `out_path` ends in .c3d.
void write_angles(const Trial& trial, const Table& t, const std::string& out_path);

/// The command line as one string, for the GAITKIN group of files gaitkin writes.
std::string command_line();
/// Set by main(): argc and argv as given.
void set_command_line(int argc, char** argv);

}  // namespace gaitkin::cli
