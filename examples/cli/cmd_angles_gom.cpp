// gaitkin angles TRIAL --method gom|segment: global optimisation with joint constraints (Lu &
// O'Connor 1999) or the unconstrained per-segment baseline (include/gaitkin/gom/), either of a
// user's chain model (--model MODEL.json: the model's joint coordinates are written) or of the
// Plug-in-Gait lower body calibrated from --static (Plug-in-Gait's output columns are written).
// Neither solver needs Ceres (only gom/residuals.hpp, the Ceres path, includes it; this file
// does not), so the command links no Ceres library (docs/architecture.md). The subcommand has
// parsed and checked the options and read (and pre-processed) TRIAL.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "angles_options.hpp"
#include "commands.hpp"
#include "gaitkin/gom/batch.hpp"
#include "gaitkin/gom/plugin_gait_model.hpp"
#include "gaitkin/gom/smooth.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/model_json.hpp"
#include "gaitkin/io/trial_io.hpp"

namespace gaitkin::cli {
namespace {

// A progress bar on stderr, drawn only when stderr is a terminal and the trial is long.
struct ProgressBar {
  bool on = false;
  void operator()(std::size_t done, std::size_t total) const {
    if (!on) return;
    const int width = 40;
    const int filled = static_cast<int>(width * done / std::max<std::size_t>(total, 1));
    std::fprintf(stderr, "\rsolving [%.*s%*s] %zu/%zu frames", filled,
                 "########################################", width - filled, "", done, total);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }
};

// The Plug-in-Gait lower body calibrated on --static, with the trial's progression frame
// (decided before the solve: a contradicted vertical stops here) and the solver's start.
struct PigGomSetup {
  gom::PigGomModel pig;
  PigProgression prog;
  std::vector<double> initial_q;
};

PigGomSetup pig_gom_setup(const AnglesOptions& a, const Trial& trial, gom::Method method,
                          bool quiet) {
  LabVerticalOptions vertical;
  vertical.stated = stated_up(a.up);
  vertical.prefix = marker_prefix(a, trial);
  PigProgression prog =
      pig_progression(trial, pig_find_markers(trial, vertical.prefix), 800.0, vertical);
  if (!quiet) report_vertical(prog.vertical);
  gom::PigGomOptions po;
  po.knee = gom::joint_type_from_string(a.knee);
  po.ankle = gom::joint_type_from_string(a.ankle);  // the executable checked the pair
  po.heel = !a.no_heel;
  po.subject_prefix = marker_prefix(a, trial);
  const AnglesSubject subject = angles_subject(a, trial, quiet);
  if (!subject.static_trial)
    throw UsageError("--method gom needs --static STATIC.c3d to calibrate the Plug-in-Gait model");
  const PigModel pig_model(subject.measurements);
  if (!quiet) report_defaults(pig_model);
  PigGomSetup s{gom::pig_gom_calibrate(pig_model, *subject.static_trial, po), std::move(prog), {}};
  double spread = 0;
  for (double m : s.pig.marker_spread_mm) spread = std::max(spread, m);
  if (!quiet)
    std::fprintf(stderr,
                 "gom model: Plug-in-Gait lower body, %s knees, %s ankles, %zu markers, %d "
                 "coordinates, calibrated on %zu static frames (marker spread up to %.2f mm)\n",
                 to_string(po.knee).c_str(), to_string(po.ankle).c_str(),
                 s.pig.model.marker_count(), s.pig.model.dof_count(), s.pig.static_frames_used,
                 spread);
  if (method != gom::Method::Segment)
    s.initial_q = gom::pig_gom_initial_q(s.pig, trial, po.subject_prefix);
  return s;
}

// What --smooth did, on stderr: the noise model and each coordinate's weight, the pieces and
// the frames bridged without a per-frame solution.
void report_smoothing(const gom::Model& model, const gom::SmoothResult& s, bool automatic) {
  std::size_t bridged = 0, outside = 0;
  for (std::size_t f = 0; f < s.piece.size(); ++f) {
    bridged += s.bridged[f];
    outside += s.piece[f] < 0;
  }
  std::fprintf(stderr, "smooth: %s weights", automatic ? "automatic" : "given");
  if (automatic) std::fprintf(stderr, " (marker noise %.2f mm)", s.noise_mm);
  std::fprintf(stderr, ":");
  for (int k = 0; k < model.dof_count(); ++k)
    std::fprintf(stderr, " %s %.3g", model.coordinate_names()[k].c_str(), s.weights[k]);
  std::fprintf(stderr,
               "\nsmooth: %zu piece%s, %zu frame%s bridged, %zu frame%s in no piece (NaN)\n",
               s.piece_count, s.piece_count == 1 ? "" : "s", bridged, bridged == 1 ? "" : "s",
               outside, outside == 1 ? "" : "s");
}

// The whole trial: solved frame by frame, or smoothed as AnglesOptions::smooth says (auto or a
// weight, checked by the executable). `smooth` (optional) receives what the smoother found,
// its `trial` moved into the result.
gom::TrialResult solve_or_smooth(const gom::Model& model, const Trial& trial,
                                 const gom::BatchOptions& opt, const std::vector<double>& initial_q,
                                 const AnglesOptions& a, gom::SmoothResult* smooth = nullptr) {
  if (a.smooth.empty()) return gom::solve_trial(model, trial, opt, initial_q);
  gom::SmoothOptions so;
  so.frame = opt;
  so.frame.progress = nullptr;  // the bar would end at the per-frame solve
  if (a.smooth != "auto") so.weight = std::stod(a.smooth);
  gom::SmoothResult s = gom::smooth_trial(model, trial, so, initial_q);
  gom::TrialResult r = std::move(s.trial);
  if (smooth) *smooth = std::move(s);
  return r;
}

}  // namespace

int run_angles_gom(const AnglesOptions& a, const Trial& trial) {
  const std::string& trial_path = a.trial;
  const std::string& out_path = a.out;
  const bool user_model = !a.model.empty();
  gom::BatchOptions opt;
  opt.threads = a.threads;
  opt.method = a.method == "segment" ? gom::Method::Segment : gom::Method::Analytic;
  ProgressBar bar;
  bar.on = isatty(STDERR_FILENO) && trial.frame_count() >= 1000;
  opt.progress = bar;

  // The model: a user's, or the Plug-in-Gait lower body calibrated on --static.
  std::optional<PigGomSetup> setup;
  if (!user_model) setup = pig_gom_setup(a, trial, opt.method, false);
  const std::optional<gom::PigGomModel> pig =
      setup ? std::optional<gom::PigGomModel>(setup->pig) : std::nullopt;
  const std::vector<double> initial_q = setup ? setup->initial_q : std::vector<double>{};
  const std::optional<PigProgression> prog =
      setup ? std::optional<PigProgression>(setup->prog) : std::nullopt;
  const gom::Model model = user_model ? io::read_model_json(a.model) : pig->model;
  // A model marker the trial lacks is missing in every frame: say so rather than solve quietly
  // without it (a static trial with LPSI/RPSI and a movement trial with SACR only, say).
  {
    const std::vector<int> cols = gom::marker_columns(model, trial);
    std::string missing;
    for (std::size_t k = 0; k < cols.size(); ++k)
      if (cols[k] < 0) missing += (missing.empty() ? "" : ", ") + model.markers()[k].name;
    if (!missing.empty())
      std::fprintf(stderr, "warning: '%s' has no marker %s of the model: solved without it\n",
                   trial_path.c_str(), missing.c_str());
  }

  const auto t0 = std::chrono::steady_clock::now();
  gom::TrialResult r;
  gom::SmoothResult smoothed;
  r = solve_or_smooth(model, trial, opt, initial_q, a, &smoothed);
  if (!a.smooth.empty()) report_smoothing(model, smoothed, a.smooth == "auto");
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  if (user_model) {
    io::write_csv(out_path, gom::coordinate_table(model, r, trial));
  } else {
    warn_no_progression(*prog);
    write_angles(trial, gom::pig_gom_table(*pig, r, trial, prog->R_lab_progression), out_path);
  }
  if (!a.poses.empty()) io::write_csv(a.poses, gom::pose_table(model, r, trial));
  std::size_t too_few = 0, failed = 0;
  for (const gom::FrameSummary& s : r.frames) {
    too_few += s.status == gom::SolveStatus::TooFewMarkers;
    failed += s.status == gom::SolveStatus::Failed;
  }
  if (too_few && opt.method == gom::Method::Segment)
    std::fprintf(stderr,
                 "solve: in %zu of %zu frames a segment had fewer than three points: what it "
                 "determines is NaN\n",
                 too_few, r.frame_count);
  else if (too_few)
    std::fprintf(stderr, "solve: %zu of %zu frames could not be solved (too few markers): NaN\n",
                 too_few, r.frame_count);
  if (failed)
    std::fprintf(stderr, "solve: %zu of %zu frames failed (non-finite cost): NaN\n", failed,
                 r.frame_count);
  if (a.stats) {
    const double frames = static_cast<double>(r.frame_count);
    std::fprintf(
        stderr,
        "solve: %zu frames in %.6f s (%.0f frames/s, %.2f iterations/frame, %.6g mean cost)\n",
        r.frame_count, secs, secs > 0 ? frames / secs : 0.0,
        frames > 0 ? static_cast<double>(r.total_iterations()) / frames : 0.0, r.mean_cost());
  }
  return 0;
}

// `gaitkin report --method gom`: the Plug-in-Gait lower body by global optimisation, quiet,
// with each model marker's residual RMS.
GomPigAngles gom_pig_angles(const AnglesOptions& a, const Trial& trial) {
  gom::BatchOptions opt;
  opt.threads = a.threads;
  const PigGomSetup s = pig_gom_setup(a, trial, opt.method, true);
  gom::SmoothResult smoothed;
  const gom::TrialResult r = solve_or_smooth(s.pig.model, trial, opt, s.initial_q, a, &smoothed);
  GomPigAngles out;
  if (!a.smooth.empty())
    out.smoothing = a.smooth == "auto"
                        ? detail::concat("smoothed over time, automatic weights (marker noise ",
                                         std::round(smoothed.noise_mm * 100) / 100, " mm)")
                        : "smoothed over time, weight " + a.smooth;
  out.table = gom::pig_gom_table(s.pig, r, trial, s.prog.R_lab_progression);
  for (std::size_t m = 0; m < r.marker_count; ++m) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t f = 0; f < r.frame_count; ++f) {
      const double d = r.marker_residual(f, m);
      if (std::isfinite(d)) {
        sum += d * d;
        ++n;
      }
    }
    out.marker_rms_mm.emplace_back(
        s.pig.model.markers()[m].name,
        n ? std::sqrt(sum / static_cast<double>(n)) : std::numeric_limits<double>::quiet_NaN());
  }
  for (const gom::FrameSummary& f : r.frames)
    out.unsolved_frames +=
        f.status == gom::SolveStatus::TooFewMarkers || f.status == gom::SolveStatus::Failed;
  return out;
}

}  // namespace gaitkin::cli
