/// @file pig/segments.hpp
/// Plug-in-Gait's segment ("bone") outputs as Vicon Nexus 2.6 writes them: per segment an
/// origin, three axes (anterior A, lateral L, proximal P) and a size, stored in a C3D as the
/// points xxxO, xxxA, xxxL, xxxP (O + size times each axis) and in the CSV export as the
/// helical vector RX RY RZ (deg), the origin TX TY TZ and the size SX SY SZ (mm); and the
/// whole-body centre of mass from them. The trial constants they need (the foot length, the head
/// size, the thorax's C7 and L5 points) are pig/trial_runner.hpp's. The rules are
/// docs/plugin_gait_method.md sections 17 and 18 (evidence: docs/analysis/segments_com/,
/// docs/analysis/kinetics/foot_length.md, docs/analysis/head_size/).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "gaitkin/pig/lower_body.hpp"
#include "gaitkin/pig/segment_parameters.hpp"
#include "gaitkin/pig/upper_body.hpp"
#include "gaitkin/segment_frame.hpp"

namespace gaitkin {

/// The segments, indices into PigBones.
enum PigSegment : int {
  kPEL,
  kLFE,
  kRFE,
  kLTI,
  kRTI,
  kLFO,
  kRFO,
  kLTO,
  kRTO,
  kHED,
  kTRX,
  kLCL,
  kRCL,
  kLHU,
  kRHU,
  kLRA,
  kRRA,
  kLHN,
  kRHN,
  kPigSegmentCount
};

/// Vicon's segment names in PigSegment order: pelvis, femur, tibia, foot, toes, head, thorax,
/// clavicle, humerus, radius, hand.
inline constexpr const char* kPigSegmentNames[kPigSegmentCount] = {
    "PEL", "LFE", "RFE", "LTI", "RTI", "LFO", "RFO", "LTO", "RTO", "HED",
    "TRX", "LCL", "RCL", "LHU", "RHU", "LRA", "RRA", "LHN", "RHN"};

/// The first upper-body segment: kHED ... kRHN need the upper body.
inline constexpr int kPigFirstUpperSegment = kHED;

/// One segment as Vicon outputs it. `axes` holds A, L, P as columns (lab); the points Vicon
/// stores are origin, origin + size * axes.col(0), (1), (2). All NaN when undefined.
template <typename Scalar>
struct PigBoneT {
  Eigen::Matrix<Scalar, 3, 1> origin =
      Eigen::Matrix<Scalar, 3, 1>::Constant(Scalar(std::numeric_limits<double>::quiet_NaN()));
  Eigen::Matrix<Scalar, 3, 3> axes =
      Eigen::Matrix<Scalar, 3, 3>::Constant(Scalar(std::numeric_limits<double>::quiet_NaN()));
  Scalar size = Scalar(std::numeric_limits<double>::quiet_NaN());
  /// The point Vicon stores for axis `k` (0: A, 1: L, 2: P).
  Eigen::Matrix<Scalar, 3, 1> point(int k) const { return origin + size * axes.col(k); }
};
/// Every segment of one frame.
using PigBones = std::array<PigBoneT<double>, kPigSegmentCount>;

/// The lower body's segments (section 17.1) from one frame of pig_compute_frame(): PEL (origin
/// the hip-centre midpoint, size the inter-HJC distance), FE (KJC, |HJC - KJC|), TI (AJC,
/// |KJC - AJC| - KneeWidth / 5), FO (AJC + (L_f / 169)(-11 A + 11 s L - 120 P), size L_f, the
/// foot of the angles: corrected, or HEE-TOE in a static trial) and TO (FOO - (L_f / 3) P,
/// size L_f / 3), each with its model frame's X, Y, Z as A, L, P.
inline void pig_lower_bones(const PigModel& model, const PigData& data,
                            const std::array<double, 2>& foot_length_mm, PigFoot foot_mode,
                            PigBones& bones) {
  const Eigen::Vector3d& lhjc = data.centres[kLHJC];
  const Eigen::Vector3d& rhjc = data.centres[kRHJC];
  PigBoneT<double>& pel = bones[kPEL];
  pel.origin = (lhjc + rhjc) / 2.0;
  pel.axes = data.pelvis.R_lab_seg;
  pel.size = (lhjc - rhjc).norm();
  for (int i = 0; i < 2; ++i) {
    const Side side = i == 0 ? Side::Left : Side::Right;
    const double s = side_sign(side);
    const Eigen::Vector3d& hjc = data.centres[kLHJC + i];
    const Eigen::Vector3d& kjc = data.centres[kLKJC + i];
    const Eigen::Vector3d& ajc = data.centres[kLAJC + i];
    PigBoneT<double>& fe = bones[kLFE + i];
    fe.origin = kjc;
    fe.axes = data.femur[i].R_lab_seg;
    fe.size = (hjc - kjc).norm();
    PigBoneT<double>& ti = bones[kLTI + i];
    ti.origin = ajc;
    ti.axes = data.tibia[i].R_lab_seg;
    ti.size = (kjc - ajc).norm() - model.side(side).knee_width / 5.0;
    const double lf = foot_length_mm[static_cast<std::size_t>(i)];
    const Eigen::Matrix3d& R =
        foot_mode == PigFoot::Static ? data.foot_static[i].R_lab_seg : data.foot[i].R_lab_seg;
    PigBoneT<double>& fo = bones[kLFO + i];
    fo.axes = R;
    fo.origin = ajc + (lf / 169.0) * (-11.0 * R.col(0) + 11.0 * s * R.col(1) - 120.0 * R.col(2));
    fo.size = lf;
    PigBoneT<double>& to = bones[kLTO + i];
    to.axes = R;
    to.origin = fo.origin - (lf / 3.0) * R.col(2);
    to.size = lf / 3.0;
  }
}

/// The upper body's segments (section 17.2) from one frame of pig_compute_upper_frame(): HED
/// (origin front-head midpoint + s (-0.84 X - 0.3 Z), size the head size s), TRX (the thorax
/// origin, axes X, -Y, -Z: Vicon stores the thorax turned 180 deg about X; size the mean
/// thorax-origin to SJC distance), CL (SJC, |thorax origin - SJC|), HU (EJC, |SJC - EJC|), RA
/// (WJC, 0.93 |EJC - WJC|) and HN (WJC - l Z with l = 2 |WJC - hand centre|, size l).
inline void pig_upper_bones(const PigUpperData& up, double head_size_mm, PigBones& bones) {
  PigBoneT<double>& hed = bones[kHED];
  hed.axes = up.head.R_lab_seg;
  hed.origin =
      up.head.p_lab_origin + head_size_mm * (-0.84 * hed.axes.col(0) - 0.3 * hed.axes.col(2));
  hed.size = head_size_mm;
  const Eigen::Vector3d& to = up.thorax.p_lab_origin;
  PigBoneT<double>& trx = bones[kTRX];
  trx.origin = to;
  trx.axes.col(0) = up.thorax.R_lab_seg.col(0);
  trx.axes.col(1) = -up.thorax.R_lab_seg.col(1);
  trx.axes.col(2) = -up.thorax.R_lab_seg.col(2);
  trx.size = ((to - up.centres[kLSJC]).norm() + (to - up.centres[kRSJC]).norm()) / 2.0;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d& sjc = up.centres[kLSJC + i];
    const Eigen::Vector3d& ejc = up.centres[kLEJC + i];
    const Eigen::Vector3d& wjc = up.centres[kLWJC + i];
    const Eigen::Vector3d& hnd = up.centres[kLHND + i];
    PigBoneT<double>& cl = bones[kLCL + i];
    cl.origin = sjc;
    cl.axes = up.clavicle[i].R_lab_seg;
    cl.size = (to - sjc).norm();
    PigBoneT<double>& hu = bones[kLHU + i];
    hu.origin = ejc;
    hu.axes = up.humerus[i].R_lab_seg;
    hu.size = (sjc - ejc).norm();
    PigBoneT<double>& ra = bones[kLRA + i];
    ra.origin = wjc;
    ra.axes = up.radius[i].R_lab_seg;
    ra.size = 0.93 * (ejc - wjc).norm();
    PigBoneT<double>& hn = bones[kLHN + i];
    hn.axes = up.hand[i].R_lab_seg;
    hn.size = 2.0 * (wjc - hnd).norm();
    hn.origin = wjc - hn.size * hn.axes.col(2);
  }
}

/// One frame's share of the whole-body centre of mass (section 18) that needs no trial mean:
/// the fourteen segments other than the thorax, and the thorax's frame and the two points its
/// centre of mass is placed between.
struct PigComParts {
  /// Sum over pelvis, femora, tibiae, feet, head, humeri, radii and hands of mass fraction x
  /// segment centre of mass (mm, lab): the whole-body centre of mass less the thorax's share.
  Eigen::Vector3d without_thorax =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  SegmentFramed thorax;  ///< the thorax frame (pig_thorax_frame())
  Eigen::Vector3d c7_thorax =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< C7, thorax frame
  Eigen::Vector3d l5_thorax =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< L5, thorax frame
};

/// L5 (section 18): the hip-centre midpoint + 0.925 x the inter-HJC distance along the pelvis
/// Z (the pelvis segment's proximal end; pyCGM2 quotes Vicon's pelvis code with the 0.925).
inline Eigen::Vector3d pig_l5(const PigBones& bones) {
  const PigBoneT<double>& pel = bones[kPEL];
  return pel.origin + 0.925 * pel.size * pel.axes.col(2);
}

/// The segment centres of mass and one frame's PigComParts, from the bones of both halves of
/// the body (pig_lower_bones(), pig_upper_bones()), the upper body's data and the C7 marker:
/// femur HJC + 0.433 (KJC - HJC), tibia KJC + 0.433 (AJC - KJC), foot AJC - 0.5 L_f P_FO,
/// pelvis its origin + 0.895 x 0.925 inter-HJC along P, humerus SJC + 0.436 (EJC - SJC), radius
/// EJC + 0.43 (WJC - EJC), hand WJC + 0.3795 (HNO - WJC), head HEDO + 0.52 s A, with the mass
/// fractions of pig/segment_parameters.hpp.
inline PigComParts pig_com_parts(const PigData& lower, const PigUpperData& up,
                                 const PigBones& bones, const Eigen::Vector3d& c7) {
  PigComParts p;
  const auto along = [](const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                        const PigSegmentParameters& q) -> Eigen::Vector3d {
    return q.mass_fraction * (from + q.com_fraction * (to - from));
  };
  const PigBoneT<double>& pel = bones[kPEL];
  Eigen::Vector3d sum = along(pig_l5(bones), pel.origin, kPigPelvisParameters);
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d& hjc = lower.centres[kLHJC + i];
    const Eigen::Vector3d& kjc = lower.centres[kLKJC + i];
    const Eigen::Vector3d& ajc = lower.centres[kLAJC + i];
    sum += along(hjc, kjc, kPigThighParameters) + along(kjc, ajc, kPigShankParameters);
    const PigBoneT<double>& fo = bones[kLFO + i];
    sum += along(ajc, Eigen::Vector3d(ajc - fo.size * fo.axes.col(2)), kPigFootParameters);
    const Eigen::Vector3d& sjc = up.centres[kLSJC + i];
    const Eigen::Vector3d& ejc = up.centres[kLEJC + i];
    const Eigen::Vector3d& wjc = up.centres[kLWJC + i];
    sum += along(sjc, ejc, kPigHumerusParameters) + along(ejc, wjc, kPigRadiusParameters) +
           along(wjc, bones[kLHN + i].origin, kPigHandParameters);
  }
  const PigBoneT<double>& hed = bones[kHED];
  sum += kPigHeadParameters.mass_fraction *
         (hed.origin + kPigHeadParameters.com_fraction * hed.size * hed.axes.col(0));
  p.without_thorax = sum;
  p.thorax.R_lab_seg = up.thorax.R_lab_seg;
  p.thorax.p_lab_origin = up.thorax.p_lab_origin;
  p.c7_thorax = up.thorax.to_segment(c7);
  p.l5_thorax = up.thorax.to_segment(pig_l5(bones));
  return p;
}

/// The whole-body centre of mass (mm, lab) of one frame: PigComParts::without_thorax plus the
/// thorax's share, its centre of mass 0.63 of the way from `c7_thorax` to `l5_thorax` (points in
/// the thorax frame: Nexus places them at trial means, pig_run_trial()).
inline Eigen::Vector3d pig_centre_of_mass(const PigComParts& p, const Eigen::Vector3d& c7_thorax,
                                          const Eigen::Vector3d& l5_thorax) {
  const PigSegmentParameters& t = kPigThoraxParameters;
  return p.without_thorax +
         t.mass_fraction *
             p.thorax.to_lab(Eigen::Vector3d(c7_thorax + t.com_fraction * (l5_thorax - c7_thorax)));
}

/// A rotation as the helical (rotation) vector Vicon's CSV export writes (deg): the unit axis
/// times the angle, from the quaternion of Shepperd's method with its largest component made
/// positive, so the angle runs over [0, 360) (section 17.3: the principal angle misses Vicon by
/// up to 360 deg in 13 of the 19 segments). NaN for a NaN rotation.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> pig_helical_deg(const Eigen::Matrix<Scalar, 3, 3>& R) {
  using std::atan2;
  using std::sqrt;
  const Scalar tr = R(0, 0) + R(1, 1) + R(2, 2);
  Scalar w, x, y, z;
  if (tr >= R(0, 0) && tr >= R(1, 1) && tr >= R(2, 2)) {
    w = sqrt(Scalar(1) + tr) / Scalar(2);
    x = (R(2, 1) - R(1, 2)) / (Scalar(4) * w);
    y = (R(0, 2) - R(2, 0)) / (Scalar(4) * w);
    z = (R(1, 0) - R(0, 1)) / (Scalar(4) * w);
  } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    x = sqrt(Scalar(1) + Scalar(2) * R(0, 0) - tr) / Scalar(2);
    w = (R(2, 1) - R(1, 2)) / (Scalar(4) * x);
    y = (R(0, 1) + R(1, 0)) / (Scalar(4) * x);
    z = (R(0, 2) + R(2, 0)) / (Scalar(4) * x);
  } else if (R(1, 1) >= R(2, 2)) {
    y = sqrt(Scalar(1) + Scalar(2) * R(1, 1) - tr) / Scalar(2);
    w = (R(0, 2) - R(2, 0)) / (Scalar(4) * y);
    x = (R(0, 1) + R(1, 0)) / (Scalar(4) * y);
    z = (R(1, 2) + R(2, 1)) / (Scalar(4) * y);
  } else {
    z = sqrt(Scalar(1) + Scalar(2) * R(2, 2) - tr) / Scalar(2);
    w = (R(1, 0) - R(0, 1)) / (Scalar(4) * z);
    x = (R(0, 2) + R(2, 0)) / (Scalar(4) * z);
    y = (R(1, 2) + R(2, 1)) / (Scalar(4) * z);
  }
  const Eigen::Matrix<Scalar, 3, 1> v(x, y, z);
  const Scalar s = v.norm();
  if (!R.allFinite()) return Eigen::Matrix<Scalar, 3, 1>::Constant(Scalar(NAN));
  if (s == Scalar(0)) return Eigen::Matrix<Scalar, 3, 1>::Zero();
  return v * (rad_to_deg(Scalar(2) * atan2(s, w)) / s);
}

}  // namespace gaitkin
