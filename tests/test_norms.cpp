// Normative data and the Gait Profile Score (stats/norms.hpp, stats/scores.hpp, io/norms.hpp):
// known answers, the builder's pooling, and the file formats with their errors.
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gaitkin/io/norms.hpp"
#include "gaitkin/stats/norms.hpp"
#include "gaitkin/stats/scores.hpp"

#include <catch2/catch.hpp>

namespace {

using gaitkin::Norms;

constexpr double kPi = 3.14159265358979323846;

// A norm of every GPS variable: mean 10 sin(2 pi t) + v, SD 1, at `points` points.
Norms gps_norms(std::size_t points) {
  Norms n;
  n.points = points;
  for (std::size_t v = 0; v < gaitkin::kGpsVariableCount; ++v) {
    gaitkin::NormCurve c;
    for (std::size_t t = 0; t < points; ++t) {
      c.mean.push_back(10 * std::sin(2 * kPi * static_cast<double>(t) / (points - 1)) +
                       static_cast<double>(v));
      c.sd.push_back(1.0);
    }
    n.variables[gaitkin::kGpsVariables[v]] = c;
  }
  return n;
}

}  // namespace

TEST_CASE("GVS: the RMS difference over the cycle's points, known answers", "[scores]") {
  const std::vector<double> zero(51, 0.0);
  CHECK(gaitkin::gait_variable_score(std::vector<double>(51, -3.5), zero) == Approx(3.5));
  // sin(2 pi k / 50) over k = 0..50: the squares sum to 25 (k = 0 and 50 both give 0).
  std::vector<double> s(51);
  for (int k = 0; k <= 50; ++k) s[static_cast<std::size_t>(k)] = std::sin(2 * kPi * k / 50.0);
  CHECK(gaitkin::gait_variable_score(s, zero) == Approx(std::sqrt(25.0 / 51.0)).epsilon(1e-14));
  s[7] = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::isnan(gaitkin::gait_variable_score(s, zero)));
  CHECK_THROWS_AS(gaitkin::gait_variable_score(std::vector<double>(50, 0.0), zero),
                  gaitkin::InvalidArgument);
  CHECK_THROWS_AS(gaitkin::gait_variable_score({}, {}), gaitkin::InvalidArgument);
}

TEST_CASE("GPS per side and overall: nine and fifteen GVS, the pelvis once", "[scores]") {
  const Norms norms = gps_norms(51);
  std::map<std::string, std::vector<double>> subject;
  // Left offsets 1..9, right offsets 2, 4, ..., 18: GVS equal to the offsets.
  for (int s = 0; s < 2; ++s)
    for (std::size_t v = 0; v < gaitkin::kGpsVariableCount; ++v) {
      std::vector<double> m = norms.variables.at(gaitkin::kGpsVariables[v]).mean;
      for (double& x : m) x += static_cast<double>((v + 1) * (s + 1));
      subject[std::string(s == 0 ? "L" : "R") + gaitkin::kGpsVariables[v]] = m;
    }
  const gaitkin::GaitProfile p = gaitkin::gait_profile(subject, norms);
  for (std::size_t v = 0; v < gaitkin::kGpsVariableCount; ++v) {
    CHECK(p.gvs[0][v] == Approx(v + 1.0));
    CHECK(p.gvs[1][v] == Approx(2.0 * (v + 1.0)));
  }
  CHECK(p.gps_side[0] == Approx(std::sqrt(285.0 / 9)));  // 1 + 4 + ... + 81 = 285
  CHECK(p.gps_side[1] == Approx(std::sqrt(4 * 285.0 / 9)));
  // Overall: left pelvis 1, 4, 9; left 16 ... 81 (271); right 4 x (16 ... 81) (1084).
  CHECK(p.gps == Approx(std::sqrt((14.0 + 271.0 + 1084.0) / 15)));
  // A variable missing from the subject: its GVS and the scores counting it are NaN.
  subject.erase("RKneeAngles_X");
  const gaitkin::GaitProfile q = gaitkin::gait_profile(subject, norms);
  CHECK(std::isnan(q.gvs[1][6]));
  CHECK(std::isnan(q.gps_side[1]));
  CHECK(std::isnan(q.gps));
  CHECK(q.gps_side[0] == Approx(p.gps_side[0]));
}

TEST_CASE("NormsBuilder pools both sides' cycles per point and the parameters", "[norms]") {
  // One trial: two left cycles of LKneeAngles_X (0 and 2 at every point) and one right
  // cycle of RKneeAngles_X (4); the other side's curves of each column are ignored.
  const std::size_t P = 3;
  const std::vector<std::string> names = {"LKneeAngles_X", "RKneeAngles_X"};
  std::array<gaitkin::SideCycles, 2> cyc;
  const std::vector<double> nan(P, std::numeric_limits<double>::quiet_NaN());
  cyc[0].curves = {{std::vector<double>(P, 0.0), nan}, {std::vector<double>(P, 2.0), nan}};
  cyc[1].curves = {{nan, std::vector<double>(P, 4.0)}};
  gaitkin::Spatiotemporal st;
  gaitkin::SpatiotemporalCycle c;
  c.walking_speed_mm_s = 1000;
  st.left.cycles = {c};
  c.walking_speed_mm_s = 1200;
  st.right.cycles = {c};
  gaitkin::NormsBuilder b(P);
  b.add(names, cyc, st);
  const Norms n = b.norms(1, "test");
  REQUIRE(n.variables.size() == 1);
  const gaitkin::NormCurve& k = n.variables.at("KneeAngles_X");
  for (std::size_t t = 0; t < P; ++t) {
    CHECK(k.mean[t] == Approx(2.0));  // (0 + 2 + 4) / 3
    CHECK(k.sd[t] == Approx(2.0));    // sample SD of 0, 2, 4
    CHECK(k.n[t] == 3);
  }
  CHECK(k.unit == "deg");
  CHECK(n.cycles == 3);
  CHECK(n.trials == 1);
  CHECK(n.spatiotemporal.at("walking_speed_mm_per_s").mean == Approx(1100));
  CHECK(n.spatiotemporal.at("walking_speed_mm_per_s").sd == Approx(std::sqrt(20000.0)));
  CHECK(n.find("RKneeAngles_X") == &k);
  CHECK(n.find("KneeAngles_X") == &k);
  CHECK(n.find("LHipAngles_X") == nullptr);
  CHECK_THROWS_AS(gaitkin::NormsBuilder(1), gaitkin::InvalidArgument);
}

TEST_CASE("norms JSON: a round trip keeps every value (NaN as null), and malformed files",
          "[norms][io]") {
  Norms n = gps_norms(5);
  n.variables["KneeAngles_X"].sd[2] = std::numeric_limits<double>::quiet_NaN();
  n.variables["KneeAngles_X"].n = {1, 2, 3, 4, 5};
  n.spatiotemporal["cadence_steps_per_min"] = {112.5, 7.25, 30};
  n.subjects = 4;
  n.source = "a lab";
  std::ostringstream out;
  gaitkin::io::write_norms_json(out, n);
  const Norms back = gaitkin::io::parse_norms_json(out.str(), "mem");
  CHECK(back.points == 5);
  CHECK(back.subjects == 4);
  CHECK(back.source == "a lab");
  REQUIRE(back.variables.size() == n.variables.size());
  for (const auto& [name, c] : n.variables) {
    const gaitkin::NormCurve& b = back.variables.at(name);
    for (std::size_t t = 0; t < 5; ++t) {
      CHECK(b.mean[t] == c.mean[t]);
      CHECK((std::isnan(c.sd[t]) ? std::isnan(b.sd[t]) : b.sd[t] == c.sd[t]));
    }
    CHECK(b.n == c.n);
  }
  CHECK(back.spatiotemporal.at("cadence_steps_per_min").mean == 112.5);
  CHECK(back.spatiotemporal.at("cadence_steps_per_min").n == 30);
  using gaitkin::FormatError;
  CHECK_THROWS_AS(gaitkin::io::parse_norms_json("{", "x"), FormatError);
  CHECK_THROWS_WITH(gaitkin::io::parse_norms_json("{\"format\": \"other\"}", "x"),
                    Catch::Contains("gaitkin-norms"));
  CHECK_THROWS_WITH(
      gaitkin::io::parse_norms_json("{\"format\": \"gaitkin-norms\", \"version\": 2}", "x"),
      Catch::Contains("version 1"));
  CHECK_THROWS_WITH(gaitkin::io::parse_norms_json(
                        "{\"format\": \"gaitkin-norms\", \"version\": 1, \"points\": 3, "
                        "\"variables\": {\"A\": {\"mean\": [1, 2], \"sd\": [1, 1, 1]}}}",
                        "x"),
                    Catch::Contains("expected 3 points"));
}

TEST_CASE("Vicon .gcd and CSV normal data import", "[norms][io]") {
  std::string gcd = "#!DST file\n!FIRST_NAME Normal\n!Cadence 112\n!KneeFlexExt\n";
  for (int t = 0; t < 51; ++t) gcd += std::to_string(t) + " " + std::to_string(0.5 * t) + "\n";
  gcd += "!KneeFlexExtMoment\n";
  for (int t = 0; t < 51; ++t) gcd += "0.25\t0.125\n";
  gcd += "!SomethingElse\n";
  for (int t = 0; t < 51; ++t) gcd += "1 1\n";
  const gaitkin::io::NormsImport imp = gaitkin::io::parse_gcd(gcd, "normal.gcd");
  CHECK(imp.norms.points == 51);
  REQUIRE(imp.norms.variables.size() == 2);
  const gaitkin::NormCurve& knee = imp.norms.variables.at("KneeAngles_X");
  CHECK(knee.mean[10] == 10.0);
  CHECK(knee.sd[10] == 5.0);
  // Moments: N.m/kg in the .gcd, N.mm/kg in gaitkin.
  CHECK(imp.norms.variables.at("KneeMoment_X").mean[0] == 250.0);
  CHECK(imp.norms.variables.at("KneeMoment_X").unit == "N.mm/kg");
  CHECK(imp.skipped == std::vector<std::string>{"FIRST_NAME", "Cadence", "SomethingElse"});
  CHECK(gaitkin::io::gcd_variable_name("LeftHipAbAdduct") == "HipAngles_Y");
  CHECK_THROWS_WITH(gaitkin::io::parse_gcd("!KneeFlexExt\n1 2\nx 3\n", "bad.gcd"),
                    Catch::Contains("line 3"));
  CHECK_THROWS_WITH(gaitkin::io::parse_gcd("!KneeFlexExt\n1 2\n2 3\n!HipFlexExt\n1 2\n", "b.gcd"),
                    Catch::Contains("expected 2"));
  CHECK_THROWS_AS(gaitkin::io::parse_gcd("!Other\n1 2\n", "c.gcd"), gaitkin::FormatError);

  const gaitkin::io::NormsImport csv = gaitkin::io::parse_norms_csv(
      "variable,percent,mean,sd\nKneeAngles_X,0,5,1\nKneeAngles_X,50,60,2\nKneeAngles_X,100,5,"
      "1\nHipAngles_X,0,30,3\nHipAngles_X,50,0,3\nHipAngles_X,100,30,3\n",
      "n.csv");
  CHECK(csv.norms.points == 3);
  CHECK(csv.norms.variables.at("KneeAngles_X").mean[1] == 60.0);
  CHECK_THROWS_WITH(
      gaitkin::io::parse_norms_csv("variable,percent,mean,sd\nA,0,1,1\nA,0,2,1\n", "n"),
      Catch::Contains("percent must increase"));
  CHECK_THROWS_WITH(gaitkin::io::parse_norms_csv("a,b\n", "n"), Catch::Contains("header"));
  CHECK_THROWS_WITH(
      gaitkin::io::parse_norms_csv("variable,percent,mean,sd\nA,0,1,1\nA,1,1,1\nB,0,1,1\n", "n"),
      Catch::Contains("points"));
}
