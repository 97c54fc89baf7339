/// @file gom/batch.hpp
/// Global optimisation over a whole trial: frames solved in chunks of a fixed number of
/// frames, each chunk cold-started (from `initial_q` when given, else cold_start()) at its first
/// frame and warm-started from the previous frame inside it, the chunks shared among std::threads.
/// The chunk boundaries do not depend on the thread count, and every frame's arithmetic is the same
/// whichever thread runs it, so the results are bit-identical for any number of threads.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/gom/data.hpp"
#include "gaitkin/gom/model.hpp"
#include "gaitkin/gom/result.hpp"
#include "gaitkin/gom/solve.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::gom {

namespace detail {
/// The per-frame solver of Method::Ceres, solve_frame_ceres(): gom/residuals.hpp sets it when a
/// program includes it, so that only a program that includes that header (not the umbrella gom.hpp)
/// compiles and links Ceres; every other includer of this header solves without it.
using CeresFrameSolver = FrameSummary (*)(const Model&, Data&, const double*, double*,
                                          const CeresOptions&);
inline CeresFrameSolver& ceres_frame_solver() {
  static CeresFrameSolver solver = nullptr;
  return solver;
}
}  // namespace detail

/// Which per-frame solver a batch uses.
enum class Method {
  Analytic,  ///< solve_frame(): analytic Jacobian, hand-written Levenberg-Marquardt (fast)
  Ceres,     ///< solve_frame_ceres(): one ceres::Problem per frame (robust losses, bounds);
             ///< needs gaitkin/gom/residuals.hpp included in the program (gom.hpp leaves it out)
  Segment    ///< solve_frame_segments(): the unconstrained per-segment baseline, no joints
};

/// Options of solve_trial().
struct BatchOptions {
  Method method = Method::Analytic;
  SolverOptions solver;  ///< stopping rules (both methods)
  CeresOptions ceres;  ///< loss and bounds for Method::Ceres (its `solver` is replaced by `solver`)
  int threads = 1;     ///< worker threads; 0 = std::thread::hardware_concurrency()
  std::size_t chunk_frames = 100;  ///< frames per chunk (cold start at each chunk's first frame)
  /// Called after each chunk with (frames done, frame count), from the worker threads but never
  /// by two at once; empty: no calls. For a progress bar, or to stop a long solve: when it
  /// throws, no further chunk starts, the chunks already running finish, and solve_frames()
  /// rethrows that exception (how the Python package stops a solve on Ctrl-C).
  std::function<void(std::size_t, std::size_t)> progress;
};

namespace detail {
/// Runs `work` on min(threads, jobs) threads (threads 0: the core count), the calling thread
/// one of them; `work` takes its jobs from a shared counter until none is left. A thread the
/// system refuses to create (std::system_error) only means fewer workers: the ones running,
/// this thread included, do every job; no joinable thread is ever destroyed (which would call
/// std::terminate).
template <typename Work>
void run_workers(int threads, std::size_t jobs, Work& work) {
  std::size_t n = threads == 0 ? std::max(1u, std::thread::hardware_concurrency())
                               : static_cast<std::size_t>(threads);
  n = std::max<std::size_t>(1, std::min(n, jobs));
  std::vector<std::thread> pool;
  pool.reserve(n - 1);
  for (std::size_t t = 1; t < n; ++t) {
    try {
      pool.emplace_back(std::ref(work));
    } catch (const std::system_error&) {
      break;
    }
  }
  work();
  for (std::thread& t : pool) t.join();
}
}  // namespace detail

/// Solves every frame of markers in model order (`markers_lab`: frames x markers x 3,
/// row-major, mm, NaN = missing; the frame count is its size / (3 x markers), e.g.
/// trial_markers()). See the file comment for chunks, warm starts and threads.
/// `initial_q` (frames x dofs, row-major, or empty) gives the cold starts: a chunk's first
/// frame, and the frame after one that could not be solved, start from its row when that row
/// is finite, else from cold_start() (for the Plug-in-Gait model, pig_gom_initial_q(): the
/// Plug-in-Gait frames). Throws InvalidArgument when `markers_lab` is not whole frames of the
/// model's markers, or `initial_q` neither empty nor frames x dofs.
inline TrialResult solve_frames(const Model& model, const std::vector<double>& markers_lab,
                                const BatchOptions& opt = {},
                                const std::vector<double>& initial_q = {}) {
  const std::size_t per_frame = 3 * model.marker_count();
  if (per_frame == 0 ? !markers_lab.empty() : markers_lab.size() % per_frame != 0)
    gaitkin::detail::throw_expected(
        "solve_frames markers (frames x " + std::to_string(model.marker_count()) +
            " markers x 3 values)",
        "a multiple of " + std::to_string(per_frame) + " values", markers_lab.size());
  const std::size_t frame_count = per_frame == 0 ? 0 : markers_lab.size() / per_frame;
  const double* const markers = markers_lab.data();
  if (opt.chunk_frames == 0)
    gaitkin::detail::throw_expected("BatchOptions::chunk_frames", "> 0", 0);
  if (opt.threads < 0)
    gaitkin::detail::throw_expected("BatchOptions::threads", ">= 0", opt.threads);
  const detail::CeresFrameSolver ceres_solve = detail::ceres_frame_solver();
  if (opt.method == Method::Ceres && !ceres_solve)
    throw InvalidArgument(
        "BatchOptions::method: expected Method::Analytic or Method::Segment in a program that "
        "does not include gaitkin/gom/residuals.hpp (the Ceres path), got Method::Ceres");
  if (!initial_q.empty())
    gaitkin::detail::check_size("solve_frames initial_q (frames x coordinates)",
                                frame_count * static_cast<std::size_t>(model.dof_count()),
                                initial_q.size());
  TrialResult r;
  r.coordinate_names = model.coordinate_names();
  r.frame_count = frame_count;
  r.dof_count = static_cast<std::size_t>(model.dof_count());
  r.segment_count = model.segment_count();
  r.q.assign(frame_count * r.dof_count, std::numeric_limits<double>::quiet_NaN());
  r.poses.resize(frame_count * r.segment_count);
  r.frames.resize(frame_count);
  r.marker_count = model.marker_count();
  r.marker_residuals_mm.assign(frame_count * r.marker_count,
                               std::numeric_limits<double>::quiet_NaN());
  const std::size_t stride = 3 * model.marker_count();
  const std::size_t chunks = (frame_count + opt.chunk_frames - 1) / opt.chunk_frames;
  CeresOptions ceres = opt.ceres;
  ceres.solver = opt.solver;
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex, progress_mutex;
  std::size_t frames_done = 0;
  auto work = [&] {
    try {
      Data d(model);
      for (std::size_t c = next++; c < chunks; c = next++) {
        const std::size_t begin = c * opt.chunk_frames;
        const std::size_t end = std::min(frame_count, begin + opt.chunk_frames);
        bool warm = false;
        for (std::size_t f = begin; f < end; ++f) {
          const double* m = markers + f * stride;
          double* q = r.q.data() + f * r.dof_count;
          const double* q0 = initial_q.empty() ? nullptr : initial_q.data() + f * r.dof_count;
          if (opt.method == Method::Segment)
            ;  // no starting point needed
          else if (warm)
            std::copy(q - r.dof_count, q, q);
          else if (q0 &&
                   std::all_of(q0, q0 + r.dof_count, [](double v) { return std::isfinite(v); }))
            std::copy(q0, q0 + r.dof_count, q);
          else
            cold_start(model, d, m, q);
          r.frames[f] = opt.method == Method::Analytic ? solve_frame(model, d, m, q, opt.solver)
                        : opt.method == Method::Ceres  ? ceres_solve(model, d, m, q, ceres)
                                                       : solve_frame_segments(model, d, m, q);
          std::copy(d.poses.begin(), d.poses.end(), r.poses.begin() + f * r.segment_count);
          for (std::size_t k = 0; k < r.marker_count; ++k) {
            const Marker& mk = model.markers()[k];
            const Eigen::Map<const Eigen::Vector3d> measured(m + 3 * k);
            r.marker_residuals_mm[f * r.marker_count + k] =
                (d.poses[static_cast<std::size_t>(mk.segment)].to_lab(mk.p_seg_mm) - measured)
                    .norm();  // NaN propagates from a missing marker or pose
          }
          warm = r.frames[f].status == SolveStatus::Converged ||
                 r.frames[f].status == SolveStatus::MaxIterations;
        }
        if (opt.progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          frames_done += end - begin;
          opt.progress(frames_done, frame_count);
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next = chunks;
    }
  };
  detail::run_workers(opt.threads, chunks, work);
  if (error) std::rethrow_exception(error);
  return r;
}

/// The markers of `trial` in model order (marker_columns(), gather_markers()): frames x
/// markers x 3, NaN where the trial lacks a marker or a sample.
inline std::vector<double> trial_markers(const Model& model, const Trial& trial) {
  const std::vector<int> cols = marker_columns(model, trial);
  std::vector<double> out(trial.frame_count() * 3 * model.marker_count());
  for (std::size_t f = 0; f < trial.frame_count(); ++f)
    gather_markers(trial, f, cols, out.data() + f * 3 * model.marker_count());
  return out;
}

/// Solves every frame of `trial` (solve_frames() on trial_markers(), `initial_q` as there).
inline TrialResult solve_trial(const Model& model, const Trial& trial, const BatchOptions& opt = {},
                               const std::vector<double>& initial_q = {}) {
  const std::vector<double> m = trial_markers(model, trial);
  return solve_frames(model, m, opt, initial_q);
}

/// The joint coordinates as a table: `frame`, `time` (from `trial`), then one column per
/// coordinate named `<joint>_<coordinate>`, angles in degrees, translations in mm.
inline Table coordinate_table(const Model& model, const TrialResult& result, const Trial& trial) {
  gaitkin::detail::check_size("coordinate_table frames", trial.frame_count(), result.frame_count);
  Table t = frame_time_table(trial, result.frame_count);
  for (std::size_t k = 0; k < result.dof_count; ++k) {
    std::vector<double> v(result.frame_count);
    const double scale = model.is_translation(static_cast<int>(k)) ? 1.0 : 180.0 / M_PI;
    for (std::size_t f = 0; f < result.frame_count; ++f) v[f] = result.coordinates(f)[k] * scale;
    t.add_column(result.coordinate_names[k], std::move(v));
  }
  return t;
}

/// Per frame each segment's origin (mm) and rotation matrix (row-major, columns = the segment's
/// axes in the lab), in the layout of the shared truth_poses.csv.
inline Table pose_table(const Model& model, const TrialResult& r, const Trial& trial) {
  gaitkin::detail::check_size("pose_table frames", trial.frame_count(), r.frame_count);
  Table t = frame_time_table(trial, r.frame_count);
  for (std::size_t s = 0; s < model.segment_count(); ++s) {
    const std::string& name = model.segments()[s].name;
    for (int k = 0; k < 3; ++k) {
      std::vector<double> v(r.frame_count);
      for (std::size_t f = 0; f < r.frame_count; ++f) v[f] = r.pose(f, s).p_lab_origin[k];
      t.add_column(name + "_p" + static_cast<char>('x' + k), std::move(v));
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        std::vector<double> v(r.frame_count);
        for (std::size_t f = 0; f < r.frame_count; ++f) v[f] = r.pose(f, s).R_lab_seg(i, j);
        t.add_column(name + "_r" + std::to_string(i) + std::to_string(j), std::move(v));
      }
  }
  return t;
}

}  // namespace gaitkin::gom
