// gaitkin convert IN OUT: converts a trial between C3D, TRC and CSV (and writes MOT), keeping
// every marker and model-output point; the formats come from the file extensions.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/io/trial_io.hpp"

namespace gaitkin::cli {

namespace {

struct ConvertOptions {
  std::string in, out, up;
};

int run_convert(const ConvertOptions& o) {
  const std::string& in = o.in;
  const std::string& out = o.out;
  if (in == out || (out != "-" && same_file(in, out)))
    throw UsageError("IN and OUT are the same file; gaitkin never overwrites its input");
  const io::TrialFormat out_format = io::format_from_path(out);
  if (!o.up.empty() && out_format != io::TrialFormat::C3d)
    throw UsageError("--up goes with a .c3d OUT: CSV, TRC and MOT files cannot state the vertical");
  Trial trial = read_input(in);
  if (!o.up.empty()) {
    // Record the stated vertical only once the data agree with it.
    LabVerticalOptions vertical;
    vertical.stated = stated_up(o.up);
    vertical.prefix = marker_prefix(AnglesOptions{}, trial);
    trial.up = lab_vertical(trial, vertical).up;
  }
  // Duplicate and empty labels are renamed in CSV, TRC and MOT: one line per point.
  write_output(trial, out, "convert");
  // TRC holds markers only, MOT joint angles only: say what was left out.
  std::size_t written = trial.point_count();
  const io::TrialFormat format = io::format_from_path(out);
  if (format == io::TrialFormat::Trc || format == io::TrialFormat::Mot) {
    const PointKind kept = format == io::TrialFormat::Trc ? PointKind::Marker : PointKind::Angle;
    const auto n =
        static_cast<std::size_t>(std::count(trial.kinds.begin(), trial.kinds.end(), kept));
    if (n < written)
      std::fprintf(stderr, "convert: %s holds %s only: %zu other points not written\n",
                   format == io::TrialFormat::Trc ? "TRC" : "MOT",
                   format == io::TrialFormat::Trc ? "markers" : "angles", written - n);
    written = n;
  }
  if (out != "-")
    std::fprintf(stderr, "convert: %zu points x %zu frames written to %s\n", written,
                 trial.frame_count(), out.c_str());
  return 0;
}

}  // namespace

Command add_convert(CLI::App& app) {
  auto o = std::make_shared<ConvertOptions>();
  CLI::App* sub = add_command(
      app, "convert", "convert a trial between C3D, TRC, CSV (and write MOT)",
      "gaitkin convert IN OUT [--up AXIS]",
      "Converts a trial: IN is .c3d, .trc or .csv (gaitkin's layout or a Vicon Nexus export),\n"
      "OUT is .c3d, .trc, .csv or .mot ('-' writes CSV to standard output). Markers and model\n"
      "outputs (angles, bone points) are all converted; C3D to C3D keeps every parameter group.\n"
      "OUT is written to a temporary file and renamed, so a failure leaves no half-written "
      "file.\n");
  add_input(sub, "IN", o->in, "the trial to read: .c3d, .trc or .csv");
  sub->add_option("OUT", o->out,
                  "the file to write: .c3d, .trc, .csv, .mot, or '-' (CSV on stdout)")
      ->required()
      ->type_name("FILE")
      ->check(output_path({"c3d", "trc", "csv", "mot"}, true));
  add_up(sub, o->up)
      ->description(
          "record the lab's vertical in a .c3d OUT (POINT:Y_SCREEN), once the pelvis and the\n"
          "force plates agree with it (a contradiction is an error)");
  return {sub, [o] { return run_convert(*o); }};
}

}  // namespace gaitkin::cli
