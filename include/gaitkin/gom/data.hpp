/// @file gom/data.hpp
/// The per-frame workspace of global optimisation (the Data of pinocchio's Model/Data split):
/// every buffer the solvers need, sized once from the model, so that the per-frame solve loop
/// allocates nothing. One Data per thread; the Model is shared.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <vector>

#include "gaitkin/gom/model.hpp"
#include "gaitkin/segment_frame.hpp"

namespace gaitkin::gom {

/// Preallocated per-frame workspace for a model. Holds the state of the last solve: the lab
/// poses, the predicted marker positions and the measured ones of the frame.
struct Data {
  Data() = default;
  /// Sizes every buffer for `model`.
  explicit Data(const Model& model)
      : poses(model.segment_count()),
        trial_poses(model.segment_count()),
        dof_axis(model.dof_count(), Eigen::Vector3d::Zero()),
        dof_point(model.dof_count(), Eigen::Vector3d::Zero()),
        trial_dof_axis(model.dof_count(), Eigen::Vector3d::Zero()),
        trial_dof_point(model.dof_count(), Eigen::Vector3d::Zero()),
        marker_lab(model.marker_count(), Eigen::Vector3d::Zero()),
        trial_marker_lab(model.marker_count(), Eigen::Vector3d::Zero()),
        measured(model.marker_count(), Eigen::Vector3d::Zero()),
        frame_markers(3 * model.marker_count(), 0.0),
        valid(model.marker_count(), 0),
        sqrt_weight(model.marker_count(), 0.0),
        subtree_observed(model.segment_count(), 0),
        jac_columns(3 * static_cast<std::size_t>(model.dof_count()), 0.0),
        twists(6 * static_cast<std::size_t>(model.dof_count()), 0.0),
        subtree_sums(kSubtreeSums * model.segment_count(), 0.0),
        H(model.dof_count(), model.dof_count()),
        A(model.dof_count(), model.dof_count()),
        g(model.dof_count()),
        dx(model.dof_count()),
        q_trial(model.dof_count()),
        diag(model.dof_count()),
        dof_is_translation(model.dof_count(), 0),
        dof_count(model.dof_count()) {
    for (int k = 0; k < model.dof_count(); ++k) dof_is_translation[k] = model.is_translation(k);
    for (std::size_t m = 0; m < model.marker_count(); ++m)
      sqrt_weight[m] = std::sqrt(model.markers()[m].weight);
  }

  std::vector<SegmentFramed> poses;        ///< lab pose of every segment at the current q
  std::vector<SegmentFramed> trial_poses;  ///< the same at a candidate q (internal)
  std::vector<Eigen::Vector3d> dof_axis;   ///< per coordinate: lab axis of rotation, or the
                                           ///< direction of a translation
  std::vector<Eigen::Vector3d> dof_point;  ///< per coordinate: a lab point on its rotation axis
  std::vector<Eigen::Vector3d> trial_dof_axis, trial_dof_point;  ///< at a candidate (internal)
  std::vector<Eigen::Vector3d> marker_lab;        ///< predicted marker positions at q (mm)
  std::vector<Eigen::Vector3d> trial_marker_lab;  ///< at a candidate (internal)
  std::vector<Eigen::Vector3d> measured;          ///< the frame's measured markers (mm)
  std::vector<double> frame_markers;  ///< a frame's markers gathered from a trial (3 per marker)
  std::vector<unsigned char> valid;   ///< 1 where the measured marker is finite
  std::vector<double> sqrt_weight;    ///< sqrt of each marker's weight
  std::vector<unsigned char> subtree_observed;  ///< segment or a descendant has a marker
  std::vector<double> jac_columns;              ///< one marker's 3 x chain Jacobian (internal)
  /// Doubles per segment in subtree_sums: W, S1 (3), S2 (6), sum w p x r (3), sum w r (3).
  static constexpr std::size_t kSubtreeSums = 16;
  std::vector<double> twists;        ///< per coordinate its Jacobian twist (w, v) (internal)
  std::vector<double> subtree_sums;  ///< per segment its subtree's marker sums (internal)
  Eigen::MatrixXd H;                 ///< J^T W J (upper triangle) at q
  Eigen::MatrixXd A;                 ///< H + damping, factorised in place (internal)
  Eigen::VectorXd g;                 ///< gradient J^T W r at q
  Eigen::VectorXd dx;                ///< last step
  Eigen::VectorXd q_trial, diag;     ///< candidate q, damping diagonal (internal)
  std::vector<unsigned char> dof_is_translation;  ///< 1 for a free joint's translations
  int dof_count = 0;
};

}  // namespace gaitkin::gom
