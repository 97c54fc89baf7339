/// @file rigid_fit.hpp
/// The least-squares rigid motion between two paired point sets (Kabsch 1976; Soderkvist &
/// Wedin 1993, J. Biomech. 26(12), eq. 10-13) and the nearest rotation to a matrix: the one
/// implementation used by the rigid-body gap fill, global optimisation's per-segment baseline
/// and the calibration of the Plug-in-Gait chain model.
#pragma once

#include <Eigen/Core>
#include <Eigen/SVD>

#include <cstddef>
#include <limits>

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
/// R = U diag(1, 1, det(U V^T)) V^T from the SVD of `M` (the reflection corrected).
inline Eigen::Matrix3d rotation_from_svd(const Eigen::JacobiSVD<Eigen::Matrix3d>& svd) {
  const Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
  const Eigen::Vector3d d(1.0, 1.0, determinant3(U * V.transpose()) < 0.0 ? -1.0 : 1.0);
  return U * d.asDiagonal() * V.transpose();
}
}  // namespace detail

/// The rotation nearest to `M` in the Frobenius norm (polar decomposition by SVD, det +1).
inline Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& M) {
  return detail::rotation_from_svd(
      Eigen::JacobiSVD<Eigen::Matrix3d>(M, Eigen::ComputeFullU | Eigen::ComputeFullV));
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
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sv = svd.singularValues();
  if (!(sv[1] > 1e-9 * sv[0])) return T;
  T.R = rotation_from_svd(svd);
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
