/// @file kinect/camera.hpp
/// Pinhole camera with skew and Brown-Conrady distortion (radial k1, k2, k3; tangential p1, p2),
/// in OpenCV's convention: projection (3-D point in the camera frame to pixel) and
/// back-projection (pixel plus depth to 3-D) with an exact iterative undistortion, the thesis's
/// one-step Eq. 3.2 "correction" as an explicitly named alternative, and the distortion
/// fold-over beyond which a pixel has no inverse.
///
/// Camera frame (docs/kinect.md): X to the right in the image, Y down, Z forward along the
/// optical axis, millimetres. Pixels: u is the column, v the row, (0, 0) the centre of the
/// top-left pixel. With x = X/Z, y = Y/Z, r^2 = x^2 + y^2:
///
///     x_d = x (1 + k1 r^2 + k2 r^4 + k3 r^6) + 2 p1 x y + p2 (r^2 + 2 x^2)
///     y_d = y (1 + k1 r^2 + k2 r^4 + k3 r^6) + p1 (r^2 + 2 y^2) + 2 p2 x y
///     u = fx x_d + skew y_d + cx,   v = fy y_d + cy
///
/// (Brown 1966, Conrady 1919; OpenCV calib3d, MATLAB's toolbox with its transposed K.)
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "gaitkin/error.hpp"

namespace gaitkin {

/// Intrinsic parameters of a pinhole camera with distortion, as a calibration toolbox gives
/// them: focal lengths and principal point in pixels, skew (u = fx x + skew y + cx), the
/// Brown-Conrady coefficients and the image size in pixels.
struct CameraIntrinsics {
  double fx = 1.0, fy = 1.0;  ///< focal lengths (px)
  double cx = 0.0, cy = 0.0;  ///< principal point (px), (0, 0) = centre of the top-left pixel
  double skew = 0.0;          ///< skew coefficient (px)
  double k1 = 0.0, k2 = 0.0, k3 = 0.0;  ///< radial distortion
  double p1 = 0.0, p2 = 0.0;            ///< tangential distortion
  int width = 0, height = 0;            ///< image size (px)

  /// Throws InvalidArgument unless the focal lengths are positive, every value finite and the
  /// size positive.
  void validate() const {
    const double all[] = {fx, fy, cx, cy, skew, k1, k2, k3, p1, p2};
    for (double v : all)
      if (!std::isfinite(v))
        detail::throw_expected("CameraIntrinsics", "finite parameters", "a non-finite value");
    if (!(fx > 0.0) || !(fy > 0.0))
      detail::throw_expected("CameraIntrinsics focal length", "fx, fy > 0",
                             detail::concat(fx, ", ", fy));
    if (width <= 0 || height <= 0)
      detail::throw_expected("CameraIntrinsics image size", "width, height > 0",
                             detail::concat(width, "x", height));
  }
};

/// The Kinect v2 IR (and depth) camera as the thesis calibrated it (Table 3.1, MATLAB
/// calibration toolbox): fx 377.5511, fy 377.6204, cx 258.6627, cy 203.2391, k1 0.2093,
/// k2 -0.4019, k3 -0.1426, no tangential distortion, no skew; 512 x 424 pixels.
inline CameraIntrinsics kinect_v2_ir_intrinsics() {
  CameraIntrinsics c;
  c.fx = 377.5511;
  c.fy = 377.6204;
  c.cx = 258.6627;
  c.cy = 203.2391;
  c.k1 = 0.2093;
  c.k2 = -0.4019;
  c.k3 = -0.1426;
  c.width = 512;
  c.height = 424;
  return c;
}

/// How back-projection removes the lens distortion.
enum class Undistortion {
  /// Solve distort(x) = x_d exactly (Newton iteration to rounding); pixels beyond the fold-over
  /// have no solution and back-project to NaN. gaitkin's default.
  Exact,
  /// The thesis's Eq. 3.2: the distortion polynomial evaluated once at the *distorted* point
  /// and applied as a "correction", x_c = x_d (1 + k1 r_d^2 + k2 r_d^4 + k3 r_d^6) + tangential
  /// terms. It is not an inverse (it moves points the wrong way for k1 > 0); kept only to
  /// reproduce the thesis. Error table in docs/kinect.md.
  ThesisEq32,
};

/// Applies Brown-Conrady distortion to normalised undistorted coordinates (x, y) = (X/Z, Y/Z).
template <typename Scalar>
Eigen::Matrix<Scalar, 2, 1> distort_normalized(const CameraIntrinsics& c,
                                               const Eigen::Matrix<Scalar, 2, 1>& xy) {
  const Scalar x = xy[0], y = xy[1];
  const Scalar r2 = x * x + y * y;
  const Scalar radial = Scalar(1) + r2 * (Scalar(c.k1) + r2 * (Scalar(c.k2) + r2 * Scalar(c.k3)));
  return Eigen::Matrix<Scalar, 2, 1>(
      x * radial + Scalar(2 * c.p1) * x * y + Scalar(c.p2) * (r2 + Scalar(2) * x * x),
      y * radial + Scalar(c.p1) * (r2 + Scalar(2) * y * y) + Scalar(2 * c.p2) * x * y);
}

/// Pixel of normalised distorted coordinates: u = fx x_d + skew y_d + cx, v = fy y_d + cy.
template <typename Scalar>
Eigen::Matrix<Scalar, 2, 1> pixel_from_normalized(const CameraIntrinsics& c,
                                                  const Eigen::Matrix<Scalar, 2, 1>& xy_d) {
  return Eigen::Matrix<Scalar, 2, 1>(
      Scalar(c.fx) * xy_d[0] + Scalar(c.skew) * xy_d[1] + Scalar(c.cx),
      Scalar(c.fy) * xy_d[1] + Scalar(c.cy));
}

/// Normalised distorted coordinates of a pixel (the inverse of pixel_from_normalized()).
inline Eigen::Vector2d normalized_from_pixel(const CameraIntrinsics& c, const Eigen::Vector2d& uv) {
  const double y = (uv[1] - c.cy) / c.fy;
  return Eigen::Vector2d((uv[0] - c.cx - c.skew * y) / c.fx, y);
}

/// Projects a point of the camera frame (any length unit) to its pixel, with distortion.
/// NaN when the point is not in front of the camera (Z <= 0) or not finite.
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 2, 1> project(const CameraIntrinsics& c,
                                                      const Eigen::MatrixBase<Derived>& p_cam) {
  using Scalar = typename Derived::Scalar;
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 3);
  if (!(p_cam[2] > Scalar(0)))
    return Eigen::Matrix<Scalar, 2, 1>::Constant(Scalar(std::numeric_limits<double>::quiet_NaN()));
  const Eigen::Matrix<Scalar, 2, 1> xy(p_cam[0] / p_cam[2], p_cam[1] / p_cam[2]);
  return pixel_from_normalized(c, distort_normalized(c, xy));
}

/// A calibrated camera: the intrinsics plus the radial fold-over, computed once.
///
/// The radial map r -> r_d = r (1 + k1 r^2 + k2 r^4 + k3 r^6) is increasing from r = 0 up to
/// the first zero of its derivative 1 + 3 k1 r^2 + 5 k2 r^4 + 7 k3 r^6, `fold_over_radius()`;
/// there it reaches `max_distorted_radius()` and then turns back. Undistorted points beyond
/// the fold-over are not part of the model's image, and distorted radii above the maximum have
/// no preimage at all: back-projection reports both as invalid (NaN). For the thesis's Kinect
/// intrinsics the fold-over is at r = 0.854 and r_d = 0.7546, about 285 px from the principal
/// point, so the four image corners have no inverse.
class Camera {
 public:
  /// Builds the camera; throws InvalidArgument if the intrinsics are invalid.
  explicit Camera(const CameraIntrinsics& intrinsics) : c_(intrinsics) {
    c_.validate();
    compute_fold_over();
  }

  /// The intrinsics.
  const CameraIntrinsics& intrinsics() const noexcept { return c_; }
  /// Undistorted normalised radius of the radial fold-over (+infinity when there is none).
  double fold_over_radius() const noexcept { return r_fold_; }
  /// Largest distorted normalised radius the radial model produces (+infinity when unbounded).
  double max_distorted_radius() const noexcept { return rd_max_; }

  /// Pixel of a camera-frame point; see gaitkin::project().
  template <typename Derived>
  Eigen::Matrix<typename Derived::Scalar, 2, 1> project(
      const Eigen::MatrixBase<Derived>& p_cam) const {
    return gaitkin::project(c_, p_cam);
  }

  /// Normalised undistorted coordinates (X/Z, Y/Z) of a pixel. Exact: Newton's method on the
  /// full model, seeded by the radial-only inverse, converged to rounding (|distort(x) - x_d|
  /// below 1e-13); NaN when the pixel is beyond the fold-over (no solution inside it) or not
  /// finite. ThesisEq32: the thesis's one-step formula, never NaN for a finite pixel.
  Eigen::Vector2d undistort(const Eigen::Vector2d& uv,
                            Undistortion method = Undistortion::Exact) const {
    const Eigen::Vector2d xd = normalized_from_pixel(c_, uv);
    if (!xd.allFinite()) return nan2();
    if (method == Undistortion::ThesisEq32) return thesis_eq32(xd);
    return undistort_exact(xd);
  }

  /// True when the pixel has an exact inverse (lies inside the fold-over).
  bool invertible(const Eigen::Vector2d& uv) const { return undistort(uv).allFinite(); }

  /// Back-projects a pixel with its depth along the optical axis (Z, in the unit wanted for the
  /// result; the Kinect's depth image is in mm) to the camera frame: Z (x, y, 1) with (x, y)
  /// from undistort(). NaN when the pixel has no inverse or the depth is not positive.
  Eigen::Vector3d back_project(const Eigen::Vector2d& uv, double depth,
                               Undistortion method = Undistortion::Exact) const {
    if (!(depth > 0.0) || !std::isfinite(depth))
      return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    const Eigen::Vector2d xy = undistort(uv, method);
    return Eigen::Vector3d(depth * xy[0], depth * xy[1], depth);
  }

 private:
  static Eigen::Vector2d nan2() {
    return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  }

  double radial(double r2) const { return 1.0 + r2 * (c_.k1 + r2 * (c_.k2 + r2 * c_.k3)); }
  // d(r f(r))/dr as a function of s = r^2.
  double radial_slope(double s) const {
    return 1.0 + s * (3.0 * c_.k1 + s * (5.0 * c_.k2 + s * 7.0 * c_.k3));
  }

  void compute_fold_over() {
    // The slope is a cubic in s = r^2 that is 1 at s = 0: find its first positive root by a
    // scan then bisection. Radii beyond 10 (84 degrees off axis) are irrelevant for any lens
    // this model describes; no root there means no fold-over.
    constexpr double kMaxS = 100.0;
    constexpr int kSteps = 10000;
    r_fold_ = std::numeric_limits<double>::infinity();
    rd_max_ = std::numeric_limits<double>::infinity();
    double prev = 0.0;
    for (int i = 1; i <= kSteps; ++i) {
      const double s = kMaxS * i / kSteps;
      if (radial_slope(s) <= 0.0) {
        double lo = prev, hi = s;
        for (int k = 0; k < 200 && hi - lo > 1e-17 * hi; ++k) {
          const double mid = 0.5 * (lo + hi);
          (radial_slope(mid) > 0.0 ? lo : hi) = mid;
        }
        r_fold_ = std::sqrt(lo);
        rd_max_ = r_fold_ * radial(lo);
        return;
      }
      prev = s;
    }
  }

  Eigen::Vector2d thesis_eq32(const Eigen::Vector2d& xd) const {
    // Eq. 3.2 evaluated at the distorted point, in normalised coordinates.
    const double x = xd[0], y = xd[1], r2 = x * x + y * y;
    const double f = radial(r2);
    return Eigen::Vector2d(x * f + 2.0 * c_.p1 * x * y + c_.p2 * (r2 + 2.0 * x * x),
                           y * f + c_.p1 * (r2 + 2.0 * y * y) + 2.0 * c_.p2 * x * y);
  }

  Eigen::Vector2d undistort_exact(const Eigen::Vector2d& xd) const {
    using std::abs;
    const double rd = xd.norm();
    if (rd == 0.0) return Eigen::Vector2d(0, 0);  // distort(0) = 0 for every model
    // Seed: the radial-only inverse, r in [0, r_fold) with r f(r) = r_d (monotonic there),
    // by safeguarded Newton. Without tangential terms this is already the answer.
    const bool tangential = c_.p1 != 0.0 || c_.p2 != 0.0;
    if (!tangential && !(rd < rd_max_)) return nan2();
    double r = std::min(rd, 0.999 * r_fold_);
    if (rd < rd_max_) {
      double lo = 0.0, hi = std::isfinite(r_fold_) ? r_fold_ : std::max(2.0 * rd, 1.0);
      while (!std::isfinite(r_fold_) && hi * radial(hi * hi) < rd) hi *= 2.0;
      for (int it = 0; it < 100; ++it) {
        const double g = r * radial(r * r) - rd;
        if (g > 0.0)
          hi = r;
        else
          lo = r;
        const double slope = radial_slope(r * r);
        double next = slope > 0.0 ? r - g / slope : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (abs(next - r) <= 1e-17 + 1e-16 * r) {
          r = next;
          break;
        }
        r = next;
      }
    }
    const Eigen::Vector2d seed = xd * (r / rd);
    if (!tangential) return valid(seed, xd) ? seed : nan2();
    return newton(seed, xd);
  }

  // Full 2-D Newton on distort(x) = xd from `x`; NaN unless it converges inside the fold-over.
  Eigen::Vector2d newton(Eigen::Vector2d x, const Eigen::Vector2d& xd) const {
    for (int it = 0; it < 50; ++it) {
      const Eigen::Vector2d res = distort_normalized(c_, x) - xd;
      if (res.norm() < 1e-16) break;
      const Eigen::Matrix2d J = jacobian(x);
      const double det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
      if (!(std::abs(det) > 1e-300)) return nan2();
      const Eigen::Vector2d step((J(1, 1) * res[0] - J(0, 1) * res[1]) / det,
                                 (J(0, 0) * res[1] - J(1, 0) * res[0]) / det);
      x -= step;
      if (!x.allFinite()) return nan2();
      if (step.norm() < 1e-17) break;
    }
    return valid(x, xd) ? x : nan2();
  }

  bool valid(const Eigen::Vector2d& x, const Eigen::Vector2d& xd) const {
    if (!x.allFinite()) return false;
    if (!(x.norm() < r_fold_)) return false;
    const Eigen::Matrix2d J = jacobian(x);
    if (!(J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0) > 0.0)) return false;
    return (distort_normalized(c_, x) - xd).norm() < 1e-13;
  }

  Eigen::Matrix2d jacobian(const Eigen::Vector2d& xy) const {
    const double x = xy[0], y = xy[1], r2 = x * x + y * y;
    const double f = radial(r2);
    const double df = c_.k1 + r2 * (2.0 * c_.k2 + r2 * 3.0 * c_.k3);  // d f / d(r^2)
    Eigen::Matrix2d J;
    J(0, 0) = f + 2.0 * x * x * df + 2.0 * c_.p1 * y + 6.0 * c_.p2 * x;
    J(0, 1) = 2.0 * x * y * df + 2.0 * c_.p1 * x + 2.0 * c_.p2 * y;
    J(1, 0) = 2.0 * x * y * df + 2.0 * c_.p1 * x + 2.0 * c_.p2 * y;
    J(1, 1) = f + 2.0 * y * y * df + 6.0 * c_.p1 * y + 2.0 * c_.p2 * x;
    return J;
  }

  CameraIntrinsics c_;
  double r_fold_ = 0.0;
  double rd_max_ = 0.0;
};

}  // namespace gaitkin
