/// @file pig/joint_centres.hpp
/// Joint centres from markers and anthropometric measurements, one function per published
/// method: the Davis et al. (1991) hip regression with Plug-in-Gait's constants, the
/// Harrington et al. (2007) hip regressions, the chord function for the knee and ankle
/// (Kadaba et al. 1990, as Plug-in-Gait uses it), the sacrum from the two PSIS markers; and the
/// spatial (included) angle between two link vectors.
///
/// Pelvis coordinates follow Plug-in-Gait (docs/conventions.md): origin at the ASIS midpoint,
/// X anterior, Y to the subject's left, Z up. Lengths in mm, angles in radians. Every function
/// is templated on the scalar and calls sqrt/atan2 unqualified, so `ceres::Jet` passes
/// through. Degenerate input (collinear points, an offset no shorter than the leg segment)
/// gives NaN, never a silently wrong point.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>

#include "gaitkin/segment_frame.hpp"
#include "gaitkin/side.hpp"

namespace gaitkin {

namespace detail {
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> nan_vector() {
  return Eigen::Matrix<Scalar, 3, 1>::Constant(Scalar(std::numeric_limits<double>::quiet_NaN()));
}
}  // namespace detail

/// Plug-in-Gait's constants for the Davis et al. (1991) hip regression (Vicon, Plug-in Gait
/// Reference Guide; confirmed against Nexus 2.6.1 in docs/plugin_gait_method.md section 3).
struct DavisHipConstants {
  double theta = 0.5;      ///< rad, Davis's theta (the paper gives 28.4 deg; PiG uses 0.5 rad)
  double beta = 0.314;     ///< rad, Davis's beta (18 deg)
  double c_slope = 0.115;  ///< C = c_slope * mean leg length + c_intercept (mm)
  double c_intercept = -15.3;
};

/// Plug-in-Gait's default ASIS-trochanter distance (mm) for a leg length (mm): 0.1288 LegLength
/// - 48.56 (Vicon, Plug-in Gait Reference Guide; Davis et al. 1991 regression).
template <typename Scalar>
Scalar pig_asis_trochanter_distance(const Scalar& leg_length) {
  return Scalar(0.1288) * leg_length - Scalar(48.56);
}

/// Hip joint centre in pelvis coordinates (mm), Davis, Ounpuu, Tyburski & Gage (1991), "A gait
/// analysis data collection and reduction technique", Hum Mov Sci 10:575-587, with
/// Plug-in-Gait's constants: C = 0.115 L - 15.3 with L the *mean* of the two leg lengths,
/// X = -(AT + r) cos(beta) + C cos(theta) sin(beta), Y = s (IAD/2 - C sin(theta)),
/// Z = -(AT + r) sin(beta) - C cos(theta) cos(beta); AT the side's ASIS-trochanter distance,
/// r the marker radius, IAD the inter-ASIS distance, s = +1 left, -1 right.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> davis_hip_centre(const Scalar& mean_leg_length,
                                             const Scalar& inter_asis_distance,
                                             const Scalar& asis_trochanter_distance,
                                             const Scalar& marker_radius, Side side,
                                             const DavisHipConstants& k = {}) {
  using std::cos;
  using std::sin;
  const Scalar C = Scalar(k.c_slope) * mean_leg_length + Scalar(k.c_intercept);
  const Scalar ct = Scalar(cos(k.theta)), st = Scalar(sin(k.theta));
  const Scalar cb = Scalar(cos(k.beta)), sb = Scalar(sin(k.beta));
  const Scalar at = asis_trochanter_distance + marker_radius;
  return {-at * cb + C * ct * sb,
          Scalar(side_sign(side)) * (inter_asis_distance / Scalar(2) - C * st),
          -at * sb - C * ct * cb};
}

/// Which of Harrington et al.'s (2007) regressions to use.
enum class HarringtonVariant {
  SingleVariable,  ///< x from PD, y (medio-lateral) from PW, z (vertical) from PW
  TwoVariable,     ///< x from PD, medio-lateral from PD and PW, vertical from PW and leg length
};

/// Hip joint centre in pelvis coordinates (mm), Harrington, Zavatsky, Lawson, Yuan & Theologis
/// (2007), "Prediction of the hip joint centre in adults, children, and patients with cerebral
/// palsy based on magnetic resonance imaging", J Biomech 40(3):595-602. Their regressions (mm,
/// their ISB axes renamed to Plug-in-Gait's: X anterior, Y left, Z up), PW the pelvis width
/// (inter-ASIS distance), PD the pelvis depth (ASIS midpoint to PSIS midpoint), LL the leg length:
/// single-variable X = -0.24 PD - 9.9, Y = s (0.33 PW + 7.3), Z = -0.30 PW - 10.9;
/// two-variable X = -0.24 PD - 9.9, Y = s (0.28 PD + 0.16 PW + 7.9),
/// Z = -0.16 PW - 0.04 LL - 7.1. No marker-radius correction (the regression is on the
/// marker-derived PW and PD). `leg_length` is used by the two-variable form only.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> harrington_hip_centre(
    const Scalar& pelvis_width, const Scalar& pelvis_depth, Side side,
    HarringtonVariant variant = HarringtonVariant::SingleVariable,
    const Scalar& leg_length = Scalar(0)) {
  const Scalar s(side_sign(side));
  const Scalar x = Scalar(-0.24) * pelvis_depth - Scalar(9.9);
  if (variant == HarringtonVariant::SingleVariable)
    return {x, s * (Scalar(0.33) * pelvis_width + Scalar(7.3)),
            Scalar(-0.30) * pelvis_width - Scalar(10.9)};
  return {x, s * (Scalar(0.28) * pelvis_depth + Scalar(0.16) * pelvis_width + Scalar(7.9)),
          Scalar(-0.16) * pelvis_width - Scalar(0.04) * leg_length - Scalar(7.1)};
}

/// The chord function (Kadaba et al. 1990; Vicon Plug-in Gait Reference Guide): the joint
/// centre J with |J - K| = offset, (J - K) perpendicular to (J - H), in the plane of W, H, K and
/// on the side of the line K-H opposite to W. K is the lateral joint marker (KNE, ANK), H the
/// proximal joint centre already known, W the wand marker (THI, TIB), offset = joint width / 2 +
/// marker radius. Closed form (docs/plugin_gait_method.md section 4): u = nrm(H - K),
/// n = nrm((W - K) x (H - K)), w = n x u, cos(phi) = offset / |H - K|,
/// J = K + offset (cos(phi) u + sin(phi) w). NaN when offset >= |H - K|, when the three points
/// are collinear (relative to 1e-9), or when an input is NaN.
template <typename DerivedW, typename DerivedH, typename DerivedK>
Eigen::Matrix<typename DerivedK::Scalar, 3, 1> chord_joint_centre(
    const Eigen::MatrixBase<DerivedW>& wand, const Eigen::MatrixBase<DerivedH>& proximal,
    const Eigen::MatrixBase<DerivedK>& lateral, const typename DerivedK::Scalar& offset) {
  using Scalar = typename DerivedK::Scalar;
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  using std::sqrt;
  const Vec kw = wand - lateral;
  const Vec kh = proximal - lateral;
  const Scalar d2 = kh.squaredNorm();
  const Vec nn = kw.cross(kh);
  const Scalar n2 = nn.squaredNorm();
  const Scalar tol(detail::frame_degeneracy_threshold<Scalar>());
  // Collinear when |kw x kh| <= tol |kw| |kh|; written without the square roots. NaN fails
  // every comparison and lands here too.
  if (!(n2 > tol * tol * kw.squaredNorm() * d2) || !(offset * offset < d2) || !(offset > Scalar(0)))
    return detail::nan_vector<Scalar>();
  const Scalar d = sqrt(d2);
  const Vec u = kh / d;
  const Vec w = (nn / sqrt(n2)).cross(u);
  const Scalar c = offset / d;
  const Scalar s = sqrt(Scalar(1) - c * c);
  return lateral + offset * (c * u + s * w);
}

/// The sacrum point when there is no SACR marker: the midpoint of LPSI and RPSI (Plug-in Gait
/// Reference Guide: "SACR ... or the midpoint of LPSI and RPSI").
template <typename DerivedL, typename DerivedR>
Eigen::Matrix<typename DerivedL::Scalar, 3, 1> sacrum_from_psis(
    const Eigen::MatrixBase<DerivedL>& lpsi, const Eigen::MatrixBase<DerivedR>& rpsi) {
  using Scalar = typename DerivedL::Scalar;
  return (lpsi + rpsi) / Scalar(2);
}

/// Spatial (included) angle in radians, in [0, pi], between two link vectors, e.g. thigh
/// (hip -> knee) and shank (knee -> ankle): atan2(|a x b|, a . b), accurate near 0 and pi
/// where acos(a.b / (|a| |b|)) loses half its digits. NaN when either vector is zero or not
/// finite. (The derivative is unbounded at exactly 0 and pi, as for any angle of two vectors.)
template <typename DerivedA, typename DerivedB>
typename DerivedA::Scalar included_angle(const Eigen::MatrixBase<DerivedA>& a,
                                         const Eigen::MatrixBase<DerivedB>& b) {
  using Scalar = typename DerivedA::Scalar;
  using std::atan2;
  using std::sqrt;
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedA, 3);
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedB, 3);
  if (!(a.squaredNorm() > Scalar(0)) || !(b.squaredNorm() > Scalar(0)) || !a.allFinite() ||
      !b.allFinite())
    return Scalar(std::numeric_limits<double>::quiet_NaN());
  const Eigen::Matrix<Scalar, 3, 1> c = a.cross(b);
  return atan2(sqrt(c.squaredNorm()), a.dot(b));
}

}  // namespace gaitkin
