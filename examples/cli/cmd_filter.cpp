// gaitkin filter IN OUT --cutoff HZ [--order N] [--type low|high] [--fill-gaps MAXFRAMES]
// [--all-points]: zero-phase Butterworth filtering of a trial's marker trajectories, run by
// run between gaps (filter_runs), after an optional spline fill of short gaps.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "args.hpp"
#include "commands.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/signal/filter.hpp"
#include "gaitkin/signal/gap_fill.hpp"

namespace gaitkin::cli {

int run_filter(const std::vector<std::string>& argv) {
  const Args a = parse_args(argv, {"--help", "--all-points"},
                            {"--cutoff", "--order", "--type", "--fill-gaps"});
  if (a.flag("--help")) {
    std::printf(
        "usage: gaitkin filter IN OUT --cutoff HZ [--order N] [--type low|high]\n"
        "                      [--fill-gaps MAXFRAMES] [--all-points]\n\n"
        "Zero-phase Butterworth filtering (forward and backward, as scipy's sosfiltfilt) of the\n"
        "marker trajectories of a trial. N is the design order (default 2: the usual gait\n"
        "'4th-order zero-lag' filter); --type low (default) or high. Each run of frames between\n"
        "gaps is filtered on its own; gaps stay gaps and runs too short for the filter's\n"
        "padding are kept unfiltered (counted on stderr). --fill-gaps first fills interior\n"
        "gaps of up to MAXFRAMES frames by a cubic spline. Model outputs (angles, bone points\n"
        "of kinds other than marker) are copied unless --all-points; analog channels are always\n"
        "copied. IN and OUT are .c3d, .trc or .csv (OUT '-' writes CSV to standard output).\n");
    return 0;
  }
  if (a.positional.size() != 2) throw UsageError("expected IN and OUT");
  if (!a.has("--cutoff")) throw UsageError("--cutoff HZ is required");
  const std::string& in = a.positional[0];
  const std::string& out = a.positional[1];
  std::error_code ec;
  if (in == out || (out != "-" && std::filesystem::equivalent(in, out, ec)))
    throw UsageError("IN and OUT are the same file; gaitkin never overwrites its input");
  const double cutoff = a.number("--cutoff", 0);
  const double order_value = a.number("--order", 2);
  if (order_value != std::floor(order_value) || order_value < 1 || order_value > 20)
    throw UsageError("--order: expected an integer from 1 to 20, got '" + a.get("--order") + "'");
  const std::string type = a.get("--type", "low");
  if (type != "low" && type != "high")
    throw UsageError("--type: expected low or high, got '" + type + "'");
  long fill = -1;
  if (a.has("--fill-gaps")) {
    const double v = a.number("--fill-gaps", 0);
    if (v != std::floor(v) || v < 1)
      throw UsageError("--fill-gaps: expected a whole number of frames >= 1, got '" +
                       a.get("--fill-gaps") + "'");
    fill = static_cast<long>(v);
  }
  io::format_from_path(out);  // an unknown output extension fails before any reading
  Trial trial = io::read_trial(in);
  const SecondOrderSections sos =
      butterworth_sos(static_cast<int>(order_value), cutoff, trial.rate,
                      type == "low" ? FilterType::LowPass : FilterType::HighPass);
  if (fill > 0) {
    SplineFillOptions o;
    o.max_gap_frames = static_cast<std::size_t>(fill);
    const GapFillReport r = spline_fill_gaps(trial, o);
    std::size_t left = 0;
    for (const auto& m : r.markers) left += m.missing_frames();
    std::fprintf(stderr, "filter: filled %zu marker frames in %zu markers; %zu still missing\n",
                 r.filled_frames(), r.markers.size(), left);
  }
  const bool all = a.flag("--all-points");
  const std::size_t frames = trial.frame_count();
  std::size_t points = 0, runs = 0, short_samples = 0;
  std::vector<double> x(frames);
  for (std::size_t p = 0; p < trial.point_count(); ++p) {
    if (!all && trial.kinds[p] != PointKind::Marker) continue;
    ++points;
    for (int c = 0; c < 3; ++c) {
      for (std::size_t f = 0; f < frames; ++f) x[f] = trial.point(f, p)[c];
      RunFilterReport r;
      const std::vector<double> y = filter_runs(sos, x, ShortRunPolicy::Keep, &r);
      for (std::size_t f = 0; f < frames; ++f) trial.point(f, p)[c] = y[f];
      if (c == 0) {
        runs += r.runs;
        short_samples += r.short_run_samples;
      }
    }
  }
  io::write_trial(trial, out, command_line());
  std::fprintf(stderr,
               "filter: %zu points filtered (%s-pass, design order %d, %g Hz at %g Hz), %zu runs,"
               " %zu frames in runs too short to filter kept raw\n",
               points, type.c_str(), static_cast<int>(order_value), cutoff, trial.rate, runs,
               short_samples);
  return 0;
}

}  // namespace gaitkin::cli
