/// @file gom/residuals.hpp
/// The Ceres path of global optimisation: residuals with a templated operator() for automatic
/// differentiation, and solve_frame_ceres(), the straightforward implementation (one
/// ceres::Problem per frame, one residual block holding every measured marker over the whole
/// q, autodiff, DENSE_QR, Levenberg-Marquardt; with a robust loss, one block per marker). It is the
/// benchmark baseline and the tests' independent second path, and it takes what the analytic solver
/// does not: a robust loss (Huber, Cauchy) and bounds on the coordinates (joint ranges).
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "gaitkin/gom/batch.hpp"
#include "gaitkin/gom/data.hpp"
#include "gaitkin/gom/model.hpp"
#include "gaitkin/gom/solve.hpp"

namespace gaitkin::gom {

/// Residual of one marker: sqrt(w) (p_marker(q) - measured), mm. p_marker runs the forward
/// kinematics of the marker's chain only (segment_pose()), on any scalar.
struct MarkerResidual {
  const Model* model = nullptr;
  int marker = 0;
  Eigen::Vector3d measured = Eigen::Vector3d::Zero();

  /// q is the whole coordinate vector.
  template <typename T>
  bool operator()(const T* q, T* r) const {
    const Marker& mk = model->markers()[static_cast<std::size_t>(marker)];
    const SegmentFrame<T> pose = segment_pose(*model, q, mk.segment);
    const Eigen::Matrix<T, 3, 1> p = pose.to_lab(mk.p_seg_mm.template cast<T>());
    const T sw(std::sqrt(mk.weight));
    for (int a = 0; a < 3; ++a) r[a] = sw * (p[a] - T(measured[a]));
    return true;
  }
  /// Dynamic form (ceres::DynamicAutoDiffCostFunction): one parameter block, q.
  template <typename T>
  bool operator()(T const* const* params, T* r) const {
    return (*this)(params[0], r);
  }
};

/// Residuals of all of a frame's measured markers in one block: sqrt(w_m) (p_m(q) -
/// measured_m) for each marker listed in `markers`, 3 per marker, from one forward kinematics
/// pass over the whole chain.
struct FrameResidual {
  const Model* model = nullptr;
  std::vector<int> markers;               ///< model indices of the measured markers
  std::vector<Eigen::Vector3d> measured;  ///< their measured positions

  /// q is the whole coordinate vector.
  template <typename T>
  bool operator()(const T* q, T* r) const {
    std::vector<SegmentFrame<T>> poses(model->segment_count());
    forward_kinematics(*model, q, poses.data());
    for (std::size_t i = 0; i < markers.size(); ++i) {
      const Marker& mk = model->markers()[static_cast<std::size_t>(markers[i])];
      const Eigen::Matrix<T, 3, 1> p = poses[mk.segment].to_lab(mk.p_seg_mm.template cast<T>());
      const T sw(std::sqrt(mk.weight));
      for (int a = 0; a < 3; ++a) r[3 * i + a] = sw * (p[a] - T(measured[i][a]));
    }
    return true;
  }
  /// Dynamic form (ceres::DynamicAutoDiffCostFunction): one parameter block, q.
  template <typename T>
  bool operator()(T const* const* params, T* r) const {
    return (*this)(params[0], r);
  }
};

namespace detail {
/// Derivatives per pass of ceres::DynamicAutoDiffCostFunction (its Stride, Ceres's default):
/// the residuals are evaluated on Jets of 4, ceil(dof_count / 4) passes per evaluation. Strides
/// 4, 6, 8 and 12 measured on the bench_gom cases: 4 and 6 fastest (8 and 12 up to 1.25x
/// slower with a robust loss).
inline constexpr int kCeresStride = 4;
}  // namespace detail

/// A Ceres cost function for marker `marker` measured at `measured`: automatic
/// differentiation over the whole q (ceres::DynamicAutoDiffCostFunction, any model size).
/// Caller owns it (or the Problem does).
///
/// Why not fixed-size ceres::AutoDiffCostFunction for the built-in sizes (until session 12):
/// on the 18- to 24-coordinate models it was 1.5 times slower than this in one binary (the same
/// Problem reused, bench_gom; 1.8-2.6 times between the two builds), Jets of 18-24 derivatives
/// going through the whole forward kinematics against passes of 4, and its five sizes
/// of two residuals cost 4 s of compile time in every program that includes this header
/// (docs/performance.md, "Global optimisation").
inline ceres::CostFunction* make_marker_cost(const Model& model, int marker,
                                             const Eigen::Vector3d& measured) {
  MarkerResidual f;
  f.model = &model;
  f.marker = marker;
  f.measured = measured;
  auto* c = new ceres::DynamicAutoDiffCostFunction<MarkerResidual, detail::kCeresStride>(
      new MarkerResidual(f));
  c->AddParameterBlock(model.dof_count());
  c->SetNumResiduals(3);
  return c;
}

/// A Ceres cost function for a whole frame (FrameResidual), as make_marker_cost().
inline ceres::CostFunction* make_frame_cost(const FrameResidual& f) {
  auto* c = new ceres::DynamicAutoDiffCostFunction<FrameResidual, detail::kCeresStride>(
      new FrameResidual(f));
  c->AddParameterBlock(f.model->dof_count());
  c->SetNumResiduals(3 * static_cast<int>(f.markers.size()));
  return c;
}

/// Solves one frame with Ceres (see the file comment): same inputs, outputs and
/// TooFewMarkers rule as solve_frame(); d.poses receives the poses at the solution. The cost is
/// Ceres's final cost (with a robust loss, the robustified one); rms_mm is the plain RMS.
inline FrameSummary solve_frame_ceres(const Model& model, Data& d, const double* markers_lab,
                                      double* q, const CeresOptions& opt = {}) {
  FrameSummary out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int n = model.dof_count();
  if (!detail::begin_frame(model, d, markers_lab, q, out)) return out;
  ceres::Problem problem;
  if (opt.loss == RobustLoss::None) {
    FrameResidual f;
    f.model = &model;
    for (std::size_t m = 0; m < model.marker_count(); ++m) {
      if (!d.valid[m]) continue;
      f.markers.push_back(static_cast<int>(m));
      f.measured.push_back(d.measured[m]);
    }
    problem.AddResidualBlock(make_frame_cost(f), nullptr, q);
  } else {
    for (std::size_t m = 0; m < model.marker_count(); ++m) {
      if (!d.valid[m]) continue;
      ceres::LossFunction* loss = nullptr;
      if (opt.loss == RobustLoss::Huber) loss = new ceres::HuberLoss(opt.loss_scale_mm);
      if (opt.loss == RobustLoss::Cauchy) loss = new ceres::CauchyLoss(opt.loss_scale_mm);
      problem.AddResidualBlock(make_marker_cost(model, static_cast<int>(m), d.measured[m]), loss,
                               q);
    }
  }
  for (int k = 0; k < n; ++k) {
    if (static_cast<int>(opt.lower.size()) > k && std::isfinite(opt.lower[k]))
      problem.SetParameterLowerBound(q, k, opt.lower[k]);
    if (static_cast<int>(opt.upper.size()) > k && std::isfinite(opt.upper[k]))
      problem.SetParameterUpperBound(q, k, opt.upper[k]);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = opt.solver.max_iterations;
  so.function_tolerance = opt.solver.function_tolerance;
  so.gradient_tolerance = opt.solver.gradient_tolerance;
  so.parameter_tolerance = opt.solver.parameter_tolerance;
  so.initial_trust_region_radius = opt.solver.initial_trust_region_radius;
  so.min_relative_decrease = opt.solver.min_relative_decrease;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  out.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  out.cost = summary.final_cost;
  out.status = summary.termination_type == ceres::CONVERGENCE      ? SolveStatus::Converged
               : summary.termination_type == ceres::NO_CONVERGENCE ? SolveStatus::MaxIterations
                                                                   : SolveStatus::Failed;
  if (out.status == SolveStatus::Failed) {  // q and the poses NaN, never the last frame's
    detail::set_unsolved(model, d, q);
    out.cost = nan;
    return out;
  }
  forward_kinematics(model, q, d.poses.data());
  double sq = 0.0;
  for (std::size_t m = 0; m < model.marker_count(); ++m) {
    if (!d.valid[m]) continue;
    const Marker& mk = model.markers()[m];
    sq += (d.poses[mk.segment].to_lab(mk.p_seg_mm) - d.measured[m]).squaredNorm();
  }
  out.rms_mm = std::sqrt(sq / std::max(out.markers_used, 1));
  return out;
}

namespace detail {
/// Method::Ceres of solve_frames() (gom/batch.hpp) is this header's solve_frame_ceres(): set
/// before main() in every program that includes this header.
inline const bool ceres_frame_solver_set = [] {
  ceres_frame_solver() = &solve_frame_ceres;
  return true;
}();
}  // namespace detail

}  // namespace gaitkin::gom
