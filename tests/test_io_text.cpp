// Tests of the text formats: gaitkin CSV and gaitkin::Table (io/csv.hpp), Vicon Nexus CSV
// exports (io/vicon_csv.hpp), OpenSim TRC (io/trc.hpp) and MOT (io/mot.hpp).
//
// Expected values come from the files themselves, read by hand (awk on
// tests/data/vicon-pig/Movement_trial.csv; the values of Test:LFE's TX..TZ agree with the
// LFEO point of Movement_trial.c3d), from hand-written snippets, or from write-read round trips.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "gaitkin/io/c3d.hpp"
#include "gaitkin/io/camera_json.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/model_json.hpp"
#include "gaitkin/io/mot.hpp"
#include "gaitkin/io/norms.hpp"
#include "gaitkin/io/subject_json.hpp"
#include "gaitkin/io/trc.hpp"
#include "gaitkin/io/vicon_csv.hpp"
#include "gaitkin/table.hpp"
#include "support/corrupt.hpp"

using Catch::Matchers::Contains;
using gaitkin::FormatError;
using gaitkin::PointKind;
using gaitkin::Table;
using gaitkin::Trial;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string data_path(const std::string& name) {
  return std::string(GAITKIN_TEST_DATA_DIR) + "/" + name;
}

// Writes `content` to a file in the build tree and returns its path.
std::string write_temp(const std::string& name, const std::string& content) {
  const std::string path = std::string(GAITKIN_BINARY_DIR) + "/io_text_" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  return path;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `f`, which must throw FormatError naming `file` and `line`.
template <typename F>
void require_format_error(F&& f, const std::string& file, std::uint64_t line) {
  try {
    f();
  } catch (const FormatError& e) {
    CHECK(e.file() == file);
    CHECK(e.offset() == line);
    CHECK_THAT(e.what(), Contains("line " + std::to_string(line) + ":"));
    return;
  }
  FAIL("expected a FormatError for " << file << " line " << line);
}

// Same positions, NaN where NaN, exact elsewhere.
void check_same_positions(const Trial& a, const Trial& b) {
  REQUIRE(a.positions.size() == b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    if (std::isnan(a.positions[i])) {
      CHECK(std::isnan(b.positions[i]));
    } else {
      CHECK(a.positions[i] == b.positions[i]);
    }
  }
}

// A small trial with a gap, awkward numbers and a subject prefix.
Trial sample_trial(double rate, int first_frame) {
  Trial t;
  t.rate = rate;
  t.first_frame = first_frame;
  t.add_point("Sub:LASI", PointKind::Marker, 4);
  t.add_point("Sub:RASI", PointKind::Marker, 4);
  t.add_point("Sub:LHipAngles", PointKind::Angle, 4);
  for (std::size_t f = 0; f < 4; ++f) {
    t.point(f, 0) = Eigen::Vector3d(0.1 * f + 1.0 / 3.0, -1234.5678901234567, 1e-7 * f);
    t.point(f, 1) = Eigen::Vector3d(std::sqrt(2.0) * f, 987654.3210987654, -0.0);
    t.point(f, 2) = Eigen::Vector3d(3.141592653589793 * f, -2.0 / 7.0, 12.0);
  }
  t.point(2, 1) = Eigen::Vector3d(kNaN, kNaN, kNaN);  // an occluded marker
  t.point(3, 2)[1] = kNaN;                            // one missing component
  return t;
}

}  // namespace

// ---- Vicon Nexus CSV export -----------------------------------------------------------------

TEST_CASE("Vicon CSV: Movement_trial.csv holds Plug-in-Gait model outputs", "[io][csv][vicon]") {
  const std::string path = data_path("vicon-pig/Movement_trial.csv");
  CHECK(gaitkin::io::is_vicon_csv(slurp(path)));
  const Trial t = gaitkin::io::read_csv(path);  // dispatches on the content
  CHECK_NOTHROW(t.validate());
  CHECK(t.rate == 120.0);
  CHECK(t.first_frame == 695);
  CHECK(t.frame_count() == 323);  // frames 695..1017
  // 417 data columns: 19 bones of 9 columns (3 points each), the rest triples.
  CHECK(t.point_count() == (417 - 19 * 9) / 3 + 19 * 3);

  const std::size_t last = 322;
  const std::size_t hip = t.index_of("Test:LHipAngles");
  CHECK(t.kinds[hip] == PointKind::Angle);
  CHECK(t.point(0, hip).x() == 38.6478);
  CHECK(t.point(0, hip).y() == 1.31937);
  CHECK(t.point(0, hip).z() == 36.3043);
  CHECK(t.point(last, hip).x() == 30.9085);
  CHECK(t.point(last, hip).y() == -3.73713);
  CHECK(t.point(last, hip).z() == 35.98);

  // The femur bone Test:LFE: RX..RZ, TX..TZ (the origin, LFEO in the C3D), SX..SZ.
  const std::size_t origin = t.index_of("Test:LFEO");
  CHECK(t.kinds[origin] == PointKind::ModelOutput);
  CHECK(t.point(0, origin).x() == 1007.22);
  CHECK(t.point(0, origin).y() == 127.194);
  CHECK(t.point(0, origin).z() == 1219.26);
  CHECK(t.point(last, origin).x() == -236.583);
  CHECK(t.point(last, origin).y() == 119.707);
  CHECK(t.point(last, origin).z() == 265.438);
  const std::size_t rotation = t.index_of("Test:LFE_R");
  CHECK(t.point(0, rotation).x() == 19.0427);
  CHECK(t.point(0, rotation).y() == 2.32734);
  CHECK(t.point(0, rotation).z() == 149.613);
  CHECK(t.point(last, rotation).x() == 1.82308);
  const std::size_t size = t.index_of("Test:LFE_S");
  CHECK(t.point(0, size).x() == 426.86);
  CHECK(t.point(last, size).z() == 414.866);
  CHECK_FALSE(t.find("Test:LFE").has_value());

  // Gaps: Test:LAnkleForce is empty at frame 695 and from frame 1014 on.
  const std::size_t force = t.index_of("Test:LAnkleForce");
  CHECK(t.kinds[force] == PointKind::Force);
  CHECK(std::isnan(t.point(0, force).x()));
  CHECK(t.point(1013 - 695, force).x() == 2.03873);
  CHECK(t.point(1013 - 695, force).y() == 0.763182);
  CHECK(t.point(1013 - 695, force).z() == 0.809309);
  CHECK(std::isnan(t.point(1014 - 695, force).z()));

  CHECK(t.kinds[t.index_of("Test:LAnkleMoment")] == PointKind::Moment);
  CHECK(t.kinds[t.index_of("Test:LAnklePower")] == PointKind::Power);
  CHECK(t.kinds[t.index_of("Test:LAbsAnkleAngle")] == PointKind::Angle);
  CHECK(t.kinds[t.index_of("Test:LNormalisedGRF")] == PointKind::Force);
  const std::size_t com = t.index_of("Test:CentreOfMass");
  CHECK(t.kinds[com] == PointKind::ModelOutput);
  CHECK(t.point(0, com).x() == 1046.47);
  CHECK(t.point(last, com).z() == 788.225);
  CHECK(t.find("LHipAngles") == hip);  // the subject prefix is optional in look-ups
  CHECK(t.analog.labels.empty());
}

namespace {
// Devices at twice the point rate, Trajectories in metres, Model Outputs with a bone and a
// scalar, sections over different frame ranges.
const char* const kViconSnippet =
    "Devices\r\n"
    "200,,,\r\n"
    ",,Plate,\r\n"
    "Frame,Sub Frame,Fx,Fz\r\n"
    ",,N,N\r\n"
    "10,0,1,2\r\n"
    "10,1,3,4\r\n"
    "11,0,5,6\r\n"
    "11,1,7,8\r\n"
    "\r\n"
    "Trajectories\r\n"
    "100\r\n"
    ",,Sub:LASI,,,Sub:RASI,,\r\n"
    "Frame,Sub Frame,X,Y,Z,X,Y,Z\r\n"
    ",,m,m,m,m,m,m\r\n"
    "10,0,0.5,0.25,1.5,,,\r\n"
    "11,0,0.75,-0.125,2,1,2,3\r\n"
    ",,,,,,,\r\n"
    "Model Outputs\n"
    "100\n"
    ",,Sub:LKneeAngles,,,Sub:LTI,,,,,,,,,Sub:Count\n"
    "Frame,Sub Frame,X,Y,Z,RX,RY,RZ,TX,TY,TZ,SX,SY,SZ,X\n"
    ",,deg,deg,deg,deg,deg,deg,mm,mm,mm,mm,mm,mm,\n"
    "11,0,5,6,7,1,2,3,4,5,6,7,8,9,42\n"
    "12,0,,,,,,,,,,,,,\n";
}  // namespace

TEST_CASE("Vicon CSV: sections, bones, scalars, units and devices", "[io][csv][vicon]") {
  const Trial t = gaitkin::io::read_csv_text(kViconSnippet, "snippet.csv");
  CHECK_NOTHROW(t.validate());
  CHECK(t.rate == 100.0);
  CHECK(t.first_frame == 10);
  REQUIRE(t.frame_count() == 3);  // 10..12, the union of the sections
  CHECK(t.source_units == "m");
  REQUIRE(t.point_count() == 2 + 1 + 3 + 1);

  const std::size_t lasi = t.index_of("Sub:LASI");
  CHECK(t.kinds[lasi] == PointKind::Marker);
  CHECK(t.point(0, lasi).isApprox(Eigen::Vector3d(500, 250, 1500)));  // metres to mm
  CHECK(t.point(1, lasi).isApprox(Eigen::Vector3d(750, -125, 2000)));
  CHECK(std::isnan(t.point(2, lasi).x()));  // no Trajectories row for frame 12
  const std::size_t rasi = t.index_of("Sub:RASI");
  CHECK(std::isnan(t.point(0, rasi).y()));
  CHECK(t.point(1, rasi).isApprox(Eigen::Vector3d(1000, 2000, 3000)));

  const std::size_t knee = t.index_of("Sub:LKneeAngles");
  CHECK(t.kinds[knee] == PointKind::Angle);
  CHECK(std::isnan(t.point(0, knee).x()));  // no Model Outputs row for frame 10
  CHECK(t.point(1, knee) == Eigen::Vector3d(5, 6, 7));
  CHECK(std::isnan(t.point(2, knee).z()));
  CHECK(t.point(1, t.index_of("Sub:LTI_R")) == Eigen::Vector3d(1, 2, 3));
  CHECK(t.point(1, t.index_of("Sub:LTIO")) == Eigen::Vector3d(4, 5, 6));
  CHECK(t.point(1, t.index_of("Sub:LTI_S")) == Eigen::Vector3d(7, 8, 9));
  const std::size_t count = t.index_of("Sub:Count");
  CHECK(t.kinds[count] == PointKind::Scalar);
  CHECK(t.point(1, count).x() == 42);
  CHECK(std::isnan(t.point(1, count).y()));

  CHECK(t.analog.rate == 200.0);
  REQUIRE(t.analog.labels.size() == 2);
  CHECK(t.analog.labels[0] == "Plate.Fx");
  CHECK(t.analog.labels[1] == "Plate.Fz");
  CHECK(t.analog.units[1] == "N");
  REQUIRE(t.analog.samples.rows() == 4);
  REQUIRE(t.analog.samples.cols() == 2);
  CHECK(t.analog.samples(0, 0) == 1);
  CHECK(t.analog.samples(1, 0) == 3);
  CHECK(t.analog.samples(3, 1) == 8);
}

TEST_CASE("Vicon CSV: sub frames in a point section are skipped", "[io][csv][vicon]") {
  const Trial t = gaitkin::io::read_csv_text(
      "Trajectories\n200\n,,A,,\nFrame,Sub Frame,X,Y,Z\n,,mm,mm,mm\n"
      "1,0,1,2,3\n1,1,9,9,9\n2,0,4,5,6\n2,1,9,9,9\n",
      "sub.csv");
  CHECK(t.rate == 100.0);
  REQUIRE(t.frame_count() == 2);
  CHECK(t.point(0, 0) == Eigen::Vector3d(1, 2, 3));
  CHECK(t.point(1, 0) == Eigen::Vector3d(4, 5, 6));
}

TEST_CASE("Vicon CSV: malformed exports name the file and line", "[io][csv][vicon][errors]") {
  using gaitkin::io::read_csv;
  const std::string head = "Trajectories\n100\n,,A,,\nFrame,Sub Frame,X,Y,Z\n,,mm,mm,mm\n";
  SECTION("ragged row") {
    const auto p = write_temp("vicon_ragged.csv", head + "1,0,1,2,3\n2,0,1,2\n");
    require_format_error([&] { read_csv(p); }, p, 7);
  }
  SECTION("non-numeric cell") {
    const auto p = write_temp("vicon_text.csv", head + "1,0,1,abc,3\n");
    require_format_error([&] { read_csv(p); }, p, 6);
  }
  SECTION("frames that skip") {
    const auto p = write_temp("vicon_skip.csv", head + "1,0,1,2,3\n3,0,1,2,3\n");
    require_format_error([&] { read_csv(p); }, p, 7);
  }
  SECTION("missing sub-column row") {
    const auto p = write_temp("vicon_nosub.csv", "Trajectories\n100\n,,A,,\n");
    require_format_error([&] { read_csv(p); }, p, 4);
  }
  SECTION("a rate line that is not a number") {
    const auto p = write_temp("vicon_rate.csv",
                              "Trajectories\n100\n,,A,,\nFrame,Sub Frame,X\n\n"
                              "Model Outputs\nfast\n");
    require_format_error([&] { read_csv(p); }, p, 7);
  }
  SECTION("sub-columns that are not X,Y,Z triples") {
    const auto p = write_temp("vicon_axes.csv",
                              "Model Outputs\n100\n,,A,,\n"
                              "Frame,Sub Frame,X,Z,Y\n1,0,1,2,3\n");
    require_format_error([&] { read_csv(p); }, p, 4);
    const auto q = write_temp("vicon_two.csv",
                              "Model Outputs\n100\n,,A,\n"
                              "Frame,Sub Frame,X,Y\n1,0,1,2\n");
    require_format_error([&] { read_csv(q); }, q, 4);
  }
  SECTION("a second section of the same name") {
    const auto p = write_temp("vicon_twice.csv", head + "1,0,1,2,3\n\n" + head);
    require_format_error([&] { read_csv(p); }, p, 8);
  }
  SECTION("sections at different rates") {
    const auto p = write_temp("vicon_rates.csv", head +
                                                     "1,0,1,2,3\n\nModel Outputs\n50\n,,B,,\n"
                                                     "Frame,Sub Frame,X,Y,Z\n1,0,1,2,3\n");
    require_format_error([&] { read_csv(p); }, p, 9);
  }
  SECTION("an unknown length unit") {
    const auto p = write_temp("vicon_unit.csv",
                              "Trajectories\n100\n,,A,,\n"
                              "Frame,Sub Frame,X,Y,Z\n,,ft,ft,ft\n1,0,1,2,3\n");
    require_format_error([&] { read_csv(p); }, p, 5);
  }
}

// ---- gaitkin CSV layout ---------------------------------------------------------------------

TEST_CASE("gaitkin CSV: a hand-written file", "[io][csv]") {
  const std::string p = write_temp("hand.csv",
                                   "frame,time,LASI_X,LASI_Y,LASI_Z,LHipAngles_X,LHipAngles_Y,"
                                   "LHipAngles_Z\r\n"
                                   "5,0,1.5,2.5,3.5,10,20,30\r\n"
                                   "6,0.01,,,,11,21,31\r\n"
                                   "7,0.02,1.75,nan,3.75,12,+22,3.2e1\r\n");
  CHECK_FALSE(gaitkin::io::is_vicon_csv(slurp(p)));
  const Trial t = gaitkin::io::read_csv(p);
  CHECK_NOTHROW(t.validate());
  CHECK(t.rate == 100.0);
  CHECK(t.first_frame == 5);
  REQUIRE(t.frame_count() == 3);
  REQUIRE(t.point_count() == 2);
  CHECK(t.labels[0] == "LASI");
  CHECK(t.kinds[0] == PointKind::Marker);
  CHECK(t.labels[1] == "LHipAngles");
  CHECK(t.kinds[1] == PointKind::Angle);
  CHECK(t.point(0, 0) == Eigen::Vector3d(1.5, 2.5, 3.5));
  CHECK(std::isnan(t.point(1, 0).x()));
  CHECK(std::isnan(t.point(2, 0).y()));
  CHECK(t.point(2, 0).z() == 3.75);
  CHECK(t.point(2, 1) == Eigen::Vector3d(12, 22, 32));
}

TEST_CASE("gaitkin CSV: the rate comes from the time column", "[io][csv]") {
  using gaitkin::io::read_csv_text;
  // Times printed with 4 decimals at 120 Hz: the integer rate that explains them.
  CHECK(read_csv_text("time,A_X,A_Y,A_Z\n0,1,2,3\n0.0083,1,2,3\n0.0167,1,2,3\n0.025,1,2,3\n", "a")
            .rate == 120.0);
  // No frame column: frames count from 0.
  CHECK(read_csv_text("time,A_X,A_Y,A_Z\n0,1,2,3\n0.5,1,2,3\n", "a").first_frame == 0);
  // A rate that is not an integer, times rounded to 5 decimals: (rows - 1) / span.
  const Trial odd = read_csv_text("time,A_X,A_Y,A_Z\n0,1,2,3\n0.01668,1,2,3\n0.03337,1,2,3\n", "a");
  CHECK(odd.rate == Approx(2 / 0.03337));
  // One row: no rate unless one is given.
  require_format_error([] { read_csv_text("frame,time\n1,0\n", "one.csv"); }, "one.csv", 1);
  CHECK(read_csv_text("frame,time\n1,0\n", "one.csv", 50.0).rate == 50.0);
  require_format_error([] { read_csv_text("A_X,A_Y,A_Z\n1,2,3\n", "notime.csv"); }, "notime.csv",
                       1);
  // Unevenly spaced rows.
  require_format_error(
      [] { read_csv_text("time,A_X,A_Y,A_Z\n0,1,2,3\n0.001,1,2,3\n0.02,1,2,3\n", "u.csv"); },
      "u.csv", 3);
}

TEST_CASE("gaitkin CSV: the written layout", "[io][csv]") {
  Trial t;
  t.rate = 4;
  t.first_frame = 7;
  t.add_point("Sub:LASI", PointKind::Marker, 2);
  t.point(0, 0) = Eigen::Vector3d(1.5, -2, 0.1);
  t.point(1, 0) = Eigen::Vector3d(kNaN, 3, 1e-9);
  std::ostringstream out;
  gaitkin::io::write_csv(out, t);
  CHECK(out.str() ==
        "frame,time,LASI_X,LASI_Y,LASI_Z\n"
        "7,0,1.5,-2,0.1\n"
        "8,0.25,,3,1e-09\n");
  // "-" is standard output.
  std::ostringstream captured;
  std::streambuf* old = std::cout.rdbuf(captured.rdbuf());
  try {
    gaitkin::io::write_csv("-", t);
  } catch (...) {
    std::cout.rdbuf(old);
    throw;
  }
  std::cout.rdbuf(old);
  CHECK(captured.str() == out.str());
  // Labels equal without their subject prefix keep their prefixes (see the next cases).
  t.add_point("Other:LASI", PointKind::Marker, 2);
  std::ostringstream two;
  gaitkin::io::write_csv(two, t);
  CHECK(two.str().rfind("frame,time,Sub:LASI_X,Sub:LASI_Y,Sub:LASI_Z,Other:LASI_X,", 0) == 0);
}

// ---- duplicate and empty labels -------------------------------------------------------------

namespace {

// The quirks of issue 14 item 5 in one trial: a label repeated (three RANK), two subjects
// sharing a name (PersonA:PELV, PersonB:PELV), an empty and a blank label, and real labels
// (RANK_2, POINT5) equal to names the renaming would generate. Point p (0-based) in frame f is
// at (100 (p + 1) + f, -10 (p + 1), p + 1 + 0.5 f).
Trial quirky_trial() {
  Trial t;
  t.rate = 100;
  t.first_frame = 1;
  for (const char* label :
       {"RANK", "PersonA:PELV", "RANK", "PersonB:PELV", "", "RANK_2", "  ", "POINT5", "RANK"})
    t.add_point(label, PointKind::Marker, 2);
  for (std::size_t f = 0; f < 2; ++f)
    for (std::size_t p = 0; p < t.point_count(); ++p) {
      const double k = static_cast<double>(p + 1);
      t.point(f, p) = Eigen::Vector3d(100 * k + static_cast<double>(f), -10 * k,
                                      k + 0.5 * static_cast<double>(f));
    }
  return t;
}

// The names the documented rule gives quirky_trial(), worked out by hand (docs/io.md).
const std::vector<std::string> kQuirkyNames = {
    "RANK",          // the first RANK keeps its name
    "PersonA:PELV",  // PELV is also PersonB's: the prefix is kept
    "RANK_3",        // second RANK: RANK_2 is point 6's own label, so _3
    "PersonB:PELV",
    "POINT5_2",  // empty label, point 5; POINT5 is point 8's own label
    "RANK_2",    // a real label, written as it is
    "POINT7",    // blank label, point 7
    "POINT5",    // a real label
    "RANK_4",    // third RANK: _3 is taken by the second
};

// A trial of one frame with these labels, markers but the last, which is of kind `last`.
Trial one_frame_trial(const std::vector<std::string>& labels, PointKind last = PointKind::Marker) {
  Trial t;
  t.rate = 10;
  for (std::size_t i = 0; i < labels.size(); ++i)
    t.add_point(labels[i], i + 1 == labels.size() ? last : PointKind::Marker, 1);
  return t;
}

std::string csv_header(const std::vector<std::string>& names) {
  std::string h = "frame,time";
  for (const std::string& n : names) h += "," + n + "_X," + n + "_Y," + n + "_Z";
  return h + "\n";
}

}  // namespace

TEST_CASE("output names: duplicate, multi-subject and empty labels", "[io][csv][labels]") {
  using gaitkin::PointRenameReason;
  const Trial t = quirky_trial();
  const gaitkin::OutputPointNames out = gaitkin::output_point_names(t);
  CHECK(out.points == std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8});
  CHECK(out.names == kQuirkyNames);
  REQUIRE(out.renames.size() == 6);  // every point but RANK, RANK_2 and POINT5
  const auto& r = out.renames;
  CHECK(r[0].point == 1);
  CHECK(r[0].reason == PointRenameReason::SubjectPrefixKept);
  CHECK(r[0].message() ==
        "point 2 'PersonA:PELV' written as 'PersonA:PELV' "
        "(2 labels are 'PELV' without their subject prefix)");
  CHECK(r[1].point == 2);
  CHECK(r[1].reason == PointRenameReason::RepeatedLabel);
  CHECK(r[1].name == "RANK_3");
  CHECK(r[1].message() ==
        "point 3 'RANK' written as 'RANK_3' (the label occurs 3 times; 'RANK_2' is taken)");
  CHECK(r[2].point == 3);
  CHECK(r[2].reason == PointRenameReason::SubjectPrefixKept);
  CHECK(r[3].point == 4);
  CHECK(r[3].reason == PointRenameReason::EmptyLabel);
  CHECK(r[3].message() == "point 5 '' written as 'POINT5_2' (empty label; 'POINT5' is taken)");
  CHECK(r[4].point == 6);
  CHECK(r[4].message() == "point 7 '  ' written as 'POINT7' (empty label)");
  CHECK(r[5].point == 8);
  CHECK(r[5].label == "RANK");
  CHECK(r[5].name == "RANK_4");
  CHECK(r[5].message() ==
        "point 9 'RANK' written as 'RANK_4' (the label occurs 3 times; 'RANK_3' is taken)");

  // Two RANK only: the second is RANK_2, in the message's words "twice".
  const Trial two = one_frame_trial({"Sub:RANK", "Sub:RANK"});
  const auto names = gaitkin::output_point_names(two);
  CHECK(names.names == std::vector<std::string>{"RANK", "RANK_2"});
  REQUIRE(names.renames.size() == 1);
  CHECK(names.renames[0].message() ==
        "point 2 'Sub:RANK' written as 'RANK_2' (the label occurs twice)");

  // The rule looks at the points written: a TRC (markers) holding one PELV needs no prefix.
  const Trial kinds = one_frame_trial({"A:PELV", "B:PELV"}, PointKind::Angle);
  CHECK(gaitkin::output_point_names(kinds).names == std::vector<std::string>{"A:PELV", "B:PELV"});
  const auto markers = gaitkin::output_point_names(kinds, gaitkin::PointFilter::Markers);
  CHECK(markers.points == std::vector<std::size_t>{0});
  CHECK(markers.names == std::vector<std::string>{"PELV"});
  CHECK(markers.renames.empty());
  // A label with a prefix and one without share a name: both are written as they are.
  const Trial mixed = one_frame_trial({"PELV", "A:PELV"});
  const auto m = gaitkin::output_point_names(mixed);
  CHECK(m.names == std::vector<std::string>{"PELV", "A:PELV"});
  REQUIRE(m.renames.size() == 1);
  CHECK(m.renames[0].point == 1);
  // Without duplicates nothing is renamed and the prefixes are dropped, as always.
  const auto plain = gaitkin::output_point_names(sample_trial(100, 1));
  CHECK(plain.names == std::vector<std::string>{"LASI", "RASI", "LHipAngles"});
  CHECK(plain.renames.empty());
}

TEST_CASE("CSV and TRC: duplicate and empty labels are written renamed and read back",
          "[io][csv][trc][labels]") {
  const Trial t = quirky_trial();
  std::stringstream csv;
  const auto renames = gaitkin::io::write_csv(csv, t);
  CHECK(renames.size() == gaitkin::output_point_names(t).renames.size());
  const std::string text = csv.str();
  CHECK(text.substr(0, text.find('\n') + 1) == csv_header(kQuirkyNames));
  CHECK_THAT(text, Contains("\n1,0,100,-10,1,200,-20,2,300,-30,3,"));
  // Reading back: each column triple is a point named as written (PersonA:PELV_X is the point
  // PersonA:PELV, RANK_3_X the point RANK_3), values exact.
  const Trial back = gaitkin::io::read_csv(csv, "quirky.csv");
  CHECK(back.labels == kQuirkyNames);
  check_same_positions(t, back);
  CHECK(back.index_of("PersonA:PELV") == 1);
  // Written again, nothing moves: the prefixed names are still needed, the others unique.
  std::ostringstream again;
  gaitkin::io::write_csv(again, back);
  CHECK(again.str() == text);

  std::stringstream trc;
  const auto trc_renames = gaitkin::io::write_trc(trc, t, "q.trc");
  CHECK(trc_renames.size() == renames.size());
  std::string names_row = "Frame#\tTime";
  for (const std::string& n : kQuirkyNames) names_row += "\t" + n + "\t\t";
  CHECK_THAT(trc.str(), Contains("\n" + names_row + "\n"));
  const Trial from_trc = gaitkin::io::read_trc(trc, "q.trc");
  CHECK(from_trc.labels == kQuirkyNames);
  check_same_positions(t, from_trc);

  // A trial without duplicates: write_csv returns no renames.
  std::ostringstream plain;
  CHECK(gaitkin::io::write_csv(plain, sample_trial(100, 1)).empty());
}

TEST_CASE("C3D: duplicate_labels.c3d (made from the specification) reads as written",
          "[io][c3d][labels]") {
  const Trial t = gaitkin::io::read_c3d(data_path("c3d-quirks/duplicate_labels.c3d"));
  REQUIRE(t.labels == std::vector<std::string>{"RANK", "PersonA:PELV", "RANK", "PersonB:PELV", "",
                                               "RANK_2", "LASI", "RANK"});
  REQUIRE(t.frame_count() == 3);
  // The generator's values: point k (1-based), frame f: (100 k + f, -10 k, k + 0.5 f).
  for (std::size_t f = 0; f < 3; ++f)
    for (std::size_t p = 0; p < 8; ++p) {
      const double k = static_cast<double>(p + 1), ff = static_cast<double>(f);
      if (p == 2 && f == 1) {
        CHECK(std::isnan(t.point(f, p).x()));
        continue;
      }
      CHECK(t.point(f, p) == Eigen::Vector3d(100 * k + ff, -10 * k, k + 0.5 * ff));
    }
  // Lookups by name take the first in file order.
  CHECK(t.index_of("RANK") == 0);
  CHECK(gaitkin::output_point_names(t).names ==
        std::vector<std::string>{"RANK", "PersonA:PELV", "RANK_3", "PersonB:PELV", "POINT5",
                                 "RANK_2", "LASI", "RANK_4"});
  // C3D to C3D keeps the labels as they were, duplicates and the empty one included.
  const std::string p = std::string(GAITKIN_BINARY_DIR) + "/io_text_duplicate_labels.c3d";
  gaitkin::io::write_c3d(t, p);
  CHECK(gaitkin::io::read_c3d(p).labels == t.labels);
}

TEST_CASE("gaitkin CSV: write then read is exact, gaps kept", "[io][csv]") {
  const auto rate = GENERATE(100.0, 120.0, 59.94, 1000.0 / 3.0);
  const Trial t = sample_trial(rate, 695);
  const std::string p = std::string(GAITKIN_BINARY_DIR) + "/io_text_roundtrip.csv";
  gaitkin::io::write_csv(p, t);
  const Trial back = gaitkin::io::read_csv(p);
  CHECK(back.rate == rate);
  CHECK(back.first_frame == 695);
  REQUIRE(back.labels == std::vector<std::string>{"LASI", "RASI", "LHipAngles"});
  CHECK(back.kinds ==
        std::vector<PointKind>{PointKind::Marker, PointKind::Marker, PointKind::Angle});
  check_same_positions(t, back);
}

TEST_CASE("gaitkin CSV: a table row of only NaN survives a write and a read", "[io][csv]") {
  // written as ",", such a row read back as a blank line: dropped at the end, an error inside
  // (found by tests/fuzz/fuzz_text)
  const double nan = std::numeric_limits<double>::quiet_NaN();
  gaitkin::Table t;
  t.names = {"a", "b", "c"};
  t.columns = {{nan, 1, nan}, {nan, 2, nan}, {nan, 3, nan}};
  std::ostringstream out;
  gaitkin::io::write_csv(out, t);
  CHECK(out.str() == "a,b,c\n\"\",,\n1,2,3\n\"\",,\n");
  const gaitkin::Table back = gaitkin::io::detail::parse_csv_table(out.str(), "t.csv");
  REQUIRE(back.row_count() == 3);
  CHECK(std::isnan(back.columns[0][0]));
  CHECK(std::isnan(back.columns[2][2]));
  CHECK(back.columns[1][1] == 2.0);
  // one column: a NaN row is "" too, not a blank line (which pandas and R would drop)
  gaitkin::Table one;
  one.names = {"a"};
  one.columns = {{1, nan, 2}};
  std::ostringstream out1;
  gaitkin::io::write_csv(out1, one);
  CHECK(out1.str() == "a\n1\n\"\"\n2\n");
  const gaitkin::Table back1 = gaitkin::io::detail::parse_csv_table(out1.str(), "one.csv");
  REQUIRE(back1.row_count() == 3);
  CHECK(std::isnan(back1.columns[0][1]));
}

TEST_CASE("gaitkin CSV: Movement_trial.csv survives a rewrite in gaitkin's layout",
          "[io][csv][vicon]") {
  const Trial vicon = gaitkin::io::read_csv(data_path("vicon-pig/Movement_trial.csv"));
  std::stringstream buffer;
  gaitkin::io::write_csv(buffer, vicon);
  const Trial back = gaitkin::io::read_csv(buffer, "rewritten.csv");
  CHECK(back.rate == 120.0);
  CHECK(back.first_frame == 695);
  REQUIRE(back.point_count() == vicon.point_count());
  for (std::size_t p = 0; p < vicon.point_count(); ++p) {
    CHECK(back.labels[p] == Trial::strip_subject_prefix(vicon.labels[p]));
  }
  check_same_positions(vicon, back);
}

TEST_CASE("gaitkin CSV: Table read and write", "[io][csv][table]") {
  Table table;
  table.add_column("LHipAngles_X", {1.25, kNaN, -3.0});
  table.add_column("agreement, %", {0.1, 0.2, 0.30000000000000004});  // needs quoting
  CHECK_THROWS_AS(table.add_column("short", {1.0}), gaitkin::InvalidArgument);
  CHECK_THROWS_AS(table.add_column("LHipAngles_X", {1.0, 2.0, 3.0}), gaitkin::InvalidArgument);
  std::ostringstream out;
  gaitkin::io::write_csv(out, table);
  CHECK(out.str() ==
        "LHipAngles_X,\"agreement, %\"\n"
        "1.25,0.1\n"
        ",0.2\n"
        "-3,0.30000000000000004\n");
  std::istringstream in(out.str());
  const Table back = gaitkin::io::read_csv_table(in, "table.csv");
  REQUIRE(back.names == table.names);
  REQUIRE(back.row_count() == 3);
  CHECK(back.column("LHipAngles_X")[0] == 1.25);
  CHECK(std::isnan(back.column("LHipAngles_X")[1]));
  CHECK(back.columns[1][2] == 0.30000000000000004);
  CHECK_THROWS_AS(back.column("nope"), gaitkin::InvalidArgument);

  // A one-column table: an empty line is a gap.
  std::istringstream one("x\n1\n\n3\n");
  const Table single = gaitkin::io::read_csv_table(one, "one.csv");
  REQUIRE(single.row_count() == 3);
  CHECK(std::isnan(single.columns[0][1]));
}

TEST_CASE("gaitkin CSV: malformed files name the file and line", "[io][csv][errors]") {
  using gaitkin::io::read_csv;
  using gaitkin::io::read_csv_table;
  const auto check = [](const std::string& name, const std::string& content, std::uint64_t line,
                        bool as_table = false) {
    const auto p = write_temp(name, content);
    if (as_table)
      require_format_error([&] { read_csv_table(p); }, p, line);
    else
      require_format_error([&] { read_csv(p); }, p, line);
  };
  check("empty.csv", "", 1, true);
  check("ragged.csv", "a,b,c\n1,2,3\n4,5\n", 3, true);
  check("long.csv", "a,b\n1,2,3\n", 2, true);
  check("text.csv", "a,b\n1,2\n3,x4\n", 3, true);
  check("inf.csv", "a,b\n1,inf\n", 2, true);
  check("noname.csv", "a,,c\n1,2,3\n", 1, true);
  check("twice.csv", "a,a\n1,2\n", 1, true);
  check("quote.csv", "a,\"b\n1,2\n", 1, true);
  check("blank.csv", "a,b\n1,2\n\n3,4\n", 3, true);
  check("triples.csv", "frame,time,A_X,A_Y\n1,0,1,2\n2,0.1,1,2\n", 1);
  check("order.csv", "frame,time,A_X,A_Z,A_Y\n1,0,1,2,3\n2,0.1,1,2,3\n", 1);
  check("frames.csv", "frame,time,A_X,A_Y,A_Z\n1,0,1,2,3\n3,0.1,1,2,3\n", 3);
  check("fraction.csv", "frame,time,A_X,A_Y,A_Z\n1.5,0,1,2,3\n2.5,0.1,1,2,3\n", 2);
  check("notime.csv", "frame,time,A_X,A_Y,A_Z\n1,0,1,2,3\n2,,1,2,3\n", 3);
  check("backwards.csv", "frame,time,A_X,A_Y,A_Z\n1,0.1,1,2,3\n2,0,1,2,3\n", 3);
  // Trailing blank lines are not rows.
  CHECK(
      gaitkin::io::read_csv(write_temp("trailing.csv", "time,A_X,A_Y,A_Z\n0,1,2,3\n1,1,2,3\n\n\n"))
          .frame_count() == 2);
  CHECK_THROWS_AS(read_csv(std::string(GAITKIN_BINARY_DIR) + "/no/such/file.csv"),
                  gaitkin::IoError);
}

TEST_CASE("writers leave no file behind when they cannot write", "[io][csv][errors]") {
  const Trial t = sample_trial(100, 1);
  CHECK_THROWS_AS(gaitkin::io::write_csv(std::string(GAITKIN_BINARY_DIR) + "/no/dir/x.csv", t),
                  gaitkin::IoError);
  Trial bad = t;
  bad.rate = 0;
  const std::string p = std::string(GAITKIN_BINARY_DIR) + "/io_text_never.csv";
  std::remove(p.c_str());
  CHECK_THROWS_AS(gaitkin::io::write_csv(p, bad), gaitkin::InvalidArgument);
  CHECK_FALSE(std::ifstream(p).good());
}

// ---- TRC ------------------------------------------------------------------------------------

namespace {
const char* const kTrcSnippet =
    "PathFileType\t4\t(X/Y/Z)\twalk.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
    "OrigNumFrames\n"
    "60\t60\t3\t2\tm\t60\t12\t3\n"
    "Frame#\tTime\tLASI\t\t\tRASI\t\t\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
    "\n"
    "12\t0\t0.5\t0.25\t1\t-0.5\t0.125\t1\n"
    "13\t0.016667\t\t\t\t-0.5\t0.125\t1.5\n"
    "14\t0.033333\t0.75\tNaN\t1\t-0.25\t0.5\t2\t\n";
}  // namespace

TEST_CASE("TRC: a hand-written file in metres", "[io][trc]") {
  const auto p = write_temp("hand.trc", kTrcSnippet);
  const Trial t = gaitkin::io::read_trc(p);
  CHECK_NOTHROW(t.validate());
  CHECK(t.rate == 60.0);
  CHECK(t.first_frame == 12);
  CHECK(t.source_units == "m");
  REQUIRE(t.frame_count() == 3);
  REQUIRE(t.labels == std::vector<std::string>{"LASI", "RASI"});
  CHECK(t.kinds[0] == PointKind::Marker);
  CHECK(t.point(0, 0) == Eigen::Vector3d(500, 250, 1000));
  CHECK(t.point(0, 1) == Eigen::Vector3d(-500, 125, 1000));
  CHECK(std::isnan(t.point(1, 0).x()));
  CHECK(std::isnan(t.point(1, 0).z()));
  CHECK(t.point(1, 1).z() == 1500);
  CHECK(std::isnan(t.point(2, 0).y()));
  CHECK(t.point(2, 1) == Eigen::Vector3d(-250, 500, 2000));
}

TEST_CASE("TRC: the written header and a write-read round trip", "[io][trc]") {
  Trial t = sample_trial(120, 695);
  const std::string p = std::string(GAITKIN_BINARY_DIR) + "/io_text_roundtrip.trc";
  gaitkin::io::write_trc(p, t);
  const std::string text = slurp(p);
  CHECK(text.rfind("PathFileType\t4\t(X/Y/Z)\tio_text_roundtrip.trc\n"
                   "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\t"
                   "OrigDataStartFrame\tOrigNumFrames\n"
                   "120\t120\t4\t2\tmm\t120\t695\t4\n"
                   "Frame#\tTime\tLASI\t\t\tRASI\t\t\n"
                   "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n695\t0\t",
                   0) == 0);
  CHECK_THAT(text, Contains("\n697\t0.016666666666666666\t"));
  CHECK_THAT(text, Contains("\t\t\t\n698\t"));  // frame 697's RASI gap: empty cells
  const Trial back = gaitkin::io::read_trc(p);
  CHECK(back.rate == 120.0);
  CHECK(back.first_frame == 695);
  REQUIRE(back.labels == std::vector<std::string>{"LASI", "RASI"});  // markers only
  Trial markers_only = t;
  markers_only.labels.pop_back();
  markers_only.kinds.pop_back();
  markers_only.descriptions.pop_back();
  markers_only.positions.clear();
  for (std::size_t f = 0; f < t.frame_count(); ++f)
    for (std::size_t m = 0; m < 2; ++m)
      for (int a = 0; a < 3; ++a) markers_only.positions.push_back(t.point(f, m)[a]);
  check_same_positions(markers_only, back);
}

TEST_CASE("TRC: malformed files name the file and line", "[io][trc][errors]") {
  using gaitkin::io::read_trc;
  const std::string h1 = "PathFileType\t4\t(X/Y/Z)\tx.trc\n";
  const std::string h2 = "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n";
  const std::string names = "Frame#\tTime\tA\t\t\n\t\tX1\tY1\tZ1\n\n";
  const auto check = [](const std::string& name, const std::string& content, std::uint64_t line) {
    const auto p = write_temp(name, content);
    require_format_error([&] { read_trc(p); }, p, line);
  };
  check("empty.trc", "", 1);
  check("notrc.trc", "frame,time\n", 1);
  check("nokeys.trc", h1, 2);
  check("novalues.trc", h1 + h2, 3);
  check("norate.trc", h1 + "CameraRate\tNumFrames\tNumMarkers\tUnits\n100\t1\t1\tmm\n", 2);
  check("badrate.trc", h1 + h2 + "-5\t100\t1\t1\tmm\n" + names + "1\t0\t1\t2\t3\n", 3);
  check("units.trc", h1 + h2 + "100\t100\t1\t1\tinch\n" + names + "1\t0\t1\t2\t3\n", 3);
  check("nonames.trc", h1 + h2 + "100\t100\t1\t1\tmm\n", 4);
  check("markers.trc", h1 + h2 + "100\t100\t1\t2\tmm\n" + names + "1\t0\t1\t2\t3\n", 4);
  check("coords.trc", h1 + h2 + "100\t100\t1\t1\tmm\nFrame#\tTime\tA\n\t\tX1\tY1\n1\t0\t1\t2\t3\n",
        5);
  check("frames.trc",
        h1 + h2 + "100\t100\t3\t1\tmm\n" + names + "1\t0\t1\t2\t3\n2\t0.01\t1\t2\t3\n", 8);
  check("ragged.trc", h1 + h2 + "100\t100\t2\t1\tmm\n" + names + "1\t0\t1\t2\t3\n2\t0.01\t1\t2\n",
        8);
  check("extra.trc", h1 + h2 + "100\t100\t1\t1\tmm\n" + names + "1\t0\t1\t2\t3\t4\n", 7);
  check("text.trc", h1 + h2 + "100\t100\t1\t1\tmm\n" + names + "1\t0\t1\tabc\t3\n", 7);
  check("skip.trc", h1 + h2 + "100\t100\t2\t1\tmm\n" + names + "1\t0\t1\t2\t3\n5\t0.01\t1\t2\t3\n",
        8);
  check("time.trc", h1 + h2 + "100\t100\t1\t1\tmm\n" + names + "1\t\t1\t2\t3\n", 7);
}

// ---- MOT ------------------------------------------------------------------------------------

TEST_CASE("MOT: hand-written files, tab- and blank-separated", "[io][mot]") {
  const auto p = write_temp("hand.mot",
                            "walk\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n"
                            "time\tLHipAngles_X\tLHipAngles_Y\n"
                            "0\t21.5\tnan\n"
                            "0.01\t-3.25\t\n");
  const gaitkin::io::MotFile mot = gaitkin::io::read_mot(p);
  CHECK(mot.name == "walk");
  CHECK(mot.in_degrees == true);
  REQUIRE(mot.table.names == std::vector<std::string>{"time", "LHipAngles_X", "LHipAngles_Y"});
  REQUIRE(mot.table.row_count() == 2);
  CHECK(mot.table.columns[0][1] == 0.01);
  CHECK(mot.table.columns[1][0] == 21.5);
  CHECK(mot.table.columns[1][1] == -3.25);
  CHECK(std::isnan(mot.table.columns[2][0]));
  CHECK(std::isnan(mot.table.columns[2][1]));

  // OpenSim's older blank-separated files, with header lines gaitkin does not use.
  const auto q = write_temp("blanks.mot",
                            "Coordinates\nversion=1\nnRows=1\nnColumns=2\ninDegrees=no\n"
                            "DataType=double\n\nUnits are S.I. units\nendheader\n"
                            "time     knee_angle_r\n"
                            "  0.5      -1.25e-1  \n");
  const auto old = gaitkin::io::read_mot(q);
  CHECK(old.in_degrees == false);
  REQUIRE(old.table.row_count() == 1);
  CHECK(old.table.column("knee_angle_r")[0] == -0.125);
}

TEST_CASE("MOT: written header, nan, and a write-read round trip", "[io][mot]") {
  Trial t = sample_trial(100, 1);
  std::ostringstream out;
  gaitkin::io::write_mot(out, t, "angles");
  const std::string text = out.str();
  CHECK(text.rfind("angles\nversion=1\nnRows=4\nnColumns=4\ninDegrees=yes\nendheader\n"
                   "time\tLHipAngles_X\tLHipAngles_Y\tLHipAngles_Z\n"
                   "0\t0\t-0.2857142857142857\t12\n",
                   0) == 0);
  CHECK_THAT(text, Contains("\tnan\t12\n"));  // frame 3's missing Y

  const std::string p = std::string(GAITKIN_BINARY_DIR) + "/io_text_roundtrip.mot";
  gaitkin::io::write_mot(p, t);
  const auto back = gaitkin::io::read_mot(p);
  CHECK(back.name == "io_text_roundtrip");
  REQUIRE(back.table.column_count() == 4);
  REQUIRE(back.table.row_count() == 4);
  const std::size_t hip = t.index_of("LHipAngles");
  for (std::size_t f = 0; f < 4; ++f) {
    CHECK(back.table.columns[0][f] == t.time_since_first_frame(f));
    for (int a = 0; a < 3; ++a) {
      const double expected = t.point(f, hip)[a];
      const double got = back.table.columns[1 + static_cast<std::size_t>(a)][f];
      if (std::isnan(expected))
        CHECK(std::isnan(got));
      else
        CHECK(got == expected);
    }
  }
  Table no_time;
  no_time.add_column("x", {1.0});
  std::ostringstream sink;
  CHECK_THROWS_AS(gaitkin::io::write_mot(sink, no_time, "x"), gaitkin::InvalidArgument);
}

TEST_CASE("MOT: malformed files name the file and line", "[io][mot][errors]") {
  using gaitkin::io::read_mot;
  const std::string head = "m\nversion=1\nnRows=1\nnColumns=2\ninDegrees=yes\nendheader\n";
  const auto check = [](const std::string& name, const std::string& content, std::uint64_t line) {
    const auto p = write_temp(name, content);
    require_format_error([&] { read_mot(p); }, p, line);
  };
  check("empty.mot", "", 1);
  check("noend.mot", "m\nnRows=1\nnColumns=2\ntime\tx\n0\t1\n", 5);
  check("norows.mot", "m\nnColumns=2\nendheader\ntime\tx\n0\t1\n", 1);
  check("nolabels.mot", head, 7);
  check("columns.mot", head + "time\tx\ty\n0\t1\t2\n", 7);
  check("rows.mot", head + "time\tx\n0\t1\n0.1\t2\n", 9);
  check("ragged.mot", head + "time\tx\n0\n", 8);
  check("text.mot", head + "time\tx\n0\tone\n", 8);
  check("first.mot", head + "x\ttime\n1\t0\n", 7);
  check("degrees.mot", "m\nnRows=1\nnColumns=2\ninDegrees=maybe\nendheader\ntime\tx\n0\t1\n", 4);
  check("badcount.mot", "m\nnRows=-1\nnColumns=2\nendheader\ntime\tx\n", 2);
}

// ---- corrupt input never crashes ------------------------------------------------------------

TEST_CASE("text readers: corrupted files parse or throw a gaitkin::Error", "[io][errors]") {
  std::ostringstream trc, mot, csv;
  gaitkin::io::write_trc(trc, sample_trial(100, 3), "x.trc");
  gaitkin::io::write_mot(mot, sample_trial(100, 3), "x");
  gaitkin::io::write_csv(csv, sample_trial(100, 3));
  const std::string originals[] = {kViconSnippet, kTrcSnippet, trc.str(), mot.str(), csv.str()};
  const std::string alphabet = ",\t\n\r\" -+.e0123456789naX_:=";
  std::mt19937 rng(20240611);
  int parsed = 0, rejected = 0;
  for (int iteration = 0; iteration < 3000; ++iteration) {
    const std::string text = gaitkin::test::corrupt(
        originals[static_cast<std::size_t>(iteration) % 5], rng, alphabet, 4, 8, true);
    const auto attempt = [&](auto&& read) {
      try {
        read();
        ++parsed;
      } catch (const gaitkin::Error&) {
        ++rejected;
      } catch (const std::exception& e) {
        FAIL("not a gaitkin::Error: " << e.what() << "\ninput:\n" << text);
      }
    };
    attempt([&] { gaitkin::io::read_csv_text(text, "fuzz.csv", 100.0).validate(); });
    attempt([&] { gaitkin::io::detail::parse_trc(text, "fuzz.trc").validate(); });
    attempt([&] { gaitkin::io::detail::parse_mot(text, "fuzz.mot").table.validate(); });
  }
  CHECK(rejected > 0);
  CHECK(parsed > 0);
}

// ---- cross-check with the C3D of the same trial ---------------------------------------------

TEST_CASE("JSON readers: a number beyond double's range is a FormatError at its line",
          "[io][json][errors]") {
  // nlohmann reports these as out_of_range (406), not parse_error: found by tests/fuzz/fuzz_text
  const std::string huge = "{\n  \"a\": 1,\n  \"b\": 2e424\n}\n";
  const std::string small = "{\n  \"a\": 1,\n  \"b\": -1e-999\n}\n";  // underflows to 0: fine
  const auto at_line_3 = [&](auto&& parse) {
    try {
      parse(huge);
      FAIL("no error");
    } catch (const gaitkin::FormatError& e) {
      CHECK(e.offset() == 3);
      CHECK(std::string(e.what()).find("2e424") != std::string::npos);
    }
  };
  at_line_3([](const std::string& t) { gaitkin::io::detail::parse_subject_json(t, "s.json"); });
  at_line_3([](const std::string& t) { gaitkin::io::detail::parse_camera_json(t, "c.json"); });
  at_line_3([](const std::string& t) { gaitkin::io::detail::parse_model_json(t, "m.json"); });
  at_line_3([](const std::string& t) { gaitkin::io::parse_norms_json(t, "n.json"); });
  CHECK(gaitkin::io::detail::parse_subject_json(small, "s.json").get("b") == 0.0);
  // a key of the wrong type (nlohmann's type_error 302 before the fix)
  CHECK_THROWS_AS(gaitkin::io::parse_norms_json(R"({"format": 3, "version": 1})", "n.json"),
                  gaitkin::FormatError);
  CHECK_THROWS_AS(
      gaitkin::io::parse_norms_json(R"({"format": "gaitkin-norms", "version": "1"})", "n.json"),
      gaitkin::FormatError);
  // counts that would wrap to a huge size_t, too many points, a negative SD
  const auto norms = [](const std::string& points, const std::string& sd, const std::string& n) {
    return R"({"format": "gaitkin-norms", "version": 1, "points": )" + points +
           R"(, "variables": {"LKneeAngles_X": {"mean": [1, 2], "sd": [1, )" + sd +
           R"(], "n": [3, )" + n + "]}}}";
  };
  CHECK(gaitkin::io::parse_norms_json(norms("2", "0.5", "3"), "n.json").points == 2);
  CHECK(gaitkin::io::parse_norms_json(norms("2.0", "0.5", "3.0"), "n.json").points == 2);  // Python
  CHECK_THROWS_AS(
      gaitkin::io::parse_norms_csv("variable,percent,mean,sd\nLKneeAngles_X,0,1,1\n", "one.csv"),
      gaitkin::FormatError);  // one point: the JSON it would give is refused
  for (const std::string& bad :
       {norms("-1", "0.5", "3"), norms("1000000", "0.5", "3"), norms("2.5", "0.5", "3"),
        norms("2", "-0.5", "3"), norms("2", "0.5", "-3")}) {
    INFO(bad);
    CHECK_THROWS_AS(gaitkin::io::parse_norms_json(bad, "n.json"), gaitkin::FormatError);
  }
  // a value nested 100,000 deep in an error message: no recursion (dump() would overflow)
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  CHECK_THROWS_AS(gaitkin::io::parse_norms_json(
                      R"({"format": "gaitkin-norms", "version": )" + deep + "}", "n.json"),
                  gaitkin::FormatError);
  CHECK_THROWS_AS(gaitkin::io::detail::parse_model_json(
                      R"({"units": "mm", "segments": [{"name": "p", "parent": null, "joint": )"
                      R"("ball", "axes": [)" +
                          deep + R"(]}]})",
                      "m.json"),
                  gaitkin::FormatError);
  // the line of an overflowing number that also stands inside a string
  try {
    gaitkin::io::detail::parse_subject_json("{\"2e424\": 1,\n\"b\":\n2e424}", "s.json");
    FAIL("no error");
  } catch (const gaitkin::FormatError& e) {
    CHECK(e.offset() == 3);
  }
}

TEST_CASE("Vicon CSV agrees with the C3D of the same trial", "[io][csv][vicon][c3d]") {
  // Two exports of one Nexus session, read by independent code: every CSV point the C3D also
  // holds (all but the bones' _R and _S parts) agrees, with the same gaps. The CSV has 6
  // significant digits; besides, the two exports differ by up to 5e-4 in a few small foot and
  // kinetic channels (LAnkleMoment Y, RTOO Z, ... found when this test was written), hence the
  // 1e-3 floor. A column or frame mixed up would differ by far more (LFEO moves ~10 mm a frame).
  const Trial csv = gaitkin::io::read_csv(data_path("vicon-pig/Movement_trial.csv"));
  const Trial c3d = gaitkin::io::read_c3d(data_path("vicon-pig/Movement_trial.c3d"));
  REQUIRE(c3d.frame_count() == csv.frame_count());
  CHECK(c3d.first_frame == csv.first_frame);
  CHECK(c3d.rate == csv.rate);
  std::size_t matched = 0, values = 0, gaps = 0;
  for (std::size_t p = 0; p < csv.point_count(); ++p) {
    const std::string& label = csv.labels[p];
    if (gaitkin::io::detail::ends_with(label, "_R") || gaitkin::io::detail::ends_with(label, "_S"))
      continue;
    const auto q = c3d.find(label);
    if (!q) {
      FAIL_CHECK("the C3D has no point " << label);
      continue;
    }
    ++matched;
    for (std::size_t f = 0; f < csv.frame_count(); ++f)
      for (int a = 0; a < 3; ++a) {
        const double x = csv.point(f, p)[a], y = c3d.point(f, *q)[a];
        if (std::isnan(x) || std::isnan(y)) {
          CHECK(std::isnan(x) == std::isnan(y));
          ++gaps;
        } else {
          CHECK(std::abs(x - y) <= 6e-6 * std::abs(y) + 1e-3);
          ++values;
        }
      }
  }
  CHECK(matched == csv.point_count() - 2 * 19);  // 19 bones with an _R and an _S each
  CHECK(gaps > 0);
  CHECK(values > 0);
}
