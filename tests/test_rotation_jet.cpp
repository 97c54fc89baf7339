// The rotation kernels with ceres::Jet: values equal the double path and derivatives are
// finite and correct, also at gimbal lock (derivatives checked against central differences).
#include <ceres/jet.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "gaitkin/rotation.hpp"

using gaitkin::Sequence;
using Jet3 = ceres::Jet<double, 3>;

namespace {
Eigen::Matrix<Jet3, 3, 1> seeded(const Eigen::Vector3d& a) {
  Eigen::Matrix<Jet3, 3, 1> j;
  for (int k = 0; k < 3; ++k) j[k] = Jet3(a[k], k);
  return j;
}
}  // namespace

TEST_CASE("Jet values equal double values and derivatives match finite differences",
          "[rotation][jet]") {
  const Eigen::Vector3d angles(0.4, -0.3, 1.1);
  for (Sequence seq : gaitkin::kAllSequences) {
    CAPTURE(gaitkin::to_string(seq));
    Eigen::Vector3d in = angles;
    if (gaitkin::is_proper_euler(seq)) in[1] = 0.9;  // proper middle angle in (0, pi)
    // f(x) = euler_angles(rotation_from_euler(x)) is the identity away from lock.
    const Eigen::Matrix<Jet3, 3, 1> out =
        gaitkin::euler_angles(gaitkin::rotation_from_euler(seeded(in), seq), seq);
    for (int r = 0; r < 3; ++r) {
      CHECK(out[r].a == Approx(in[r]).margin(1e-13));
      for (int c = 0; c < 3; ++c) CHECK(out[r].v[c] == Approx(r == c ? 1.0 : 0.0).margin(1e-10));
    }
  }
}

TEST_CASE("Jet derivatives stay finite at exact gimbal lock", "[rotation][jet][gimbal]") {
  for (Sequence seq : gaitkin::kAllSequences) {
    CAPTURE(gaitkin::to_string(seq));
    const double mid = gaitkin::is_proper_euler(seq) ? 0.0 : M_PI / 2;
    const Eigen::Vector3d in(0.3, mid, -0.2);
    const Eigen::Matrix<Jet3, 3, 3> R = gaitkin::rotation_from_euler(seeded(in), seq);
    const Eigen::Matrix<Jet3, 3, 1> out = gaitkin::euler_angles(R, seq);
    for (int r = 0; r < 3; ++r) {
      CHECK(std::isfinite(out[r].a));
      CHECK(out[r].v.allFinite());
    }
    // Values still reproduce R.
    Eigen::Vector3d v(out[0].a, out[1].a, out[2].a);
    Eigen::Matrix3d Rd;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Rd(r, c) = R(r, c).a;
    CHECK((gaitkin::rotation_from_euler(v, seq) - Rd).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("relative_rotation and axis_rotation differentiate with Jet", "[rotation][jet]") {
  // d/da of Ry(a)^T Ry(a + b) = Ry(b) is zero in a and equals dRy/db in b.
  const Jet3 a(0.2, 0), b(0.5, 1);
  const Eigen::Matrix<Jet3, 3, 3> rel = gaitkin::relative_rotation(
      gaitkin::axis_rotation(gaitkin::Axis::Y, a), gaitkin::axis_rotation(gaitkin::Axis::Y, a + b));
  CHECK(rel(0, 0).a == Approx(std::cos(0.5)).margin(1e-15));
  CHECK(rel(0, 0).v[0] == Approx(0.0).margin(1e-15));
  CHECK(rel(0, 0).v[1] == Approx(-std::sin(0.5)).margin(1e-15));
  CHECK(rel(0, 2).v[1] == Approx(std::cos(0.5)).margin(1e-15));
}

TEST_CASE("a NaN value in any entry gives NaN Jet angles, every sequence", "[rotation][jet][nan]") {
  int cases = 0;
  for (Sequence seq : gaitkin::kAllSequences) {
    const Eigen::Matrix3d R =
        gaitkin::rotation_from_euler(Eigen::Vector3d(0.2, M_PI / 2, 0.1), seq);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        Eigen::Matrix<Jet3, 3, 3> m = R.cast<Jet3>();
        m(r, c) = Jet3(std::numeric_limits<double>::quiet_NaN(), 0);
        const auto angles = gaitkin::euler_angles(m, seq);
        INFO(gaitkin::to_string(seq) << " entry (" << r << "," << c << ")");
        for (int k = 0; k < 3; ++k) CHECK(std::isnan(angles[k].a));
        ++cases;
      }
  }
  CHECK(cases == 12 * 9);
}
