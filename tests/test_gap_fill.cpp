// Tests of include/gaitkin/signal/gap_fill.hpp: spline fill of a smooth synthetic trajectory (true
// values from the closed form), long and edge gaps left alone, and the rigid-body fill on an
// exactly rigid synthetic cluster (true positions from the known motion).
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "gaitkin/signal/filter.hpp"
#include "gaitkin/signal/gap_fill.hpp"

namespace {
const double kNan = std::numeric_limits<double>::quiet_NaN();

// A smooth marker coordinate in mm: walking-like components of 1 Hz and 0.3 Hz.
double smooth(double t) {
  return 100 * std::sin(2 * M_PI * 1.0 * t) + 50 * std::cos(2 * M_PI * 0.3 * t + 0.4) + 800;
}

void punch(std::vector<double>& x, std::size_t first, std::size_t length) {
  for (std::size_t i = first; i < first + length; ++i) x[i] = kNan;
}
}  // namespace

TEST_CASE("find_gaps lists the runs of missing samples", "[gap_fill]") {
  const std::vector<double> x{kNan, 1, 2, kNan, kNan, 3, kNan};
  const auto g = gaitkin::find_gaps(x);
  REQUIRE(g.size() == 3);
  CHECK((g[0].first == 0 && g[0].length == 1));
  CHECK((g[1].first == 3 && g[1].length == 2));
  CHECK((g[2].first == 6 && g[2].length == 1));
  CHECK(gaitkin::find_gaps({1.0, 2.0}).empty());
}

TEST_CASE("spline fill restores short gaps of a smooth curve, leaves long and edge gaps",
          "[gap_fill]") {
  const double rate = 100;
  const std::size_t n = 400;
  std::vector<double> truth(n);
  for (std::size_t i = 0; i < n; ++i) truth[i] = smooth(static_cast<double>(i) / rate);
  std::vector<double> x = truth;
  punch(x, 0, 4);     // at the start: never extrapolated
  punch(x, 50, 3);    // short
  punch(x, 120, 10);  // short: exactly the maximum
  punch(x, 200, 25);  // long
  punch(x, 300, 7);   // short
  punch(x, 395, 5);   // at the end
  const std::vector<double> gappy = x;
  gaitkin::SplineFillOptions o;
  o.max_gap_frames = 10;
  const auto records = gaitkin::spline_fill(x, o);
  REQUIRE(records.size() == 6);
  CHECK(records[0].outcome == gaitkin::GapOutcome::AtEdge);
  CHECK(records[1].outcome == gaitkin::GapOutcome::SplineFilled);
  CHECK(records[2].outcome == gaitkin::GapOutcome::SplineFilled);
  CHECK(records[3].outcome == gaitkin::GapOutcome::TooLong);
  CHECK(records[4].outcome == gaitkin::GapOutcome::SplineFilled);
  CHECK(records[5].outcome == gaitkin::GapOutcome::AtEdge);
  CHECK(records[2].filled_frames == 10);
  CHECK(records[3].filled_frames == 0);
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(gappy[i])) {
      CHECK(x[i] == gappy[i]);  // valid samples untouched
    } else if ((i >= 200 && i < 225) || i < 4 || i >= 395) {
      CHECK(std::isnan(x[i]));  // long and edge gaps stay gaps
    } else {
      REQUIRE(std::isfinite(x[i]));
      worst = std::max(worst, std::abs(x[i] - truth[i]));
    }
  }
  // The acceptance figure; the cubic-spline error bound (5/384) max|y''''| H^4 with the knot
  // spacing H = 0.11 s across the longest filled gap gives 0.3 mm here.
  CHECK(worst < 0.3);

  SECTION("filled, then filtered run by run") {
    // The order gaitkin filter --fill-gaps uses: short gaps filled first, so the runs the
    // filter sees are only split at the long gaps. The 1 Hz curve passes the design-order-2
    // 6 Hz filter with a gain of 1 / (1 + (1/6)^4) (0.08 mm on 100 mm).
    std::vector<double> y = gappy;
    gaitkin::spline_fill(y, o);
    gaitkin::RunFilterReport runs;
    y = gaitkin::filter_runs(gaitkin::butterworth_sos(2, 6, rate), y, gaitkin::ShortRunPolicy::Keep,
                             &runs);
    CHECK(runs.runs == 2);  // split at the long gap only
    for (std::size_t i = 0; i < n; ++i) {
      if ((i >= 200 && i < 225) || i < 4 || i >= 395) {
        CHECK(std::isnan(y[i]));
      } else if (!std::isfinite(gappy[i])) {
        CHECK(std::abs(y[i] - truth[i]) < 0.5);
      }
    }
  }
}

TEST_CASE("spline fill reproduces a cubic exactly", "[gap_fill]") {
  std::vector<double> x(30), truth(30);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i);
    truth[i] = x[i] = 0.01 * t * t * t - 0.3 * t * t + 2 * t - 5;
  }
  punch(x, 12, 6);
  gaitkin::spline_fill(x);
  for (std::size_t i = 12; i < 18; ++i) CHECK(x[i] == Approx(truth[i]).margin(1e-9));
}

TEST_CASE("spline_fill_gaps fills every marker of a trial and reports per marker", "[gap_fill]") {
  gaitkin::Trial t;
  t.rate = 100;
  const std::size_t frames = 200;
  t.add_point("LASI", gaitkin::PointKind::Marker, frames);
  t.add_point("RASI", gaitkin::PointKind::Marker, frames);
  t.add_point("LHipAngles", gaitkin::PointKind::Angle, frames);
  for (std::size_t f = 0; f < frames; ++f) {
    const double s = static_cast<double>(f) / t.rate;
    t.point(f, 0) = Eigen::Vector3d(smooth(s), smooth(s + 0.2), smooth(s + 0.5));
    t.point(f, 1) = Eigen::Vector3d(smooth(s + 1), smooth(s + 1.2), smooth(s + 1.5));
    t.point(f, 2) = Eigen::Vector3d(1, 2, 3);
  }
  for (std::size_t f = 60; f < 66; ++f) t.point(f, 0).setConstant(kNan);
  for (std::size_t f = 100; f < 140; ++f) t.point(f, 0).setConstant(kNan);
  t.point(150, 2).setConstant(kNan);  // a model output: never filled
  const auto report = gaitkin::spline_fill_gaps(t);
  REQUIRE(report.markers.size() == 1);  // RASI has no gap, the angle is not a marker
  const auto& m = report.markers[0];
  CHECK(m.label == "LASI");
  REQUIRE(m.gaps.size() == 2);
  CHECK(m.filled_frames() == 6);
  CHECK(m.missing_frames() == 40);
  CHECK(report.filled_frames() == 6);
  for (std::size_t f = 60; f < 66; ++f) {
    const double s = static_cast<double>(f) / t.rate;
    CHECK((t.point(f, 0) - Eigen::Vector3d(smooth(s), smooth(s + 0.2), smooth(s + 0.5))).norm() <
          0.5);
  }
  CHECK(std::isnan(t.point(120, 0).x()));
  CHECK(std::isnan(t.point(150, 2).x()));
}

TEST_CASE("fit_rigid_transform recovers a known motion, NaN for collinear points", "[gap_fill]") {
  Eigen::Matrix3Xd from(3, 4);
  from << 0, 100, 0, 30, 0, 0, 80, 40, 0, 0, 0, 60;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(10, -200, 900);
  const Eigen::Matrix3Xd to = (R * from).colwise() + t;
  const auto T = gaitkin::fit_rigid_transform(from, to);
  CHECK((T.R - R).norm() < 1e-12);
  CHECK((T.t - t).norm() < 1e-9);
  Eigen::Matrix3Xd line(3, 3);
  line << 0, 1, 2, 0, 2, 4, 0, 3, 6;
  CHECK_FALSE(gaitkin::fit_rigid_transform(line, line).valid());
  CHECK_THROWS_AS(gaitkin::fit_rigid_transform(from.leftCols(2), to.leftCols(2)),
                  gaitkin::InvalidArgument);
}

TEST_CASE("rigid fill is exact on a rigid cluster", "[gap_fill]") {
  // A pelvis-like cluster of five markers moving and turning; SACR is removed and rebuilt
  // from the four others.
  gaitkin::Trial t;
  t.rate = 100;
  const std::size_t frames = 150;
  const char* names[] = {"LASI", "RASI", "LPSI", "RPSI", "SACR"};
  const Eigen::Vector3d local[] = {
      {120, 130, 0}, {120, -130, 0}, {-40, 50, 20}, {-40, -50, 20}, {-50, 0, 25}};
  for (const char* n : names) t.add_point(n, gaitkin::PointKind::Marker, frames);
  auto pose = [](std::size_t f) {
    const double s = static_cast<double>(f) / 100.0;
    const Eigen::Matrix3d R =
        (Eigen::AngleAxisd(0.3 * std::sin(2 * M_PI * s), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(0.1 * std::cos(2 * M_PI * s), Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    return std::make_pair(R, Eigen::Vector3d(1200 * s, 20 * std::sin(4 * M_PI * s), 950));
  };
  for (std::size_t f = 0; f < frames; ++f) {
    const auto [R, p] = pose(f);
    for (std::size_t k = 0; k < 5; ++k) t.point(f, k) = R * local[k] + p;
  }
  const gaitkin::Trial truth = t;
  for (std::size_t f = 0; f < 8; ++f) t.point(f, 4).setConstant(kNan);      // at the start
  for (std::size_t f = 30; f < 90; ++f) t.point(f, 4).setConstant(kNan);    // long
  for (std::size_t f = 100; f < 120; ++f) t.point(f, 4).setConstant(kNan);  // donors missing
  t.point(110, 0).setConstant(kNan);
  t.point(111, 0).setConstant(kNan);
  const auto report = gaitkin::rigid_fill(t, "SACR", {"LASI", "RASI", "LPSI", "RPSI"});
  CHECK(report.label == "SACR");
  REQUIRE(report.gaps.size() == 3);
  CHECK(report.gaps[0].outcome == gaitkin::GapOutcome::RigidFilled);
  CHECK(report.gaps[1].outcome == gaitkin::GapOutcome::RigidFilled);
  CHECK(report.gaps[2].outcome == gaitkin::GapOutcome::NoDonors);
  CHECK(report.gaps[2].filled_frames == 18);
  CHECK(report.missing_frames() == 2);
  for (std::size_t f = 0; f < frames; ++f) {
    if (f == 110 || f == 111) {
      CHECK(std::isnan(t.point(f, 4).x()));
      continue;
    }
    CHECK((t.point(f, 4) - truth.point(f, 4)).norm() < 1e-9);
  }
  SECTION("a maximum length leaves longer gaps") {
    gaitkin::Trial u = truth;
    for (std::size_t f = 30; f < 90; ++f) u.point(f, 4).setConstant(kNan);
    gaitkin::RigidFillOptions o;
    o.max_gap_frames = 20;
    const auto r = gaitkin::rigid_fill(u, "SACR", {"LASI", "RASI", "LPSI", "RPSI"}, o);
    REQUIRE(r.gaps.size() == 1);
    CHECK(r.gaps[0].outcome == gaitkin::GapOutcome::TooLong);
    CHECK(std::isnan(u.point(50, 4).x()));
  }
  SECTION("bad arguments") {
    CHECK_THROWS_AS(gaitkin::rigid_fill(t, "SACR", {"LASI", "RASI"}), gaitkin::InvalidArgument);
    CHECK_THROWS_AS(gaitkin::rigid_fill(t, "SACR", {"LASI", "RASI", "SACR"}),
                    gaitkin::InvalidArgument);
    CHECK_THROWS_AS(gaitkin::rigid_fill(t, "NOPE", {"LASI", "RASI", "LPSI"}),
                    gaitkin::InvalidArgument);
  }
}
