// Tests of include/gaitkin/stats/measures.hpp and detail/distributions.hpp: R (psych, epiR) and
// scipy reference values (tests/data/refvectors), hand-checkable cases and degenerate input.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "gaitkin/stats/measures.hpp"

namespace st = gaitkin::stats;

namespace {
nlohmann::json load_json(const std::string& name) {
  std::ifstream in(std::string(GAITKIN_TEST_DATA_DIR) + "/refvectors/" + name);
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}
Eigen::VectorXd vec(const nlohmann::json& a) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i) v[static_cast<Eigen::Index>(i)] = a[i].get<double>();
  return v;
}
// The acceptance tolerances of the statistics issue: 1e-10 x max(1, |v|) for point
// estimates, 1e-8 x max(1, |v|) for interval bounds.
void check_point(double got, double expected) {
  CHECK(std::abs(got - expected) <= 1e-10 * std::max(1.0, std::abs(expected)));
}
void check_bound(double got, double expected) {
  CHECK(std::abs(got - expected) <= 1e-8 * std::max(1.0, std::abs(expected)));
}
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST_CASE("normal and F quantiles equal scipy's", "[stats][distributions]") {
  const nlohmann::json ref = load_json("distributions.json");
  for (const auto& c : ref.at("normal_ppf")) {
    const double p = c.at("p"), x = c.at("x");
    CAPTURE(p);
    CHECK(std::abs(gaitkin::detail::normal_quantile(p) - x) <= 1e-13 * std::max(1.0, std::abs(x)));
  }
  CHECK(gaitkin::detail::normal_quantile(0.975) == Approx(1.959963984540054).epsilon(1e-15));
  for (const auto& c : ref.at("f_ppf")) {
    const double p = c.at("p"), d1 = c.at("d1"), d2 = c.at("d2"), x = c.at("x");
    CAPTURE(p, d1, d2);
    CHECK(std::abs(gaitkin::detail::f_quantile(p, d1, d2) - x) <=
          1e-11 * std::max(1.0, std::abs(x)));
  }
  CHECK(std::isnan(gaitkin::detail::f_quantile(1.5, 3, 4)));
  CHECK(std::isnan(gaitkin::detail::f_quantile(0.5, -1, 4)));
  CHECK(std::isnan(gaitkin::detail::normal_quantile(kNaN)));
}

TEST_CASE("agreement statistics equal R's psych and epiR and scipy", "[stats]") {
  const nlohmann::json ref = load_json("agreement.json");
  for (const auto& c : ref.at("cases")) {
    CAPTURE(c.at("name").get<std::string>());
    const Eigen::VectorXd x = vec(c.at("x")), y = vec(c.at("y"));
    const auto& e = c.at("expected");
    const st::Agreement a = st::agreement(x, y);
    CHECK(a.n == static_cast<std::size_t>(c.at("n").get<int>()));
    check_point(a.pearson.value, e.at("pearson_r"));
    check_bound(a.pearson.lo, e.at("pearson_lo"));
    check_bound(a.pearson.hi, e.at("pearson_hi"));
    check_point(a.ccc.value, e.at("ccc"));
    check_bound(a.ccc.lo, e.at("ccc_z_lo"));
    check_bound(a.ccc.hi, e.at("ccc_z_hi"));
    check_point(a.anova.msr, e.at("MSR"));
    check_point(a.anova.msc, e.at("MSC"));
    check_point(a.anova.mse, e.at("MSE"));
    check_point(a.icc_agreement.value, e.at("icc_agreement"));
    check_bound(a.icc_agreement.lo, e.at("icc_agreement_lo"));
    check_bound(a.icc_agreement.hi, e.at("icc_agreement_hi"));
    check_point(a.icc_consistency.value, e.at("icc_consistency"));
    check_bound(a.icc_consistency.lo, e.at("icc_consistency_lo"));
    check_bound(a.icc_consistency.hi, e.at("icc_consistency_hi"));
    check_point(a.rmse, e.at("rmse"));
  }
}

TEST_CASE("hand-checkable cases", "[stats]") {
  Eigen::VectorXd x(8);
  x << 10, 12, 15, 11, 20, 25, 18, 14;
  SECTION("identical series: r = CCC = ICC = 1, RMSE = 0") {
    const st::Agreement a = st::agreement(x, x);
    CHECK(a.pearson.value == Approx(1.0).margin(1e-15));
    CHECK(a.ccc.value == Approx(1.0).margin(1e-15));
    CHECK(a.icc_agreement.value == Approx(1.0).margin(1e-15));
    CHECK(a.icc_consistency.value == Approx(1.0).margin(1e-15));
    CHECK(a.icc_consistency.lo == 1.0);
    CHECK(a.icc_agreement.lo == 1.0);
    CHECK(a.rmse == 0.0);
    CHECK(a.bland_altman.bias == 0.0);
    CHECK(a.bland_altman.loa_hi == 0.0);
  }
  SECTION("a pure offset: r = 1, ICC(C,1) = 1, ICC(A,1) < 1, RMSE = offset") {
    const Eigen::VectorXd y = x.array() + 3.0;
    const st::Agreement a = st::agreement(x, y);
    CHECK(a.pearson.value == Approx(1.0).margin(1e-15));
    CHECK(a.icc_consistency.value == Approx(1.0).margin(1e-15));
    CHECK(a.icc_agreement.value < 1.0);
    // By hand: MSR = 2 var(x) with var over n-1, MSC = n * 3^2 / 2, MSE = 0.
    const double var = (x.array() - x.mean()).square().sum() / 7;
    CHECK(a.icc_agreement.value == Approx(2 * var / (2 * var + 2 * (8 * 4.5) / 8)).epsilon(1e-14));
    CHECK(a.rmse == Approx(3.0).epsilon(1e-15));
    CHECK(a.bland_altman.bias == Approx(3.0).epsilon(1e-15));
    CHECK(a.bland_altman.sd == Approx(0.0).margin(1e-14));
    // Lin: 2 sxy / (sx2 + sy2 + 9) with sxy = sx2 = sy2.
    const double s2 = (x.array() - x.mean()).square().sum() / 8;
    CHECK(a.ccc.value == Approx(2 * s2 / (2 * s2 + 9)).epsilon(1e-14));
  }
  SECTION("a pure scale change: r = 1, CCC and ICC below 1") {
    const Eigen::VectorXd y = 2.0 * x;
    const st::Agreement a = st::agreement(x, y);
    CHECK(a.pearson.value == Approx(1.0).margin(1e-15));
    CHECK(a.ccc.value < 1.0);
    CHECK(a.icc_consistency.value < 1.0);
    CHECK(a.icc_agreement.value < a.icc_consistency.value);
    CHECK(a.rmse == Approx(std::sqrt(x.squaredNorm() / 8)).epsilon(1e-14));
  }
}

TEST_CASE("degenerate input gives NaN or an error, never a plausible number", "[stats]") {
  Eigen::VectorXd x(5), y(5);
  x << 1, 2, 3, 4, 5;
  y << 2, 1, 4, 3, 6;
  SECTION("length mismatch is an error") {
    Eigen::VectorXd shorter = y.head(4);
    CHECK_THROWS_AS(st::pearson(x, shorter), gaitkin::InvalidArgument);
    CHECK_THROWS_AS(st::agreement(x, shorter), gaitkin::InvalidArgument);
  }
  SECTION("NaN pairs are dropped and counted out") {
    Eigen::VectorXd xn = x, yn = y;
    xn[1] = kNaN;
    yn[3] = kNaN;
    const st::Agreement a = st::agreement(xn, yn);
    CHECK(a.n == 3);
    Eigen::VectorXd x3(3), y3(3);
    x3 << 1, 3, 5;
    y3 << 2, 4, 6;
    CHECK(a.rmse == Approx(st::rmse(x3, y3)));
    CHECK(a.pearson.value == Approx(st::pearson(x3, y3).value));
    CHECK(std::isnan(a.pearson.lo));  // the Fisher interval needs n >= 4
  }
  SECTION("a constant series has no correlation") {
    const Eigen::VectorXd c = Eigen::VectorXd::Constant(5, 7.0);
    CHECK(std::isnan(st::pearson(x, c).value));
    CHECK(std::isnan(st::ccc(c, c).value));
    CHECK(std::isnan(st::icc_agreement(st::two_way_anova(st::paired_table(c, c))).value));
    CHECK(st::rmse(c, c) == 0.0);
  }
  SECTION("fewer than three pairs") {
    CHECK(std::isnan(st::pearson(x.head(2), y.head(2)).value));
    CHECK(std::isnan(st::ccc(x.head(2), y.head(2)).value));
    CHECK(std::isnan(st::rmse(x.head(0), y.head(0))));
    CHECK(std::isnan(st::bland_altman(x.head(1), y.head(1)).sd));
  }
  SECTION("an impossible confidence level is an error") {
    CHECK_THROWS_AS(st::pearson(x, y, 1.5), gaitkin::InvalidArgument);
    CHECK_THROWS_AS(st::icc_consistency(st::two_way_anova(st::paired_table(x, y)), 0.0),
                    gaitkin::InvalidArgument);
  }
}

TEST_CASE("mean and SD across trials", "[stats]") {
  const st::MeanSd m = st::mean_sd({0.9, 0.8, kNaN, 0.7});
  CHECK(m.n == 3);
  CHECK(m.mean == Approx(0.8).epsilon(1e-15));
  CHECK(m.sd == Approx(0.1).epsilon(1e-14));
  CHECK(std::isnan(st::mean_sd({}).mean));
}
