// gaitkin norms build TRIAL... | --manifest controls.csv -o norms.json: normative data from a
// lab's control trials (mean and SD per variable and point over every cycle, and the
// spatiotemporal parameters); gaitkin norms import FILE.gcd|FILE.csv -o norms.json: the formats
// labs already have. docs/report.md, "Normative data".
#include <array>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/io/norms.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/pig.hpp"
#include "gaitkin/signal/cycles.hpp"
#include "gaitkin/stats/agreement.hpp"
#include "gaitkin/stats/norms.hpp"

namespace gaitkin::cli {

// ---- shared with gaitkin cycles and gaitkin batch (commands.hpp) --------------------------------

TrialEvents trial_gait_events(const Trial& trial, const EventDetectionOptions& detection) {
  TrialEvents out;
  out.events = gait_events_from_trial(trial);
  out.detected = out.events.empty();
  if (out.detected) {
    const EventDetection d = detect_gait_events(trial, detection);
    out.events = d.events;
    out.vertical = d.info.vertical;
  }
  return out;
}

GaitProfile trial_gait_profile(const Table& table, int first_frame,
                               const std::vector<GaitEvent>& events, const Norms& norms) {
  std::vector<std::size_t> cols;
  std::vector<std::string> names;
  for (const char* side : {"L", "R"})
    for (const char* v : kGpsVariables)
      if (auto c = table.find(std::string(side) + v)) {
        cols.push_back(*c);
        names.push_back(std::string(side) + v);
      }
  const std::array<SideCycles, 2> cyc = cut_cycles(table, cols, first_frame, events, norms.points);
  std::map<std::string, std::vector<double>> means;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::size_t side = names[k][0] == 'L' ? 0 : 1;
    if (!cyc[side].curves.empty()) means[names[k]] = cyc[side].stats[k].mean;
  }
  return gait_profile(means, norms);
}

namespace {

struct NormsOptions {
  std::vector<std::string> trials;
  std::string manifest, subject, static_path, out, up, prefix;
  long points = 51, subjects = 0;
};

// One control trial's angle table: Plug-in-Gait's with a subject, else the angles the file
// stores (Vicon's model outputs), their names without a subject prefix.
Table control_angles(const ManifestRow& row, const Trial& trial, const NormsOptions& o) {
  if (!row.subject.empty() || subject_from_parameters(trial.parameters).size() > 0) {
    PigOfTrialOptions po;
    po.subject = row.subject;
    po.static_path = row.static_path;
    po.prefix = o.prefix;
    po.up = o.up;
    return pig_of_trial(row.trial, trial, po).table;
  }
  Table t = table_from_trial(trial);
  for (std::string& n : t.names) n = normalised_column_name(n);
  bool any = false;
  for (const std::string& n : t.names) any = any || n.find("Angles") != std::string::npos;
  if (!any)
    throw InvalidArgument("'" + row.trial +
                          "' stores no angles and no subject is given (--subject, or a manifest's "
                          "subject column)");
  return t;
}

int run_norms_build(const NormsOptions& o) {
  std::vector<ManifestRow> rows;
  if (!o.manifest.empty()) {
    if (!o.trials.empty() || !o.subject.empty() || !o.static_path.empty())
      throw UsageError(
          "--manifest lists the trials with their subjects: give no TRIAL, "
          "--subject or --static with it");
    rows = read_manifest(o.manifest);
  } else {
    if (o.trials.empty()) throw UsageError("give the control trials, or --manifest");
    for (const std::string& t : o.trials) {
      ManifestRow r;
      r.trial = t;
      r.subject = o.subject;
      r.static_path = o.static_path;
      rows.push_back(r);
    }
  }
  for (const ManifestRow& r : rows)
    if (r.trial == o.out) throw UsageError("--out is one of the trials");
  const auto points = static_cast<std::size_t>(o.points);
  NormsBuilder builder(points);
  std::set<std::string> subjects;
  EventDetectionOptions detection;
  detection.up = stated_up(o.up);
  for (const ManifestRow& r : rows) {
    const Trial trial = read_input(r.trial);
    const Table t = control_angles(r, trial, o);
    std::vector<std::size_t> cols;
    std::vector<std::string> names;
    for (std::size_t c = 0; c < t.column_count(); ++c)
      if (t.names[c].find("Angle") != std::string::npos &&
          column_side(t.names[c]) != ColumnSide::Both) {
        cols.push_back(c);
        names.push_back(t.names[c]);
      }
    const TrialEvents ev = trial_gait_events(trial, detection);
    const auto cycles = cut_cycles(t, cols, trial.first_frame, ev.events, points);
    builder.add(names, cycles, spatiotemporal(trial, ev.events, detection));
    subjects.insert(r.subject.empty() ? r.trial : r.subject);
    std::fprintf(stderr, "norms: %s: %zu left and %zu right cycles (%s events), %zu variables\n",
                 r.trial.c_str(), cycles[0].cycles.size(), cycles[1].cycles.size(),
                 ev.detected ? "detected" : "stored", names.size());
  }
  const std::size_t n_subjects =
      o.subjects > 0 ? static_cast<std::size_t>(o.subjects) : subjects.size();
  const Norms n =
      builder.norms(n_subjects, "gaitkin norms build: " + std::to_string(rows.size()) + " trials");
  if (n.cycles == 0)
    throw InvalidArgument("no gait cycle in the control trials (no events stored or detected)");
  io::write_norms_json(o.out, n);
  std::fprintf(stderr,
               "norms: %zu variables at %zu points from %zu cycles of %zu trials (%zu subjects) "
               "written to %s\n",
               n.variables.size(), n.points, n.cycles, n.trials, n.subjects, o.out.c_str());
  return 0;
}

struct ImportOptions {
  std::string in, out;
};

int run_norms_import(const ImportOptions& o) {
  if (o.in == o.out) throw UsageError("IN and --out are the same file");
  const io::NormsImport imp = io::import_norms(o.in);
  for (const std::string& s : imp.skipped)
    std::fprintf(stderr, "norms import: '%s' left out (not a curve of mean and SD gaitkin knows)\n",
                 s.c_str());
  io::write_norms_json(o.out, imp.norms);
  std::fprintf(stderr, "norms import: %zu variables at %zu points written to %s\n",
               imp.norms.variables.size(), imp.norms.points, o.out.c_str());
  return 0;
}

}  // namespace

Command add_norms(CLI::App& app) {
  auto o = std::make_shared<NormsOptions>();
  auto io = std::make_shared<ImportOptions>();
  CLI::App* sub = add_command(
      app, "norms", "normative data from a lab's control trials, or imported",
      "gaitkin norms build TRIAL... [--subject S.vsk] [--static STATIC.c3d] -o norms.json\n"
      "       gaitkin norms build --manifest controls.csv -o norms.json\n"
      "       gaitkin norms import FILE.gcd|FILE.csv -o norms.json",
      "Normative data as gaitkin's JSON (docs/report.md): per angle, the mean and SD at\n"
      "--points points over every cycle of the control trials (both sides pooled), and the\n"
      "spatiotemporal parameters' means and SDs. `import` reads Vicon's normal-data .gcd or a\n"
      "CSV variable,percent,mean,sd.\n");
  sub->require_subcommand(1);
  CLI::App* build = add_command(
      *sub, "build", "norms from control trials",
      "gaitkin norms build TRIAL... [--subject S.vsk] [--static STATIC.c3d] [--points 51]\n"
      "                          [--subjects N] [--up AXIS] -o norms.json\n"
      "       gaitkin norms build --manifest controls.csv [--points 51] -o norms.json",
      "The angles are gaitkin's Plug-in-Gait when a subject is given (--subject, the\n"
      "manifest's subject column, or the trial's PROCESSING group), else the angles the trial\n"
      "stores (Vicon's model outputs). The events are the trial's stored ones, else detected\n"
      "from the markers. --subjects N states how many people the trials are of (default: the\n"
      "distinct subject files, a trial without one counting as one person).\n");
  build->add_option("TRIAL", o->trials, "the control trials")
      ->type_name("TRIAL...")
      ->check(existing_file());
  build->add_option("--manifest", o->manifest, "a CSV trial,subject,static (docs/batch.md)")
      ->type_name("controls.csv")
      ->check(existing_file());
  add_subject(build, o->subject);
  add_static(build, o->static_path, "the static trial of --subject");
  add_prefix(build, o->prefix);
  build->add_option("--points", o->points, "points per cycle (default 51: the GPS's 2 % steps)")
      ->type_name("N")
      ->check(whole_number(2, 1001));
  build->add_option("--subjects", o->subjects, "how many people the trials are of")
      ->type_name("N")
      ->check(whole_number(1, 1000000));
  add_up(build, o->up);
  add_out(build, o->out, "norms.json", "the normative data", {"json"}, false)->required();
  CLI::App* imp = add_command(*sub, "import", "norms from a .gcd or CSV file",
                              "gaitkin norms import FILE.gcd|FILE.csv -o norms.json",
                              "Vicon's normal-data .gcd ('!Name' then one 'mean sd' line per "
                              "point) or a CSV\nvariable,percent,mean,sd, as gaitkin's JSON.\n");
  add_input(imp, "FILE", io->in, "the .gcd or .csv file");
  add_out(imp, io->out, "norms.json", "the normative data", {"json"}, false)->required();
  return {sub,
          [o, io, build] { return build->parsed() ? run_norms_build(*o) : run_norms_import(*io); }};
}

}  // namespace gaitkin::cli
