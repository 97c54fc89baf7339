/// @file pig/lower_body.hpp
/// Lower-body Plug-in-Gait (Vicon Nexus 2.6.1) kinematics, the per-frame kernel: the immutable
/// PigModel built from a subject's measurements, the per-frame segment frames, joint centres
/// and the ten output angles (pig_compute_frame(), no heap allocation) and the progression
/// frame's axes. Whole trials: pig/trial_runner.hpp; static calibration:
/// pig/static_calibration.hpp.
///
/// The method is the one of docs/plugin_gait_method.md (section numbers below refer to it),
/// verified against Vicon's own outputs in tests/test_plugin_gait.cpp; the API and what is
/// and is not verified are in docs/plugin_gait.md, the angle conventions per side in
/// docs/conventions.md. Lengths in mm; angles in radians inside, degrees at the output.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/lab_axes.hpp"
#include "gaitkin/pig/joint_centres.hpp"
#include "gaitkin/rotation.hpp"
#include "gaitkin/segment_frame.hpp"
#include "gaitkin/subject.hpp"

namespace gaitkin {

// ---- markers, angles, joint centres ------------------------------------------------------

/// The lower-body Plug-in-Gait markers, indices into a PigMarkers array.
enum PigMarker : int {
  kLASI,
  kRASI,
  kLPSI,
  kRPSI,
  kSACR,
  kLTHI,
  kLKNE,
  kLTIB,
  kLANK,
  kLHEE,
  kLTOE,
  kRTHI,
  kRKNE,
  kRTIB,
  kRANK,
  kRHEE,
  kRTOE,
  kPigMarkerCount
};

/// Marker labels in PigMarker order.
inline constexpr const char* kPigMarkerNames[kPigMarkerCount] = {
    "LASI", "RASI", "LPSI", "RPSI", "SACR", "LTHI", "LKNE", "LTIB", "LANK",
    "LHEE", "LTOE", "RTHI", "RKNE", "RTIB", "RANK", "RHEE", "RTOE"};

/// A leg marker of one side: THI, KNE, TIB, ANK, HEE, TOE.
enum class PigLegMarker : int { THI = 0, KNE, TIB, ANK, HEE, TOE };

/// Index of a side's leg marker (kLTHI ... kRTOE).
constexpr int pig_marker(Side side, PigLegMarker m) noexcept {
  return (side == Side::Left ? kLTHI : kRTHI) + static_cast<int>(m);
}

/// One frame of marker positions (mm, lab), NaN where a marker is missing.
template <typename Scalar>
using PigMarkersT = std::array<Eigen::Matrix<Scalar, 3, 1>, kPigMarkerCount>;
/// Double-precision PigMarkersT.
using PigMarkers = PigMarkersT<double>;

/// The twelve output angles, indices into PigData::angles_deg.
enum PigAngle : int {
  kLPelvisAngles,
  kRPelvisAngles,
  kLHipAngles,
  kRHipAngles,
  kLKneeAngles,
  kRKneeAngles,
  kLAnkleAngles,
  kRAnkleAngles,
  kLFootProgressAngles,
  kRFootProgressAngles,
  kLAbsAnkleAngle,
  kRAbsAnkleAngle,
  kPigAngleCount
};

/// Angle names in PigAngle order, as Vicon labels them.
inline constexpr const char* kPigAngleNames[kPigAngleCount] = {
    "LPelvisAngles",       "RPelvisAngles",       "LHipAngles",     "RHipAngles",
    "LKneeAngles",         "RKneeAngles",         "LAnkleAngles",   "RAnkleAngles",
    "LFootProgressAngles", "RFootProgressAngles", "LAbsAnkleAngle", "RAbsAnkleAngle"};

/// The six joint centres, indices into PigData::centres.
enum PigCentre : int { kLHJC, kRHJC, kLKJC, kRKJC, kLAJC, kRAJC, kPigCentreCount };

/// Joint centre names in PigCentre order.
inline constexpr const char* kPigCentreNames[kPigCentreCount] = {"LHJC", "RHJC", "LKJC",
                                                                 "RKJC", "LAJC", "RAJC"};

/// Which foot the ankle and foot-progression angles use.
enum class PigFoot {
  Corrected,  ///< dynamic trials: uncorrected foot times the static offsets (section 6.3)
  Static,     ///< static trials: the HEE-TOE foot Vicon outputs there (section 6.2)
};

// ---- model -------------------------------------------------------------------------------

/// Options of PigModel.
struct PigOptions {
  /// Accept a non-zero Left/RightTibialTorsion (degrees), applied as pyCGM2's CGM1.0 clone
  /// does (knee angles use the tibia rotated by -s tau about its Z, ankle angles the
  /// marker-defined tibia; section 5.2). UNVERIFIED against Vicon: the reference data has
  /// tau = 0. Off by default, and then a non-zero torsion throws InvalidArgument.
  bool unverified_tibial_torsion = false;
};

/// One side's model parameters, all resolved (measured or defaulted).
struct PigSideModel {
  double leg_length = 0;                ///< mm
  double asis_trochanter_distance = 0;  ///< mm (measured, or 0.1288 LegLength - 48.56)
  double knee_width = 0;                ///< mm
  double ankle_width = 0;               ///< mm
  double tibial_torsion = 0;            ///< rad (from the measurement in degrees)
  double static_plant_flex = 0;         ///< rad
  double static_rot_off = 0;            ///< rad
  double knee_offset = 0;               ///< chord offset KneeWidth / 2 + marker radius (mm)
  double ankle_offset = 0;              ///< chord offset AnkleWidth / 2 + marker radius (mm)
  Eigen::Vector3d hjc_pelvis = Eigen::Vector3d::Zero();  ///< Davis HJC in pelvis coordinates
  /// R_uncorrected_corrected = Ry(-StaticPlantFlex) Rx(-s StaticRotOff) (section 6.3).
  Eigen::Matrix3d R_foot_correction = Eigen::Matrix3d::Identity();
  /// R_tibia_untorsioned = Rz(-s tau) (section 5.2); identity when tau = 0.
  Eigen::Matrix3d R_tibia_untorsion = Eigen::Matrix3d::Identity();
};

/// One arm's upper-body parameters (docs/plugin_gait_method.md section 16), resolved.
struct PigArmModel {
  double shoulder_offset = 0;  ///< mm, as measured (or 0)
  double elbow_width = 0;      ///< mm
  double wrist_width = 0;      ///< mm
  double hand_thickness = 0;   ///< mm
  double shoulder_delta = 0;   ///< SJC chord offset: ShoulderOffset + marker radius (mm)
  double elbow_delta = 0;      ///< EJC chord offset: ElbowWidth / 2 + marker radius (mm)
  double wrist_delta = 0;      ///< WJC offset from the wrist-bar midpoint: WristWidth / 2 + r
  double hand_delta = 0;       ///< hand centre chord offset: HandThickness / 2 + r (mm)
};

/// The immutable Plug-in-Gait model of one subject: the lower body, and the upper body's
/// measurements (pig/upper_body.hpp computes the upper body from them, in the same model).
///
/// Required measurements (InvalidArgument naming the first missing or non-positive one):
/// LeftLegLength, RightLegLength, InterAsisDistance, Left/RightKneeWidth, Left/RightAnkleWidth.
/// Optional ones take Plug-in-Gait's defaults and are listed by defaulted():
/// Left/RightAsisTrocanterDistance (absent or 0: 0.1288 LegLength - 48.56), MarkerDiameter
/// (14 mm), Left/RightStaticPlantFlex and StaticRotOff (0 rad: run the static calibration),
/// Left/RightTibialTorsion, ThighRotation, ShankRotation (0). Following the specification's
/// recommendation (section 14), a non-zero ThighRotation or ShankRotation is rejected (its
/// effect on the chord is unverified), and so is a non-zero TibialTorsion unless
/// PigOptions::unverified_tibial_torsion is set.
///
/// The upper body's measurements are all optional: Left/RightShoulderOffset, ElbowWidth,
/// WristWidth, HandThickness (mm; absent: 0, as Nexus reads a measurement the subject file
/// leaves empty, with only the marker radius left of the offset) and HeadOffset (rad; 0).
/// They are listed by upper_defaulted(), not defaulted(), so that a lower-body user is not
/// told about measurements the lower body does not use.
class PigModel {
 public:
  /// Builds and validates the model; throws InvalidArgument as described above.
  explicit PigModel(const SubjectMeasurements& measurements, const PigOptions& options = {})
      : measurements_(measurements), options_(options) {
    namespace m = measurement;
    // No body measurement is 10 m: a larger one is a typing or unit error (1e308 gave joint
    // centres at 3e305 mm and NaN angles without a word).
    constexpr double max_mm = 10000.0;
    const auto length = [&](const char* name, double v, bool zero_allowed) {
      if (!((zero_allowed ? v >= 0.0 : v > 0.0) && v <= max_mm))
        detail::throw_expected(
            std::string("subject measurement '") + name + "'",
            zero_allowed ? "a length from 0 to 10000 mm" : "a positive length up to 10000 mm", v);
      return v;
    };
    const auto required = [&](const char* name) {
      return length(name, measurements.require(name), false);
    };
    // An angle beyond half a turn is no offset: a typing or unit error.
    constexpr double kPi = 3.14159265358979323846;
    const auto angle = [&](const char* name, double v, double half_turn, const char* unit) {
      if (!(std::abs(v) <= half_turn))
        detail::throw_expected(std::string("subject measurement '") + name + "'",
                               std::string("an angle within +-") +
                                   (half_turn > 4 ? "180 deg" : "pi rad") + " (" + unit + ")",
                               v);
      return v;
    };
    const auto optional = [&](const char* name, double fallback) {
      const std::optional<double> v = measurements.get(name);
      if (!v) {
        defaulted_.push_back(name);
        return fallback;
      }
      return *v;
    };
    const double ll[2] = {required(m::kLeftLegLength), required(m::kRightLegLength)};
    inter_asis_distance_ = required(m::kInterAsisDistance);
    const double kw[2] = {required(m::kLeftKneeWidth), required(m::kRightKneeWidth)};
    const double aw[2] = {required(m::kLeftAnkleWidth), required(m::kRightAnkleWidth)};
    const double diameter =
        length(m::kMarkerDiameter, optional(m::kMarkerDiameter, kDefaultMarkerDiameter), true);
    marker_radius_ = diameter / 2.0;
    mean_leg_length_ = (ll[0] + ll[1]) / 2.0;  // section 3: the mean of both sides
    const char* at_names[2] = {m::kLeftAsisTrocanterDistance, m::kRightAsisTrocanterDistance};
    const char* tt_names[2] = {m::kLeftTibialTorsion, m::kRightTibialTorsion};
    const char* pf_names[2] = {m::kLeftStaticPlantFlex, m::kRightStaticPlantFlex};
    const char* ro_names[2] = {m::kLeftStaticRotOff, m::kRightStaticRotOff};
    const char* unsupported[4] = {m::kLeftThighRotation, m::kRightThighRotation,
                                  m::kLeftShankRotation, m::kRightShankRotation};
    for (const char* name : unsupported) {
      const double v = optional(name, 0.0);
      if (v != 0.0)
        detail::throw_expected(std::string("subject measurement '") + name + "'",
                               "0 (thigh and shank rotation offsets are not supported: their "
                               "Plug-in-Gait behaviour is unverified)",
                               v);
    }
    for (int i = 0; i < 2; ++i) {
      const Side side = i == 0 ? Side::Left : Side::Right;
      const double s = side_sign(side);
      PigSideModel& p = sides_[i];
      p.leg_length = ll[i];
      p.knee_width = kw[i];
      p.ankle_width = aw[i];
      const std::optional<double> at = measurements.get(at_names[i]);
      if (!at || *at == 0.0) {
        defaulted_.push_back(at_names[i]);
        p.asis_trochanter_distance = pig_asis_trochanter_distance(ll[i]);
      } else {
        p.asis_trochanter_distance = length(at_names[i], *at, true);
      }
      const double tau_deg = angle(tt_names[i], optional(tt_names[i], 0.0), 180.0, "deg");
      if (tau_deg != 0.0 && !options.unverified_tibial_torsion)
        detail::throw_expected(std::string("subject measurement '") + tt_names[i] + "'",
                               "0 (non-zero tibial torsion is unverified against Vicon; set "
                               "PigOptions::unverified_tibial_torsion to accept it)",
                               tau_deg);
      p.tibial_torsion = deg_to_rad(tau_deg);
      p.static_plant_flex = angle(pf_names[i], optional(pf_names[i], 0.0), kPi, "rad");
      p.static_rot_off = angle(ro_names[i], optional(ro_names[i], 0.0), kPi, "rad");
      p.knee_offset = kw[i] / 2.0 + marker_radius_;
      p.ankle_offset = aw[i] / 2.0 + marker_radius_;
      p.hjc_pelvis = davis_hip_centre(mean_leg_length_, inter_asis_distance_,
                                      p.asis_trochanter_distance, marker_radius_, side);
      p.R_foot_correction = axis_rotation(Axis::Y, -p.static_plant_flex) *
                            axis_rotation(Axis::X, -s * p.static_rot_off);
      p.R_tibia_untorsion = axis_rotation(Axis::Z, -s * p.tibial_torsion);
    }
    const auto upper = [&](const char* name) {
      const std::optional<double> v = measurements.get(name);
      if (!v) {
        upper_defaulted_.push_back(name);
        return 0.0;
      }
      return *v;
    };
    const char* arm_names[2][4] = {
        {m::kLeftShoulderOffset, m::kLeftElbowWidth, m::kLeftWristWidth, m::kLeftHandThickness},
        {m::kRightShoulderOffset, m::kRightElbowWidth, m::kRightWristWidth,
         m::kRightHandThickness}};
    for (int i = 0; i < 2; ++i) {
      PigArmModel& a = arms_[i];
      double* v[4] = {&a.shoulder_offset, &a.elbow_width, &a.wrist_width, &a.hand_thickness};
      for (int k = 0; k < 4; ++k) {
        *v[k] = length(arm_names[i][k], upper(arm_names[i][k]), true);
      }
      a.shoulder_delta = a.shoulder_offset + marker_radius_;
      a.elbow_delta = a.elbow_width / 2.0 + marker_radius_;
      a.wrist_delta = a.wrist_width / 2.0 + marker_radius_;
      a.hand_delta = a.hand_thickness / 2.0 + marker_radius_;
    }
    head_offset_ = angle(m::kHeadOffset, upper(m::kHeadOffset), kPi, "rad");
  }

  /// One side's resolved parameters.
  const PigSideModel& side(Side s) const noexcept { return sides_[static_cast<int>(s)]; }
  /// Mean of the two leg lengths (mm), used by the hip regression.
  double mean_leg_length() const noexcept { return mean_leg_length_; }
  /// Inter-ASIS distance (mm).
  double inter_asis_distance() const noexcept { return inter_asis_distance_; }
  /// Marker radius (mm): MarkerDiameter / 2, by default 7 mm.
  double marker_radius() const noexcept { return marker_radius_; }
  /// The optional measurements that were absent (or 0, for AsisTrocanterDistance) and took
  /// Plug-in-Gait's default, by their .vsk names.
  const std::vector<std::string>& defaulted() const noexcept { return defaulted_; }
  /// True when measurement `name` took its default.
  bool was_defaulted(const std::string& name) const {
    for (const std::string& d : defaulted_)
      if (detail::iequals(d, name)) return true;
    return false;
  }
  /// One arm's resolved upper-body parameters.
  const PigArmModel& arm(Side s) const noexcept { return arms_[static_cast<int>(s)]; }
  /// The head offset (rad) about the head's Y axis (docs/plugin_gait_method.md section 16.3).
  double head_offset() const noexcept { return head_offset_; }
  /// The upper body's measurements that were absent and took their default (0).
  const std::vector<std::string>& upper_defaulted() const noexcept { return upper_defaulted_; }
  /// The measurements the model was built from.
  const SubjectMeasurements& measurements() const noexcept { return measurements_; }
  /// The options the model was built with.
  const PigOptions& options() const noexcept { return options_; }

 private:
  SubjectMeasurements measurements_;
  PigOptions options_;
  std::array<PigSideModel, 2> sides_{};
  std::array<PigArmModel, 2> arms_{};
  double mean_leg_length_ = 0, inter_asis_distance_ = 0, marker_radius_ = 0, head_offset_ = 0;
  std::vector<std::string> defaulted_, upper_defaulted_;
};

// ---- per-frame workspace -----------------------------------------------------------------

/// Per-frame results and workspace of pig_compute_frame() (the Data of a Model/Data pair):
/// preallocated, fixed-size, reused frame after frame. Left = index 0, Right = index 1.
template <typename Scalar>
struct PigDataT {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  SegmentFrame<Scalar> pelvis;                            ///< origin: the ASIS midpoint (section 2)
  std::array<SegmentFrame<Scalar>, 2> femur;              ///< origin KJC (5.1)
  std::array<SegmentFrame<Scalar>, 2> tibia;              ///< marker-defined (torsioned), AJC (5.2)
  std::array<SegmentFrame<Scalar>, 2> tibia_untorsioned;  ///< used by the knee angles (5.2)
  std::array<SegmentFrame<Scalar>, 2> foot_uncorrected;   ///< origin TOE (6.1)
  std::array<SegmentFrame<Scalar>, 2> foot;               ///< corrected (6.3), origin TOE
  std::array<SegmentFrame<Scalar>, 2> foot_static;  ///< HEE-TOE foot (6.2), PigFoot::Static only
  std::array<Vec, kPigCentreCount> centres;         ///< joint centres (mm, lab)
  std::array<Vec, kPigAngleCount> angles_deg;       ///< output angles (deg), Vicon's signs
};
/// Double-precision PigDataT.
using PigData = PigDataT<double>;

namespace detail {
template <typename Scalar>
Scalar wrap_deg(Scalar a) {
  // to (-180, 180]; the values come from atan2, so one step suffices.
  if (a > Scalar(180)) return a - Scalar(360);
  if (!(a > Scalar(-180))) return a + Scalar(360);
  return a;
}
template <typename Scalar>
void pig_set_nan(SegmentFrame<Scalar>& f) {
  f.R_lab_seg.setConstant(Scalar(std::numeric_limits<double>::quiet_NaN()));
  f.p_lab_origin.setConstant(Scalar(std::numeric_limits<double>::quiet_NaN()));
}
}  // namespace detail

/// Pelvis frame (section 2): Y = nrm(LASI - RASI), X = the part of (ASIS midpoint - sacrum)
/// orthogonal to Y, Z = X x Y; origin the ASIS midpoint. `sacrum` is SACR or the PSIS
/// midpoint (sacrum_from_psis()).
template <typename DerivedL, typename DerivedR, typename DerivedS>
SegmentFrame<typename DerivedL::Scalar> pig_pelvis_frame(
    const Eigen::MatrixBase<DerivedL>& lasi, const Eigen::MatrixBase<DerivedR>& rasi,
    const Eigen::MatrixBase<DerivedS>& sacrum) {
  using Scalar = typename DerivedL::Scalar;
  const Eigen::Matrix<Scalar, 3, 1> mid = (lasi + rasi) / Scalar(2);
  return make_segment_frame(mid, lasi - rasi, Axis::Y, mid - sacrum, Axis::X);
}

/// Femur or tibia frame (sections 5.1, 5.2): Z = nrm(proximal - distal joint centre),
/// X = nrm(s (wand - lateral) x Z), Y = Z x X; origin the distal joint centre. For the femur
/// (proximal HJC, distal KJC, wand THI, lateral KNE); for the tibia (KJC, AJC, TIB, ANK).
template <typename DerivedP, typename DerivedD, typename DerivedW, typename DerivedK>
SegmentFrame<typename DerivedD::Scalar> pig_limb_frame(const Eigen::MatrixBase<DerivedP>& proximal,
                                                       const Eigen::MatrixBase<DerivedD>& distal,
                                                       const Eigen::MatrixBase<DerivedW>& wand,
                                                       const Eigen::MatrixBase<DerivedK>& lateral,
                                                       Side side) {
  using Scalar = typename DerivedD::Scalar;
  // Y = Z x X is the part of s (wand - lateral) orthogonal to Z: build it with Z primary.
  return make_segment_frame(distal, proximal - distal, Axis::Z,
                            Scalar(side_sign(side)) * (wand - lateral), Axis::Y);
}

/// Foot frame from its long axis (sections 6.1, 6.2): Z = nrm(rear - TOE), X = nrm(Y_tibia x
/// Z), Y = Z x X; origin TOE. `rear` is the AJC for the uncorrected foot, HEE for the static
/// foot; `y_tibia` the Y axis of the (torsioned) tibia.
template <typename DerivedR, typename DerivedT, typename DerivedY>
SegmentFrame<typename DerivedT::Scalar> pig_foot_frame(const Eigen::MatrixBase<DerivedR>& rear,
                                                       const Eigen::MatrixBase<DerivedT>& toe,
                                                       const Eigen::MatrixBase<DerivedY>& y_tibia) {
  return make_segment_frame(toe, rear - toe, Axis::Z, y_tibia, Axis::Y);
}

/// The YXZ angles of R_lab_prox^T R_lab_dist in degrees (alpha, beta, gamma of section 0).
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> pig_yxz_deg(const Eigen::Matrix<Scalar, 3, 3>& R_lab_prox,
                                        const Eigen::Matrix<Scalar, 3, 3>& R_lab_dist) {
  return rad_to_deg(euler_angles<Sequence::YXZ>(relative_rotation(R_lab_prox, R_lab_dist)).eval());
}

/// The pelvis angles of both sides (section 9, Vicon's signs) from the pelvis orientation
/// against the progression frame, into `angles` (indexed by PigAngle).
template <typename Scalar>
void pig_pelvis_angles(const Eigen::Matrix<Scalar, 3, 3>& R_lab_progression,
                       const Eigen::Matrix<Scalar, 3, 3>& R_lab_pelvis,
                       std::array<Eigen::Matrix<Scalar, 3, 1>, kPigAngleCount>& angles) {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  const Vec pa = pig_yxz_deg(R_lab_progression, R_lab_pelvis);
  angles[kLPelvisAngles] = Vec(pa[0], pa[1], -pa[2]);
  angles[kRPelvisAngles] = Vec(pa[0], -pa[1], pa[2]);
}

/// AbsAnkleAngle (section 16.8): the 3-D angle between the tibia's and the foot's long (Z)
/// axes minus 90 deg, in X; Y and Z are 0 as Vicon writes them (NaN with X). The foot is the
/// one of the ankle angles (corrected in dynamic trials, HEE-TOE in static ones).
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> pig_abs_ankle_angle(const Eigen::Matrix<Scalar, 3, 3>& R_lab_tibia,
                                                const Eigen::Matrix<Scalar, 3, 3>& R_lab_foot) {
  // atan2 form (included_angle()): acos loses half its digits near 0 and 180 deg.
  const Scalar x = rad_to_deg(included_angle(R_lab_tibia.col(2), R_lab_foot.col(2))) - Scalar(90);
  const Scalar zero = x - x;  // 0, or NaN with x
  return Eigen::Matrix<Scalar, 3, 1>(x, zero, zero);
}

/// One side's hip, knee, ankle, foot progression and absolute ankle angles (section 9, Vicon's
/// per-side signs)
/// from the segment orientations: the femur against the pelvis, the untorsioned tibia against
/// the femur (knee), the foot against the torsioned tibia (ankle) and against the progression
/// frame. Segment frames from pig_compute_frame() or from any other pose estimate with the same
/// axes (gom/plugin_gait_model.hpp).
template <typename Scalar>
void pig_side_angles(Side side, const Eigen::Matrix<Scalar, 3, 3>& R_lab_progression,
                     const Eigen::Matrix<Scalar, 3, 3>& R_lab_pelvis,
                     const Eigen::Matrix<Scalar, 3, 3>& R_lab_femur,
                     const Eigen::Matrix<Scalar, 3, 3>& R_lab_tibia_untorsioned,
                     const Eigen::Matrix<Scalar, 3, 3>& R_lab_tibia,
                     const Eigen::Matrix<Scalar, 3, 3>& R_lab_foot,
                     std::array<Eigen::Matrix<Scalar, 3, 1>, kPigAngleCount>& angles) {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  const int i = static_cast<int>(side);
  const Scalar s(side_sign(side));  // s = +1 left, -1 right
  const Vec h = pig_yxz_deg(R_lab_pelvis, R_lab_femur);
  angles[kLHipAngles + i] = Vec(-h[0], -s * h[1], -s * h[2]);
  const Vec k = pig_yxz_deg(R_lab_femur, R_lab_tibia_untorsioned);
  angles[kLKneeAngles + i] = Vec(k[0], -s * k[1], -s * k[2]);
  const Vec a = pig_yxz_deg(R_lab_tibia, R_lab_foot);
  angles[kLAnkleAngles + i] =
      Vec(detail::wrap_deg(Scalar(-(a[0] + Scalar(90)))), -s * a[2], -s * a[1]);
  const Vec f = pig_yxz_deg(R_lab_progression, R_lab_foot);
  angles[kLFootProgressAngles + i] = Vec(f[0], s * f[2], -s * f[1]);
  angles[kLAbsAnkleAngle + i] = pig_abs_ankle_angle(R_lab_tibia, R_lab_foot);
}

/// Computes one frame: segments, joint centres and the ten angles (sections 2-6, 9), with
/// no heap allocation. `R_lab_progression` is the trial's progression frame
/// (pig_progression()). A NaN marker makes NaN exactly the outputs that depend on it
/// (section 10: pelvis -> HJC -> femur/KJC -> tibia/AJC -> foot); a degenerate segment
/// (coincident or collinear markers) is NaN, and so is everything that depends on it.
template <typename Scalar>
void pig_compute_frame(const PigModel& model, PigDataT<Scalar>& data, const PigMarkersT<Scalar>& mk,
                       const Eigen::Matrix<Scalar, 3, 3>& R_lab_progression,
                       PigFoot foot_mode = PigFoot::Corrected) {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  using Mat = Eigen::Matrix<Scalar, 3, 3>;
  using std::isfinite;
  const bool sacr = isfinite(mk[kSACR][0]) && isfinite(mk[kSACR][1]) && isfinite(mk[kSACR][2]);
  const Vec sacrum = sacr ? Vec(mk[kSACR]) : sacrum_from_psis(mk[kLPSI], mk[kRPSI]);
  data.pelvis = pig_pelvis_frame(mk[kLASI], mk[kRASI], sacrum);
  const Mat& Rp = data.pelvis.R_lab_seg;
  pig_pelvis_angles(R_lab_progression, Rp, data.angles_deg);
  for (int i = 0; i < 2; ++i) {
    const Side side = i == 0 ? Side::Left : Side::Right;
    const PigSideModel& p = model.side(side);
    const Vec& thi = mk[pig_marker(side, PigLegMarker::THI)];
    const Vec& kne = mk[pig_marker(side, PigLegMarker::KNE)];
    const Vec& tib = mk[pig_marker(side, PigLegMarker::TIB)];
    const Vec& ank = mk[pig_marker(side, PigLegMarker::ANK)];
    const Vec& toe = mk[pig_marker(side, PigLegMarker::TOE)];

    const Vec hjc = data.pelvis.to_lab(p.hjc_pelvis.template cast<Scalar>());
    const Vec kjc = chord_joint_centre(thi, hjc, kne, Scalar(p.knee_offset));
    data.femur[i] = pig_limb_frame(hjc, kjc, thi, kne, side);
    const Vec ajc = chord_joint_centre(tib, kjc, ank, Scalar(p.ankle_offset));
    data.tibia[i] = pig_limb_frame(kjc, ajc, tib, ank, side);
    data.tibia_untorsioned[i] = data.tibia[i];
    if (p.tibial_torsion != 0.0)
      data.tibia_untorsioned[i].R_lab_seg =
          data.tibia[i].R_lab_seg * p.R_tibia_untorsion.template cast<Scalar>();
    data.foot_uncorrected[i] = pig_foot_frame(ajc, toe, data.tibia[i].R_lab_seg.col(1));
    data.foot[i].p_lab_origin = data.foot_uncorrected[i].p_lab_origin;
    data.foot[i].R_lab_seg =
        data.foot_uncorrected[i].R_lab_seg * p.R_foot_correction.template cast<Scalar>();
    if (foot_mode == PigFoot::Static)
      data.foot_static[i] = pig_foot_frame(mk[pig_marker(side, PigLegMarker::HEE)], toe,
                                           data.tibia[i].R_lab_seg.col(1));
    else
      detail::pig_set_nan(data.foot_static[i]);
    data.centres[kLHJC + i] = hjc;
    data.centres[kLKJC + i] = kjc;
    data.centres[kLAJC + i] = ajc;

    const Mat& Rfoot =
        foot_mode == PigFoot::Static ? data.foot_static[i].R_lab_seg : data.foot[i].R_lab_seg;
    pig_side_angles(side, R_lab_progression, Rp, data.femur[i].R_lab_seg,
                    data.tibia_untorsioned[i].R_lab_seg, data.tibia[i].R_lab_seg, Rfoot,
                    data.angles_deg);
  }
}

// ---- progression frame -------------------------------------------------------------------

/// Snaps a direction to the lab's horizontal axes (section 8 step 4). In a Z-up lab (Vicon's):
/// X_p = (sign v_x, 0, 0) when |v_x| >= |v_y|, else (0, sign v_y, 0); Z_p = (0, 0, 1),
/// Y_p = Z_p x X_p. In a lab whose vertical is `up`, the same with the two lab axes
/// perpendicular to it (the lower-numbered one wins a tie) and Z_p = up, so that a trial and
/// its copy rotated into another lab give the same angles. NaN when v has no horizontal
/// component or is not finite.
inline Eigen::Matrix3d pig_progression_frame(const Eigen::Vector3d& v, const LabAxis& up = {}) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());
  const int h1 = up.axis == 0 ? 1 : 0, h2 = up.axis == 2 ? 1 : 2;  // the horizontal axes
  if (!v.allFinite() || (v[h1] == 0.0 && v[h2] == 0.0)) return R;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  if (std::abs(v[h1]) >= std::abs(v[h2]))
    x[h1] = v[h1] > 0 ? 1.0 : -1.0;
  else
    x[h2] = v[h2] > 0 ? 1.0 : -1.0;
  const Eigen::Vector3d z = up.vector();
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace gaitkin
