// Tests of include/gaitkin/signal/spline.hpp against scipy.interpolate.CubicSpline
// (tests/data/refvectors/spline.json) and polynomials a cubic spline reproduces exactly.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "gaitkin/signal/spline.hpp"

namespace {
nlohmann::json load_json(const std::string& name) {
  std::ifstream in(std::string(GAITKIN_TEST_DATA_DIR) + "/refvectors/" + name);
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}
}  // namespace

TEST_CASE("splines equal scipy's CubicSpline, not-a-knot and natural", "[spline]") {
  const nlohmann::json ref = load_json("spline.json");
  int n = 0;
  for (const auto& c : ref.at("cases")) {
    CAPTURE(c.at("name").get<std::string>());
    const auto t = c.at("t").get<std::vector<double>>();
    const auto y = c.at("y").get<std::vector<double>>();
    const auto te = c.at("t_eval").get<std::vector<double>>();
    for (const auto& [key, boundary] : {std::pair<const char*, gaitkin::SplineBoundary>{
                                            "not_a_knot", gaitkin::SplineBoundary::NotAKnot},
                                        {"natural", gaitkin::SplineBoundary::Natural}}) {
      const auto expected = c.at("expected").at(key).get<std::vector<double>>();
      const gaitkin::CubicSpline s(t, y, boundary);
      double scale = 0;
      for (double v : y) scale = std::max(scale, std::abs(v));
      for (std::size_t k = 0; k < te.size(); ++k)
        CHECK(std::abs(s(te[k]) - expected[k]) <= 1e-12 * scale);
      // Through the knots.
      for (std::size_t k = 0; k < t.size(); ++k)
        CHECK(s(t[k]) == Approx(y[k]).margin(1e-12 * scale));
    }
    ++n;
  }
  CHECK(n == 3);
}

TEST_CASE("not-a-knot reproduces cubics, natural reproduces lines", "[spline]") {
  std::vector<double> t, y, l;
  for (int i = 0; i < 9; ++i) {
    const double x = 0.3 * i + 0.05 * (i % 3);  // uneven spacing
    t.push_back(x);
    y.push_back(2 - x + 0.5 * x * x - 0.25 * x * x * x);
    l.push_back(3 * x - 1);
  }
  const gaitkin::CubicSpline cubic(t, y), line(t, l, gaitkin::SplineBoundary::Natural);
  for (double x = -0.2; x < 2.8; x += 0.0371) {
    CHECK(cubic(x) == Approx(2 - x + 0.5 * x * x - 0.25 * x * x * x).margin(1e-12));
    CHECK(cubic.derivative(x) == Approx(-1 + x - 0.75 * x * x).margin(1e-11));
    CHECK(line(x) == Approx(3 * x - 1).margin(1e-12));
  }
  // Three knots not-a-knot: the parabola through them; two knots: the line.
  const gaitkin::CubicSpline p({0, 1, 3}, {1, 2, 10});  // the parabola y = 1 + x^2
  CHECK(p(2.0) == Approx(5.0).margin(1e-14));
  const gaitkin::CubicSpline two({0, 2}, {1, 5});
  CHECK(two(1.5) == Approx(4.0).margin(1e-15));
}

TEST_CASE("bad spline input is an error, and gaps are not bridged", "[spline]") {
  CHECK_THROWS_AS(gaitkin::CubicSpline({0.0}, {1.0}), gaitkin::InvalidArgument);
  CHECK_THROWS_AS(gaitkin::CubicSpline({0, 1, 1}, {1, 2, 3}), gaitkin::InvalidArgument);
  CHECK_THROWS_AS(gaitkin::CubicSpline({0, 2, 1}, {1, 2, 3}), gaitkin::InvalidArgument);
  CHECK_THROWS_AS(gaitkin::CubicSpline({0, 1}, {1, 2, 3}), gaitkin::InvalidArgument);
  CHECK_THROWS_AS(gaitkin::CubicSpline({0, 1, 2}, {1, std::nan(""), 3}), gaitkin::InvalidArgument);
  const double nan = std::nan("");
  const std::vector<double> t{0, 1, 2, 3, 4, 5, 6, 7}, y{0, 1, 2, nan, nan, 5, 6, 7};
  const auto r = gaitkin::resample(t, y, {0.5, 3.5, 5.5, 8.0});
  CHECK(r[0] == Approx(0.5).margin(1e-14));
  CHECK(std::isnan(r[1]));  // inside the gap
  CHECK(r[2] == Approx(5.5).margin(1e-14));
  CHECK(std::isnan(r[3]));  // beyond the data: no extrapolation when resampling
}

TEST_CASE("cycle normalisation gives N evenly spaced points from 0 to 100 %", "[spline]") {
  std::vector<double> t, y;
  for (int i = 0; i <= 40; ++i) {
    t.push_back(i / 30.0);
    y.push_back(std::sin(t.back()));
  }
  const auto c = gaitkin::normalise_cycle(t, y, 0.2, 1.2, 51);
  REQUIRE(c.size() == 51);
  CHECK(c.front() == Approx(std::sin(0.2)).margin(1e-6));
  CHECK(c[25] == Approx(std::sin(0.7)).margin(1e-6));
  CHECK(c.back() == Approx(std::sin(1.2)).margin(1e-6));
  CHECK_THROWS_AS(gaitkin::normalise_cycle(t, y, 1.0, 1.0), gaitkin::InvalidArgument);
}
