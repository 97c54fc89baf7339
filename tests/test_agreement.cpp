// Tests of include/gaitkin/stats/agreement.hpp: column pairing, alignment on common times, average
// row.
#include <catch2/catch.hpp>

#include <cmath>

#include "gaitkin/stats/agreement.hpp"

namespace {
// A table sampled at `rate` from t0 for n samples with columns time and the given functions.
gaitkin::Table sampled(double rate, double t0, std::size_t n, const std::string& prefix,
                       double shift = 0.0) {
  gaitkin::Table t;
  std::vector<double> time(n), a(n), b(n);
  for (std::size_t i = 0; i < n; ++i) {
    time[i] = t0 + static_cast<double>(i) / rate;
    const double s = time[i] - shift;  // the test system sees the same motion `shift` s later
    a[i] = 30 * std::sin(2 * M_PI * 0.9 * s);
    b[i] = 10 + 5 * std::cos(2 * M_PI * 0.9 * s);
  }
  t.add_column("time", time);
  t.add_column(prefix + "LHipAngles_X", a);
  t.add_column(prefix + "LKneeAngles_X", b);
  return t;
}
}  // namespace

TEST_CASE("columns pair by name without the subject prefix", "[agreement]") {
  const gaitkin::Table ref = sampled(100, 0, 200, "Test:");
  gaitkin::Table test = sampled(100, 0, 200, "");
  for (double& v : test.column("LKneeAngles_X")) v += 2.0;  // a pure offset on one column
  const auto rows = gaitkin::compare_tables(ref, test);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].column == "LHipAngles_X");
  CHECK(rows[0].stats.rmse == 0.0);
  CHECK(rows[1].column == "LKneeAngles_X");
  CHECK(rows[1].stats.rmse == Approx(2.0).epsilon(1e-12));
  CHECK(rows[1].stats.bland_altman.bias == Approx(2.0).epsilon(1e-12));
  const auto avg = gaitkin::average_row(rows);
  CHECK(avg.column == "average");
  CHECK(avg.stats.rmse == Approx(1.0).epsilon(1e-12));
  CHECK(avg.stats.n == 200);
  CHECK(avg.stats.icc_agreement.value ==
        Approx((rows[0].stats.icc_agreement.value + rows[1].stats.icc_agreement.value) / 2));
}

TEST_CASE("selected columns, missing columns and length mismatches", "[agreement]") {
  const gaitkin::Table ref = sampled(100, 0, 200, "");
  gaitkin::AgreementOptions o;
  o.columns = {"LKneeAngles_X"};
  CHECK(gaitkin::compare_tables(ref, ref, o).size() == 1);
  o.columns = {"RKneeAngles_X"};
  CHECK_THROWS_WITH(gaitkin::compare_tables(ref, ref, o), Catch::Contains("RKneeAngles_X"));
  const gaitkin::Table shorter = sampled(100, 0, 150, "");
  CHECK_THROWS_WITH(gaitkin::compare_tables(ref, shorter), Catch::Contains("equal lengths"));
  gaitkin::AgreementOptions off;
  off.offset_s = 0.1;
  CHECK_THROWS_WITH(gaitkin::compare_tables(ref, ref, off),
                    Catch::Contains("offset needs resampling"));
}

TEST_CASE("resampling aligns systems with different rates and start times", "[agreement]") {
  // Reference at 120 Hz from 0 s; test at 30 Hz (a Kinect) that started 0.25 s later on its
  // own clock, i.e. its time t corresponds to reference time t + 0.25.
  const gaitkin::Table ref = sampled(120, 0.0, 480, "");
  const gaitkin::Table test = sampled(30, 0.0, 100, "", -0.25);
  gaitkin::AgreementOptions o;
  o.resample = 101;
  o.offset_s = 0.25;
  const auto aligned = gaitkin::compare_tables(ref, test, o);
  REQUIRE(aligned.size() == 2);
  for (const auto& r : aligned) {
    CHECK(r.stats.n == 101);
    CHECK(r.stats.rmse < 0.01);  // cubic-spline error on a 0.9 Hz sine sampled at 30 Hz
    CHECK(r.stats.pearson.value > 0.99999);
  }
  o.offset_s = 0.0;  // without the offset the curves are 0.25 s apart
  const auto misaligned = gaitkin::compare_tables(ref, test, o);
  CHECK(misaligned[0].stats.rmse > 10.0);
  o.offset_s = 100.0;  // no overlap at all
  CHECK_THROWS_WITH(gaitkin::compare_tables(ref, test, o), Catch::Contains("overlap"));
}
