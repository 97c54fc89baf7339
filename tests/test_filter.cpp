// Tests of include/gaitkin/signal/filter.hpp against scipy (tests/data/refvectors/butterworth.json
// and butterworth_more.json) and closed forms.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <random>

#include "gaitkin/signal/filter.hpp"

namespace {
nlohmann::json load_json(const std::string& name) {
  std::ifstream in(std::string(GAITKIN_TEST_DATA_DIR) + "/refvectors/" + name);
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}
std::vector<double> vec(const nlohmann::json& a) { return a.get<std::vector<double>>(); }
double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}
gaitkin::FilterType type_of(const nlohmann::json& c) {
  return c.value("btype", std::string("lowpass")) == "highpass" ? gaitkin::FilterType::HighPass
                                                                : gaitkin::FilterType::LowPass;
}

void check_case(const nlohmann::json& c) {
  CAPTURE(c.at("name").get<std::string>());
  const int order = c.at("order");
  const double fc = c.at("cutoff_hz"), fs = c.at("fs_hz");
  const std::vector<double> x = vec(c.at("x"));
  const double scale = max_abs(x);
  const auto tf = gaitkin::butterworth(order, fc, fs, type_of(c));
  const auto b = vec(c.at("b")), a = vec(c.at("a"));
  REQUIRE(tf.b.size() == b.size());
  REQUIRE(tf.a.size() == a.size());
  for (std::size_t i = 0; i < b.size(); ++i) {
    CHECK(tf.b[i] == Approx(b[i]).margin(1e-14));
    CHECK(tf.a[i] == Approx(a[i]).margin(1e-12));
  }
  const auto sos = gaitkin::butterworth_sos(order, fc, fs, type_of(c));
  CHECK(sos.sections.size() == c.at("sos").size());
  CHECK(gaitkin::default_padlen(tf) == c.at("padlen_filtfilt").get<std::size_t>());
  CHECK(gaitkin::default_padlen(sos) == c.at("padlen_sosfiltfilt").get<std::size_t>());
  const auto& e = c.at("expected");
  const std::vector<double> y_sos = gaitkin::sosfiltfilt(sos, x),
                            ref_sos = vec(e.at("sosfiltfilt"));
  REQUIRE(y_sos.size() == ref_sos.size());
  double worst = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    worst = std::max(worst, std::abs(y_sos[i] - ref_sos[i]));
  CHECK(worst <= 1e-9 * scale);
  if (order <= 4 || e.contains("filtfilt")) {
    const std::vector<double> y = gaitkin::filtfilt(tf, x), ref = vec(e.at("filtfilt"));
    double w = 0;
    for (std::size_t i = 0; i < x.size(); ++i) w = std::max(w, std::abs(y[i] - ref[i]));
    CHECK(w <= 1e-9 * scale);
  }
}
}  // namespace

TEST_CASE("Butterworth designs and zero-phase filtering equal scipy (shared vectors)", "[filter]") {
  const nlohmann::json ref = load_json("butterworth.json");
  int n = 0;
  for (const auto& c : ref.at("cases")) {
    check_case(c);
    ++n;
  }
  CHECK(n == 3);
}

TEST_CASE("orders 1-8, low- and high-pass, equal scipy", "[filter]") {
  const nlohmann::json ref = load_json("butterworth_more.json");
  int n = 0;
  for (const auto& c : ref.at("cases")) {
    check_case(c);
    ++n;
  }
  CHECK(n >= 16);
}

TEST_CASE("closed forms: first-order low-pass and DC gain", "[filter]") {
  // Order 1 at Wn: b = k (1, 1), a = (1, -(1 - t)/(1 + t))... with t = tan(pi Wn / 2),
  // k = t / (1 + t) (bilinear transform of 1 / (1 + s / wc) with pre-warping).
  const double fs = 100, fc = 10, t = std::tan(M_PI * fc / fs);
  const auto tf = gaitkin::butterworth(1, fc, fs);
  CHECK(tf.b[0] == Approx(t / (1 + t)).epsilon(1e-14));
  CHECK(tf.b[1] == Approx(t / (1 + t)).epsilon(1e-14));
  CHECK(tf.a[1] == Approx(-(1 - t) / (1 + t)).epsilon(1e-14));
  for (int order = 1; order <= 8; ++order) {
    const auto lp = gaitkin::butterworth(order, 6, 120);
    double sb = 0, sa = 0;
    for (double v : lp.b) sb += v;
    for (double v : lp.a) sa += v;
    CHECK(sb / sa == Approx(1.0).epsilon(1e-9));  // unit gain at DC
  }
  // A constant passes a low-pass unchanged and a high-pass removes it.
  const std::vector<double> c(100, 5.0);
  for (double v : gaitkin::sosfiltfilt(gaitkin::butterworth_sos(4, 6, 120), c))
    CHECK(v == Approx(5.0).epsilon(1e-12));
  for (double v :
       gaitkin::sosfiltfilt(gaitkin::butterworth_sos(3, 6, 120, gaitkin::FilterType::HighPass), c))
    CHECK(v == Approx(0.0).margin(1e-12));
}

TEST_CASE("impossible filters and too-short signals are errors", "[filter]") {
  CHECK_THROWS_AS(gaitkin::butterworth(2, 60, 120), gaitkin::InvalidArgument);  // = Nyquist
  CHECK_THROWS_AS(gaitkin::butterworth(2, 70, 120), gaitkin::InvalidArgument);  // above
  CHECK_THROWS_AS(gaitkin::butterworth(2, 0, 120), gaitkin::InvalidArgument);
  CHECK_THROWS_AS(gaitkin::butterworth(2, -1, 120), gaitkin::InvalidArgument);
  CHECK_THROWS_AS(gaitkin::butterworth(0, 6, 120), gaitkin::InvalidArgument);
  CHECK_THROWS_AS(gaitkin::butterworth(2, 6, 0), gaitkin::InvalidArgument);
  CHECK_THROWS_WITH(gaitkin::butterworth(2, 60, 120), Catch::Contains("Nyquist"));
  const auto tf = gaitkin::butterworth(2, 6, 120);
  CHECK_THROWS_AS(gaitkin::filtfilt(tf, std::vector<double>(9, 1.0)), gaitkin::InvalidArgument);
  CHECK_NOTHROW(gaitkin::filtfilt(tf, std::vector<double>(10, 1.0)));
  std::vector<double> with_nan(50, 1.0);
  with_nan[20] = std::nan("");
  CHECK_THROWS_AS(gaitkin::filtfilt(tf, with_nan), gaitkin::InvalidArgument);
}

TEST_CASE("a cut-off too small a fraction of the rate is refused, not filtered to garbage",
          "[filter]") {
  // At 1e-7 Hz / 120 Hz the sections' 1 + a1 + a2 cancel to rounding: the filter returned NaN
  // (and at 1e-6 Hz values outside the data), low- and high-pass alike.
  using gaitkin::FilterType;
  for (const int order : {2, 4, 8, 20}) {
    INFO("order " << order);
    for (const double fc : {1e-7, 1e-6, 1e-5, 1e-4})
      CHECK_THROWS_WITH(gaitkin::butterworth_sos(order, fc, 120.0),
                        Catch::Contains("within rounding of z = 1"));
    CHECK_THROWS_WITH(gaitkin::butterworth_sos(order, 1e-7, 120.0, FilterType::HighPass),
                      Catch::Contains("within rounding of z = 1"));
    // a drift high-pass of 0.01 Hz on 2 kHz analog data is designable
    CHECK_NOTHROW(gaitkin::butterworth_sos(order, 0.01, 2000.0, FilterType::HighPass));
    // a small but designable cut-off: a constant passes unchanged through the low-pass, and
    // the high-pass gives finite values
    const auto low = gaitkin::butterworth_sos(order, 1e-3, 120.0);
    for (double v : gaitkin::sosfiltfilt(low, std::vector<double>(2000, 3.0)))
      REQUIRE(std::abs(v - 3.0) < 1e-5);
    const auto high = gaitkin::butterworth_sos(order, 1e-3, 120.0, FilterType::HighPass);
    for (double v : gaitkin::sosfiltfilt(high, std::vector<double>(2000, 3.0)))
      REQUIRE(std::isfinite(v));
  }
}

TEST_CASE("gaps are filtered run by run without smearing", "[filter][gaps]") {
  const auto sos = gaitkin::butterworth_sos(2, 6, 120);
  const std::size_t pad = gaitkin::default_padlen(sos);
  std::vector<double> x(300);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 100 * std::sin(i / 20.0) + (i % 7) * 0.5;
  std::vector<double> g(x);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 100; i < 120; ++i) g[i] = nan;  // a long gap
  for (std::size_t i = 190; i < 200; ++i) g[i] = nan;  // isolate a short run...
  g[200] = 7.0;                                        // ...of one sample
  for (std::size_t i = 201; i <= 200 + pad; ++i) g[i] = nan;
  gaitkin::RunFilterReport rep;
  const std::vector<double> y = gaitkin::filter_runs(sos, g, gaitkin::ShortRunPolicy::Keep, &rep);
  CHECK(rep.runs == 4);
  CHECK(rep.filtered_runs == 3);
  CHECK(rep.short_run_samples == 1);
  for (std::size_t i = 100; i < 120; ++i) CHECK(std::isnan(y[i]));
  CHECK(y[200] == 7.0);
  // Each run equals filtering that run alone: the gap does not leak into it.
  const std::vector<double> first(g.begin(), g.begin() + 100);
  const std::vector<double> f = gaitkin::sosfiltfilt(sos, first);
  for (std::size_t i = 0; i < 100; ++i) CHECK(y[i] == f[i]);
  const std::vector<double> dropped = gaitkin::filter_runs(sos, g, gaitkin::ShortRunPolicy::Drop);
  CHECK(std::isnan(dropped[200]));
  for (std::size_t i = 0; i < 100; ++i) CHECK(std::isfinite(dropped[i]));
}

TEST_CASE("Winter's residual analysis: the noise level and a cut-off above the signal",
          "[filter][residual_analysis]") {
  // White noise of RMS 0.5 on two sinusoids (1 and 3 Hz, amplitude 10) at 100 Hz. The line's
  // intercept estimates the noise RMS; the cut-off where the residual falls to it lies above
  // the signal's 3 Hz and well below the candidates' top (20 Hz).
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::vector<double> x(2000), pure(2000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i) / 100.0;
    x[i] = 10.0 * std::sin(2 * M_PI * t) + 10.0 * std::sin(2 * M_PI * 3 * t + 1.0) + noise(rng);
  }
  const gaitkin::ResidualAnalysis r = gaitkin::residual_analysis(x, 100.0);
  CHECK(r.noise_rms == Approx(0.5).epsilon(0.1));
  CHECK(r.cutoff_hz > 3.0);
  CHECK(r.cutoff_hz < 8.0);
  // Noise alone: the intercept is the noise's RMS; a NaN gap is left out, not smeared.
  for (double& v : x) v = noise(rng);
  x[700] = std::nan("");
  const gaitkin::ResidualAnalysis n = gaitkin::residual_analysis(x, 100.0);
  CHECK(n.noise_rms == Approx(0.5).epsilon(0.1));
  CHECK_THROWS_AS(gaitkin::residual_analysis(x, 0.0), gaitkin::InvalidArgument);
  gaitkin::ResidualAnalysisOptions bad;
  bad.line_from = 1.0;
  CHECK_THROWS_AS(gaitkin::residual_analysis(x, 100.0, bad), gaitkin::InvalidArgument);
  CHECK_THROWS_AS(gaitkin::residual_analysis(std::vector<double>(5, 1.0), 100.0),
                  gaitkin::InvalidArgument);
}
