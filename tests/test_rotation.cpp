// Tests of include/gaitkin/rotation.hpp for double and float: round trips for all twelve
// sequences, scipy reference angles (tests/data/refvectors), hand-worked cases, gimbal lock
// and non-rotation input.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <random>

#include "gaitkin/rotation.hpp"

using gaitkin::Axis;
using gaitkin::Sequence;

namespace {

nlohmann::json load_json(const std::string& name) {
  std::ifstream in(std::string(GAITKIN_TEST_DATA_DIR) + "/refvectors/" + name);
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}

Eigen::Matrix3d matrix_from_json(const nlohmann::json& m) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = m.at(r).at(c).get<double>();
  return R;
}

// Smallest difference between two angles, modulo 2 pi.
double angle_diff(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> random_rotation(std::mt19937& rng) {
  // A uniformly random unit quaternion (Shoemake 1992), built in double then cast.
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double u1 = u(rng), u2 = u(rng), u3 = u(rng);
  const Eigen::Quaterniond q(
      std::sqrt(u1) * std::cos(2 * M_PI * u3), std::sqrt(1 - u1) * std::sin(2 * M_PI * u2),
      std::sqrt(1 - u1) * std::cos(2 * M_PI * u2), std::sqrt(u1) * std::sin(2 * M_PI * u3));
  return q.toRotationMatrix().cast<Scalar>();
}

}  // namespace

TEST_CASE("axis rotations are the textbook matrices", "[rotation]") {
  const double a = 0.3, c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, c, -s, 0, s, c;
  Ry << c, 0, s, 0, 1, 0, -s, 0, c;
  Rz << c, -s, 0, s, c, 0, 0, 0, 1;
  CHECK(gaitkin::axis_rotation(Axis::X, a).isApprox(Rx, 1e-15));
  CHECK(gaitkin::axis_rotation(Axis::Y, a).isApprox(Ry, 1e-15));
  CHECK(gaitkin::axis_rotation(Axis::Z, a).isApprox(Rz, 1e-15));
  // Right-handed: a quarter turn about Z takes X to Y.
  const Eigen::Vector3d y = gaitkin::axis_rotation(Axis::Z, M_PI / 2) * Eigen::Vector3d::UnitX();
  CHECK(y.isApprox(Eigen::Vector3d::UnitY(), 1e-15));
}

TEST_CASE("sequence names parse and print", "[rotation]") {
  for (Sequence s : gaitkin::kAllSequences)
    CHECK(gaitkin::sequence_from_string(gaitkin::to_string(s)) == s);
  CHECK(gaitkin::sequence_from_string("yxz") == Sequence::YXZ);
  CHECK(gaitkin::to_string(Sequence::ZXZ) == "ZXZ");
  CHECK(gaitkin::is_proper_euler(Sequence::ZXZ));
  CHECK_FALSE(gaitkin::is_proper_euler(Sequence::YXZ));
  CHECK_THROWS_AS(gaitkin::sequence_from_string("YYZ"), gaitkin::InvalidArgument);
}

TEST_CASE("hand-worked clinical cases in YXZ", "[rotation]") {
  SECTION("pure flexion of 30 deg is (30, 0, 0)") {
    const Eigen::Matrix3d R = gaitkin::axis_rotation(Axis::Y, gaitkin::deg_to_rad(30.0));
    const Eigen::Vector3d a = gaitkin::rad_to_deg(gaitkin::euler_angles(R, Sequence::YXZ));
    CHECK(a[0] == Approx(30.0).margin(1e-12));
    CHECK(a[1] == Approx(0.0).margin(1e-12));
    CHECK(a[2] == Approx(0.0).margin(1e-12));
  }
  SECTION("pure adduction and pure rotation land in their own slot") {
    const Eigen::Vector3d b = gaitkin::rad_to_deg(gaitkin::euler_angles<Sequence::YXZ>(
        gaitkin::axis_rotation(Axis::X, gaitkin::deg_to_rad(-12.5))));
    CHECK(b[0] == Approx(0.0).margin(1e-12));
    CHECK(b[1] == Approx(-12.5).margin(1e-12));
    CHECK(b[2] == Approx(0.0).margin(1e-12));
    const Eigen::Vector3d c = gaitkin::rad_to_deg(gaitkin::euler_angles<Sequence::YXZ>(
        gaitkin::axis_rotation(Axis::Z, gaitkin::deg_to_rad(40.0))));
    CHECK(c[2] == Approx(40.0).margin(1e-12));
    CHECK(c.head<2>().norm() == Approx(0.0).margin(1e-12));
  }
  SECTION("a composed Ry(20) Rx(10) Rz(-5) comes back in order") {
    const Eigen::Vector3d in(20.0, 10.0, -5.0);
    const Eigen::Matrix3d R = gaitkin::axis_rotation(Axis::Y, gaitkin::deg_to_rad(20.0)) *
                              gaitkin::axis_rotation(Axis::X, gaitkin::deg_to_rad(10.0)) *
                              gaitkin::axis_rotation(Axis::Z, gaitkin::deg_to_rad(-5.0));
    const Eigen::Vector3d out = gaitkin::rad_to_deg(gaitkin::euler_angles(R, Sequence::YXZ));
    CHECK((out - in).norm() < 1e-12);
    CHECK(gaitkin::rotation_from_euler(gaitkin::deg_to_rad(in), Sequence::YXZ).isApprox(R, 1e-15));
  }
}

TEMPLATE_TEST_CASE("round trips over random rotations for every sequence", "[rotation]", double,
                   float) {
  using Scalar = TestType;
  const double tol = std::is_same<Scalar, float>::value ? 2e-6 : 1e-13;
  std::mt19937 rng(1234);
  const int n = 2000;
  for (Sequence seq : gaitkin::kAllSequences) {
    CAPTURE(gaitkin::to_string(seq));
    double worst = 0;
    for (int t = 0; t < n; ++t) {
      const Eigen::Matrix<Scalar, 3, 3> R = random_rotation<Scalar>(rng);
      const Eigen::Matrix<Scalar, 3, 1> a = gaitkin::euler_angles(R, seq);
      // Documented ranges.
      REQUIRE(std::abs(a[0]) <= Scalar(M_PI) * Scalar(1 + 1e-7));
      REQUIRE(std::abs(a[2]) <= Scalar(M_PI) * Scalar(1 + 1e-7));
      if (gaitkin::is_proper_euler(seq)) {
        REQUIRE(a[1] >= Scalar(0));
        REQUIRE(a[1] <= Scalar(M_PI) * Scalar(1 + 1e-7));
      } else {
        REQUIRE(std::abs(a[1]) <= Scalar(M_PI / 2) * Scalar(1 + 1e-7));
      }
      const Eigen::Matrix<Scalar, 3, 3> back = gaitkin::rotation_from_euler(a, seq);
      worst = std::max(worst, static_cast<double>((back - R).cwiseAbs().maxCoeff()));
    }
    CHECK(worst < tol);
  }
}

TEST_CASE("angles equal scipy's for YXZ, XYZ and ZXY (shared reference vectors)", "[rotation]") {
  // tests/data/refvectors/euler.json: scipy 1.10.1 Rotation.as_euler, intrinsic upper-case names.
  const nlohmann::json ref = load_json("euler.json");
  int compared = 0;
  for (const auto& c : ref.at("cases")) {
    const std::string name = c.at("name");
    if (name.rfind("random", 0) != 0) continue;  // gimbal cases: see the next test
    const Eigen::Matrix3d R = matrix_from_json(c.at("matrix"));
    for (const char* seq_name : {"YXZ", "XYZ", "ZXY"}) {
      CAPTURE(name, seq_name);
      const Sequence seq = gaitkin::sequence_from_string(seq_name);
      const auto& expected = c.at(seq_name).at("intrinsic_rad");
      const Eigen::Vector3d a = gaitkin::euler_angles(R, seq);
      for (int k = 0; k < 3; ++k) CHECK(angle_diff(a[k], expected.at(k).get<double>()) < 1e-12);
      ++compared;
    }
  }
  CHECK(compared >= 3 * 10);
}

TEST_CASE("extrinsic angles are the reversed intrinsic angles of the reversed sequence",
          "[rotation]") {
  // scipy's lower-case (extrinsic) yxz angles equal our intrinsic ZXY angles reversed.
  const nlohmann::json ref = load_json("euler.json");
  const std::pair<const char*, Sequence> pairs[] = {
      {"YXZ", Sequence::ZXY}, {"XYZ", Sequence::ZYX}, {"ZXY", Sequence::YXZ}};
  int compared = 0;
  for (const auto& c : ref.at("cases")) {
    if (c.at("name").get<std::string>().rfind("random", 0) != 0) continue;
    const Eigen::Matrix3d R = matrix_from_json(c.at("matrix"));
    for (const auto& [name, reversed] : pairs) {
      const auto& ext = c.at(name).at("extrinsic_rad");
      const Eigen::Vector3d a = gaitkin::euler_angles(R, reversed);
      for (int k = 0; k < 3; ++k) CHECK(angle_diff(a[2 - k], ext.at(k).get<double>()) < 1e-12);
      ++compared;
    }
  }
  CHECK(compared >= 30);
}

TEST_CASE("angles equal scipy's for all twelve sequences", "[rotation]") {
  // tests/data/refvectors/euler_all_sequences.json, made by gen_euler_all_sequences.py (scipy).
  const nlohmann::json ref = load_json("euler_all_sequences.json");
  int compared = 0;
  for (const auto& c : ref.at("cases")) {
    const Eigen::Matrix3d R = matrix_from_json(c.at("matrix"));
    for (const auto& [seq_name, expected] : c.at("angles_rad").items()) {
      CAPTURE(c.at("name").get<std::string>(), seq_name);
      const Eigen::Vector3d a = gaitkin::euler_angles(R, gaitkin::sequence_from_string(seq_name));
      for (int k = 0; k < 3; ++k) CHECK(angle_diff(a[k], expected.at(k).get<double>()) < 1e-11);
      ++compared;
    }
  }
  CHECK(compared >= 400);
}

TEST_CASE("near gimbal lock the reference cases reconstruct exactly", "[rotation][gimbal]") {
  // The shared near-lock cases (middle angle 90 deg - 0.01 and - 0.0001 rad) are still
  // separable: our angles must equal those they were built from, and reproduce R.
  const nlohmann::json ref = load_json("euler.json");
  int compared = 0;
  for (const auto& c : ref.at("cases")) {
    const std::string name = c.at("name");
    if (name.rfind("gimbal", 0) != 0) continue;
    const Sequence seq = gaitkin::sequence_from_string(name.substr(7, 3));
    const Eigen::Matrix3d R = matrix_from_json(c.at("matrix"));
    const Eigen::Vector3d a = gaitkin::euler_angles(R, seq);
    CAPTURE(name);
    CHECK((gaitkin::rotation_from_euler(a, seq) - R).cwiseAbs().maxCoeff() < 1e-12);
    const auto& built = c.at(name.substr(7, 3)).at("intrinsic_rad");
    // Conditioning: the split of a0/a2 loses digits as 1/cos(a1); 1e-4 rad from lock, ~1e-12.
    for (int k = 0; k < 3; ++k) CHECK(angle_diff(a[k], built.at(k).get<double>()) < 1e-9);
    ++compared;
  }
  CHECK(compared == 12);
}

TEMPLATE_TEST_CASE("at and around gimbal lock angles stay finite and reproduce R",
                   "[rotation][gimbal]", double, float) {
  using Scalar = TestType;
  const bool is_float = std::is_same<Scalar, float>::value;
  // Inside the lock band (distance to lock below the documented threshold) the a2 = 0 split
  // costs up to about the threshold; outside it the round trip is exact to rounding.
  const double band = gaitkin::detail::gimbal_lock_threshold<Scalar>();
  const double rounding = is_float ? 2e-6 : 1e-13;
  for (Sequence seq : gaitkin::kAllSequences) {
    CAPTURE(gaitkin::to_string(seq));
    const bool proper = gaitkin::is_proper_euler(seq);
    const double locks[] = {proper ? 0.0 : M_PI / 2, proper ? M_PI : -M_PI / 2};
    for (double mid : locks) {
      for (double eps : {0.0, 1e-14, 1e-11, 1e-9, 1e-7, 1e-4}) {
        for (double a0 : {-2.5, -0.4, 0.0, 0.7, 3.0}) {
          for (double a2 : {-1.0, 0.0, 0.3, 2.9}) {
            CAPTURE(mid, eps, a0, a2);
            const double m = mid + (mid > 0 ? -eps : eps);
            const Eigen::Matrix<Scalar, 3, 1> in{Scalar(a0), Scalar(m), Scalar(a2)};
            const Eigen::Matrix<Scalar, 3, 3> R = gaitkin::rotation_from_euler(in, seq);
            const Eigen::Matrix<Scalar, 3, 1> out = gaitkin::euler_angles(R, seq);
            REQUIRE(out.allFinite());
            const double err = (gaitkin::rotation_from_euler(out, seq) - R).cwiseAbs().maxCoeff();
            CHECK(err < (eps < band ? 2 * band : 0.0) + rounding);
            if (!is_float) {
              CHECK(err < 1e-9);  // the bound the foundation issue asks for, everywhere
              // Documented ranges hold at lock too.
              if (proper) {
                CHECK(out[1] >= 0.0);
                CHECK(out[1] <= M_PI);
              } else {
                CHECK(std::abs(out[1]) <= M_PI / 2 + 1e-15);
              }
            }
            if (eps == 0.0 && !is_float) {
              // Documented split: the third angle is zero, the first takes a0 +/- a2.
              CHECK(std::abs(out[2]) < 1e-12);
              CHECK(std::abs(out[1] - m) < 1e-12);
            }
          }
        }
      }
    }
  }
}

TEST_CASE("non-rotation input has a documented behaviour", "[rotation]") {
  Eigen::Matrix3d scaled = 2.0 * gaitkin::axis_rotation(Axis::Y, 0.2);
  CHECK_THROWS_AS(gaitkin::euler_angles_checked(scaled, Sequence::YXZ), gaitkin::InvalidArgument);
  Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity();
  reflection(0, 0) = -1;
  CHECK_THROWS_AS(gaitkin::euler_angles_checked(reflection, Sequence::YXZ),
                  gaitkin::InvalidArgument);
  CHECK_THROWS_WITH(gaitkin::euler_angles_checked(scaled, Sequence::YXZ),
                    Catch::Contains("expected a rotation matrix"));
  const Eigen::Matrix3d good = gaitkin::axis_rotation(Axis::X, 0.3);
  CHECK(gaitkin::euler_angles_checked(good, Sequence::YXZ)[1] == Approx(0.3).margin(1e-15));
  // NaN in, NaN out (a frame with a missing marker), both unchecked and checked.
  Eigen::Matrix3d nan_m = good;
  nan_m(1, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK(gaitkin::euler_angles(nan_m, Sequence::YXZ).hasNaN());
  CHECK(gaitkin::euler_angles_checked(nan_m, Sequence::YXZ).array().isNaN().all());
  // The unchecked hot-path function stays finite on a non-rotation (no exception, no NaN).
  CHECK(gaitkin::euler_angles(scaled, Sequence::YXZ).allFinite());
}

TEMPLATE_TEST_CASE("a NaN in any of the nine entries gives three NaN angles, every sequence",
                   "[rotation][nan]", double, float) {
  using Mat = Eigen::Matrix<TestType, 3, 3>;
  // Three rotations: a generic one, one at Tait-Bryan lock (middle angle 90 deg) and one at
  // proper-Euler lock (middle angle 0): the lock tests read only some entries, so a NaN in
  // the others must still reach the result.
  const Eigen::Vector3d poses[3] = {{0.3, -0.4, 1.1}, {0.3, M_PI / 2, 0.0}, {0.3, 0.0, 0.0}};
  const TestType nan = std::numeric_limits<TestType>::quiet_NaN();
  int cases = 0;
  for (Sequence seq : gaitkin::kAllSequences) {
    for (const Eigen::Vector3d& a : poses) {
      const Mat R = gaitkin::rotation_from_euler(a, seq).template cast<TestType>();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          Mat m = R;
          m(r, c) = nan;
          const auto angles = gaitkin::euler_angles(m, seq);
          INFO(gaitkin::to_string(seq)
               << " entry (" << r << "," << c << ") pose " << a.transpose());
          CHECK(angles.array().isNaN().all());
          ++cases;
        }
    }
  }
  CHECK(cases == 12 * 3 * 9);
}

TEST_CASE("relative rotation is R_prox^T R_dist", "[rotation]") {
  std::mt19937 rng(7);
  const Eigen::Matrix3d R_lab_pelvis = random_rotation<double>(rng);
  const Eigen::Vector3d hip(0.4, -0.1, 0.2);  // flexion, adduction, rotation (rad)
  const Eigen::Matrix3d R_pelvis_femur = gaitkin::rotation_from_euler(hip, Sequence::YXZ);
  const Eigen::Matrix3d R_lab_femur = R_lab_pelvis * R_pelvis_femur;
  const Eigen::Matrix3d rel = gaitkin::relative_rotation(R_lab_pelvis, R_lab_femur);
  CHECK(rel.isApprox(R_pelvis_femur, 1e-14));
  CHECK((gaitkin::euler_angles(rel, Sequence::YXZ) - hip).norm() < 1e-13);
  // The thesis (Eq. 2.1-2.2) writes E = F_femur F_pelvic^T with F = [x|y|z] (axes as columns).
  // Read with axes as rows (F = R_lab^T) the same product is rel^T, the inverse rotation.
  const Eigen::Matrix3d thesis = R_lab_femur.transpose() * R_lab_pelvis;
  CHECK(thesis.isApprox(rel.transpose(), 1e-14));
  // With axes as columns, as the thesis states, it is R_lab_femur R_lab_pelvis^T: the joint
  // rotation seen from the lab, R_lab_pelvis rel R_lab_pelvis^T, whose angles are not the joint
  // angles unless the pelvis is aligned with the lab (docs/conventions.md).
  const Eigen::Matrix3d thesis_cols = R_lab_femur * R_lab_pelvis.transpose();
  CHECK(thesis_cols.isApprox(R_lab_pelvis * rel * R_lab_pelvis.transpose(), 1e-14));
  CHECK((gaitkin::euler_angles(thesis_cols, Sequence::YXZ) - hip).norm() > 1e-3);
}
