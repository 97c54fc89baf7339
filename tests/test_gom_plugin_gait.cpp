// gom/plugin_gait_model.hpp: the Plug-in-Gait-calibrated gom model on the shared Vicon capture
// (tests/data/vicon-pig). The referee for the angle mapping is Vicon's own output stored in
// Movement_trial.c3d; the global optimisation itself has no target against Plug-in-Gait
// (docs/gom.md reports the RMSEs this test prints) and is checked by its own properties: the
// joint constraints hold, it is an optimum that the Ceres path confirms, and it reproduces a
// trial generated from the calibrated model.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "gaitkin/gom/batch.hpp"
#include "gaitkin/gom/plugin_gait_model.hpp"
#include "gaitkin/gom/residuals.hpp"  // Method::Ceres
#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/io/vsk.hpp"

// Ceres includes glog, whose CHECK() aborts; Catch's CHECK() must win in this file.
#undef CHECK
#include <catch2/catch.hpp>

using namespace gaitkin;
using namespace gaitkin::gom;

namespace {

const std::string kDir = std::string(GAITKIN_TEST_DATA_DIR) + "/vicon-pig/";

double wrap180(double d) {
  while (d > 180) d -= 360;
  while (d <= -180) d += 360;
  return d;
}

// Vicon's value of output column `name` ("LHipAngles_X") in frame f, from the trial's points.
double vicon_value(const Trial& trial, const std::string& name, std::size_t f) {
  const std::string point = name.substr(0, name.size() - 2);
  const int axis = name.back() - 'X';
  return trial.point(f, trial.index_of(point))[axis];
}

// Max and RMS over frames of |table - Vicon| per angle column; NaN cells count as failures.
struct ColumnError {
  std::string name;
  double max = 0, rms = 0;
  std::size_t nan = 0;
};
std::vector<ColumnError> angle_errors(const Table& t, const Trial& trial) {
  std::vector<ColumnError> out;
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    if (t.names[c].find("Angles_") == std::string::npos) continue;
    ColumnError e{t.names[c]};
    double sq = 0;
    for (std::size_t f = 0; f < t.row_count(); ++f) {
      const double d = wrap180(t.columns[c][f] - vicon_value(trial, t.names[c], f));
      if (!std::isfinite(d)) {
        ++e.nan;
        continue;
      }
      e.max = std::max(e.max, std::abs(d));
      sq += d * d;
    }
    e.rms = std::sqrt(sq / static_cast<double>(t.row_count()));
    out.push_back(e);
  }
  return out;
}

struct Fixture {
  Trial movement = io::read_c3d(kDir + "Movement_trial.c3d");
  Trial stat = io::read_c3d(kDir + "Static_trial.c3d");
  PigModel pig{io::read_vsk(kDir + "Test.vsk")};  // carries the subject's static offsets
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

}  // namespace

TEST_CASE("calibration places the joints where the Plug-in-Gait regressions put them",
          "[gom][plugin_gait]") {
  const Fixture& fx = fixture();
  const PigGomModel m = pig_gom_calibrate(fx.pig, fx.stat);
  REQUIRE(m.model.segment_count() == 7);
  REQUIRE(m.model.marker_count() == 16);
  // Free pelvis, ball hips and knees, universal ankles (the default).
  REQUIRE(m.model.dof_count() == 6 + 2 * (3 + 3 + 2));
  CHECK(m.static_frames_used > 0);
  CHECK(m.static_frames_used <= fx.stat.frame_count());
  for (Side side : {Side::Left, Side::Right}) {
    const int b = side == Side::Left ? kPgLThigh : kPgRThigh;
    // The hip is the Davis regression in the pelvis frame, exactly.
    CHECK((m.model.segment(b).offset_mm - fx.pig.side(side).hjc_pelvis).norm() < 1e-9);
    // The femur's Z axis runs from the KJC to the HJC, the tibia's from the AJC to the KJC:
    // the distal centre lies on the segment's -Z axis.
    for (int s : {b + 1, b + 2}) {
      const Eigen::Vector3d o = m.model.segment(s).offset_mm;
      INFO("segment " << m.model.segment(s).name << " offset " << o.transpose());
      CHECK(std::hypot(o.x(), o.y()) < 1e-6);
      CHECK(o.z() < -300.0);  // a thigh or shank of this adult subject is 350-450 mm
      CHECK(o.z() > -500.0);
    }
    CHECK(m.R_gom_pig[b + 1].isApprox(Eigen::Matrix3d::Identity()));  // ball knee
    // The foot is Plug-in-Gait's uncorrected foot, whose Z axis runs from the TOE to the AJC.
    CHECK(m.R_gom_pig[b + 2].isApprox(fx.pig.side(side).R_foot_correction));
    const Eigen::Vector3d toe =
        m.model.markers()[m.model.find_marker(side == Side::Left ? "LTOE" : "RTOE")].p_seg_mm;
    CHECK(std::hypot(toe.x(), toe.y()) < 1e-6);
  }
  // A static trial: every marker sat still in its segment, within the 1.3 mm this one shows
  // (soft tissue under a standing subject's sway).
  for (std::size_t k = 0; k < m.marker_spread_mm.size(); ++k) {
    INFO(m.model.markers()[k].name);
    CHECK(m.marker_spread_mm[k] < 3.0);
  }
}

TEST_CASE("solved poses give Plug-in-Gait's angles through Vicon's conventions",
          "[gom][plugin_gait][vicon]") {
  // Poses taken from Plug-in-Gait's frames, sent through pig_gom_table(), must give Vicon's own
  // angles: this tests the pose-to-angle mapping (axes, R_gom_pig, signs, torsion, progression)
  // against Vicon Nexus, independently of the solver.
  const Fixture& fx = fixture();
  for (JointType knee : {JointType::Ball, JointType::Hinge}) {
    PigGomOptions opt;
    opt.knee = knee;
    opt.ankle = JointType::Ball;
    opt.heel = knee == JointType::Ball;
    const PigGomModel m = pig_gom_calibrate(fx.pig, fx.stat, opt);
    const Trial& trial = fx.movement;
    TrialResult r;
    r.frame_count = trial.frame_count();
    r.segment_count = 7;
    r.poses.resize(r.frame_count * 7);
    const PigMarkerIndex ix = pig_find_markers(trial);
    PigMarkers mk;
    PigData d;
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    for (std::size_t f = 0; f < r.frame_count; ++f) {
      pig_read_markers(trial, ix, f, mk);
      pig_compute_frame(m.pig, d, mk, I);
      pig_gom_poses_from_pig(m, d, r.poses.data() + 7 * f);
    }
    const Table t = pig_gom_table(m, r, trial, pig_progression(trial, ix).R_lab_progression);
    for (const ColumnError& e : angle_errors(t, trial)) {
      INFO(e.name << " (knee " << to_string(knee) << ")");
      CHECK(e.nan == 0);
      CHECK(e.max < 1e-4);
    }
    // The joint centres are the segment origins: equal to pig_run_trial()'s.
    const PigTrialResult pr = pig_run_trial(m.pig, trial);
    for (const char* c : {"LHJC_X", "RKJC_Y", "LAJC_Z", "RAJC_X"})
      for (std::size_t f = 0; f < trial.frame_count(); f += 17)
        CHECK(std::abs(t.column(c)[f] - pr.table.column(c)[f]) < 1e-9);
  }
}

TEST_CASE("global optimisation on Movement_trial: constrained, optimal, close to Plug-in-Gait",
          "[gom][plugin_gait][vicon]") {
  const Fixture& fx = fixture();
  const PigGomModel m = pig_gom_calibrate(fx.pig, fx.stat);
  const Trial& trial = fx.movement;
  const std::vector<double> q0 = pig_gom_initial_q(m, trial);
  BatchOptions opt;
  const TrialResult r = solve_trial(m.model, trial, opt, q0);
  REQUIRE(r.frame_count == trial.frame_count());
  for (std::size_t f = 0; f < r.frame_count; ++f) {
    INFO("frame " << f);
    REQUIRE(r.frames[f].status == SolveStatus::Converged);
    // The per-marker residuals are the frame's RMS when squared and averaged.
    double sq = 0;
    for (std::size_t k = 0; k < r.marker_count; ++k) sq += std::pow(r.marker_residual(f, k), 2);
    CHECK(std::sqrt(sq / static_cast<double>(r.marker_count)) ==
          Approx(r.frames[f].rms_mm).epsilon(1e-9));
    // Joint constraints: each child's origin is its joint centre as the parent places it.
    for (std::size_t s = 1; s < 7; ++s) {
      const Segment& seg = m.model.segment(s);
      const Eigen::Vector3d from_parent =
          r.pose(f, static_cast<std::size_t>(seg.parent)).to_lab(seg.offset_mm);
      REQUIRE((from_parent - r.pose(f, s).p_lab_origin).norm() < 1e-9);
    }
  }
  // A second solution path: Ceres from the same cold starts, tight tolerances on both.
  BatchOptions tight;
  tight.solver.function_tolerance = 1e-14;
  tight.solver.parameter_tolerance = 1e-12;
  tight.solver.gradient_tolerance = 1e-12;
  tight.solver.max_iterations = 200;
  const std::size_t frames = 60;
  const std::vector<double> all = trial_markers(m.model, trial);
  const std::vector<double> markers(
      all.begin(), all.begin() + static_cast<long>(frames * 3 * m.model.marker_count()));
  const std::vector<double> q0_head(q0.begin(),
                                    q0.begin() + static_cast<long>(frames) * m.model.dof_count());
  const TrialResult a = solve_frames(m.model, markers, tight, q0_head);
  tight.method = Method::Ceres;
  const TrialResult c = solve_frames(m.model, markers, tight, q0_head);
  double worst = 0;
  for (std::size_t k = 0; k < frames * a.dof_count; ++k)
    worst = std::max(worst, std::abs(a.q[k] - c.q[k]) *
                                (m.model.is_translation(static_cast<int>(k % a.dof_count))
                                     ? 1.0
                                     : 180.0 / 3.14159265358979323846));
  INFO("largest analytic - Ceres difference " << worst);
  CHECK(worst < 1e-5);  // deg and mm

  // The optimum is no worse than the Plug-in-Gait pose projected onto the chain (the cold
  // start), frame by frame.
  std::vector<double> predicted(48);
  for (std::size_t f = 0; f < frames; ++f) {
    marker_positions(m.model, q0.data() + f * a.dof_count, predicted.data());
    double start_cost = 0;
    for (std::size_t k = 0; k < 48; ++k) {
      const double e = predicted[k] - markers[f * 48 + k];
      start_cost += 0.5 * e * e;
    }
    CHECK(a.frames[f].cost <= start_cost);
  }

  // Close to Plug-in-Gait: no target (docs/gom.md reports these figures and why the knee and
  // hip rotation differ by 10-25 deg on this stair descent). Sanity bounds only, against gross
  // errors such as a flipped sign (the mapping itself is tested above): the pelvis and hip
  // flexion within 5 deg RMS, everything within 30.
  const Table t =
      pig_gom_table(m, r, trial, pig_progression(trial, pig_find_markers(trial)).R_lab_progression);
  std::printf(
      "-- GOM (ball knees, universal ankles) against Vicon's Plug-in-Gait on Movement_trial: RMSE "
      "/ max deg\n");
  for (const ColumnError& e : angle_errors(t, trial)) {
    std::printf("   %-24s %6.2f %6.2f\n", e.name.c_str(), e.rms, e.max);
    INFO(e.name);
    CHECK(e.nan == 0);
    const bool tight_bound = e.name.find("Pelvis") != std::string::npos ||
                             e.name.find("HipAngles_X") != std::string::npos;
    CHECK(e.rms < (tight_bound ? 5.0 : 30.0));
  }
}

TEST_CASE("the segment baseline on the Plug-in-Gait model", "[gom][plugin_gait]") {
  const Fixture& fx = fixture();
  const PigGomModel m = pig_gom_calibrate(fx.pig, fx.stat);
  BatchOptions opt;
  opt.method = Method::Segment;
  opt.threads = 2;
  std::vector<std::size_t> reported;  // the progress callback is never called concurrently
  opt.progress = [&](std::size_t done, std::size_t total) {
    CHECK(total == fx.movement.frame_count());
    reported.push_back(done);
  };
  const TrialResult r = solve_trial(m.model, fx.movement, opt);
  REQUIRE(reported.size() == 4);  // 323 frames in chunks of 100
  for (std::size_t i = 1; i < reported.size(); ++i) CHECK(reported[i] > reported[i - 1]);
  CHECK(reported.back() == fx.movement.frame_count());
  const Table t =
      pig_gom_table(m, r, fx.movement,
                    pig_progression(fx.movement, pig_find_markers(fx.movement)).R_lab_progression);
  std::printf("-- per-segment baseline against Vicon's Plug-in-Gait: RMSE / max deg\n");
  for (const ColumnError& e : angle_errors(t, fx.movement)) {
    std::printf("   %-24s %6.2f %6.2f\n", e.name.c_str(), e.rms, e.max);
    CHECK(e.nan == 0);
  }
  for (std::size_t f = 0; f < r.frame_count; ++f) {
    REQUIRE(r.frames[f].status == SolveStatus::Converged);
    CHECK(r.frames[f].iterations == 0);
    CHECK(std::isfinite(r.frames[f].rms_mm));
  }
}

TEST_CASE("a trial generated from the calibrated model is recovered exactly",
          "[gom][plugin_gait]") {
  const Fixture& fx = fixture();
  for (JointType knee : {JointType::Ball, JointType::Hinge}) {
    PigGomOptions o;
    o.knee = knee;
    o.ankle = knee == JointType::Ball ? JointType::Universal : JointType::Ball;
    const PigGomModel m = pig_gom_calibrate(fx.pig, fx.stat, o);
    // The PiG cold starts of 40 movement frames as the truth; markers placed by the model.
    const std::vector<double> truth = pig_gom_initial_q(m, fx.movement);
    const std::size_t n = 40, dofs = static_cast<std::size_t>(m.model.dof_count());
    std::vector<double> markers(n * 48), qtrue(n * dofs);
    for (std::size_t f = 0; f < n; ++f) {
      std::copy(truth.begin() + static_cast<long>((f + 100) * dofs),
                truth.begin() + static_cast<long>((f + 101) * dofs),
                qtrue.begin() + static_cast<long>(f * dofs));
      marker_positions(m.model, qtrue.data() + f * dofs, markers.data() + f * 48);
    }
    BatchOptions tight;
    tight.solver.function_tolerance = 1e-16;
    tight.solver.parameter_tolerance = 1e-14;
    tight.solver.gradient_tolerance = 1e-14;
    tight.solver.max_iterations = 200;
    const TrialResult r = solve_frames(m.model, markers, tight);  // baseline cold start
    for (std::size_t k = 0; k < n * dofs; ++k) {
      INFO("knee " << to_string(knee) << " coordinate " << r.coordinate_names[k % dofs]);
      REQUIRE(std::isfinite(qtrue[k]));
      double d = r.q[k] - qtrue[k];
      if (!m.model.is_translation(static_cast<int>(k % dofs)))  // the same angle, mod 2 pi
        d = std::remainder(d, 2 * 3.14159265358979323846);
      CHECK(std::abs(d) < 1e-7);
    }
  }
}

TEST_CASE("Plug-in-Gait gom calibration rejects what it cannot do", "[gom][plugin_gait]") {
  const Fixture& fx = fixture();
  PigGomOptions o;
  o.knee = JointType::Free;
  CHECK_THROWS_AS(pig_gom_calibrate(fx.pig, fx.stat, o), InvalidArgument);
  o.knee = JointType::Ball;
  o.ankle = JointType::Fixed;
  CHECK_THROWS_AS(pig_gom_calibrate(fx.pig, fx.stat, o), InvalidArgument);
  // The universal ankle turns about the tibia's axes, which a hinge knee's shank does not keep.
  o.knee = JointType::Hinge;
  o.ankle = JointType::Universal;
  CHECK_THROWS_WITH(pig_gom_calibrate(fx.pig, fx.stat, o), Catch::Contains("tibia's axes"));
  // Cold starts of the wrong size.
  const PigGomModel m = pig_gom_calibrate(fx.pig, fx.stat);
  const std::vector<double> short_q(static_cast<std::size_t>(m.model.dof_count()) * 3, 0.0);
  CHECK_THROWS_AS(solve_trial(m.model, fx.movement, {}, short_q), InvalidArgument);
  // A static trial whose HEE is never valid.
  Trial st = fx.stat;
  const std::size_t hee = st.index_of("LHEE");
  for (std::size_t f = 0; f < st.frame_count(); ++f)
    st.point(f, hee).setConstant(std::numeric_limits<double>::quiet_NaN());
  CHECK_THROWS_WITH(pig_gom_calibrate(fx.pig, st), Catch::Contains("no frame of the static trial"));
  // The walking trial given as the static one: its markers do not sit still in their segments,
  // and the calibration says so instead of averaging them.
  CHECK_THROWS_WITH(pig_gom_calibrate(fx.pig, fx.movement), Catch::Contains("a walking trial"));
}

TEST_CASE("a missing foot marker leaves the frame unsolved, never garbage", "[gom][plugin_gait]") {
  const Fixture& fx = fixture();
  const PigGomModel m = pig_gom_calibrate(fx.pig, fx.stat);
  Trial trial = fx.movement;
  const std::size_t hee = trial.index_of("LHEE"), toe = trial.index_of("LTOE");
  for (std::size_t f = 50; f < 60; ++f) {
    trial.point(f, hee).setConstant(std::numeric_limits<double>::quiet_NaN());
    trial.point(f, toe).setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  const std::vector<double> q0 = pig_gom_initial_q(m, trial);
  const TrialResult r = solve_trial(m.model, trial, {}, q0);
  const Table t =
      pig_gom_table(m, r, trial, pig_progression(trial, pig_find_markers(trial)).R_lab_progression);
  const int ltoe = m.model.find_marker("LTOE"), rtoe = m.model.find_marker("RTOE");
  for (std::size_t f = 45; f < 65; ++f) {
    const bool gap = f >= 50 && f < 60;
    INFO("frame " << f);
    CHECK((r.frames[f].status == SolveStatus::TooFewMarkers) == gap);
    CHECK(std::isnan(t.column("LAnkleAngles_X")[f]) == gap);
    CHECK(std::isnan(r.marker_residual(f, static_cast<std::size_t>(ltoe))) == gap);
    CHECK(std::isnan(r.marker_residual(f, static_cast<std::size_t>(rtoe))) == gap);
  }
}

TEST_CASE("a subject prefix reaches calibration, cold starts and the solve", "[gom][plugin_gait]") {
  // Two subjects in one trial: A's markers are B's moved by 100 mm. With prefix "B:" every
  // step must take B's (unprefixed lookup would find A's first).
  const Fixture& fx = fixture();
  auto two_subjects = [](const Trial& t) {
    Trial out = t;
    const std::size_t n = t.point_count();
    for (std::size_t p = 0; p < n; ++p) {
      out.labels[p] = "B:" + t.labels[p];
      const std::size_t a = out.add_point("A:" + t.labels[p], t.kinds[p], t.frame_count());
      for (std::size_t f = 0; f < t.frame_count(); ++f)
        out.point(f, a) = t.point(f, p) + Eigen::Vector3d(100, 0, 0);
    }
    // A's points first, so that a lookup ignoring the prefix finds them.
    std::rotate(out.labels.begin(), out.labels.begin() + static_cast<long>(n), out.labels.end());
    std::rotate(out.kinds.begin(), out.kinds.begin() + static_cast<long>(n), out.kinds.end());
    if (out.descriptions.size() == 2 * n)
      std::rotate(out.descriptions.begin(), out.descriptions.begin() + static_cast<long>(n),
                  out.descriptions.end());
    for (std::size_t f = 0; f < t.frame_count(); ++f) {
      double* row = out.positions.data() + 3 * f * 2 * n;
      std::rotate(row, row + 3 * n, row + 6 * n);
    }
    return out;
  };
  const Trial mv = two_subjects(fx.movement), st = two_subjects(fx.stat);
  REQUIRE(mv.labels.front().rfind("A:", 0) == 0);
  PigGomOptions o;
  o.subject_prefix = "B:";
  const PigGomModel mb = pig_gom_calibrate(fx.pig, st, o);
  CHECK(mb.model.markers()[0].name == "B:LASI");
  const TrialResult rb = solve_trial(mb.model, mv, {}, pig_gom_initial_q(mb, mv, "B:"));
  const PigGomModel m = pig_gom_calibrate(fx.pig, fx.stat);
  const TrialResult r = solve_trial(m.model, fx.movement, {}, pig_gom_initial_q(m, fx.movement));
  REQUIRE(rb.q.size() == r.q.size());
  for (std::size_t k = 0; k < r.q.size(); ++k) CHECK(rb.q[k] == Approx(r.q[k]).margin(1e-9));
}
