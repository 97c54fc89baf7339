// Tests of the in-memory trial (include/gaitkin/trial.hpp).
#include <catch2/catch.hpp>

#include <cmath>

#include "gaitkin/lab_vertical.hpp"
#include "gaitkin/signal/events.hpp"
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

TEST_CASE("lab axes are read from their names, anything else is refused", "[trial][vertical]") {
  using gaitkin::LabAxis;
  CHECK(gaitkin::parse_lab_axis("+Y") == LabAxis{1, 1});
  CHECK(gaitkin::parse_lab_axis("-z") == LabAxis{2, -1});
  CHECK(gaitkin::parse_lab_axis(" X ") == LabAxis{0, 1});
  for (const char* bad : {"", "+", "W", "+XY", "--Z", "Z+", "1"})
    CHECK_FALSE(gaitkin::parse_lab_axis(bad));
  CHECK_THROWS_WITH(gaitkin::lab_axis_from_string("up", "--up"),
                    Catch::Contains("--up: expected one of +X -X +Y -Y +Z -Z, got 'up'"));
  CHECK(LabAxis{1, -1}.name() == "-Y");
  CHECK(LabAxis{}.vector() == Eigen::Vector3d(0, 0, 1));
}

namespace {
gaitkin::Parameter screen(const char* name, const char* value) {
  gaitkin::Parameter p;
  p.name = name;
  p.type = gaitkin::ParameterType::Char;
  p.dimensions = {2};
  p.strings = {value};
  return p;
}
}  // namespace

TEST_CASE("the vertical a C3D states is POINT:Y_SCREEN, unless the screen axes contradict",
          "[trial][vertical]") {
  gaitkin::ParameterSet ps;
  CHECK_FALSE(gaitkin::lab_up_from_parameters(ps));
  ps.groups.push_back(
      {"POINT", "", 1, false, {screen("X_SCREEN", "+X"), screen("Y_SCREEN", "+Y")}});
  CHECK(gaitkin::lab_up_from_parameters(ps) == gaitkin::LabAxis{1, 1});
  ps.groups[0].parameters[0] = screen("X_SCREEN", "-Y");  // both along Y: says nothing
  CHECK_FALSE(gaitkin::lab_up_from_parameters(ps));
  ps.groups[0].parameters[1] = screen("Y_SCREEN", "up");
  CHECK_FALSE(gaitkin::lab_up_from_parameters(ps));
}

TEST_CASE("without pelvis markers the vertical is stated, the file's or assumed +Z",
          "[trial][vertical]") {
  Trial t;
  t.rate = 100;
  t.add_point("LKNE", PointKind::Marker, 3);
  gaitkin::LabVertical v = gaitkin::lab_vertical(t);
  CHECK(v.source == gaitkin::VerticalSource::Assumed);
  CHECK(v.up == gaitkin::LabAxis{});
  CHECK(v.pelvis_frames == 0);
  CHECK(std::isnan(v.pelvis_angle_deg));
  t.up = gaitkin::LabAxis{1, 1};
  CHECK(gaitkin::lab_vertical(t).source == gaitkin::VerticalSource::File);
  gaitkin::LabVerticalOptions o;
  o.stated = gaitkin::LabAxis{0, -1};
  v = gaitkin::lab_vertical(t, o);
  CHECK(v.source == gaitkin::VerticalSource::Stated);
  CHECK(v.up == gaitkin::LabAxis{0, -1});
}

TEST_CASE("a pelvis tilted halfway between axes cannot tell the vertical", "[trial][vertical]") {
  // Pelvis up axis = (ASIS midpoint - sacrum) x (LASI - RASI).
  Trial t;
  t.rate = 100;
  const std::size_t l = t.add_point("LASI", PointKind::Marker, 2);
  const std::size_t r = t.add_point("RASI", PointKind::Marker, 2);
  const std::size_t s = t.add_point("SACR", PointKind::Marker, 2);
  // (0, 100, 99.5) x (-240, 0, 0) = (0, -23880, 24000): 44.86 deg from +Z, nearer than -Y.
  for (std::size_t f = 0; f < 2; ++f) {
    t.point(f, l) = Eigen::Vector3d(-120, 0, 0);
    t.point(f, r) = Eigen::Vector3d(120, 0, 0);
    t.point(f, s) = Eigen::Vector3d(0, -100, -99.5);
  }
  const gaitkin::LabVertical v = gaitkin::lab_vertical(t);
  CHECK(v.source == gaitkin::VerticalSource::Inferred);
  CHECK(v.up == gaitkin::LabAxis{2, 1});
  CHECK(v.pelvis_angle_deg == Approx(std::atan2(23880.0, 24000.0) * 180 / 3.14159265358979));
  CHECK(v.pelvis_frames == 2);
  // Up along (1, 1, 1) / sqrt 3, 54.7 deg from every axis: lateral L = (1, -1, 0) / sqrt 2,
  // anterior A = L x up = (-1, -1, 2) / sqrt 6; LASI, RASI = +-120 L, SACR = -100 A.
  const Eigen::Vector3d L = Eigen::Vector3d(1, -1, 0).normalized();
  const Eigen::Vector3d A = Eigen::Vector3d(-1, -1, 2).normalized();
  for (std::size_t f = 0; f < 2; ++f) {
    t.point(f, l) = 120 * L;
    t.point(f, r) = -120 * L;
    t.point(f, s) = -100 * A;
  }
  CHECK_THROWS_WITH(gaitkin::lab_vertical(t), Catch::Contains("no lab axis is near it"));
  // Stated, the same pelvis contradicts it.
  gaitkin::LabVerticalOptions o;
  o.stated = gaitkin::LabAxis{};
  CHECK_THROWS_WITH(gaitkin::lab_vertical(t, o), Catch::Contains("54.7"));
}

TEST_CASE("level force plates confirm the vertical's axis for a pelvis tilted past 45 deg",
          "[trial][vertical]") {
  // Anterior (0, cos 50, sin 50) x lateral (-1, 0, 0) = (0, -sin 50, cos 50): 50 deg from +Z,
  // 40 from -Y. Without plates the pelvis says -Y; one level plate fixes the axis at Z, and
  // the pelvis then only has to point up.
  Trial t;
  t.rate = 100;
  const std::size_t l = t.add_point("LASI", PointKind::Marker, 1);
  const std::size_t r = t.add_point("RASI", PointKind::Marker, 1);
  const std::size_t s = t.add_point("SACR", PointKind::Marker, 1);
  const double a = 50 * 3.14159265358979323846 / 180;
  t.point(0, l) = Eigen::Vector3d(-120, 0, 0);
  t.point(0, r) = Eigen::Vector3d(120, 0, 0);
  t.point(0, s) = -100 * Eigen::Vector3d(0, std::cos(a), std::sin(a));
  t.up = gaitkin::LabAxis{};
  CHECK_THROWS_WITH(gaitkin::lab_vertical(t), Catch::Contains("the data look -Y-up"));
  gaitkin::Parameter corners;
  corners.name = "CORNERS";
  corners.type = gaitkin::ParameterType::Float;
  corners.dimensions = {3, 4, 1};
  corners.numbers = {0, 0, 0, 500, 0, 0, 500, 600, 0, 0, 600, 0};
  t.parameters.groups.push_back({"FORCE_PLATFORM", "", 1, false, {corners}});
  const gaitkin::LabVertical v = gaitkin::lab_vertical(t);
  CHECK(v.up == gaitkin::LabAxis{});
  CHECK(v.plates == 1);
  CHECK(v.plate_angle_deg == 0.0);
  CHECK(v.pelvis_angle_deg == Approx(50.0));
  // The plates fix the axis, not the sign: the pelvis still refuses -Z.
  t.up = gaitkin::LabAxis{2, -1};
  CHECK_THROWS_WITH(gaitkin::lab_vertical(t), Catch::Contains("the pelvis points down"));
  // A plate standing on its edge for the stated vertical is refused.
  t.up = gaitkin::LabAxis{1, -1};
  CHECK_THROWS_WITH(gaitkin::lab_vertical(t),
                    Catch::Contains("force plate 1") && Catch::Contains("tilted 90"));
}

TEST_CASE("the two clocks are named apart: tables from the first frame, events from frame 1",
          "[trial]") {
  Trial t;
  t.rate = 120;
  t.first_frame = 695;  // Movement_trial
  t.add_point("A", PointKind::Marker, 3);
  CHECK(t.frame_number(0) == 695);
  CHECK(t.frame_number(2) == 697);
  CHECK(t.time_since_first_frame(0) == 0.0);
  CHECK(t.time_since_first_frame(2) == 2.0 / 120);
  // The same frame on the C3D EVENT clock: (695 - 1) / 120 s.
  CHECK(gaitkin::c3d_event_time(t.frame_number(0), t.rate) == Approx(694.0 / 120));
  CHECK(gaitkin::frame_of_c3d_event_time(694.0 / 120, t.rate) == Approx(695));
}

TEST_CASE("a label one subject repeats is found, the first in file order", "[trial]") {
  Trial t;
  t.rate = 100;
  t.add_point("A:RANK", PointKind::Marker, 1);
  t.add_point("A:RANK", PointKind::Marker, 1);
  t.add_point("B:LKNE", PointKind::Marker, 1);
  CHECK(t.find("RANK") == std::optional<std::size_t>(0));  // was: "ambiguous"
  CHECK(t.find("A:RANK") == std::optional<std::size_t>(0));
  t.add_point("B:RANK", PointKind::Marker, 1);
  CHECK_THROWS_WITH(t.find("RANK"), Catch::Contains("'A:RANK', 'B:RANK'"));
}
