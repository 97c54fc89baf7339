// Tests of include/gaitkin/gom/smooth.hpp: global optimisation over time. Expected values come
// from elsewhere: Ceres solving the same whole-trial problem (the optimum), the independent
// synthetic data set's ground truth (accuracy), the per-frame solver (no smoothing) and
// closed forms (an infinite weight leaves straight lines).
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "gaitkin/gom/batch.hpp"
#include "gaitkin/gom/residuals.hpp"
#include "gaitkin/gom/smooth.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/model_json.hpp"

// Ceres includes glog, whose CHECK() aborts; Catch's CHECK() must win in this file.
#undef CHECK
#include <catch2/catch.hpp>

#include "support/gom_helpers.hpp"
#include "support/smooth_baselines.hpp"

using namespace gaitkin;
using test::first_frames;
using test::tight;

namespace {

const std::string kDir = std::string(GAITKIN_TEST_DATA_DIR) + "/synthetic/";
constexpr double kDeg = 180.0 / M_PI;

#ifndef GAITKIN_SANITIZE_BUILD  // used by the Release-only cross-check
/// The second differences of the coordinates, weighted: sqrt(lambda_k) (q_k,r - 2 q_k,r+1 +
/// q_k,r+2), for Ceres.
struct SecondDifference {
  std::vector<double> sqrt_lambda;
  template <typename T>
  bool operator()(T const* const* q, T* r) const {
    for (std::size_t k = 0; k < sqrt_lambda.size(); ++k)
      r[k] = T(sqrt_lambda[k]) * (q[0][k] - T(2.0) * q[1][k] + q[2][k]);
    return true;
  }
};

/// The smoother's problem solved by Ceres from `start`: one parameter block per frame, one
/// FrameResidual block per frame, one SecondDifference block per three consecutive frames.
std::vector<double> ceres_smooth(const gom::Model& model, const std::vector<double>& markers,
                                 const std::vector<double>& lambda, std::vector<double> q) {
  const int n = model.dof_count();
  const std::size_t frames = q.size() / n, stride = 3 * model.marker_count();
  ceres::Problem problem;
  for (std::size_t f = 0; f < frames; ++f) {
    gom::FrameResidual fr;
    fr.model = &model;
    for (std::size_t m = 0; m < model.marker_count(); ++m) {
      const Eigen::Vector3d p(markers.data() + f * stride + 3 * m);
      if (p.allFinite()) fr.markers.push_back(static_cast<int>(m)), fr.measured.push_back(p);
    }
    problem.AddResidualBlock(gom::make_frame_cost(fr), nullptr, q.data() + f * n);
  }
  SecondDifference sd;
  for (double l : lambda) sd.sqrt_lambda.push_back(std::sqrt(l));
  for (std::size_t f = 0; f + 2 < frames; ++f) {
    auto* c = new ceres::DynamicAutoDiffCostFunction<SecondDifference, 6>(new SecondDifference(sd));
    for (int b = 0; b < 3; ++b) c->AddParameterBlock(n);
    c->SetNumResiduals(n);
    problem.AddResidualBlock(c, nullptr, q.data() + f * n, q.data() + (f + 1) * n,
                             q.data() + (f + 2) * n);
  }
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  o.function_tolerance = 1e-16;
  o.gradient_tolerance = 1e-14;
  o.parameter_tolerance = 1e-15;
  o.max_num_iterations = 200;
  ceres::Solver::Summary s;
  ceres::Solve(o, &problem, &s);
  REQUIRE(s.IsSolutionUsable());
  return q;
}
#endif

/// Largest |a - b| over the angles (degrees; `inversions` selects the ankle inversions or the
/// other angles) or, with `angles` false, the translations (mm).
double max_difference(const gom::Model& model, const std::vector<double>& a,
                      const std::vector<double>& b, bool angles, bool inversions = false) {
  const std::size_t n = static_cast<std::size_t>(model.dof_count());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const int k = static_cast<int>(i % n);
    const bool inversion = model.coordinate_names()[k].find("ankle_inv") != std::string::npos;
    if (model.is_translation(k) != angles && (!angles || inversion == inversions))
      worst = std::max(worst, std::abs(a[i] - b[i]) * (angles ? kDeg : 1.0));
  }
  return worst;
}

auto every_frame = [](std::size_t) { return true; };

}  // namespace

#ifndef GAITKIN_SANITIZE_BUILD
// Release only: Ceres's dense factorisation takes about 1.5 s a trial natively.
TEST_CASE("the smoother reaches the optimum Ceres finds for the same whole-trial problem",
          "[gom][smooth][ceres]") {
  const std::string set = GENERATE(std::string("noisy"), std::string("cluster"));
  CAPTURE(set);
  const gom::Model model = io::read_model_json(kDir + set + "/model.json");
  // 30 frames: Ceres factorises the whole problem densely (540 unknowns).
  const Trial trial = first_frames(io::read_csv(kDir + set + "/markers.csv"), 30);
  const std::vector<double> markers = gom::trial_markers(model, trial);
  gom::SmoothOptions opt;
  opt.frame.solver = tight();
  opt.function_tolerance = 1e-15;
  opt.max_iterations = 100;
  // Weights that differ by coordinate.
  opt.weights.assign(model.dof_count(), 30.0);
  for (std::size_t k = 0; k < opt.weights.size(); ++k) opt.weights[k] *= 1.0 + 10.0 * (k % 4);
  const gom::SmoothResult r = gom::smooth_frames(model, markers, trial.rate, opt);
  REQUIRE(r.piece_count == 1);
  const std::vector<double> c = ceres_smooth(model, markers, r.lambda, r.per_frame.q);
  CHECK(max_difference(model, r.trial.q, c, true) < 1e-6);
  // Ankle inversion is poorly observed (heel and toe only): as in test_gom's comparison of the
  // per-frame solvers, no cost-based stopping rule places it closer than ~1e-6 deg (seen with
  // 60 frames: 1.1e-6 deg on `noisy`).
  CHECK(max_difference(model, r.trial.q, c, true, true) < 1e-5);
  CHECK(max_difference(model, r.trial.q, c, false) < 1e-6);
  // The smoothed solution moved: it is not the per-frame one.
  CHECK(max_difference(model, r.trial.q, r.per_frame.q, true) > 0.1);
}
#endif

TEST_CASE("weight 0 gives the per-frame optimum, a huge weight straight lines", "[gom][smooth]") {
  const gom::Model model = io::read_model_json(kDir + "noisy/model.json");
  const Trial trial = first_frames(io::read_csv(kDir + "noisy/markers.csv"), 50);
  gom::SmoothOptions opt;
  opt.frame.solver = tight();
  opt.function_tolerance = 1e-15;
  opt.weight = 0.0;
  const gom::SmoothResult zero = gom::smooth_trial(model, trial, opt);
  CHECK(max_difference(model, zero.trial.q, zero.per_frame.q, true) < 1e-6);
  CHECK(max_difference(model, zero.trial.q, zero.per_frame.q, false) < 1e-6);
  opt.weight = 1e12;
  const gom::SmoothResult line = gom::smooth_trial(model, trial, opt);
  const std::size_t n = static_cast<std::size_t>(model.dof_count());
  double worst = 0.0;  // second differences, relative to the coordinate's range of motion
  for (std::size_t k = 0; k < n; ++k) {
    double lo = 1e300, hi = -1e300, dd = 0.0;
    for (std::size_t f = 0; f < trial.frame_count(); ++f) {
      lo = std::min(lo, line.trial.q[f * n + k]), hi = std::max(hi, line.trial.q[f * n + k]);
      if (f >= 2)
        dd = std::max(dd, std::abs(line.trial.q[f * n + k] - 2 * line.trial.q[(f - 1) * n + k] +
                                   line.trial.q[(f - 2) * n + k]));
    }
    worst = std::max(worst, dd / std::max(hi - lo, 1e-9));
  }
  CHECK(worst < 1e-6);
}

TEST_CASE("per-frame flags: markers that carried each frame, bridged frames, pieces",
          "[gom][smooth][gaps]") {
  const gom::Model model = io::read_model_json(kDir + "noisy/model.json");
  const Trial full = first_frames(io::read_csv(kDir + "noisy/markers.csv"), 300);
  // A foot without markers for 0.2 s (bridged), every marker gone for 0.05 s (bridged), and a
  // foot gone for 0.6 s (longer than max_gap_s: the trial splits and those frames stay NaN).
  const Trial trial = test::with_gaps(full, {{"LHEE", 40, 60},
                                             {"LTOE", 40, 60},
                                             {"*", 100, 105},
                                             {"RHEE", 180, 240},
                                             {"RTOE", 180, 240}});
  gom::SmoothOptions opt;
  opt.weight = 100.0;
  const gom::SmoothResult r = gom::smooth_trial(model, trial, opt);
  REQUIRE(r.piece_count == 2);
  const std::size_t n = static_cast<std::size_t>(model.dof_count());
  for (std::size_t f = 0; f < trial.frame_count(); ++f) {
    CAPTURE(f);
    const bool long_gap = f >= 180 && f < 240;
    const bool bridged = (f >= 40 && f < 60) || (f >= 100 && f < 105);
    CHECK(static_cast<bool>(r.bridged[f]) == bridged);
    CHECK((r.piece[f] < 0) == long_gap);
    CHECK(std::isfinite(r.trial.q[f * n]) == !long_gap);
    CHECK(std::isfinite(r.per_frame.q[f * n]) == !(long_gap || bridged));
    const int expected_markers = (f >= 100 && f < 105) ? 0 : (bridged || long_gap) ? 14 : 16;
    if (!long_gap) CHECK(r.trial.frames[f].markers_used == expected_markers);
    CHECK(r.trial.frames[f].status ==
          (long_gap ? gom::SolveStatus::TooFewMarkers : gom::SolveStatus::Converged));
  }
  CHECK(r.piece[0] == 0);
  CHECK(r.piece[299] == 1);
}

TEST_CASE("windows: a long piece solved in overlapping windows equals one solve", "[gom][smooth]") {
  const gom::Model model = io::read_model_json(kDir + "noisy/model.json");
#ifdef GAITKIN_SANITIZE_BUILD
  const std::size_t frames = 700;  // two windows still; the sanitizer build runs ~20x slower
#else
  const std::size_t frames = 1000;
#endif
  const Trial trial = first_frames(io::read_csv(kDir + "noisy/markers.csv"), frames);
  // The automatic weights; windows of 600 frames overlapping by 200 (measured on the whole
  // trial: 2.6e-4 deg and 1.5e-4 mm at most; 0.59 deg with an overlap of 50 frames, 1.3e-6 deg
  // with 300: combinations of coordinates the markers hardly see are smoothed far more than
  // any one coordinate, so a window's free end reaches far).
  gom::SmoothOptions opt;
  const gom::SmoothResult whole = gom::smooth_trial(model, trial, opt);
  opt.window_frames = 600;
  opt.overlap_frames = 200;
  const gom::SmoothResult windowed = gom::smooth_trial(model, trial, opt);
  CHECK(max_difference(model, whole.trial.q, windowed.trial.q, true) < 1e-3);
  CHECK(max_difference(model, whole.trial.q, windowed.trial.q, true, true) < 1e-3);
  CHECK(max_difference(model, whole.trial.q, windowed.trial.q, false) < 1e-3);
#ifndef GAITKIN_SANITIZE_BUILD
  // Two threads run the windows: the same numbers, bit for bit.
  opt.frame.threads = 2;
  const gom::SmoothResult two = gom::smooth_trial(model, trial, opt);
  CHECK(std::memcmp(two.trial.q.data(), windowed.trial.q.data(),
                    two.trial.q.size() * sizeof(double)) == 0);
#endif
}

TEST_CASE("angles 2 pi apart in the per-frame solution are made continuous before smoothing",
          "[gom][smooth]") {
  // Chunks of the per-frame solve are cold-started on their own (here from initial_q rows
  // shifted by 2 pi from frame 100 on, as Plug-in-Gait starts can be): the same poses, angles
  // 2 pi apart. Seen on the Vicon trial before the fix: 30 iterations and angles 13-56 deg off.
  const gom::Model model = io::read_model_json(kDir + "noisy/model.json");
  const Trial trial = first_frames(io::read_csv(kDir + "noisy/markers.csv"), 300);
  const std::size_t n = static_cast<std::size_t>(model.dof_count());
  gom::SmoothOptions opt;
  opt.weight = 100.0;
  const gom::SmoothResult plain = gom::smooth_trial(model, trial, opt);
  std::vector<double> start = plain.per_frame.q;
  for (std::size_t f = 100; f < trial.frame_count(); ++f) {
    start[f * n + 5] += 2 * M_PI;   // pelvis_rot
    start[f * n + 8] -= 2 * M_PI;   // Lhip_rot
    start[f * n + 17] += 4 * M_PI;  // Rankle_inv
  }
  const gom::SmoothResult shifted = gom::smooth_trial(model, trial, opt, start);
  CHECK(shifted.per_frame.q[150 * n + 5] - plain.per_frame.q[150 * n + 5] ==
        Approx(2 * M_PI).margin(1e-6));
  CHECK(max_difference(model, plain.trial.q, shifted.trial.q, true) < 1e-4);
  CHECK(max_difference(model, plain.trial.q, shifted.trial.q, true, true) < 1e-4);
  CHECK(max_difference(model, plain.trial.q, shifted.trial.q, false) < 1e-4);
}

TEST_CASE("impossible smoothing options are errors", "[gom][smooth]") {
  const gom::Model model = io::read_model_json(kDir + "noisy/model.json");
  const Trial trial = first_frames(io::read_csv(kDir + "noisy/markers.csv"), 30);
  const std::vector<double> m = gom::trial_markers(model, trial);
  gom::SmoothOptions opt;
  CHECK_THROWS_AS(gom::smooth_frames(model, m, 0.0, opt), InvalidArgument);
  CHECK_THROWS_AS(gom::smooth_frames(model, m, std::nan(""), opt), InvalidArgument);
  opt.weight = -1.0;
  CHECK_THROWS_AS(gom::smooth_frames(model, m, 100.0, opt), InvalidArgument);
  opt.weight = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(gom::smooth_frames(model, m, 100.0, opt), InvalidArgument);
  opt = {};
  opt.weights = {1.0, 2.0};
  CHECK_THROWS_AS(gom::smooth_frames(model, m, 100.0, opt), InvalidArgument);
  opt = {};
  opt.window_frames = 10;
  opt.overlap_frames = 5;
  CHECK_THROWS_AS(gom::smooth_frames(model, m, 100.0, opt), InvalidArgument);
  opt = {};
  opt.frame.method = gom::Method::Segment;
  CHECK_THROWS_AS(gom::smooth_frames(model, m, 100.0, opt), InvalidArgument);
  opt = {};
  opt.max_gap_s = -0.1;
  CHECK_THROWS_AS(gom::smooth_frames(model, m, 100.0, opt), InvalidArgument);
  opt = {};
  opt.signal_floor = -1.0;
  CHECK_THROWS_AS(gom::smooth_frames(model, m, 100.0, opt), InvalidArgument);
  opt = {};
  opt.statistics_stride = 0;
  CHECK_THROWS_WITH(gom::smooth_frames(model, m, 100.0, opt), Catch::Contains("statistics_stride"));
  opt = {};
  opt.signal_cutoff_hz = 50.0;  // the Nyquist frequency at 100 Hz
  CHECK_THROWS_AS(gom::smooth_frames(model, m, 100.0, opt), InvalidArgument);
}

TEST_CASE("on the clean trial the automatic weights do not smooth the truth away",
          "[gom][smooth][synthetic]") {
  const gom::Model model = io::read_model_json(kDir + "clean/model.json");
  const Trial trial = first_frames(io::read_csv(kDir + "clean/markers.csv"), 300);
  const Table truth = io::read_csv_table(kDir + "clean/truth.csv");
  const gom::SmoothResult r = gom::smooth_trial(model, trial);
  CHECK(r.noise_mm < 1e-3);
  for (int k = 0; k < model.dof_count(); ++k) {
    CAPTURE(model.coordinate_names()[k]);
    CHECK(test::coordinate_rmse(model, r.trial.q, k, truth, every_frame) < 1e-3);
  }
}

TEST_CASE("the weights' frame statistics on every 4th frame match those on every frame",
          "[gom][smooth][synthetic]") {
  // SmoothOptions::statistics_stride: the information, leverage and reach are averages over
  // the trial; sampled, they give the weights of all frames to 2 % here (measured 1.8 %).
  const gom::Model model = io::read_model_json(kDir + "noisy/model.json");
  const Trial trial = first_frames(io::read_csv(kDir + "noisy/markers.csv"), 400);
  gom::SmoothOptions all;
  all.statistics_stride = 1;
  const gom::SmoothResult a = gom::smooth_trial(model, trial, all);
  const gom::SmoothResult b = gom::smooth_trial(model, trial);  // every 4th frame
  CHECK(b.noise_mm == a.noise_mm);  // from every frame's residuals either way
  for (int k = 0; k < model.dof_count(); ++k) {
    CAPTURE(model.coordinate_names()[k], a.weights[k], b.weights[k]);
    CHECK(b.weights[k] == Approx(a.weights[k]).epsilon(0.03));
  }
}

#ifndef GAITKIN_SANITIZE_BUILD
// The acceptance (Release only: 1000 frames, three trials, five solves each).
TEST_CASE("on every noisy synthetic trial the smoother beats every baseline by 25 %",
          "[gom][smooth][synthetic]") {
  const std::string set =
      GENERATE(std::string("noisy"), std::string("noisy_light"), std::string("cluster"));
  CAPTURE(set);
  const gom::Model model = io::read_model_json(kDir + set + "/model.json");
  const Trial trial = io::read_csv(kDir + set + "/markers.csv");
  const Table truth = io::read_csv_table(kDir + set + "/truth.csv");
  const std::size_t n = static_cast<std::size_t>(model.dof_count());
  const gom::SmoothResult r = gom::smooth_trial(model, trial);
  const std::vector<double>& raw = r.per_frame.q;
  const std::vector<double> markers_lp =
      gom::solve_trial(model, test::lowpass_markers(trial, 6.0)).q;
  const std::vector<double> angles_lp = test::lowpass_coordinates(raw, n, trial.rate, 6.0);
  const std::vector<double> angles_winter = test::lowpass_coordinates(raw, n, trial.rate, 0.0);
  const double smooth = test::angle_rmse(model, r.trial.q, truth, every_frame);
  // The three baselines: the smoother at least 25 % below the best of them.
  double best = 1e300;
  for (const std::vector<double>* b : {&raw, &markers_lp, &angles_lp}) {
    const double e = test::angle_rmse(model, *b, truth, every_frame);
    CAPTURE(e, smooth);
    CHECK(smooth < e);
    best = std::min(best, e);
  }
  CAPTURE(best, smooth);
  CHECK(smooth <= 0.75 * best);
  // Each angle filtered at its own cut-off from Winter's residual analysis (reported beside
  // them): better than the 6 Hz filter, and still worse than the smoother (measured: the
  // smoother 21-29 % below it, docs/gom.md).
  CHECK(smooth < test::angle_rmse(model, angles_winter, truth, every_frame));
}

TEST_CASE("through gaps of up to 0.5 s the smoother gives angles where per-frame GOM has none",
          "[gom][smooth][gaps]") {
  const gom::Model model = io::read_model_json(kDir + "noisy/model.json");
  const Trial full = io::read_csv(kDir + "noisy/markers.csv");
  const Table truth = io::read_csv_table(kDir + "noisy/truth.csv");
  const std::size_t n = static_cast<std::size_t>(model.dof_count());
  // Feet without markers for 0.1-0.5 s, two at once in one place, a thigh marker missing over
  // one of them, and every marker for 0.1 s.
  const std::vector<test::MarkerGap> gaps = {
      {"LHEE", 100, 110}, {"LTOE", 100, 110}, {"RHEE", 250, 280}, {"RTOE", 250, 280},
      {"LHEE", 260, 300}, {"LTOE", 260, 300}, {"LTHI", 250, 300}, {"LHEE", 500, 550},
      {"LTOE", 500, 550}, {"*", 700, 710},    {"RHEE", 850, 900}, {"RTOE", 850, 900}};
  const Trial trial = test::with_gaps(full, gaps);
  const gom::SmoothResult r = gom::smooth_trial(model, trial);
  REQUIRE(r.piece_count == 1);
  std::vector<unsigned char> in_gap(trial.frame_count(), 0);
  for (const test::MarkerGap& g : gaps)
    if (g.marker != "LTHI")
      for (std::size_t f = g.from; f < g.to; ++f) in_gap[f] = 1;
  for (std::size_t f = 0; f < trial.frame_count(); ++f) {
    CAPTURE(f);
    CHECK(std::isfinite(r.per_frame.q[f * n]) == !in_gap[f]);
    for (std::size_t k = 0; k < n; ++k) CHECK(std::isfinite(r.trial.q[f * n + k]));
    CHECK(static_cast<bool>(r.bridged[f]) == static_cast<bool>(in_gap[f]));
  }
  // Outside the gaps: better than every baseline there.
  auto outside = [&](std::size_t f) { return !in_gap[f]; };
  const double smooth = test::angle_rmse(model, r.trial.q, truth, outside);
  const std::vector<double> markers_lp =
      gom::solve_trial(model, test::lowpass_markers(trial, 6.0)).q;
  for (const std::vector<double>& b :
       {r.per_frame.q, markers_lp, test::lowpass_coordinates(r.per_frame.q, n, trial.rate, 6.0)}) {
    CAPTURE(smooth);
    CHECK(smooth < test::angle_rmse(model, b, truth, outside));
  }
  // Inside them: the bridged angles stay within a few degrees of the truth (measured: 1.9 deg
  // RMS over every angle and bridged frame against 1.4 outside; the ankles, whose markers are
  // gone, carry most: dorsiflexion 2.2 and 3.6 deg).
  auto inside = [&](std::size_t f) { return in_gap[f] != 0; };
  CHECK(test::angle_rmse(model, r.trial.q, truth, inside) < 3.0);
}
#endif
