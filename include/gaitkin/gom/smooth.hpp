/// @file gom/smooth.hpp
/// Global optimisation over time: the joint coordinates of all frames of a trial estimated
/// together, the marker residuals of every frame plus a penalty on each coordinate's second
/// time difference,
///
///     C(q_0..q_F-1) = sum_f 1/2 sum_m w_m |p_m(q_f) - measured_fm|^2
///                   + sum_k 1/2 lambda_k sum_f (q_k,f-1 - 2 q_k,f + q_k,f+1)^2
///
/// (a penalised least-squares smoother, or the maximum a posteriori estimate of a model whose
/// markers carry white noise of variance sigma^2 and whose coordinates have white second
/// differences of variance s_k^2, with lambda_k = sigma^2 / s_k^2).
///
/// Solution: Gauss-Newton (Levenberg-Marquardt damped when a step does not lower C) from the
/// per-frame solution. The normal matrix is block-pentadiagonal (one block of the coordinates
/// per frame; a second difference couples frames f and f +/- 2), so each step is one block-banded
/// Cholesky factorisation: about 5 n^3 multiply-adds per frame for n coordinates, linear in the
/// number of frames. Long pieces are solved in overlapping windows (bounded memory).
///
/// Frames that the per-frame solver cannot solve (too few markers) are estimated from their
/// neighbours and from the markers they do have (SmoothResult::bridged); a run of such frames
/// longer than SmoothOptions::max_gap_s splits the trial into separately estimated pieces, and
/// stays NaN. docs/gom.md "Smoothing" gives the choice of the weights and its measurements.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <exception>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/gom/batch.hpp"
#include "gaitkin/gom/data.hpp"
#include "gaitkin/gom/model.hpp"
#include "gaitkin/gom/solve.hpp"
#include "gaitkin/signal/filter.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::gom {

/// Options of smooth_trial().
struct SmoothOptions {
  /// The per-frame solve that gives the starting point and the data of the automatic weights
  /// (its `method` must be Analytic or Ceres; `threads` also runs the windows in parallel).
  BatchOptions frame;
  /// One dimensionless weight for every coordinate: coordinate k's penalty is weight times the
  /// median over frames of its diagonal of J^T W J, so a well-observed coordinate is smoothed
  /// like a Whittaker smoother of that weight (cut-off about rate / (2 pi) weight^(-1/4)).
  /// NaN (the default): every coordinate's weight from the data (the noise model of the file
  /// comment, docs/gom.md).
  double weight = std::numeric_limits<double>::quiet_NaN();
  /// Per coordinate dimensionless weights (model order, each >= 0); when not empty it
  /// overrides `weight`.
  std::vector<double> weights;
  /// Longest run of frames without a per-frame solution that is bridged (seconds); a longer
  /// one splits the trial and stays NaN.
  double max_gap_s = 0.5;
  /// Frames per window for long pieces, and frames of overlap on each side of a window's kept
  /// part (results in the overlap come from the neighbouring window).
  std::size_t window_frames = 4000;
  std::size_t overlap_frames = 300;
  int max_iterations = 30;           ///< Gauss-Newton iterations per window
  double function_tolerance = 1e-6;  ///< stop when |change of C| <= tol * C (Ceres's default)
  /// Cut-off (Hz) of the zero-lag Butterworth (order 2) applied to the per-frame coordinates
  /// to estimate each coordinate's second-difference variance s_k^2 for the automatic weights.
  double signal_cutoff_hz = 5.0;
  /// Smallest s_k^2 the automatic weights accept, as a fraction of what the noise contributes
  /// to the statistic: a coordinate whose motion the data cannot tell from the noise gets the
  /// weight of this floor (the most smoothing the automatic rule applies).
  double signal_floor = 0.02;
  /// The frame statistics of the weights (each coordinate's information, the median of its
  /// diagonal of J^T W J; for automatic weights also each marker's leverage and reach, from
  /// (J^T W J)^-1) are taken on every `statistics_stride`-th solved frame (>= 1; 1: all). They
  /// are averages over the trial that change slowly with the pose, and inverting J^T W J on every
  /// frame took a fifth of the smoother's time (docs/performance.md).
  std::size_t statistics_stride = 4;
};

/// What smooth_trial() gives.
struct SmoothResult {
  /// The smoothed solution, in solve_trial()'s layout (coordinate_table() and pose_table()
  /// take it). frames[f]: the frame's marker cost and RMS at the smoothed pose, the window's
  /// Gauss-Newton iterations, the markers that carried the frame (markers_used), status
  /// Converged or MaxIterations, TooFewMarkers where the frame is outside every piece.
  TrialResult trial;
  TrialResult per_frame;               ///< the per-frame solve it started from
  std::vector<double> weights;         ///< dimensionless weight per coordinate (as `weight`)
  std::vector<double> lambda;          ///< penalty lambda_k per coordinate (mm^2 / unit^2)
  std::vector<double> information;     ///< median diagonal of J^T W J per coordinate
  std::vector<int> piece;              ///< per frame: its piece, -1 outside every piece
  std::vector<unsigned char> bridged;  ///< per frame: 1 where estimated without a per-frame solve
  std::size_t piece_count = 0;
  double noise_mm = std::numeric_limits<double>::quiet_NaN();  ///< sigma of the noise model
  double penalty = 0.0;  ///< the penalty term of C at the solution (mm^2)
};

namespace detail {

/// The normal equations of a window and their Cholesky factor. Frame-major order (frame f's
/// coordinates are unknowns f n .. f n + n - 1): the matrix is banded with half-bandwidth 2 n
/// (a second difference couples coordinate k of frames f and f + 2, nothing reaches further),
/// and so is its Cholesky factor: LAPACK's band storage, column j holding rows j .. j + 2 n.
struct BandedSystem {
  int n = 0;
  std::size_t frames = 0;
  std::vector<Eigen::MatrixXd> H;  ///< per frame: J^T W J (upper triangle)
  std::vector<Eigen::VectorXd> g;  ///< per frame: gradient of C
  std::vector<double> band;        ///< (2 n + 1) x (n frames), column-major
  std::vector<double> x;           ///< the step (n frames)

  void resize(std::size_t f, int dofs) {
    n = dofs;
    frames = f;
    if (H.size() < f) H.resize(f, Eigen::MatrixXd::Zero(n, n));
    if (g.size() < f) g.resize(f, Eigen::VectorXd::Zero(n));
    band.resize((2 * static_cast<std::size_t>(n) + 1) * f * static_cast<std::size_t>(n));
    x.resize(f * static_cast<std::size_t>(n));
  }
};

/// Coefficients of D^T D for second differences over `frames` frames: entry (i, i), (i, i+1),
/// (i, i+2).
inline void second_difference_gram(std::size_t frames, std::vector<double>& c0,
                                   std::vector<double>& c1, std::vector<double>& c2) {
  c0.assign(frames, 0.0);
  c1.assign(frames, 0.0);
  c2.assign(frames, 0.0);
  const double w[3] = {1.0, -2.0, 1.0};
  for (std::size_t r = 0; r + 2 < frames; ++r)
    for (int a = 0; a < 3; ++a) {
      c0[r + a] += w[a] * w[a];
      for (int b = a + 1; b < 3; ++b) (b - a == 1 ? c1 : c2)[r + a] += w[a] * w[b];
    }
}

/// The penalty 1/2 sum_k lambda_k sum_r (second difference)^2 of q (frames x n, row-major), and
/// its gradient added to `grad` when given.
inline double second_difference_penalty(const double* q, std::size_t frames, int n,
                                        const std::vector<double>& lambda,
                                        std::vector<Eigen::VectorXd>* grad) {
  double p = 0.0;
  for (std::size_t r = 0; r + 2 < frames; ++r)
    for (int k = 0; k < n; ++k) {
      const double d = q[r * n + k] - 2.0 * q[(r + 1) * n + k] + q[(r + 2) * n + k];
      p += 0.5 * lambda[k] * d * d;
      if (grad) {
        (*grad)[r][k] += lambda[k] * d;
        (*grad)[r + 1][k] -= 2.0 * lambda[k] * d;
        (*grad)[r + 2][k] += lambda[k] * d;
      }
    }
  return p;
}

/// The data cost of frame `f` at q (its markers loaded into `d` by set_measured_markers()),
/// with its gradient and J^T W J stored at row `i` of `sys`.
inline double frame_system(const Model& model, Data& d, const double* q, BandedSystem& sys,
                           std::size_t i) {
  const double c = evaluate(model, d, q, d.poses.data(), d.dof_axis.data(), d.dof_point.data(),
                            d.marker_lab.data());
  normal_equations(model, d);
  sys.H[i] = d.H;
  sys.g[i] = d.g;
  return c;
}

/// Factorises blockdiag(H) + mu diag + P, P = sum_k lambda_k D^T D, by the band Cholesky
/// factorisation (right-looking: each update a contiguous column axpy) into sys.band. Returns
/// false when the matrix is not numerically positive definite.
inline bool factor_banded(BandedSystem& s, const std::vector<double>& lambda,
                          const std::vector<double>& c0, const std::vector<double>& c1,
                          const std::vector<double>& c2, double mu) {
  const std::size_t n = static_cast<std::size_t>(s.n), F = s.frames, N = n * F;
  const std::size_t p = 2 * n, ld = p + 1;
  double* B = s.band.data();
  for (std::size_t f = 0; f < F; ++f)
    for (std::size_t c = 0; c < n; ++c) {
      double* col = B + (f * n + c) * ld;  // column f n + c, row f n + r at offset r - c
      std::fill(col, col + ld, 0.0);
      for (std::size_t r = c; r < n; ++r) col[r - c] = s.H[f](c, r);  // upper triangle of H
      double diag = col[0] + lambda[c] * c0[f];
      diag += mu * std::clamp(diag, 1e-6, 1e32);
      col[0] = diag;
      if (f + 1 < F) col[n] = lambda[c] * c1[f];
      if (f + 2 < F) col[2 * n] = lambda[c] * c2[f];
    }
  for (std::size_t k = 0; k < N; ++k) {
    double* ck = B + k * ld;
    if (!(ck[0] > 0.0) || !std::isfinite(ck[0])) return false;
    const double dk = std::sqrt(ck[0]);
    ck[0] = dk;
    const double inv = 1.0 / dk;
    const std::size_t m = std::min(p, N - 1 - k);
    for (std::size_t i = 1; i <= m; ++i) ck[i] *= inv;
    for (std::size_t j = 1; j <= m; ++j) {
      const double ljk = ck[j];
      if (ljk == 0.0) continue;
      // Column k + j holds rows k + j .. : row k + i at offset i - j.
      subtract_scaled(B + (k + j) * ld, ck + j, ljk, m - j + 1);
    }
  }
  return true;
}

/// The step x = -(L L^T)^-1 g with the factor of factor_banded(), into sys.x.
inline void solve_factored(BandedSystem& s) {
  const std::size_t n = static_cast<std::size_t>(s.n), F = s.frames, N = n * F;
  const std::size_t p = 2 * n, ld = p + 1;
  const double* B = s.band.data();
  double* x = s.x.data();
  for (std::size_t f = 0; f < F; ++f)
    for (std::size_t c = 0; c < n; ++c) x[f * n + c] = -s.g[f][c];
  for (std::size_t k = 0; k < N; ++k) {  // L y = -g
    const double* ck = B + k * ld;
    const double yk = x[k] / ck[0];
    x[k] = yk;
    const std::size_t m = std::min(p, N - 1 - k);
    for (std::size_t i = 1; i <= m; ++i) x[k + i] -= ck[i] * yk;
  }
  for (std::size_t k = N; k-- > 0;) {  // L^T x = y
    const double* ck = B + k * ld;
    const std::size_t m = std::min(p, N - 1 - k);
    double sum = x[k];
    for (std::size_t i = 1; i <= m; ++i) sum -= ck[i] * x[k + i];
    x[k] = sum / ck[0];
  }
}

/// Gauss-Newton over frames [f0, f1) of `markers` (model order, 3 per marker), starting from
/// and overwriting q (frames x n, row-major, rows f0..f1). A step that does not lower C is
/// damped (Levenberg-Marquardt). Returns the iterations. (Keeping the first factorisation for
/// later steps, the chord method, took twice the iterations and was slower: measured.)
inline int smooth_window(const Model& model, const double* markers, std::size_t f0, std::size_t f1,
                         const std::vector<double>& lambda, double* q_all, const SmoothOptions& opt,
                         Data& d, BandedSystem& sys, bool* converged) {
  const int n = model.dof_count();
  const std::size_t F = f1 - f0;
  const std::size_t stride = 3 * model.marker_count();
  double* q = q_all + f0 * static_cast<std::size_t>(n);
  sys.resize(F, n);
  std::vector<double> c0, c1, c2;
  second_difference_gram(F, c0, c1, c2);
  std::vector<double> trial(F * static_cast<std::size_t>(n));
  // C at qq, with the system (J^T W J and the gradient of C) at qq in sys.
  auto total_cost = [&](const double* qq) {
    double c = 0.0;
    for (std::size_t i = 0; i < F; ++i) {
      set_measured_markers(model, d, markers + (f0 + i) * stride);
      c += frame_system(model, d, qq + i * n, sys, i);
    }
    return c + second_difference_penalty(qq, F, n, lambda, &sys.g);
  };
  double cost = total_cost(q);
  double mu = 0.0;
  bool factored = false;
  int it = 0;
  *converged = false;
  while (it < opt.max_iterations && std::isfinite(cost)) {
    ++it;
    if (!factored) {
      if (!factor_banded(sys, lambda, c0, c1, c2, mu)) {
        mu = mu == 0.0 ? 1e-8 : mu * 10.0;
        if (mu > 1e10) break;
        continue;
      }
      factored = true;
    }
    solve_factored(sys);
    for (std::size_t i = 0; i < F; ++i)
      for (int k = 0; k < n; ++k) trial[i * n + k] = q[i * n + k] + sys.x[i * n + k];
    // An undamped step's decrease of the quadratic model, -g.x / 2: when it is below the
    // tolerance, the step is taken and the window has converged without evaluating C there
    // (the evaluation would only confirm a change Ceres's criterion already calls converged).
    if (mu == 0.0) {
      double gx = 0.0;
      for (std::size_t i = 0; i < F; ++i)
        for (int k = 0; k < n; ++k) gx += sys.g[i][k] * sys.x[i * n + k];
      if (std::isfinite(gx) && -0.5 * gx <= opt.function_tolerance * cost) {
        std::copy(trial.begin(), trial.end(), q);
        *converged = true;
        break;
      }
    }
    // The system at the candidate straight away: Gauss-Newton steps are almost always taken.
    const double trial_cost = total_cost(trial.data());
    if (std::isfinite(trial_cost) && trial_cost <= cost) {
      std::copy(trial.begin(), trial.end(), q);
      const double change = cost - trial_cost;
      cost = trial_cost;
      factored = false;
      mu = mu * 0.1 < 1e-12 ? 0.0 : mu * 0.1;
      if (change <= opt.function_tolerance * cost) {
        *converged = true;
        break;
      }
    } else {
      mu = mu == 0.0 ? 1e-8 : mu * 10.0;
      if (mu > 1e10) {  // no step lowers C any more: at the optimum to rounding
        *converged = true;
        break;
      }
      cost = total_cost(q);  // the system back at q
      factored = false;
    }
  }
  return it;
}

}  // namespace detail

/// Smooths the per-frame global optimisation of `markers_lab` (frames x markers x 3, model
/// order, mm, NaN = missing; see solve_frames()) recorded at `rate_hz`. `initial_q` as in
/// solve_frames(). Throws InvalidArgument for a rate <= 0, negative weights, a window not
/// longer than twice its overlap, or a per-frame method other than Analytic or Ceres.
inline SmoothResult smooth_frames(const Model& model, const std::vector<double>& markers_lab,
                                  double rate_hz, const SmoothOptions& opt = {},
                                  const std::vector<double>& initial_q = {}) {
  using gaitkin::detail::throw_expected;
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    throw_expected("smooth_frames rate (Hz)", "> 0", rate_hz);
  if (opt.frame.method == Method::Segment)
    throw_expected("SmoothOptions::frame.method", "Analytic or Ceres", "Segment");
  if (!(opt.max_gap_s >= 0.0)) throw_expected("SmoothOptions::max_gap_s", ">= 0", opt.max_gap_s);
  if (!(opt.signal_floor >= 0.0) || !std::isfinite(opt.signal_floor))
    throw_expected("SmoothOptions::signal_floor", ">= 0", opt.signal_floor);
  if (opt.statistics_stride < 1)
    throw_expected("SmoothOptions::statistics_stride", ">= 1", opt.statistics_stride);
  if (opt.window_frames <= 2 * opt.overlap_frames + 2)
    throw_expected("SmoothOptions::window_frames",
                   "> 2 x overlap_frames + 2 = " + std::to_string(2 * opt.overlap_frames + 2),
                   opt.window_frames);
  const int n = model.dof_count();
  if (!opt.weights.empty())
    gaitkin::detail::check_size("SmoothOptions::weights (one per coordinate)",
                                static_cast<std::size_t>(n), opt.weights.size());
  for (double w : opt.weights)
    if (!(w >= 0.0) || !std::isfinite(w)) throw_expected("SmoothOptions::weights", ">= 0", w);
  if (opt.weights.empty() && !std::isnan(opt.weight) &&
      !(opt.weight >= 0.0 && std::isfinite(opt.weight)))
    throw_expected("SmoothOptions::weight", ">= 0 (or NaN: from the data)", opt.weight);

  SmoothResult out;
  out.per_frame = solve_frames(model, markers_lab, opt.frame, initial_q);
  const TrialResult& pf = out.per_frame;
  const std::size_t F = pf.frame_count;
  const std::size_t un = static_cast<std::size_t>(n);
  const std::size_t stride = 3 * model.marker_count();
  auto solved = [&](std::size_t f) {
    return pf.frames[f].status == SolveStatus::Converged ||
           pf.frames[f].status == SolveStatus::MaxIterations;
  };

  // Pieces: from a solved frame to a solved frame, unsolved runs inside at most max_gap.
  const double max_gap_frames = opt.max_gap_s * rate_hz;
  out.piece.assign(F, -1);
  out.bridged.assign(F, 0);
  std::vector<std::pair<std::size_t, std::size_t>> pieces;
  for (std::size_t f = 0; f < F;) {
    if (!solved(f)) {
      ++f;
      continue;
    }
    std::size_t end = f + 1;  // one past the last solved frame of the piece
    std::size_t g = end;
    while (g < F) {
      std::size_t h = g;
      while (h < F && !solved(h)) ++h;
      if (h == F || static_cast<double>(h - g) > max_gap_frames) break;
      end = h + 1;
      g = end;
    }
    pieces.emplace_back(f, end);
    f = end;
  }
  out.piece_count = pieces.size();

  // The per-frame angles made continuous in time (multiples of 2 pi added where consecutive
  // solved frames differ by more than pi): chunks are cold-started on their own, and a second
  // difference across a 2 pi jump would be a huge, false acceleration.
  std::vector<double> q0 = pf.q;
  for (std::size_t k = 0; k < un; ++k) {
    if (model.is_translation(static_cast<int>(k))) continue;
    double previous = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t f = 0; f < F; ++f) {
      double& v = q0[f * un + k];
      if (!std::isfinite(v)) continue;
      if (std::isfinite(previous)) v += 2.0 * M_PI * std::round((previous - v) / (2.0 * M_PI));
      previous = v;
    }
  }

  // Information per coordinate and the noise model, from the per-frame solution.
  const std::size_t M = model.marker_count();
  out.information.assign(un, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> residual(F * stride, std::numeric_limits<double>::quiet_NaN());
  // Per marker, the sum and count of its leverage over the sampled frames where it was valid.
  std::vector<double> leverage_sum(M, 0.0), leverage_count(M, 0.0);
  Data d(model);
  Eigen::MatrixXd H(n, n), Hinv(n, n);
  // Loads frame f's solution into d; on a sampled frame also J^T W J and, when `invert`,
  // Hinv = (J^T W J)^-1. True when inverted.
  auto load = [&](std::size_t f, bool sampled, bool invert) {
    set_measured_markers(model, d, markers_lab.data() + f * stride);
    detail::evaluate(model, d, q0.data() + f * un, d.poses.data(), d.dof_axis.data(),
                     d.dof_point.data(), d.marker_lab.data());
    if (!sampled) return false;
    detail::normal_equations(model, d);
    if (!invert) return false;
    H = d.H;  // its upper triangle
    if (!detail::cholesky_factor_upper(H)) return false;
    Hinv.setZero();
    for (int k = 0; k < n; ++k) {
      Hinv(k, k) = 1.0;
      detail::cholesky_solve_factored(H, Hinv.data() + static_cast<std::ptrdiff_t>(k) * n);
    }
    return true;
  };
  // reach[m * n + k]: mean over frames of |(J_m (J^T W J)^-1)_{., k}|^2, how much of marker
  // m's noise reaches coordinate k.
  std::vector<double> reach(M * un, 0.0);
  double frames_inverted = 0.0;
  const bool automatic = opt.weights.empty() && std::isnan(opt.weight);
  {
    std::vector<std::vector<double>> diag(un);
    std::vector<double> JH(3 * un);
    std::size_t solved_frames = 0;
    for (std::size_t f = 0; f < F; ++f) {
      if (!solved(f)) continue;
      const bool sampled = solved_frames++ % opt.statistics_stride == 0;
      const bool inverted = load(f, sampled, automatic);
      frames_inverted += inverted ? 1.0 : 0.0;
      if (sampled)
        for (std::size_t k = 0; k < un; ++k) diag[k].push_back(d.H(k, k));
      for (std::size_t m = 0; m < M; ++m) {
        if (!d.valid[m]) continue;
        for (int a = 0; a < 3; ++a)
          residual[f * stride + 3 * m + a] =
              d.sqrt_weight[m] * (d.marker_lab[m][a] - d.measured[m][a]);
        if (!inverted) continue;
        const std::vector<int>& chain = detail::marker_jacobian(model, d, m, d.jac_columns.data());
        // JH = J_m Hinv (3 x n, column-major), its leverage, and its columns' squared norms.
        const double* J = d.jac_columns.data();
        std::fill(JH.begin(), JH.end(), 0.0);
        for (std::size_t i = 0; i < chain.size(); ++i) {
          const double* Ji = J + 3 * i;
          for (std::size_t k = 0; k < un; ++k) {
            const double h = Hinv(chain[i], static_cast<Eigen::Index>(k));  // symmetric
            JH[3 * k] += Ji[0] * h, JH[3 * k + 1] += Ji[1] * h, JH[3 * k + 2] += Ji[2] * h;
          }
        }
        // The marker's leverage: trace of its 3 x 3 block of J (J^T W J)^-1 J^T.
        double lev = 0.0;
        for (std::size_t i = 0; i < chain.size(); ++i) {
          const double* c = JH.data() + 3 * chain[i];
          lev += c[0] * J[3 * i] + c[1] * J[3 * i + 1] + c[2] * J[3 * i + 2];
        }
        leverage_sum[m] += lev;
        leverage_count[m] += 1.0;
        for (std::size_t k = 0; k < un; ++k)
          reach[m * un + k] +=
              JH[3 * k] * JH[3 * k] + JH[3 * k + 1] * JH[3 * k + 1] + JH[3 * k + 2] * JH[3 * k + 2];
      }
    }
    for (double& v : reach) v = frames_inverted > 0.0 ? v / frames_inverted : 0.0;
    for (std::size_t k = 0; k < un; ++k)
      if (!diag[k].empty()) {
        auto mid = diag[k].begin() + static_cast<long>(diag[k].size() / 2);
        std::nth_element(diag[k].begin(), mid, diag[k].end());
        out.information[k] = *mid;
      }
    // White marker noise: the residuals' second differences (the slow soft-tissue artefact
    // hardly has any); white noise of variance sigma^2 leaves 3M - n of its 3M dimensions in
    // the residual of a frame with M markers, and a second difference multiplies the variance
    // by 6.
    double sq = 0.0, dims = 0.0;
    for (std::size_t f = 1; f + 1 < F; ++f) {
      if (!solved(f - 1) || !solved(f) || !solved(f + 1)) continue;
      bool any = false;
      for (std::size_t j = 0; j < stride; ++j) {
        const double dd = residual[(f - 1) * stride + j] - 2.0 * residual[f * stride + j] +
                          residual[(f + 1) * stride + j];
        if (std::isfinite(dd)) sq += dd * dd, any = true;
      }
      if (any) dims += 6.0 * (3.0 * pf.frames[f].markers_used - n);
    }
    out.noise_mm = dims > 0.0 ? std::sqrt(sq / dims) : std::numeric_limits<double>::quiet_NaN();
  }
  out.weights.assign(un, 0.0);
  out.lambda.assign(un, 0.0);
  if (!opt.weights.empty() || !std::isnan(opt.weight)) {
    for (std::size_t k = 0; k < un; ++k) {
      out.weights[k] = opt.weights.empty() ? opt.weight : opt.weights[k];
      out.lambda[k] =
          out.weights[k] * (std::isfinite(out.information[k]) ? out.information[k] : 0.0);
    }
  } else {
    // s_k^2: the mean squared second difference of the per-frame coordinate, low-passed, less
    // what the noise contributes to it. The noise is everything the chain cannot fit (white
    // noise and soft-tissue artefact). Its contribution is estimated marker by marker from the
    // residuals through the same filter: N_m, per residual dimension (3 less the marker's
    // leverage), carried into the coordinates by (J^T W J)^-1 (sum_m N_m J_m^T J_m)
    // (J^T W J)^-1. The assumption: each marker's noise is as large, and has the same spectrum,
    // in the directions the pose absorbs as in those it leaves in the residual.
    const SecondOrderSections sos =
        butterworth_sos(2, opt.signal_cutoff_hz, rate_hz, FilterType::LowPass);
    std::vector<double> x(F);
    // Adds the squared second differences of the low-passed x to acc[f], marking present[f].
    auto add_second_differences = [&](std::vector<double>& acc,
                                      std::vector<unsigned char>& present) {
      const std::vector<double> y = filter_runs(sos, x, ShortRunPolicy::Drop);
      for (std::size_t f = 1; f + 1 < F; ++f) {
        const double dd = y[f - 1] - 2.0 * y[f] + y[f + 1];
        if (std::isfinite(dd)) acc[f] += dd * dd, present[f] = 1;
      }
    };
    std::vector<double> noise_of_marker(M, 0.0);
    for (std::size_t m = 0; m < M; ++m) {
      std::vector<double> acc(F, 0.0);
      std::vector<unsigned char> present(F, 0);
      for (int a = 0; a < 3; ++a) {
        for (std::size_t f = 0; f < F; ++f) x[f] = residual[f * stride + 3 * m + a];
        add_second_differences(acc, present);
      }
      // Per residual dimension: 3 less the marker's mean leverage, on every frame it has.
      const double dims_per_frame =
          leverage_count[m] > 0.0 ? 3.0 - leverage_sum[m] / leverage_count[m] : 0.0;
      double sq = 0.0, dims = 0.0;
      for (std::size_t f = 0; f < F; ++f)
        if (present[f]) sq += acc[f], dims += dims_per_frame;
      noise_of_marker[m] = dims > 0.0 ? sq / dims : 0.0;
    }
    std::vector<double> noise(un, 0.0);
    for (std::size_t m = 0; m < M; ++m)
      for (std::size_t k = 0; k < un; ++k) noise[k] += noise_of_marker[m] * reach[m * un + k];
    const double sigma2 = out.noise_mm * out.noise_mm;
    for (std::size_t k = 0; k < un; ++k) {
      for (std::size_t f = 0; f < F; ++f) x[f] = q0[f * un + k];
      std::vector<double> acc(F, 0.0);
      std::vector<unsigned char> present(F, 0);
      add_second_differences(acc, present);
      double s2 = 0.0, count = 0.0;
      for (std::size_t f = 0; f < F; ++f)
        if (present[f]) s2 += acc[f], count += 1.0;
      s2 = count > 0.0 ? s2 / count : 0.0;
      s2 = std::max(s2 - noise[k], opt.signal_floor * noise[k]);
      out.lambda[k] = s2 > 0.0 && std::isfinite(sigma2) ? sigma2 / s2 : 0.0;
      out.weights[k] = out.information[k] > 0.0 ? out.lambda[k] / out.information[k] : 0.0;
    }
  }

  // Starting point: the per-frame solution, bridged frames interpolated linearly.
  TrialResult& r = out.trial;
  r = pf;
  r.q = q0;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const auto [a, b] = pieces[p];
    std::size_t last = a;
    for (std::size_t f = a; f < b; ++f) {
      out.piece[f] = static_cast<int>(p);
      if (solved(f)) {
        if (f > last + 1)
          for (std::size_t h = last + 1; h < f; ++h) {
            const double t = static_cast<double>(h - last) / static_cast<double>(f - last);
            for (std::size_t k = 0; k < un; ++k)
              r.q[h * un + k] = (1.0 - t) * q0[last * un + k] + t * q0[f * un + k];
            out.bridged[h] = 1;
          }
        last = f;
      }
    }
  }

  // Windows.
  struct Window {
    std::size_t begin, end, keep_begin, keep_end;
  };
  std::vector<Window> windows;
  const std::size_t W = opt.window_frames, O = opt.overlap_frames;
  for (const auto& [a, b] : pieces) {
    if (b - a <= W) {
      windows.push_back({a, b, a, b});
      continue;
    }
    for (std::size_t s = a;; s += W - 2 * O) {
      const std::size_t e = std::min(b, s + W);
      windows.push_back({s, e, s == a ? a : s + O, e == b ? b : e - O});
      if (e == b) break;
    }
  }
  std::vector<double> q_out = r.q;
  std::vector<int> iterations(windows.size(), 0);
  std::vector<unsigned char> converged(windows.size(), 0);
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    try {
      Data d(model);
      detail::BandedSystem sys;
      std::vector<double> q;
      for (std::size_t w = next++; w < windows.size(); w = next++) {
        const Window& win = windows[w];
        q.assign(r.q.begin() + static_cast<long>(win.begin * un),
                 r.q.begin() + static_cast<long>(win.end * un));
        bool ok = false;
        iterations[w] =
            detail::smooth_window(model, markers_lab.data() + win.begin * stride, 0,
                                  win.end - win.begin, out.lambda, q.data(), opt, d, sys, &ok);
        converged[w] = ok;
        std::copy(q.begin() + static_cast<long>((win.keep_begin - win.begin) * un),
                  q.begin() + static_cast<long>((win.keep_end - win.begin) * un),
                  q_out.begin() + static_cast<long>(win.keep_begin * un));
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next = windows.size();
    }
  };
  detail::run_workers(opt.frame.threads, windows.size(), work);
  if (error) std::rethrow_exception(error);
  r.q = q_out;

  // Per-frame outputs at the smoothed solution.
  out.penalty = 0.0;
  for (const auto& [a, b] : pieces)
    out.penalty +=
        detail::second_difference_penalty(r.q.data() + a * un, b - a, n, out.lambda, nullptr);
  for (std::size_t f = 0; f < F; ++f) {
    FrameSummary& s = r.frames[f];
    if (out.piece[f] < 0) continue;  // the per-frame result (unsolved) stays
    const double* m = markers_lab.data() + f * stride;
    s.markers_used = set_measured_markers(model, d, m);
    s.cost = detail::evaluate(model, d, r.q.data() + f * un, d.poses.data(), d.dof_axis.data(),
                              d.dof_point.data(), d.marker_lab.data());
    double sq = 0.0;
    for (std::size_t k = 0; k < model.marker_count(); ++k) {
      const Eigen::Map<const Eigen::Vector3d> measured(m + 3 * k);
      const double e = (d.marker_lab[k] - measured).norm();
      r.marker_residuals_mm[f * r.marker_count + k] = e;
      if (d.valid[k]) sq += e * e;
    }
    s.rms_mm =
        s.markers_used ? std::sqrt(sq / s.markers_used) : std::numeric_limits<double>::quiet_NaN();
    std::copy(d.poses.begin(), d.poses.end(),
              r.poses.begin() + static_cast<long>(f * r.segment_count));
    std::size_t w = 0;
    while (w + 1 < windows.size() && !(f >= windows[w].keep_begin && f < windows[w].keep_end)) ++w;
    s.iterations = iterations[w];
    s.status = converged[w] ? SolveStatus::Converged : SolveStatus::MaxIterations;
  }
  return out;
}

/// Smooths every frame of `trial` (smooth_frames() on trial_markers(), at the trial's rate).
inline SmoothResult smooth_trial(const Model& model, const Trial& trial,
                                 const SmoothOptions& opt = {},
                                 const std::vector<double>& initial_q = {}) {
  return smooth_frames(model, trial_markers(model, trial), trial.rate, opt, initial_q);
}

}  // namespace gaitkin::gom
