// Frames per second of global optimisation (gom::solve_frames) on the shared synthetic trials
// (tests/data/synthetic): the analytic-Jacobian Levenberg-Marquardt against the straightforward
// Ceres path (one ceres::Problem per frame, autodiff, DENSE_QR, warm start), both with Ceres's
// default tolerances, in the same run; by trial length (1k, 10k frames: the 1000-frame trial
// repeated), marker count (16 on `noisy`, 34 on `cluster`), model (hinge knee 18 coordinates,
// ball knee 22) and threads (1, 2). BM_ratio prints the analytic / Ceres ratio directly.
// BM_tiny_* solve the same frames with ceres::TinySolver (Ceres's small dense solver), fed the
// same analytic Jacobian (dense) or autodiff, and BM_ceres_reused_problem one ceres::Problem
// reused across frames, for the solver choice in docs/gom.md.
#include <benchmark/benchmark.h>
#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

#include <time.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "gaitkin/gom/batch.hpp"
#include "gaitkin/gom/plugin_gait_model.hpp"
#include "gaitkin/gom/residuals.hpp"
#include "gaitkin/gom/smooth.hpp"
#include "gaitkin/gom/solve.hpp"
#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/model_json.hpp"
#include "gaitkin/io/vsk.hpp"

namespace {

using namespace gaitkin;

const std::string kDir = std::string(GAITKIN_TEST_DATA_DIR) + "/synthetic/";

struct Case {
  gom::Model model;
  std::vector<double> markers;  // frames x markers x 3
  std::size_t frames = 0;
};

/// `set`'s markers for `model`, the 1000 frames repeated to `frames`.
Case load(const std::string& set, const gom::Model& model, std::size_t frames) {
  const Trial trial = io::read_csv(kDir + set + "/markers.csv");
  const std::vector<double> one = gom::trial_markers(model, trial);
  Case c{model, {}, frames};
  c.markers.reserve(frames * 3 * model.marker_count());
  while (c.markers.size() < frames * 3 * model.marker_count()) {
    const std::size_t left = frames * 3 * model.marker_count() - c.markers.size();
    c.markers.insert(c.markers.end(), one.begin(),
                     one.begin() + static_cast<std::ptrdiff_t>(std::min(left, one.size())));
  }
  return c;
}

gom::Model model_of(const std::string& set, bool ball_knee) {
  if (ball_knee) return gom::lower_body_model(gom::JointType::Ball, gom::JointType::Universal);
  return io::read_model_json(kDir + set + "/model.json");
}

/// frames/s (a rate over the benchmark's time) and iterations per frame, `frames` per iteration.
void set_counters(benchmark::State& state, std::size_t frames, long iterations) {
  const double total = static_cast<double>(state.iterations()) * static_cast<double>(frames);
  state.SetItemsProcessed(static_cast<std::int64_t>(total));
  state.counters["frames/s"] = benchmark::Counter(total, benchmark::Counter::kIsRate);
  state.counters["it/frame"] = static_cast<double>(iterations) / total;
}

/// Solves the case's frames with `opt` once per benchmark iteration.
void solve_case(benchmark::State& state, const Case& c, const gom::BatchOptions& opt) {
  long iterations = 0;
  for (auto _ : state) {
    const gom::TrialResult r = gom::solve_frames(c.model, c.markers, opt);
    iterations += r.total_iterations();
    benchmark::DoNotOptimize(r.q.data());
  }
  set_counters(state, c.frames, iterations);
}

void run(benchmark::State& state, const std::string& set, bool ball_knee, gom::Method method,
         int threads) {
  const std::size_t frames = static_cast<std::size_t>(state.range(0));
  const Case c = load(set, model_of(set, ball_knee), frames);
  gom::BatchOptions opt;
  opt.method = method;
  opt.threads = threads;
  solve_case(state, c, opt);
}

void BM_analytic_noisy(benchmark::State& s) { run(s, "noisy", false, gom::Method::Analytic, 1); }
void BM_ceres_noisy(benchmark::State& s) { run(s, "noisy", false, gom::Method::Ceres, 1); }
void BM_analytic_cluster(benchmark::State& s) {
  run(s, "cluster", false, gom::Method::Analytic, 1);
}
void BM_ceres_cluster(benchmark::State& s) { run(s, "cluster", false, gom::Method::Ceres, 1); }
void BM_analytic_ball_knee(benchmark::State& s) { run(s, "noisy", true, gom::Method::Analytic, 1); }
void BM_ceres_ball_knee(benchmark::State& s) { run(s, "noisy", true, gom::Method::Ceres, 1); }
void BM_analytic_noisy_2threads(benchmark::State& s) {
  run(s, "noisy", false, gom::Method::Analytic, 2);
}
void BM_ceres_noisy_2threads(benchmark::State& s) { run(s, "noisy", false, gom::Method::Ceres, 2); }

// Single-thread rates are per CPU second of the benchmark thread: on a shared machine that is
// the one-core figure (wall time also counts the other users). Thread runs report wall time
// and, separately, the CPU time of the whole process.
BENCHMARK(BM_analytic_noisy)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ceres_noisy)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_analytic_cluster)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ceres_cluster)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_analytic_ball_knee)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ceres_ball_knee)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_analytic_noisy)
    ->Name("BM_analytic_noisy_1thread_wall")
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_analytic_noisy_2threads)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_ceres_noisy_2threads)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// The Ceres path with what only it can do: a robust loss (Huber, 10 mm) or joint-range bounds
/// (knee flexion within [-10, 150] deg, every other angle within +/- 2 pi), `noisy`, 1k frames.
void run_ceres_option(benchmark::State& state, bool bounds) {
  const std::size_t frames = static_cast<std::size_t>(state.range(0));
  const Case c = load("noisy", model_of("noisy", false), frames);
  gom::BatchOptions opt;
  opt.method = gom::Method::Ceres;
  if (bounds) {
    const int n = c.model.dof_count();
    opt.ceres.lower.assign(static_cast<std::size_t>(n), -2 * M_PI);
    opt.ceres.upper.assign(static_cast<std::size_t>(n), 2 * M_PI);
    const std::vector<std::string> names = c.model.coordinate_names();
    for (int k = 0; k < n; ++k) {
      if (c.model.is_translation(k)) {
        opt.ceres.lower[static_cast<std::size_t>(k)] = -1e6;
        opt.ceres.upper[static_cast<std::size_t>(k)] = 1e6;
      } else if (names[static_cast<std::size_t>(k)].find("knee_flex") != std::string::npos) {
        opt.ceres.lower[static_cast<std::size_t>(k)] = -10 * M_PI / 180;
        opt.ceres.upper[static_cast<std::size_t>(k)] = 150 * M_PI / 180;
      }
    }
  } else {
    opt.ceres.loss = gom::RobustLoss::Huber;
    opt.ceres.loss_scale_mm = 10.0;
  }
  solve_case(state, c, opt);
}
void BM_ceres_huber_noisy(benchmark::State& s) { run_ceres_option(s, false); }
void BM_ceres_bounds_noisy(benchmark::State& s) { run_ceres_option(s, true); }
BENCHMARK(BM_ceres_huber_noisy)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ceres_bounds_noisy)->Arg(1000)->Unit(benchmark::kMillisecond);

/// Residuals and their dense analytic Jacobian (column-major, as TinySolver wants) for
/// ceres::TinySolver: the same derivatives as solve_frame() (axis x (marker - centre) per
/// rotation, the axis per translation), written into a dense matrix.
struct TinyAnalytic {
  using Scalar = double;
  enum { NUM_RESIDUALS = Eigen::Dynamic, NUM_PARAMETERS = 18 };
  const gom::Model* model = nullptr;
  gom::Data* d = nullptr;
  std::vector<int> markers;  // measured markers of the frame

  int NumResiduals() const { return 3 * static_cast<int>(markers.size()); }
  bool operator()(const double* q, double* r, double* J) const {
    gom::detail::evaluate(*model, *d, q, d->poses.data(), d->dof_axis.data(), d->dof_point.data(),
                          d->marker_lab.data());
    const int nr = NumResiduals();
    if (J) std::fill(J, J + static_cast<std::ptrdiff_t>(nr) * NUM_PARAMETERS, 0.0);
    for (std::size_t i = 0; i < markers.size(); ++i) {
      const std::size_t m = static_cast<std::size_t>(markers[i]);
      const gom::Marker& mk = model->markers()[m];
      const double sw = std::sqrt(mk.weight);
      const Eigen::Vector3d e = d->marker_lab[m] - d->measured[m];
      for (int a = 0; a < 3; ++a) r[3 * i + static_cast<std::size_t>(a)] = sw * e[a];
      if (!J) continue;
      for (int k : model->chain_dofs(static_cast<std::size_t>(mk.segment))) {
        const Eigen::Vector3d col =
            model->is_translation(k)
                ? Eigen::Vector3d(d->dof_axis[k])
                : Eigen::Vector3d(d->dof_axis[k].cross(d->marker_lab[m] - d->dof_point[k]));
        for (int a = 0; a < 3; ++a)
          J[static_cast<std::ptrdiff_t>(k) * nr + 3 * static_cast<std::ptrdiff_t>(i) + a] =
              sw * col[a];
      }
    }
    return true;
  }
};

/// Autodiff residuals for ceres::TinySolverAutoDiffFunction (gom::FrameResidual, sized).
struct TinyAutodiff : gom::FrameResidual {
  int NumResiduals() const { return 3 * static_cast<int>(markers.size()); }
};

/// The hinge-knee model (18 coordinates) on `noisy`, frame by frame with ceres::TinySolver,
/// cold-started at each chunk of 100 frames and warm-started inside, as solve_frames() does.
void run_tiny(benchmark::State& state, bool autodiff) {
  const std::size_t frames = static_cast<std::size_t>(state.range(0));
  const Case c = load("noisy", model_of("noisy", false), frames);
  if (c.model.dof_count() != TinyAnalytic::NUM_PARAMETERS) {
    state.SkipWithError("the noisy model does not have 18 coordinates");
    return;
  }
  gom::Data d(c.model);
  const std::size_t stride = 3 * c.model.marker_count();
  long iterations = 0;
  Eigen::Matrix<double, 18, 1> x;
  for (auto _ : state) {
    for (std::size_t f = 0; f < frames; ++f) {
      const double* m = c.markers.data() + f * stride;
      bool ok = false;
      gom::set_measured_markers(c.model, d, m, &ok);
      if (f % 100 == 0) gom::cold_start(c.model, d, m, x.data());
      std::vector<int> measured;
      for (std::size_t k = 0; k < c.model.marker_count(); ++k)
        if (d.valid[k]) measured.push_back(static_cast<int>(k));
      if (autodiff) {
        TinyAutodiff fn;
        fn.model = &c.model;
        fn.markers = measured;
        for (int k : measured) fn.measured.push_back(d.measured[static_cast<std::size_t>(k)]);
        ceres::TinySolverAutoDiffFunction<TinyAutodiff, Eigen::Dynamic, 18> f_ad(fn);
        ceres::TinySolver<decltype(f_ad)> solver;
        iterations += solver.Solve(f_ad, &x).iterations;
      } else {
        TinyAnalytic fn;
        fn.model = &c.model;
        fn.d = &d;
        fn.markers = std::move(measured);
        ceres::TinySolver<TinyAnalytic> solver;
        iterations += solver.Solve(fn, &x).iterations;
      }
      benchmark::DoNotOptimize(x.data());
    }
  }
  set_counters(state, frames, iterations);
}
void BM_tiny_analytic_noisy(benchmark::State& s) { run_tiny(s, false); }
void BM_tiny_autodiff_noisy(benchmark::State& s) { run_tiny(s, true); }
BENCHMARK(BM_tiny_analytic_noisy)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_tiny_autodiff_noisy)->Arg(1000)->Unit(benchmark::kMillisecond);

/// One ceres::Problem built once and reused for every frame (the residual block's functor
/// gets each frame's markers; possible on `noisy`, which misses no marker), Ceres's defaults as
/// solve_frame_ceres() sets them, cold start per chunk of 100 frames, warm start inside. The
/// cost function as the library's (dynamic autodiff, `fixed` false) or fixed-size
/// (ceres::AutoDiffCostFunction<FrameResidual, 48, 18>, as the library's Ceres path was until
/// session 12): the same Problem and solver in one binary, so the two differ only there.
void run_reused_problem(benchmark::State& state, bool fixed) {
  const std::size_t frames = static_cast<std::size_t>(state.range(0));
  const Case c = load("noisy", model_of("noisy", false), frames);
  const std::size_t nm = c.model.marker_count(), stride = 3 * nm;
  if (c.model.dof_count() != 18 || nm != 16) {
    state.SkipWithError("the noisy model does not have 18 coordinates and 16 markers");
    return;
  }
  for (double v : c.markers)
    if (!std::isfinite(v)) {
      state.SkipWithError("a marker is missing: one fixed Problem cannot hold the frame");
      return;
    }
  auto* residual = new gom::FrameResidual;  // owned by the cost function
  residual->model = &c.model;
  for (std::size_t k = 0; k < nm; ++k) residual->markers.push_back(static_cast<int>(k));
  residual->measured.resize(nm);
  Eigen::Matrix<double, 18, 1> x = Eigen::Matrix<double, 18, 1>::Zero();
  ceres::Problem problem;
  ceres::CostFunction* cost = nullptr;
  if (fixed) {
    cost = new ceres::AutoDiffCostFunction<gom::FrameResidual, 48, 18>(residual);
  } else {
    auto* dynamic =
        new ceres::DynamicAutoDiffCostFunction<gom::FrameResidual, gom::detail::kCeresStride>(
            residual);
    dynamic->AddParameterBlock(18);
    dynamic->SetNumResiduals(48);
    cost = dynamic;
  }
  problem.AddResidualBlock(cost, nullptr, x.data());
  const gom::SolverOptions defaults;
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = defaults.max_iterations;
  so.function_tolerance = defaults.function_tolerance;
  so.gradient_tolerance = defaults.gradient_tolerance;
  so.parameter_tolerance = defaults.parameter_tolerance;
  so.initial_trust_region_radius = defaults.initial_trust_region_radius;
  so.min_relative_decrease = defaults.min_relative_decrease;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  gom::Data d(c.model);
  long iterations = 0;
  for (auto _ : state) {
    for (std::size_t f = 0; f < frames; ++f) {
      const double* m = c.markers.data() + f * stride;
      for (std::size_t k = 0; k < nm; ++k)
        residual->measured[k] = Eigen::Vector3d(m[3 * k], m[3 * k + 1], m[3 * k + 2]);
      if (f % 100 == 0) gom::cold_start(c.model, d, m, x.data());
      ceres::Solver::Summary summary;
      ceres::Solve(so, &problem, &summary);
      iterations += summary.num_successful_steps + summary.num_unsuccessful_steps;
      benchmark::DoNotOptimize(x.data());
    }
  }
  set_counters(state, frames, iterations);
}
void BM_ceres_reused_problem_noisy(benchmark::State& s) { run_reused_problem(s, false); }
void BM_ceres_reused_problem_fixed_noisy(benchmark::State& s) { run_reused_problem(s, true); }
BENCHMARK(BM_ceres_reused_problem_noisy)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ceres_reused_problem_fixed_noisy)->Arg(1000)->Unit(benchmark::kMillisecond);

/// The Plug-in-Gait-calibrated model (22 coordinates) on the shared Vicon trial (323 frames, a
/// stair descent): Plug-in-Gait cold starts included, as `gaitkin angles --method gom` runs it.
void BM_analytic_pig_movement(benchmark::State& state) {
  const std::string dir = std::string(GAITKIN_TEST_DATA_DIR) + "/vicon-pig/";
  const Trial movement = io::read_c3d(dir + "Movement_trial.c3d");
  const gom::PigGomModel m = gom::pig_gom_calibrate(PigModel(io::read_vsk(dir + "Test.vsk")),
                                                    io::read_c3d(dir + "Static_trial.c3d"));
  long iterations = 0;
  for (auto _ : state) {
    const std::vector<double> q0 = gom::pig_gom_initial_q(m, movement);
    const gom::TrialResult r = gom::solve_trial(m.model, movement, {}, q0);
    iterations += r.total_iterations();
    benchmark::DoNotOptimize(r.q.data());
  }
  set_counters(state, movement.frame_count(), iterations);
}
BENCHMARK(BM_analytic_pig_movement)->Unit(benchmark::kMillisecond);

/// CPU time of the calling thread, in seconds.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Both methods on the same 1000 `noisy` frames, alternately, timed in thread CPU time: the
/// ratio is the figure of merit (the machine is shared, so absolute rates move between runs).
void BM_ratio_noisy(benchmark::State& state) {
  const Case c = load("noisy", model_of("noisy", false), 1000);
  gom::BatchOptions fast, ceres;
  ceres.method = gom::Method::Ceres;
  double t_fast = 0.0, t_ceres = 0.0;
  for (auto _ : state) {
    const double t0 = thread_cpu_seconds();
    benchmark::DoNotOptimize(gom::solve_frames(c.model, c.markers, fast).q.data());
    const double t1 = thread_cpu_seconds();
    benchmark::DoNotOptimize(gom::solve_frames(c.model, c.markers, ceres).q.data());
    const double t2 = thread_cpu_seconds();
    t_fast += t1 - t0;
    t_ceres += t2 - t1;
  }
  const double n = static_cast<double>(state.iterations() * c.frames);
  state.counters["analytic frames/s"] = n / t_fast;
  state.counters["ceres frames/s"] = n / t_ceres;
  state.counters["ratio"] = t_ceres / t_fast;
}
BENCHMARK(BM_ratio_noisy)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

// ---- the smoother (gom/smooth.hpp) ---------------------------------------------------
// Frames per second of smooth_frames() on `noisy` (18 coordinates, 16 markers), the whole
// estimator: the per-frame solve it starts from, the automatic weights, and the Gauss-Newton
// iterations on the banded system (it/frame: Gauss-Newton iterations); /10000: 10k frames
// (windows of 4000); BM_smooth_fixed_weight with one given weight (no estimate of the
// weights). Compare with BM_analytic_noisy/1000, the per-frame solve alone, in the same run.
namespace {
void run_smooth(benchmark::State& state, bool fixed_weight) {
  const std::size_t frames = static_cast<std::size_t>(state.range(0));
  const Case c = load("noisy", model_of("noisy", false), frames);
  gom::SmoothOptions opt;
  if (fixed_weight) opt.weight = 100.0;
  long iterations = 0;
  for (auto _ : state) {
    const gom::SmoothResult r = gom::smooth_frames(c.model, c.markers, 100.0, opt);
    iterations += r.trial.frames.empty() ? 0 : r.trial.frames[0].iterations;
    benchmark::DoNotOptimize(r.trial.q.data());
  }
  set_counters(state, c.frames, iterations * static_cast<long>(c.frames));
}
void BM_smooth_noisy(benchmark::State& s) { run_smooth(s, false); }
void BM_smooth_fixed_weight_noisy(benchmark::State& s) { run_smooth(s, true); }
}  // namespace
BENCHMARK(BM_smooth_noisy)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_smooth_fixed_weight_noisy)->Arg(1000)->Unit(benchmark::kMillisecond);
