// Tests of include/gaitkin/signal/cycles.hpp: spatiotemporal parameters of a synthetic walker
// (closed-form values) and of a Vicon trial's manual events (worked from the event frames),
// time normalisation onto a cycle, and cycle statistics worked by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/signal/cycles.hpp"
#include "support/synthetic_walker.hpp"

namespace {
const double kNan = std::numeric_limits<double>::quiet_NaN();
using gaitkin::GaitEventType;
using gaitkin::Side;
}  // namespace

TEST_CASE("spatiotemporal parameters of the synthetic walker", "[cycles]") {
  // Left strikes at 0.3 + k s, right at 0.8 + k, left offs at 0.9 + k, right offs at 0.4 + k
  // (support/synthetic_walker.hpp); the sacrum moves 1200 mm/s along dir. A foot marker is
  // sacrum + 300 cos(2 pi (t - t0)) along dir, so over one stride it travels as far as the
  // sacrum (1200 mm), and at a left strike the left heel is 300 mm ahead of the sacrum and
  // the right one 300 mm behind: step length 600 mm.
  const Eigen::Vector3d dir(0.6, -0.8, 0);
  const gaitkin::Trial t = gaitkin::testing::walker(dir);
  auto frame = [&](double s) { return t.first_frame + s * t.rate; };
  std::vector<gaitkin::GaitEvent> e;
  for (int k = 0; k < 4; ++k) {
    e.push_back({Side::Left, GaitEventType::FootStrike, frame(0.3 + k)});
    e.push_back({Side::Right, GaitEventType::FootStrike, frame(0.8 + k)});
    e.push_back({Side::Left, GaitEventType::FootOff, frame(0.9 + k)});
    e.push_back({Side::Right, GaitEventType::FootOff, frame(0.4 + k)});
  }
  const auto st = gaitkin::spatiotemporal(t, e);
  CHECK(st.left_marker == "LHEE");
  CHECK((st.progression - dir).norm() < 1e-9);
  REQUIRE(st.left.cycles.size() == 3);
  REQUIRE(st.right.cycles.size() == 3);
  for (const auto* side : {&st.left, &st.right}) {
    for (std::size_t k = 0; k < side->cycles.size(); ++k) {
      const auto& c = side->cycles[k];
      CHECK(c.stride_time_s == Approx(1.0));
      CHECK(c.cadence_steps_per_min == Approx(120.0));
      CHECK(c.stride_length_mm == Approx(1200.0).epsilon(1e-9));
      CHECK(c.walking_speed_mm_s == Approx(1200.0).epsilon(1e-9));
      CHECK(c.stance_pct == Approx(60.0));
      CHECK(c.swing_pct == Approx(40.0));
      CHECK(c.double_support_s == Approx(0.2));
      CHECK(c.double_support_pct == Approx(20.0));
      CHECK(c.step_length_mm == Approx(600.0).epsilon(1e-9));
      // The left cycle at 0.3 s has no right strike before it.
      if (side == &st.left && k == 0)
        CHECK(std::isnan(c.step_time_s));
      else
        CHECK(c.step_time_s == Approx(0.5));
    }
  }
  CHECK(st.left.mean.step_time_s == Approx(0.5));  // NaN skipped
  CHECK(st.right.mean.walking_speed_mm_s == Approx(1200.0).epsilon(1e-9));
}

TEST_CASE("spatiotemporal parameters from the manual events of gait-pig-nz.c3d", "[cycles]") {
  // Events (frames): R FS 377, L FO 392, L FS 437, R FO 458, R FS 508, L FO 522, L FS 567.5.
  const gaitkin::Trial t = gaitkin::io::read_c3d(std::string(GAITKIN_TEST_DATA_DIR) +
                                                 "/c3d-formats/sample_03/gait-pig-nz.c3d");
  const auto st = gaitkin::spatiotemporal(t, gaitkin::gait_events_from_trial(t));
  CHECK(st.right_marker == "RANK");
  REQUIRE(st.right.cycles.size() == 1);
  REQUIRE(st.left.cycles.size() == 1);
  const auto& r = st.right.cycles[0];
  CHECK(r.stride_time_s == Approx(131.0 / 120).epsilon(1e-5));
  CHECK(r.cadence_steps_per_min == Approx(120.0 * 120 / 131).epsilon(1e-5));
  CHECK(r.stance_pct == Approx(81.0 / 131 * 100).epsilon(1e-5));
  CHECK(r.double_support_s == Approx(((392 - 377) + (458 - 437)) / 120.0).epsilon(1e-5));
  CHECK(std::isnan(r.step_time_s));  // no left strike before 377
  const auto& l = st.left.cycles[0];
  CHECK(l.step_time_s == Approx((437 - 377) / 120.0).epsilon(1e-5));
  CHECK(l.stance_pct == Approx((522 - 437) / 130.5 * 100).epsilon(1e-5));
  // Lengths: plausible adult walking (the subject walks along -X at about 0.9 m/s).
  CHECK(r.stride_length_mm > 900);
  CHECK(r.stride_length_mm < 1300);
  CHECK(l.step_length_mm > 400);
  CHECK(l.step_length_mm < 700);
}

TEST_CASE("normalise_to_cycle: a cubic over a fractional cycle", "[cycles]") {
  std::vector<double> y(100);
  auto f = [](double i) { return 0.001 * i * i * i - 0.1 * i * i + i; };
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = f(static_cast<double>(i));
  gaitkin::GaitCycle c;
  c.start_frame = 120.5;  // file frames; first frame 100
  c.end_frame = 171.25;
  const auto v = gaitkin::normalise_to_cycle(y, 100, c, 51);
  REQUIRE(v.size() == 51);
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double i = 20.5 + (71.25 - 20.5) * static_cast<double>(k) / 50.0;
    CHECK(v[k] == Approx(f(i)).margin(1e-9));
  }
  // A gap inside the cycle gives NaN there; a cycle past the data is all NaN.
  y[40] = kNan;
  const auto g = gaitkin::normalise_to_cycle(y, 100, c, 51);
  CHECK(std::isnan(g[20]));  // frame index 20.5 + 50.75 * 0.4 = 40.8: inside the gap
  CHECK(std::isfinite(g[0]));
  c.end_frame = 250;
  for (double x : gaitkin::normalise_to_cycle(y, 100, c, 11)) CHECK(std::isnan(x));
}

TEST_CASE("curve statistics across cycles and across trials", "[cycles]") {
  const auto s = gaitkin::curve_stats({{1, 2, 3}, {3, 4, kNan}});
  CHECK(s.mean == std::vector<double>{2, 3, 3});
  CHECK(s.sd[0] == Approx(std::sqrt(2.0)));
  CHECK(s.sd[1] == Approx(std::sqrt(2.0)));
  CHECK(std::isnan(s.sd[2]));
  CHECK(s.n == std::vector<std::size_t>{2, 2, 1});
  // Across trials: the mean of the trial means, SD between them (each trial weighs one).
  const auto a = gaitkin::curve_stats({{0, 0}, {0, 0}, {0, 0}});  // three cycles at 0
  const auto b = gaitkin::curve_stats({{10, 4}});                 // one cycle
  const auto x = gaitkin::across_trials({a, b});
  CHECK(x.mean == std::vector<double>{5, 2});
  CHECK(x.sd[0] == Approx(std::sqrt(50.0)));
  CHECK(x.n == std::vector<std::size_t>{2, 2});
  CHECK_THROWS_AS(gaitkin::curve_stats({{1, 2}, {1}}), gaitkin::InvalidArgument);
}
