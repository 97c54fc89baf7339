// Tests of rigid_fit.hpp: the hand-written 3x3 SVD behind the rigid fit against Eigen's
// JacobiSVD (an independent implementation, used here only), exact motions, coplanar and
// mirrored point sets, degenerate input.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <random>

#include "gaitkin/rigid_fit.hpp"

namespace {
// Kabsch with Eigen's JacobiSVD: the reference.
Eigen::Matrix3d reference_nearest_rotation(const Eigen::Matrix3d& M) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}
Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}
}  // namespace

TEST_CASE("nearest_rotation equals Kabsch by Eigen's JacobiSVD", "[rigid_fit]") {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::Matrix3d M;
    for (int k = 0; k < 9; ++k) M(k / 3, k % 3) = n(rng);
    if (trial % 4 == 1) M.col(2) = 0.3 * M.col(0) - 2.0 * M.col(1);  // rank 2
    if (trial % 4 == 2) M = random_rotation(rng) * Eigen::Vector3d(5, 1, 1e-3).asDiagonal();
    // det < 0 with distinct singular values (an orthogonal -R has no unique nearest rotation)
    if (trial % 4 == 3) M = -random_rotation(rng) * Eigen::Vector3d(3, 2, 1).asDiagonal();
    const Eigen::Matrix3d R = gaitkin::nearest_rotation(M);
    const Eigen::Matrix3d ref = reference_nearest_rotation(M);
    worst = std::max(worst, (R - ref).cwiseAbs().maxCoeff());
    CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-13);
    CHECK(R.determinant() == Approx(1.0).margin(1e-13));
  }
  INFO("largest entry difference against JacobiSVD: " << worst);
  // Both are accurate to rounding: measured 7.7e-15 over these 2000 matrices; the gate leaves
  // a factor of 13 for other compilers and flags.
  CHECK(worst < 1e-13);
}

TEST_CASE("fit_rigid_transform recovers exact motions, coplanar and general", "[rigid_fit]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-200.0, 200.0);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 3 + static_cast<std::size_t>(trial % 6);
    Eigen::Matrix3Xd from(3, static_cast<Eigen::Index>(n));
    for (Eigen::Index k = 0; k < from.cols(); ++k)
      from.col(k) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    if (trial % 2) from.row(2).setConstant(10.0);  // coplanar (as three markers always are)
    const Eigen::Matrix3d R = random_rotation(rng);
    const Eigen::Vector3d t(u(rng), u(rng), u(rng));
    const Eigen::Matrix3Xd to = (R * from).colwise() + t;
    const gaitkin::RigidTransform T = gaitkin::fit_rigid_transform(from, to);
    REQUIRE(T.valid());
    CHECK((T.R - R).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((T.t - t).cwiseAbs().maxCoeff() < 1e-9);
  }
}

TEST_CASE("fit_rigid_transform: weights, mirrored and degenerate sets", "[rigid_fit]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d from[4] = {{0, 0, 0}, {100, 0, 0}, {0, 50, 0}, {0, 0, 30}};
  Eigen::Vector3d to[4];
  for (int k = 0; k < 4; ++k) to[k] = from[k] + Eigen::Vector3d(1, 2, 3);
  to[3] = Eigen::Vector3d(500, 500, 500);  // an outlier with weight 0 does not count
  const double w[4] = {1, 1, 1, 0};
  const gaitkin::RigidTransform T = gaitkin::fit_rigid_transform(from, to, w, 4);
  REQUIRE(T.valid());
  CHECK((T.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((T.t - Eigen::Vector3d(1, 2, 3)).cwiseAbs().maxCoeff() < 1e-10);
  // A mirror image: the best proper rotation, never a reflection.
  Eigen::Vector3d mirrored[4];
  for (int k = 0; k < 4; ++k) mirrored[k] = Eigen::Vector3d(-from[k].x(), from[k].y(), from[k].z());
  const double w1[4] = {1, 1, 1, 1};
  const gaitkin::RigidTransform M = gaitkin::fit_rigid_transform(from, mirrored, w1, 4);
  REQUIRE(M.valid());
  CHECK(M.R.determinant() == Approx(1.0).margin(1e-12));
  // Collinear, too few, NaN, zero weights: NaN.
  Eigen::Vector3d line[3] = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  CHECK_FALSE(gaitkin::fit_rigid_transform(line, line, w1, 3).valid());
  CHECK_FALSE(gaitkin::fit_rigid_transform(from, to, w1, 2).valid());
  Eigen::Vector3d bad[4] = {from[0], from[1], from[2], Eigen::Vector3d(nan, 0, 0)};
  CHECK_FALSE(gaitkin::fit_rigid_transform(bad, to, w1, 4).valid());
  const double w0[4] = {0, 0, 0, 0};
  CHECK_FALSE(gaitkin::fit_rigid_transform(from, to, w0, 4).valid());
  CHECK(gaitkin::nearest_rotation(Eigen::Matrix3d::Constant(nan)).array().isNaN().all());
}
