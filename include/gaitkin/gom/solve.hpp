/// @file gom/solve.hpp
/// Per-frame global optimisation (Lu & O'Connor 1999, "Bone position estimation from skin
/// marker co-ordinates using global optimisation with joint constraints", J. Biomech. 32:
/// 129-134): the generalised coordinates q that minimise
///
///     cost(q) = 1/2 sum_m w_m |p_m(q) - measured_m|^2        (mm^2, Ceres's convention)
///
/// over the frame's measured markers (a NaN marker drops its three residuals).
///
/// Two solution paths:
/// - solve_frame(): a hand-written Levenberg-Marquardt on the normal equations with the
///   analytic Jacobian: d p_m / d q_k = axis_k x (p_m - centre_k) for a rotation, the axis
///   itself for a translation, and zero unless coordinate k moves the marker's segment
///   (Model::chain_dofs), so J^T W J comes from sums over each segment's subtree of markers
///   (normal_equations()) and its Cholesky factor has no fill-in on the tree. The trust
///   region update is Ceres's (Nielsen's rule, diagonal of J^T J clamped to [1e-6, 1e32]), and
///   so are the stopping rules, applied no more loosely: a step that meets the parameter or
///   function tolerance is still taken when it lowers the cost, where Ceres stops before it.
///   No heap allocation per frame: everything lives in gom::Data.
/// - solve_frame_ceres() (gom/residuals.hpp): one ceres::Problem per frame, automatic
///   derivatives, DENSE_QR: the straightforward implementation, kept as the benchmark baseline
///   and the independent second path of the tests, and the path for robust losses and bounds.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "gaitkin/gom/baseline.hpp"
#include "gaitkin/gom/data.hpp"
#include "gaitkin/gom/model.hpp"
#include "gaitkin/gom/result.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::gom {

/// Stopping rules; the defaults are Ceres's (ceres::Solver::Options). Tighter values are
/// allowed; looser ones are the caller's choice.
struct SolverOptions {
  int max_iterations = 50;
  double function_tolerance = 1e-6;   ///< |cost change| <= tol * cost
  double gradient_tolerance = 1e-10;  ///< max |gradient| <= tol
  double parameter_tolerance = 1e-8;  ///< |step| <= tol * (|q| + tol)
  double initial_trust_region_radius = 1e4;
  double min_relative_decrease = 1e-3;  ///< step accepted when actual / predicted > this
};

/// A robust loss on each marker's squared distance (ceres::HuberLoss, ceres::CauchyLoss).
enum class RobustLoss { None, Huber, Cauchy };

/// Options of the Ceres path (solve_frame_ceres() in gom/residuals.hpp, which alone needs Ceres):
/// the stopping rules of SolverOptions, a robust loss with its scale (mm: distances beyond it are
/// down-weighted) and optional bounds on q (empty = none; NaN or infinite entries = no bound on
/// that coordinate; angles in radians).
struct CeresOptions {
  SolverOptions solver;
  RobustLoss loss = RobustLoss::None;
  double loss_scale_mm = 10.0;
  std::vector<double> lower, upper;
};

namespace detail {

/// Forward kinematics at q with each coordinate's lab axis and centre recorded, the predicted
/// markers, and the cost over the valid markers (Data::valid, Data::measured).
inline double evaluate(const Model& model, Data& d, const double* q, SegmentFramed* poses,
                       Eigen::Vector3d* axis, Eigen::Vector3d* point, Eigen::Vector3d* mlab) {
  forward_kinematics(model, q, poses,
                     [&](int dof, const Eigen::Vector3d& a, const Eigen::Vector3d& p) {
                       axis[dof] = a;
                       point[dof] = p;
                     });
  double cost = 0.0;
  for (std::size_t m = 0; m < model.marker_count(); ++m) {
    const Marker& mk = model.markers()[m];
    mlab[m] = poses[mk.segment].R_lab_seg * mk.p_seg_mm + poses[mk.segment].p_lab_origin;
    if (d.valid[m]) cost += mk.weight * (mlab[m] - d.measured[m]).squaredNorm();
  }
  return 0.5 * cost;
}

/// The weighted Jacobian of marker `m` at the state in `d`: column a (3 values at cols + 3 a)
/// is sqrt(w_m) d p_m / d q_k for the a-th coordinate k of the marker's chain
/// (Model::chain_dofs()), which it returns.
inline const std::vector<int>& marker_jacobian(const Model& model, const Data& d, std::size_t m,
                                               double* cols) {
  const Marker& mk = model.markers()[m];
  const double sw = d.sqrt_weight[m];
  const Eigen::Vector3d p = d.marker_lab[m];
  const std::vector<int>& chain = model.chain_dofs(static_cast<std::size_t>(mk.segment));
  for (std::size_t a = 0; a < chain.size(); ++a) {
    const int k = chain[a];
    Eigen::Map<Eigen::Vector3d> c(cols + 3 * a);
    if (d.dof_is_translation[k])
      c = sw * d.dof_axis[k];
    else
      c = sw * d.dof_axis[k].cross(p - d.dof_point[k]);
  }
  return chain;
}

/// Upper triangle of H = J^T W J and g = J^T W r at the state in d.poses, d.dof_axis, ...
///
/// Every column of J is a twist: coordinate k moves a point p (taken from the root's origin
/// o, so that where the subject stands in the lab does not matter) at J_k(p) = w_k x p + v_k,
/// with w_k the unit axis and v_k = (c_k - o) x w_k for a rotation about an axis through c_k,
/// and w_k = 0, v_k the direction for a translation. A marker depends on coordinates a and b
/// exactly when its segment lies in the subtree of the segment of the deeper of the two. With
/// that subtree's sums over its measured markers, W = sum w_m, S1 = sum w_m p_m,
/// S2 = sum w_m p_m p_m^T and K = tr(S2) I - S2:
///
///     H_ab = w_a . (K w_b + S1 x v_b) + v_a . (w_b x S1 + W v_b)
///     g_a  = w_a . sum w_m p_m x r_m + v_a . sum w_m r_m        (r_m = predicted - measured)
///
/// A few operations per marker and per pair of coordinates, where forming each marker's
/// 3 x chain Jacobian costs a chain-squared product per marker (twice the work on `noisy`).
/// H_ab is a difference of terms of size W |p - o|^2, so its rounding grows with the square of
/// a subtree's distance from the root over its markers' spread: about 1e-16 of H's largest
/// entry for a body, but a segment on a free joint a long way (100 m) from the root would get
/// 1e-8 relative (harmless for the damped solve; the built-in models have one free joint, the
/// root).
inline void normal_equations(const Model& model, Data& d) {
  constexpr std::size_t kSums = Data::kSubtreeSums;
  const std::size_t segments = model.segment_count();
  double* sums = d.subtree_sums.data();
  std::fill(sums, sums + segments * kSums, 0.0);
  const Eigen::Vector3d o = d.poses[0].p_lab_origin;
  for (std::size_t m = 0; m < model.marker_count(); ++m) {
    if (!d.valid[m]) continue;
    const double w = model.markers()[m].weight;
    const Eigen::Vector3d p = d.marker_lab[m] - o;
    const Eigen::Vector3d r = d.marker_lab[m] - d.measured[m];
    const Eigen::Vector3d wp = w * p;
    const Eigen::Vector3d t = wp.cross(r);
    double* s = sums + kSums * static_cast<std::size_t>(model.markers()[m].segment);
    s[0] += w;
    s[1] += wp.x(), s[2] += wp.y(), s[3] += wp.z();
    s[4] += wp.x() * p.x(), s[5] += wp.x() * p.y(), s[6] += wp.x() * p.z();
    s[7] += wp.y() * p.y(), s[8] += wp.y() * p.z(), s[9] += wp.z() * p.z();
    s[10] += t.x(), s[11] += t.y(), s[12] += t.z();
    s[13] += w * r.x(), s[14] += w * r.y(), s[15] += w * r.z();
  }
  for (std::size_t i = segments; i-- > 1;) {  // children after parents: subtree sums
    const double* c = sums + kSums * i;
    double* p = sums + kSums * static_cast<std::size_t>(model.segment(i).parent);
    for (std::size_t j = 0; j < kSums; ++j) p[j] += c[j];
  }
  const int n = model.dof_count();
  double* tw = d.twists.data();
  for (int k = 0; k < n; ++k) {
    Eigen::Map<Eigen::Vector3d> w(tw + 6 * k), v(tw + 6 * k + 3);
    if (d.dof_is_translation[k]) {
      w.setZero();
      v = d.dof_axis[k];
    } else {
      w = d.dof_axis[k];
      v = (d.dof_point[k] - o).cross(d.dof_axis[k]);
    }
  }
  d.H.setZero();
  for (int b = 0; b < n; ++b) {
    const std::size_t seg = static_cast<std::size_t>(model.dof_segment(b));
    const double* s = sums + kSums * seg;
    const Eigen::Map<const Eigen::Vector3d> S1(s + 1), torque(s + 10), force(s + 13);
    Eigen::Matrix3d K;
    K << s[7] + s[9], -s[5], -s[6], -s[5], s[4] + s[9], -s[8], -s[6], -s[8], s[4] + s[7];
    const Eigen::Map<const Eigen::Vector3d> wb(tw + 6 * b), vb(tw + 6 * b + 3);
    double y[6];
    Eigen::Map<Eigen::Vector3d> yw(y), yv(y + 3);
    yw = K * wb + S1.cross(vb);
    yv = wb.cross(S1) + s[0] * vb;
    double* Hcol = d.H.data() + static_cast<std::ptrdiff_t>(b) * n;
    for (const int a : model.chain_dofs(seg)) {
      if (a > b) break;
      const double* xa = tw + 6 * a;
      Hcol[a] =
          xa[0] * y[0] + xa[1] * y[1] + xa[2] * y[2] + xa[3] * y[3] + xa[4] * y[4] + xa[5] * y[5];
    }
    d.g[b] = wb.dot(torque) + vb.dot(force);
  }
}

/// y[i] -= a x[i] for i < n, the arrays not overlapping (so that the compiler vectorises it).
inline void subtract_scaled(double* __restrict__ y, const double* __restrict__ x, double a,
                            std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) y[i] -= a * x[i];
}

/// Cholesky A = U U^T (U upper triangular) of the upper triangle of A, which it overwrites with
/// U, eliminating the last coordinate first. For a kinematic tree whose coordinates are numbered
/// parents before children (gom::Model), J^T W J couples a coordinate with its chain and its
/// descendants only, so eliminating descendants first creates no fill-in: column k of U is zero
/// outside k's chain, the updates skip those columns, and the two legs' cross block stays
/// exactly zero. (Pelvis first, the L L^T form filled that block: on the 18-coordinate model it
/// ran 905 multiply-adds against 627 now, scalings aside.) Right-looking:
/// every update is a contiguous column axpy without a serial dependency chain. Returns false
/// when A is not numerically positive definite.
inline bool cholesky_factor_upper(Eigen::MatrixXd& A) {
  const int n = static_cast<int>(A.rows());
  double* a = A.data();
  for (int k = n - 1; k >= 0; --k) {
    double* ck = a + static_cast<std::ptrdiff_t>(k) * n;
    if (!(ck[k] > 0.0)) return false;
    const double d = std::sqrt(ck[k]);
    ck[k] = d;
    const double inv = 1.0 / d;
    for (int i = 0; i < k; ++i) ck[i] *= inv;
    for (int j = 0; j < k; ++j) {
      const double ujk = ck[j];
      if (ujk == 0.0) continue;
      subtract_scaled(a + static_cast<std::ptrdiff_t>(j) * n, ck, ujk,
                      static_cast<std::size_t>(j + 1));
    }
  }
  return true;
}

/// Solves U U^T x = b in place (x overwrites b) with the factor of cholesky_factor_upper().
inline void cholesky_solve_factored(const Eigen::MatrixXd& U, double* b) {
  const int n = static_cast<int>(U.rows());
  const double* a = U.data();
  for (int k = n - 1; k >= 0; --k) {  // U y = b
    const double* ck = a + static_cast<std::ptrdiff_t>(k) * n;
    const double yk = b[k] / ck[k];
    b[k] = yk;
    subtract_scaled(b, ck, yk, static_cast<std::size_t>(k));
  }
  for (int k = 0; k < n; ++k) {  // U^T x = y
    const double* ck = a + static_cast<std::ptrdiff_t>(k) * n;
    double s = b[k];
    for (int i = 0; i < k; ++i) s -= ck[i] * b[i];
    b[k] = s / ck[k];
  }
}

/// Solves A x = b in place (x overwrites b) by Cholesky A = U U^T of the upper triangle of A,
/// which it overwrites with U. Returns false when A is not numerically positive definite.
inline bool cholesky_solve_upper(Eigen::MatrixXd& A, Eigen::VectorXd& b) {
  if (!cholesky_factor_upper(A)) return false;
  cholesky_solve_factored(A, b.data());
  return true;
}

}  // namespace detail

/// Copies the frame's markers (model order, 3 per marker, NaN = missing) into `d` and decides
/// whether the frame can be solved: at least as many residuals as coordinates, and every joint
/// with coordinates moving at least one measured marker. Returns the number of markers used.
inline int set_measured_markers(const Model& model, Data& d, const double* markers_lab,
                                bool* observable = nullptr) {
  int used = 0;
  std::fill(d.subtree_observed.begin(), d.subtree_observed.end(), 0);
  for (std::size_t m = 0; m < model.marker_count(); ++m) {
    const Eigen::Vector3d p(markers_lab[3 * m], markers_lab[3 * m + 1], markers_lab[3 * m + 2]);
    d.measured[m] = p;
    d.valid[m] = p.allFinite() && model.markers()[m].weight > 0.0;
    if (d.valid[m]) {
      ++used;
      d.subtree_observed[model.markers()[m].segment] = 1;
    }
  }
  for (std::size_t i = model.segment_count(); i-- > 1;)
    if (d.subtree_observed[i]) d.subtree_observed[model.segment(i).parent] = 1;
  bool ok = 3 * used >= model.dof_count();
  for (std::size_t i = 0; i < model.segment_count() && ok; ++i)
    if (model.segment(i).dof_count() > 0 && !d.subtree_observed[i]) ok = false;
  if (observable) *observable = ok;
  return used;
}

/// A starting point that needs no previous frame: the baseline's coordinates (fit_segments(),
/// joint_coordinates()), with 0 where the baseline has none. Poses go to d.trial_poses.
inline void cold_start(const Model& model, Data& d, const double* markers_lab, double* q) {
  baseline_frame(model, markers_lab, d.trial_poses.data(), q);
  for (int k = 0; k < model.dof_count(); ++k)
    if (!std::isfinite(q[k])) q[k] = 0.0;
}

namespace detail {
/// Marks a frame unsolved: q and d.poses NaN (shared by every solver's failure path).
inline void set_unsolved(const Model& model, Data& d, double* q) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::fill(q, q + model.dof_count(), nan);
  for (SegmentFramed& p : d.poses) {
    p.R_lab_seg.setConstant(nan);
    p.p_lab_origin.setConstant(nan);
  }
}

/// Loads a frame's markers into `d`. With too few measured markers it sets `q` and `d.poses`
/// to NaN and `out.status` to TooFewMarkers and returns false (shared by both solvers).
inline bool begin_frame(const Model& model, Data& d, const double* markers_lab, double* q,
                        FrameSummary& out) {
  bool ok = false;
  out.markers_used = set_measured_markers(model, d, markers_lab, &ok);
  if (ok) return true;
  set_unsolved(model, d, q);
  out.status = SolveStatus::TooFewMarkers;
  return false;
}
}  // namespace detail

/// Solves one frame from the start `q` (model.dof_count() values, overwritten by the solution;
/// a warm start is the previous frame's solution). `markers_lab`: model.marker_count() x 3,
/// row-major, mm, NaN = missing. On return d.poses holds the segments' lab poses. When the
/// frame cannot be solved (set_measured_markers()) q and the poses are NaN and the status is
/// TooFewMarkers.
inline FrameSummary solve_frame(const Model& model, Data& d, const double* markers_lab, double* q,
                                const SolverOptions& opt = {}) {
  using std::swap;
  FrameSummary out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int n = model.dof_count();
  if (!detail::begin_frame(model, d, markers_lab, q, out)) return out;
  Eigen::Map<Eigen::VectorXd> x(q, n);
  double cost = detail::evaluate(model, d, q, d.poses.data(), d.dof_axis.data(), d.dof_point.data(),
                                 d.marker_lab.data());
  out.status = SolveStatus::MaxIterations;
  if (!std::isfinite(cost)) out.status = SolveStatus::Failed;
  double mu = 1.0 / opt.initial_trust_region_radius;
  double nu = 2.0;
  bool need_jacobian = true;
  while (out.status == SolveStatus::MaxIterations) {
    if (need_jacobian) {
      detail::normal_equations(model, d);
      need_jacobian = false;
      if (d.g.lpNorm<Eigen::Infinity>() <= opt.gradient_tolerance) {
        out.status = SolveStatus::Converged;
        break;
      }
    }
    if (out.iterations >= opt.max_iterations) break;
    ++out.iterations;
    for (int k = 0; k < n; ++k) d.diag[k] = std::clamp(d.H(k, k), 1e-6, 1e32);
    for (int j = 0; j < n; ++j) {  // upper triangle of H + mu D
      const double* h = d.H.data() + static_cast<std::ptrdiff_t>(j) * n;
      double* col = d.A.data() + static_cast<std::ptrdiff_t>(j) * n;
      std::copy(h, h + j, col);
      col[j] = h[j] + mu * d.diag[j];
    }
    d.dx = -d.g;
    if (!detail::cholesky_solve_upper(d.A, d.dx)) {
      mu *= nu;
      nu *= 2.0;
      if (mu > 1e32) out.status = SolveStatus::Failed;
      continue;
    }
    // Predicted decrease of the quadratic model: (H + mu D) dx = -g gives
    // -g.dx - dx.H.dx / 2 = (-g.dx + mu dx.D.dx) / 2.
    double dDd = 0.0;
    for (int k = 0; k < n; ++k) dDd += d.diag[k] * d.dx[k] * d.dx[k];
    const double predicted = 0.5 * (-d.g.dot(d.dx) + mu * dDd);
    const bool small_step =
        d.dx.norm() <= opt.parameter_tolerance * (x.norm() + opt.parameter_tolerance);
    d.q_trial = x + d.dx;
    const double trial_cost =
        detail::evaluate(model, d, d.q_trial.data(), d.trial_poses.data(), d.trial_dof_axis.data(),
                         d.trial_dof_point.data(), d.trial_marker_lab.data());
    const double change = cost - trial_cost;
    const double rho = predicted > 0.0 ? change / predicted : -1.0;
    const bool finite = std::isfinite(trial_cost);
    const bool small_change = finite && std::abs(change) <= opt.function_tolerance * cost;
    const bool accept = finite && (rho > opt.min_relative_decrease ||
                                   ((small_step || small_change) && change >= 0.0));
    if (accept) {
      x = d.q_trial;
      swap(d.poses, d.trial_poses);
      swap(d.dof_axis, d.trial_dof_axis);
      swap(d.dof_point, d.trial_dof_point);
      swap(d.marker_lab, d.trial_marker_lab);
      cost = trial_cost;
      need_jacobian = true;
      const double t = 2.0 * rho - 1.0;
      mu = std::max(mu * std::max(1.0 / 3.0, 1.0 - t * t * t), 1e-16);
      nu = 2.0;
    } else {
      mu *= nu;
      nu *= 2.0;
    }
    if (small_step || small_change) {
      out.status = SolveStatus::Converged;
      break;
    }
    if (mu > 1e32) out.status = SolveStatus::Converged;  // Ceres: trust region below 1e-32
  }
  if (out.status == SolveStatus::Failed) {
    detail::set_unsolved(model, d, q);
    out.cost = nan;
    return out;
  }
  out.cost = cost;
  double sq = 0.0;
  for (std::size_t m = 0; m < model.marker_count(); ++m)
    if (d.valid[m]) sq += (d.marker_lab[m] - d.measured[m]).squaredNorm();
  out.rms_mm = std::sqrt(sq / std::max(out.markers_used, 1));
  return out;
}

/// The unconstrained baseline as a per-frame solver (Method::Segment): fit_segments() into
/// d.poses, joint_coordinates() into q (a projection for joints with fewer than three angles);
/// `q`'s input is not used. Cost and RMS are those of the fitted poses over the measured
/// markers; when a segment cannot be fitted its pose and the coordinates it determines are NaN,
/// the cost is NaN and the status TooFewMarkers. Iterations: 0.
inline FrameSummary solve_frame_segments(const Model& model, Data& d, const double* markers_lab,
                                         double* q) {
  FrameSummary out;
  fit_segments(model, markers_lab, d.poses.data());
  joint_coordinates(model, d.poses.data(), q);
  double cost = 0.0, sq = 0.0;
  bool all_fitted = true;
  for (const SegmentFramed& p : d.poses) all_fitted = all_fitted && p.valid();
  for (std::size_t m = 0; m < model.marker_count(); ++m) {
    const Marker& mk = model.markers()[m];
    const Eigen::Vector3d p(markers_lab[3 * m], markers_lab[3 * m + 1], markers_lab[3 * m + 2]);
    if (!(mk.weight > 0.0) || !p.allFinite()) continue;
    ++out.markers_used;
    const SegmentFramed& pose = d.poses[static_cast<std::size_t>(mk.segment)];
    if (!pose.valid()) continue;
    const double e2 = (pose.to_lab(mk.p_seg_mm) - p).squaredNorm();
    cost += 0.5 * mk.weight * e2;
    sq += e2;
  }
  out.status = all_fitted ? SolveStatus::Converged : SolveStatus::TooFewMarkers;
  out.cost = all_fitted ? cost : std::numeric_limits<double>::quiet_NaN();
  out.rms_mm = all_fitted ? std::sqrt(sq / std::max(out.markers_used, 1))
                          : std::numeric_limits<double>::quiet_NaN();
  return out;
}

/// Column of each model marker in `trial` (Trial::find: exact label, then without the subject
/// prefix), -1 where the trial lacks it (that marker is then missing in every frame).
inline std::vector<int> marker_columns(const Model& model, const Trial& trial) {
  std::vector<int> cols(model.marker_count(), -1);
  for (std::size_t m = 0; m < model.marker_count(); ++m)
    if (auto i = trial.find(model.markers()[m].name)) cols[m] = static_cast<int>(*i);
  return cols;
}

/// Frame `f`'s markers of `trial` in model order into `out` (3 per marker, NaN where absent).
inline void gather_markers(const Trial& trial, std::size_t f, const std::vector<int>& columns,
                           double* out) {
  for (std::size_t m = 0; m < columns.size(); ++m)
    for (int a = 0; a < 3; ++a)
      out[3 * m + a] = columns[m] < 0 ? std::numeric_limits<double>::quiet_NaN()
                                      : trial.point(f, static_cast<std::size_t>(columns[m]))[a];
}

}  // namespace gaitkin::gom
