/// @file pig/kinetics.hpp
/// Plug-in-Gait's kinetics as Vicon Nexus 2.6 computes them: the ground reaction outputs
/// (GroundReactionForce, NormalisedGRF, GroundReactionMoment) from the force plates each foot
/// stands on, the inverse dynamics from the foot up (AnkleForce, KneeForce, HipForce,
/// AnkleMoment, KneeMoment, HipMoment, AnklePower, KneePower, HipPower), and with the upper body
/// the arms from the hands and the trunk (Wrist, Elbow, Shoulder, Neck, Waist Force, Moment,
/// Power) with the same Newton-Euler step, normalised by body mass as Vicon writes them (N/kg,
/// %BW, N.mm/kg, W/kg).
///
/// The method and its evidence (every constant, stencil, frame and sign fitted to and checked
/// against Movement_trial's own Nexus outputs): docs/kinetics.md.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/pig/force_plates.hpp"
#include "gaitkin/pig/lower_body.hpp"
#include "gaitkin/pig/plate_contacts.hpp"
#include "gaitkin/pig/segment_parameters.hpp"
#include "gaitkin/pig/segments.hpp"
#include "gaitkin/pig/trial_runner.hpp"
#include "gaitkin/side.hpp"
#include "gaitkin/subject.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin {

/// The kinetic outputs, in the order gaitkin writes them (left before right for each).
enum PigKinetic : int {
  kGroundReactionForce,
  kNormalisedGRF,
  kGroundReactionMoment,
  kAnkleForce,
  kKneeForce,
  kHipForce,
  kAnkleMoment,
  kKneeMoment,
  kHipMoment,
  kAnklePower,
  kKneePower,
  kHipPower,
  kPigKineticCount
};

/// Vicon's names of the kinetic outputs, without the side letter.
inline constexpr const char* kPigKineticNames[kPigKineticCount] = {
    "GroundReactionForce", "NormalisedGRF", "GroundReactionMoment",
    "AnkleForce",          "KneeForce",     "HipForce",
    "AnkleMoment",         "KneeMoment",    "HipMoment",
    "AnklePower",          "KneePower",     "HipPower"};

/// The units of Vicon's values (not of its CSV export's labels, which say N, N/kg and N.mm for
/// the first three).
inline constexpr const char* kPigKineticUnits[kPigKineticCount] = {
    "N/kg",    "%BW",     "N.mm/kg", "N/kg", "N/kg", "N/kg",
    "N.mm/kg", "N.mm/kg", "N.mm/kg", "W/kg", "W/kg", "W/kg"};

/// The external load on one foot in one frame: a force (N, on the foot) and its moment (N.mm)
/// about `point` (mm, lab), e.g. a plate's wrench about the centre of its surface.
template <typename Scalar>
struct FootLoadT {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  bool applied = false;
  Vec force = Vec::Zero();
  Vec moment = Vec::Zero();
  Vec point = Vec::Zero();
};
/// Double-precision FootLoadT.
using FootLoad = FootLoadT<double>;

/// What the inverse dynamics needs besides the kinematics.
struct PigKineticsSettings {
  double rate_hz = 0.0;       ///< point frames per second
  double body_mass_kg = 0.0;  ///< the subject's Bodymass
  /// Foot length (mm) per side [Left, Right]: the foot's centre of mass lies half of it from
  /// the ankle joint centre along the corrected foot's long axis.
  std::array<double, 2> foot_length_mm = {0.0, 0.0};
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< the lab's vertical (gravity along -up)
  double gravity = kPigGravity;                   ///< m/s^2
};

/// Frames the derivatives reach on each side of a frame: angular velocity over +-2 frames,
/// angular acceleration over +-2 frames of those, the centre-of-mass acceleration by the
/// 5-point second derivative; so kinetics need 4 frames before and after (Movement_trial: Vicon
/// writes 699-1013 of 695-1017).
inline constexpr int kPigKineticsMargin = 4;

namespace detail {

/// Angular velocity (rad/s, lab) of a frame sequence at i from R[i-2] and R[i+2]: Plug-in-Gait's
/// formula omega_local = (Y_next . Z_prev, Z_next . X_prev, X_next . Y_prev) / (4 dt) (as quoted
/// by pyCGM2, Segment.getAngularVelocity, method "pig"), then rotated by R[i].
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> pig_angular_velocity(const Eigen::Matrix<Scalar, 3, 3>& R_prev,
                                                 const Eigen::Matrix<Scalar, 3, 3>& R,
                                                 const Eigen::Matrix<Scalar, 3, 3>& R_next,
                                                 double span_s) {
  const Eigen::Matrix<Scalar, 3, 1> w(R_next.col(1).dot(R_prev.col(2)),
                                      R_next.col(2).dot(R_prev.col(0)),
                                      R_next.col(0).dot(R_prev.col(1)));
  return R * (w / Scalar(2.0 * span_s));
}

/// A signed component: Vicon's axis k of an output is sign * (the segment-frame component
/// `axis`).
struct SignedAxis {
  int axis;
  double sign;
};
using OutputAxes = std::array<SignedAxis, 3>;

/// How Vicon's X, Y, Z of each joint output read the distal segment's components (A = x,
/// L = y, P = z): found by a search over all 48 signed permutations, every other one at least
/// 10x worse (docs/kinetics.md). [output][side].
inline const OutputAxes& pig_output_axes(int output, Side side) {
  static const OutputAxes kAnkleForceAxes = {{{0, -1}, {1, 1}, {2, -1}}};
  static const OutputAxes kIdentity = {{{0, 1}, {1, 1}, {2, 1}}};
  static const OutputAxes kAnkleMomentL = {{{1, 1}, {2, -1}, {0, 1}}};
  static const OutputAxes kAnkleMomentR = {{{1, 1}, {2, 1}, {0, -1}}};
  static const OutputAxes kKneeMomentL = {{{1, -1}, {0, 1}, {2, 1}}};
  static const OutputAxes kKneeMomentR = {{{1, -1}, {0, -1}, {2, -1}}};
  static const OutputAxes kHipMomentL = {{{1, 1}, {0, 1}, {2, 1}}};
  static const OutputAxes kHipMomentR = {{{1, 1}, {0, -1}, {2, -1}}};
  const bool left = side == Side::Left;
  switch (output) {
    case kAnkleForce:
      return kAnkleForceAxes;
    case kAnkleMoment:
      return left ? kAnkleMomentL : kAnkleMomentR;
    case kKneeMoment:
      return left ? kKneeMomentL : kKneeMomentR;
    case kHipMoment:
      return left ? kHipMomentL : kHipMomentR;
    default:
      return kIdentity;
  }
}

/// A lab vector as Vicon reports it: its components along the segment's axes, taken by `a`,
/// times `scale`.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> pig_report_axes(const Eigen::Matrix<Scalar, 3, 3>& R_lab_segment,
                                            const Eigen::Matrix<Scalar, 3, 1>& v_lab,
                                            const OutputAxes& a, double scale) {
  const Eigen::Matrix<Scalar, 3, 1> local = R_lab_segment.transpose() * v_lab;
  return Eigen::Matrix<Scalar, 3, 1>(Scalar(a[0].sign) * local[a[0].axis],
                                     Scalar(a[1].sign) * local[a[1].axis],
                                     Scalar(a[2].sign) * local[a[2].axis]) *
         Scalar(scale);
}

template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> pig_report(const Eigen::Matrix<Scalar, 3, 3>& R_lab_distal,
                                       const Eigen::Matrix<Scalar, 3, 1>& v_lab, int output,
                                       Side side, double scale) {
  return pig_report_axes(R_lab_distal, v_lab, pig_output_axes(output, side), scale);
}

/// A wrench one segment exerts on a neighbour: force (N) and moment (N.mm) about `point` (mm,
/// lab). An external load on a segment enters as the wrench the segment exerts on the world,
/// the load's negative.
template <typename Scalar>
struct WrenchT {
  Eigen::Matrix<Scalar, 3, 1> force, moment, point;
};

/// The 5-point second derivative of a trajectory at f (mm/s^2; needs f - 2 .. f + 2).
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> pig_acceleration(const std::vector<Eigen::Matrix<Scalar, 3, 1>>& x,
                                             std::size_t f, double dt) {
  return (-x[f + 2] + Scalar(16) * x[f + 1] - Scalar(30) * x[f] + Scalar(16) * x[f - 1] -
          x[f - 2]) /
         Scalar(12.0 * dt * dt);
}

/// Newton-Euler of one rigid segment, the one implementation of both halves of the body: its
/// mass (kg), centre of mass `com` (mm) and its acceleration `acc` (mm/s^2), inertia `I_lab`
/// about the centre of mass (kg mm^2, lab axes), angular velocity and acceleration (rad/s,
/// rad/s^2, lab), and the wrenches it exerts on its other neighbours (`distal`, `count` of them:
/// the segments further from the joint solved for, and the world for an external load). Returns
/// the wrench the neighbour at `joint` exerts on it, the moment about `joint`:
///   F = m (a + g up) + sum F_d,
///   M = dH + sum (M_d + (J_d - c) x F_d) - (joint - c) x F,   dH = I alpha + omega x I omega.
template <typename Scalar>
WrenchT<Scalar> pig_newton_euler(
    Scalar mass, const Eigen::Matrix<Scalar, 3, 1>& com, const Eigen::Matrix<Scalar, 3, 1>& acc,
    const Eigen::Matrix<Scalar, 3, 3>& I_lab, const Eigen::Matrix<Scalar, 3, 1>& omega,
    const Eigen::Matrix<Scalar, 3, 1>& alpha, const Eigen::Matrix<Scalar, 3, 1>& g_up,
    const WrenchT<Scalar>* distal, int count, const Eigen::Matrix<Scalar, 3, 1>& joint) {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  const Vec dH = (I_lab * alpha + omega.cross(I_lab * omega)) * Scalar(1e-3);  // N.mm
  WrenchT<Scalar> w;
  w.force = mass * (acc + g_up) * Scalar(1e-3);  // N (accelerations in mm/s^2)
  w.moment = dH;
  for (int i = 0; i < count; ++i) {
    w.force += distal[i].force;
    w.moment += distal[i].moment + (distal[i].point - com).cross(distal[i].force);
  }
  w.moment -= (joint - com).cross(w.force);
  w.point = joint;
  return w;
}

/// Angular velocities (rad/s, lab) of a frame sequence over +-2 frames (pig_angular_velocity())
/// and, unless `alpha` is null, their central differences over +-2 frames (rad/s^2), into
/// `omega` and `*alpha` (size n, NaN where the stencil does not reach; storage reused).
template <typename Scalar, typename RotationOf>
void pig_segment_rates(std::size_t n, RotationOf&& R_of, double dt,
                       std::vector<Eigen::Matrix<Scalar, 3, 1>>& omega,
                       std::vector<Eigen::Matrix<Scalar, 3, 1>>* alpha) {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  const Scalar nan(std::numeric_limits<double>::quiet_NaN());
  omega.assign(n, Vec::Constant(nan));
  for (std::size_t f = 2; f + 2 < n; ++f)
    omega[f] = pig_angular_velocity<Scalar>(R_of(f - 2), R_of(f), R_of(f + 2), 2 * dt);
  if (!alpha) return;
  alpha->assign(n, Vec::Constant(nan));
  for (std::size_t f = 4; f + 4 < n; ++f)
    (*alpha)[f] = (omega[f + 2] - omega[f - 2]) / Scalar(4 * dt);
}

}  // namespace detail

/// The joint kinetics of a trial: [side][output][frame], outputs kAnkleForce .. kHipPower (the
/// ground reaction entries stay empty here), NaN where undefined (the first and last
/// kPigKineticsMargin frames, and any frame whose kinematics within the margin are missing).
template <typename Scalar>
struct PigJointKineticsT {
  std::array<std::array<std::vector<Eigen::Matrix<Scalar, 3, 1>>, kPigKineticCount>, 2> values;
  /// Per side and frame, the force (N) and the moment about the hip joint centre (N.mm) of the
  /// pelvis on the femur, in the lab: what the trunk's inverse dynamics (the waist) takes from
  /// the legs. NaN where the joint kinetics are.
  std::array<std::vector<Eigen::Matrix<Scalar, 3, 1>>, 2> hip_force_lab, hip_moment_lab;
};
/// Double-precision PigJointKineticsT.
using PigJointKinetics = PigJointKineticsT<double>;

/// What pig_inverse_dynamics() works in, per segment and frame (centres of mass, lengths,
/// angular velocities and accelerations): reused from call to call, so a second trial of the
/// same length allocates nothing.
template <typename Scalar>
struct PigKineticsWorkspaceT {
  std::vector<Eigen::Matrix<Scalar, 3, 1>> com[3], omega[4], alpha[3];
  std::vector<Scalar> length[3];
};
/// Double-precision PigKineticsWorkspaceT.
using PigKineticsWorkspace = PigKineticsWorkspaceT<double>;

/// Newton-Euler from the foot up, as Plug-in-Gait computes it (docs/kinetics.md), on any
/// Scalar the kinematics kernel takes (double, float, ceres::Jet), allocation-free per frame:
/// - segments foot (ankle joint centre, corrected foot frame, length settings.foot_length_mm),
///   shank (knee to ankle joint centre, tibia frame), thigh (hip to knee, femur frame), with
///   kPig*Parameters (mass, centre of mass, radius of gyration; inertia diag(m(kL)^2,
///   m(kL)^2, 0) in the segment frame);
/// - centre-of-mass accelerations by the 5-point second derivative, angular velocities by
///   detail::pig_angular_velocity() over +-2 frames, angular accelerations by central
///   differences of those over +-2 frames; no filtering;
/// - the foot carries loads[side][frame] when applied, nothing else but gravity;
/// - each joint's force and moment (proximal segment on distal) in the distal segment's frame,
///   as Vicon's X, Y, Z (detail::pig_output_axes()), divided by body mass;
/// - power (0, 0, M . (omega_distal - omega_proximal)) / body mass, W/kg.
/// `frames` are pig_compute_frame()'s results, one per frame; results go to `out`, whose
/// storage (and the workspace's) is reused. Throws InvalidArgument for a non-positive rate or
/// body mass, a foot length that is not positive, or loads of the wrong length.
template <typename Scalar>
void pig_inverse_dynamics(const std::vector<PigDataT<Scalar>>& frames,
                          const std::array<std::vector<FootLoadT<Scalar>>, 2>& loads,
                          const PigKineticsSettings& s, PigJointKineticsT<Scalar>& out,
                          PigKineticsWorkspaceT<Scalar>& ws) {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  using Mat = Eigen::Matrix<Scalar, 3, 3>;
  const std::size_t n = frames.size();
  if (!(s.rate_hz > 0) || !std::isfinite(s.rate_hz))
    throw InvalidArgument(
        detail::concat("kinetics: expected a positive frame rate, got ", s.rate_hz));
  if (!(s.body_mass_kg > 0 && s.body_mass_kg <= 1000))
    throw InvalidArgument(
        detail::concat("kinetics: expected a body mass in (0, 1000] kg, got ", s.body_mass_kg));
  for (int k = 0; k < 2; ++k) {
    if (!(s.foot_length_mm[k] > 0) || !std::isfinite(s.foot_length_mm[k]))
      throw InvalidArgument(detail::concat("kinetics: expected a positive ",
                                           side_name(k == 0 ? Side::Left : Side::Right),
                                           " foot length (mm), got ", s.foot_length_mm[k]));
    if (loads[k].size() != n)
      throw InvalidArgument(
          detail::concat("kinetics: expected ", n, " foot loads per side, got ", loads[k].size()));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto& side : out.values)
    for (int q = kAnkleForce; q < kPigKineticCount; ++q)
      side[q].assign(n, Vec::Constant(Scalar(nan)));
  for (int k = 0; k < 2; ++k) {
    out.hip_force_lab[k].assign(n, Vec::Constant(Scalar(nan)));
    out.hip_moment_lab[k].assign(n, Vec::Constant(Scalar(nan)));
  }
  const int m = kPigKineticsMargin;
  if (n < static_cast<std::size_t>(2 * m + 1)) return;

  const double dt = 1.0 / s.rate_hz;
  const double M = s.body_mass_kg;
  const Vec g_up = (s.up.normalized() * (s.gravity * 1000.0)).cast<Scalar>();  // mm/s^2
  constexpr int kFoot = 0, kShank = 1, kThigh = 2;
  const PigSegmentParameters params[3] = {kPigFootParameters, kPigShankParameters,
                                          kPigThighParameters};
  auto& com = ws.com;
  auto& omega = ws.omega;
  auto& alpha = ws.alpha;
  auto& length = ws.length;
  for (int side = 0; side < 2; ++side) {
    const Side sd = side == 0 ? Side::Left : Side::Right;
    for (int k = 0; k < 3; ++k) {
      com[k].assign(n, Vec::Constant(Scalar(nan)));
      alpha[k].assign(n, Vec::Constant(Scalar(nan)));
      length[k].assign(n, Scalar(nan));
    }
    for (auto& w : omega) w.assign(n, Vec::Constant(Scalar(nan)));
    auto R_of = [&](int seg, std::size_t f) -> const Mat& {
      const PigDataT<Scalar>& d = frames[f];
      return seg == kFoot    ? d.foot[side].R_lab_seg
             : seg == kShank ? d.tibia[side].R_lab_seg
             : seg == kThigh ? d.femur[side].R_lab_seg
                             : d.pelvis.R_lab_seg;
    };
    for (std::size_t f = 0; f < n; ++f) {
      const PigDataT<Scalar>& d = frames[f];
      const Vec& hjc = d.centres[kLHJC + side];
      const Vec& kjc = d.centres[kLKJC + side];
      const Vec& ajc = d.centres[kLAJC + side];
      const Scalar lf(s.foot_length_mm[side]);
      com[kFoot][f] = ajc - Scalar(params[kFoot].com_fraction) * lf * d.foot[side].R_lab_seg.col(2);
      length[kFoot][f] = lf;
      com[kShank][f] = kjc + Scalar(params[kShank].com_fraction) * (ajc - kjc);
      length[kShank][f] = (ajc - kjc).norm();
      com[kThigh][f] = hjc + Scalar(params[kThigh].com_fraction) * (kjc - hjc);
      length[kThigh][f] = (kjc - hjc).norm();
    }
    for (int seg = 0; seg < 4; ++seg)  // the pelvis (3): its angular velocity only
      detail::pig_segment_rates<Scalar>(
          n, [&](std::size_t f) -> const Mat& { return R_of(seg, f); }, dt, omega[seg],
          seg < 3 ? &alpha[seg] : nullptr);

    for (std::size_t f = static_cast<std::size_t>(m); f + static_cast<std::size_t>(m) < n; ++f) {
      const PigDataT<Scalar>& d = frames[f];
      const Vec joint[3] = {d.centres[kLAJC + side], d.centres[kLKJC + side],
                            d.centres[kLHJC + side]};
      detail::WrenchT<Scalar> distal{Vec::Zero(), Vec::Zero(), Vec::Zero()};  // from below
      bool ok = true;
      Vec F_joint[3], M_joint[3];
      for (int seg = 0; seg < 3 && ok; ++seg) {
        const Vec& c = com[seg][f];
        const Scalar mass(params[seg].mass_fraction * M);
        const Scalar kL = Scalar(params[seg].gyration_fraction) * length[seg][f];
        const Mat& R = R_of(seg, f);
        Mat I_local = Mat::Zero();  // kg mm^2
        I_local(0, 0) = I_local(1, 1) = mass * kL * kL;
        int count = 0;
        if (seg > 0) {
          count = 1;
        } else if (loads[side][f].applied) {  // the plates' load on the foot
          const FootLoadT<Scalar>& L = loads[side][f];
          distal = {Vec(-L.force), Vec(-L.moment), L.point};
          count = 1;
        }
        const detail::WrenchT<Scalar> w = detail::pig_newton_euler<Scalar>(
            mass, c, detail::pig_acceleration(com[seg], f, dt), Mat(R * I_local * R.transpose()),
            omega[seg][f], alpha[seg][f], g_up, &distal, count, joint[seg]);
        ok = w.force.allFinite() && w.moment.allFinite();
        F_joint[seg] = w.force;
        M_joint[seg] = w.moment;
        distal = w;  // the segment above exerts this on this one: the next step's distal load
      }
      if (!ok) continue;
      out.hip_force_lab[side][f] = F_joint[2];
      out.hip_moment_lab[side][f] = M_joint[2];
      const Mat* R_distal[3] = {&R_of(kFoot, f), &R_of(kShank, f), &R_of(kThigh, f)};
      for (int j = 0; j < 3; ++j) {
        out.values[side][kAnkleForce + j][f] =
            detail::pig_report<Scalar>(*R_distal[j], F_joint[j], kAnkleForce + j, sd, 1.0 / M);
        out.values[side][kAnkleMoment + j][f] =
            detail::pig_report<Scalar>(*R_distal[j], M_joint[j], kAnkleMoment + j, sd, 1.0 / M);
        // The distal segment's angular velocity relative to the proximal one's (shank, thigh,
        // pelvis above foot, shank, thigh).
        const Vec rel = omega[j][f] - omega[j + 1][f];
        out.values[side][kAnklePower + j][f] =
            Vec(Scalar(0), Scalar(0), M_joint[j].dot(rel) * Scalar(1e-3 / M));
      }
    }
  }
}

/// pig_inverse_dynamics() into a new result (allocates its workspace and output).
template <typename Scalar>
PigJointKineticsT<Scalar> pig_inverse_dynamics(
    const std::vector<PigDataT<Scalar>>& frames,
    const std::array<std::vector<FootLoadT<Scalar>>, 2>& loads, const PigKineticsSettings& s) {
  PigJointKineticsT<Scalar> out;
  PigKineticsWorkspaceT<Scalar> ws;
  pig_inverse_dynamics(frames, loads, s, out, ws);
  return out;
}

// ---- the upper body and the trunk ---------------------------------------------------------

/// The upper body's kinetic outputs, in the order gaitkin writes them (left before right for
/// each), after the lower body's.
enum PigUpperKinetic : int {
  kWristForce,
  kElbowForce,
  kShoulderForce,
  kNeckForce,
  kWaistForce,
  kWristMoment,
  kElbowMoment,
  kShoulderMoment,
  kNeckMoment,
  kWaistMoment,
  kWristPower,
  kElbowPower,
  kShoulderPower,
  kNeckPower,
  kWaistPower,
  kPigUpperKineticCount
};

/// Vicon's names of the upper body's kinetic outputs, without the side letter.
inline constexpr const char* kPigUpperKineticNames[kPigUpperKineticCount] = {
    "WristForce",  "ElbowForce",  "ShoulderForce",  "NeckForce",  "WaistForce",
    "WristMoment", "ElbowMoment", "ShoulderMoment", "NeckMoment", "WaistMoment",
    "WristPower",  "ElbowPower",  "ShoulderPower",  "NeckPower",  "WaistPower"};

/// Their units (Vicon's values).
inline constexpr const char* kPigUpperKineticUnits[kPigUpperKineticCount] = {
    "N/kg",    "N/kg",    "N/kg", "N/kg", "N/kg", "N.mm/kg", "N.mm/kg", "N.mm/kg",
    "N.mm/kg", "N.mm/kg", "W/kg", "W/kg", "W/kg", "W/kg",    "W/kg"};

/// What the upper body's inverse dynamics needs besides the kinematics.
struct PigUpperKineticsSettings {
  double rate_hz = 0.0;                           ///< point frames per second
  double body_mass_kg = 0.0;                      ///< the subject's Bodymass
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< the lab's vertical
  double gravity = kPigGravity;                   ///< m/s^2
  /// The thorax's C7 and L5 points in the thorax frame (mm): PigTrialResult::c7_thorax and
  /// l5_thorax, the trial means pig_run_trial() finds (docs/plugin_gait_method.md section 18).
  Eigen::Vector3d c7_thorax = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d l5_thorax = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

/// The upper body's kinetics of a trial: [side][output][frame], kWristForce .. kWaistPower,
/// NaN where undefined. Neck and waist are one wrench each, written for both sides with each
/// side's signs, as Vicon writes them.
template <typename Scalar>
struct PigUpperKineticsT {
  std::array<std::array<std::vector<Eigen::Matrix<Scalar, 3, 1>>, kPigUpperKineticCount>, 2> values;
};
/// Double-precision PigUpperKineticsT.
using PigUpperKinetics = PigUpperKineticsT<double>;

namespace detail {
/// Vicon's X, Y, Z of the upper body's outputs in the reporting segment's A, L, P (found by a
/// search over the 48 signed permutations per output, every other one at least 15x worse:
/// docs/analysis/segments_com/method.md Q3). The arms report in the distal segment (hand,
/// radius, humerus), the waist in the pelvis, the neck in Vicon's stored thorax (X, -Y, -Z).
inline const OutputAxes& pig_upper_output_axes(int output, Side side) {
  static const OutputAxes kIdentity = {{{0, 1}, {1, 1}, {2, 1}}};
  static const OutputAxes kArmMomentL = {{{1, -1}, {0, -1}, {2, -1}}};
  static const OutputAxes kArmMomentR = {{{1, -1}, {0, 1}, {2, 1}}};
  static const OutputAxes kWaistMomentL = {{{1, 1}, {0, 1}, {2, -1}}};
  static const OutputAxes kWaistMomentR = {{{1, 1}, {0, -1}, {2, 1}}};
  static const OutputAxes kNeckForceAxes = {{{0, 1}, {1, -1}, {2, -1}}};
  static const OutputAxes kNeckMomentL = {{{1, -1}, {0, 1}, {2, 1}}};
  static const OutputAxes kNeckMomentR = {{{1, -1}, {0, -1}, {2, -1}}};
  const bool left = side == Side::Left;
  switch (output) {
    case kWristMoment:
    case kElbowMoment:
    case kShoulderMoment:
      return left ? kArmMomentL : kArmMomentR;
    case kWaistMoment:
      return left ? kWaistMomentL : kWaistMomentR;
    case kNeckForce:
      return kNeckForceAxes;
    case kNeckMoment:
      return left ? kNeckMomentL : kNeckMomentR;
    default:
      return kIdentity;
  }
}

template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> pig_upper_report(const Eigen::Matrix<Scalar, 3, 3>& R_lab_segment,
                                             const Eigen::Matrix<Scalar, 3, 1>& v_lab, int output,
                                             Side side, double scale) {
  return pig_report_axes(R_lab_segment, v_lab, pig_upper_output_axes(output, side), scale);
}
}  // namespace detail

/// Newton-Euler of the upper body and the trunk as Plug-in-Gait computes it
/// (docs/plugin_gait_method.md section 19), with the lower body's implementation
/// (detail::pig_newton_euler(), the same derivatives):
/// - each arm top-down from the hand, no external load: hand (wrist joint centre to the hand
///   segment's far end), radius (EJC to WJC), humerus (SJC to EJC), kPig*Parameters, inertia
///   diag(m (k L)^2, m (k L)^2, 0); Wrist, Elbow, Shoulder in the distal segment's frame;
/// - the waist bottom-up: the pelvis (0.142 M, inertia m (0.31 x 0.925 inter-HJC)^2 about every
///   axis) carries both hips' wrenches (PigJointKineticsT::hip_force_lab, from
///   pig_inverse_dynamics()); its joint is L5; Waist = the thorax on the pelvis, in the pelvis
///   frame;
/// - the neck: the thorax (0.355 M, centre of mass 0.63 from C7' to L5', inertia
///   m (0.31 |L5' - C7'|)^2 about its X and Y) carries the waist and both shoulders; its joint is
///   C7'; Neck = the head on the thorax, in Vicon's stored thorax frame. The head's own dynamics
///   do not enter (as in Nexus);
/// - powers (0, 0, M . (omega_a - omega_b)) / body mass: hand - radius, radius - humerus,
///   humerus - thorax, thorax - head, pelvis - thorax.
/// Throws InvalidArgument for a non-positive rate or body mass, inputs of different lengths, or
/// thorax points that are not finite.
template <typename Scalar>
void pig_upper_inverse_dynamics(const std::vector<PigDataT<Scalar>>& lower,
                                const std::vector<PigUpperDataT<Scalar>>& upper,
                                const PigJointKineticsT<Scalar>& legs,
                                const PigUpperKineticsSettings& s, PigUpperKineticsT<Scalar>& out) {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  using Mat = Eigen::Matrix<Scalar, 3, 3>;
  const std::size_t n = lower.size();
  if (!(s.rate_hz > 0) || !std::isfinite(s.rate_hz))
    throw InvalidArgument(
        detail::concat("kinetics: expected a positive frame rate, got ", s.rate_hz));
  if (!(s.body_mass_kg > 0 && s.body_mass_kg <= 1000))
    throw InvalidArgument(
        detail::concat("kinetics: expected a body mass in (0, 1000] kg, got ", s.body_mass_kg));
  if (upper.size() != n || legs.hip_force_lab[0].size() != n || legs.hip_force_lab[1].size() != n)
    throw InvalidArgument(detail::concat("upper-body kinetics: expected ", n,
                                         " frames of upper-body kinematics and hip wrenches, got ",
                                         upper.size(), " and ", legs.hip_force_lab[0].size()));
  if (!s.c7_thorax.allFinite() || !s.l5_thorax.allFinite())
    throw InvalidArgument(
        "upper-body kinetics: the thorax's C7 and L5 points are not known (no frame with the "
        "thorax and pelvis markers)");
  const Scalar nan(std::numeric_limits<double>::quiet_NaN());
  for (auto& side : out.values)
    for (auto& q : side) q.assign(n, Vec::Constant(nan));
  const int margin = kPigKineticsMargin;
  if (n < static_cast<std::size_t>(2 * margin + 1)) return;
  const double dt = 1.0 / s.rate_hz;
  const double M = s.body_mass_kg;
  const Vec g_up = (s.up.normalized() * (s.gravity * 1000.0)).cast<Scalar>();  // mm/s^2

  // Segment kinematics over the trial: 0-2 left hand, radius, humerus; 3-5 right; 6 pelvis;
  // 7 thorax; 8 head (its angular velocity only, for the neck power).
  constexpr int kPelvis = 6, kThorax = 7, kHead = 8, kSegments = 9;
  const auto R_of = [&](int seg, std::size_t f) -> const Mat& {
    const PigUpperDataT<Scalar>& u = upper[f];
    if (seg < 6) {
      const int side = seg / 3, k = seg % 3;
      return k == 0   ? u.hand[side].R_lab_seg
             : k == 1 ? u.radius[side].R_lab_seg
                      : u.humerus[side].R_lab_seg;
    }
    return seg == kPelvis   ? lower[f].pelvis.R_lab_seg
           : seg == kThorax ? u.thorax.R_lab_seg
                            : u.head.R_lab_seg;
  };
  std::array<std::vector<Vec>, kSegments> com, omega, alpha;
  std::array<std::vector<Scalar>, kSegments> length;
  const Vec c7(s.c7_thorax.cast<Scalar>()), l5(s.l5_thorax.cast<Scalar>());
  const Scalar thorax_length = (l5 - c7).norm();
  const Vec thorax_com = c7 + Scalar(kPigThoraxParameters.com_fraction) * (l5 - c7);
  const PigSegmentParameters arm[3] = {kPigHandParameters, kPigRadiusParameters,
                                       kPigHumerusParameters};
  for (int seg = 0; seg < kSegments; ++seg) {
    com[seg].assign(n, Vec::Constant(nan));
    length[seg].assign(n, nan);
  }
  std::vector<Vec> l5_lab(n, Vec::Constant(nan)), c7_lab(n, Vec::Constant(nan));
  for (std::size_t f = 0; f < n; ++f) {
    const PigUpperDataT<Scalar>& u = upper[f];
    for (int side = 0; side < 2; ++side) {
      const Vec& sjc = u.centres[kLSJC + side];
      const Vec& ejc = u.centres[kLEJC + side];
      const Vec& wjc = u.centres[kLWJC + side];
      const Vec hno =
          wjc - Scalar(2) * (wjc - u.centres[kLHND + side]).norm() * u.hand[side].R_lab_seg.col(2);
      const Vec ends[4] = {hno, wjc, ejc, sjc};  // hand far end .. shoulder
      for (int k = 0; k < 3; ++k) {
        // From the proximal end (the joint nearer the trunk) towards the distal one.
        const Vec& proximal = ends[k + 1];
        const Vec& distal = ends[k];
        com[3 * side + k][f] = proximal + Scalar(arm[k].com_fraction) * (distal - proximal);
        length[3 * side + k][f] = (distal - proximal).norm();
      }
    }
    const Vec& lhjc = lower[f].centres[kLHJC];
    const Vec& rhjc = lower[f].centres[kRHJC];
    const Vec mid = (lhjc + rhjc) / Scalar(2);
    const Scalar ihjc = (lhjc - rhjc).norm();
    l5_lab[f] = mid + Scalar(0.925) * ihjc * lower[f].pelvis.R_lab_seg.col(2);
    com[kPelvis][f] = l5_lab[f] + Scalar(kPigPelvisParameters.com_fraction) * (mid - l5_lab[f]);
    length[kPelvis][f] = Scalar(0.925) * ihjc;
    com[kThorax][f] = u.thorax.to_lab(thorax_com);
    c7_lab[f] = u.thorax.to_lab(c7);
    length[kThorax][f] = thorax_length;
  }
  for (int seg = 0; seg < kSegments; ++seg)
    detail::pig_segment_rates<Scalar>(
        n, [&](std::size_t f) -> const Mat& { return R_of(seg, f); }, dt, omega[seg],
        seg == kHead ? nullptr : &alpha[seg]);

  const auto inertia = [&](int seg, std::size_t f, const PigSegmentParameters& p,
                           bool isotropic) -> Mat {
    const Scalar mass(p.mass_fraction * M);
    const Scalar kL = Scalar(p.gyration_fraction) * length[seg][f];
    Mat I_local = Mat::Zero();
    I_local(0, 0) = I_local(1, 1) = mass * kL * kL;
    if (isotropic) I_local(2, 2) = I_local(0, 0);
    const Mat& R = R_of(seg, f);
    return R * I_local * R.transpose();
  };
  const auto step = [&](int seg, std::size_t f, const PigSegmentParameters& p, bool isotropic,
                        const detail::WrenchT<Scalar>* distal, int count, const Vec& joint) {
    return detail::pig_newton_euler<Scalar>(
        Scalar(p.mass_fraction * M), com[seg][f], detail::pig_acceleration(com[seg], f, dt),
        inertia(seg, f, p, isotropic), omega[seg][f], alpha[seg][f], g_up, distal, count, joint);
  };
  const auto power = [&](const Vec& moment, const Vec& w_a, const Vec& w_b) {
    return Vec(Scalar(0), Scalar(0), moment.dot(w_a - w_b) * Scalar(1e-3 / M));
  };
  for (std::size_t f = static_cast<std::size_t>(margin); f + static_cast<std::size_t>(margin) < n;
       ++f) {
    const PigUpperDataT<Scalar>& u = upper[f];
    detail::WrenchT<Scalar> shoulder[2];
    for (int side = 0; side < 2; ++side) {
      const Side sd = side == 0 ? Side::Left : Side::Right;
      const Vec joints[3] = {u.centres[kLWJC + side], u.centres[kLEJC + side],
                             u.centres[kLSJC + side]};
      detail::WrenchT<Scalar> w{Vec::Zero(), Vec::Zero(), Vec::Zero()};
      for (int k = 0; k < 3; ++k) {
        const int seg = 3 * side + k;
        w = step(seg, f, arm[k], false, &w, k == 0 ? 0 : 1, joints[k]);
        const Mat& R = R_of(seg, f);
        out.values[side][kWristForce + k][f] =
            detail::pig_upper_report<Scalar>(R, w.force, kWristForce + k, sd, 1.0 / M);
        out.values[side][kWristMoment + k][f] =
            detail::pig_upper_report<Scalar>(R, w.moment, kWristMoment + k, sd, 1.0 / M);
        const Vec& w_prox = k < 2 ? omega[seg + 1][f] : omega[kThorax][f];
        out.values[side][kWristPower + k][f] = power(w.moment, omega[seg][f], w_prox);
      }
      shoulder[side] = w;
    }
    // The waist: the pelvis carries both hips (the pelvis on each femur).
    const detail::WrenchT<Scalar> hips[2] = {
        {legs.hip_force_lab[0][f], legs.hip_moment_lab[0][f], lower[f].centres[kLHJC]},
        {legs.hip_force_lab[1][f], legs.hip_moment_lab[1][f], lower[f].centres[kRHJC]}};
    const detail::WrenchT<Scalar> waist =
        step(kPelvis, f, kPigPelvisParameters, true, hips, 2, l5_lab[f]);
    // The neck: the thorax carries the waist and both shoulders.
    const detail::WrenchT<Scalar> loads[3] = {waist, shoulder[0], shoulder[1]};
    const detail::WrenchT<Scalar> neck =
        step(kThorax, f, kPigThoraxParameters, false, loads, 3, c7_lab[f]);
    Mat trx;  // Vicon's stored thorax: X, -Y, -Z
    trx.col(0) = u.thorax.R_lab_seg.col(0);
    trx.col(1) = -u.thorax.R_lab_seg.col(1);
    trx.col(2) = -u.thorax.R_lab_seg.col(2);
    const Mat& R_pel = lower[f].pelvis.R_lab_seg;
    for (int side = 0; side < 2; ++side) {
      const Side sd = side == 0 ? Side::Left : Side::Right;
      out.values[side][kWaistForce][f] =
          detail::pig_upper_report<Scalar>(R_pel, waist.force, kWaistForce, sd, 1.0 / M);
      out.values[side][kWaistMoment][f] =
          detail::pig_upper_report<Scalar>(R_pel, waist.moment, kWaistMoment, sd, 1.0 / M);
      out.values[side][kWaistPower][f] = power(waist.moment, omega[kPelvis][f], omega[kThorax][f]);
      out.values[side][kNeckForce][f] =
          detail::pig_upper_report<Scalar>(trx, neck.force, kNeckForce, sd, 1.0 / M);
      out.values[side][kNeckMoment][f] =
          detail::pig_upper_report<Scalar>(trx, neck.moment, kNeckMoment, sd, 1.0 / M);
      out.values[side][kNeckPower][f] = power(neck.moment, omega[kThorax][f], omega[kHead][f]);
    }
  }
}

/// Which frames of a contact put its plate's wrench on the foot.
enum class GrfWindow {
  /// As Vicon Nexus 2.6 does: the frames around the contact's peak in which the foot's ankle
  /// joint centre is over the plate (inside its outline, less than 300 mm above it:
  /// PlateContact::window_first/last), so the plate's unloaded reading (about 10 N on
  /// Movement_trial) loads the foot in the frames before the strike too. Reproduces both
  /// windows of Movement_trial and the three of gait-pig-nz (docs/kinetics.md).
  Nexus,
  /// The contact only: the frames whose normal force exceeds the threshold.
  Contact,
};

/// Options of pig_run_kinetics().
struct PigKineticsOptions {
  PigTrialOptions trial;         ///< prefix, vertical, progression: as for pig_run_trial()
  PlateContactOptions contacts;  ///< threshold and feet (its prefix is set from `trial`)
  GrfWindow window = GrfWindow::Nexus;
  /// Body mass (kg); NaN: the subject's Bodymass measurement.
  double body_mass_kg = std::numeric_limits<double>::quiet_NaN();
  /// Foot length per side (mm, [Left, Right]); NaN: pig_foot_length() of the trial.
  std::array<double, 2> foot_length_mm = {std::numeric_limits<double>::quiet_NaN(),
                                          std::numeric_limits<double>::quiet_NaN()};
};

/// What pig_run_kinetics() returns.
struct PigKineticsResult {
  /// Columns frame, time, then for each of kPigKineticNames, L then R, `_X,_Y,_Z`: units
  /// kPigKineticUnits; NaN where undefined (ground reaction outside the foot's contacts, joint
  /// kinetics in the first and last kPigKineticsMargin frames); with full-body kinematics then
  /// the same for kPigUpperKineticNames (pig_kinetic_column_names(true)).
  Table table;
  std::vector<PlateContact> contacts;  ///< every contact found, used or not
  PigProgression progression;
  double body_mass_kg = 0.0;
  std::array<double, 2> foot_length_mm = {0.0, 0.0};
};

/// The column names of PigKineticsResult::table: frame, time, the lower body's outputs, and
/// with `upper` the upper body's after them (kPigUpperKineticNames), each L then R, `_X,_Y,_Z`.
inline std::vector<std::string> pig_kinetic_column_names(bool upper = false) {
  std::vector<std::string> names = {"frame", "time"};
  static const char* const kAxes[3] = {"_X", "_Y", "_Z"};
  for (const char* q : kPigKineticNames)
    for (const char* side : {"L", "R"})
      for (const char* x : kAxes) names.push_back(std::string(side) + q + x);
  if (upper)
    for (const char* q : kPigUpperKineticNames)
      for (const char* side : {"L", "R"})
        for (const char* x : kAxes) names.push_back(std::string(side) + q + x);
  return names;
}

/// The loads the plates put on each foot, frame by frame (`loads[side]` resized to the frame
/// count, storage reused): every valid contact's plate wrench over its window (`window`: Nexus's
/// ankle-over-plate frames or the contact's own), about the plate's surface centre; two plates
/// under one foot in a frame are summed, the second's moment carried to the first's centre.
inline void pig_foot_loads(const TrialPlates& tp, const std::vector<PlateContact>& contacts,
                           GrfWindow window, std::size_t frames,
                           std::array<std::vector<FootLoad>, 2>& loads) {
  for (auto& l : loads) l.assign(frames, FootLoad{});
  for (const PlateContact& c : contacts) {
    if (!c.valid || !c.side) continue;
    const auto side = static_cast<std::size_t>(*c.side);
    const auto p = static_cast<std::size_t>(c.plate - 1);
    const ForcePlate& plate = tp.plates[p];
    const bool nexus = window == GrfWindow::Nexus;
    const std::size_t first = nexus ? c.window_first : c.first;
    const std::size_t last = std::min(nexus ? c.window_last : c.last, frames - 1);
    for (std::size_t f = first; f <= last; ++f) {
      const PlateWrench& w = tp.per_frame[p][f];
      if (!w.force.allFinite() || !w.moment.allFinite()) continue;
      FootLoad& L = loads[side][f];
      if (!L.applied) {
        L = {true, w.force, w.moment, plate.centre_lab};
      } else {
        L.force += w.force;
        L.moment += w.moment + (plate.centre_lab - L.point).cross(w.force);
      }
    }
  }
}

/// Plug-in-Gait's lower-body kinetics of a trial: the kinematics (pig_compute_frame() per
/// frame), the force plates' contacts and their feet (plate_contacts()), the ground reaction
/// outputs of each foot from the valid contacts it made, and the inverse dynamics
/// (pig_inverse_dynamics()). Ground reaction per side and frame:
/// - GroundReactionForce = the sum of the foot's plates' forces / body mass (N/kg);
/// - GroundReactionMoment = their moment about the first plate's surface centre / body mass
///   (N.mm/kg);
/// - NormalisedGRF = 100 / g (GRF . X_p, s GRF . Y_p, GRF . up) in % body weight, with X_p,
///   Y_p the progression frame's axes and s = -1 left, +1 right (Vicon's Y is positive when the
///   ground pushes the foot medially).
/// `kinematics`: pig_run_trial()'s result for the same trial and model with keep_frames, used
/// instead of computing the frames again; when it holds the upper body (PigBody::Full), the
/// upper body's and the trunk's kinetics follow (pig_upper_inverse_dynamics()). Throws
/// InvalidArgument when the trial has no usable plate, no body mass is known, the analog data do
/// not fit the frames, or `kinematics` holds another number of frames.
inline PigKineticsResult pig_run_kinetics(const PigModel& model, const Trial& trial,
                                          const std::vector<ForcePlate>& plates,
                                          const PigKineticsOptions& options = {},
                                          const PigTrialResult* kinematics = nullptr) {
  trial.validate();
  bool any = false;
  for (const ForcePlate& p : plates) any = any || p.usable();
  if (!any)
    throw InvalidArgument(plates.empty() ? "kinetics need force plates; the trial has none"
                                         : "kinetics need force plates; none of the trial's "
                                           "plates can be used");
  PigKineticsResult result;
  result.body_mass_kg = options.body_mass_kg;
  if (std::isnan(result.body_mass_kg)) {
    const std::optional<double> m = model.measurements().get(measurement::kBodymass);
    if (!m)
      throw InvalidArgument(
          "kinetics need the subject's body mass (Bodymass), which the "
          "subject file does not give");
    result.body_mass_kg = *m;
  }
  const PigMarkerIndex ix =
      pig_find_markers(trial, options.trial.subject_prefix, options.trial.foot);
  const std::size_t n = trial.frame_count();
  std::vector<PigData> computed;
  const std::vector<PigData>* frames_in = nullptr;
  if (kinematics) {
    if (kinematics->frames.size() != n)
      throw InvalidArgument(detail::concat(
          "pig_run_kinetics: expected the kinematics of the trial's ", n,
          " frames (pig_run_trial() with keep_frames), got ", kinematics->frames.size()));
    result.progression = kinematics->progression;
    frames_in = &kinematics->frames;
  } else {
    result.progression = pig_trial_progression(trial, ix, options.trial);
    computed.resize(n);
    PigMarkers mk;
    for (std::size_t f = 0; f < n; ++f) {
      pig_read_markers(trial, ix, f, mk);
      pig_compute_frame(model, computed[f], mk, result.progression.R_lab_progression,
                        options.trial.foot);
    }
    frames_in = &computed;
  }
  const std::vector<PigData>& frames = *frames_in;
  const Eigen::Vector3d up = result.progression.vertical.up.vector();
  result.foot_length_mm = options.foot_length_mm;
  for (int k = 0; k < 2; ++k) {
    if (!std::isnan(result.foot_length_mm[k])) continue;
    const Side side = k == 0 ? Side::Left : Side::Right;
    result.foot_length_mm[k] =
        pig_foot_length(trial, ix, side, model.measurements().marker_diameter());
    if (std::isnan(result.foot_length_mm[k]))
      throw InvalidArgument(detail::concat("kinetics need the ", side_name(side),
                                           " foot length: no frame has both the ",
                                           side == Side::Left ? "LHEE" : "RHEE", " and ",
                                           side == Side::Left ? "LTOE" : "RTOE", " markers"));
  }

  const TrialPlates tp = trial_plate_wrenches(trial, plates);
  PlateContactOptions co = options.contacts;
  if (co.prefix.empty()) co.prefix = options.trial.subject_prefix;
  AnkleTracks ajc;
  for (int k = 0; k < 2; ++k) {
    ajc[static_cast<std::size_t>(k)].resize(n);
    for (std::size_t f = 0; f < n; ++f)
      ajc[static_cast<std::size_t>(k)][f] = frames[f].centres[kLAJC + k];
  }
  result.contacts = plate_contacts(trial, tp, co, ajc);

  std::array<std::vector<FootLoad>, 2> loads;
  pig_foot_loads(tp, result.contacts, options.window, n, loads);

  PigKineticsSettings st;
  st.rate_hz = trial.rate;
  st.body_mass_kg = result.body_mass_kg;
  st.foot_length_mm = result.foot_length_mm;
  st.up = up;
  const PigJointKinetics jk = pig_inverse_dynamics(frames, loads, st);
  const bool upper = kinematics && !kinematics->upper_frames.empty();
  PigUpperKinetics uk;
  if (upper) {
    if (kinematics->upper_frames.size() != n)
      throw InvalidArgument(detail::concat("pig_run_kinetics: expected the upper body's ", n,
                                           " frames, got ", kinematics->upper_frames.size()));
    PigUpperKineticsSettings us;
    us.rate_hz = trial.rate;
    us.body_mass_kg = result.body_mass_kg;
    us.up = up;
    us.c7_thorax = kinematics->c7_thorax;
    us.l5_thorax = kinematics->l5_thorax;
    pig_upper_inverse_dynamics(frames, kinematics->upper_frames, jk, us, uk);
  }

  const std::vector<std::string> names = pig_kinetic_column_names(upper);
  result.table.names = names;
  result.table.columns.assign(names.size(),
                              std::vector<double>(n, std::numeric_limits<double>::quiet_NaN()));
  std::vector<std::vector<double>>& col = result.table.columns;
  const Eigen::Vector3d X_p = result.progression.R_lab_progression.col(0);
  const Eigen::Vector3d Y_p = result.progression.R_lab_progression.col(1);
  const double M = result.body_mass_kg;
  for (std::size_t f = 0; f < n; ++f) {
    col[0][f] = trial.frame_number(f);
    col[1][f] = trial.time_since_first_frame(f);
    for (int side = 0; side < 2; ++side) {
      auto put = [&](int q, const Eigen::Vector3d& v) {
        for (int x = 0; x < 3; ++x)
          col[2 + 6 * static_cast<std::size_t>(q) + 3 * side + x][f] = v[x];
      };
      const FootLoad& L = loads[side][f];
      if (L.applied) {
        const Eigen::Vector3d grf = L.force / M;
        const double s = side == 0 ? -1.0 : 1.0;
        put(kGroundReactionForce, grf);
        put(kNormalisedGRF,
            100.0 / kPigGravity * Eigen::Vector3d(grf.dot(X_p), s * grf.dot(Y_p), grf.dot(up)));
        put(kGroundReactionMoment, L.moment / M);
      }
      for (int q = kAnkleForce; q < kPigKineticCount; ++q) put(q, jk.values[side][q][f]);
      if (upper)
        for (int q = 0; q < kPigUpperKineticCount; ++q)
          put(kPigKineticCount + q, uk.values[side][q][f]);
    }
  }
  return result;
}

}  // namespace gaitkin
