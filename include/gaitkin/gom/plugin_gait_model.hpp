/// @file gom/plugin_gait_model.hpp
/// Global optimisation of the Plug-in-Gait lower body: a gom::Model calibrated from a static
/// trial with the Plug-in-Gait regressions (Davis hip, chord knee and ankle), its cold starts
/// from the Plug-in-Gait frames, and the ten Plug-in-Gait angles and six joint centres computed
/// from solved poses, in pig_run_trial()'s columns (LPelvisAngles_X ... RAJC_Z), so that every
/// downstream tool takes either method's output.
///
/// Calibration (docs/gom.md "The Plug-in-Gait model"): on every static frame where every
/// segment and marker is valid, pig_compute_frame() gives the pelvis, femur, tibia and foot
/// frames and the HJC, KJC and AJC. A gom segment's origin is its proximal joint centre (the
/// pelvis: the ASIS midpoint) and its axes are those of the Plug-in-Gait frame, with two
/// exceptions that keep a constant rotation R_gom_pig to it: the foot is Plug-in-Gait's
/// uncorrected foot (R_gom_pig: the static foot correction), and the shank below a hinge or
/// universal knee takes the femur's axes in the static pose, so that the knee's coordinates are
/// 0 there (R_gom_pig: the mean static rotation, projected onto a rotation). Joint offsets and
/// each marker's segment coordinates are the means over the static frames.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/gom/model.hpp"
#include "gaitkin/gom/result.hpp"
#include "gaitkin/pig/lower_body.hpp"
#include "gaitkin/pig/static_calibration.hpp"
#include "gaitkin/pig/trial_runner.hpp"
#include "gaitkin/rigid_fit.hpp"
#include "gaitkin/segment_frame.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::gom {

/// Segments of the Plug-in-Gait gom model, in model order.
enum PigGomSegment : int {
  kPgPelvis = 0,
  kPgLThigh,
  kPgLShank,
  kPgLFoot,
  kPgRThigh,
  kPgRShank,
  kPgRFoot
};
/// Number of segments of the Plug-in-Gait gom model.
inline constexpr int kPigGomSegmentCount = 7;

/// Options of pig_gom_calibrate().
struct PigGomOptions {
  JointType knee = JointType::Ball;  ///< ball (Lu & O'Connor 1999), universal or hinge
  /// universal (Plug-in-Gait's own foot: flexion about the tibia's Y, then about the foot's X;
  /// with a ball knee only, since a hinge or universal knee's shank does not keep the tibia's
  /// axes) or ball
  JointType ankle = JointType::Universal;
  bool heel = true;  ///< HEE is a foot marker (else the foot has TOE only)
  /// as for pig_find_markers(); the model's markers are named with it ("B:LASI"), so that the
  /// solve takes that subject's markers too
  std::string subject_prefix;
};

/// A gom model calibrated for one subject, with what turns its poses into Plug-in-Gait outputs.
struct PigGomModel {
  Model model;   ///< the chain: pelvis (free), thighs (ball hips), shanks, feet; 16 markers
  PigModel pig;  ///< the subject's Plug-in-Gait model (tibial torsion, cold starts)
  /// Per segment, the constant R_gom_pig with R_lab_pig = R_lab_gom R_gom_pig: the static foot
  /// correction for the feet, the static knee rotation for the shank of a hinge or universal
  /// knee, identity otherwise.
  std::array<Eigen::Matrix3d, kPigGomSegmentCount> R_gom_pig;
  std::size_t static_frames_used = 0;  ///< static frames averaged
  /// Per marker (model order), RMS distance (mm) of its per-frame segment coordinates from
  /// their mean over the static frames: how rigidly it sat in its segment.
  std::vector<double> marker_spread_mm;
};

namespace detail {

/// The Plug-in-Gait frames of one computed frame as the seven segments' poses: pelvis (ASIS
/// midpoint), femur at the HJC, tibia at the KJC, corrected foot at the AJC.
inline void pig_segment_poses(const PigData& d, std::array<SegmentFramed, kPigGomSegmentCount>& p) {
  p[kPgPelvis] = d.pelvis;
  for (int i = 0; i < 2; ++i) {
    const int base = i == 0 ? kPgLThigh : kPgRThigh;
    p[base].R_lab_seg = d.femur[i].R_lab_seg;
    p[base].p_lab_origin = d.centres[kLHJC + i];
    p[base + 1].R_lab_seg = d.tibia[i].R_lab_seg;
    p[base + 1].p_lab_origin = d.centres[kLKJC + i];
    p[base + 2].R_lab_seg = d.foot[i].R_lab_seg;
    p[base + 2].p_lab_origin = d.centres[kLAJC + i];
  }
}

/// True for the two feet.
constexpr bool pig_gom_is_foot(int s) { return s == kPgLFoot || s == kPgRFoot; }

/// Parent of each segment of the Plug-in-Gait gom model.
inline constexpr int kPigGomParent[kPigGomSegmentCount] = {-1, 0, 1, 2, 0, 4, 5};

}  // namespace detail

/// The marker names of the Plug-in-Gait gom model, model order, with their segments: pelvis
/// LASI RASI and LPSI RPSI (or SACR when `sacr`), then per side (L, R) THI KNE (thigh), TIB ANK
/// (shank), HEE TOE (foot).
inline std::vector<std::pair<std::string, int>> pig_gom_markers(bool sacr, bool heel = true) {
  std::vector<std::pair<std::string, int>> m = {{"LASI", kPgPelvis}, {"RASI", kPgPelvis}};
  if (sacr)
    m.emplace_back("SACR", kPgPelvis);
  else
    m.insert(m.end(), {{"LPSI", kPgPelvis}, {"RPSI", kPgPelvis}});
  for (const char* side : {"L", "R"}) {
    const std::string S = side;
    const int base = S == "L" ? kPgLThigh : kPgRThigh;
    m.insert(m.end(),
             {{S + "THI", base}, {S + "KNE", base}, {S + "TIB", base + 1}, {S + "ANK", base + 1}});
    if (heel) m.emplace_back(S + "HEE", base + 2);
    m.emplace_back(S + "TOE", base + 2);
  }
  return m;
}

/// Calibrates the Plug-in-Gait gom model of the subject `pig` from `static_trial` (see the file
/// comment). The static trial needs the Plug-in-Gait markers, with HEE unless `heel` is false
/// (pig_find_markers()); the pelvis uses LPSI and RPSI when the trial has both, else SACR.
/// `pig` should carry the subject's static offsets (pig_static_calibration()): the angles use
/// the corrected foot, as in the movement trial. Throws InvalidArgument for a knee or ankle
/// joint type other than those of PigGomOptions, a universal ankle below a hinge or universal
/// knee, when no static frame has every marker and segment valid, or when the pelvis moved over
/// 100 mm (pig_check_static_pelvis(): a walking trial given as the static one).
inline PigGomModel pig_gom_calibrate(const PigModel& pig, const Trial& static_trial,
                                     const PigGomOptions& opt = {}) {
  static_trial.validate();
  const auto allowed = [](JointType t) {
    return t == JointType::Ball || t == JointType::Universal || t == JointType::Hinge;
  };
  if (!allowed(opt.knee))
    gaitkin::detail::throw_expected("PigGomOptions::knee", "ball, universal or hinge",
                                    to_string(opt.knee));
  if (opt.ankle != JointType::Ball && opt.ankle != JointType::Universal)
    gaitkin::detail::throw_expected("PigGomOptions::ankle", "universal or ball",
                                    to_string(opt.ankle));
  if (opt.knee != JointType::Ball && opt.ankle == JointType::Universal)
    gaitkin::detail::throw_expected(
        "PigGomOptions::ankle below a " + to_string(opt.knee) + " knee",
        "ball (the universal ankle turns about the tibia's axes, which a " + to_string(opt.knee) +
            " knee's shank frame does not keep)",
        "universal");
  const PigMarkerIndex ix = pig_find_markers(static_trial, opt.subject_prefix,
                                             opt.heel ? PigFoot::Static : PigFoot::Corrected);
  pig_check_static_pelvis(static_trial, static_cast<std::size_t>(ix.index[kLASI]),
                          static_cast<std::size_t>(ix.index[kRASI]));
  const bool sacr = !pig_has_psis(ix);
  const std::vector<std::pair<std::string, int>> names = pig_gom_markers(sacr, opt.heel);
  std::vector<int> pig_index;  // PigMarker of each gom marker
  for (const auto& n : names)
    for (int k = 0; k < kPigMarkerCount; ++k)
      if (n.first == kPigMarkerNames[k]) pig_index.push_back(k);

  // Joint types per segment and whether it takes its parent's axes in the static pose.
  JointType joint[kPigGomSegmentCount] = {JointType::Free, JointType::Ball, opt.knee, opt.ankle,
                                          JointType::Ball, opt.knee,        opt.ankle};
  const std::size_t nm = names.size();
  std::vector<Eigen::Vector3d> sum_local(nm, Eigen::Vector3d::Zero());
  std::vector<double> sum_sq(nm, 0.0);
  std::array<Eigen::Vector3d, kPigGomSegmentCount> sum_offset;
  std::array<Eigen::Matrix3d, kPigGomSegmentCount> sum_R;
  for (auto& v : sum_offset) v.setZero();
  for (auto& R : sum_R) R.setZero();
  // R_gom_pig: identity for the pelvis, thighs and a ball knee's shanks; Plug-in-Gait's foot
  // correction for the feet; the static mean for a hinge or universal knee's shanks.
  std::array<Eigen::Matrix3d, kPigGomSegmentCount> R_gom_pig;
  for (int s = 0; s < kPigGomSegmentCount; ++s)
    R_gom_pig[s] = detail::pig_gom_is_foot(s)
                       ? pig.side(s < kPgRThigh ? Side::Left : Side::Right).R_foot_correction
                       : Eigen::Matrix3d::Identity();
  std::size_t used = 0;
  PigMarkers mk;
  PigData data;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();  // angles unused
  std::array<SegmentFramed, kPigGomSegmentCount> pig_pose, gom_pose;
  std::vector<Eigen::Vector3d> local(nm);
  for (std::size_t f = 0; f < static_trial.frame_count(); ++f) {
    pig_read_markers(static_trial, ix, f, mk);
    pig_compute_frame(pig, data, mk, I, PigFoot::Corrected);
    detail::pig_segment_poses(data, pig_pose);
    bool ok = true;
    for (int s = 0; s < kPigGomSegmentCount; ++s) {
      gom_pose[s] = pig_pose[s];
      if (detail::pig_gom_is_foot(s))  // the uncorrected foot
        gom_pose[s].R_lab_seg = pig_pose[s].R_lab_seg * R_gom_pig[s].transpose();
      else if (joint[s] != JointType::Ball && joint[s] != JointType::Free)  // the knee
        gom_pose[s].R_lab_seg = gom_pose[detail::kPigGomParent[s]].R_lab_seg;
      ok = ok && pig_pose[s].valid();
    }
    for (std::size_t m = 0; m < nm && ok; ++m) {
      const Eigen::Vector3d p = mk[pig_index[m]];
      ok = p.allFinite();
      local[m] = gom_pose[names[m].second].to_segment(p);
    }
    if (!ok) continue;
    ++used;
    for (std::size_t m = 0; m < nm; ++m) {
      sum_local[m] += local[m];
      sum_sq[m] += local[m].squaredNorm();
    }
    for (int s = 1; s < kPigGomSegmentCount; ++s) {
      sum_offset[s] += gom_pose[detail::kPigGomParent[s]].to_segment(gom_pose[s].p_lab_origin);
      sum_R[s] += gom_pose[s].R_lab_seg.transpose() * pig_pose[s].R_lab_seg;
    }
  }
  if (used == 0)
    throw InvalidArgument(
        "gom Plug-in-Gait calibration: no frame of the static trial has every Plug-in-Gait "
        "marker (with HEE) and segment valid");
  const double n = static_cast<double>(used);
  std::vector<Segment> segs(kPigGomSegmentCount);
  const char* seg_names[kPigGomSegmentCount] = {"pelvis", "Lthigh", "Lshank", "Lfoot",
                                                "Rthigh", "Rshank", "Rfoot"};
  const char* joint_names[kPigGomSegmentCount] = {"pelvis", "Lhip",  "Lknee", "Lankle",
                                                  "Rhip",   "Rknee", "Rankle"};
  PigGomModel out{Model(), pig, {}, used, {}};
  for (int s = 0; s < kPigGomSegmentCount; ++s) {
    Segment& g = segs[s];
    g.name = seg_names[s];
    g.joint_name = joint_names[s];
    g.parent = detail::kPigGomParent[s];
    g.joint = joint[s];
    g.offset_mm = s == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(sum_offset[s] / n);
    const bool knee_frame = (s == kPgLShank || s == kPgRShank) && joint[s] != JointType::Ball;
    out.R_gom_pig[s] = knee_frame ? Eigen::Matrix3d(nearest_rotation(sum_R[s] / n)) : R_gom_pig[s];
    // Plug-in-Gait's YXZ: flexion about the lateral Y axis, then X, then the long axis Z.
    switch (g.joint) {
      case JointType::Free:
        g.axes = {{Axis::Y, 1.0}, {Axis::X, 1.0}, {Axis::Z, 1.0}};
        g.coordinates = {"tx", "ty", "tz", "tilt", "obliq", "rot"};
        break;
      case JointType::Ball:
        g.axes = {{Axis::Y, 1.0}, {Axis::X, 1.0}, {Axis::Z, 1.0}};
        g.coordinates = {"y", "x", "z"};
        break;
      case JointType::Universal:
        g.axes = {{Axis::Y, 1.0}, {Axis::X, 1.0}};
        g.coordinates = {"y", "x"};
        break;
      default:  // hinge
        g.axes = {{Axis::Y, 1.0}};
        g.coordinates = {"y"};
        break;
    }
  }
  std::vector<Marker> markers;
  for (std::size_t m = 0; m < nm; ++m) {
    const Eigen::Vector3d mean = sum_local[m] / n;
    markers.push_back({opt.subject_prefix + names[m].first, names[m].second, mean, 1.0});
    out.marker_spread_mm.push_back(std::sqrt(std::max(0.0, sum_sq[m] / n - mean.squaredNorm())));
  }
  out.model = Model(std::move(segs), std::move(markers));
  return out;
}

/// Lab poses of the gom segments from Plug-in-Gait's frames of one frame (R_lab_gom = R_lab_pig
/// R_gom_pig^T).
inline void pig_gom_poses_from_pig(const PigGomModel& m, const PigData& d, SegmentFramed* poses) {
  std::array<SegmentFramed, kPigGomSegmentCount> p;
  detail::pig_segment_poses(d, p);
  for (int s = 0; s < kPigGomSegmentCount; ++s) {
    poses[s].p_lab_origin = p[s].p_lab_origin;
    poses[s].R_lab_seg = p[s].R_lab_seg * m.R_gom_pig[s].transpose();
  }
}

/// Cold starts for solve_trial(): per frame of `trial` (frames x model.dof_count(), row-major)
/// the coordinates of the Plug-in-Gait frames (pig_compute_frame(), joint_coordinates()); NaN
/// rows where Plug-in-Gait has no frame (solve_frames() then falls back to cold_start()).
inline std::vector<double> pig_gom_initial_q(const PigGomModel& m, const Trial& trial,
                                             const std::string& prefix = {}) {
  const PigMarkerIndex ix = pig_find_markers(trial, prefix, PigFoot::Corrected);
  const std::size_t dofs = static_cast<std::size_t>(m.model.dof_count());
  std::vector<double> q(trial.frame_count() * dofs);
  PigMarkers mk;
  PigData data;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();  // angles unused
  std::array<SegmentFramed, kPigGomSegmentCount> poses;
  for (std::size_t f = 0; f < trial.frame_count(); ++f) {
    pig_read_markers(trial, ix, f, mk);
    pig_compute_frame(m.pig, data, mk, I, PigFoot::Corrected);
    pig_gom_poses_from_pig(m, data, poses.data());
    joint_coordinates(m.model, poses.data(), q.data() + f * dofs);
  }
  return q;
}

/// The Plug-in-Gait outputs of solved poses (`r` from solve_trial() on `m.model`, any method):
/// pig_run_trial()'s columns (frame, time, the ten angles _X _Y _Z in degrees with Vicon's
/// signs, the six joint centres in mm), the angles from the segments' Plug-in-Gait axes
/// (R_lab_gom R_gom_pig; the knee against the untorsioned tibia) against `R_lab_progression`
/// (pig_progression() of the trial), the centres the thigh, shank and foot origins. NaN where a
/// pose is.
inline Table pig_gom_table(const PigGomModel& m, const TrialResult& r, const Trial& trial,
                           const Eigen::Matrix3d& R_lab_progression) {
  gaitkin::detail::check_size("pig_gom_table frames", trial.frame_count(), r.frame_count);
  gaitkin::detail::check_size("pig_gom_table segments",
                              static_cast<std::size_t>(kPigGomSegmentCount), r.segment_count);
  Table t = frame_time_table(trial, r.frame_count);
  const std::vector<std::string> names = pig_column_names();
  for (std::size_t c = 2; c < names.size(); ++c)
    t.add_column(names[c], std::vector<double>(r.frame_count));
  std::array<Eigen::Vector3d, kPigAngleCount> angles;
  std::array<Eigen::Vector3d, kPigCentreCount> centres;
  const int centre_segment[kPigCentreCount] = {kPgLThigh, kPgRThigh, kPgLShank,
                                               kPgRShank, kPgLFoot,  kPgRFoot};
  Eigen::Matrix3d R[kPigGomSegmentCount];
  for (std::size_t f = 0; f < r.frame_count; ++f) {
    for (int s = 0; s < kPigGomSegmentCount; ++s)
      R[s] = r.pose(f, static_cast<std::size_t>(s)).R_lab_seg * m.R_gom_pig[s];
    pig_pelvis_angles(R_lab_progression, R[kPgPelvis], angles);
    for (int i = 0; i < 2; ++i) {
      const Side side = i == 0 ? Side::Left : Side::Right;
      const int b = i == 0 ? kPgLThigh : kPgRThigh;
      const Eigen::Matrix3d tibia_knee = R[b + 1] * m.pig.side(side).R_tibia_untorsion;
      pig_side_angles(side, R_lab_progression, R[kPgPelvis], R[b], tibia_knee, R[b + 1], R[b + 2],
                      angles);
    }
    for (int j = 0; j < kPigCentreCount; ++j)
      centres[j] = r.pose(f, static_cast<std::size_t>(centre_segment[j])).p_lab_origin;
    pig_store_row(t.columns, f, angles, centres);
  }
  return t;
}

}  // namespace gaitkin::gom
