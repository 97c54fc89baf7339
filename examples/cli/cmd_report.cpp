// gaitkin report TRIAL... [--subject S.vsk] [--static STATIC.c3d] [--norms norms.json]
// -o report.html: one self-contained HTML page for a visit (io/report.hpp, docs/report.md).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/io/norms.hpp"
#include "gaitkin/io/report.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/pig.hpp"
#include "gaitkin/signal/cycles.hpp"
#include "gaitkin/signal/gap_fill.hpp"
#include "gaitkin/version.hpp"

namespace gaitkin::cli {
namespace {

struct ReportOptions {
  std::vector<std::string> trials;
  std::string subject, static_path, norms, out, up, prefix, title = "Gait analysis report";
  std::string curves = "cycles", method = "pig", smooth;
  int threads = 1;
  long fill_gaps = 0, points = 51;
  bool kinetics = false, anonymise = false;
};

// The lower-body angles: a frame where one is NaN counts as a frame without angles.
bool lower_body_angle(const std::string& name) {
  for (const char* b :
       {"PelvisAngles", "HipAngles", "KneeAngles", "AnkleAngles", "FootProgressAngles"})
    if (name.find(b) != std::string::npos) return true;
  return false;
}

// Per marker: frames missing (any coordinate NaN).
std::map<std::string, std::size_t> missing_frames(const Trial& t) {
  std::map<std::string, std::size_t> out;
  for (std::size_t p = 0; p < t.point_count(); ++p) {
    if (t.kinds[p] != PointKind::Marker) continue;
    std::size_t n = 0;
    for (std::size_t f = 0; f < t.frame_count(); ++f) n += !t.point(f, p).allFinite();
    if (n) out[t.labels[p]] = n;
  }
  return out;
}

int run_report(const ReportOptions& o) {
  for (const std::string& t : o.trials)
    if (t == o.out)
      throw UsageError("--out is one of the trials; gaitkin never overwrites its input");
  const bool gom = o.method == "gom";
  if (gom && o.static_path.empty())
    throw UsageError("--method gom needs --static STATIC.c3d to calibrate the Plug-in-Gait model");
  if (gom && o.kinetics)
    throw UsageError(
        "--kinetics goes with --method pig (the kinetics use Plug-in-Gait's segments)");
  if (!o.smooth.empty()) {
    if (!gom)
      throw UsageError("--smooth goes with --method gom (the smoother solves the joints' chain)");
    check_smooth_value(o.smooth);
  }
  io::ReportData d;
  d.title = o.title;
  d.subject = o.anonymise ? "(anonymised)" : o.subject;
  d.anonymised = o.anonymise;
  if (!o.anonymise) d.command_line = command_line();
  d.curves = o.curves == "mean-sd" ? io::ReportCurves::MeanSd : io::ReportCurves::Cycles;
  d.method = gom ? "global optimisation with joint constraints (Lu & O'Connor 1999) of the "
                   "Plug-in-Gait lower body"
                 : "Plug-in-Gait";
  if (!o.smooth.empty()) d.method += ", all frames together (smoothed over time, docs/gom.md)";
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  d.generated_by = std::string("gaitkin ") + version_string() + ", " + date;
  if (!o.norms.empty()) d.norms = io::read_norms_json(o.norms);
  d.points = d.norms ? d.norms->points : static_cast<std::size_t>(o.points);
  EventDetectionOptions detection;
  detection.up = stated_up(o.up);
  std::map<std::string, std::array<std::vector<std::vector<double>>, 2>> visit;
  for (const std::string& path : o.trials) {
    Trial trial = read_input(path);
    io::ReportTrial rt;
    rt.name = o.anonymise ? "Trial " + std::to_string(d.trials.size() + 1)
                          : io::detail::file_name_of(path);
    rt.frames = trial.frame_count();
    rt.rate = trial.rate;
    rt.first_frame = trial.first_frame;
    const std::map<std::string, std::size_t> before = missing_frames(trial);
    MarkerSteps steps;
    steps.fill_gaps = o.fill_gaps;
    process_markers(trial, steps, "report");
    const std::map<std::string, std::size_t> after = missing_frames(trial);
    for (const auto& [label, n] : before) {
      const auto it = after.find(label);
      rt.gaps.emplace_back(label, n, n - (it == after.end() ? 0 : it->second));
    }
    // The full body: its upper-body panels appear when the trial has the markers.
    PigOfTrialOptions po;
    po.subject = o.subject;
    po.static_path = o.static_path;
    po.prefix = o.prefix;
    po.up = o.up;
    po.body = PigBody::Full;
    po.kinetics = o.kinetics;
    PigTrialResult r;
    if (gom) {
      AnglesOptions a = angles_options_of(path, po);
      a.method = "gom";
      a.threads = o.threads;
      a.smooth = o.smooth;
      GomPigAngles g = gom_pig_angles(a, trial);
      r.table = std::move(g.table);
      if (!g.smoothing.empty()) rt.notes.push_back(g.smoothing);
      rt.marker_residual_rms_mm = std::move(g.marker_rms_mm);
      if (g.unsolved_frames)
        rt.notes.push_back(std::to_string(g.unsolved_frames) +
                           " frames unsolved (too few markers)");
    } else {
      r = pig_of_trial(path, trial, po, &rt.notes);
    }
    std::vector<std::size_t> cols, lower;
    for (std::size_t c = 0; c < r.table.column_count(); ++c) {
      const std::string& n = r.table.names[c];
      const bool curve = n.find("Angle") != std::string::npos ||
                         n.find("Moment") != std::string::npos ||
                         n.find("Power") != std::string::npos;
      if (!curve || column_side(n) == ColumnSide::Both) continue;
      if (lower_body_angle(n)) lower.push_back(c);
      cols.push_back(c);
      rt.columns.push_back(n);
    }
    for (std::size_t f = 0; f < r.table.row_count(); ++f) {
      bool nan = false;
      for (std::size_t c : lower) nan = nan || !std::isfinite(r.table.columns[c][f]);
      rt.frames_without_angles += nan;
    }
    const TrialEvents ev = trial_gait_events(trial, detection);
    rt.events = ev.events;
    rt.events_source = ev.detected ? "detected" : "stored";
    rt.cycles = cut_cycles(r.table, cols, trial.first_frame, rt.events, d.points);
    rt.spatiotemporal = spatiotemporal(trial, rt.events, detection);
    for (int s = 0; s < 2; ++s)
      for (const auto& cyc : rt.cycles[static_cast<std::size_t>(s)].curves)
        for (std::size_t k = 0; k < cols.size(); ++k)
          if (column_side(rt.columns[k]) == (s == 0 ? ColumnSide::Left : ColumnSide::Right))
            visit[rt.columns[k]][static_cast<std::size_t>(s)].push_back(cyc[k]);
    std::fprintf(stderr, "report: %s: %zu left and %zu right cycles (%s events)\n", rt.name.c_str(),
                 rt.cycles[0].cycles.size(), rt.cycles[1].cycles.size(), rt.events_source.c_str());
    if (rt.cycles[0].cycles.empty() && rt.cycles[1].cycles.empty()) {
      std::fprintf(stderr,
                   "warning: %s: no gait cycle (a foot strike to the next on one side): the "
                   "report has no curves of it\n",
                   rt.name.c_str());
      rt.notes.push_back("no gait cycle: no curves");
    }
    for (const std::string& n : rt.notes)
      if (n.rfind("no gait", 0) != 0)
        std::fprintf(stderr, "warning: %s: %s\n", rt.name.c_str(), n.c_str());
    d.trials.push_back(std::move(rt));
  }
  if (d.norms) {
    // The visit's mean curve of each side: over every cycle of every trial.
    std::map<std::string, std::vector<double>> means;
    for (const auto& [column, sides] : visit) {
      const std::size_t s = column[0] == 'L' ? 0 : 1;
      if (!sides[s].empty()) means[column] = curve_stats(sides[s]).mean;
    }
    d.scores = gait_profile(means, *d.norms);
    std::fprintf(stderr, "report: GPS %.2f deg (left %.2f, right %.2f)\n", d.scores->gps,
                 d.scores->gps_side[0], d.scores->gps_side[1]);
  }
  io::write_report_html(o.out, d);
  std::fprintf(stderr, "report: %zu trials written to %s\n", d.trials.size(), o.out.c_str());
  return 0;
}

}  // namespace

Command add_report(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* sub = add_command(
      app, "report", "a visit's trials as one self-contained HTML report",
      "gaitkin report TRIAL... [--subject S.vsk] [--static STATIC.c3d] [--norms norms.json]\n"
      "                      [--method pig|gom [--smooth [auto|WEIGHT]]] [--threads N] "
      "[--kinetics]\n"
      "                      [--curves cycles|mean-sd] [--anonymise]\n"
      "                      [--fill-gaps MAXFRAMES] [--points N] [--title TEXT] -o report.html",
      "One HTML page (inline SVG and CSS: it opens anywhere, prints to A4) for the trials of a\n"
      "visit: the kinematics in the clinical layout against the normal band (the kinetics\n"
      "with --kinetics, the upper body when the trials have its markers), the\n"
      "spatiotemporal parameters against the norms, the Gait Profile Score and the Movement\n"
      "Analysis Profile, the events and the data quality (docs/report.md).\n");
  sub->add_option("TRIAL", o->trials, "the visit's trials")
      ->required()
      ->type_name("TRIAL...")
      ->check(existing_file());
  add_subject(sub, o->subject);
  add_static(sub, o->static_path, "the static trial of --subject");
  add_prefix(sub, o->prefix);
  sub->add_option("--norms", o->norms, "normative data (gaitkin norms): bands and scores")
      ->type_name("norms.json")
      ->check(existing_file());
  add_fill_gaps(sub, o->fill_gaps, "Markers");
  sub->add_option("--points", o->points, "points per cycle without --norms (default 51)")
      ->type_name("N")
      ->check(whole_number(2, 1001));
  sub->add_option("--title", o->title, "the report's title")->type_name("TEXT");
  sub->add_option("--method", o->method,
                  "pig: Plug-in-Gait (default); gom: global optimisation of the Plug-in-Gait\n"
                  "lower body calibrated on --static, each marker's residual in the data quality")
      ->type_name("pig|gom")
      ->check(one_of({"pig", "gom"}));
  add_smooth(sub, o->smooth,
             "--method gom: all frames together, each coordinate's second differences\n"
             "penalised (as gaitkin angles --smooth; weights from the data by default)");
  sub->add_option("--threads", o->threads, "threads of the --method gom solve (default 1)")
      ->type_name("N")
      ->check(whole_number(1, 256));
  sub->add_flag("--kinetics", o->kinetics,
                "joint moments and powers from the force plates (cycles that struck a plate)");
  sub->add_option("--curves", o->curves,
                  "cycles: every cycle thin and the mean thick (default); mean-sd: the mean\n"
                  "and a band of +/- 1 SD per side")
      ->type_name("cycles|mean-sd")
      ->check(one_of({"cycles", "mean-sd"}));
  sub->add_flag("--anonymise", o->anonymise,
                "leave out the subject's name, the file names and the command line");
  add_up(sub, o->up);
  add_out(sub, o->out, "report.html", "the report", {"html"}, false)->required();
  return {sub, [o] { return run_report(*o); }};
}

}  // namespace gaitkin::cli
