// Tests of the in-memory trial (include/gaitkin/trial.hpp).
#include <catch2/catch.hpp>

#include <cmath>

#include "gaitkin/trial.hpp"

using gaitkin::PointKind;
using gaitkin::Trial;

TEST_CASE("points are found with or without the subject prefix, never another subject's",
          "[trial]") {
  Trial t;
  t.rate = 100;
  t.add_point("Test:LASI", PointKind::Marker, 4);
  t.add_point("RASI", PointKind::Marker, 4);
  REQUIRE(t.frame_count() == 4);
  CHECK(t.find("Test:LASI") == std::size_t{0});
  CHECK(t.find("LASI") == std::size_t{0});  // one subject has it: found without the prefix
  // A prefixed query matches that prefix only (this once returned RASI).
  CHECK_FALSE(t.find("Other:RASI").has_value());
  CHECK_FALSE(t.find("Other:LASI").has_value());
  CHECK_FALSE(t.find("SACR").has_value());
  CHECK_THROWS_AS(t.index_of("SACR"), gaitkin::InvalidArgument);
}

TEST_CASE("two subjects: a prefixed lookup stays in its subject, an unprefixed one is refused",
          "[trial]") {
  Trial t;
  t.rate = 100;
  t.add_point("A:LKNE", PointKind::Marker, 2);
  t.add_point("B:LASI", PointKind::Marker, 2);
  t.add_point("A:LASI", PointKind::Marker, 2);
  CHECK_FALSE(t.find("B:LKNE").has_value());  // B has no LKNE: never A's
  CHECK(t.find("B:LASI") == std::size_t{1});
  CHECK(t.find("A:LASI") == std::size_t{2});
  CHECK(t.find("LKNE") == std::size_t{0});  // only A has it
  try {
    (void)t.find("LASI");
    FAIL("an ambiguous name was resolved");
  } catch (const gaitkin::InvalidArgument& e) {
    const std::string what = e.what();
    CHECK(what.find("'B:LASI', 'A:LASI'") != std::string::npos);
  }
  // An exact, unprefixed label wins over prefixed ones; a prefixed query still never takes it
  // while other labels carry prefixes.
  t.add_point("LASI", PointKind::Marker, 2);
  CHECK(t.find("LASI") == std::size_t{3});
  CHECK_FALSE(t.find("C:LASI").has_value());
}

TEST_CASE("a prefixed name finds the label of a file that uses no prefixes", "[trial]") {
  // Nexus writes its C3D without prefixes (SUBJECTS:USES_PREFIXES = 0) and its CSV with them.
  Trial t;
  t.rate = 100;
  t.add_point("LHipAngles", PointKind::Angle, 2);
  t.add_point("LASI", PointKind::Marker, 2);
  CHECK(t.find("Test:LHipAngles") == std::size_t{0});
  CHECK(t.find("Test:LASI") == std::size_t{1});
  CHECK_FALSE(t.find("Test:RASI").has_value());
}

TEST_CASE("add_point keeps existing samples and fills the new point with NaN", "[trial]") {
  Trial t;
  t.rate = 50;
  t.add_point("A", PointKind::Marker, 3);
  for (std::size_t f = 0; f < 3; ++f) t.point(f, 0) = Eigen::Vector3d(f, 10.0 * f, 100.0 * f);
  t.add_point("B", PointKind::Angle, 3);
  for (std::size_t f = 0; f < 3; ++f) {
    CHECK(t.point(f, 0).isApprox(Eigen::Vector3d(f, 10.0 * f, 100.0 * f)));
    CHECK(std::isnan(t.point(f, 1)[0]));
  }
  CHECK_THROWS_AS(t.add_point("C", PointKind::Marker, 5), gaitkin::InvalidArgument);
  CHECK_NOTHROW(t.validate());
  t.rate = 0;
  CHECK_THROWS_AS(t.validate(), gaitkin::InvalidArgument);
}
