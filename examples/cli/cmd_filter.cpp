// gaitkin filter IN OUT --cutoff HZ [--order N] [--type low|high] [--fill-gaps MAXFRAMES]
// [--all-points]: zero-phase Butterworth filtering of a trial's marker trajectories, run by
// run between gaps (filter_runs), after an optional spline fill of short gaps. The same steps
// run before the model in `gaitkin angles` (process_markers()).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <system_error>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/signal/filter.hpp"
#include "gaitkin/signal/gap_fill.hpp"

namespace gaitkin::cli {

void process_markers(Trial& trial, const MarkerSteps& steps, const char* who) {
  std::optional<SecondOrderSections> sos;  // designed first: a bad cut-off fails before any work
  if (steps.cutoff_hz > 0)
    sos = butterworth_sos(steps.order, steps.cutoff_hz, trial.rate,
                          steps.high_pass ? FilterType::HighPass : FilterType::LowPass);
  if (steps.fill_gaps > 0) {
    SplineFillOptions o;
    o.max_gap_frames = static_cast<std::size_t>(steps.fill_gaps);
    const GapFillReport r = spline_fill_gaps(trial, o);
    std::size_t left = 0;
    for (const auto& m : r.markers) left += m.missing_frames();
    if (who)
      std::fprintf(stderr, "%s: filled %zu marker frames in %zu markers; %zu still missing\n", who,
                   r.filled_frames(), r.markers.size(), left);
  }
  if (!sos) return;
  const std::size_t frames = trial.frame_count();
  // Less than one period of the cut-off in the trial: what comes out is set by the padding at
  // the ends more than by the data (a low-pass flattens to a line through the end values).
  const double seconds = static_cast<double>(frames) / trial.rate;
  if (who && steps.cutoff_hz * seconds < 1.0)
    std::fprintf(stderr,
                 "%s: warning: the cut-off's period (%g s) is longer than the trial (%g s): the "
                 "result is set by the padding at its ends more than by the data\n",
                 who, 1.0 / steps.cutoff_hz, seconds);
  std::size_t points = 0, runs = 0, short_samples = 0;
  std::vector<double> x(frames);
  for (std::size_t p = 0; p < trial.point_count(); ++p) {
    if (!steps.all_points && trial.kinds[p] != PointKind::Marker) continue;
    ++points;
    for (int c = 0; c < 3; ++c) {
      for (std::size_t f = 0; f < frames; ++f) x[f] = trial.point(f, p)[c];
      RunFilterReport r;
      const std::vector<double> y = filter_runs(*sos, x, ShortRunPolicy::Keep, &r);
      for (std::size_t f = 0; f < frames; ++f) trial.point(f, p)[c] = y[f];
      if (c == 0) {
        runs += r.runs;
        short_samples += r.short_run_samples;
      }
    }
  }
  if (!who) return;
  std::fprintf(stderr,
               "%s: %zu points filtered (%s-pass, design order %d, %g Hz at %g Hz), %zu runs,"
               " %zu frames in runs too short to filter kept raw\n",
               who, points, steps.high_pass ? "high" : "low", steps.order, steps.cutoff_hz,
               trial.rate, runs, short_samples);
}

namespace {

struct FilterOptions {
  std::string in, out, type = "low";
  MarkerSteps steps;
};

int run_filter(const FilterOptions& o) {
  if (o.in == o.out || (o.out != "-" && same_file(o.in, o.out)))
    throw UsageError("IN and OUT are the same file; gaitkin never overwrites its input");
  MarkerSteps steps = o.steps;
  steps.high_pass = o.type == "high";
  Trial trial = read_input(o.in);
  process_markers(trial, steps, "filter");
  write_output(trial, o.out, "filter");
  return 0;
}

}  // namespace

Command add_filter(CLI::App& app) {
  auto o = std::make_shared<FilterOptions>();
  CLI::App* sub = add_command(
      app, "filter", "zero-phase Butterworth filtering of markers, with optional gap filling",
      "gaitkin filter IN OUT --cutoff HZ [--order N] [--type low|high]\n"
      "                      [--fill-gaps MAXFRAMES] [--all-points]",
      "Zero-phase Butterworth filtering (forward and backward, as scipy's sosfiltfilt) of the\n"
      "marker trajectories of a trial. Each run of frames between gaps is filtered on its own;\n"
      "gaps stay gaps and runs too short for the filter's padding are kept unfiltered (counted\n"
      "on stderr). Model outputs (angles, bone points of kinds other than marker) are copied\n"
      "unless --all-points; analog channels are always copied. A cut-off at or above Nyquist\n"
      "fails (exit 1), never a silently different filter.\n");
  add_input(sub, "IN", o->in, "the trial to filter: .c3d, .trc or .csv");
  sub->add_option("OUT", o->out,
                  "the file to write: .c3d, .trc, .csv, .mot, or '-' (CSV on stdout)")
      ->required()
      ->type_name("FILE")
      ->check(output_path({"c3d", "trc", "csv", "mot"}, true));
  add_lowpass(sub, o->steps.cutoff_hz, o->steps.order, true, "Options");
  sub->add_option("--type", o->type, "low-pass (default) or high-pass")
      ->type_name("low|high")
      ->check(one_of({"low", "high"}));
  add_fill_gaps(sub, o->steps.fill_gaps, "Options");
  sub->add_flag("--all-points", o->steps.all_points,
                "filter model outputs too (beware angles that wrap at +-180 deg)");
  return {sub, [o] { return run_filter(*o); }};
}

}  // namespace gaitkin::cli
