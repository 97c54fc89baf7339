/// @file pig/upper_body.hpp
/// Upper-body Plug-in-Gait (Vicon Nexus 2.6.1) kinematics, the per-frame kernel beside the
/// lower body's (pig/lower_body.hpp), in the same PigModel: the head, thorax, clavicles,
/// humeri, radii and hands, the shoulder, elbow and wrist joint centres and the hand centres,
/// and the fourteen upper-body angles (pig_compute_upper_frame(), no heap allocation).
///
/// The method is docs/plugin_gait_method.md section 16 (reverse-engineered against Vicon's
/// outputs, evidence in docs/analysis/upper_body/); the angle conventions per side are tabulated
/// in docs/conventions.md. Lengths in mm, angles in degrees at the output.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <limits>

#include "gaitkin/pig/joint_centres.hpp"
#include "gaitkin/pig/lower_body.hpp"
#include "gaitkin/rotation.hpp"
#include "gaitkin/segment_frame.hpp"
#include "gaitkin/side.hpp"

namespace gaitkin {

/// The upper-body Plug-in-Gait markers, indices into a PigUpperMarkers array. RBAK, UPA and
/// FRM are labelling aids that no output uses.
enum PigUpperMarker : int {
  kLFHD,
  kRFHD,
  kLBHD,
  kRBHD,
  kC7,
  kT10,
  kCLAV,
  kSTRN,
  kLSHO,
  kLELB,
  kLWRA,
  kLWRB,
  kLFIN,
  kRSHO,
  kRELB,
  kRWRA,
  kRWRB,
  kRFIN,
  kPigUpperMarkerCount
};

/// Marker labels in PigUpperMarker order.
inline constexpr const char* kPigUpperMarkerNames[kPigUpperMarkerCount] = {
    "LFHD", "RFHD", "LBHD", "RBHD", "C7",   "T10",  "CLAV", "STRN", "LSHO",
    "LELB", "LWRA", "LWRB", "LFIN", "RSHO", "RELB", "RWRA", "RWRB", "RFIN"};

/// An arm marker of one side: SHO, ELB, WRA, WRB, FIN.
enum class PigArmMarker : int { SHO = 0, ELB, WRA, WRB, FIN };

/// Index of a side's arm marker (kLSHO ... kRFIN).
constexpr int pig_marker(Side side, PigArmMarker m) noexcept {
  return (side == Side::Left ? kLSHO : kRSHO) + static_cast<int>(m);
}

/// One frame of upper-body marker positions (mm, lab), NaN where a marker is missing.
template <typename Scalar>
using PigUpperMarkersT = std::array<Eigen::Matrix<Scalar, 3, 1>, kPigUpperMarkerCount>;
/// Double-precision PigUpperMarkersT.
using PigUpperMarkers = PigUpperMarkersT<double>;

/// The fourteen upper-body angles, indices into PigUpperDataT::angles_deg.
enum PigUpperAngle : int {
  kLHeadAngles,
  kRHeadAngles,
  kLThoraxAngles,
  kRThoraxAngles,
  kLNeckAngles,
  kRNeckAngles,
  kLSpineAngles,
  kRSpineAngles,
  kLShoulderAngles,
  kRShoulderAngles,
  kLElbowAngles,
  kRElbowAngles,
  kLWristAngles,
  kRWristAngles,
  kPigUpperAngleCount
};

/// Upper-body angle names in PigUpperAngle order, as Vicon labels them.
inline constexpr const char* kPigUpperAngleNames[kPigUpperAngleCount] = {
    "LHeadAngles",  "RHeadAngles",  "LThoraxAngles", "RThoraxAngles",   "LNeckAngles",
    "RNeckAngles",  "LSpineAngles", "RSpineAngles",  "LShoulderAngles", "RShoulderAngles",
    "LElbowAngles", "RElbowAngles", "LWristAngles",  "RWristAngles"};

/// The upper-body joint centres and hand centres, indices into PigUpperDataT::centres.
enum PigUpperCentre : int {
  kLSJC,
  kRSJC,
  kLEJC,
  kREJC,
  kLWJC,
  kRWJC,
  kLHND,
  kRHND,
  kPigUpperCentreCount
};

/// Centre names in PigUpperCentre order (HND: the hand centre, Vicon's "hand joint centre").
inline constexpr const char* kPigUpperCentreNames[kPigUpperCentreCount] = {
    "LSJC", "RSJC", "LEJC", "REJC", "LWJC", "RWJC", "LHND", "RHND"};

/// Per-frame upper-body results and workspace of pig_compute_upper_frame(): fixed-size, reused
/// frame after frame. Left = index 0, Right = index 1. Every frame's axes are the documented
/// ones of docs/plugin_gait_method.md section 16 (the thorax's X forward, Y left, Z up; Vicon
/// stores the thorax bone rotated 180 deg about X: pig/segments.hpp).
template <typename Scalar>
struct PigUpperDataT {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  SegmentFrame<Scalar> head;    ///< origin: the front-head midpoint (LFHD + RFHD) / 2
  SegmentFrame<Scalar> thorax;  ///< origin CLAV - r X (section 16.4)
  std::array<SegmentFrame<Scalar>, 2> clavicle;     ///< origin SJC
  std::array<SegmentFrame<Scalar>, 2> humerus;      ///< origin EJC
  std::array<SegmentFrame<Scalar>, 2> radius;       ///< origin WJC
  std::array<SegmentFrame<Scalar>, 2> hand;         ///< origin the hand centre HND
  std::array<Vec, kPigUpperCentreCount> centres;    ///< mm, lab
  std::array<Vec, kPigUpperAngleCount> angles_deg;  ///< deg, Vicon's signs
};
/// Double-precision PigUpperDataT.
using PigUpperData = PigUpperDataT<double>;

namespace detail {
/// nrm(a x b), or NaN when a or b is zero, not finite, or parallel to the other.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> unit_cross(const Eigen::Matrix<Scalar, 3, 1>& a,
                                       const Eigen::Matrix<Scalar, 3, 1>& b) {
  using std::sqrt;
  const Eigen::Matrix<Scalar, 3, 1> c = a.cross(b);
  const Scalar n2 = c.squaredNorm();
  const Scalar tol(frame_degeneracy_threshold<Scalar>());
  if (!(n2 > tol * tol * a.squaredNorm() * b.squaredNorm()))
    return Eigen::Matrix<Scalar, 3, 1>::Constant(Scalar(std::numeric_limits<double>::quiet_NaN()));
  return c / sqrt(n2);
}
}  // namespace detail

/// The head frame (section 16.3): X = nrm(front - back head midpoints), Y the part of
/// (left - right midpoints) orthogonal to X, Z = X x Y; then rotated by the head offset about
/// its Y (R Ry(-offset); the sign is unverified, Vicon's reference has offset 0). Origin: the
/// front-head midpoint.
template <typename Scalar>
SegmentFrame<Scalar> pig_head_frame(const PigUpperMarkersT<Scalar>& mk, double head_offset) {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  const Vec front = (mk[kLFHD] + mk[kRFHD]) / Scalar(2);
  const Vec back = (mk[kLBHD] + mk[kRBHD]) / Scalar(2);
  const Vec left = (mk[kLFHD] + mk[kLBHD]) / Scalar(2);
  const Vec right = (mk[kRFHD] + mk[kRBHD]) / Scalar(2);
  SegmentFrame<Scalar> f = make_segment_frame(front, front - back, Axis::X, left - right, Axis::Y);
  if (head_offset != 0.0)
    f.R_lab_seg = f.R_lab_seg * axis_rotation(Axis::Y, -head_offset).template cast<Scalar>();
  return f;
}

/// The thorax frame (section 16.4): Z = nrm((CLAV + C7)/2 - (STRN + T10)/2), X the part of
/// ((CLAV + STRN)/2 - (C7 + T10)/2) orthogonal to Z, Y = Z x X; origin CLAV - r X.
template <typename Scalar>
SegmentFrame<Scalar> pig_thorax_frame(const PigUpperMarkersT<Scalar>& mk, Scalar marker_radius) {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  const Vec upper = (mk[kCLAV] + mk[kC7]) / Scalar(2), lower = (mk[kSTRN] + mk[kT10]) / Scalar(2);
  const Vec front = (mk[kCLAV] + mk[kSTRN]) / Scalar(2), back = (mk[kC7] + mk[kT10]) / Scalar(2);
  SegmentFrame<Scalar> f =
      make_segment_frame(mk[kCLAV], upper - lower, Axis::Z, front - back, Axis::X);
  f.p_lab_origin -= marker_radius * f.R_lab_seg.col(0);
  return f;
}

/// The upper-body angles from the segment orientations (section 16.8, Vicon's per-side signs):
/// head and thorax against the progression frame, the neck as the thorax in the head, the
/// spine as the pelvis in the thorax (the proximal segment in the distal one: Vicon's order),
/// the shoulder as the humerus in the thorax in XYZ order, elbow and wrist in YXZ. `angles`
/// is indexed by PigUpperAngle; `humerus`, `radius`, `hand` are indexed by side.
template <typename Scalar>
void pig_upper_angles(const Eigen::Matrix<Scalar, 3, 3>& R_lab_progression,
                      const Eigen::Matrix<Scalar, 3, 3>& R_lab_pelvis,
                      const Eigen::Matrix<Scalar, 3, 3>& R_lab_head,
                      const Eigen::Matrix<Scalar, 3, 3>& R_lab_thorax,
                      const std::array<SegmentFrame<Scalar>, 2>& humerus,
                      const std::array<SegmentFrame<Scalar>, 2>& radius,
                      const std::array<SegmentFrame<Scalar>, 2>& hand,
                      std::array<Eigen::Matrix<Scalar, 3, 1>, kPigUpperAngleCount>& angles) {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  const Vec h = pig_yxz_deg(R_lab_progression, R_lab_head);
  angles[kLHeadAngles] = Vec(-h[0], h[1], -h[2]);
  angles[kRHeadAngles] = Vec(-h[0], -h[1], h[2]);
  const Vec t = pig_yxz_deg(R_lab_progression, R_lab_thorax);
  angles[kLThoraxAngles] = Vec(t[0], t[1], -t[2]);
  angles[kRThoraxAngles] = Vec(t[0], -t[1], t[2]);
  const Vec n = pig_yxz_deg(R_lab_head, R_lab_thorax);
  angles[kLNeckAngles] = Vec(-n[0], n[1], -n[2]);
  angles[kRNeckAngles] = Vec(-n[0], -n[1], n[2]);
  const Vec sp = pig_yxz_deg(R_lab_thorax, R_lab_pelvis);
  angles[kLSpineAngles] = Vec(-sp[0], sp[1], -sp[2]);
  angles[kRSpineAngles] = Vec(-sp[0], -sp[1], sp[2]);
  for (int i = 0; i < 2; ++i) {
    const Scalar s(i == 0 ? 1.0 : -1.0);
    const Vec a = rad_to_deg(
        euler_angles<Sequence::XYZ>(relative_rotation(R_lab_thorax, humerus[i].R_lab_seg)).eval());
    angles[kLShoulderAngles + i] =
        Vec(-a[1], s * a[0], detail::wrap_deg(Scalar(Scalar(180) - s * a[2])));
    const Vec e = pig_yxz_deg(humerus[i].R_lab_seg, radius[i].R_lab_seg);
    angles[kLElbowAngles + i] = Vec(e[0], -s * e[1], -s * e[2]);
    const Vec w = pig_yxz_deg(radius[i].R_lab_seg, hand[i].R_lab_seg);
    angles[kLWristAngles + i] = Vec(w[0], -s * w[1], -s * w[2]);
  }
}

/// Computes one frame of the upper body: segments, joint centres and the fourteen angles
/// (section 16), with no heap allocation. `R_lab_progression` is the upper body's progression
/// frame (pig_upper_progression(), from C7); `R_lab_pelvis` the lower body's pelvis
/// (pig_compute_frame()), used by the spine angles only. A NaN marker makes NaN exactly the
/// outputs that depend on it: head (the four head markers), thorax (C7, T10, CLAV, STRN), then
/// per side SJC and clavicle (+ SHO) -> EJC, WJC, humerus, radius (+ ELB, WRA, WRB) -> hand
/// (+ FIN); the neck needs head and thorax, the spine thorax and pelvis.
template <typename Scalar>
void pig_compute_upper_frame(const PigModel& model, PigUpperDataT<Scalar>& data,
                             const PigUpperMarkersT<Scalar>& mk,
                             const Eigen::Matrix<Scalar, 3, 3>& R_lab_progression,
                             const Eigen::Matrix<Scalar, 3, 3>& R_lab_pelvis) {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  const Scalar r(model.marker_radius());
  data.head = pig_head_frame(mk, model.head_offset());
  data.thorax = pig_thorax_frame(mk, r);
  const Vec& to = data.thorax.p_lab_origin;
  const Vec tx = data.thorax.R_lab_seg.col(0);
  for (int i = 0; i < 2; ++i) {
    const Side side = i == 0 ? Side::Left : Side::Right;
    const PigArmModel& p = model.arm(side);
    const Vec& sho = mk[pig_marker(side, PigArmMarker::SHO)];
    const Vec& elb = mk[pig_marker(side, PigArmMarker::ELB)];
    const Vec& wra = mk[pig_marker(side, PigArmMarker::WRA)];
    const Vec& wrb = mk[pig_marker(side, PigArmMarker::WRB)];
    const Vec& fin = mk[pig_marker(side, PigArmMarker::FIN)];
    // Shoulder (16.5): the wand is normal to the thorax X and the thorax-origin -> SHO line.
    const Vec v = sho - to;
    const Vec wand = i == 0 ? detail::unit_cross<Scalar>(tx, v) : detail::unit_cross<Scalar>(v, tx);
    const Vec sjc = chord_joint_centre(Vec(to + wand), to, sho, Scalar(p.shoulder_delta));
    data.clavicle[i] =
        make_segment_frame(sjc, to - sjc, Axis::Z, i == 0 ? Vec(wand) : Vec(-wand), Axis::Y);
    // Elbow (16.6): the chord in the plane through SJC-ELB normal to the arm plane, on the
    // normal's side for the left arm and the other side for the right.
    const Vec wri = (wra + wrb) / Scalar(2);
    const Vec n = detail::unit_cross<Scalar>(sjc - elb, wri - elb);
    const Vec ejc = chord_joint_centre(Vec(elb + Scalar(i == 0 ? 500 : -500) * n), sjc, elb,
                                       Scalar(p.elbow_delta));
    // Wrist: offset from the bar midpoint along the provisional forearm Y.
    const Vec yw = detail::unit_cross<Scalar>(ejc - wri, wra - wrb);
    const Vec wjc = wri - Scalar(i == 0 ? 1 : -1) * Scalar(p.wrist_delta) * yw;
    data.humerus[i] = make_segment_frame(ejc, sjc - ejc, Axis::Z, ejc - wjc, Axis::X);
    data.radius[i] =
        make_segment_frame(wjc, ejc - wjc, Axis::Z, data.humerus[i].R_lab_seg.col(1), Axis::Y);
    // Hand (16.7): the centre HandThickness/2 + r from FIN, in the plane of WRI, WJC, FIN.
    const Vec hnd = chord_joint_centre(wri, wjc, fin, Scalar(p.hand_delta));
    data.hand[i] = make_segment_frame(hnd, wjc - hnd, Axis::Z,
                                      i == 0 ? Vec(wri - wra) : Vec(wra - wri), Axis::Y);
    data.centres[kLSJC + i] = sjc;
    data.centres[kLEJC + i] = ejc;
    data.centres[kLWJC + i] = wjc;
    data.centres[kLHND + i] = hnd;
  }
  pig_upper_angles(R_lab_progression, R_lab_pelvis, data.head.R_lab_seg, data.thorax.R_lab_seg,
                   data.humerus, data.radius, data.hand, data.angles_deg);
}

}  // namespace gaitkin
