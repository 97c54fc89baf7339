// Tests of include/gaitkin/pig/lower_body.hpp and include/gaitkin/pig/joint_centres.hpp: Vicon
// Nexus 2.6.1's own outputs on its sample trials (tests/data/vicon-pig), the hand-worked first
// frames of docs/plugin_gait_method.md section 13, a synthetic skeleton with known segment poses,
// the static calibration, missing and degenerate input, and the model's validation.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <optional>
#include <string>

#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/io/vsk.hpp"
#include "gaitkin/pig.hpp"
#include "gaitkin/pig/joint_centres.hpp"

using namespace gaitkin;

// The per-frame path must not allocate: every allocation is counted (checked below).
#include "support/count_allocations.hpp"
#include "support/rotated_trial.hpp"
#include "support/vicon_outputs.hpp"

namespace {

const std::string kDir = std::string(GAITKIN_TEST_DATA_DIR) + "/vicon-pig/";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

using gaitkin::test::wrap180;

// The test's own elementary rotations (docs/plugin_gait_method.md section 0), in degrees.
Eigen::Matrix3d rx(double deg) {
  const double t = deg * kPi / 180, c = std::cos(t), s = std::sin(t);
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}
Eigen::Matrix3d ry(double deg) {
  const double t = deg * kPi / 180, c = std::cos(t), s = std::sin(t);
  Eigen::Matrix3d R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}
Eigen::Matrix3d rz(double deg) {
  const double t = deg * kPi / 180, c = std::cos(t), s = std::sin(t);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}
using gaitkin::test::spec_yxz_deg;

struct ViconErrors {
  double angle[kPigAngleCount][3] = {};
  double centre[kPigCentreCount][3] = {};
};

// Max |ours - Vicon| over all frames, Vicon's values read from the trial's own points.
ViconErrors compare_with_vicon(const Trial& trial, const PigTrialResult& r) {
  ViconErrors e;
  const std::size_t n = trial.frame_count();
  REQUIRE(r.table.row_count() == n);
  const char* axes[3] = {"_X", "_Y", "_Z"};
  for (int a = 0; a < kPigAngleCount; ++a) {
    const std::array<double, 3> m =
        gaitkin::test::max_angle_error(trial, r.table, kPigAngleNames[a]);
    for (int x = 0; x < 3; ++x) e.angle[a][x] = m[static_cast<std::size_t>(x)];
  }
  const char* bones[kPigCentreCount] = {"LFEP", "RFEP", "LFEO", "RFEO", "LTIO", "RTIO"};
  for (int c = 0; c < kPigCentreCount; ++c) {
    const std::size_t p = trial.index_of(bones[c]);
    for (int x = 0; x < 3; ++x) {
      const auto& col = r.table.column(std::string(kPigCentreNames[c]) + axes[x]);
      for (std::size_t f = 0; f < n; ++f) {
        REQUIRE(std::isfinite(col[f]));
        e.centre[c][x] = std::max(e.centre[c][x], std::abs(col[f] - trial.point(f, p)[x]));
      }
    }
  }
  return e;
}

void print_errors(const char* what, const ViconErrors& e) {
  std::printf("-- %s: max |gaitkin - Vicon| over all frames\n", what);
  for (int a = 0; a < kPigAngleCount; ++a)
    std::printf("   %-20s deg %.2e %.2e %.2e\n", kPigAngleNames[a], e.angle[a][0], e.angle[a][1],
                e.angle[a][2]);
  for (int c = 0; c < kPigCentreCount; ++c)
    std::printf("   %-20s mm  %.2e %.2e %.2e\n", kPigCentreNames[c], e.centre[c][0], e.centre[c][1],
                e.centre[c][2]);
}

// The gates: what the code achieves on both Vicon trials, with a margin, so that a regression
// of more than about one order of magnitude fails. Vicon stores its outputs as float32 (a step
// of 7.6e-6 deg at 100 deg, 1.2e-4 mm at 1000 mm); measured here: angles within 7.2e-6 deg,
// joint centres within 2.9e-4 mm, on every frame of Movement_trial and Static_trial.
constexpr double kViconAngleGateDeg = 1e-4;
constexpr double kViconCentreGateMm = 1e-3;

void check_errors(const ViconErrors& e) {
  for (int a = 0; a < kPigAngleCount; ++a)
    for (int x = 0; x < 3; ++x) {
      INFO(kPigAngleNames[a] << " component " << x);
      CHECK(e.angle[a][x] < kViconAngleGateDeg);
    }
  for (int c = 0; c < kPigCentreCount; ++c)
    for (int x = 0; x < 3; ++x) {
      INFO(kPigCentreNames[c] << " component " << x);
      CHECK(e.centre[c][x] < kViconCentreGateMm);
    }
}

SubjectMeasurements test_vsk() { return io::read_vsk(kDir + "Test.vsk"); }

}  // namespace

// ---- Vicon's own outputs -----------------------------------------------------------------

TEST_CASE("Plug-in-Gait reproduces Vicon Nexus on Movement_trial.c3d", "[plugin_gait][vicon]") {
  const Trial trial = io::read_c3d(kDir + "Movement_trial.c3d");
  const PigModel model(test_vsk());
  const PigTrialResult r = pig_run_trial(model, trial);
  CHECK(r.progression.from_displacement);
  CHECK(r.progression.R_lab_progression.isApprox(rz(180), 1e-15));  // walking along -X
  const ViconErrors e = compare_with_vicon(trial, r);
  print_errors("Movement_trial", e);
  check_errors(e);
}

TEST_CASE("a trial rotated into a Y-up, -Y-up or X-up lab gives the same angles",
          "[plugin_gait][vertical]") {
  // Before the lab's vertical was decided and checked, the Y-up copy ran without a warning
  // and gave LPelvisAngles_X 78.36 deg at the first frame instead of 24.61 (hip and knee
  // unchanged). Rotations by signed axis permutations are exact, so the angles must agree to
  // rounding (1e-9 deg) and the joint centres must be the rotated ones (1e-9 mm).
  const Trial z_up = io::read_c3d(kDir + "Movement_trial.c3d");
  REQUIRE(z_up.up == LabAxis{2, 1});  // POINT:Y_SCREEN "+Z"
  const PigModel model(test_vsk());
  const PigTrialResult ref = pig_run_trial(model, z_up);
  CHECK(ref.progression.vertical.source == VerticalSource::File);
  CHECK(ref.progression.vertical.plates == 4);
  CHECK(ref.progression.vertical.plate_angle_deg < 1e-6);
  CHECK(ref.progression.vertical.pelvis_angle_deg < 30.0);
  CHECK(ref.table.column("LPelvisAngles_X")[0] == Approx(24.61).margin(0.005));
  const LabAxis expected_up[3] = {{1, 1}, {1, -1}, {0, 1}};
  for (int which = 0; which < 3; ++which) {
    const Eigen::Matrix3d M = test::lab_rotation(which);
    const LabAxis up = expected_up[which];
    INFO("rotation " << which << ", vertical " << up.name());
    REQUIRE((M * Eigen::Vector3d::UnitZ()).isApprox(up.vector()));
    Trial t = test::rotated_trial(z_up, M);
    t.up.reset();  // a CSV or TRC file: it states no vertical
    const auto same_outputs = [&](const PigTrialResult& r) {
      double angle = 0, centre = 0;
      for (std::size_t c = 2; c < ref.table.column_count(); ++c) {
        const bool is_centre = ref.table.names[c].find("JC_") != std::string::npos;
        for (std::size_t f = 0; f < z_up.frame_count(); ++f) {
          if (is_centre) {
            if (ref.table.names[c].back() != 'X') continue;
            const Eigen::Vector3d a(ref.table.columns[c][f], ref.table.columns[c + 1][f],
                                    ref.table.columns[c + 2][f]);
            const Eigen::Vector3d b(r.table.columns[c][f], r.table.columns[c + 1][f],
                                    r.table.columns[c + 2][f]);
            centre = std::max(centre, (M * a - b).norm());
          } else {
            angle =
                std::max(angle, std::abs(wrap180(ref.table.columns[c][f] - r.table.columns[c][f])));
          }
        }
      }
      CHECK(angle < 1e-9);
      CHECK(centre < 1e-9);
    };
    // Inferred from the pelvis.
    const PigTrialResult inferred = pig_run_trial(model, t);
    CHECK(inferred.progression.vertical.source == VerticalSource::Inferred);
    CHECK(inferred.progression.vertical.up == up);
    CHECK(inferred.progression.vertical.pelvis_angle_deg ==
          Approx(ref.progression.vertical.pelvis_angle_deg).margin(1e-9));
    same_outputs(inferred);
    // Stated by the caller.
    PigTrialOptions stated;
    stated.up = up;
    const PigTrialResult s = pig_run_trial(model, t, stated);
    CHECK(s.progression.vertical.source == VerticalSource::Stated);
    same_outputs(s);
    // Stated by the file.
    Trial file = t;
    file.up = up;
    const PigTrialResult fr = pig_run_trial(model, file);
    CHECK(fr.progression.vertical.source == VerticalSource::File);
    same_outputs(fr);
    // Contradicted: the caller says +Z, or the file kept Vicon's "+Z" after the rotation.
    PigTrialOptions wrong;
    wrong.up = LabAxis{};
    CHECK_THROWS_WITH(pig_run_trial(model, t, wrong),
                      Catch::Contains("the data look " + up.name() + "-up") &&
                          Catch::Contains("--up " + up.name()));
    Trial stale = t;
    stale.up = LabAxis{};
    CHECK_THROWS_WITH(pig_run_trial(model, stale), Catch::Contains("as the file states"));
    // The force plates must agree too: markers rotated, plates not.
    Trial plates_behind = test::rotated_trial(z_up, M, false);
    plates_behind.up.reset();
    CHECK_THROWS_WITH(pig_run_trial(model, plates_behind),
                      Catch::Contains("force plate 1") && Catch::Contains("tilted 90"));
  }
}

TEST_CASE("a default PigMarkerIndex has every marker absent, not point 0", "[plugin_gait]") {
  const PigMarkerIndex ix{};
  for (int m = 0; m < kPigMarkerCount; ++m) CHECK(ix.index[m] == -1);
  const Trial trial = io::read_c3d(kDir + "Movement_trial.c3d");
  PigMarkers mk;
  pig_read_markers(trial, ix, 0, mk);
  for (int m = 0; m < kPigMarkerCount; ++m) CHECK(mk[m].array().isNaN().all());
}

TEST_CASE("a walking trial given as the static trial is refused, with the distance",
          "[plugin_gait][static]") {
  // Before the check this returned LeftStaticPlantFlex 0.186 rad instead of 0.253: every ankle
  // and foot angle 3.8 deg off, exit status 0.
  const Trial walk = io::read_c3d(kDir + "Movement_trial.c3d");
  CHECK_THROWS_WITH(pig_static_calibration(PigModel(test_vsk()), walk),
                    Catch::Contains("expected a static trial") && Catch::Contains("moved"));
  // The limit is the caller's: a generous one lets it through (and says how far it moved).
  const PigStaticCalibration loose = pig_static_calibration(PigModel(test_vsk()), walk, "", 1e6);
  CHECK(loose.pelvis_travel_mm > 500.0);
}

TEST_CASE("two subjects in one trial: each subject's markers, never the other's",
          "[plugin_gait][prefix]") {
  // Movement_trial's markers twice, as subjects A (moved 2 m along Y) and B, with B's LKNE
  // missing: Plug-in-Gait of B must refuse (naming B:LKNE), never borrow A's knee marker.
  const Trial one = io::read_c3d(kDir + "Movement_trial.c3d");
  const PigModel model(test_vsk());
  Trial two;
  two.rate = one.rate;
  two.first_frame = one.first_frame;
  const std::size_t n = one.frame_count();
  for (const char* prefix : {"A:", "B:"})
    for (int m = 0; m < kPigMarkerCount; ++m) {
      const std::string name = kPigMarkerNames[m];
      if (std::string(prefix) == "B:" && name == "LKNE") continue;
      const std::optional<std::size_t> src = one.find(name);
      if (!src) continue;
      const std::size_t p = two.add_point(prefix + name, gaitkin::PointKind::Marker, n);
      for (std::size_t f = 0; f < n; ++f)
        two.point(f, p) =
            one.point(f, *src) +
            (std::string(prefix) == "A:" ? Eigen::Vector3d(0, 2000, 0) : Eigen::Vector3d::Zero());
    }
  PigTrialOptions b;
  b.subject_prefix = "B:";
  CHECK_THROWS_WITH(pig_run_trial(model, two, b), Catch::Contains("'B:LKNE'"));
  // Without a prefix the names are ambiguous: refused, naming both subjects' markers.
  CHECK_THROWS_WITH(pig_run_trial(model, two), Catch::Contains("ambiguous"));
  // Subject A, complete, gives Vicon's angles (the offset along Y changes no angle).
  PigTrialOptions a;
  a.subject_prefix = "A:";
  const PigTrialResult ra = pig_run_trial(model, two, a);
  const PigTrialResult r1 = pig_run_trial(model, one);
  for (const char* c : {"LKneeAngles_X", "RHipAngles_Z", "LPelvisAngles_Y"})
    for (std::size_t f = 0; f < n; ++f)
      CHECK(ra.table.column(c)[f] == Approx(r1.table.column(c)[f]).margin(1e-9));
}

TEST_CASE("Plug-in-Gait reproduces Vicon Nexus on Static_trial.c3d (static foot)",
          "[plugin_gait][vicon]") {
  const Trial trial = io::read_c3d(kDir + "Static_trial.c3d");
  const PigModel model(test_vsk());
  PigTrialOptions options;
  options.foot = PigFoot::Static;
  const PigTrialResult r = pig_run_trial(model, trial, options);
  CHECK_FALSE(r.progression.from_displacement);
  CHECK(r.progression.R_lab_progression.isApprox(Eigen::Matrix3d::Identity(), 1e-15));
  const ViconErrors e = compare_with_vicon(trial, r);
  print_errors("Static_trial", e);
  check_errors(e);
  // a walking trial run with the static foot is refused: its foot angles would look plausible
  const Trial walking = io::read_c3d(kDir + "Movement_trial.c3d");
  CHECK_THROWS_WITH(pig_run_trial(model, walking, options),
                    Catch::Contains("PigFoot::Static") && Catch::Contains("walking trial"));
}

TEST_CASE("static calibration from Static_trial reproduces the .vsk offsets",
          "[plugin_gait][vicon]") {
  const Trial trial = io::read_c3d(kDir + "Static_trial.c3d");
  const SubjectMeasurements vsk = test_vsk();
  SubjectMeasurements without = vsk;  // the calibration must not depend on the old offsets
  for (const char* n :
       {"LeftStaticPlantFlex", "RightStaticPlantFlex", "LeftStaticRotOff", "RightStaticRotOff"})
    without.erase(n);
  const PigStaticCalibration cal = pig_static_calibration(PigModel(without), trial);
  CHECK(cal.frames_used[0] == trial.frame_count());
  CHECK(cal.frames_used[1] == trial.frame_count());
  std::printf(
      "   Static_trial: pelvis within %.1f mm of its mean; per-frame SD of PF %.2e / %.2e "
      "rad, of RotOff %.2e / %.2e rad (L / R)\n",
      cal.pelvis_travel_mm, cal.static_plant_flex_sd[0], cal.static_plant_flex_sd[1],
      cal.static_rot_off_sd[0], cal.static_rot_off_sd[1]);
  CHECK(cal.pelvis_travel_mm < 100.0);
  // The .vsk stores float32 values: agree to one float32 step at the value.
  const auto check = [](double ours, double stored, const char* name) {
    const float f = static_cast<float>(stored);
    const double ulp = std::nextafter(f, 1.0f) - f;
    std::printf("   %-22s gaitkin %.12f  .vsk %.12f  diff %.1e (float32 step %.1e)\n", name, ours,
                stored, ours - stored, ulp);
    INFO(name << ": gaitkin " << ours << ", .vsk " << stored);
    CHECK(std::abs(ours - stored) <= std::abs(ulp));
  };
  std::printf("-- static calibration from Static_trial.c3d\n");
  check(cal.static_plant_flex[0], vsk.require("LeftStaticPlantFlex"), "LeftStaticPlantFlex");
  check(cal.static_rot_off[0], vsk.require("LeftStaticRotOff"), "LeftStaticRotOff");
  check(cal.static_plant_flex[1], vsk.require("RightStaticPlantFlex"), "RightStaticPlantFlex");
  check(cal.static_rot_off[1], vsk.require("RightStaticRotOff"), "RightStaticRotOff");
  const SubjectMeasurements applied = cal.applied_to(without);
  CHECK(applied.require("LeftStaticRotOff") == cal.static_rot_off[0]);
  CHECK(applied.require("RightKneeWidth") == 139.0);
}

TEST_CASE("the per-frame path makes no heap allocation", "[plugin_gait]") {
  const Trial trial = io::read_c3d(kDir + "Movement_trial.c3d");
  const PigModel model(test_vsk());
  const PigMarkerIndex ix = pig_find_markers(trial);
  const Eigen::Matrix3d R = pig_progression(trial, ix).R_lab_progression;
  PigMarkers mk;
  PigData data;
  double sum = 0;
  const long allocations = gaitkin::test::count_allocations([&] {
    for (std::size_t f = 0; f < trial.frame_count(); ++f) {
      pig_read_markers(trial, ix, f, mk);
      pig_compute_frame(model, data, mk, R);
      pig_compute_frame(model, data, mk, R, PigFoot::Static);
      sum += data.angles_deg[kLKneeAngles][0];
    }
  });
  CHECK(allocations == 0);
  CHECK(std::isfinite(sum));
}

TEST_CASE("marker lookup works with and without a subject prefix", "[plugin_gait]") {
  Trial trial = io::read_c3d(kDir + "Movement_trial.c3d");
  const PigModel model(test_vsk());
  const PigTrialResult plain = pig_run_trial(model, trial);
  for (std::string& l : trial.labels) l = "Test:" + l;
  const PigTrialResult any = pig_run_trial(model, trial);
  PigTrialOptions o;
  o.subject_prefix = "Test:";
  const PigTrialResult prefixed = pig_run_trial(model, trial, o);
  CHECK(any.table.columns == plain.table.columns);
  CHECK(prefixed.table.columns == plain.table.columns);
  trial.labels[trial.index_of("LKNE")] = "Test:XKNE";
  CHECK_THROWS_WITH(pig_run_trial(model, trial, o), Catch::Contains("Test:LKNE"));
  CHECK_THROWS_WITH(pig_run_trial(model, trial), Catch::Contains("'LKNE'"));
}

// ---- hand-worked values (docs/plugin_gait_method.md section 13) --------------------------

TEST_CASE("hip regression of Test.vsk matches the hand-worked values", "[plugin_gait]") {
  const PigModel model(test_vsk());
  CHECK(model.mean_leg_length() == 871.5);
  CHECK(model.marker_radius() == 7.0);
  CHECK(0.115 * model.mean_leg_length() - 15.3 == Approx(84.9225).margin(1e-9));
  const Eigen::Vector3d L = model.side(Side::Left).hjc_pelvis;
  const Eigen::Vector3d R = model.side(Side::Right).hjc_pelvis;
  CHECK((L - Eigen::Vector3d(-44.8880, 112.2860, -92.9348)).cwiseAbs().maxCoeff() < 6e-5);
  CHECK((R - Eigen::Vector3d(-43.5405, -112.2860, -92.4972)).cwiseAbs().maxCoeff() < 6e-5);
  CHECK(model.side(Side::Left).knee_offset == 79.0);
  CHECK(model.side(Side::Right).knee_offset == 76.5);
  CHECK(model.side(Side::Left).ankle_offset == 49.5);
  CHECK(model.side(Side::Right).ankle_offset == 51.5);
}

namespace {
struct FirstFrame {
  PigMarkers mk;
  Eigen::Vector3d centres[kPigCentreCount];
  Eigen::Vector3d angles[kPigAngleCount];
};

void set(PigMarkers& mk, int m, double x, double y, double z) { mk[m] = Eigen::Vector3d(x, y, z); }

// Section 13.1 (Movement_trial, frame 695), markers rounded to 1e-4 mm.
FirstFrame movement_first_frame() {
  FirstFrame f;
  for (auto& v : f.mk) v.setConstant(kNaN);
  set(f.mk, kLASI, 1036.8085, 56.7173, 1696.6792);
  set(f.mk, kRASI, 999.6376, 368.4060, 1709.0587);
  set(f.mk, kLPSI, 1225.5255, 165.9194, 1800.5931);
  set(f.mk, kRPSI, 1214.2336, 273.6211, 1791.2078);
  set(f.mk, kLTHI, 1001.7397, 16.4251, 1436.4742);
  set(f.mk, kRTHI, 932.0433, 434.4580, 1504.0603);
  set(f.mk, kLKNE, 969.3274, 58.2428, 1226.3877);
  set(f.mk, kRKNE, 869.1982, 420.1890, 1288.6979);
  set(f.mk, kLTIB, 986.3054, 46.1591, 1115.7419);
  set(f.mk, kRTIB, 967.2011, 429.6885, 1252.7041);
  set(f.mk, kLANK, 1094.1403, 120.3212, 865.8006);
  set(f.mk, kRANK, 1190.8311, 360.9768, 1138.0536);
  set(f.mk, kLHEE, 1158.9613, 179.0259, 815.1849);
  set(f.mk, kRHEE, 1271.3820, 287.2699, 1146.5555);
  set(f.mk, kLTOE, 915.4450, 158.7743, 814.4420);
  set(f.mk, kRTOE, 1105.3331, 337.8158, 975.2942);
  const double c[kPigCentreCount][3] = {
      {1110.5598, 113.1715, 1633.1881}, {1082.5902, 335.8303, 1641.8660},
      {1007.2220, 127.1937, 1219.2629}, {916.3348, 365.3697, 1263.6932},
      {1116.2598, 163.0740, 877.3408},  {1178.6060, 311.0976, 1134.1982}};
  const double a[kPigAngleCount][3] = {{24.6061, -4.9021, -5.2310},
                                       {24.6061, 4.9021, 5.2310},
                                       {38.6478, 1.3194, 36.3043},
                                       {48.0113, -4.7198, 36.9179},
                                       {26.4078, 18.5020, 2.8355},
                                       {86.9686, 54.7089, -7.9041},
                                       {17.7943, 8.8079, -32.9974},
                                       {13.8159, -0.2622, -1.8035},
                                       {-86.7155, 5.4916, -5.8133},
                                       {-38.0733, 8.3550, -13.7905},
                                       // AbsAnkleAngle: Vicon's stored values of this frame
                                       {14.8510, 0, 0},
                                       {13.8089, 0, 0}};
  for (int i = 0; i < kPigCentreCount; ++i)
    f.centres[i] = Eigen::Vector3d(c[i][0], c[i][1], c[i][2]);
  for (int i = 0; i < kPigAngleCount; ++i) f.angles[i] = Eigen::Vector3d(a[i][0], a[i][1], a[i][2]);
  return f;
}

// Section 13.2 (Static_trial, frame 1).
FirstFrame static_first_frame() {
  FirstFrame f;
  for (auto& v : f.mk) v.setConstant(kNaN);
  set(f.mk, kLASI, -588.3511, 427.0016, 767.1832);
  set(f.mk, kRASI, -569.2640, 121.0752, 762.1696);
  set(f.mk, kLPSI, -769.4778, 324.2165, 890.0105);
  set(f.mk, kRPSI, -773.9393, 220.3569, 872.0772);
  set(f.mk, kLTHI, -634.1039, 477.8959, 506.7084);
  set(f.mk, kRTHI, -605.3833, 64.8502, 521.9663);
  set(f.mk, kLKNE, -688.4659, 446.7270, 292.7846);
  set(f.mk, kRKNE, -673.7129, 80.7392, 278.8399);
  set(f.mk, kLTIB, -694.6444, 470.2146, 189.5901);
  set(f.mk, kRTIB, -696.5883, 43.0074, 170.5738);
  set(f.mk, kLANK, -725.5424, 439.9746, -100.6870);
  set(f.mk, kRANK, -709.5898, 64.1779, -98.3872);
  set(f.mk, kLHEE, -794.4641, 393.8866, -151.5098);
  set(f.mk, kRHEE, -789.5121, 106.6013, -144.5434);
  set(f.mk, kLTOE, -552.7377, 376.3612, -157.1599);
  set(f.mk, kRTOE, -547.5976, 150.4512, -154.5555);
  const double c[kPigCentreCount][3] = {
      {-672.1238, 381.6297, 710.1224},  {-656.7648, 157.6147, 706.1284},
      {-733.4819, 382.1482, 299.4286},  {-726.5601, 135.7360, 284.7375},
      {-747.9814, 395.8582, -101.3843}, {-726.5833, 112.7073, -101.2813}};
  const double a[kPigAngleCount][3] = {{31.0924, -1.0419, -3.5410},
                                       {31.0924, 1.0419, 3.5410},
                                       {22.6191, 0.3282, 38.8386},
                                       {21.5209, -3.2677, 40.2765},
                                       {-4.1730, -5.2404, -8.1876},
                                       {-6.4230, -6.8764, -24.8262},
                                       {0.9458, 0.0000, -22.7832},
                                       {-1.7368, 0.0000, -8.8700},
                                       {-88.6610, -1.5336, 4.1456},
                                       {-87.6301, -4.0506, 10.2654},
                                       // AbsAnkleAngle: Vicon's stored values of this frame
                                       {0.8720, 0, 0},
                                       {-1.7160, 0, 0}};
  for (int i = 0; i < kPigCentreCount; ++i)
    f.centres[i] = Eigen::Vector3d(c[i][0], c[i][1], c[i][2]);
  for (int i = 0; i < kPigAngleCount; ++i) f.angles[i] = Eigen::Vector3d(a[i][0], a[i][1], a[i][2]);
  return f;
}

void check_first_frame(const FirstFrame& f, const Eigen::Matrix3d& R_prog, PigFoot foot,
                       double tol_mm, double tol_deg) {
  const PigModel model(test_vsk());
  PigData data;
  pig_compute_frame(model, data, f.mk, R_prog, foot);
  double emm = 0, edeg = 0;
  for (int i = 0; i < kPigCentreCount; ++i) {
    INFO(kPigCentreNames[i] << ": " << data.centres[i].transpose());
    const double e = (data.centres[i] - f.centres[i]).cwiseAbs().maxCoeff();
    emm = std::max(emm, e);
    CHECK(e < tol_mm);
  }
  for (int i = 0; i < kPigAngleCount; ++i) {
    INFO(kPigAngleNames[i] << ": " << data.angles_deg[i].transpose());
    const double e = (data.angles_deg[i] - f.angles[i]).cwiseAbs().maxCoeff();
    edeg = std::max(edeg, e);
    CHECK(e < tol_deg);
  }
  std::printf("-- hand-worked first frame: max error %.1e mm, %.1e deg\n", emm, edeg);
}
}  // namespace

TEST_CASE("first frame of Movement_trial matches the hand-worked values", "[plugin_gait]") {
  const FirstFrame f = movement_first_frame();
  // Inputs rounded to 1e-4 mm: the specification gives agreement to about 1e-3 mm and deg.
  check_first_frame(f, rz(180), PigFoot::Corrected, 1e-3, 1e-3);
  const PigModel model(test_vsk());
  PigData data;
  pig_compute_frame(model, data, f.mk, rz(180).eval());
  const Eigen::Vector3d px(-0.902161, -0.090839, -0.421727), lfz(0.242088, -0.032850, 0.969698),
      rfoz(0.598893, -0.238373, 0.764530);
  CHECK((data.pelvis.R_lab_seg.col(0) - px).norm() < 1e-5);
  CHECK((data.femur[0].R_lab_seg.col(2) - lfz).norm() < 1e-5);
  CHECK((data.foot[1].R_lab_seg.col(2) - rfoz).norm() < 1e-5);
  // Vicon's pelvis output origin PELO is the midpoint of the hip centres.
  CHECK(((data.centres[kLHJC] + data.centres[kRHJC]) / 2 -
         Eigen::Vector3d(1096.5751, 224.5008, 1637.5270))
            .cwiseAbs()
            .maxCoeff() < 1e-3);
}

TEST_CASE("first frame of Static_trial matches the hand-worked values", "[plugin_gait]") {
  check_first_frame(static_first_frame(), Eigen::Matrix3d::Identity(), PigFoot::Static, 1e-3, 1e-3);
}

// ---- synthetic skeleton --------------------------------------------------------------------

namespace {

struct Triple {
  double x, y, z;
};

// 5 x 3 x 3 combinations of flexion -30..90 and ab/adduction, rotation +/-40 (degrees).
Triple grid(int c) {
  const double flex[5] = {-30, 0, 30, 60, 90}, side[3] = {-40, 0, 40};
  c %= 45;
  return {flex[c / 9], side[(c / 3) % 3], side[c % 3]};
}

struct SyntheticFrame {
  PigMarkers mk;
  Eigen::Vector3d expected[kPigAngleCount];
};

// Builds markers from known poses, consistently with the Plug-in-Gait definitions: the pelvis
// from the progression frame and the pelvis angles, each segment from its parent and its joint
// angles (inverting the output signs of docs/plugin_gait_method.md section 9), and the markers
// placed where the chord and the frame definitions recover the joint centres and axes.
SyntheticFrame synthetic_frame(const PigModel& model, const Eigen::Matrix3d& R_prog,
                               const Eigen::Vector3d& origin, int frame) {
  SyntheticFrame out;
  for (auto& v : out.mk) v.setConstant(kNaN);
  const Triple pel = grid(frame);
  const Eigen::Matrix3d Rp = R_prog * ry(pel.x) * rx(pel.y) * rz(-pel.z);
  out.expected[kLPelvisAngles] = Eigen::Vector3d(pel.x, pel.y, pel.z);
  out.expected[kRPelvisAngles] = Eigen::Vector3d(pel.x, -pel.y, -pel.z);
  const double iad = model.inter_asis_distance();
  out.mk[kLASI] = origin + Rp * Eigen::Vector3d(0, iad / 2, 0);
  out.mk[kRASI] = origin + Rp * Eigen::Vector3d(0, -iad / 2, 0);
  out.mk[kLPSI] = origin + Rp * Eigen::Vector3d(-160, 45, 0);
  out.mk[kRPSI] = origin + Rp * Eigen::Vector3d(-160, -45, 0);
  for (int i = 0; i < 2; ++i) {
    const Side side = i == 0 ? Side::Left : Side::Right;
    const double s = side_sign(side);
    const PigSideModel& p = model.side(side);
    const Triple hip = grid(frame + 7 + 11 * i), knee = grid(frame + 19 + 5 * i),
                 ank = grid(frame + 29 + 13 * i);
    const Eigen::Vector3d hjc = origin + Rp * p.hjc_pelvis;
    const Eigen::Matrix3d Rf = Rp * ry(-hip.x) * rx(-s * hip.y) * rz(-s * hip.z);
    const Eigen::Vector3d kjc = hjc - 420 * Rf.col(2);
    const Eigen::Vector3d kne = kjc + s * p.knee_offset * Rf.col(1);
    out.mk[pig_marker(side, PigLegMarker::KNE)] = kne;
    out.mk[pig_marker(side, PigLegMarker::THI)] = kne + 200 * Rf.col(2) + s * 60 * Rf.col(1);
    const Eigen::Matrix3d Rt = Rf * ry(knee.x) * rx(-s * knee.y) * rz(-s * knee.z);
    const Eigen::Vector3d ajc = kjc - 400 * Rt.col(2);
    const Eigen::Vector3d ankm = ajc + s * p.ankle_offset * Rt.col(1);
    out.mk[pig_marker(side, PigLegMarker::ANK)] = ankm;
    out.mk[pig_marker(side, PigLegMarker::TIB)] = ankm + 150 * Rt.col(2) + s * 50 * Rt.col(1);
    // Uncorrected foot: its X is orthogonal to the tibia's Y, so R_tibia^T R_u = Ry(a) Rx(b).
    const Eigen::Matrix3d Ru = Rt * ry(-ank.x - 90) * rx(-s * ank.z);
    const Eigen::Vector3d toe = ajc - 180 * Ru.col(2);
    out.mk[pig_marker(side, PigLegMarker::TOE)] = toe;
    out.mk[pig_marker(side, PigLegMarker::HEE)] = toe + 230 * Ru.col(2) + 30 * Ru.col(0);
    const Eigen::Matrix3d Rfoot =
        Ru * ry(-rad_to_deg(p.static_plant_flex)) * rx(-s * rad_to_deg(p.static_rot_off));
    out.expected[kLHipAngles + i] = Eigen::Vector3d(hip.x, hip.y, hip.z);
    out.expected[kLKneeAngles + i] = Eigen::Vector3d(knee.x, knee.y, knee.z);
    if (p.static_plant_flex == 0 && p.static_rot_off == 0) {
      out.expected[kLAnkleAngles + i] = Eigen::Vector3d(ank.x, 0, ank.z);
    } else {
      const Eigen::Vector3d a = spec_yxz_deg(Rt.transpose() * Rfoot);
      out.expected[kLAnkleAngles + i] =
          Eigen::Vector3d(wrap180(-(a[0] + 90)), -s * a[2], -s * a[1]);
    }
    const Eigen::Vector3d g = spec_yxz_deg(R_prog.transpose() * Rfoot);
    out.expected[kLFootProgressAngles + i] = Eigen::Vector3d(g[0], s * g[2], -s * g[1]);
    // The angle between the two long axes, minus 90 (section 16.8).
    const double z =
        std::atan2(Rt.col(2).cross(Rfoot.col(2)).norm(), Rt.col(2).dot(Rfoot.col(2))) * 180 / kPi;
    out.expected[kLAbsAnkleAngle + i] = Eigen::Vector3d(z - 90, 0, 0);
  }
  return out;
}

Trial trial_from_frames(const std::vector<PigMarkers>& frames) {
  Trial t;
  t.rate = 100;
  for (int m = 0; m < kPigMarkerCount; ++m) {
    if (m == kSACR) continue;
    t.labels.push_back(kPigMarkerNames[m]);
    t.descriptions.emplace_back();
    t.kinds.push_back(PointKind::Marker);
  }
  for (const PigMarkers& mk : frames)
    for (int m = 0; m < kPigMarkerCount; ++m)
      if (m != kSACR)
        for (int x = 0; x < 3; ++x) t.positions.push_back(mk[m][x]);
  return t;
}

SubjectMeasurements synthetic_subject(bool offsets) {
  SubjectMeasurements m = gaitkin::test::synthetic_lower_subject();
  if (offsets) {
    m.set("LeftStaticPlantFlex", 0.21);
    m.set("RightStaticPlantFlex", 0.17);
    m.set("LeftStaticRotOff", -0.06);
    m.set("RightStaticRotOff", 0.045);
  }
  return m;
}

}  // namespace

TEST_CASE("synthetic skeleton: every angle comes back, both sides, four walking directions",
          "[plugin_gait][synthetic]") {
  const bool offsets = GENERATE(false, true);
  const double heading = GENERATE(0.0, 90.0, 180.0, 270.0);  // +X, +Y, -X, -Y
  const PigModel model(synthetic_subject(offsets));
  const Eigen::Matrix3d R_prog = rz(heading);
  std::vector<PigMarkers> frames;
  std::vector<SyntheticFrame> expected;
  const int n = 90;  // every grid combination, twice, at every joint
  for (int f = 0; f < n; ++f) {
    const Eigen::Vector3d origin = Eigen::Vector3d(100, -50, 950) + R_prog.col(0) * (20.0 * f);
    expected.push_back(synthetic_frame(model, R_prog, origin, f));
    frames.push_back(expected.back().mk);
  }
  const Trial trial = trial_from_frames(frames);
  const PigTrialResult r = pig_run_trial(model, trial);
  REQUIRE(r.progression.from_displacement);
  REQUIRE((r.progression.R_lab_progression - R_prog).cwiseAbs().maxCoeff() < 1e-15);
  double worst = 0;
  const char* axes[3] = {"_X", "_Y", "_Z"};
  // Every sample must come back within 1e-9 deg; a miss is reported with its place (the
  // message built only then: 26,000 samples, cheap enough for the sanitizer build).
  for (int a = 0; a < kPigAngleCount; ++a)
    for (int x = 0; x < 3; ++x) {
      const std::vector<double>& column = r.table.column(std::string(kPigAngleNames[a]) + axes[x]);
      for (int f = 0; f < n; ++f) {
        const double got = column[static_cast<std::size_t>(f)];
        const double e = std::abs(wrap180(got - expected[f].expected[a][x]));
        worst = std::max(worst, e);
        if (!(e < 1e-9))
          FAIL_CHECK("heading " << heading << " frame " << f << " " << kPigAngleNames[a] << axes[x]
                                << ": got " << got << ", expected " << expected[f].expected[a][x]);
      }
    }
  CHECK(worst < 1e-9);
  std::printf("-- synthetic skeleton (heading %g, offsets %d): max error %.1e deg\n", heading,
              static_cast<int>(offsets), worst);
}

TEST_CASE("static calibration recovers the offsets of a synthetic static trial",
          "[plugin_gait][synthetic]") {
  const PigModel truth(synthetic_subject(true));
  const PigModel blank(synthetic_subject(false));
  std::vector<PigMarkers> frames;
  for (int f = 0; f < 20; ++f) {
    SyntheticFrame s =
        synthetic_frame(truth, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 950), f);
    // The static foot axis (HEE - TOE) along the corrected foot's Z.
    for (int i = 0; i < 2; ++i) {
      const Side side = i == 0 ? Side::Left : Side::Right;
      PigData d;
      pig_compute_frame(truth, d, s.mk, Eigen::Matrix3d::Identity().eval());
      s.mk[pig_marker(side, PigLegMarker::HEE)] =
          s.mk[pig_marker(side, PigLegMarker::TOE)] + 240 * d.foot[i].R_lab_seg.col(2);
    }
    frames.push_back(s.mk);
  }
  const PigStaticCalibration cal = pig_static_calibration(blank, trial_from_frames(frames));
  CHECK(cal.frames_used[0] == 20);
  CHECK(cal.static_plant_flex[0] == Approx(0.21).margin(1e-12));
  CHECK(cal.static_plant_flex[1] == Approx(0.17).margin(1e-12));
  CHECK(cal.static_rot_off[0] == Approx(-0.06).margin(1e-12));
  CHECK(cal.static_rot_off[1] == Approx(0.045).margin(1e-12));
}

// ---- missing and degenerate input ----------------------------------------------------------

namespace {
struct Finite {
  bool angle[kPigAngleCount];
  bool centre[kPigCentreCount];
};
Finite finite_outputs(const PigModel& model, const PigMarkers& mk) {
  PigData d;
  pig_compute_frame(model, d, mk, Eigen::Matrix3d::Identity().eval());
  Finite f{};
  for (int a = 0; a < kPigAngleCount; ++a) {
    f.angle[a] = d.angles_deg[a].allFinite();
    if (!f.angle[a]) CHECK(d.angles_deg[a].array().isNaN().all());
  }
  for (int c = 0; c < kPigCentreCount; ++c) {
    f.centre[c] = d.centres[c].allFinite();
    if (!f.centre[c]) CHECK(d.centres[c].array().isNaN().all());
  }
  return f;
}
}  // namespace

TEST_CASE("a NaN marker makes NaN only the outputs that depend on it", "[plugin_gait]") {
  const PigModel model(synthetic_subject(true));
  const PigMarkers good =
      synthetic_frame(model, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 950), 3).mk;
  {
    const Finite f = finite_outputs(model, good);
    for (bool b : f.angle) CHECK(b);
    for (bool b : f.centre) CHECK(b);
  }
  SECTION("LTOE: left ankle, foot progression and absolute ankle") {
    PigMarkers mk = good;
    mk[kLTOE].x() = kNaN;
    const Finite f = finite_outputs(model, mk);
    for (int a = 0; a < kPigAngleCount; ++a)
      CHECK(f.angle[a] ==
            (a != kLAnkleAngles && a != kLFootProgressAngles && a != kLAbsAnkleAngle));
    for (bool b : f.centre) CHECK(b);
  }
  SECTION("RTIB: right AJC, knee, ankle, foot progression and absolute ankle") {
    PigMarkers mk = good;
    mk[kRTIB].z() = kNaN;
    const Finite f = finite_outputs(model, mk);
    for (int a = 0; a < kPigAngleCount; ++a)
      CHECK(f.angle[a] == (a != kRKneeAngles && a != kRAnkleAngles && a != kRFootProgressAngles &&
                           a != kRAbsAnkleAngle));
    for (int c = 0; c < kPigCentreCount; ++c) CHECK(f.centre[c] == (c != kRAJC));
  }
  SECTION("LTHI: the left leg below the hip") {
    PigMarkers mk = good;
    mk[kLTHI].setConstant(kNaN);
    const Finite f = finite_outputs(model, mk);
    for (int a = 0; a < kPigAngleCount; ++a)
      CHECK(f.angle[a] == (a % 2 == 1 || a == kLPelvisAngles));
    for (int c = 0; c < kPigCentreCount; ++c) CHECK(f.centre[c] == (c % 2 == 1 || c == kLHJC));
  }
  SECTION("LHEE is not used by dynamic trials") {
    PigMarkers mk = good;
    mk[kLHEE].setConstant(kNaN);
    const Finite f = finite_outputs(model, mk);
    for (bool b : f.angle) CHECK(b);
  }
  SECTION("RPSI without SACR: the pelvis and everything") {
    PigMarkers mk = good;
    mk[kRPSI].setConstant(kNaN);
    const Finite f = finite_outputs(model, mk);
    for (bool b : f.angle) CHECK_FALSE(b);
    for (bool b : f.centre) CHECK_FALSE(b);
  }
  SECTION("RPSI with SACR: SACR takes over") {
    PigMarkers mk = good;
    mk[kSACR] = (good[kLPSI] + good[kRPSI]) / 2;
    mk[kRPSI].setConstant(kNaN);
    PigData a, b;
    pig_compute_frame(model, a, mk, Eigen::Matrix3d::Identity().eval());
    pig_compute_frame(model, b, good, Eigen::Matrix3d::Identity().eval());
    for (int i = 0; i < kPigAngleCount; ++i)
      CHECK((a.angles_deg[i] - b.angles_deg[i]).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("degenerate geometry gives NaN, never a wrong frame", "[plugin_gait]") {
  const PigModel model(synthetic_subject(false));
  const PigMarkers good =
      synthetic_frame(model, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 950), 5).mk;
  SECTION("LTHI on the line LKNE-LHJC: the left leg below the hip") {
    PigData d;
    pig_compute_frame(model, d, good, Eigen::Matrix3d::Identity().eval());
    PigMarkers mk = good;
    mk[kLTHI] = good[kLKNE] + 0.5 * (d.centres[kLHJC] - good[kLKNE]);
    const Finite f = finite_outputs(model, mk);
    for (int a = 0; a < kPigAngleCount; ++a)
      CHECK(f.angle[a] == (a % 2 == 1 || a == kLPelvisAngles));
    for (int c = 0; c < kPigCentreCount; ++c) CHECK(f.centre[c] == (c % 2 == 1 || c == kLHJC));
  }
  SECTION("coincident ASIS markers: a NaN frame") {
    PigMarkers mk = good;
    mk[kRASI] = mk[kLASI];
    const Finite f = finite_outputs(model, mk);
    for (bool b : f.angle) CHECK_FALSE(b);
    for (bool b : f.centre) CHECK_FALSE(b);
  }
  SECTION("sacrum on the ASIS line: a NaN frame") {
    PigMarkers mk = good;
    mk[kLPSI] = good[kLASI] + 0.5 * (good[kLASI] - good[kRASI]);
    mk[kRPSI] = good[kLASI] + 0.3 * (good[kLASI] - good[kRASI]);
    const Finite f = finite_outputs(model, mk);
    for (bool b : f.angle) CHECK_FALSE(b);
  }
  SECTION("a knee offset longer than the thigh: NaN below the hip") {
    PigMarkers mk = good;
    PigData d;
    pig_compute_frame(model, d, good, Eigen::Matrix3d::Identity().eval());
    mk[kRKNE] = d.centres[kRHJC] + Eigen::Vector3d(30, 0, -20);  // |HJC - KNE| < 76.5 mm offset
    mk[kRTHI] = mk[kRKNE] + Eigen::Vector3d(0, 0, 40) + Eigen::Vector3d(0, -10, 0);
    const Finite f = finite_outputs(model, mk);
    CHECK_FALSE(f.centre[kRKJC]);
    CHECK_FALSE(f.angle[kRHipAngles]);
    CHECK(f.angle[kLHipAngles]);
  }
}

// ---- model validation ----------------------------------------------------------------------

TEST_CASE("a missing or invalid measurement throws an error naming it", "[plugin_gait]") {
  const SubjectMeasurements vsk = test_vsk();
  for (const char* name : {"LeftLegLength", "RightLegLength", "InterAsisDistance", "LeftKneeWidth",
                           "RightKneeWidth", "LeftAnkleWidth", "RightAnkleWidth"}) {
    SubjectMeasurements m = vsk;
    m.erase(name);
    CHECK_THROWS_AS(PigModel(m), InvalidArgument);
    CHECK_THROWS_WITH(PigModel(m), Catch::Contains(name));
    m.set(name, -3);
    CHECK_THROWS_WITH(PigModel(m), Catch::Contains(name) && Catch::Contains("positive"));
    // beyond any body (1e308 gave joint centres at 3e305 mm and NaN angles, silently)
    for (const double absurd : {1e308, 10001.0}) {
      m.set(name, absurd);
      CHECK_THROWS_WITH(PigModel(m), Catch::Contains(name) && Catch::Contains("10000 mm"));
    }
  }
  for (const char* name : {"MarkerDiameter", "LeftAsisTrocanterDistance", "LeftShoulderOffset",
                           "RightHandThickness"}) {
    SubjectMeasurements m = vsk;
    m.set(name, 1e308);
    CHECK_THROWS_WITH(PigModel(m), Catch::Contains(name) && Catch::Contains("10000 mm"));
    m.set(name, -1);
    CHECK_THROWS_WITH(PigModel(m), Catch::Contains(name));
  }
  for (const char* name : {"LeftStaticPlantFlex", "RightStaticRotOff", "HeadOffset"}) {
    SubjectMeasurements m = vsk;
    m.set(name, 1e308);
    CHECK_THROWS_WITH(PigModel(m), Catch::Contains(name) && Catch::Contains("pi rad"));
    m.set(name, -3.0);  // within half a turn: taken
    CHECK_NOTHROW(PigModel(m));
  }
  SubjectMeasurements torsion = vsk;
  torsion.set("LeftTibialTorsion", 400);
  CHECK_THROWS_WITH(PigModel(torsion), Catch::Contains("180 deg"));
}

TEST_CASE("optional measurements take Plug-in-Gait's defaults and are recorded", "[plugin_gait]") {
  const SubjectMeasurements vsk = test_vsk();
  const PigModel given(vsk);
  // Test.vsk leaves TibialTorsion without a value and has no MarkerDiameter.
  CHECK(given.was_defaulted("LeftTibialTorsion"));
  CHECK(given.was_defaulted("MarkerDiameter"));
  CHECK_FALSE(given.was_defaulted("LeftAsisTrocanterDistance"));
  CHECK_FALSE(given.was_defaulted("LeftStaticPlantFlex"));
  SubjectMeasurements m = vsk;
  m.erase("LeftAsisTrocanterDistance");
  m.set("RightAsisTrocanterDistance", 0);
  m.erase("LeftStaticPlantFlex");
  const PigModel model(m);
  CHECK(model.was_defaulted("LeftAsisTrocanterDistance"));
  CHECK(model.was_defaulted("RightAsisTrocanterDistance"));
  CHECK(model.was_defaulted("LeftStaticPlantFlex"));
  CHECK(model.side(Side::Left).asis_trochanter_distance == Approx(0.1288 * 877 - 48.56));
  CHECK(model.side(Side::Right).asis_trochanter_distance == Approx(0.1288 * 866 - 48.56));
  CHECK(model.side(Side::Left).static_plant_flex == 0.0);
  m.set("MarkerDiameter", 16);
  CHECK(PigModel(m).marker_radius() == 8.0);
  CHECK(PigModel(m).side(Side::Left).knee_offset == 80.0);
}

TEST_CASE("unverified offsets are rejected unless asked for", "[plugin_gait]") {
  SubjectMeasurements m = test_vsk();
  m.set("RightShankRotation", 5);
  CHECK_THROWS_WITH(PigModel(m), Catch::Contains("RightShankRotation"));
  m = test_vsk();
  m.set("LeftThighRotation", -2);
  CHECK_THROWS_WITH(PigModel(m), Catch::Contains("LeftThighRotation"));
  m = test_vsk();
  m.set("LeftTibialTorsion", 10);
  CHECK_THROWS_WITH(PigModel(m), Catch::Contains("LeftTibialTorsion"));
  PigOptions o;
  o.unverified_tibial_torsion = true;
  const PigModel model(m, o);
  CHECK(model.side(Side::Left).tibial_torsion == Approx(10 * kPi / 180));
  // Knee angles use the tibia rotated by -tau about its Z; ankle angles are unchanged.
  const PigModel plain(synthetic_subject(false));
  SubjectMeasurements tm = synthetic_subject(false);
  tm.set("LeftTibialTorsion", 10);
  const PigModel twisted(tm, o);
  const PigMarkers mk =
      synthetic_frame(plain, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 950), 2).mk;
  PigData a, b;
  pig_compute_frame(plain, a, mk, Eigen::Matrix3d::Identity().eval());
  pig_compute_frame(twisted, b, mk, Eigen::Matrix3d::Identity().eval());
  CHECK((b.tibia_untorsioned[0].R_lab_seg - a.tibia[0].R_lab_seg * rz(-10)).norm() < 1e-12);
  CHECK((b.angles_deg[kLAnkleAngles] - a.angles_deg[kLAnkleAngles]).norm() < 1e-12);
  CHECK((b.angles_deg[kRKneeAngles] - a.angles_deg[kRKneeAngles]).norm() < 1e-12);
  CHECK((b.angles_deg[kLKneeAngles] - a.angles_deg[kLKneeAngles]).norm() > 1);
}

// ---- progression frame ---------------------------------------------------------------------

TEST_CASE("progression frame snaps to the dominant lab axis", "[plugin_gait]") {
  CHECK(pig_progression_frame(Eigen::Vector3d(-1338.5, 41.1, -957.4)).isApprox(rz(180), 1e-15));
  CHECK(pig_progression_frame(Eigen::Vector3d(192.6, 1.7, -116.4)).isApprox(rz(0), 1e-15));
  CHECK(pig_progression_frame(Eigen::Vector3d(3, 5, 0)).isApprox(rz(90), 1e-15));
  CHECK(pig_progression_frame(Eigen::Vector3d(3, -5, 100)).isApprox(rz(-90), 1e-15));
  CHECK(pig_progression_frame(Eigen::Vector3d(4, -4, 0)).isApprox(rz(0), 1e-15));  // tie: X
  CHECK(pig_progression_frame(Eigen::Vector3d(0, 0, 7)).hasNaN());
  // A Y-up lab: the horizontal axes are X and Z. (3, 100, -5): |z| wins, X_p = -Z, Z_p = +Y,
  // Y_p = Z_p x X_p = (0, 1, 0) x (0, 0, -1) = (-1, 0, 0).
  Eigen::Matrix3d yup;
  yup << 0, -1, 0, 0, 0, 1, -1, 0, 0;
  CHECK(pig_progression_frame(Eigen::Vector3d(3, 100, -5), LabAxis{1, 1}) == yup);
  CHECK(pig_progression_frame(Eigen::Vector3d(0, 9, 0), LabAxis{1, 1}).hasNaN());
  // An X-up lab: Y and Z; a tie goes to the lower-numbered axis, Y.
  CHECK(pig_progression_frame(Eigen::Vector3d(50, -2, 2), LabAxis{0, 1}).col(0) ==
        Eigen::Vector3d(0, -1, 0));
}

TEST_CASE("a standing trial takes its progression from the pelvis facing", "[plugin_gait]") {
  const PigModel model(synthetic_subject(false));
  std::vector<PigMarkers> frames;
  for (int f = 0; f < 40; ++f)
    frames.push_back(synthetic_frame(model, rz(90), Eigen::Vector3d(0, 2.0 * f, 950), 1).mk);
  frames[20][kLASI].setConstant(kNaN);  // the middle block skips invalid frames
  const Trial t = trial_from_frames(frames);
  // The synthetic poses sweep pelvic tilt and obliquity far beyond walking (up to 90 and 40
  // deg), past the vertical check's physiological 45 deg: this test states the lab's Z and
  // turns the pelvis check off.
  LabVerticalOptions z_up;
  z_up.stated = LabAxis{};
  z_up.max_pelvis_angle_deg = 180;
  const PigProgression p = pig_progression(t, pig_find_markers(t), 800.0, z_up);
  CHECK_FALSE(p.from_displacement);
  CHECK(p.R_lab_progression.isApprox(rz(90), 1e-15));
}

// ---- joint_centres.hpp ---------------------------------------------------------------------

TEST_CASE("Davis hip regression, hand-worked", "[joint_centres]") {
  // C = 0.115 * 800 - 15.3 = 76.7; AT + r = 60 + 7 = 67.
  const Eigen::Vector3d L = davis_hip_centre(800.0, 240.0, 60.0, 7.0, Side::Left);
  const double C = 76.7;
  CHECK(L.x() == Approx(-67 * std::cos(0.314) + C * std::cos(0.5) * std::sin(0.314)));
  CHECK(L.y() == Approx(120 - C * std::sin(0.5)));
  CHECK(L.z() == Approx(-67 * std::sin(0.314) - C * std::cos(0.5) * std::cos(0.314)));
  const Eigen::Vector3d R = davis_hip_centre(800.0, 240.0, 60.0, 7.0, Side::Right);
  CHECK(R.y() == -L.y());
  CHECK(pig_asis_trochanter_distance(877.0) == Approx(64.3976).epsilon(1e-12));
}

TEST_CASE("Harrington hip regressions, hand-worked", "[joint_centres]") {
  const Eigen::Vector3d s = harrington_hip_centre(250.0, 150.0, Side::Right);
  CHECK(s.x() == Approx(-0.24 * 150 - 9.9));
  CHECK(s.y() == Approx(-(0.33 * 250 + 7.3)));
  CHECK(s.z() == Approx(-0.30 * 250 - 10.9));
  const Eigen::Vector3d t =
      harrington_hip_centre(250.0, 150.0, Side::Left, HarringtonVariant::TwoVariable, 850.0);
  CHECK(t.x() == Approx(-45.9));
  CHECK(t.y() == Approx(0.28 * 150 + 0.16 * 250 + 7.9));
  CHECK(t.z() == Approx(-0.16 * 250 - 0.04 * 850 - 7.1));
}

TEST_CASE("chord function: the three defining conditions", "[joint_centres]") {
  const Eigen::Vector3d H(10, 20, 900), K(60, 40, 480), W(90, 10, 700);
  const double delta = 75;
  const Eigen::Vector3d J = chord_joint_centre(W, H, K, delta);
  CHECK((J - K).norm() == Approx(delta).epsilon(1e-14));
  CHECK(std::abs((J - K).dot(J - H)) < 1e-9);
  const Eigen::Vector3d n = (W - K).cross(H - K);
  CHECK(std::abs(n.normalized().dot(J - K)) < 1e-12);
  // Opposite side of the line K-H from W.
  CHECK(n.dot((H - K).cross(J - K)) * n.dot((H - K).cross(W - K)) < 0);
  CHECK(chord_joint_centre(W, H, K, 500.0).hasNaN());  // offset >= |H - K|
  CHECK(chord_joint_centre(Eigen::Vector3d(K + 0.5 * (H - K)), H, K, delta).hasNaN());  // collinear
  CHECK(chord_joint_centre(W, Eigen::Vector3d(kNaN, 0, 0), K, delta).hasNaN());
}

TEST_CASE("sacrum from the PSIS midpoint", "[joint_centres]") {
  CHECK(sacrum_from_psis(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(3, 6, 9)) ==
        Eigen::Vector3d(2, 4, 6));
}

TEST_CASE("included angle between two link vectors", "[joint_centres]") {
  const Eigen::Vector3d x(3, 0, 0), y(0, 2, 0);
  CHECK(included_angle(x, y) == Approx(kPi / 2).epsilon(1e-15));
  CHECK(included_angle(x, x) == 0.0);
  CHECK(included_angle(x, Eigen::Vector3d(-1, 0, 0)) == Approx(kPi).epsilon(1e-15));
  CHECK(included_angle(x, Eigen::Vector3d(1, 1, 0)) == Approx(kPi / 4).epsilon(1e-15));
  // Tiny angles keep their digits (acos would give 0 or 1.5e-8 here).
  const double t = 1e-9;
  CHECK(included_angle(x, Eigen::Vector3d(std::cos(t), std::sin(t), 0)) ==
        Approx(t).epsilon(1e-12));
  // Independent of the vectors' lengths and order; in [0, pi].
  const Eigen::Vector3d a(0.3, -1.2, 2.0), b(-4.0, 0.5, 0.1);
  CHECK(included_angle(a, b) == Approx(included_angle(b, 7.0 * a)).epsilon(1e-15));
  CHECK(included_angle(a, b) ==
        Approx(std::acos(a.normalized().dot(b.normalized()))).epsilon(1e-12));
  CHECK(std::isnan(included_angle(x, Eigen::Vector3d::Zero().eval())));
  CHECK(std::isnan(included_angle(x, Eigen::Vector3d(kNaN, 0, 0))));
}
