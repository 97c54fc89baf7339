// Tests of include/gaitkin/pig/force_plates.hpp and include/gaitkin/io/force_plates.hpp: the
// four C3D plate types against an independent forward model (tests/data/force-plates/), the
// per-frame resampling against Vicon Nexus's own GroundReactionForce and GroundReactionMoment
// of Movement_trial.c3d, the centre of pressure under the foot on a second vendor file, and
// every way a plate description can be wrong.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/io/c3d_writer.hpp"
#include "gaitkin/io/force_plates.hpp"
#include "gaitkin/pig/force_plates.hpp"
#include "gaitkin/pig/plate_contacts.hpp"

using gaitkin::ForcePlate;
using gaitkin::Parameter;
using gaitkin::ParameterGroup;
using gaitkin::ParameterType;
using gaitkin::PlateWrench;
using gaitkin::Trial;
using gaitkin::io::read_force_plates;

namespace {

const std::string kData = GAITKIN_TEST_DATA_DIR;

nlohmann::json load_json(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

using gaitkin::io::detail::c3d_number;

// A trial with `frames` frames of one marker, `channels` analog channels at `spf` samples per
// frame, and a FORCE_PLATFORM group built from the arguments (one plate).
Trial plate_trial(int type, const std::vector<double>& corners, const std::vector<double>& origin,
                  const Eigen::MatrixXd& samples, std::size_t spf,
                  const std::vector<double>& cal = {}) {
  Trial t;
  t.rate = 100;
  const std::size_t frames = static_cast<std::size_t>(samples.rows()) / spf;
  t.add_point("M", gaitkin::PointKind::Marker, frames);
  for (std::size_t f = 0; f < frames; ++f) t.point(f, 0) = Eigen::Vector3d(1, 2, 3);
  t.analog.rate = t.rate * static_cast<double>(spf);
  t.analog.samples = samples;
  for (Eigen::Index c = 0; c < samples.cols(); ++c) {
    t.analog.labels.push_back("CH" + std::to_string(c + 1));
    t.analog.units.push_back(c < 3 ? "N" : "Nmm");
    t.analog.descriptions.emplace_back();
  }
  ParameterGroup fp;
  fp.name = "FORCE_PLATFORM";
  fp.id = 9;
  const int n = gaitkin::force_plate_channel_count(type);
  std::vector<double> ch;
  for (int k = 0; k < n; ++k) ch.push_back(k + 1);
  fp.parameters.push_back(c3d_number("USED", ParameterType::Int16, {1}, {}));
  fp.parameters.push_back(c3d_number("TYPE", ParameterType::Int16, {double(type)}, {1}));
  fp.parameters.push_back(c3d_number("CHANNEL", ParameterType::Int16, ch, {n, 1}));
  fp.parameters.push_back(c3d_number("CORNERS", ParameterType::Float, corners, {3, 4, 1}));
  fp.parameters.push_back(c3d_number("ORIGIN", ParameterType::Float, origin, {3, 1}));
  fp.parameters.push_back(c3d_number("ZERO", ParameterType::Int16, {0, 0}, {2}));
  if (!cal.empty())
    fp.parameters.push_back(c3d_number("CAL_MATRIX", ParameterType::Float, cal, {6, 6, 1}));
  t.parameters.groups.push_back(fp);
  return t;
}

Trial round_trip(const Trial& t) {
  const std::string bytes = gaitkin::io::write_c3d_bytes(t);
  return gaitkin::io::read_c3d_bytes(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                     bytes.size(), "plates.c3d");
}

Eigen::Vector3d vec(const nlohmann::json& j) {
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

}  // namespace

TEST_CASE("plate types 1-4 give the load of the independent forward model", "[force_plates]") {
  const nlohmann::json ref = load_json(kData + "/force-plates/plate_types.json");
  const std::vector<double> corners = ref["corners"].get<std::vector<double>>();
  const nlohmann::json& expected = ref["expected"];
  for (const nlohmann::json& c : ref["cases"]) {
    const std::string name = c["name"].get<std::string>();
    DYNAMIC_SECTION(name) {
      const int type = c["type"].get<int>();
      const std::vector<std::vector<double>> rows =
          c["channels"].get<std::vector<std::vector<double>>>();
      const auto channels = static_cast<Eigen::Index>(rows.front().size());
      // Each load held over one frame of 4 samples.
      const std::size_t spf = 4;
      Eigen::MatrixXd samples(static_cast<Eigen::Index>(rows.size() * spf), channels);
      for (std::size_t r = 0; r < rows.size(); ++r)
        for (std::size_t s = 0; s < spf; ++s)
          for (Eigen::Index k = 0; k < channels; ++k)
            samples(static_cast<Eigen::Index>(r * spf + s), k) =
                rows[r][static_cast<std::size_t>(k)];
      std::vector<double> cal;
      if (c.contains("cal_matrix")) cal = c["cal_matrix"].get<std::vector<double>>();
      // Through the C3D writer and reader: the plate parameters survive a file.
      const Trial t = round_trip(
          plate_trial(type, corners, c["origin"].get<std::vector<double>>(), samples, spf, cal));
      const std::vector<ForcePlate> plates = read_force_plates(t);
      REQUIRE(plates.size() == 1);
      const ForcePlate& p = plates[0];
      INFO(p.problem);
      REQUIRE(p.usable());
      CHECK(p.type == type);
      // The Vicon-style ORIGIN (z > 0) is noted and reversed; the manual's is taken as it is.
      CHECK((name == "type2_vicon_origin") == (p.notes.size() == 1));
      for (std::size_t r = 0; r < rows.size(); ++r) {
        const PlateWrench w =
            gaitkin::plate_wrench(p, t.analog.samples.row(static_cast<Eigen::Index>(r * spf)));
        const nlohmann::json& e = expected[r];
        INFO("load " << r);
        // Float32 storage of the channels in the C3D file: relative 1e-7 of values up to 1e5.
        CHECK((w.force - vec(e["force"])).norm() < 1e-3);
        CHECK((w.moment - vec(e["moment"])).norm() < 0.05);
        const double fz = std::abs(vec(e["force"]).z());
        const Eigen::Vector3d cop = gaitkin::centre_of_pressure(p, w, 20.0);
        if (fz >= 20.0) {
          CHECK((cop - vec(e["cop"])).norm() < 1e-3);
          CHECK(gaitkin::free_moment(p, w, 20.0) == Approx(e["tz"].get<double>()).margin(0.05));
        } else {
          CHECK(cop.hasNaN());  // below the threshold: no centre of pressure
          CHECK(std::isnan(gaitkin::free_moment(p, w, 20.0)));
        }
        // One frame = the mean over its (equal) samples, here the same load.
        const std::vector<PlateWrench> ws = gaitkin::plate_wrenches(p, t.analog.samples);
        const PlateWrench fw = gaitkin::frame_wrench(ws, r, spf);
        if (r > 0) CHECK((fw.force - vec(e["force"])).norm() > 1e-6);  // straddles two loads
      }
    }
  }
}

TEST_CASE("a frame is the mean of the samples centred on its first sample", "[force_plates]") {
  using gaitkin::frame_sample_window;
  // 9 samples per frame (Movement_trial): frame 3 is samples 23..31 around sample 27.
  CHECK(frame_sample_window(3, 9, 1000).first == 23);
  CHECK(frame_sample_window(3, 9, 1000).last == 31);
  // Clamped at both ends.
  CHECK(frame_sample_window(0, 9, 1000).first == 0);
  CHECK(frame_sample_window(0, 9, 1000).last == 4);
  CHECK(frame_sample_window(111, 9, 1000).first == 995);
  CHECK(frame_sample_window(111, 9, 1000).last == 999);
  // An even count: 16 samples, 8 before and 7 after the frame's sample.
  CHECK(frame_sample_window(2, 16, 1000).first == 24);
  CHECK(frame_sample_window(2, 16, 1000).last == 39);
  // One sample per frame: the sample itself.
  CHECK(frame_sample_window(5, 1, 10).first == 5);
  CHECK(frame_sample_window(5, 1, 10).last == 5);

  // A ramp's centred mean is the ramp at the frame's first sample.
  ForcePlate p;
  p.type = 2;
  p.corners = {Eigen::Vector3d(100, -100, 0), Eigen::Vector3d(-100, -100, 0),
               Eigen::Vector3d(-100, 100, 0), Eigen::Vector3d(100, 100, 0)};  // z down
  p.origin = Eigen::Vector3d(0, 0, -40);
  p.channels = {0, 1, 2, 3, 4, 5};
  gaitkin::finish_force_plate(p);
  REQUIRE(p.usable());
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(90, 6);
  for (Eigen::Index i = 0; i < 90; ++i) s(i, 2) = -10.0 * static_cast<double>(i);  // Fz down
  const std::vector<PlateWrench> ws = gaitkin::plate_wrenches(p, s);
  const PlateWrench f4 = gaitkin::frame_wrench(ws, 4, 9);
  CHECK(f4.force.z() == Approx(360.0));  // plate z down: +360 N up in the lab
}

TEST_CASE("per-frame wrenches equal Vicon Nexus's GroundReactionForce and Moment",
          "[force_plates][vicon]") {
  // Movement_trial.c3d stores Nexus 2.6's L/RGroundReactionForce (N/kg) and
  // GroundReactionMoment (N.mm/kg, about the plate's surface centre) as float32 points, right
  // foot on plate 4 and left on plate 1 (docs/kinetics.md), Bodymass 85 kg (Test.vsk).
  const Trial t = gaitkin::io::read_c3d(kData + "/vicon-pig/Movement_trial.c3d");
  const std::vector<ForcePlate> plates = read_force_plates(t);
  REQUIRE(plates.size() == 4);
  const std::size_t spf = static_cast<std::size_t>(t.analog.samples.rows()) / t.frame_count();
  REQUIRE(spf == 9);
  const double mass = 85.0;
  for (const auto& [side, plate] : {std::pair<std::string, int>{"R", 4}, {"L", 1}}) {
    INFO(side);
    const std::vector<PlateWrench> ws =
        gaitkin::plate_wrenches(plates[plate - 1], t.analog.samples);
    const std::vector<PlateWrench> fw = gaitkin::frame_wrenches(ws, t.frame_count(), spf);
    const std::size_t grf = t.index_of(side + "GroundReactionForce");
    const std::size_t grm = t.index_of(side + "GroundReactionMoment");
    std::size_t compared = 0;
    double max_f = 0, max_m = 0;
    for (std::size_t f = 0; f < t.frame_count(); ++f) {
      const Eigen::Vector3d rf = t.point(f, grf), rm = t.point(f, grm);
      if (!rf.allFinite()) continue;
      ++compared;
      max_f = std::max(max_f, (fw[f].force / mass - rf).cwiseAbs().maxCoeff());
      max_m = std::max(max_m, (fw[f].moment / mass - rm).cwiseAbs().maxCoeff());
    }
    CHECK(compared >= 100);
    // Float32 references: GRF values up to 14 N/kg (ulp 1e-6), GRM up to 1000 N.mm/kg (6e-5).
    CHECK(max_f < 2e-6);
    CHECK(max_m < 2e-4);
  }
}

TEST_CASE("the centre of pressure falls under the loading foot on another vendor file",
          "[force_plates]") {
  // gait-pig-nz.c3d (c3d.org sample_03): integer analog data with OFFSET, SCALE and a negative
  // GEN_SCALE, ORIGIN z > 0, a ZERO range counted from the first stored frame (300), moment
  // channels labelled "Nm" that hold N.mm. The right foot stands on plate 2 from frame 377.
  const Trial t = gaitkin::io::read_c3d(kData + "/c3d-formats/sample_03/gait-pig-nz.c3d");
  const std::vector<ForcePlate> plates = read_force_plates(t);
  REQUIRE(plates.size() == 3);
  const ForcePlate& p = plates[1];
  REQUIRE(p.usable());
  CHECK(p.baseline[2] != 0.0);  // ZERO (1, 10): the file's first ten frames
  const std::size_t spf = static_cast<std::size_t>(t.analog.samples.rows()) / t.frame_count();
  const std::vector<PlateWrench> fw =
      gaitkin::frame_wrenches(gaitkin::plate_wrenches(p, t.analog.samples), t.frame_count(), spf);
  const std::size_t ank = t.index_of("RANK"), toe = t.index_of("RTOE");  // no heel marker
  std::size_t loaded = 0;
  for (std::size_t f = 0; f < t.frame_count(); ++f) {
    const Eigen::Vector3d cop = gaitkin::centre_of_pressure(p, fw[f], 200.0);
    if (!cop.allFinite()) continue;
    ++loaded;
    // Within 60 mm (horizontally) of the ankle-to-toe segment of the right foot.
    const Eigen::Vector2d a = t.point(f, ank).head<2>(), b = t.point(f, toe).head<2>();
    const Eigen::Vector2d q = cop.head<2>();
    const double u = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    INFO("frame " << t.frame_number(f) << " COP " << cop.transpose());
    CHECK((a + u * (b - a) - q).norm() < 60.0);
  }
  CHECK(loaded > 50);
}

TEST_CASE("ZERO counts frames from the first stored frame, and empty ranges remove nothing",
          "[force_plates]") {
  // A z-down plate: x = c1 - c2 = +X, c1 - c4 = -Y, so z = -Z.
  const std::vector<double> corners = {100, -100, 0, -100, -100, 0, -100, 100, 0, 100, 100, 0};
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(40, 6);  // 10 frames of 4 samples
  s.col(2).setConstant(-7.0);                        // an unloaded offset of 7 N
  s.block(20, 2, 20, 1).setConstant(-507.0);         // 500 N from frame 6
  Trial t = plate_trial(2, corners, {0, 0, -40}, s, 4);
  t.first_frame = 300;
  auto set_zero = [&](double a, double b) {
    t.parameters.group("FORCE_PLATFORM")->find("ZERO")->numbers = {a, b};
  };
  set_zero(1, 3);  // frames 300-302
  std::vector<ForcePlate> p = read_force_plates(t);
  CHECK(p[0].baseline[2] == Approx(-7.0));
  CHECK(gaitkin::plate_wrench(p[0], t.analog.samples.row(30)).force.z() == Approx(500.0));
  CHECK(gaitkin::plate_wrench(p[0], t.analog.samples.row(0)).force.z() ==
        Approx(0.0).margin(1e-12));
  // None asked for: the channels as stored.
  p = read_force_plates(t, {gaitkin::io::PlateBaseline::None});
  CHECK(gaitkin::plate_wrench(p[0], t.analog.samples.row(30)).force.z() == Approx(507.0));
  // (0, 0): no baseline, and nothing to say.
  set_zero(0, 0);
  p = read_force_plates(t);
  CHECK(p[0].baseline[2] == 0.0);
  CHECK(p[0].notes.empty());
  // (0, 2) reads as (1, 2) (C3D manual).
  set_zero(0, 2);
  CHECK(read_force_plates(t)[0].baseline[2] == Approx(-7.0));
  // Nexus's (1, 0) and a range past the trial: no baseline, with a note.
  for (const auto& [a, b] : {std::pair<double, double>{1, 0}, {5, 11}}) {
    set_zero(a, b);
    p = read_force_plates(t);
    CHECK(p[0].baseline[2] == 0.0);
    REQUIRE(p[0].notes.size() == 1);
    CHECK_THAT(p[0].notes[0], Catch::Contains("no baseline removed"));
  }
}

TEST_CASE("a plate gaitkin cannot use says why, and the others still work", "[force_plates]") {
  // A z-down plate: x = c1 - c2 = +X, c1 - c4 = -Y, so z = -Z.
  const std::vector<double> corners = {100, -100, 0, -100, -100, 0, -100, 100, 0, 100, 100, 0};
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(8, 12);
  s.col(2).setConstant(-600.0);
  s.col(8).setConstant(-300.0);
  // Two type 2 plates on channels 1-6 and 7-12.
  Trial t = plate_trial(2, corners, {0, 0, -40}, s, 4);
  ParameterGroup& fp = *t.parameters.group("FORCE_PLATFORM");
  fp.find("USED")->numbers = {2};
  fp.find("TYPE")->numbers = {2, 2};
  fp.find("TYPE")->dimensions = {2};
  fp.find("CHANNEL")->numbers = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  fp.find("CHANNEL")->dimensions = {6, 2};
  std::vector<double> c2 = corners;
  for (std::size_t k = 0; k < 12; k += 3) c2[k] += 500;
  std::vector<double> both = corners;
  both.insert(both.end(), c2.begin(), c2.end());
  fp.find("CORNERS")->numbers = both;
  fp.find("CORNERS")->dimensions = {3, 4, 2};
  fp.find("ORIGIN")->numbers = {0, 0, -40, 0, 0, -40};
  fp.find("ORIGIN")->dimensions = {3, 2};
  REQUIRE(read_force_plates(t)[0].usable());
  REQUIRE(read_force_plates(t)[1].usable());

  auto second_fails = [&](const Trial& bad, const std::string& why) {
    const std::vector<ForcePlate> p = read_force_plates(bad);
    REQUIRE(p.size() == 2);
    CHECK(p[0].usable());
    CHECK(gaitkin::plate_wrench(p[0], bad.analog.samples.row(0)).force.z() == Approx(600.0));
    CHECK_FALSE(p[1].usable());
    CHECK_THAT(p[1].problem, Catch::Contains(why));
    CHECK(gaitkin::plate_wrench(p[1], bad.analog.samples.row(0)).force.hasNaN());
  };
  SECTION("an unknown type") {
    Trial bad = t;
    bad.parameters.group("FORCE_PLATFORM")->find("TYPE")->numbers = {2, 7};
    second_fails(bad, "TYPE 7 is not supported");
  }
  SECTION("type 4 without a CAL_MATRIX, or with a short one") {
    Trial bad = t;
    bad.parameters.group("FORCE_PLATFORM")->find("TYPE")->numbers = {2, 4};
    second_fails(bad, "CAL_MATRIX");
    bad.parameters.group("FORCE_PLATFORM")
        ->parameters.push_back(c3d_number("CAL_MATRIX", ParameterType::Float,
                                          std::vector<double>(50, 1.0), {6, 6, 1}));
    second_fails(bad, "CAL_MATRIX");
  }
  SECTION("a channel outside ANALOG:USED") {
    Trial bad = t;
    bad.parameters.group("FORCE_PLATFORM")->find("CHANNEL")->numbers[9] = 13;
    second_fails(bad, "outside the trial's 12 channels");
  }
  SECTION("coincident corners") {
    Trial bad = t;
    auto& v = bad.parameters.group("FORCE_PLATFORM")->find("CORNERS")->numbers;
    for (std::size_t k = 12; k < 15; ++k) v[k + 3] = v[k];  // c2 = c1
    second_fails(bad, "CORNERS do not span a plane");
  }
  SECTION("corners and origin missing for the second plate") {
    Trial bad = t;
    bad.parameters.group("FORCE_PLATFORM")->find("CORNERS")->numbers.resize(12);
    second_fails(bad, "CORNERS has no entry");
  }
  SECTION("a NaN sample or a saturated converter makes that sample NaN, not a force") {
    Trial bad = t;
    bad.analog.samples(4, 8) = std::numeric_limits<double>::quiet_NaN();
    std::vector<ForcePlate> p = read_force_plates(bad);
    CHECK(gaitkin::plate_wrench(p[1], bad.analog.samples.row(4)).force.hasNaN());
    CHECK(gaitkin::plate_wrench(p[1], bad.analog.samples.row(3)).force.z() == Approx(300.0));
    CHECK(gaitkin::plate_wrench(p[0], bad.analog.samples.row(4)).force.z() == Approx(600.0));
    // The frame containing it is NaN too; the next one is not.
    const std::vector<PlateWrench> ws = gaitkin::plate_wrenches(p[1], bad.analog.samples);
    CHECK(gaitkin::frame_wrench(ws, 1, 4).force.hasNaN());
    // Integer samples at the int16 limit: saturation (limits from ANALOG:SCALE and OFFSET).
    p[1].saturation_low.assign(6, -32768 * 0.1);
    p[1].saturation_high.assign(6, 32767 * 0.1);
    Eigen::MatrixXd row = bad.analog.samples.row(3);
    row(0, 8) = -32768 * 0.1;
    CHECK(gaitkin::plate_wrench(p[1], row.row(0)).force.hasNaN());
  }
}

TEST_CASE("integer files get saturation limits from ANALOG:SCALE, OFFSET and GEN_SCALE",
          "[force_plates]") {
  // gait-pig.c3d: int16 samples, OFFSET 2050 and SCALE -75.08 on FX1 (channel 17), GEN_SCALE
  // 0.00488: the limits are (-32768 - 2050) x -75.08 x 0.00488 and (32767 - 2050) x ....
  const Trial t = gaitkin::io::read_c3d(kData + "/c3d-formats/sample_03/gait-pig.c3d");
  const std::vector<ForcePlate> p = read_force_plates(t);
  REQUIRE(p.size() == 2);
  REQUIRE(p[0].saturation_low.size() == 6);
  const double s = -75.08 * 0.00488;
  CHECK(p[0].saturation_high[0] == Approx((-32768.0 - 2050.0) * s).epsilon(1e-5));
  CHECK(p[0].saturation_low[0] == Approx((32767.0 - 2050.0) * s).epsilon(1e-5));
  // Float files (Movement_trial) have none.
  const Trial v = gaitkin::io::read_c3d(kData + "/vicon-pig/Movement_trial.c3d");
  CHECK(read_force_plates(v)[0].saturation_low.empty());
}

TEST_CASE("contacts and the foot that made them", "[force_plates][contacts]") {
  // gait-pig.c3d: its stored (Nexus) events put a left strike at frame 29.5 and a right one at
  // 52.8125, the frames where plates 1 and 2 start carrying load (issue 15).
  const Trial pig = gaitkin::io::read_c3d(kData + "/c3d-formats/sample_03/gait-pig.c3d");
  gaitkin::PlateContactOptions o;
  o.prefix = "A22:";
  const gaitkin::TrialPlates tp = gaitkin::trial_plate_wrenches(pig, read_force_plates(pig));
  CHECK(tp.samples_per_frame == 16);
  const std::vector<gaitkin::PlateContact> c = gaitkin::plate_contacts(pig, tp, o);
  REQUIRE(c.size() == 2);
  CHECK(c[0].plate == 1);
  CHECK(c[0].side == gaitkin::Side::Left);
  CHECK(pig.frame_number(c[0].first) == 30);  // the first whole frame after 29.5
  CHECK(c[1].plate == 2);
  CHECK(c[1].side == gaitkin::Side::Right);
  CHECK(pig.frame_number(c[1].first) == 53);  // after 52.8125
  for (const auto& k : c) {
    CHECK(k.valid);
    // The other foot is far from the centre of pressure.
    const int other = k.side == gaitkin::Side::Left ? 1 : 0;
    CHECK(k.foot_distance_mm[other] > 3 * k.foot_distance_mm[1 - other]);
  }
  // Movement_trial descends four stair plates, right foot first (docs/kinetics.md: the
  // nearest-midfoot analysis of fp_proto.py gives 4 R, 3 L, 2 R, 1 L).
  const Trial mv = gaitkin::io::read_c3d(kData + "/vicon-pig/Movement_trial.c3d");
  const std::vector<gaitkin::PlateContact> m =
      gaitkin::plate_contacts(mv, gaitkin::trial_plate_wrenches(mv, read_force_plates(mv)));
  REQUIRE(m.size() == 4);
  const gaitkin::Side expected[4] = {gaitkin::Side::Left, gaitkin::Side::Right, gaitkin::Side::Left,
                                     gaitkin::Side::Right};
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(m[i].plate == static_cast<int>(i + 1));
    CHECK(m[i].side == expected[i]);
  }
  // No analog data that fits the frames: refused.
  Trial bad = mv;
  bad.analog.samples.conservativeResize(bad.analog.samples.rows() - 1, Eigen::NoChange);
  CHECK_THROWS_WITH(gaitkin::trial_plate_wrenches(bad, read_force_plates(bad)),
                    Catch::Contains("whole number of analog samples per frame"));
}
