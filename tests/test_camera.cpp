// Tests of include/gaitkin/kinect/camera.hpp and io/camera_json.hpp: back-projection against
// OpenCV's undistortPointsIter run to convergence (tests/data/refvectors/backprojection.json),
// project then back-project round trips, the radial fold-over, the thesis's Eq. 3.2 one-step
// "correction", hand-worked projections and the intrinsics JSON reader.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "gaitkin/io/camera_json.hpp"
#include "gaitkin/kinect/camera.hpp"

using gaitkin::Camera;
using gaitkin::CameraIntrinsics;
using gaitkin::Undistortion;

namespace {

nlohmann::json load_refvectors() {
  std::ifstream in(std::string(GAITKIN_TEST_DATA_DIR) + "/refvectors/backprojection.json");
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}

CameraIntrinsics intrinsics_from_json(const nlohmann::json& j, const nlohmann::json& size) {
  CameraIntrinsics c;
  c.fx = j.at("fx");
  c.fy = j.at("fy");
  c.cx = j.at("cx");
  c.cy = j.at("cy");
  c.skew = j.at("skew");
  c.k1 = j.at("k1");
  c.k2 = j.at("k2");
  c.k3 = j.at("k3");
  c.p1 = j.at("p1");
  c.p2 = j.at("p2");
  c.width = size.at(0);
  c.height = size.at(1);
  return c;
}

std::string temp_path(const std::string& name) {
  return std::string(GAITKIN_BINARY_DIR) + "/" + name;
}

}  // namespace

TEST_CASE("the thesis's Kinect v2 IR preset is Table 3.1", "[camera]") {
  const CameraIntrinsics c = gaitkin::kinect_v2_ir_intrinsics();
  CHECK(c.fx == 377.5511);
  CHECK(c.fy == 377.6204);
  CHECK(c.cx == 258.6627);
  CHECK(c.cy == 203.2391);
  CHECK(c.k1 == 0.2093);
  CHECK(c.k2 == -0.4019);
  CHECK(c.k3 == -0.1426);
  CHECK(c.p1 == 0.0);
  CHECK(c.p2 == 0.0);
  CHECK(c.skew == 0.0);
  CHECK(c.width == 512);
  CHECK(c.height == 424);
  // The reference file was made with the same numbers.
  const auto ref = load_refvectors();
  const auto& case0 = ref.at("cases").at(0);
  REQUIRE(case0.at("name") == "kinect_v2_ir_thesis");
  const CameraIntrinsics r = intrinsics_from_json(case0.at("intrinsics"), case0.at("image_size"));
  CHECK(r.fx == c.fx);
  CHECK(r.k3 == c.k3);
}

TEST_CASE("back-projection equals OpenCV's converged undistortPointsIter", "[camera]") {
  const auto ref = load_refvectors();
  int compared = 0, invalid = 0;
  for (const auto& cs : ref.at("cases")) {
    const CameraIntrinsics intr = intrinsics_from_json(cs.at("intrinsics"), cs.at("image_size"));
    const Camera cam(intr);
    INFO(cs.at("name").get<std::string>());
    for (const auto& p : cs.at("points")) {
      const Eigen::Vector2d uv(p.at("u").get<double>(), p.at("v").get<double>());
      const double depth = p.at("depth");
      INFO("pixel " << uv.transpose());
      const Eigen::Vector2d xy = cam.undistort(uv);
      const Eigen::Vector3d P = cam.back_project(uv, depth);
      if (!p.at("invertible").get<bool>()) {
        // Beyond the fold-over: OpenCV gives up and returns the distorted point; gaitkin says
        // there is no inverse.
        CHECK_FALSE(xy.allFinite());
        CHECK_FALSE(P.allFinite());
        CHECK_FALSE(cam.invertible(uv));
        ++invalid;
        continue;
      }
      const auto& e = p.at("expected");
      // 1e-6 px, measured in undistorted pixels (normalised error times the focal length).
      CHECK(std::abs(xy[0] - e.at("x_norm").get<double>()) * intr.fx < 1e-6);
      CHECK(std::abs(xy[1] - e.at("y_norm").get<double>()) * intr.fy < 1e-6);
      // The 3-D point (the file is in metres; 1e-9 m = 1e-6 mm).
      CHECK(P[0] == Approx(e.at("X").get<double>()).margin(1e-9));
      CHECK(P[1] == Approx(e.at("Y").get<double>()).margin(1e-9));
      CHECK(P[2] == e.at("Z").get<double>());
      // Re-projecting lands on the pixel.
      CHECK((cam.project(P) - uv).norm() < 1e-9);
      ++compared;
    }
  }
  CHECK(compared == 45);
  CHECK(invalid == 10);
}

TEST_CASE("OpenCV's default 5 iterations are not the inverse near the edges", "[camera]") {
  // Documents why gaitkin iterates to convergence: the reference file's 5-iteration values are
  // up to 1.7 px away at the image edge, gaitkin is within 1e-6 px of the converged ones.
  const auto ref = load_refvectors();
  const auto& cs = ref.at("cases").at(0);
  const Camera cam(intrinsics_from_json(cs.at("intrinsics"), cs.at("image_size")));
  double worst_5iter = 0.0;
  for (const auto& p : cs.at("points")) {
    if (!p.at("invertible").get<bool>()) continue;
    const auto& e = p.at("expected");
    const auto& o = p.at("opencv_default_5iter");
    worst_5iter = std::max(worst_5iter,
                           std::abs(o.at("x_norm").get<double>() - e.at("x_norm").get<double>()) *
                               cam.intrinsics().fx);
  }
  CHECK(worst_5iter > 0.5);
}

TEST_CASE("project then back-project round-trips to 1e-9 mm", "[camera]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(-1.0, 1.0), depth(500.0, 4500.0);
  for (const bool tangential : {false, true}) {
    CameraIntrinsics intr = gaitkin::kinect_v2_ir_intrinsics();
    if (tangential) {
      intr.p1 = 0.0012;
      intr.p2 = -0.0008;
      intr.skew = 0.35;
    }
    const Camera cam(intr);
    int tested = 0;
    for (int i = 0; i < 5000; ++i) {
      // Points inside 95 % of the fold-over radius, anywhere from 0.5 to 4.5 m.
      const double r = 0.95 * cam.fold_over_radius() * std::sqrt(std::abs(ang(rng)));
      const double phi = M_PI * ang(rng);
      const double Z = depth(rng);
      const Eigen::Vector3d P(Z * r * std::cos(phi), Z * r * std::sin(phi), Z);
      const Eigen::Vector2d uv = cam.project(P);
      const Eigen::Vector3d back = cam.back_project(uv, Z);
      INFO("P " << P.transpose() << " uv " << uv.transpose());
      REQUIRE(back.allFinite());
      CHECK((back - P).norm() < 1e-9);
      ++tested;
    }
    CHECK(tested == 5000);
  }
}

TEST_CASE("the radial fold-over is where d(r f(r))/dr = 0", "[camera]") {
  const auto ref = load_refvectors();
  const auto& fold = ref.at("cases").at(0).at("radial_fold_over");
  const Camera cam(gaitkin::kinect_v2_ir_intrinsics());
  CHECK(cam.fold_over_radius() ==
        Approx(fold.at("r_crit_undistorted").get<double>()).epsilon(1e-12));
  CHECK(cam.max_distorted_radius() ==
        Approx(fold.at("max_distorted_radius").get<double>()).epsilon(1e-12));
  // In pixels: about 285 px from the principal point. Along the row through it, pixels up to
  // 284 px are invertible, 286 px and beyond are not.
  const double rd_px = cam.max_distorted_radius() * cam.intrinsics().fx;
  CHECK(rd_px == Approx(284.9).margin(0.1));
  const Eigen::Vector2d c(cam.intrinsics().cx, cam.intrinsics().cy);
  CHECK(cam.invertible(c + Eigen::Vector2d(284.0, 0.0)));
  CHECK(cam.invertible(c - Eigen::Vector2d(284.0, 0.0)));
  CHECK_FALSE(cam.invertible(c + Eigen::Vector2d(286.0, 0.0)));
  CHECK_FALSE(cam.invertible(c + Eigen::Vector2d(0.0, 290.0)));
  // Diagonally: 200 px each way (283 px radius) is fine, 205 px (290 px) is not.
  CHECK(cam.invertible(c + Eigen::Vector2d(200.0, 200.0)));
  CHECK_FALSE(cam.invertible(c + Eigen::Vector2d(205.0, 205.0)));
  // A camera without distortion has no fold-over.
  CameraIntrinsics plain = gaitkin::kinect_v2_ir_intrinsics();
  plain.k1 = plain.k2 = plain.k3 = 0.0;
  const Camera pin(plain);
  CHECK(std::isinf(pin.fold_over_radius()));
  CHECK(pin.invertible(Eigen::Vector2d(0.0, 0.0)));
}

TEST_CASE("hand-worked projection: principal point, focal length, skew, distortion", "[camera]") {
  CameraIntrinsics c;
  c.fx = 400.0;
  c.fy = 500.0;
  c.cx = 256.0;
  c.cy = 212.0;
  c.width = 512;
  c.height = 424;
  // On the optical axis: the principal point.
  Eigen::Vector2d uv = gaitkin::project(c, Eigen::Vector3d(0, 0, 2000));
  CHECK(uv[0] == 256.0);
  CHECK(uv[1] == 212.0);
  // x = 0.1, y = -0.05: u = 256 + 40, v = 212 - 25.
  uv = gaitkin::project(c, Eigen::Vector3d(200, -100, 2000));
  CHECK(uv[0] == Approx(296.0).epsilon(1e-15));
  CHECK(uv[1] == Approx(187.0).epsilon(1e-15));
  // Skew adds skew * y_d to u.
  c.skew = 10.0;
  uv = gaitkin::project(c, Eigen::Vector3d(200, -100, 2000));
  CHECK(uv[0] == Approx(296.0 - 0.5).epsilon(1e-15));
  // k1 = 0.1 at r^2 = 0.0125: factor 1.00125; p1 = 0.01: x += 2 p1 x y = -1e-4,
  // y += p1 (r^2 + 2 y^2) = 1.75e-4.
  c.skew = 0.0;
  c.k1 = 0.1;
  c.p1 = 0.01;
  uv = gaitkin::project(c, Eigen::Vector3d(200, -100, 2000));
  CHECK(uv[0] == Approx(256.0 + 400.0 * (0.1 * 1.00125 - 1e-4)).epsilon(1e-14));
  CHECK(uv[1] == Approx(212.0 + 500.0 * (-0.05 * 1.00125 + 1.75e-4)).epsilon(1e-14));
  // Behind the camera: NaN.
  CHECK_FALSE(gaitkin::project(c, Eigen::Vector3d(0, 0, -1)).allFinite());
  CHECK_FALSE(gaitkin::project(c, Eigen::Vector3d(0, 0, 0)).allFinite());
}

TEST_CASE("the thesis's Eq. 3.2 applies the polynomial once at the distorted point", "[camera]") {
  const Camera cam(gaitkin::kinect_v2_ir_intrinsics());
  const CameraIntrinsics& c = cam.intrinsics();
  // Hand-worked: pixel 100 px right of the principal point.
  const Eigen::Vector2d uv(c.cx + 100.0, c.cy);
  const double xd = 100.0 / c.fx, r2 = xd * xd;
  const double f = 1 + c.k1 * r2 + c.k2 * r2 * r2 + c.k3 * r2 * r2 * r2;
  const Eigen::Vector2d xy32 = cam.undistort(uv, Undistortion::ThesisEq32);
  CHECK(xy32[0] == Approx(xd * f).epsilon(1e-15));
  CHECK(xy32[1] == 0.0);
  // It moves the point outward (f > 1) while the true inverse moves it inward.
  const Eigen::Vector2d exact = cam.undistort(uv);
  CHECK(xy32[0] > xd);
  CHECK(exact[0] < xd);
  // Independent inverse by fixed-point iteration x <- x_d / f(x^2) (contracting this close to
  // the centre): the exact undistortion agrees, and Eq. 3.2's 3-D error at 2 m, 100 px
  // off-centre, is 13.2 mm (hand-worked: 2000 * (0.268223 - 0.261615)).
  double x = xd;
  for (int i = 0; i < 200; ++i) {
    const double q = x * x;
    x = xd / (1 + c.k1 * q + c.k2 * q * q + c.k3 * q * q * q);
  }
  CHECK(exact[0] == Approx(x).epsilon(1e-14));
  CHECK(2000.0 * (xy32 - exact).norm() == Approx(13.2).margin(0.05));
  // Without distortion the two are the same.
  CameraIntrinsics plain = c;
  plain.k1 = plain.k2 = plain.k3 = 0.0;
  const Camera pin(plain);
  CHECK((pin.undistort(uv, Undistortion::ThesisEq32) - pin.undistort(uv)).norm() < 1e-16);
  // It gives an answer even beyond the fold-over, where no inverse exists.
  CHECK(cam.undistort(Eigen::Vector2d(0, 0), Undistortion::ThesisEq32).allFinite());
  CHECK_FALSE(cam.undistort(Eigen::Vector2d(0, 0)).allFinite());
}

TEST_CASE("back-projection rejects invalid depth and pixels", "[camera]") {
  const Camera cam(gaitkin::kinect_v2_ir_intrinsics());
  const Eigen::Vector2d uv(250, 200);
  CHECK_FALSE(cam.back_project(uv, 0.0).allFinite());
  CHECK_FALSE(cam.back_project(uv, -5.0).allFinite());
  CHECK_FALSE(cam.back_project(uv, std::nan("")).allFinite());
  CHECK_FALSE(cam.back_project(Eigen::Vector2d(std::nan(""), 3.0), 1000.0).allFinite());
  CHECK(cam.back_project(uv, 1000.0).allFinite());
}

TEST_CASE("invalid intrinsics throw with expected/got", "[camera]") {
  CameraIntrinsics c = gaitkin::kinect_v2_ir_intrinsics();
  c.fx = 0.0;
  CHECK_THROWS_WITH(Camera(c), Catch::Contains("expected fx, fy > 0"));
  c = gaitkin::kinect_v2_ir_intrinsics();
  c.width = 0;
  CHECK_THROWS_AS(Camera(c), gaitkin::InvalidArgument);
  c = gaitkin::kinect_v2_ir_intrinsics();
  c.k2 = std::nan("");
  CHECK_THROWS_AS(Camera(c), gaitkin::InvalidArgument);
}

TEST_CASE("intrinsics JSON: read, write, round trip, errors", "[camera][io]") {
  const std::string path = temp_path("camera_test.json");
  {
    std::ofstream out(path);
    out << "{\n  \"fx\": 377.5511, \"fy\": 377.6204, \"cx\": 258.6627, \"cy\": 203.2391,\n"
           "  \"skew\": 0, \"k1\": 0.2093, \"k2\": -0.4019, \"k3\": -0.1426, \"p1\": 0, \"p2\": "
           "0,\n"
           "  \"width\": 512, \"height\": 424\n}\n";
  }
  const CameraIntrinsics c = gaitkin::io::read_camera_json(path);
  const CameraIntrinsics k = gaitkin::kinect_v2_ir_intrinsics();
  CHECK(c.fx == k.fx);
  CHECK(c.cy == k.cy);
  CHECK(c.k3 == k.k3);
  CHECK(c.width == 512);
  CHECK(c.height == 424);
  // Round trip.
  CameraIntrinsics t = k;
  t.p1 = 1e-3;
  t.skew = 0.25;
  gaitkin::io::write_camera_json(path, t);
  const CameraIntrinsics back = gaitkin::io::read_camera_json(path);
  CHECK(back.p1 == t.p1);
  CHECK(back.skew == t.skew);
  CHECK(back.k2 == t.k2);
  // A missing key names itself; a wrong type names the key and the line.
  {
    std::ofstream out(path);
    out << "{\"fx\": 1, \"fy\": 1, \"cx\": 0, \"cy\": 0, \"skew\": 0, \"k1\": 0, \"k2\": 0,\n"
           "\"k3\": 0, \"p1\": 0, \"width\": 10, \"height\": 10}\n";
  }
  CHECK_THROWS_WITH(gaitkin::io::read_camera_json(path), Catch::Contains("p2"));
  {
    std::ofstream out(path);
    out << "{\"fx\": 1, \"fy\": 1, \"cx\": 0, \"cy\": 0, \"skew\": 0, \"k1\": 0, \"k2\": 0,\n"
           "\"k3\": 0, \"p1\": 0, \"p2\": \"zero\", \"width\": 10, \"height\": 10}\n";
  }
  CHECK_THROWS_WITH(gaitkin::io::read_camera_json(path), Catch::Contains("line 2"));
  {
    std::ofstream out(path);
    out << "{\"fx\": 1, \"fy\": 1, \"cx\": 0, \"cy\": 0, \"skew\": 0, \"k1\": 0, \"k2\": 0,\n"
           "\"k3\": 0, \"p1\": 0, \"p2\": 0, \"width\": 10.5, \"height\": 10}\n";
  }
  CHECK_THROWS_AS(gaitkin::io::read_camera_json(path), gaitkin::FormatError);
  {
    std::ofstream out(path);
    out << "{\"fx\": 1, ";
  }
  CHECK_THROWS_AS(gaitkin::io::read_camera_json(path), gaitkin::FormatError);
  CHECK_THROWS_AS(gaitkin::io::read_camera_json(temp_path("does_not_exist.json")),
                  gaitkin::IoError);
}
