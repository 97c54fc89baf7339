// Code that the subcommands share, the gom path (cmd_angles_gom.cpp) among them: the subject
// and static calibration of `gaitkin angles`, its reports and its writer, and the command line
// stored in the files gaitkin writes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/force_plates.hpp"
#include "gaitkin/io/subject_file.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/pig.hpp"

namespace gaitkin::cli {
namespace {

std::string& stored_command_line() {
  static std::string line;
  return line;
}

// The C3D point kind of an output column group, by Vicon's names: angles, forces
// (GroundReactionForce, NormalisedGRF, AnkleForce, ...), moments, powers; joint centres are
// plain model outputs.
PointKind output_kind(const std::string& name) {
  if (name.find("Angles") != std::string::npos) return PointKind::Angle;
  if (name.find("Power") != std::string::npos) return PointKind::Power;
  if (name.find("Moment") != std::string::npos) return PointKind::Moment;
  if (name.find("Force") != std::string::npos || name.find("GRF") != std::string::npos)
    return PointKind::Force;
  return PointKind::ModelOutput;
}

const char* output_description(PointKind k) {
  switch (k) {
    case PointKind::Angle:
      return "gaitkin Plug-in-Gait angle (deg)";
    case PointKind::Force:
      return "gaitkin Plug-in-Gait force (N/kg; NormalisedGRF %BW)";
    case PointKind::Moment:
      return "gaitkin Plug-in-Gait moment (N.mm/kg)";
    case PointKind::Power:
      return "gaitkin Plug-in-Gait power (W/kg)";
    default:
      return "gaitkin joint centre (mm)";
  }
}

// A copy of `trial` with the angles as POINT:ANGLES points, the kinetics as POINT:FORCES,
// MOMENTS and POWERS (as Nexus stores its model outputs) and the joint centres as plain
// points, replacing points of the same names.
Trial trial_with_outputs(const Trial& trial, const Table& t) {
  Trial out = trial;
  const std::size_t frames = trial.frame_count();
  for (std::size_t c = 2; c + 2 < t.column_count(); c += 3) {
    const std::string name = t.names[c].substr(0, t.names[c].size() - 2);  // drop "_X"
    const PointKind kind = output_kind(name);
    std::size_t p;
    if (auto found = out.find(name)) {
      p = *found;
      out.kinds[p] = kind;
    } else {
      p = out.add_point(name, kind, frames, output_description(kind));
    }
    for (std::size_t f = 0; f < frames; ++f)
      out.point(f, p) = Eigen::Vector3d(t.columns[c][f], t.columns[c + 1][f], t.columns[c + 2][f]);
  }
  return out;
}

}  // namespace

std::string command_line() { return stored_command_line(); }
void set_command_line(const std::string& line) { stored_command_line() = line; }

std::string marker_prefix(const AnglesOptions& o, const Trial& trial) {
  if (o.given.count("--prefix")) return o.prefix;
  const std::vector<std::string> prefixes = io::c3d_subject_prefixes(trial);
  return prefixes.size() == 1 ? prefixes[0] : std::string();
}

void check_smooth_value(const std::string& value) {
  if (value == "auto") return;
  char* end = nullptr;
  const double w = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(w) || w < 0)
    throw UsageError("--smooth: expected auto or a weight >= 0, got '" + value + "'");
}

AnglesSubject angles_subject(const AnglesOptions& o, const Trial& trial, bool quiet) {
  AnglesSubject out;
  SubjectMeasurements& m = out.measurements;
  if (!o.subject.empty()) {
    try {
      m = io::read_subject(o.subject);
    } catch (const InvalidArgument& e) {
      throw UsageError(std::string("--subject: ") + e.what());
    }
  } else {
    m = subject_from_parameters(trial.parameters);
  }
  if (m.empty())
    throw InvalidArgument("'" + o.trial +
                          "' holds no subject measurements (no PROCESSING group): give --subject");
  if (o.static_path.empty()) return out;
  out.static_trial = read_input(o.static_path, quiet);
  const Trial& st = *out.static_trial;
  std::FILE* log = quiet ? nullptr : stderr;
  // Plug-in-Gait's foot offsets come from the static HEE-TOE axis. A static trial without
  // heels (a Kinect's twelve front landmarks) with --method gom --no-heel keeps the subject's
  // offsets (`no-heel` from --config does not apply to --method pig).
  const std::string prefix = marker_prefix(o, st);
  if (o.no_heel && o.method == "gom" && !pig_static_has_heels(st, prefix)) {
    if (log)
      std::fprintf(log,
                   "static calibration: '%s' has no LHEE/RHEE (--no-heel): the feet keep the "
                   "subject's StaticPlantFlex and StaticRotOff (0 where it has none)\n",
                   o.static_path.c_str());
    return out;
  }
  const PigStaticCalibration cal = pig_static_calibration(PigModel(m), st, prefix);
  if (log)
    std::fprintf(log,
                 "static calibration from %s (frames used: L %zu, R %zu; pelvis within %.1f mm of "
                 "its mean):\n",
                 o.static_path.c_str(), cal.frames_used[0], cal.frames_used[1],
                 cal.pelvis_travel_mm);
  const char* names[4] = {measurement::kLeftStaticPlantFlex, measurement::kLeftStaticRotOff,
                          measurement::kRightStaticPlantFlex, measurement::kRightStaticRotOff};
  const double values[4] = {cal.static_plant_flex[0], cal.static_rot_off[0],
                            cal.static_plant_flex[1], cal.static_rot_off[1]};
  const double sds[4] = {cal.static_plant_flex_sd[0], cal.static_rot_off_sd[0],
                         cal.static_plant_flex_sd[1], cal.static_rot_off_sd[1]};
  for (int i = 0; i < 4; ++i) {
    const auto before = m.get(names[i]);
    if (log && before)
      std::fprintf(log, "  %-22s %.10f rad, per-frame SD %.1e  (subject: %.10f, difference %.2e)\n",
                   names[i], values[i], sds[i], *before, values[i] - *before);
    else if (log)
      std::fprintf(log, "  %-22s %.10f rad, per-frame SD %.1e  (subject: none)\n", names[i],
                   values[i], sds[i]);
    if (!std::isfinite(values[i]))
      throw InvalidArgument("static calibration: no frame of '" + o.static_path +
                            "' has all the markers of that side");
  }
  m = cal.applied_to(m);
  return out;
}

bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  return a == b ||
         fs::absolute(a, ec).lexically_normal() == fs::absolute(b, ec).lexically_normal() ||
         fs::equivalent(a, b, ec);
}

AnglesOptions angles_options_of(const std::string& path, const PigOfTrialOptions& o) {
  AnglesOptions a;
  a.trial = path;
  a.subject = o.subject;
  a.static_path = o.static_path;
  a.up = o.up;
  if (!o.prefix.empty()) {
    a.prefix = o.prefix;
    a.given.insert("--prefix");
  }
  return a;
}

PigTrialResult pig_of_trial(const std::string& path, const Trial& trial, const PigOfTrialOptions& o,
                            std::vector<std::string>* warnings) {
  const AnglesOptions a = angles_options_of(path, o);
  const PigModel model(angles_subject(a, trial, true).measurements);
  PigTrialOptions po;
  po.body = o.body;
  po.subject_prefix = marker_prefix(a, trial);
  po.up = stated_up(o.up);
  po.keep_frames = o.kinetics;
  PigTrialResult pig = pig_run_trial(model, trial, po);
  if (!o.kinetics) return pig;
  const std::vector<ForcePlate> plates = io::read_force_plates(trial);
  if (plates.empty()) {
    if (warnings) warnings->push_back("--kinetics: the trial has no force plates; kinematics only");
    return pig;
  }
  PigKineticsOptions ko;
  ko.trial = po;
  const PigKineticsResult k = pig_run_kinetics(model, trial, plates, ko, &pig);
  for (std::size_t c = 2; c < k.table.column_count(); ++c) {
    pig.table.names.push_back(k.table.names[c]);
    pig.table.columns.push_back(k.table.columns[c]);
  }
  return pig;
}

Trial read_input(const std::string& path, bool quiet) {
  Trial t = io::read_trial(path);
  if (!quiet)
    for (const std::string& w : t.warnings)
      std::fprintf(stderr, "warning: %s: %s\n", path.c_str(), w.c_str());
  return t;
}

void write_output(const Trial& trial, const std::string& path, const char* who) {
  for (const PointRename& r : io::write_trial(trial, path, command_line()))
    std::fprintf(stderr, "%s: %s\n", who, r.message().c_str());
}

std::optional<LabAxis> stated_up(const std::string& up) {
  if (up.empty()) return std::nullopt;
  return lab_axis_from_string(up, "--up");
}

void report_vertical(const LabVertical& v) {
  if (v.source != VerticalSource::Inferred && v.source != VerticalSource::Assumed) return;
  if (v.source == VerticalSource::Inferred)
    std::fprintf(stderr,
                 "lab vertical: %s, inferred from the pelvis (its up axis %.1f deg from it over "
                 "%zu frames; the file states none: give --up to state it)\n",
                 v.up.name().c_str(), v.pelvis_angle_deg, v.pelvis_frames);
  else
    std::fprintf(stderr,
                 "lab vertical: %s assumed (the file states none and has no pelvis markers to "
                 "check it: give --up to state it)\n",
                 v.up.name().c_str());
}

void report_plate_notes(const std::vector<ForcePlate>& plates, const char* who) {
  std::vector<std::pair<std::string, std::string>> notes;  // note, "1, 2, 4"
  for (const ForcePlate& p : plates)
    for (const std::string& n : p.notes) {
      auto it =
          std::find_if(notes.begin(), notes.end(), [&](const auto& e) { return e.first == n; });
      if (it == notes.end())
        notes.emplace_back(n, std::to_string(p.number));
      else
        it->second += ", " + std::to_string(p.number);
    }
  for (const auto& [note, which] : notes)
    std::fprintf(stderr, "%s: plate%s %s: %s\n", who,
                 which.find(',') != std::string::npos ? "s" : "", which.c_str(), note.c_str());
  for (const ForcePlate& p : plates)
    if (!p.usable())
      std::fprintf(stderr, "%s: plate %d cannot be used: %s\n", who, p.number, p.problem.c_str());
}

void report_defaults(const PigModel& model) {
  if (model.defaulted().empty()) return;
  std::string list;
  for (const std::string& d : model.defaulted()) list += (list.empty() ? "" : ", ") + d;
  std::fprintf(stderr, "Plug-in-Gait defaults used for: %s\n", list.c_str());
}

void warn_no_progression(const PigProgression& p) {
  if (!p.R_lab_progression.allFinite())
    std::fprintf(stderr,
                 "warning: no progression frame (LASI never valid): pelvis and foot "
                 "progression angles are empty\n");
}

void report_upper_defaults(const PigModel& model) {
  if (model.upper_defaulted().empty()) return;
  std::string list;
  for (const std::string& d : model.upper_defaulted()) list += (list.empty() ? "" : ", ") + d;
  std::fprintf(stderr, "Plug-in-Gait upper-body defaults (0) used for: %s\n", list.c_str());
}

void write_angles(const Trial& trial, const Table& t, const std::string& out_path,
                  std::size_t segment_col, std::size_t segment_columns,
                  const std::vector<PigBones>& bones, int segments) {
  if (io::format_from_path(out_path) != io::TrialFormat::C3d) {
    write_angles(trial, t, out_path);
    return;
  }
  Table rest = t;  // the table without its segment columns
  rest.names.erase(rest.names.begin() + static_cast<std::ptrdiff_t>(segment_col),
                   rest.names.begin() + static_cast<std::ptrdiff_t>(segment_col + segment_columns));
  rest.columns.erase(
      rest.columns.begin() + static_cast<std::ptrdiff_t>(segment_col),
      rest.columns.begin() + static_cast<std::ptrdiff_t>(segment_col + segment_columns));
  Trial out = trial_with_outputs(trial, rest);
  const std::size_t frames = trial.frame_count();
  static const char* const kPoints[4] = {"O", "A", "L", "P"};
  for (int g = 0; g < segments; ++g)
    for (int k = 0; k < 4; ++k) {
      const std::string name = std::string(kPigSegmentNames[g]) + kPoints[k];
      std::size_t p;
      if (auto found = out.find(name))
        p = *found;
      else
        p = out.add_point(name, PointKind::ModelOutput, frames, "Plug-in-Gait segment");
      for (std::size_t f = 0; f < frames && f < bones.size(); ++f) {
        const PigBoneT<double>& b = bones[f][static_cast<std::size_t>(g)];
        out.point(f, p) = k == 0 ? b.origin : b.point(k - 1);
      }
    }
  io::write_trial(out, out_path, command_line());
}

void write_angles(const Trial& trial, const Table& t, const std::string& out_path) {
  if (io::format_from_path(out_path) == io::TrialFormat::C3d)
    io::write_trial(trial_with_outputs(trial, t), out_path, command_line());
  else if (io::format_from_path(out_path) == io::TrialFormat::Csv)
    io::write_csv(out_path, t);
  else
    throw UsageError("--out: expected a .csv or .c3d file or '-', got '" + out_path + "'");
}

}  // namespace gaitkin::cli
