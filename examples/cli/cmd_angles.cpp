// gaitkin angles TRIAL: Plug-in-Gait angles and joint centres of a trial (C3D, TRC or CSV),
// written as CSV: frame, time, the twelve lower-body angles <name>_X,_Y,_Z (deg), then LHJC ...
// RAJC _X,_Y,_Z (mm); --body full and --segments add the upper body and the segments. A thin layer
// over include/gaitkin/pig/ (gaitkin/pig.hpp); --method gom|segment is global optimisation
// (cmd_angles_gom.cpp).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "angles_options.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/force_plates.hpp"
#include "gaitkin/io/kinect_recording.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/pig.hpp"

namespace gaitkin::cli {
namespace {

// One line per output column: finite frames, min, mean, max.
void print_column_summary(std::FILE* out, const Table& t) {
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

// Refuses each option of `names` given on the command line.
void refuse_given(const AnglesOptions& a, std::initializer_list<const char*> names,
                  const std::string& why) {
  for (const char* n : names)
    if (a.given.count(n)) throw UsageError(std::string(n) + " " + why);
}

// gaitkin angles --kinect-skeleton skeleton.csv: the thesis's chapter-2 Kinect-skeleton angles.
int run_kinect_skeleton_angles(const AnglesOptions& a) {
  if (!a.trial.empty() || a.given.count("--subject") || a.given.count("--static") ||
      a.given.count("--static-trial"))
    throw UsageError("--kinect-skeleton takes no TRIAL, --subject or --static");
  refuse_given(a,
               {"--method", "--model", "--threads", "--poses", "--knee", "--ankle", "--prefix",
                "--no-heel", "--summary", "--cutoff", "--order", "--fill-gaps", "--up", "--smooth"},
               "does not go with --kinect-skeleton");
  const std::string& out_path = a.out;
  if (io::format_from_path(out_path) != io::TrialFormat::Csv)
    throw UsageError("--out: expected a .csv file or '-' with --kinect-skeleton, got '" + out_path +
                     "'");
  const WalkingDirection d =
      a.walking == "away" ? WalkingDirection::AwayFromCamera : WalkingDirection::TowardCamera;
  const std::vector<KinectSkeletonFrame> frames = io::read_kinect_skeleton_csv(a.kinect_skeleton);
  const auto start = std::chrono::steady_clock::now();
  const Table t = kinect_angle_table(frames, gait_frame_in_camera(d));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  io::write_csv(out_path, t);
  if (a.stats)
    std::fprintf(stderr, "angles: %zu frames in %.6f s (%.0f frames/s)\n", t.row_count(), seconds,
                 seconds > 0 ? static_cast<double>(t.row_count()) / seconds : 0.0);
  return 0;
}

// --plate-feet "auto,invalid,L,R": one setting per plate (auto|left|right|invalid, or A L R X).
std::vector<PlateFoot> parse_plate_feet(const std::string& text) {
  std::vector<PlateFoot> feet;
  if (text.empty()) return feet;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string v =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    try {
      feet.push_back(plate_foot_from_string(v));
    } catch (const InvalidArgument&) {
      throw UsageError(
          "--plate-feet: expected auto, left, right or invalid (or A, L, R, X) per "
          "plate, separated by commas, got '" +
          v + "'");
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return feet;
}

// --kinetics: Plug-in-Gait's kinetics appended to the angle table (same frames), the contacts
// reported on stderr.
void append_kinetics(const AnglesOptions& a, const PigModel& model, const Trial& trial,
                     const PigTrialOptions& o, PigTrialResult& r) {
  Table& table = r.table;
  const std::vector<ForcePlate> plates = io::read_force_plates(trial);
  if (plates.empty())
    throw UsageError("--kinetics needs force plates; '" + a.trial +
                     "' has none (no FORCE_PLATFORM group, or its USED is not 1 to 64)");
  report_plate_notes(plates, "angles");
  PigKineticsOptions ko;
  ko.trial = o;
  ko.window = a.grf_window == "contact" ? GrfWindow::Contact : GrfWindow::Nexus;
  ko.contacts.feet = parse_plate_feet(a.plate_feet);
  if (ko.contacts.feet.size() > plates.size())
    throw UsageError("--plate-feet: " + std::to_string(ko.contacts.feet.size()) +
                     " settings for the trial's " + std::to_string(plates.size()) + " plates");
  const PigKineticsResult k = pig_run_kinetics(model, trial, plates, ko, &r);
  std::fprintf(stderr, "angles: kinetics with body mass %g kg, foot length L %.1f R %.1f mm\n",
               k.body_mass_kg, k.foot_length_mm[0], k.foot_length_mm[1]);
  std::size_t used = 0;
  for (const PlateContact& c : k.contacts) {
    used += c.valid;
    std::fprintf(
        stderr, "  plate %d  %-5s frames %g-%g  %s\n", c.plate, c.side ? side_name(*c.side) : "-",
        trial.frame_number(c.first), trial.frame_number(c.last),
        c.valid
            ? ("used, ground reaction over frames " +
               std::to_string(trial.first_frame + static_cast<int>(a.grf_window == "contact"
                                                                       ? c.first
                                                                       : c.window_first)) +
               "-" +
               std::to_string(trial.first_frame +
                              static_cast<int>(a.grf_window == "contact" ? c.last : c.window_last)))
                  .c_str()
            : ("not used: " + c.reason).c_str());
  }
  if (used == 0)
    std::fprintf(stderr,
                 "angles: no valid contact on any plate: the joint kinetics are those of "
                 "feet in the air\n");
  for (std::size_t c = 2; c < k.table.column_count(); ++c) {
    table.names.push_back(k.table.names[c]);
    table.columns.push_back(k.table.columns[c]);
  }
}

// --body full: says what the trial lacks for the upper body (its outputs are then empty).
void warn_upper_body(const PigTrialResult& r, std::size_t frames) {
  if (!r.upper_progression.R_lab_progression.allFinite())
    std::fprintf(stderr,
                 "warning: no upper-body progression frame (C7 never valid): head and thorax "
                 "angles are empty\n");
  if (frames > 0 && !std::isfinite(r.lengths.head_size_mm))
    std::fprintf(stderr,
                 "warning: no frame with both LFHD and RFHD: the head segment and the centre of "
                 "mass are empty\n");
}

// The option rules of --method gom|segment that need no model: checked before any reading.
void check_gom_options(const AnglesOptions& a) {
  refuse_given(a, {"--static-trial", "--summary"}, "goes with --method pig");
  if (a.has("--smooth")) {
    if (a.method != "gom")
      throw UsageError("--smooth goes with --method gom (the smoother solves the joints' chain)");
    check_smooth_value(a.smooth);
  }
  refuse_given(a, {"--walking"}, "goes with --kinect-skeleton");
  const bool user_model = !a.model.empty();
  if (user_model) {
    refuse_given(a, {"--knee", "--ankle", "--static", "--subject", "--prefix", "--up"},
                 "goes with the Plug-in-Gait model (without --model), not with --model");
    refuse_given(a, {"--no-heel"}, "goes with the Plug-in-Gait model (without --model)");
    if (io::format_from_path(a.out) != io::TrialFormat::Csv)
      throw UsageError("--out: expected a .csv file or '-' with --model, got '" + a.out + "'");
    return;
  }
  if (a.method == "segment" && a.no_heel)
    throw UsageError(
        "--method segment needs three points per segment: the foot's are HEE, TOE and the AJC, "
        "so --no-heel goes with --method gom only");
  if (a.static_path.empty())
    throw UsageError("--method " + a.method +
                     " needs --model MODEL.json, or --static STATIC.c3d to calibrate the "
                     "Plug-in-Gait lower body");
  if (a.knee != "ball" && a.ankle == "universal")
    throw UsageError(
        "--ankle universal needs --knee ball (the universal ankle turns about the tibia's axes, "
        "which a " +
        a.knee + " knee's shank does not keep)");
}

int run_angles(AnglesOptions a) {
  if (a.kinect_skeleton.empty() && a.trial.empty()) throw UsageError("expected one TRIAL");
  if (!a.given.count("--out") && isatty(STDOUT_FILENO))
    throw UsageError(
        "not writing CSV to a terminal: give -o angles.csv (or .c3d), pipe the output, or give "
        "-o - to print it here");
  if (!a.kinect_skeleton.empty()) return run_kinect_skeleton_angles(a);
  if (a.out != "-" && same_file(a.trial, a.out))
    throw UsageError("TRIAL and --out are the same file; gaitkin never overwrites its input");
  if (a.has("--order") && a.cutoff_hz <= 0)
    throw UsageError(a.given.count("--order")
                         ? "--order goes with --cutoff (no filter is run without a cut-off)"
                         : "the pipeline file's [filter] order goes with a cutoff (no filter is "
                           "run without a cut-off)");
  // A knee other than ball takes the ball ankle unless --ankle says otherwise (the universal
  // ankle needs a ball knee).
  if (a.knee != "ball" && !a.has("--ankle")) a.ankle = "ball";
  // `smooth` from --config goes with --method gom only; for another method it is not used (a
  // [model] key the method does not take), given on the command line it is refused below.
  if (a.method != "gom" && !a.given.count("--smooth") && a.from_file.count("--smooth")) {
    a.smooth.clear();
    a.from_file.erase("--smooth");
  }
  const bool gom = a.method == "gom" || a.method == "segment";
  if (gom && a.kinetics)
    throw UsageError("--kinetics goes with --method pig (Plug-in-Gait's own kinematics)");
  if (a.kinetics && a.static_trial)
    throw UsageError("--kinetics does not go with --static-trial (a static trial has no gait)");
  if (gom && (a.has("--body") || a.segments))
    throw UsageError(
        "--body and --segments go with --method pig (the gom model is the lower "
        "body's joints only)");
  if (gom) {
    check_gom_options(a);
  } else {
    refuse_given(a,
                 {"--model", "--threads", "--poses", "--knee", "--ankle", "--no-heel", "--smooth"},
                 "goes with --method gom or segment");
    if (!a.kinetics) refuse_given(a, {"--plate-feet", "--grf-window"}, "goes with --kinetics");
    refuse_given(a, {"--walking"}, "goes with --kinect-skeleton");
  }
  Trial trial = read_input(a.trial);
  MarkerSteps steps;
  steps.fill_gaps = a.fill_gaps;
  steps.cutoff_hz = a.cutoff_hz;
  steps.order = a.order;
  process_markers(trial, steps, "angles");
  if (gom) return run_angles_gom(a, trial);
  const SubjectMeasurements m = angles_subject(a, trial).measurements;
  const PigModel model(m);
  report_defaults(model);
  PigTrialOptions o;
  o.body = a.body == "full" ? PigBody::Full : PigBody::Lower;
  o.segments = a.segments;
  if (o.body == PigBody::Full) report_upper_defaults(model);
  o.subject_prefix = marker_prefix(a, trial);
  o.up = stated_up(a.up);
  if (a.static_trial) o.foot = PigFoot::Static;
  const auto start = std::chrono::steady_clock::now();
  // The kinetics reuse the kept frames; a .c3d output with --segments stores the kept segments.
  o.keep_frames = a.kinetics || (a.segments && io::format_from_path(a.out) == io::TrialFormat::C3d);
  PigTrialResult r = pig_run_trial(model, trial, o);
  const std::size_t segment_col = pig_column_names(o.body).size();
  const std::size_t segment_columns = r.table.column_count() - segment_col;
  if (o.body == PigBody::Full) warn_upper_body(r, trial.frame_count());
  if (a.kinetics) append_kinetics(a, model, trial, o, r);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report_vertical(r.progression.vertical);
  warn_no_progression(r.progression);
  if (o.segments)
    write_angles(trial, r.table, a.out, segment_col, segment_columns, r.bones,
                 pig_segment_count(o.body));
  else
    write_angles(trial, r.table, a.out);
  if (a.stats) {
    const std::size_t n = r.table.row_count();
    std::fprintf(stderr, "angles: %zu frames in %.6f s (%.0f frames/s)\n", n, seconds,
                 seconds > 0 ? static_cast<double>(n) / seconds : 0.0);
  }
  if (a.summary) print_column_summary(a.out == "-" ? stderr : stdout, r.table);
  return 0;
}

const char* const kAnglesText =
    "Plug-in-Gait (Vicon Nexus 2.6.1) angles and joint centres of TRIAL (.c3d, .trc or\n"
    ".csv), as CSV: frame,time, then LPelvisAngles ... RFootProgressAngles, LAbsAnkleAngle,\n"
    "RAbsAnkleAngle _X,_Y,_Z (deg, Vicon's signs), then LHJC RHJC LKJC RKJC LAJC RAJC\n"
    "_X,_Y,_Z (mm); empty cells where an output is undefined. --body full adds the upper\n"
    "body: LHeadAngles ... RWristAngles (deg), LSJC RSJC LEJC REJC LWJC RWJC LHND RHND (mm),\n"
    "CentreOfMass, CentreOfMassFloor (mm); --segments then adds the segments (docs/cli.md).\n"
    "Measurements from --subject (.vsk or gaitkin JSON), else from TRIAL's C3D PROCESSING\n"
    "group. A .c3d output is a copy of TRIAL with the angles\n"
    "stored as POINT:ANGLES and the joint centres as points, as Nexus does. --out defaults to\n"
    "'-' (stdout), which is refused when stdout is a terminal (give -o -). With --fill-gaps\n"
    "and --cutoff, TRIAL's markers are gap-filled and low-pass filtered first, as\n"
    "gaitkin filter does.\n\n"
    "With --kinetics (force plates needed), the kinetics follow the joint centres:\n"
    "L/R GroundReactionForce (N/kg), NormalisedGRF (%BW), GroundReactionMoment (N.mm/kg),\n"
    "AnkleForce, KneeForce, HipForce (N/kg), AnkleMoment, KneeMoment, HipMoment (N.mm/kg),\n"
    "AnklePower, KneePower, HipPower (W/kg), as Nexus computes them (docs/kinetics.md); a\n"
    ".c3d output stores them as POINT:FORCES, MOMENTS and POWERS.\n\n"
    "gaitkin angles TRIAL --method gom|segment --subject S.vsk --static STATIC.c3d\n"
    "[--knee ball|universal|hinge] [--ankle universal|ball] [--no-heel] [--threads N]\n"
    "[--poses poses.csv] [--stats] [--out angles.csv|angles.c3d] fits the Plug-in-Gait lower\n"
    "body calibrated on STATIC by global optimisation with joint constraints (gom; Lu &\n"
    "O'Connor 1999) or segment by segment without joints (segment), and writes the same\n"
    "columns as Plug-in-Gait. With --model MODEL.json instead of --subject/--static it solves\n"
    "a user's chain model and writes its joint coordinates <joint>_<coordinate> (degrees,\n"
    "mm). A progress bar is drawn on stderr for trials of 1000 frames or more when it is a\n"
    "terminal.\n\n"
    "gaitkin angles --kinect-skeleton skeleton.csv [--walking toward|away] [--out angles.csv]\n"
    "writes the thesis's chapter-2 Kinect-skeleton angles of a recording's skeleton.csv\n"
    "(docs/kinect.md): pelvis and hip (YXZ, Plug-in-Gait's signs) against the walking frame,\n"
    "knee flexion and ankle dorsiflexion as spatial angles in the _X columns (_Y, _Z empty).\n";

}  // namespace

Command add_angles(CLI::App& app) {
  auto o = std::make_shared<AnglesOptions>();
  CLI::App* sub = add_command(
      app, "angles", "Plug-in-Gait angles and joint centres of a trial, as CSV",
      "gaitkin angles TRIAL [--subject SUBJECT.vsk|json|c3d] [--static STATIC.c3d]\n"
      "                     [-o|--out angles.csv|angles.c3d|-] [--stats] [--summary]\n"
      "                     [--prefix SUBJECT:] [--up AXIS] [--static-trial]\n"
      "                     [--body lower|full] [--segments]\n"
      "                     [--kinetics [--plate-feet A,X,..] [--grf-window nexus|contact]]\n"
      "                     [--config pipeline.ini]\n"
      "                     [--fill-gaps MAXFRAMES] [--cutoff HZ [--order N]]",
      kAnglesText);
  // First: its callback sets the other options from the file before their own callbacks run.
  add_pipeline_config(sub, o->from_file);
  sub->add_option("TRIAL", o->trial, "the trial: .c3d, .trc or .csv")
      ->type_name("FILE")
      ->check(existing_file());
  add_out(sub, o->out, "angles.csv|angles.c3d|-",
          "CSV, or a copy of TRIAL in C3D with the angles as POINT:ANGLES; '-' writes CSV to\n"
          "standard output (the default, refused on a terminal)",
          {"csv", "c3d"}, true);
  add_subject(sub, o->subject);
  add_static(sub, o->static_path,
             "run the static calibration on a static trial, report StaticPlantFlex and\n"
             "StaticRotOff beside the subject's values (stderr) and use them");
  add_prefix(sub, o->prefix);
  add_up(sub, o->up);
  sub->add_flag("--static-trial", o->static_trial,
                "treat TRIAL itself as a static trial (HEE-TOE foot, as Vicon outputs it there)");
  sub->add_flag("--stats", o->stats,
                "print 'angles: N frames in T s (F frames/s)' on stderr, timing the computation\n"
                "alone; with --method gom|segment 'solve: N frames in T s (F frames/s,\n"
                "I iterations/frame, C mean cost)'");
  sub->add_flag("--summary", o->summary,
                "print frames, min, mean and max per column (stdout, or stderr when the CSV\n"
                "goes to stdout)");

  sub->add_option("--body", o->body,
                  "lower (default): the lower body; full: then the upper body's angles and\n"
                  "joint centres and the whole-body centre of mass")
      ->type_name("lower|full")
      ->check(one_of({"lower", "full"}));
  sub->add_flag("--segments", o->segments,
                "add the segments PEL ... RTO (with --body full also HED ... RHN) as Vicon's\n"
                "CSV export: <SEG>_RX,_RY,_RZ (helical vector, deg), _TX,_TY,_TZ (origin),\n"
                "_SX,_SY,_SZ (size, mm); a .c3d output stores them as the points xxxO,\n"
                "xxxA, xxxL, xxxP");
  const std::string kinetics = "Kinetics (Plug-in-Gait, force plates)";
  sub->add_flag("--kinetics", o->kinetics,
                "add the ground reaction, joint forces, moments and powers (needs force plates)")
      ->group(kinetics);
  sub->add_option("--plate-feet", o->plate_feet,
                  "per plate, as Nexus's plate settings: auto (default), left, right or invalid\n"
                  "(or A, L, R, X), separated by commas, in FORCE_PLATFORM order")
      ->type_name("LIST")
      ->group(kinetics);
  sub->add_option("--grf-window", o->grf_window,
                  "frames a plate loads its foot: nexus (default; while the ankle is over the\n"
                  "plate, as Nexus) or contact (while the plate carries more than 20 N)")
      ->type_name("nexus|contact")
      ->check(one_of({"nexus", "contact"}))
      ->group(kinetics);

  const std::string markers = "Marker pre-processing ([filter], [gaps] in --config)";
  add_fill_gaps(sub, o->fill_gaps, markers);
  add_lowpass(sub, o->cutoff_hz, o->order, false, markers);

  const std::string model = "Model ([model] in --config)";
  sub->add_option("--method", o->method,
                  "Plug-in-Gait (default), global optimisation with joint constraints (gom; Lu &\n"
                  "O'Connor 1999) or segment by segment without joints (segment)")
      ->type_name("pig|gom|segment")
      ->check(one_of({"pig", "gom", "segment"}))
      ->group(model);
  sub->add_option("--knee", o->knee, "gom/segment: the knee joint (default ball)")
      ->type_name("ball|universal|hinge")
      ->check(one_of({"ball", "universal", "hinge"}))
      ->group(model);
  sub->add_option("--ankle", o->ankle,
                  "gom/segment: the ankle joint (default universal, Plug-in-Gait's own foot;\n"
                  "ball with a hinge or universal knee)")
      ->type_name("universal|ball")
      ->check(one_of({"universal", "ball"}))
      ->group(model);
  sub->add_flag("--no-heel", o->no_heel,
                "gom: leave HEE out of the foot, as Plug-in-Gait's dynamic foot does")
      ->group(model);
  sub->add_option("--model", o->model,
                  "gom/segment: solve a user's chain model (gaitkin's model JSON, docs/gom.md)\n"
                  "and write its joint coordinates instead of Plug-in-Gait's columns")
      ->type_name("MODEL.json")
      ->check(existing_file())
      ->group(model);
  add_smooth(sub, o->smooth,
             "gom: estimate all frames together, each coordinate's second differences\n"
             "penalised; weights from the data (auto, the default) or one WEIGHT for all;\n"
             "bridges gaps of up to 0.5 s (docs/gom.md)")
      ->group(model);
  add_threads(sub, o->threads)->group(model);
  sub->add_option("--poses", o->poses,
                  "gom/segment: write each segment's origin (mm) and rotation matrix per frame")
      ->type_name("poses.csv")
      ->check(output_path({"csv"}, false))
      ->group(model);

  const std::string kinect = "Kinect skeleton";
  sub->add_option("--kinect-skeleton", o->kinect_skeleton,
                  "the Kinect-skeleton angles of a recording's skeleton.csv, instead of TRIAL")
      ->type_name("skeleton.csv")
      ->check(existing_file())
      ->group(kinect);
  add_walking(sub, o->walking,
              "with --kinect-skeleton: walking toward (default) or away from the camera")
      ->group(kinect);
  return {sub, [o, sub] {
            AnglesOptions a = *o;
            a.given = given_options(sub, a.from_file);
            return run_angles(a);
          }};
}

}  // namespace gaitkin::cli
