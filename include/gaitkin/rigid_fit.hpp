/// @file rigid_fit.hpp
/// The least-squares rigid motion between two paired point sets (Kabsch 1976; Soderkvist &
/// Wedin 1993, J. Biomech. 26(12), eq. 10-13) and the nearest rotation to a matrix: the one
/// implementation used by the rigid-body gap fill, global optimisation's per-segment baseline
/// and the calibration of the Plug-in-Gait chain model.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <utility>

#include "gaitkin/error.hpp"
#include "gaitkin/rotation.hpp"

namespace gaitkin {

/// A rigid motion p' = R p + t.
struct RigidTransform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  /// True when R and t are finite (a degenerate point set gives NaN).
  bool valid() const { return R.allFinite() && t.allFinite(); }
};

namespace detail {
/// The nearest rotation to a 3x3 matrix M by its singular value decomposition M = U S V^T,
/// computed with one-sided Jacobi rotations (Hestenes 1958; Demmel & Veselic 1992, accurate to
/// rounding in the singular vectors): R = U diag(1, 1, d) V^T with d = +-1 making det R = +1
/// (the reflection correction of Kabsch 1976). `sv` receives the singular values, largest
/// first. For rank 2 (coplanar point sets) the third left vector is u1 x u2. Written out for
/// 3x3 instead of Eigen's JacobiSVD, whose instantiation costs about a second of compile time
/// in every file that includes this header (docs/performance.md); the result equals
/// JacobiSVD's to rounding (tests/test_rigid_fit.cpp).
inline Eigen::Matrix3d nearest_rotation_svd(const Eigen::Matrix3d& M, Eigen::Vector3d& sv) {
  using std::abs;
  using std::sqrt;
  Eigen::Matrix3d W = M, V = Eigen::Matrix3d::Identity();
  for (int sweep = 0; sweep < 60; ++sweep) {
    bool rotated = false;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        const double alpha = W.col(p).squaredNorm(), beta = W.col(q).squaredNorm();
        const double gamma = W.col(p).dot(W.col(q));
        if (!(abs(gamma) > 1e-15 * sqrt(alpha * beta))) continue;
        rotated = true;
        const double zeta = (beta - alpha) / (2.0 * gamma);
        const double t = (zeta >= 0 ? 1.0 : -1.0) / (abs(zeta) + sqrt(1.0 + zeta * zeta));
        const double c = 1.0 / sqrt(1.0 + t * t), s = c * t;
        for (Eigen::Matrix3d* X : {&W, &V}) {
          const Eigen::Vector3d xp = X->col(p), xq = X->col(q);
          X->col(p) = c * xp - s * xq;
          X->col(q) = s * xp + c * xq;
        }
      }
    if (!rotated) break;
  }
  // Columns of W are U S; order them by singular value, largest first.
  int order[3] = {0, 1, 2};
  const Eigen::Vector3d n(W.col(0).norm(), W.col(1).norm(), W.col(2).norm());
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (n[order[j]] > n[order[i]]) std::swap(order[i], order[j]);
  Eigen::Matrix3d U, Vs;
  for (int k = 0; k < 3; ++k) {
    sv[k] = n[order[k]];
    Vs.col(k) = V.col(order[k]);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!(sv[1] > 0.0) || !M.allFinite()) return Eigen::Matrix3d::Constant(nan);
  U.col(0) = W.col(order[0]) / sv[0];
  U.col(1) = W.col(order[1]) / sv[1];
  // u3 = u1 x u2 makes U right-handed; it is +-(the third left singular vector), and either
  // way Kabsch's R = U diag(1, 1, sign(det U det V)) V^T becomes U diag(1, 1, det V) V^T.
  U.col(2) << U(1, 0) * U(2, 1) - U(2, 0) * U(1, 1), U(2, 0) * U(0, 1) - U(0, 0) * U(2, 1),
      U(0, 0) * U(1, 1) - U(1, 0) * U(0, 1);
  const double d = determinant3(Vs) < 0.0 ? -1.0 : 1.0;
  return U * Eigen::Vector3d(1.0, 1.0, d).asDiagonal() * Vs.transpose();
}
}  // namespace detail

/// The rotation nearest to `M` in the Frobenius norm (polar decomposition by SVD, det +1).
inline Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& M) {
  Eigen::Vector3d sv;
  return detail::nearest_rotation_svd(M, sv);
}

namespace detail {
/// fit_rigid_transform() on paired columns, weights `w` (nullptr: all 1).
inline RigidTransform fit_rigid_columns(const Eigen::Ref<const Eigen::Matrix3Xd>& from,
                                        const Eigen::Ref<const Eigen::Matrix3Xd>& to,
                                        const double* w) {
  RigidTransform T;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  T.R.setConstant(nan);
  T.t.setConstant(nan);
  const Eigen::Index n = from.cols();
  if (n < 3) return T;
  const auto weight = [&](Eigen::Index k) { return w ? w[k] : 1.0; };
  double wsum = 0.0;
  Eigen::Vector3d cf = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
  for (Eigen::Index k = 0; k < n; ++k) {
    wsum += weight(k);
    cf += weight(k) * from.col(k);
    ct += weight(k) * to.col(k);
  }
  if (!(wsum > 0.0) || !cf.allFinite() || !ct.allFinite()) return T;
  cf /= wsum;
  ct /= wsum;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (Eigen::Index k = 0; k < n; ++k)
    C += weight(k) * (to.col(k) - ct) * (from.col(k) - cf).transpose();
  Eigen::Vector3d sv;
  const Eigen::Matrix3d R = nearest_rotation_svd(C, sv);
  if (!(sv[1] > 1e-9 * sv[0])) return T;
  T.R = R;
  T.t = ct - T.R * cf;
  return T;
}
}  // namespace detail

/// The weighted least-squares rigid motion with to[k] ~ R from[k] + t over `n` point pairs
/// with weights `w` (w[k] >= 0, not all 0), by the SVD of the weighted cross-covariance
/// C = sum w (to - c_to)(from - c_from)^T with the reflection corrected (Soderkvist & Wedin
/// 1993, eq. 10-13). NaN when n < 3, a point is non-finite, the weights sum to 0, or the
/// points are (nearly) collinear: second singular value of C below 1e-9 of the first. No heap
/// allocation.
inline RigidTransform fit_rigid_transform(const Eigen::Vector3d* from, const Eigen::Vector3d* to,
                                          const double* w, std::size_t n) {
  const auto cols = static_cast<Eigen::Index>(n);
  if (n == 0) return detail::fit_rigid_columns(Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0), w);
  return detail::fit_rigid_columns(Eigen::Map<const Eigen::Matrix3Xd>(from[0].data(), 3, cols),
                                   Eigen::Map<const Eigen::Matrix3Xd>(to[0].data(), 3, cols), w);
}

/// The unweighted rigid motion mapping the columns of `from` onto those of `to` (3 x N, N >= 3,
/// columns paired), as above with unit weights. Throws InvalidArgument when the counts differ
/// or N < 3; NaN for non-finite or collinear points.
inline RigidTransform fit_rigid_transform(const Eigen::Matrix3Xd& from,
                                          const Eigen::Matrix3Xd& to) {
  detail::check_size("fit_rigid_transform point count", from.cols(), to.cols());
  if (from.cols() < 3)
    detail::throw_expected("fit_rigid_transform points", "at least 3", from.cols());
  return detail::fit_rigid_columns(from, to, nullptr);
}

}  // namespace gaitkin
