/// @file rotation.hpp
/// Axis rotations, the twelve intrinsic Euler/Cardan sequences and the relative rotation of a
/// distal frame in a proximal one.
///
/// Conventions (docs/conventions.md): rotations are active and right-handed; a sequence is
/// intrinsic (rotating axes) and its angles come in the order of its letters, so for YXZ
/// R = Ry(a) Rx(b) Rz(c). YXZ is the clinical default: flexion about the proximal Y, then
/// ab/adduction about the floating X, then axial rotation about the distal Z. Angles are in
/// radians. Every kernel is templated on the scalar and calls sqrt/atan2/sin/cos unqualified,
/// so `ceres::Jet` passes through with finite derivatives, also at gimbal lock.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "gaitkin/detail/ascii.hpp"
#include "gaitkin/error.hpp"

namespace gaitkin {

/// A coordinate axis.
enum class Axis : int { X = 0, Y = 1, Z = 2 };

/// The twelve intrinsic rotation sequences: six Tait-Bryan (Cardan) and six proper Euler.
enum class Sequence {
  XYZ,
  XZY,
  YXZ,
  YZX,
  ZXY,
  ZYX,  // Tait-Bryan: three distinct axes
  XYX,
  XZX,
  YXY,
  YZY,
  ZXZ,
  ZYZ  // proper Euler: first and third axis equal
};

/// Every sequence, for loops and tests.
inline constexpr Sequence kAllSequences[] = {
    Sequence::XYZ, Sequence::XZY, Sequence::YXZ, Sequence::YZX, Sequence::ZXY, Sequence::ZYX,
    Sequence::XYX, Sequence::XZX, Sequence::YXY, Sequence::YZY, Sequence::ZXZ, Sequence::ZYZ};

/// The clinical default: flexion/extension, ab/adduction, internal/external rotation.
inline constexpr Sequence kClinicalSequence = Sequence::YXZ;

namespace detail {
struct SequenceAxes {
  int i, j, k;  // first, second, third axis index
};
/// Below this |cos| (Tait-Bryan) or |sin| (proper) of the middle angle, the first and third
/// angles are treated as locked. Inside the band the split convention costs at most about the
/// threshold in reconstruction error (1e-10 for double and Jet, 1e-6 for float); above it the
/// formulas reproduce R to rounding and Jet derivatives are bounded by 1 / threshold.
template <typename Scalar>
constexpr double gimbal_lock_threshold() {
  return std::is_same<Scalar, float>::value ? 1e-6 : 1e-10;
}

constexpr SequenceAxes sequence_axes(Sequence s) {
  switch (s) {
    case Sequence::XYZ:
      return {0, 1, 2};
    case Sequence::XZY:
      return {0, 2, 1};
    case Sequence::YXZ:
      return {1, 0, 2};
    case Sequence::YZX:
      return {1, 2, 0};
    case Sequence::ZXY:
      return {2, 0, 1};
    case Sequence::ZYX:
      return {2, 1, 0};
    case Sequence::XYX:
      return {0, 1, 0};
    case Sequence::XZX:
      return {0, 2, 0};
    case Sequence::YXY:
      return {1, 0, 1};
    case Sequence::YZY:
      return {1, 2, 1};
    case Sequence::ZXZ:
      return {2, 0, 2};
    case Sequence::ZYZ:
      return {2, 1, 2};
  }
  return {0, 1, 2};
}
}  // namespace detail

/// True for the six proper Euler sequences (first axis == third axis).
constexpr bool is_proper_euler(Sequence s) {
  return detail::sequence_axes(s).i == detail::sequence_axes(s).k;
}

/// The sequence's name, "YXZ" etc.
inline std::string to_string(Sequence s) {
  const auto a = detail::sequence_axes(s);
  const char n[] = {static_cast<char>('X' + a.i), static_cast<char>('X' + a.j),
                    static_cast<char>('X' + a.k), '\0'};
  return n;
}

/// Parses "YXZ" (case-insensitive); throws InvalidArgument for anything else.
inline Sequence sequence_from_string(const std::string& name) {
  const std::string up = detail::ascii_upper(name);
  for (Sequence s : kAllSequences)
    if (to_string(s) == up) return s;
  detail::throw_expected("rotation sequence",
                         "one of XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ",
                         "'" + name + "'");
}

namespace detail {
template <typename T>
using EnableIfNotEigen = std::enable_if_t<!std::is_base_of<Eigen::EigenBase<T>, T>::value, int>;

/// True for the scalars an angle can be: anything but an integer or bool (double, float,
/// long double, ceres::Jet). `deg_to_rad(90)` would otherwise deduce int and return 0.
template <typename Scalar>
inline constexpr bool kAngleScalar = !std::is_integral<Scalar>::value;
#define GAITKIN_REQUIRE_ANGLE_SCALAR(Scalar)                                                    \
  static_assert(::gaitkin::detail::kAngleScalar<Scalar>,                                        \
                "gaitkin: angles and rotations need a floating-point scalar (double, float or " \
                "ceres::Jet), got an integer type: write 90.0, not 90")
}  // namespace detail

/// Degrees to radians.
template <typename Scalar, detail::EnableIfNotEigen<Scalar> = 0>
Scalar deg_to_rad(const Scalar& deg) {
  GAITKIN_REQUIRE_ANGLE_SCALAR(Scalar);
  return deg * Scalar(M_PI / 180.0);
}
/// Radians to degrees.
template <typename Scalar, detail::EnableIfNotEigen<Scalar> = 0>
Scalar rad_to_deg(const Scalar& rad) {
  GAITKIN_REQUIRE_ANGLE_SCALAR(Scalar);
  return rad * Scalar(180.0 / M_PI);
}
/// Degrees to radians, element-wise on a fixed-size vector.
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime>
deg_to_rad(const Eigen::MatrixBase<Derived>& deg) {
  using Scalar = typename Derived::Scalar;
  GAITKIN_REQUIRE_ANGLE_SCALAR(Scalar);
  return deg * Scalar(M_PI / 180.0);
}
/// Radians to degrees, element-wise on a fixed-size vector.
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime>
rad_to_deg(const Eigen::MatrixBase<Derived>& rad) {
  using Scalar = typename Derived::Scalar;
  GAITKIN_REQUIRE_ANGLE_SCALAR(Scalar);
  return rad * Scalar(180.0 / M_PI);
}

/// Active right-handed rotation by `angle` (radians) about a coordinate axis.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> axis_rotation(Axis axis, const Scalar& angle) {
  GAITKIN_REQUIRE_ANGLE_SCALAR(Scalar);
  using std::cos;
  using std::sin;
  const Scalar c = cos(angle), s = sin(angle);
  const Scalar one(1), zero(0);
  Eigen::Matrix<Scalar, 3, 3> R;
  switch (axis) {
    case Axis::X:
      R << one, zero, zero, zero, c, -s, zero, s, c;
      break;
    case Axis::Y:
      R << c, zero, s, zero, one, zero, -s, zero, c;
      break;
    case Axis::Z:
      R << c, -s, zero, s, c, zero, zero, zero, one;
      break;
  }
  return R;
}

/// The rotation R = R_i(a0) R_j(a1) R_k(a2) of the intrinsic sequence `seq` (radians).
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 3> rotation_from_euler(
    const Eigen::MatrixBase<Derived>& angles, Sequence seq) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 3);
  GAITKIN_REQUIRE_ANGLE_SCALAR(typename Derived::Scalar);
  const auto a = detail::sequence_axes(seq);
  return axis_rotation(static_cast<Axis>(a.i), angles[0]) *
         axis_rotation(static_cast<Axis>(a.j), angles[1]) *
         axis_rotation(static_cast<Axis>(a.k), angles[2]);
}

/// Compile-time form of rotation_from_euler().
template <Sequence Seq, typename Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 3> rotation_from_euler(
    const Eigen::MatrixBase<Derived>& angles) {
  return rotation_from_euler(angles, Seq);
}

/// Angles (a0, a1, a2) in radians with R = R_i(a0) R_j(a1) R_k(a2) for the intrinsic
/// sequence `seq`.
///
/// Ranges: Tait-Bryan a0, a2 in [-pi, pi], a1 in [-pi/2, pi/2]; proper Euler a0, a2 in
/// [-pi, pi], a1 in [0, pi]. At gimbal lock (|cos a1| below 1e-10 for Tait-Bryan, |sin a1|
/// below it for proper Euler; 1e-6 for float) the first and third angle are not separable: gaitkin
/// then gives the whole rotation about the locked axis to the first angle and sets the third
/// to the value that reproduces R (zero at exact lock). Everywhere, the middle and third angles
/// are computed from the first so that rotation_from_euler() reproduces R to rounding, and
/// values and Jet derivatives stay finite. R must be a rotation matrix: this hot-path function does
/// not check (see euler_angles_checked()). A NaN entry gives NaN angles.
///
/// Formulas: Shoemake (1994), "Euler angle conversion", Graphics Gems IV, with the third
/// middle and third angle taken from M = R_i(a0)^T R as in Eigen's EulerAngles.
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 1> euler_angles(const Eigen::MatrixBase<Derived>& R,
                                                           Sequence seq) {
  EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(Derived, 3, 3);
  using Scalar = typename Derived::Scalar;
  GAITKIN_REQUIRE_ANGLE_SCALAR(Scalar);
  using std::abs;
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const auto ax = detail::sequence_axes(seq);
  const int i = ax.i, j = ax.j;
  const bool proper = ax.i == ax.k;
  // k: the axis not in {i, j}; s = +1 when (i, j, k) is a cyclic permutation of (x, y, z).
  const int k = 3 - i - j;
  const Scalar s = ((j - i + 3) % 3 == 1) ? Scalar(1) : Scalar(-1);
  const Scalar lock(detail::gimbal_lock_threshold<Scalar>());

  // First angle. Away from lock it comes from the entries that carry cos/sin of the middle
  // angle as a common factor; at lock (that factor ~ 0) only a0 +/- a2 is defined and gaitkin
  // takes a2 = 0: then column j of R is R_i(a0) e_j = cos a0 e_j + s sin a0 e_k.
  //
  // cos a0 and sin a0 are then needed below. Away from lock they are the ratios of the two
  // atan2 arguments to their length (no cos/sin call; the length is the |cos a1| or |sin a1|
  // common factor, bounded away from 0 there); at lock, or when that length is too small for a
  // matrix that is not quite a rotation, they come from cos/sin of a0.
  Scalar a0, c0, s0;
  Scalar y0, x0;  // atan2 arguments of a0
  bool away;
  if (!proper) {
    // R(j,k) = -s sin a0 cos a1, R(k,k) = cos a0 cos a1; cos a1 = |(R(i,i), R(i,j))|.
    const Scalar cb2 = R(i, i) * R(i, i) + R(i, j) * R(i, j);
    away = cb2 > lock * lock;
    y0 = away ? Scalar(-s * R(j, k)) : Scalar(s * R(k, j));
    x0 = away ? Scalar(R(k, k)) : Scalar(R(j, j));
  } else {
    // R(j,i) = sin a0 sin a1, R(k,i) = -s cos a0 sin a1; sin a1 = |(R(i,j), R(i,k))|.
    const Scalar sb2 = R(i, j) * R(i, j) + R(i, k) * R(i, k);
    away = sb2 > lock * lock;
    y0 = away ? Scalar(R(j, i)) : Scalar(s * R(k, j));
    x0 = away ? Scalar(-s * R(k, i)) : Scalar(R(j, j));
  }
  a0 = atan2(y0, x0);
  const Scalar h2 = y0 * y0 + x0 * x0;
  if (away && h2 > lock * lock) {
    const Scalar h = sqrt(h2);
    c0 = x0 / h;
    s0 = y0 / h;
  } else {
    c0 = cos(a0);
    s0 = sin(a0);
  }
  // Middle and third angle from M = R_i(a0)^T R = R_j(a1) R_k(a2), so that the three angles
  // reproduce R whatever rounding a0 carries (Eigen's EulerAngles uses the same idea). Rows of
  // M: M(j,.) = cos a0 R(j,.) + s sin a0 R(k,.), M(k,.) = cos a0 R(k,.) - s sin a0 R(j,.), and
  // M(i,.) = R(i,.). No square root: derivatives stay finite at lock.
  const Scalar m_jj = c0 * R(j, j) + s * s0 * R(k, j);
  Scalar a1, a2;
  if (!proper) {
    // Column k of R_j(a1) R_k(a2) is cos a1 e_k + s sin a1 e_i; row j is cos a2 e_j + s sin a2 e_i.
    const Scalar m_kk = c0 * R(k, k) - s * s0 * R(j, k);
    a1 = atan2(s * R(i, k), abs(m_kk));  // m_kk = cos a1 >= 0 up to rounding
    const Scalar m_ji = c0 * R(j, i) + s * s0 * R(k, i);
    a2 = atan2(s * m_ji, m_jj);
  } else {
    // Column i of R_j(a1) R_i(a2) is cos a1 e_i - s sin a1 e_k; row j is cos a2 e_j - s sin a2 e_k.
    const Scalar m_ki = c0 * R(k, i) - s * s0 * R(j, i);
    a1 = atan2(abs(m_ki), R(i, i));  // -s m_ki = sin a1 >= 0 up to rounding
    const Scalar m_jk = c0 * R(j, k) + s * s0 * R(k, k);
    a2 = atan2(-s * m_jk, m_jj);
  }
  // A NaN entry anywhere makes all three angles NaN. Without this, NaN in an entry that only
  // the lock test reads (R(i,j) for Tait-Bryan) makes that test false, and the lock branch
  // returns finite angles from the other entries. The sum of the nine entries is NaN exactly
  // when one is NaN (or +inf and -inf meet); for a Jet its value part decides.
  const Scalar sum = R.sum();
  if (!(sum == sum)) return Eigen::Matrix<Scalar, 3, 1>::Constant(sum);
  return {a0, a1, a2};
}

/// Compile-time form of euler_angles(): `euler_angles<Sequence::YXZ>(R)`.
template <Sequence Seq, typename Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 1> euler_angles(const Eigen::MatrixBase<Derived>& R) {
  return euler_angles(R, Seq);
}

/// The determinant of a 3x3 matrix by the triple product, written out: Eigen's
/// determinant() lives in <Eigen/LU>, which gaitkin's foundation headers do not include (a
/// program including only them must link).
template <typename Derived>
typename Derived::Scalar determinant3(const Eigen::MatrixBase<Derived>& M) {
  EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(Derived, 3, 3);
  return M(0, 0) * (M(1, 1) * M(2, 2) - M(1, 2) * M(2, 1)) -
         M(0, 1) * (M(1, 0) * M(2, 2) - M(1, 2) * M(2, 0)) +
         M(0, 2) * (M(1, 0) * M(2, 1) - M(1, 1) * M(2, 0));
}

/// Largest absolute entry of R^T R - I and |det R - 1|: how far R is from a rotation.
template <typename Derived>
double orthonormality_error(const Eigen::MatrixBase<Derived>& R) {
  EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(Derived, 3, 3);
  const Eigen::Matrix3d Rd = R.template cast<double>();
  const double e = (Rd.transpose() * Rd - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return std::max(e, std::abs(determinant3(Rd) - 1.0));
}

/// euler_angles() after checking that R is a rotation to `tolerance` (orthonormal with
/// determinant +1); throws InvalidArgument otherwise. A NaN entry gives NaN angles.
template <typename Derived>
Eigen::Vector3d euler_angles_checked(const Eigen::MatrixBase<Derived>& R, Sequence seq,
                                     double tolerance = 1e-6) {
  const Eigen::Matrix3d Rd = R.template cast<double>();
  if (!Rd.allFinite()) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  const double e = orthonormality_error(Rd);
  if (!(e <= tolerance))
    detail::throw_expected(
        "euler_angles_checked",
        detail::concat("a rotation matrix (orthonormality error <= ", tolerance, ")"),
        detail::concat("a matrix with error ", e));
  return euler_angles(Rd, seq);
}

/// Rotation of a distal frame expressed in a proximal frame: R_prox_dist = R_lab_prox^T *
/// R_lab_dist, where the columns of R_lab_X are frame X's axes in the lab. Its Euler angles
/// are the joint angles (Grood & Suntay 1983 for YXZ). The transpose of what the thesis
/// writes as F_distal F_proximal^T with frames as rows (docs/conventions.md).
template <typename DerivedP, typename DerivedD>
Eigen::Matrix<typename DerivedP::Scalar, 3, 3> relative_rotation(
    const Eigen::MatrixBase<DerivedP>& R_lab_prox, const Eigen::MatrixBase<DerivedD>& R_lab_dist) {
  EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(DerivedP, 3, 3);
  EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(DerivedD, 3, 3);
  return R_lab_prox.transpose() * R_lab_dist;
}

}  // namespace gaitkin
