// Global optimisation without the Ceres path: a program that includes the gom umbrella but not
// gom/residuals.hpp compiles and links without Ceres (this one links gaitkin::core only),
// solves with the analytic and per-segment methods, and refuses Method::Ceres with a message
// naming the header that brings it (the gaitkin command, with gom/batch.hpp, is such a
// program: docs/architecture.md).
#include <cmath>
#include <limits>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/gom.hpp"

#include <catch2/catch.hpp>

using namespace gaitkin;

TEST_CASE("without gom/residuals.hpp, solve_frames refuses Method::Ceres and runs the others",
          "[gom]") {
  const gom::Model model = gom::hinge_knee_model();
  std::vector<double> markers(3 * model.marker_count(), std::numeric_limits<double>::quiet_NaN());
  gom::BatchOptions opt;
  opt.method = gom::Method::Ceres;
  CHECK_THROWS_AS(gom::solve_frames(model, markers, opt), InvalidArgument);
  CHECK_THROWS_WITH(
      gom::solve_frames(model, markers, opt),
      Catch::Contains("gaitkin/gom/residuals.hpp") && Catch::Contains("got Method::Ceres"));
  for (gom::Method m : {gom::Method::Analytic, gom::Method::Segment}) {
    opt.method = m;
    const gom::TrialResult r = gom::solve_frames(model, markers, opt);
    REQUIRE(r.frame_count == 1);
    CHECK(r.frames[0].status == gom::SolveStatus::TooFewMarkers);
    CHECK(std::isnan(r.q[0]));
  }
}
