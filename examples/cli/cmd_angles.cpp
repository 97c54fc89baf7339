// gaitkin angles TRIAL: lower-body Plug-in-Gait angles and joint centres of a trial (C3D, TRC
// or CSV), written as CSV: frame, time, the ten angles <name>_X,_Y,_Z (deg), then LHJC ...
// RAJC _X,_Y,_Z (mm). A thin layer over include/gaitkin/pig/lower_body.hpp.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/kinect_recording.hpp"
#include "gaitkin/io/subject_file.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/pig.hpp"

namespace gaitkin::cli {
namespace {

SubjectMeasurements read_subject(const std::string& path) {
  try {
    return io::read_subject(path);
  } catch (const InvalidArgument& e) {
    throw UsageError(std::string("--subject: ") + e.what());
  }
}

// A copy of `trial` with the angles as POINT:ANGLES points (as Nexus stores its model outputs)
// and the joint centres as plain points, replacing points of the same names.
Trial trial_with_outputs(const Trial& trial, const Table& t) {
  Trial out = trial;
  const std::size_t frames = trial.frame_count();
  for (std::size_t c = 2; c + 2 < t.column_count(); c += 3) {
    const std::string name = t.names[c].substr(0, t.names[c].size() - 2);  // drop "_X"
    const bool angle = name.find("Angles") != std::string::npos;
    std::size_t p;
    if (auto found = out.find(name)) {
      p = *found;
      out.kinds[p] = angle ? PointKind::Angle : PointKind::ModelOutput;
    } else {
      p = out.add_point(name, angle ? PointKind::Angle : PointKind::ModelOutput, frames,
                        angle ? "gaitkin Plug-in-Gait angle (deg)" : "gaitkin joint centre (mm)");
    }
    for (std::size_t f = 0; f < frames; ++f)
      out.point(f, p) = Eigen::Vector3d(t.columns[c][f], t.columns[c + 1][f], t.columns[c + 2][f]);
  }
  return out;
}

}  // namespace

AnglesSubject angles_subject(const Args& a, const Trial& trial, const std::string& trial_path) {
  AnglesSubject out;
  SubjectMeasurements& m = out.measurements;
  m = a.has("--subject") ? read_subject(a.get("--subject"))
                         : subject_from_parameters(trial.parameters);
  if (m.empty())
    throw InvalidArgument("'" + trial_path +
                          "' holds no subject measurements (no PROCESSING group): give --subject");
  if (!a.has("--static")) return out;
  const std::string static_path = a.get("--static");
  out.static_trial = io::read_trial(static_path);
  const Trial& st = *out.static_trial;
  const PigStaticCalibration cal = pig_static_calibration(PigModel(m), st, a.get("--prefix"));
  std::fprintf(stderr, "static calibration from %s (frames used: L %zu, R %zu):\n",
               static_path.c_str(), cal.frames_used[0], cal.frames_used[1]);
  const char* names[4] = {measurement::kLeftStaticPlantFlex, measurement::kLeftStaticRotOff,
                          measurement::kRightStaticPlantFlex, measurement::kRightStaticRotOff};
  const double values[4] = {cal.static_plant_flex[0], cal.static_rot_off[0],
                            cal.static_plant_flex[1], cal.static_rot_off[1]};
  for (int i = 0; i < 4; ++i) {
    const auto before = m.get(names[i]);
    if (before)
      std::fprintf(stderr, "  %-22s %.10f rad  (subject: %.10f, difference %.2e)\n", names[i],
                   values[i], *before, values[i] - *before);
    else
      std::fprintf(stderr, "  %-22s %.10f rad  (subject: none)\n", names[i], values[i]);
    if (!std::isfinite(values[i]))
      throw InvalidArgument("static calibration: no frame of '" + static_path +
                            "' has all the markers of that side");
  }
  m = cal.applied_to(m);
  return out;
}

void check_angles_out(const std::string& out_path) {
  bool ok = false;
  try {
    const io::TrialFormat f = io::format_from_path(out_path);
    ok = f == io::TrialFormat::Csv || f == io::TrialFormat::C3d;
  } catch (const InvalidArgument&) {
  }
  if (!ok) throw UsageError("--out: expected a .csv or .c3d file or '-', got '" + out_path + "'");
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

void write_angles(const Trial& trial, const Table& t, const std::string& out_path) {
  if (io::format_from_path(out_path) == io::TrialFormat::C3d)
    io::write_trial(trial_with_outputs(trial, t), out_path, command_line());
  else if (io::format_from_path(out_path) == io::TrialFormat::Csv)
    io::write_csv(out_path, t);
  else
    throw UsageError("--out: expected a .csv or .c3d file or '-', got '" + out_path + "'");
}

namespace {

// One line per output column: finite frames, min, mean, max.
void print_stats(std::FILE* out, const Table& t) {
  std::fprintf(out, "%-22s %7s %10s %10s %10s\n", "column", "frames", "min", "mean", "max");
  for (std::size_t c = 2; c < t.column_count(); ++c) {
    std::size_t n = 0;
    double lo = INFINITY, hi = -INFINITY, sum = 0;
    for (double v : t.columns[c]) {
      if (!std::isfinite(v)) continue;
      ++n;
      sum += v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    if (n == 0)
      std::fprintf(out, "%-22s %7zu %10s %10s %10s\n", t.names[c].c_str(), n, "-", "-", "-");
    else
      std::fprintf(out, "%-22s %7zu %10.4f %10.4f %10.4f\n", t.names[c].c_str(), n, lo,
                   sum / static_cast<double>(n), hi);
  }
}

// gaitkin angles --kinect-skeleton skeleton.csv: the thesis's chapter-2 Kinect-skeleton angles.
int run_kinect_skeleton_angles(const Args& a) {
  if (!a.positional.empty() || a.has("--subject") || a.has("--static") || a.flag("--static-trial"))
    throw UsageError("--kinect-skeleton takes no TRIAL, --subject or --static");
  const std::string walking = a.get("--walking", "toward");
  WalkingDirection d = WalkingDirection::TowardCamera;
  if (walking == "away")
    d = WalkingDirection::AwayFromCamera;
  else if (walking != "toward")
    throw UsageError("--walking: expected toward or away, got '" + walking + "'");
  const std::string out_path = a.get("--out", "-");
  if (io::format_from_path(out_path) != io::TrialFormat::Csv)
    throw UsageError("--out: expected a .csv file or '-' with --kinect-skeleton, got '" + out_path +
                     "'");
  const std::vector<KinectSkeletonFrame> frames =
      io::read_kinect_skeleton_csv(a.get("--kinect-skeleton"));
  const auto start = std::chrono::steady_clock::now();
  const Table t = kinect_angle_table(frames, gait_frame_in_camera(d));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  io::write_csv(out_path, t);
  if (a.flag("--stats"))
    std::fprintf(stderr, "angles: %zu frames in %.6f s (%.0f frames/s)\n", t.row_count(), seconds,
                 seconds > 0 ? static_cast<double>(t.row_count()) / seconds : 0.0);
  if (a.flag("--summary")) print_stats(out_path == "-" ? stderr : stdout, t);
  return 0;
}

}  // namespace

int run_angles(const std::vector<std::string>& argv) {
  const Args a =
      parse_args(argv, {"--help", "--stats", "--summary", "--static-trial", "--no-heel"},
                 {"--subject", "--static", "--out", "--prefix", "--kinect-skeleton", "--walking",
                  "--method", "--model", "--threads", "--poses", "--knee", "--ankle"});
  if (a.flag("--help")) {
    std::printf(
        "usage: gaitkin angles TRIAL [--subject SUBJECT.vsk|json|c3d] [--static STATIC.c3d]\n"
        "                     [--out angles.csv|angles.c3d|-] [--stats] [--summary]\n"
        "                     [--prefix SUBJECT:] [--static-trial]\n\n"
        "Lower-body Plug-in-Gait (Vicon Nexus 2.6.1) angles and joint centres of TRIAL (.c3d,\n"
        ".trc or .csv), as CSV: frame,time, then LPelvisAngles ... RFootProgressAngles _X,_Y,_Z\n"
        "(deg, Vicon's signs), then LHJC RHJC LKJC RKJC LAJC RAJC _X,_Y,_Z (mm); empty cells\n"
        "where an output is undefined. Measurements from --subject (.vsk or gaitkin JSON), else\n"
        "from TRIAL's C3D PROCESSING group. --static runs the static calibration on a static\n"
        "trial, reports StaticPlantFlex/StaticRotOff beside the subject's values (stderr) and\n"
        "uses them. --static-trial treats TRIAL itself as a static trial (HEE-TOE foot, as\n"
        "Vicon outputs it there). A .c3d output is a copy of TRIAL with the angles stored as\n"
        "POINT:ANGLES and the joint centres as points, as Nexus does. --stats prints\n"
        "'angles: N frames in T s (F frames/s)' on stderr, timing the computation alone;\n"
        "--summary prints frames, min, mean and max per column (stdout, or stderr when the\n"
        "CSV goes to stdout). --out defaults to '-' (stdout).\n\n"
        "gaitkin angles TRIAL --method gom|segment --subject S.vsk --static STATIC.c3d\n"
        "[--knee ball|universal|hinge] [--ankle universal|ball] [--no-heel] [--threads N]\n"
        "[--poses poses.csv] [--stats] [--out angles.csv|angles.c3d] fits the Plug-in-Gait lower\n"
        "body calibrated on STATIC by global optimisation with joint constraints (gom; Lu &\n"
        "O'Connor 1999) or segment by segment without joints (segment), and writes the same\n"
        "columns as Plug-in-Gait. With --model MODEL.json instead of --subject/--static it solves\n"
        "a user's chain model and writes its joint coordinates <joint>_<coordinate> (degrees,\n"
        "mm). --poses writes each segment's origin and rotation per frame; --stats prints\n"
        "'solve: N frames in T s (F frames/s, I iterations/frame, C mean cost)'; a progress bar\n"
        "is drawn on stderr for trials of 1000 frames or more when it is a terminal.\n\n"
        "gaitkin angles --kinect-skeleton skeleton.csv [--walking toward|away] [--out angles.csv]\n"
        "writes the thesis's chapter-2 Kinect-skeleton angles of a recording's skeleton.csv\n"
        "(docs/kinect.md): pelvis and hip (YXZ, Plug-in-Gait's signs) against the walking frame,\n"
        "knee flexion and ankle dorsiflexion as spatial angles in the _X columns (_Y, _Z "
        "empty).\n");
    return 0;
  }
  if (a.has("--kinect-skeleton")) {
    for (const char* o :
         {"--method", "--model", "--threads", "--poses", "--knee", "--ankle", "--prefix"})
      if (a.has(o)) throw UsageError(std::string(o) + " does not go with --kinect-skeleton");
    for (const char* f : {"--no-heel", "--static-trial", "--summary"})
      if (a.flag(f)) throw UsageError(std::string(f) + " does not go with --kinect-skeleton");
    return run_kinect_skeleton_angles(a);
  }
  const std::string method = a.get("--method", "pig");
  if (method == "gom" || method == "segment") {
#ifdef GAITKIN_CLI_HAVE_GOM
    return run_angles_gom(a);
#else
    throw UsageError("--method " + method +
                     " needs gaitkin built with Ceres (gaitkin::gom was not found)");
#endif
  }
  if (method != "pig")
    throw UsageError("--method: expected pig, gom or segment, got '" + method + "'");
  for (const char* o : {"--model", "--threads", "--poses", "--knee", "--ankle"})
    if (a.has(o)) throw UsageError(std::string(o) + " goes with --method gom or segment");
  if (a.flag("--no-heel")) throw UsageError("--no-heel goes with --method gom or segment");
  if (a.has("--walking")) throw UsageError("--walking goes with --kinect-skeleton");
  if (a.positional.size() != 1) throw UsageError("expected one TRIAL");
  const std::string trial_path = a.positional[0];
  const std::string out_path = a.get("--out", "-");
  const Trial trial = io::read_trial(trial_path);
  const SubjectMeasurements m = angles_subject(a, trial, trial_path).measurements;
  const std::string prefix = a.get("--prefix");
  check_angles_out(out_path);
  const PigModel model(m);
  report_defaults(model);
  PigTrialOptions o;
  o.subject_prefix = prefix;
  if (a.flag("--static-trial")) o.foot = PigFoot::Static;
  const auto start = std::chrono::steady_clock::now();
  const PigTrialResult r = pig_run_trial(model, trial, o);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  warn_no_progression(r.progression);
  write_angles(trial, r.table, out_path);
  if (a.flag("--stats")) {
    const std::size_t n = r.table.row_count();
    std::fprintf(stderr, "angles: %zu frames in %.6f s (%.0f frames/s)\n", n, seconds,
                 seconds > 0 ? static_cast<double>(n) / seconds : 0.0);
  }
  if (a.flag("--summary")) print_stats(out_path == "-" ? stderr : stdout, r.table);
  return 0;
}

}  // namespace gaitkin::cli
