/// @file kinect/skeleton.hpp
/// The Kinect v2 body skeleton (25 joints in the SDK's JointType order) and the thesis's
/// chapter-2 joint-angle model on it: pelvis frame from HipRight, SpineBase and HipLeft,
/// femur frames from hip, knee and ankle, the permutation from camera axes to a gait frame,
/// hip angles by YXZ, pelvis angles against the permuted camera frame, knee and ankle as
/// spatial angles; and the sacrum (SACR) estimated from SpineBase (thesis 4.2.2).
///
/// Everything is in gaitkin's camera frame (docs/kinect.md): X to the right in the image, Y
/// down, Z forward along the optical axis, millimetres. The Kinect SDK's CameraSpacePoint has
/// X_sdk = -X, Y_sdk = -Y (metres) and its images are mirrored; camera_point_from_sdk() and
/// pixel_from_sdk() convert.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/pig/joint_centres.hpp"
#include "gaitkin/rotation.hpp"
#include "gaitkin/segment_frame.hpp"
#include "gaitkin/table.hpp"

namespace gaitkin {

/// The 25 Kinect v2 joints, in the SDK's JointType order (the column order of skeleton.csv).
enum class KinectJoint : int {
  SpineBase,
  SpineMid,
  Neck,
  Head,
  ShoulderLeft,
  ElbowLeft,
  WristLeft,
  HandLeft,
  ShoulderRight,
  ElbowRight,
  WristRight,
  HandRight,
  HipLeft,
  KneeLeft,
  AnkleLeft,
  FootLeft,
  HipRight,
  KneeRight,
  AnkleRight,
  FootRight,
  SpineShoulder,
  HandTipLeft,
  ThumbLeft,
  HandTipRight,
  ThumbRight,
};

/// Number of Kinect v2 joints.
inline constexpr int kKinectJointCount = 25;

/// Joint names in KinectJoint order, as the SDK spells them.
inline constexpr const char* kKinectJointNames[kKinectJointCount] = {
    "SpineBase",     "SpineMid",    "Neck",      "Head",          "ShoulderLeft",
    "ElbowLeft",     "WristLeft",   "HandLeft",  "ShoulderRight", "ElbowRight",
    "WristRight",    "HandRight",   "HipLeft",   "KneeLeft",      "AnkleLeft",
    "FootLeft",      "HipRight",    "KneeRight", "AnkleRight",    "FootRight",
    "SpineShoulder", "HandTipLeft", "ThumbLeft", "HandTipRight",  "ThumbRight"};

/// The name of a joint ("SpineBase", ...).
inline const char* to_string(KinectJoint j) { return kKinectJointNames[static_cast<int>(j)]; }

/// A joint from its SDK name; throws InvalidArgument naming it when unknown.
inline KinectJoint kinect_joint_from_string(const std::string& name) {
  for (int i = 0; i < kKinectJointCount; ++i)
    if (name == kKinectJointNames[i]) return static_cast<KinectJoint>(i);
  throw InvalidArgument("Kinect joint: expected one of SpineBase ... ThumbRight, got '" + name +
                        "'");
}

/// The SDK's TrackingState of a joint.
enum class TrackingState : int { NotTracked = 0, Inferred = 1, Tracked = 2 };

/// One frame of the Kinect skeleton: per joint its position in the camera frame (mm), its
/// depth-image pixel (u column, v row; integer values at pixel centres) and tracking state.
struct KinectSkeletonFrame {
  double timestamp_s = 0.0;
  std::array<Eigen::Vector3d, kKinectJointCount> p_cam;  ///< mm, gaitkin camera frame
  std::array<Eigen::Vector2d, kKinectJointCount> uv;     ///< depth-image pixels
  std::array<TrackingState, kKinectJointCount> state;

  KinectSkeletonFrame() {
    p_cam.fill(Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
    uv.fill(Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
    state.fill(TrackingState::NotTracked);
  }
  /// Position of a joint (mm, camera frame).
  const Eigen::Vector3d& position(KinectJoint j) const { return p_cam[static_cast<int>(j)]; }
  /// Writable position of a joint.
  Eigen::Vector3d& position(KinectJoint j) { return p_cam[static_cast<int>(j)]; }
  /// Pixel of a joint in the depth image.
  const Eigen::Vector2d& pixel(KinectJoint j) const { return uv[static_cast<int>(j)]; }
  /// Writable pixel of a joint.
  Eigen::Vector2d& pixel(KinectJoint j) { return uv[static_cast<int>(j)]; }
  /// Tracking state of a joint.
  TrackingState joint_state(KinectJoint j) const { return state[static_cast<int>(j)]; }
};

// ---- SDK conversion -----------------------------------------------------------------------

/// A Kinect SDK CameraSpacePoint (metres; X to the sensor's left, Y up, Z forward) in
/// gaitkin's camera frame (mm; X right, Y down, Z forward): 1000 (-X_sdk, -Y_sdk, Z_sdk).
inline Eigen::Vector3d camera_point_from_sdk(const Eigen::Vector3d& p_sdk_m) {
  return Eigen::Vector3d(-1000.0 * p_sdk_m.x(), -1000.0 * p_sdk_m.y(), 1000.0 * p_sdk_m.z());
}

/// A pixel of the SDK's mirrored depth or IR image (DepthSpacePoint) in the un-mirrored image
/// gaitkin uses: u = width - 1 - u_sdk, v = v_sdk. The images themselves are flipped row by
/// row the same way (docs/kinect.md).
inline Eigen::Vector2d pixel_from_sdk(const Eigen::Vector2d& uv_sdk, int width) {
  return Eigen::Vector2d(static_cast<double>(width - 1) - uv_sdk.x(), uv_sdk.y());
}

// ---- gait frame ---------------------------------------------------------------------------

/// Which way the subject walks relative to the camera.
enum class WalkingDirection {
  TowardCamera,    ///< the thesis's set-up: the subject faces the sensor and approaches it
  AwayFromCamera,  ///< the subject walks away, back to the sensor
};

/// R_cam_gait: the gait frame (x along the walking path, y to the subject's left, z up) in
/// gaitkin's camera frame, for a level camera. Toward the camera: x = -Z, z = -Y (Y is down),
/// y = z x x = +X, i.e. [[0,1,0],[0,0,-1],[-1,0,0]]; this is diag(-1,-1,1) times the thesis's
/// Eq. 2.4 [[0,-1,0],[0,0,1],[-1,0,0]], which is written for the SDK's axes. Away: x = +Z,
/// z = -Y, y = -X.
inline Eigen::Matrix3d gait_frame_in_camera(WalkingDirection d = WalkingDirection::TowardCamera) {
  Eigen::Matrix3d R;
  if (d == WalkingDirection::TowardCamera)
    R << 0, 1, 0, 0, 0, -1, -1, 0, 0;
  else
    R << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  return R;
}

/// The thesis's Eq. 2.4 as printed: the permuted Kinect frame in the SDK's camera axes.
inline Eigen::Matrix3d thesis_eq24_permutation() {
  Eigen::Matrix3d R;
  R << 0, -1, 0, 0, 0, 1, -1, 0, 0;
  return R;
}

// ---- SACR from SpineBase ------------------------------------------------------------------

/// The thesis's distance D between SpineBase and the sacrum, 90 mm (4.2.2, "empirically").
inline constexpr double kThesisSacrumOffsetMm = 90.0;

/// How the sacrum is placed from SpineBase.
enum class SacrumEstimate {
  /// D behind and D above SpineBase in the subject's gait frame: SB + R_cam_gait (-D, 0, D).
  /// For a subject facing the camera this is (x, y - D, z + D) in gaitkin's camera frame.
  BehindAndAbove,
  /// The thesis's s = (x, y + D, z - D) applied literally to the camera-frame coordinates. In
  /// gaitkin's axes that is D *below* and D *in front of* SpineBase for a subject facing the
  /// camera; in the SDK's axes (Y up) it is above but still in front. Kept for comparison.
  ThesisLiteral,
};

/// The sacrum estimated from the SpineBase joint (thesis 4.2.2), in the camera frame (mm).
/// `R_cam_gait` orients "behind" and "above" (gait_frame_in_camera(), or a pelvis frame);
/// `offset_mm` is D. NaN when SpineBase is NaN. Derivation in docs/kinect.md.
template <typename Derived>
Eigen::Vector3d sacrum_from_spine_base(const Eigen::MatrixBase<Derived>& spine_base,
                                       const Eigen::Matrix3d& R_cam_gait,
                                       double offset_mm = kThesisSacrumOffsetMm,
                                       SacrumEstimate method = SacrumEstimate::BehindAndAbove) {
  const Eigen::Vector3d sb = spine_base;
  if (method == SacrumEstimate::ThesisLiteral)
    return Eigen::Vector3d(sb.x(), sb.y() + offset_mm, sb.z() - offset_mm);
  return sb + R_cam_gait * Eigen::Vector3d(-offset_mm, 0.0, offset_mm);
}

// ---- the chapter-2 model ------------------------------------------------------------------

/// Pelvis frame of the Kinect model (thesis 2.3): y = nrm(HipLeft - HipRight); z up, in the
/// plane of HipRight, SpineBase and HipLeft (the part of SpineBase - hip midpoint orthogonal
/// to y); x = y x z, the plane's normal, anterior. Origin the hip midpoint. The thesis calls
/// z "the normal of the pelvic plane" but also requires it to point up: with SpineBase above
/// the hip line the plane is frontal and its normal points forward, so gaitkin takes the
/// normal as x (docs/kinect.md). NaN when the three joints are collinear or missing.
template <typename DerivedR, typename DerivedS, typename DerivedL>
SegmentFrame<double> kinect_pelvis_frame(const Eigen::MatrixBase<DerivedR>& hip_right,
                                         const Eigen::MatrixBase<DerivedS>& spine_base,
                                         const Eigen::MatrixBase<DerivedL>& hip_left) {
  const Eigen::Vector3d mid = (hip_left + hip_right) / 2.0;
  return make_segment_frame(mid, (hip_left - hip_right).eval(), Axis::Y, (spine_base - mid).eval(),
                            Axis::Z);
}

/// Femur frame of the Kinect model (thesis 2.3): z = nrm(hip - knee); y the normal of the
/// plane of hip, knee and ankle, signed to point to the subject's left (along `left`, e.g. the
/// pelvis y axis); x = y x z. Origin the knee. NaN when hip, knee and ankle are collinear (a
/// fully straight knee has no plane: the thesis's definition cannot orient the femur there)
/// or missing.
template <typename DerivedH, typename DerivedK, typename DerivedA, typename DerivedY>
SegmentFrame<double> kinect_femur_frame(const Eigen::MatrixBase<DerivedH>& hip,
                                        const Eigen::MatrixBase<DerivedK>& knee,
                                        const Eigen::MatrixBase<DerivedA>& ankle,
                                        const Eigen::MatrixBase<DerivedY>& left) {
  const Eigen::Vector3d z = hip - knee;
  Eigen::Vector3d n = z.cross(Eigen::Vector3d(ankle - knee));
  if (n.dot(left) < 0.0) n = -n;
  return make_segment_frame(Eigen::Vector3d(knee), z, Axis::Z, n, Axis::Y);
}

/// Which joints a computation may use.
enum class MinimumState {
  Inferred,  ///< tracked and inferred joints (the SDK's default for drawing)
  Tracked,   ///< tracked joints only; inferred ones count as missing
};

/// Angles of one frame of the Kinect model, degrees, index 0 = left, 1 = right. Pelvis and hip
/// carry Plug-in-Gait's signs (docs/conventions.md): pelvis (tilt anterior +, obliquity up +,
/// rotation internal/forward +), hip (flexion +, adduction +, internal rotation +). Knee and
/// ankle are spatial angles (thesis 2.3): knee flexion = the included angle between thigh
/// (hip -> knee) and shank (knee -> ankle), 0 when straight; ankle = the included angle at the
/// ankle between ankle -> knee and ankle -> foot (about 90 when neutral), and dorsiflexion =
/// 90 - ankle.
struct KinectAngles {
  std::array<Eigen::Vector3d, 2> pelvis_deg;
  std::array<Eigen::Vector3d, 2> hip_deg;
  std::array<double, 2> knee_flexion_deg{};
  std::array<double, 2> ankle_spatial_deg{};
  std::array<double, 2> ankle_dorsiflexion_deg{};
  SegmentFrame<double> pelvis;
  std::array<SegmentFrame<double>, 2> femur;
};

/// The chapter-2 angles of one skeleton frame. `R_cam_gait` is the permuted camera frame the
/// pelvis is measured against (gait_frame_in_camera()). Joints below `min_state` count as
/// missing; a missing or degenerate input makes NaN exactly the angles that need it.
inline KinectAngles kinect_angles(const KinectSkeletonFrame& f, const Eigen::Matrix3d& R_cam_gait,
                                  MinimumState min_state = MinimumState::Inferred) {
  using J = KinectJoint;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto joint = [&](J j) -> Eigen::Vector3d {
    const TrackingState s = f.joint_state(j);
    const bool ok = s == TrackingState::Tracked ||
                    (s == TrackingState::Inferred && min_state == MinimumState::Inferred);
    return ok ? f.position(j) : Eigen::Vector3d::Constant(nan);
  };
  KinectAngles a;
  a.pelvis = kinect_pelvis_frame(joint(J::HipRight), joint(J::SpineBase), joint(J::HipLeft));
  const Eigen::Vector3d pa = rad_to_deg(
      euler_angles<Sequence::YXZ>(relative_rotation(R_cam_gait, a.pelvis.R_lab_seg)).eval());
  a.pelvis_deg[0] = Eigen::Vector3d(pa[0], pa[1], -pa[2]);
  a.pelvis_deg[1] = Eigen::Vector3d(pa[0], -pa[1], pa[2]);
  const J hips[2] = {J::HipLeft, J::HipRight}, knees[2] = {J::KneeLeft, J::KneeRight};
  const J ankles[2] = {J::AnkleLeft, J::AnkleRight}, feet[2] = {J::FootLeft, J::FootRight};
  for (int i = 0; i < 2; ++i) {
    const double s = i == 0 ? 1.0 : -1.0;  // Plug-in-Gait's side sign
    const Eigen::Vector3d hip = joint(hips[i]), knee = joint(knees[i]), ankle = joint(ankles[i]),
                          foot = joint(feet[i]);
    // The femur's y is signed by the pelvis's left; without a pelvis, by the gait frame's.
    const Eigen::Vector3d left =
        a.pelvis.valid() ? Eigen::Vector3d(a.pelvis.R_lab_seg.col(1)) : R_cam_gait.col(1);
    a.femur[i] = kinect_femur_frame(hip, knee, ankle, left);
    const Eigen::Vector3d h = rad_to_deg(
        euler_angles<Sequence::YXZ>(relative_rotation(a.pelvis.R_lab_seg, a.femur[i].R_lab_seg))
            .eval());
    a.hip_deg[i] = Eigen::Vector3d(-h[0], -s * h[1], -s * h[2]);
    a.knee_flexion_deg[i] = rad_to_deg(included_angle(knee - hip, ankle - knee));
    a.ankle_spatial_deg[i] = rad_to_deg(included_angle(knee - ankle, foot - ankle));
    a.ankle_dorsiflexion_deg[i] = 90.0 - a.ankle_spatial_deg[i];
  }
  return a;
}

/// The chapter-2 angles of a recording as a Table in gaitkin's layout: `frame` (0-based index),
/// `time` (the skeleton's timestamps), then LPelvisAngles, RPelvisAngles, LHipAngles,
/// RHipAngles, LKneeAngles, RKneeAngles, LAnkleAngles, RAnkleAngles as `_X,_Y,_Z` (degrees).
/// Knee X is the spatial knee flexion, ankle X the dorsiflexion (90 - spatial angle); their Y
/// and Z columns are NaN, the spatial model has no second or third angle.
inline Table kinect_angle_table(const std::vector<KinectSkeletonFrame>& frames,
                                const Eigen::Matrix3d& R_cam_gait,
                                MinimumState min_state = MinimumState::Inferred) {
  const std::size_t n = frames.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Table t;
  std::vector<double> index(n), time(n);
  for (std::size_t i = 0; i < n; ++i) {
    index[i] = static_cast<double>(i);
    time[i] = frames[i].timestamp_s;
  }
  t.add_column("frame", index);
  t.add_column("time", time);
  const char* names[8] = {"LPelvisAngles", "RPelvisAngles", "LHipAngles",   "RHipAngles",
                          "LKneeAngles",   "RKneeAngles",   "LAnkleAngles", "RAnkleAngles"};
  std::vector<std::vector<double>> cols(24, std::vector<double>(n, nan));
  for (std::size_t i = 0; i < n; ++i) {
    const KinectAngles a = kinect_angles(frames[i], R_cam_gait, min_state);
    for (int s = 0; s < 2; ++s)
      for (int k = 0; k < 3; ++k) {
        cols[3 * (0 + s) + k][i] = a.pelvis_deg[s][k];
        cols[3 * (2 + s) + k][i] = a.hip_deg[s][k];
      }
    for (int s = 0; s < 2; ++s) {
      cols[3 * (4 + s)][i] = a.knee_flexion_deg[s];
      cols[3 * (6 + s)][i] = a.ankle_dorsiflexion_deg[s];
    }
  }
  static const char* const kAxes[3] = {"_X", "_Y", "_Z"};
  for (int c = 0; c < 8; ++c)
    for (int k = 0; k < 3; ++k) t.add_column(std::string(names[c]) + kAxes[k], cols[3 * c + k]);
  return t;
}

}  // namespace gaitkin
