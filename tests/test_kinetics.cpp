// Tests of include/gaitkin/pig/kinetics.hpp: Plug-in-Gait's lower-body kinetics against Vicon
// Nexus 2.6's own outputs of Movement_trial.c3d (stored in the same file as float32 points),
// computed from gaitkin's kinematics and force plates; the foot length against Vicon's foot
// segment; the inverse dynamics against a closed form; bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/io/force_plates.hpp"
#include "gaitkin/io/vsk.hpp"
#include "gaitkin/pig/kinetics.hpp"

using gaitkin::PigKineticsOptions;
using gaitkin::PigKineticsResult;
using gaitkin::PlateFoot;
using gaitkin::Trial;

namespace {

const std::string kVicon = std::string(GAITKIN_TEST_DATA_DIR) + "/vicon-pig/";

struct Agreement {
  std::size_t both = 0, only_vicon = 0, only_ours = 0;
  double worst_max = 0, worst_rms = 0;  // over the three components, as fractions of the range
  double zero_max = 0;  // max |ours - Vicon| of a component Vicon holds constant (at 0)
};

// Our column group `name` (e.g. "LKneeMoment") against the trial's Vicon point of that name.
Agreement agreement(const Trial& t, const PigKineticsResult& r, const std::string& name) {
  Agreement a;
  const std::size_t p = t.index_of(name);
  const std::size_t c = r.table.index_of(name + "_X");
  for (int x = 0; x < 3; ++x) {
    double lo = INFINITY, hi = -INFINITY, e2 = 0, emax = 0;
    std::size_t k = 0;
    for (std::size_t f = 0; f < t.frame_count(); ++f) {
      const double ref = t.point(f, p)[x], v = r.table.columns[c + static_cast<std::size_t>(x)][f];
      const bool has_ref = std::isfinite(ref), has_v = std::isfinite(v);
      if (x == 0) {
        a.both += has_ref && has_v;
        a.only_vicon += has_ref && !has_v;
        a.only_ours += has_v && !has_ref;
      }
      if (!has_ref || !has_v) continue;
      lo = std::min(lo, ref);
      hi = std::max(hi, ref);
      e2 += (v - ref) * (v - ref);
      emax = std::max(emax, std::abs(v - ref));
      ++k;
    }
    // Vicon writes 0 for the X and Y of powers, and about 1e-15 for the WristMoment's Z (the
    // moment about the hand's long axis vanishes): a component without a range is checked for
    // being 0 instead.
    if (k > 0 && !(hi - lo > 1e-9)) {
      a.zero_max = std::max(a.zero_max, emax);
      continue;
    }
    if (k == 0) continue;
    a.worst_max = std::max(a.worst_max, emax / (hi - lo));
    a.worst_rms = std::max(a.worst_rms, std::sqrt(e2 / static_cast<double>(k)) / (hi - lo));
  }
  return a;
}

}  // namespace

TEST_CASE("Plug-in-Gait kinetics equal Vicon Nexus on Movement_trial", "[kinetics][vicon]") {
  const Trial t = gaitkin::io::read_c3d(kVicon + "Movement_trial.c3d");
  const gaitkin::PigModel model(gaitkin::io::read_vsk(kVicon + "Test.vsk"));
  // Nexus used plates 4 (right) and 1 (left) only; the trial does not store that setting (it
  // lives in Nexus's own trial data), and the four stair plates are alike, so it is given here
  // the way a Nexus user sets it: plates 2 and 3 Invalid (docs/kinetics.md).
  PigKineticsOptions o;
  o.contacts.feet = {PlateFoot::Auto, PlateFoot::Invalid, PlateFoot::Invalid, PlateFoot::Auto};
  const PigKineticsResult r =
      gaitkin::pig_run_kinetics(model, t, gaitkin::io::read_force_plates(t), o);
  CHECK(r.body_mass_kg == 85.0);  // Test.vsk's Bodymass
  // The foot lengths equal Vicon's foot segment size |FOP - FOO| (229.048 and 236.403 mm).
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "L" : "R";
    const Eigen::Vector3d fop = t.point(0, t.index_of(side + "FOP"));
    const Eigen::Vector3d foo = t.point(0, t.index_of(side + "FOO"));
    CHECK(r.foot_length_mm[static_cast<std::size_t>(s)] == Approx((fop - foo).norm()).margin(1e-3));
  }
  REQUIRE(r.contacts.size() == 4);
  // The ground reaction windows Vicon wrote: right 719-820 on plate 4, left 906-1017 on plate 1.
  CHECK(t.frame_number(r.contacts[3].window_first) == 719);
  CHECK(t.frame_number(r.contacts[3].window_last) == 820);
  CHECK(t.frame_number(r.contacts[0].window_first) == 906);
  CHECK(t.frame_number(r.contacts[0].window_last) == 1017);

  // Every output on every frame Vicon wrote, and no other frame. The bar (issue 15): per
  // component RMSE within 0.1 % of the component's range, maximum within 1 %. The ground
  // reaction reaches float32 precision (1e-7 of the range); the joint kinetics reach the noise
  // floor that differentiating float32 marker positions twice leaves (up to 2e-3 of the range
  // for the hip; docs/kinetics.md).
  for (const char* q : gaitkin::kPigKineticNames)
    for (const char* side : {"L", "R"}) {
      const std::string name = std::string(side) + q;
      INFO(name);
      const Agreement a = agreement(t, r, name);
      CHECK(a.both >= 100);
      CHECK(a.only_vicon == 0);
      CHECK(a.only_ours == 0);
      CHECK(a.worst_rms < 1e-3);
      CHECK(a.worst_max < 1e-2);
      const bool ground =
          name.find("Ground") != std::string::npos || name.find("GRF") != std::string::npos;
      if (ground) CHECK(a.worst_max < 1e-6);
    }
}

namespace {
struct FullBodyRun {
  gaitkin::PigTrialResult kinematics;
  PigKineticsResult kinetics;
};
// The full body's kinematics (kept frames; the thorax's C7 point when given), then the kinetics.
FullBodyRun full_body_kinetics(const gaitkin::PigModel& model, const Trial& t,
                               const PigKineticsOptions& o, std::optional<Eigen::Vector3d> c7) {
  gaitkin::PigTrialOptions to;
  to.body = gaitkin::PigBody::Full;
  to.keep_frames = true;
  to.c7_thorax = c7;
  FullBodyRun run;
  run.kinematics = gaitkin::pig_run_trial(model, t, to);
  run.kinetics =
      gaitkin::pig_run_kinetics(model, t, gaitkin::io::read_force_plates(t), o, &run.kinematics);
  return run;
}
}  // namespace

TEST_CASE("the upper body's and the trunk's kinetics against Vicon Nexus on Movement_trial",
          "[kinetics][vicon][upper_body]") {
  const Trial t = gaitkin::io::read_c3d(kVicon + "Movement_trial.c3d");
  const gaitkin::PigModel model(gaitkin::io::read_vsk(kVicon + "Test.vsk"));
  PigKineticsOptions o;
  o.contacts.feet = {PlateFoot::Auto, PlateFoot::Invalid, PlateFoot::Invalid, PlateFoot::Auto};
  const FullBodyRun run = full_body_kinetics(model, t, o, std::nullopt);
  const PigKineticsResult& r = run.kinetics;
  REQUIRE(r.table.column_count() ==
          2 + 6 * (gaitkin::kPigKineticCount + gaitkin::kPigUpperKineticCount));
  // The lower body's columns are those of a lower-body run, bit for bit.
  const PigKineticsResult lower =
      gaitkin::pig_run_kinetics(model, t, gaitkin::io::read_force_plates(t), o);
  for (std::size_t c = 0; c < lower.table.column_count(); ++c) {
    INFO(lower.table.names[c]);
    for (std::size_t f = 0; f < t.frame_count(); ++f) {
      const double a = lower.table.columns[c][f], b = r.table.columns[c][f];
      CHECK((a == b || (std::isnan(a) && std::isnan(b))));
    }
  }
  // The bar of the lower body (issue 15): RMSE within 0.1 % of each component's range, maximum
  // within 1 %, on every frame Vicon wrote and no other.
  for (const char* q : gaitkin::kPigUpperKineticNames)
    for (const char* side : {"L", "R"}) {
      const std::string name = std::string(side) + q;
      INFO(name);
      const Agreement a = agreement(t, r, name);
      std::printf("-- %-16s frames %zu, RMSE %.1e, max %.1e of the range\n", name.c_str(), a.both,
                  a.worst_rms, a.worst_max);
      CHECK(a.both >= 300);
      CHECK(a.only_vicon == 0);
      CHECK(a.only_ours == 0);
      CHECK(a.zero_max < 1e-9);
      if (name.find("Neck") != std::string::npos) {
        // KNOWN MISS (docs/plugin_gait_method.md section 19): the neck joint is the thorax's C7
        // point, which Nexus places by a rule not identified (section 18); the trial mean of
        // the C7 marker is 8.1 mm from it. Gated at what that gives; the next case shows the
        // rest of the chain meets the bar once the point is Nexus's.
        CHECK(a.worst_rms < 3e-2);
        CHECK(a.worst_max < 0.12);
        continue;
      }
      CHECK(a.worst_rms < 1e-3);
      CHECK(a.worst_max < 1e-2);
    }
}

TEST_CASE("with Nexus's thorax C7 point the neck kinetics and the centre of mass meet the bar",
          "[kinetics][vicon][upper_body]") {
  // The point fitted to Movement_trial's own neck moments and centre of mass (two independent
  // fits, docs/analysis/segments_com/method.md Q2, Q3): (-133.520, -6.260, -106.756) mm along
  // Vicon's stored thorax axes (X, -Y, -Z) from the thorax origin, so (-133.520, 6.260,
  // 106.756) in the documented thorax frame. A diagnostic of the rest of the chain, not a rule:
  // gaitkin's default is the trial mean (section 18).
  const Trial t = gaitkin::io::read_c3d(kVicon + "Movement_trial.c3d");
  const gaitkin::PigModel model(gaitkin::io::read_vsk(kVicon + "Test.vsk"));
  PigKineticsOptions o;
  o.contacts.feet = {PlateFoot::Auto, PlateFoot::Invalid, PlateFoot::Invalid, PlateFoot::Auto};
  const Eigen::Vector3d c7(-133.520, 6.260, 106.756);
  const FullBodyRun run = full_body_kinetics(model, t, o, c7);
  const gaitkin::PigTrialResult& kin = run.kinematics;
  const PigKineticsResult& r = run.kinetics;
  CHECK(kin.c7_thorax == c7);
  double com = 0;
  const std::size_t pc = t.index_of("CentreOfMass");
  const char* axes[3] = {"_X", "_Y", "_Z"};
  for (std::size_t f = 0; f < t.frame_count(); ++f)
    for (int x = 0; x < 3; ++x)
      com = std::max(com, std::abs(kin.table.column(std::string("CentreOfMass") + axes[x])[f] -
                                   t.point(f, pc)[x]));
  std::printf("-- CentreOfMass with Nexus's C7 point: max error %.1e mm\n", com);
  CHECK(com < 1e-3);
  for (const char* q : {"NeckForce", "NeckMoment", "NeckPower"})
    for (const char* side : {"L", "R"}) {
      const std::string name = std::string(side) + q;
      INFO(name);
      const Agreement a = agreement(t, r, name);
      std::printf("-- %-16s with Nexus's C7 point: RMSE %.1e, max %.1e of the range\n",
                  name.c_str(), a.worst_rms, a.worst_max);
      CHECK(a.worst_rms < 1e-3);
      CHECK(a.worst_max < 1e-2);
    }
}

TEST_CASE("the contact window alone differs from Nexus only before each strike", "[kinetics]") {
  // With GrfWindow::Contact the plate's unloaded reading (about 10 N) is not put on the foot in
  // the 18 and 19 frames before each strike; everything else stays as Nexus computes it.
  const Trial t = gaitkin::io::read_c3d(kVicon + "Movement_trial.c3d");
  const gaitkin::PigModel model(gaitkin::io::read_vsk(kVicon + "Test.vsk"));
  PigKineticsOptions o;
  o.contacts.feet = {PlateFoot::Auto, PlateFoot::Invalid, PlateFoot::Invalid, PlateFoot::Auto};
  const auto plates = gaitkin::io::read_force_plates(t);
  const PigKineticsResult nexus = gaitkin::pig_run_kinetics(model, t, plates, o);
  o.window = gaitkin::GrfWindow::Contact;
  const PigKineticsResult contact = gaitkin::pig_run_kinetics(model, t, plates, o);
  const std::size_t c = nexus.table.index_of("RGroundReactionForce_Z");
  std::size_t differ = 0;
  for (std::size_t f = 0; f < t.frame_count(); ++f) {
    const double a = nexus.table.columns[c][f], b = contact.table.columns[c][f];
    if (std::isnan(a) != std::isnan(b)) {
      ++differ;
      CHECK(t.frame_number(f) >= 719);
      CHECK(t.frame_number(f) < 737);  // the right foot strikes plate 4 at 737
      CHECK(std::abs(a) * 85 < 20);    // the plate's unloaded reading
    }
  }
  CHECK(differ == 18);
}

TEST_CASE("the automatic plate rule and the foot length", "[kinetics]") {
  const Trial t = gaitkin::io::read_c3d(kVicon + "Movement_trial.c3d");
  const gaitkin::PigModel model(gaitkin::io::read_vsk(kVicon + "Test.vsk"));
  const PigKineticsResult r =
      gaitkin::pig_run_kinetics(model, t, gaitkin::io::read_force_plates(t));
  // The kinematics pig_run_trial() kept give the same table, bit for bit; other frames are
  // refused.
  gaitkin::PigTrialOptions keep;
  keep.keep_frames = true;
  gaitkin::PigTrialResult kin = gaitkin::pig_run_trial(model, t, keep);
  REQUIRE(kin.frames.size() == t.frame_count());
  const PigKineticsResult again =
      gaitkin::pig_run_kinetics(model, t, gaitkin::io::read_force_plates(t), {}, &kin);
  REQUIRE(again.table.columns.size() == r.table.columns.size());
  for (std::size_t c = 0; c < r.table.columns.size(); ++c)
    for (std::size_t f = 0; f < t.frame_count(); ++f) {
      const double a = r.table.columns[c][f], b = again.table.columns[c][f];
      if (!(a == b || (std::isnan(a) && std::isnan(b)))) FAIL(r.table.names[c] << " frame " << f);
    }
  kin.frames.pop_back();
  CHECK_THROWS_WITH(
      gaitkin::pig_run_kinetics(model, t, gaitkin::io::read_force_plates(t), {}, &kin),
      Catch::Contains("expected the kinematics of the trial's 323 frames"));
  // Automatic: every stair plate carries one foot, so all four are used (Nexus's outputs use
  // two; see the case above).
  REQUIRE(r.contacts.size() == 4);
  for (const auto& c : r.contacts) CHECK(c.valid);
  // The foot length: mean |HEE - TOE| over the trial less half the 14 mm marker diameter.
  const gaitkin::PigMarkerIndex ix = gaitkin::pig_find_markers(t);
  double sum = 0;
  const std::size_t hee = t.index_of("LHEE"), toe = t.index_of("LTOE");
  for (std::size_t f = 0; f < t.frame_count(); ++f)
    sum += (Eigen::Vector3d(t.point(f, hee)) - Eigen::Vector3d(t.point(f, toe))).norm();
  CHECK(gaitkin::pig_foot_length(t, ix, gaitkin::Side::Left, 14.0) ==
        Approx(sum / static_cast<double>(t.frame_count()) - 7.0));
}

TEMPLATE_TEST_CASE("inverse dynamics of a still, hanging leg is statics", "[kinetics]", double,
                   float) {
  using Vec = Eigen::Matrix<TestType, 3, 1>;
  using Mat = Eigen::Matrix<TestType, 3, 3>;
  // float: the 5-point stencil's rounding on positions near 1 m is about 1 mm/s^2 of 9810.
  const bool is_float = std::is_same<TestType, float>::value;
  const double tol = is_float ? 1e-4 : 1e-12, rel = is_float ? 2e-4 : 1e-9;
  // Every segment still and vertical (foot horizontal), no load on the foot: the ankle carries
  // the foot's weight, the knee foot and shank, the hip all three; moments from the segments'
  // horizontal lever arms only; powers zero.
  const std::size_t n = 12;
  std::vector<gaitkin::PigDataT<TestType>> frames(n);
  const Vec hjc(0, 0, 900), kjc(0, 0, 500), ajc(0, 0, 100);
  for (gaitkin::PigDataT<TestType>& d : frames) {
    for (int s = 0; s < 2; ++s) {
      d.centres[gaitkin::kLHJC + s] = hjc;
      d.centres[gaitkin::kLKJC + s] = kjc;
      d.centres[gaitkin::kLAJC + s] = ajc;
      d.femur[s].R_lab_seg.setIdentity();
      d.tibia[s].R_lab_seg.setIdentity();
      // Foot: long (Z) axis pointing back (-X), so the toe is forward (+X); A up.
      Mat R;
      R.col(0) = Vec(0, 0, 1);
      R.col(1) = Vec(0, 1, 0);
      R.col(2) = Vec(-1, 0, 0);
      d.foot[s].R_lab_seg = R;
    }
    d.pelvis.R_lab_seg.setIdentity();
  }
  gaitkin::PigKineticsSettings st;
  st.rate_hz = 100;
  st.body_mass_kg = 80;
  st.foot_length_mm = {200, 200};
  const std::array<std::vector<gaitkin::FootLoadT<TestType>>, 2> loads = {
      std::vector<gaitkin::FootLoadT<TestType>>(n), std::vector<gaitkin::FootLoadT<TestType>>(n)};
  const gaitkin::PigJointKineticsT<TestType> k = gaitkin::pig_inverse_dynamics(frames, loads, st);
  const double g = 9.81, M = 80;
  const double m_foot = 0.0145 * M, m_shank = 0.0465 * M, m_thigh = 0.1 * M;
  const std::size_t f = 5;
  // Left side: ankle force (-F.A, F.L, -F.P) with A = up: the tibia holds the foot up.
  const Eigen::Vector3d ankle = k.values[0][gaitkin::kAnkleForce][f].template cast<double>();
  CHECK(ankle.x() == Approx(-m_foot * g / M).epsilon(rel));
  CHECK(ankle.y() == Approx(0).margin(tol));
  CHECK(ankle.z() == Approx(0).margin(tol));
  // Knee and hip forces in the tibia and femur frames (identity): up.
  CHECK(k.values[0][gaitkin::kKneeForce][f].z() == Approx((m_foot + m_shank) * g / M).epsilon(rel));
  CHECK(k.values[0][gaitkin::kHipForce][f].z() ==
        Approx((m_foot + m_shank + m_thigh) * g / M).epsilon(rel));
  // The foot's weight acts 100 mm in front of the ankle (+X): the tibia must supply a moment
  // about the lab Y axis, the foot's L axis, which is Vicon's X; the knee and hip carry the
  // same moment (the shank and thigh hang on their joints' vertical).
  const double arm = 0.5 * 200;  // mm
  CHECK(std::abs(k.values[0][gaitkin::kAnkleMoment][f].x()) ==
        Approx(m_foot * g * arm / M).epsilon(rel));
  CHECK(std::abs(k.values[0][gaitkin::kKneeMoment][f].x()) ==
        Approx(m_foot * g * arm / M).epsilon(rel));
  CHECK(std::abs(k.values[0][gaitkin::kHipMoment][f].x()) ==
        Approx(m_foot * g * arm / M).epsilon(rel));
  CHECK(k.values[0][gaitkin::kHipPower][f].z() == Approx(0).margin(tol));
  // The first and last 4 frames: the derivatives do not reach.
  CHECK(k.values[0][gaitkin::kAnkleForce][3].hasNaN());
  CHECK_FALSE(k.values[0][gaitkin::kAnkleForce][4].hasNaN());
  CHECK(k.values[0][gaitkin::kAnkleForce][n - 4].hasNaN());
}

TEST_CASE("kinetics refuse what cannot give a number", "[kinetics]") {
  const Trial t = gaitkin::io::read_c3d(kVicon + "Movement_trial.c3d");
  gaitkin::SubjectMeasurements m = gaitkin::io::read_vsk(kVicon + "Test.vsk");
  const auto plates = gaitkin::io::read_force_plates(t);
  // No plates.
  CHECK_THROWS_WITH(gaitkin::pig_run_kinetics(gaitkin::PigModel(m), t, {}),
                    Catch::Contains("need force plates"));
  // No body mass.
  gaitkin::SubjectMeasurements no_mass;
  for (const auto& [name, value] : m.all())
    if (name != "Bodymass") no_mass.set(name, value);
  CHECK_THROWS_WITH(gaitkin::pig_run_kinetics(gaitkin::PigModel(no_mass), t, plates),
                    Catch::Contains("body mass"));
  // Bad settings of the kernel.
  gaitkin::PigKineticsSettings st;
  st.rate_hz = 120;
  st.body_mass_kg = -3;
  st.foot_length_mm = {200, 200};
  const std::vector<gaitkin::PigData> frames(10);
  const std::array<std::vector<gaitkin::FootLoad>, 2> loads = {std::vector<gaitkin::FootLoad>(10),
                                                               std::vector<gaitkin::FootLoad>(10)};
  CHECK_THROWS_WITH(gaitkin::pig_inverse_dynamics(frames, loads, st),
                    Catch::Contains("body mass in (0, 1000] kg"));
  st.body_mass_kg = 1e308;
  CHECK_THROWS_WITH(gaitkin::pig_inverse_dynamics(frames, loads, st),
                    Catch::Contains("body mass in (0, 1000] kg"));
  st.body_mass_kg = 80;
  st.foot_length_mm = {200, NAN};
  CHECK_THROWS_WITH(gaitkin::pig_inverse_dynamics(frames, loads, st),
                    Catch::Contains("Right foot length"));
  // Missing kinematics give NaN, not numbers.
  st.foot_length_mm = {200, 200};
  std::vector<gaitkin::PigData> nan_frames(10);
  for (auto& d : nan_frames)
    for (auto& c : d.centres) c.setConstant(NAN);
  const gaitkin::PigJointKinetics k = gaitkin::pig_inverse_dynamics(nan_frames, loads, st);
  CHECK(k.values[0][gaitkin::kAnkleForce][5].hasNaN());
}
