/// @file gom/baseline.hpp
/// The unconstrained baseline global optimisation is measured against: every segment fitted on
/// its own to its markers by the least-squares rigid transform of Soderkvist & Wedin (1993),
/// "Determining the movements of the skeleton using well-configured markers", J. Biomech.
/// 26(12):1473-1477 (SVD of the weighted cross-covariance, with the sign correction that keeps
/// det R = +1). The joint coordinates are then read from the relative poses
/// (joint_coordinates()), which the joints do not constrain: a hinge knee fitted this way is not
/// a hinge, its flexion is a projection.
///
/// A segment with fewer than three measured markers borrows a point: its joint centre as the
/// parent's fitted pose places it (origin of the segment, (0, 0, 0) in its own frame). With
/// 16 Plug-in-Gait markers (two per thigh, shank and foot) every segment below the pelvis is
/// fitted that way; with the 34-marker cluster set none is. Fewer than three points in all, or
/// collinear points, give a NaN pose (and NaN for the children that would borrow from it).
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <limits>

#include "gaitkin/gom/model.hpp"
#include "gaitkin/rigid_fit.hpp"
#include "gaitkin/segment_frame.hpp"

namespace gaitkin::gom {

/// Weighted least-squares rigid fit of a segment: the pose with p_lab ~ R p_seg + t over the
/// `n` point pairs with weights `w` (fit_rigid_transform() of rigid_fit.hpp). NaN when n < 3 or
/// the points are collinear.
inline SegmentFramed fit_rigid(const Eigen::Vector3d* p_seg, const Eigen::Vector3d* p_lab,
                               const double* w, int n) {
  const RigidTransform T =
      fit_rigid_transform(p_seg, p_lab, w, n > 0 ? static_cast<std::size_t>(n) : 0);
  SegmentFramed f;
  f.R_lab_seg = T.R;
  f.p_lab_origin = T.t;
  return f;
}

/// Counts of what the baseline did in a frame.
struct BaselineSummary {
  int segments_fitted = 0;         ///< segments with a finite pose
  int borrowed_joint_centres = 0;  ///< segments fitted with their joint centre as an extra point
};

/// Fits every segment of `model` on its own to the frame's markers `markers_lab`
/// (model.marker_count() x 3, row-major, mm, NaN = missing), parents before children; poses
/// into `poses` (model.segment_count()). See the file comment for the joint-centre rule.
inline BaselineSummary fit_segments(const Model& model, const double* markers_lab,
                                    SegmentFramed* poses) {
  BaselineSummary summary;
  constexpr int kMaxPoints = 64;
  Eigen::Vector3d ps[kMaxPoints], pl[kMaxPoints];
  double w[kMaxPoints];
  for (std::size_t i = 0; i < model.segment_count(); ++i) {
    const Segment& s = model.segment(i);
    int n = 0;
    for (std::size_t m = 0; m < model.marker_count() && n < kMaxPoints - 1; ++m) {
      const Marker& mk = model.markers()[m];
      if (mk.segment != static_cast<int>(i) || !(mk.weight > 0.0)) continue;
      const Eigen::Vector3d p(markers_lab[3 * m], markers_lab[3 * m + 1], markers_lab[3 * m + 2]);
      if (!p.allFinite()) continue;
      ps[n] = mk.p_seg_mm;
      pl[n] = p;
      w[n] = mk.weight;
      ++n;
    }
    bool borrowed = false;
    if (n < 3 && s.parent >= 0 && s.joint != JointType::Free && poses[s.parent].valid()) {
      ps[n] = Eigen::Vector3d::Zero();
      pl[n] = poses[s.parent].to_lab(s.offset_mm);
      w[n] = 1.0;
      ++n;
      borrowed = true;
    }
    poses[i] = fit_rigid(ps, pl, w, n);
    if (poses[i].valid()) {
      ++summary.segments_fitted;
      if (borrowed) ++summary.borrowed_joint_centres;
    }
  }
  return summary;
}

/// The baseline's joint coordinates of one frame: fit_segments() then joint_coordinates();
/// `poses` (model.segment_count()) receives the fitted poses, `q` (model.dof_count()) the
/// coordinates (NaN where a pose is missing).
inline BaselineSummary baseline_frame(const Model& model, const double* markers_lab,
                                      SegmentFramed* poses, double* q) {
  const BaselineSummary s = fit_segments(model, markers_lab, poses);
  joint_coordinates(model, poses, q);
  return s;
}

}  // namespace gaitkin::gom
