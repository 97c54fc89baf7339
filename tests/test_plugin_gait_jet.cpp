// The Plug-in-Gait chain (include/gaitkin/pig/lower_body.hpp, joint_centres.hpp) with ceres::Jet:
// values equal the double path and the derivatives of every angle and joint centre with
// respect to marker coordinates match central finite differences of the double path.
#include <ceres/jet.h>
#include <catch2/catch.hpp>

#include <cmath>

#include "gaitkin/pig/lower_body.hpp"

using namespace gaitkin;
using Jet3 = ceres::Jet<double, 3>;

namespace {

// Vicon's Movement_trial, frame 695 (docs/plugin_gait_method.md section 13.1).
PigMarkers first_frame() {
  const double v[kPigMarkerCount][3] = {{1036.8085, 56.7173, 1696.6792},
                                        {999.6376, 368.4060, 1709.0587},
                                        {1225.5255, 165.9194, 1800.5931},
                                        {1214.2336, 273.6211, 1791.2078},
                                        {NAN, NAN, NAN},
                                        {1001.7397, 16.4251, 1436.4742},
                                        {969.3274, 58.2428, 1226.3877},
                                        {986.3054, 46.1591, 1115.7419},
                                        {1094.1403, 120.3212, 865.8006},
                                        {1158.9613, 179.0259, 815.1849},
                                        {915.4450, 158.7743, 814.4420},
                                        {932.0433, 434.4580, 1504.0603},
                                        {869.1982, 420.1890, 1288.6979},
                                        {967.2011, 429.6885, 1252.7041},
                                        {1190.8311, 360.9768, 1138.0536},
                                        {1271.3820, 287.2699, 1146.5555},
                                        {1105.3331, 337.8158, 975.2942}};
  PigMarkers mk;
  for (int m = 0; m < kPigMarkerCount; ++m) mk[m] = Eigen::Vector3d(v[m][0], v[m][1], v[m][2]);
  return mk;
}

SubjectMeasurements subject() {
  SubjectMeasurements m;  // Test.vsk's values
  m.set("LeftLegLength", 877);
  m.set("RightLegLength", 866);
  m.set("InterAsisDistance", 306);
  m.set("LeftKneeWidth", 144);
  m.set("RightKneeWidth", 139);
  m.set("LeftAnkleWidth", 85);
  m.set("RightAnkleWidth", 89);
  m.set("LeftStaticPlantFlex", 0.25269871950149536);
  m.set("RightStaticPlantFlex", 0.23960816860198975);
  m.set("LeftStaticRotOff", -0.056018531322479248);
  m.set("RightStaticRotOff", -0.05020267516374588);
  return m;
}

}  // namespace

TEST_CASE(
    "Plug-in-Gait with Jet: values equal the double path, derivatives match central "
    "differences",
    "[plugin_gait][jet]") {
  const PigModel model(subject());
  const PigMarkers mk = first_frame();
  Eigen::Matrix3d R_prog = Eigen::Matrix3d::Identity();
  R_prog(0, 0) = R_prog(1, 1) = -1;
  // Seed three coordinates at a time: every marker's x, y, z in turn.
  const int marker = GENERATE(range(0, static_cast<int>(kPigMarkerCount)));
  if (marker == kSACR) return;  // absent: the PSIS midpoint is used
  CAPTURE(kPigMarkerNames[marker]);
  PigMarkersT<Jet3> mj;
  for (int m = 0; m < kPigMarkerCount; ++m)
    for (int x = 0; x < 3; ++x) mj[m][x] = Jet3(mk[m][x]);
  for (int x = 0; x < 3; ++x) mj[marker][x].v[x] = 1.0;
  PigDataT<Jet3> dj;
  pig_compute_frame(model, dj, mj, R_prog.cast<Jet3>().eval());
  PigData d0;
  pig_compute_frame(model, d0, mk, R_prog);
  const double h = 1e-4;  // mm
  for (int x = 0; x < 3; ++x) {
    PigMarkers plus = mk, minus = mk;
    plus[marker][x] += h;
    minus[marker][x] -= h;
    PigData dp, dm;
    pig_compute_frame(model, dp, plus, R_prog);
    pig_compute_frame(model, dm, minus, R_prog);
    for (int a = 0; a < kPigAngleCount; ++a)
      for (int c = 0; c < 3; ++c) {
        CAPTURE(kPigAngleNames[a], c, x);
        CHECK(dj.angles_deg[a][c].a == Approx(d0.angles_deg[a][c]).margin(1e-12));
        const double fd = (dp.angles_deg[a][c] - dm.angles_deg[a][c]) / (2 * h);
        CHECK(std::isfinite(dj.angles_deg[a][c].v[x]));
        CHECK(dj.angles_deg[a][c].v[x] == Approx(fd).margin(1e-6));
      }
    for (int j = 0; j < kPigCentreCount; ++j)
      for (int c = 0; c < 3; ++c) {
        CAPTURE(kPigCentreNames[j], c, x);
        CHECK(dj.centres[j][c].a == Approx(d0.centres[j][c]).margin(1e-9));
        const double fd = (dp.centres[j][c] - dm.centres[j][c]) / (2 * h);
        CHECK(dj.centres[j][c].v[x] == Approx(fd).margin(1e-6));
      }
  }
}

TEST_CASE("joint-centre functions with Jet", "[joint_centres][jet]") {
  const Eigen::Matrix<Jet3, 3, 1> a(Jet3(3.0, 0), Jet3(0.0, 1), Jet3(0.0, 2));
  const Eigen::Matrix<Jet3, 3, 1> b(Jet3(1.0), Jet3(1.0), Jet3(0.0));
  // Derivatives against central differences of the double path.
  const Jet3 t = included_angle(a, b);
  const auto f = [&](double ax, double ay, double az) {
    return included_angle(Eigen::Vector3d(ax, ay, az), Eigen::Vector3d(1, 1, 0));
  };
  const double h = 1e-6;
  CHECK(t.a == Approx(std::atan2(1.0, 1.0)));
  CHECK(t.v[0] == Approx((f(3 + h, 0, 0) - f(3 - h, 0, 0)) / (2 * h)).margin(1e-8));
  CHECK(t.v[1] == Approx((f(3, h, 0) - f(3, -h, 0)) / (2 * h)).margin(1e-8));
  CHECK(t.v[2] == Approx((f(3, 0, h) - f(3, 0, -h)) / (2 * h)).margin(1e-8));
  const Eigen::Matrix<Jet3, 3, 1> hip =
      davis_hip_centre(Jet3(871.5, 0), Jet3(306.0, 1), Jet3(64.3976, 2), Jet3(7.0), Side::Left);
  CHECK(hip[1].v[1] == Approx(0.5));  // Y = IAD/2 - C sin(theta)
  CHECK(hip[1].v[0] == Approx(-0.115 * std::sin(0.5)));
  CHECK(hip[0].v[2] == Approx(-std::cos(0.314)));
}
