// Tests of include/gaitkin/gom/ and io/model_json.hpp: global optimisation with joint
// constraints (Lu & O'Connor 1999). Expected values come from elsewhere: the independent
// synthetic data set's ground truth and the RMSEs its README reports for independent solvers
// (tests/data/synthetic), noise-free trials generated here in double precision, automatic
// differentiation (ceres::Jet) for the analytic Jacobian, and the straightforward Ceres path as
// a second solver.
#include <ceres/jet.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <random>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>
#if defined(__GLIBC__)
#include <pthread.h>
#endif

#include "gaitkin/gom/baseline.hpp"
#include "gaitkin/gom/batch.hpp"
#include "gaitkin/gom/model.hpp"
#include "gaitkin/gom/residuals.hpp"
#include "gaitkin/gom/solve.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/model_json.hpp"

// Ceres includes glog, whose CHECK() aborts; Catch's CHECK() must win in this file.
#undef CHECK
#include <catch2/catch.hpp>

// The per-frame path must not allocate: every allocation is counted (checked below).
#include "support/count_allocations.hpp"
#include "support/gom_helpers.hpp"

using namespace gaitkin;
using gom::JointType;
using test::first_frames;
using test::tight;

namespace {

const std::string kDir = std::string(GAITKIN_TEST_DATA_DIR) + "/synthetic/";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / M_PI;
#ifdef GAITKIN_SANITIZE_BUILD
constexpr std::size_t kFrames = 200;  // the sanitizer build runs ~20x slower
#else
constexpr std::size_t kFrames = 1000;
#endif

/// Coordinate k in output units: degrees for angles, mm for translations.
double out_units(const gom::Model& m, int k, double v) {
  return m.is_translation(k) ? v : v * kDeg;
}

/// A smooth noise-free motion: every coordinate a sum of two sinusoids (gait-like ranges),
/// pelvis walking forward at 1.2 m/s; markers from forward kinematics in double precision.
std::vector<double> generated_coordinates(const gom::Model& model, std::size_t frames,
                                          unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = model.dof_count();
  std::vector<double> q(frames * n);
  std::vector<double> amp(n), phase(n), base(n);
  for (int k = 0; k < n; ++k) {
    amp[k] = model.is_translation(k) ? 10.0 : (0.05 + 0.3 * std::abs(u(rng)));
    phase[k] = M_PI * u(rng);
    base[k] = model.is_translation(k) ? 0.0 : 0.1 * u(rng);
  }
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / 100.0;
    for (int k = 0; k < n; ++k)
      q[f * n + k] = base[k] + amp[k] * std::sin(2 * M_PI * t / 1.1 + phase[k]) +
                     0.3 * amp[k] * std::sin(4 * M_PI * t / 1.1 + 2 * phase[k]);
    q[f * n + 0] += 1200.0 * t;  // walking along X
    q[f * n + 1] += 950.0;       // pelvis height
  }
  return q;
}

std::vector<double> markers_of(const gom::Model& model, const std::vector<double>& q,
                               std::size_t frames) {
  std::vector<double> m(frames * 3 * model.marker_count());
  for (std::size_t f = 0; f < frames; ++f)
    gom::marker_positions(model, q.data() + f * model.dof_count(),
                          m.data() + f * 3 * model.marker_count());
  return m;
}

/// RMS over frames of (result - truth) for coordinate `name`, in degrees or mm.
double rmse(const gom::Model& model, const gom::TrialResult& r, const Table& truth,
            const std::string& name) {
  const auto& names = r.coordinate_names;
  const int k = static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  REQUIRE(k < static_cast<int>(names.size()));
  const std::vector<double>& t = truth.column(name);
  double se = 0.0;
  for (std::size_t f = 0; f < r.frame_count; ++f) {
    const double e = out_units(model, k, r.coordinates(f)[k]) - t[f];
    se += e * e;
  }
  return std::sqrt(se / static_cast<double>(r.frame_count));
}

/// The baseline over a trial, as a TrialResult (coordinates only).
gom::TrialResult baseline_trial(const gom::Model& model, const Trial& trial) {
  gom::TrialResult r;
  r.coordinate_names = model.coordinate_names();
  r.frame_count = trial.frame_count();
  r.dof_count = model.dof_count();
  r.q.resize(r.frame_count * r.dof_count);
  const std::vector<double> m = gom::trial_markers(model, trial);
  std::vector<SegmentFramed> poses(model.segment_count());
  for (std::size_t f = 0; f < r.frame_count; ++f)
    gom::baseline_frame(model, m.data() + f * 3 * model.marker_count(), poses.data(),
                        r.q.data() + f * r.dof_count);
  return r;
}

}  // namespace

// ---- model and JSON ---------------------------------------------------------

TEST_CASE("the shared model.json reads as the built-in hinge-knee model, in mm", "[gom][json]") {
  const gom::Model file = io::read_model_json(kDir + "clean/model.json");
  const gom::Model built = gom::hinge_knee_model();
  REQUIRE(file.segment_count() == 7);
  REQUIRE(file.marker_count() == 16);
  REQUIRE(file.dof_count() == 18);
  REQUIRE(file.coordinate_names() == built.coordinate_names());
  for (std::size_t i = 0; i < file.segment_count(); ++i) {
    CAPTURE(file.segment(i).name);
    CHECK(file.segment(i).name == built.segment(i).name);
    CHECK(file.segment(i).parent == built.segment(i).parent);
    CHECK(file.segment(i).joint == built.segment(i).joint);
    CHECK((file.segment(i).offset_mm - built.segment(i).offset_mm).norm() < 1e-12);
    REQUIRE(file.segment(i).axes.size() == built.segment(i).axes.size());
    for (std::size_t k = 0; k < file.segment(i).axes.size(); ++k) {
      CHECK(file.segment(i).axes[k].axis == built.segment(i).axes[k].axis);
      CHECK(file.segment(i).axes[k].sign == built.segment(i).axes[k].sign);
    }
  }
  for (std::size_t m = 0; m < file.marker_count(); ++m) {
    CAPTURE(file.markers()[m].name);
    CHECK(file.markers()[m].name == built.markers()[m].name);
    CHECK(file.markers()[m].segment == built.markers()[m].segment);
    CHECK((file.markers()[m].p_seg_mm - built.markers()[m].p_seg_mm).norm() < 1e-12);
  }
  // "units": "m" -> mm: LASI at z = -0.125 m
  CHECK(file.markers()[0].p_seg_mm.z() == Approx(-125.0));
  const gom::Model cluster = io::read_model_json(kDir + "cluster/model.json");
  CHECK(cluster.marker_count() == 34);
}

TEST_CASE("model JSON write-read round trip keeps every value", "[gom][json]") {
  gom::Model m = gom::lu_oconnor_ball_model();
  std::vector<gom::Marker> markers = m.markers();
  markers[3].weight = 2.5;
  m = gom::Model(m.segments(), markers);
  std::ostringstream out;
  io::write_model_json(out, m);
  const gom::Model back = io::read_model_json_text(out.str(), "round trip");
  REQUIRE(back.coordinate_names() == m.coordinate_names());
  REQUIRE(back.marker_count() == m.marker_count());
  for (std::size_t i = 0; i < m.segment_count(); ++i) {
    CHECK(back.segment(i).offset_mm == m.segment(i).offset_mm);
    for (std::size_t k = 0; k < m.segment(i).axes.size(); ++k)
      CHECK(back.segment(i).axes[k].sign == m.segment(i).axes[k].sign);
  }
  for (std::size_t k = 0; k < m.marker_count(); ++k) {
    CHECK(back.markers()[k].p_seg_mm == m.markers()[k].p_seg_mm);
    CHECK(back.markers()[k].weight == m.markers()[k].weight);
  }
}

TEST_CASE("malformed model JSON throws FormatError naming the problem", "[gom][json]") {
  const std::string seg =
      R"({"name": "pelvis", "parent": null, "joint": "free", "offset": [0, 0, 0],
          "markers": {"A": [0, 0, 1]}})";
  CHECK_NOTHROW(io::read_model_json_text(R"({"units": "mm", "segments": [)" + seg + "]}", "ok"));
  CHECK_THROWS_WITH(io::read_model_json_text(R"({"segments": [)" + seg + "]}", "x.json"),
                    Catch::Contains("units"));
  CHECK_THROWS_WITH(
      io::read_model_json_text(R"({"units": "inch", "segments": [)" + seg + "]}", "x.json"),
      Catch::Contains("inch"));
  CHECK_THROWS_AS(io::read_model_json_text(R"({"units": "mm", "segments": [)", "x.json"),
                  FormatError);
  CHECK_THROWS_WITH(io::read_model_json_text(R"({"units": "mm", "segments": [)" + seg +
                                                 R"(, {"name": "b", "parent": "zz", "joint":
                                                 "ball", "offset": [0,0,0]}]})",
                                             "x.json"),
                    Catch::Contains("parent 'zz'"));
  CHECK_THROWS_WITH(io::read_model_json_text(R"({"units": "mm", "segments": [)" + seg +
                                                 R"(, {"name": "b", "parent": "pelvis", "joint":
                                                 "slider", "offset": [0,0,0]}]})",
                                             "x.json"),
                    Catch::Contains("slider"));
  CHECK_THROWS_WITH(io::read_model_json_text(R"({"units": "mm", "segments": [)" + seg +
                                                 R"(, {"name": "b", "parent": "pelvis", "joint":
                                                 "hinge", "axes": ["Z", "X"]}]})",
                                             "x.json"),
                    Catch::Contains("expected 1, got 2"));
}

TEST_CASE("Model rejects inconsistent chains", "[gom][model]") {
  gom::Segment root;
  root.name = "root";
  root.joint = JointType::Free;
  gom::Segment child;
  child.name = "child";
  child.joint = JointType::Ball;
  child.parent = 2;  // not before it
  CHECK_THROWS_AS(gom::Model({root, child}, {}), InvalidArgument);
  child.parent = 0;
  CHECK_NOTHROW(gom::Model({root, child}, {}));
  CHECK_THROWS_AS(gom::Model({root, child}, {{"m", 5, Eigen::Vector3d::Zero(), 1.0}}),
                  InvalidArgument);
  child.axes = {{Axis::Z, 2.0}, {Axis::X, 1.0}, {Axis::Y, 1.0}};
  CHECK_THROWS_AS(gom::Model({root, child}, {}), InvalidArgument);
  child.axes = {{Axis::Z, 1.0}, {Axis::Z, 1.0}, {Axis::Y, 1.0}};
  CHECK_THROWS_AS(gom::Model({root, child}, {}), InvalidArgument);
  child.axes = {{Axis::Z, 1.0}, {Axis::X, 1.0}, {Axis::Z, 1.0}};  // proper Euler: allowed
  CHECK_NOTHROW(gom::Model({root, child}, {}));
  gom::Segment unnamed = child;
  unnamed.name = "";
  unnamed.axes.clear();
  CHECK_THROWS_AS(gom::Model({root, unnamed}, {}), InvalidArgument);
}

TEST_CASE("forward kinematics follows the synthetic data set's pose conventions", "[gom][model]") {
  // truth_poses.csv of `clean` holds every segment's lab pose made by the independent
  // generator from truth.csv's coordinates (printed to 8 decimals).
  const gom::Model model = gom::hinge_knee_model();
  const Table truth = io::read_csv_table(kDir + "clean/truth.csv");
  const Table poses = io::read_csv_table(kDir + "clean/truth_poses.csv");
  const auto names = model.coordinate_names();
  std::vector<double> q(model.dof_count());
  std::vector<SegmentFramed> fk(model.segment_count());
  double worst_R = 0.0, worst_p = 0.0;
  for (std::size_t f = 0; f < 1000; f += 37) {
    for (int k = 0; k < model.dof_count(); ++k)
      q[k] = truth.column(names[k])[f] / (model.is_translation(k) ? 1.0 : kDeg);
    gom::forward_kinematics(model, q.data(), fk.data());
    for (std::size_t s = 0; s < model.segment_count(); ++s) {
      const std::string& sn = model.segment(s).name;
      for (int a = 0; a < 3; ++a)
        worst_p = std::max(worst_p,
                           std::abs(fk[s].p_lab_origin[a] - poses.column(sn + "_p" + "xyz"[a])[f]));
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          worst_R = std::max(
              worst_R, std::abs(fk[s].R_lab_seg(r, c) - poses.column(sn + "_r" + std::to_string(r) +
                                                                     std::to_string(c))[f]));
    }
  }
  CHECK(worst_p < 1e-4);  // the CSV's 4 decimals in mm
  CHECK(worst_R < 1e-6);
}

// ---- analytic Jacobian --------------------------------------------------------

/// J^T W J and J^T W r at q by automatic differentiation (ceres::Jet) over the markers whose
/// measurement is finite, and the analytic normal_equations() at the same state.
struct NormalEquations {
  Eigen::MatrixXd H, H_analytic;  ///< both full (symmetric)
  Eigen::VectorXd g, g_analytic;
};
NormalEquations both_normal_equations(const gom::Model& model, const std::vector<double>& q,
                                      const std::vector<double>& meas) {
  using Jet = ceres::Jet<double, 24>;
  const int n = model.dof_count();
  REQUIRE(n <= 24);
  std::vector<Jet> qj(n);
  for (int k = 0; k < n; ++k) qj[k] = Jet(q[k], k);
  std::vector<Jet> pj(3 * model.marker_count());
  gom::marker_positions(model, qj.data(), pj.data());
  NormalEquations out;
  out.H = Eigen::MatrixXd::Zero(n, n);
  out.g = Eigen::VectorXd::Zero(n);
  for (std::size_t m = 0; m < model.marker_count(); ++m) {
    if (!Eigen::Map<const Eigen::Vector3d>(meas.data() + 3 * m).allFinite()) continue;
    const double w = model.markers()[m].weight;
    for (int a = 0; a < 3; ++a) {
      const Eigen::VectorXd J = pj[3 * m + a].v.head(n);
      out.H += w * J * J.transpose();
      out.g += w * J * (pj[3 * m + a].a - meas[3 * m + a]);
    }
  }
  gom::Data d(model);
  bool ok = false;
  gom::set_measured_markers(model, d, meas.data(), &ok);
  REQUIRE(ok);
  d.H.setConstant(kNaN);  // an entry normal_equations() forgets to write shows
  gom::detail::evaluate(model, d, q.data(), d.poses.data(), d.dof_axis.data(), d.dof_point.data(),
                        d.marker_lab.data());
  gom::detail::normal_equations(model, d);
  REQUIRE(d.H.allFinite());
  out.H_analytic = d.H.selfadjointView<Eigen::Upper>();
  out.g_analytic = d.g;
  return out;
}

TEST_CASE("analytic J^T W J and J^T W r equal those of automatic differentiation",
          "[gom][jacobian]") {
  const JointType knee = GENERATE(JointType::Hinge, JointType::Ball);
  const JointType ankle = GENERATE(JointType::Universal, JointType::Ball);
  const gom::Model base = gom::lower_body_model(knee, ankle);
  std::vector<gom::Marker> mk = base.markers();
  for (std::size_t i = 0; i < mk.size(); ++i)
    mk[i].weight = 0.5 + 0.25 * static_cast<double>(i % 4);
  const gom::Model model(base.segments(), mk);
  const int n = model.dof_count();
  REQUIRE(n <= 24);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::vector<double> q(n);
  for (int k = 0; k < n; ++k) q[k] = model.is_translation(k) ? 100.0 * u(rng) : u(rng);
  // a subject 100 m from the lab origin: the normal equations' sums must not lose precision
  // (taken about the lab origin, J^T W J would be off by 3e-12 of its largest entry here)
  const double far = GENERATE(0.0, 1e5);
  q[0] += far;
  q[2] -= 0.5 * far;
  std::vector<double> meas(3 * model.marker_count());
  gom::marker_positions(model, q.data(), meas.data());
  for (double& v : meas) v += 20.0 * u(rng);  // residuals far from zero
  meas[3 * 5] = kNaN;                         // one marker missing: no residual
  const NormalEquations e = both_normal_equations(model, q, meas);
  const Eigen::MatrixXd &H = e.H, &Ha = e.H_analytic;
  CHECK((Ha - H).cwiseAbs().maxCoeff() <= 1e-13 * H.cwiseAbs().maxCoeff());
  CHECK((e.g_analytic - e.g).cwiseAbs().maxCoeff() <= 1e-9 * e.g.cwiseAbs().maxCoeff());
}
TEST_CASE("analytic J^T W J equals automatic differentiation on a tree of every joint type",
          "[gom][jacobian]") {
  // root free; a ball child with a fixed grandchild; a free joint below the root; a hinge
  // without markers whose universal child has them; a zero-weight and a NaN marker
  auto seg = [](const char* name, int parent, JointType j, Eigen::Vector3d offset,
                std::vector<gom::JointAxis> axes = {}) {
    gom::Segment s;
    s.name = name;
    s.parent = parent;
    s.joint = j;
    s.offset_mm = offset;
    s.axes = std::move(axes);
    return s;
  };
  const std::vector<gom::Segment> segs = {
      seg("root", -1, JointType::Free, {0, 0, 0}),
      seg("ball", 0, JointType::Ball, {10, 200, -30},
          {{Axis::X, -1.0}, {Axis::Z, 1.0}, {Axis::Y, -1.0}}),
      seg("fixed", 1, JointType::Fixed, {0, 150, 40}),
      seg("free", 0, JointType::Free, {-80, -20, 60}),
      seg("hinge", 0, JointType::Hinge, {50, -300, 0}, {{Axis::Y, 1.0}}),
      seg("universal", 4, JointType::Universal, {0, -250, 20})};
  std::vector<gom::Marker> mk;
  const int on[] = {0, 0, 0, 1, 2, 2, 3, 3, 3, 5, 5, 5, 1};
  for (std::size_t i = 0; i < std::size(on); ++i) {
    const double x = static_cast<double>(i);
    mk.push_back(
        {"m" + std::to_string(i), on[i],
         Eigen::Vector3d(40.0 * std::cos(1.7 * x), 60.0 * std::sin(0.9 * x), 25.0 * x - 100),
         i == 4 ? 0.0 : 0.5 + 0.3 * static_cast<double>(i % 3)});
  }
  const gom::Model model(segs, mk);
  const int n = model.dof_count();
  REQUIRE(n == 6 + 3 + 6 + 1 + 2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  std::vector<double> q(n);
  for (int k = 0; k < n; ++k) q[k] = model.is_translation(k) ? 300.0 * u(rng) : u(rng);
  std::vector<double> meas(3 * model.marker_count());
  gom::marker_positions(model, q.data(), meas.data());
  for (double& v : meas) v += 15.0 * u(rng);
  meas[3 * 7 + 1] = kNaN;
  const NormalEquations e = both_normal_equations(model, q, meas);
  CHECK((e.H_analytic - e.H).cwiseAbs().maxCoeff() <= 1e-12 * e.H.cwiseAbs().maxCoeff());
  CHECK((e.g_analytic - e.g).cwiseAbs().maxCoeff() <= 1e-12 * e.g.cwiseAbs().maxCoeff());
  // the ball's and the free child's coordinates share no marker: exact zeros
  CHECK(e.H(6, 9) == 0.0);
  CHECK(e.H_analytic(6, 9) == 0.0);
}

TEST_CASE("the tree-ordered Cholesky solves like Eigen's LLT and refuses what is not definite",
          "[gom][cholesky]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // (1) J^T W J of each built-in model, damped as the solver damps it: the tree's zeros.
  for (const JointType knee : {JointType::Hinge, JointType::Ball})
    for (const JointType ankle : {JointType::Universal, JointType::Ball}) {
      const gom::Model model = gom::lower_body_model(knee, ankle);
      const int n = model.dof_count();
      std::vector<double> q(n);
      for (int k = 0; k < n; ++k) q[k] = model.is_translation(k) ? 100.0 * u(rng) : 0.5 * u(rng);
      std::vector<double> meas(3 * model.marker_count());
      gom::marker_positions(model, q.data(), meas.data());
      for (double& v : meas) v += 5.0 * u(rng);
      gom::Data d(model);
      gom::set_measured_markers(model, d, meas.data());
      gom::detail::evaluate(model, d, q.data(), d.poses.data(), d.dof_axis.data(),
                            d.dof_point.data(), d.marker_lab.data());
      gom::detail::normal_equations(model, d);
      Eigen::MatrixXd full = d.H.selfadjointView<Eigen::Upper>();
      full.diagonal() *= 1.0 + 1e-3;
      const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); });
      const Eigen::VectorXd expected = full.llt().solve(b);
      Eigen::MatrixXd A = full.triangularView<Eigen::Upper>();
      Eigen::VectorXd x = b;
      REQUIRE(gom::detail::cholesky_solve_upper(A, x));
      CHECK((x - expected).norm() <= 1e-9 * expected.norm());
      // the factor has no fill-in: a zero of J^T W J (left hip with right hip) stays zero
      const int l = model.segment(model.find_segment("Lthigh")).first_dof;
      const int r = model.segment(model.find_segment("Rthigh")).first_dof;
      CHECK(full(l, r) == 0.0);
      CHECK(A(l, r) == 0.0);
    }
  // (2) a dense symmetric positive definite matrix: no zero to skip
  const int n = 9;
  Eigen::MatrixXd M = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return u(rng); });
  const Eigen::MatrixXd spd = M * M.transpose() + Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); });
  Eigen::MatrixXd A = spd;
  Eigen::VectorXd x = b;
  REQUIRE(gom::detail::cholesky_solve_upper(A, x));
  CHECK((spd * x - b).norm() <= 1e-12 * b.norm() * spd.norm());
  const Eigen::MatrixXd U = A.triangularView<Eigen::Upper>();
  CHECK((U * U.transpose() - spd).cwiseAbs().maxCoeff() <= 1e-12 * spd.cwiseAbs().maxCoeff());
  // (3) indefinite, singular and NaN matrices are refused
  Eigen::MatrixXd indefinite = spd;
  indefinite(2, 2) = -1.0;
  CHECK_FALSE(gom::detail::cholesky_factor_upper(indefinite));
  Eigen::MatrixXd singular = Eigen::MatrixXd::Ones(n, n);
  CHECK_FALSE(gom::detail::cholesky_factor_upper(singular));
  Eigen::MatrixXd nan = spd;
  nan(0, 0) = kNaN;
  CHECK_FALSE(gom::detail::cholesky_factor_upper(nan));
}

// ---- recovering the truth ---------------------------------------------------

TEST_CASE("on the clean trial GOM recovers every ground-truth coordinate", "[gom][synthetic]") {
  const gom::Model model = io::read_model_json(kDir + "clean/model.json");
  const Trial trial = first_frames(io::read_csv(kDir + "clean/markers.csv"), kFrames);
  const Table truth = io::read_csv_table(kDir + "clean/truth.csv");
  const gom::TrialResult r = gom::solve_trial(model, trial);
  for (const gom::FrameSummary& s : r.frames) REQUIRE(s.status == gom::SolveStatus::Converged);
  for (int k = 0; k < model.dof_count(); ++k) {
    const std::string& name = r.coordinate_names[k];
    CAPTURE(name);
    double worst = 0.0;
    for (std::size_t f = 0; f < r.frame_count; ++f)
      worst = std::max(worst,
                       std::abs(out_units(model, k, r.coordinates(f)[k]) - truth.column(name)[f]));
    // The markers are printed to 1e-4 mm (rounding error up to 5e-5 mm). Ankle inversion is
    // seen only through heel and toe, 35-45 mm from the foot's X axis, so that rounding alone
    // moves it by up to ~1.4e-4 deg (the optimum's cost is below the truth's, checked below):
    // its bound is 2e-4 deg and its RMS error is held to 1e-4 like the rest.
    const bool inversion = name.find("ankle_inv") != std::string::npos;
    CHECK(worst < (inversion ? 2e-4 : 1e-4));
    CHECK(rmse(model, r, truth, name) < 1e-4);
  }
  // The solution fits the markers at least as well as the truth does (cost at the truth).
  std::vector<double> qt(model.dof_count()), p(3 * model.marker_count());
  const std::vector<double> m = gom::trial_markers(model, trial);
  for (std::size_t f = 0; f < r.frame_count; f += 50) {
    for (int k = 0; k < model.dof_count(); ++k)
      qt[k] = truth.column(r.coordinate_names[k])[f] / (model.is_translation(k) ? 1.0 : kDeg);
    gom::marker_positions(model, qt.data(), p.data());
    double cost = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      cost += 0.5 * (p[i] - m[f * p.size() + i]) * (p[i] - m[f * p.size() + i]);
    CHECK(r.frames[f].cost <= cost * (1 + 1e-9));
  }
}

TEST_CASE("on a noise-free trial made in double precision GOM recovers it to 1e-9",
          "[gom][synthetic]") {
  const JointType knee = GENERATE(JointType::Hinge, JointType::Ball);
  const JointType ankle = GENERATE(JointType::Universal, JointType::Ball);
  const gom::Model model = gom::lower_body_model(knee, ankle);
  CAPTURE(model.dof_count());
  const std::size_t frames = 200;
  const std::vector<double> q = generated_coordinates(model, frames, 42);
  const std::vector<double> m = markers_of(model, q, frames);
  gom::BatchOptions opt;
  opt.solver = tight();
  const gom::TrialResult r = gom::solve_frames(model, m, opt);
  double worst_angle = 0.0, worst_mm = 0.0;
  for (std::size_t f = 0; f < frames; ++f) {
    REQUIRE(r.frames[f].status == gom::SolveStatus::Converged);
    for (int k = 0; k < model.dof_count(); ++k) {
      const double e = std::abs(r.coordinates(f)[k] - q[f * model.dof_count() + k]);
      if (model.is_translation(k))
        worst_mm = std::max(worst_mm, e);
      else
        worst_angle = std::max(worst_angle, e * kDeg);
    }
  }
  CHECK(worst_angle < 1e-9);
  CHECK(worst_mm < 1e-9);
}

// ---- noisy trials -----------------------------------------------------------------

TEST_CASE("on `noisy` GOM reaches the RMSEs the independent solvers report", "[gom][synthetic]") {
  // tests/data/synthetic/PROVENANCE.md: Ceres, scipy, SimTK and a hand-written Gauss-Newton all
  // reach these RMSEs vs truth (deg; pelvis position mm) on all 1000 frames, printed to 0.01.
  const gom::Model model = io::read_model_json(kDir + "noisy/model.json");
  const Trial trial = io::read_csv(kDir + "noisy/markers.csv");
  const Table truth = io::read_csv_table(kDir + "noisy/truth.csv");
  const std::size_t frames = kFrames;
  const gom::TrialResult r = gom::solve_trial(model, first_frames(trial, frames));
  if (frames < 1000) {  // sanitizer build: a smoke test of the same path
    for (const auto& s : r.frames) CHECK(s.status == gom::SolveStatus::Converged);
    return;
  }
  auto pooled = [&](std::vector<std::string> names) {
    double s = 0.0;
    for (const auto& n : names) s += std::pow(rmse(model, r, truth, n), 2);
    return std::sqrt(s / static_cast<double>(names.size()));
  };
  CHECK(pooled({"pelvis_tilt", "pelvis_obliq", "pelvis_rot"}) == Approx(1.00).margin(0.006));
  CHECK(pooled({"pelvis_tx", "pelvis_ty", "pelvis_tz"}) == Approx(1.99).margin(0.006));
  CHECK(pooled({"Lhip_flex", "Rhip_flex"}) == Approx(1.74).margin(0.006));
  CHECK(pooled({"Lhip_add", "Rhip_add"}) == Approx(1.09).margin(0.006));
  CHECK(pooled({"Lhip_rot", "Rhip_rot"}) == Approx(1.53).margin(0.006));
  CHECK(pooled({"Lknee_flex", "Rknee_flex"}) == Approx(1.59).margin(0.006));
  CHECK(pooled({"Lankle_dorsi", "Rankle_dorsi"}) == Approx(1.44).margin(0.006));
  CHECK(pooled({"Lankle_inv", "Rankle_inv"}) == Approx(5.83).margin(0.006));
}

TEST_CASE(
    "on `cluster` GOM's error is below the per-segment baseline's for every constrained "
    "angle",
    "[gom][synthetic][baseline]") {
  // All 1000 frames in every build (0.5 s under the sanitizers): the claim is about the
  // trial's RMSE; over a few dozen frames the baseline can win an angle by chance.
  const gom::Model model = io::read_model_json(kDir + "cluster/model.json");
  const Trial trial = io::read_csv(kDir + "cluster/markers.csv");
  const Table truth = io::read_csv_table(kDir + "cluster/truth.csv");
  const gom::TrialResult gom_r = gom::solve_trial(model, trial);
  const gom::TrialResult base = baseline_trial(model, trial);
  for (const char* side : {"L", "R"})
    for (const char* c :
         {"hip_flex", "hip_add", "hip_rot", "knee_flex", "ankle_dorsi", "ankle_inv"}) {
      const std::string name = std::string(side) + c;
      CAPTURE(name, rmse(model, gom_r, truth, name), rmse(model, base, truth, name));
      CHECK(rmse(model, gom_r, truth, name) < rmse(model, base, truth, name));
    }
}

TEST_CASE("the analytic solver and the straightforward Ceres path reach the same optimum",
          "[gom][ceres]") {
  const std::string set = GENERATE(std::string("noisy"), std::string("cluster"));
  CAPTURE(set);
  const gom::Model model = io::read_model_json(kDir + set + "/model.json");
  const Trial trial = first_frames(io::read_csv(kDir + set + "/markers.csv"), 40);
  const std::vector<double> m = gom::trial_markers(model, trial);
  gom::BatchOptions opt;
  opt.solver = tight();
  const gom::TrialResult ref = gom::solve_frames(model, m, opt);
  gom::Data d(model);
  gom::CeresOptions co;
  co.solver = tight();
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  const int n = model.dof_count();
  double worst_angle = 0.0, worst_inversion = 0.0, worst_mm = 0.0, worst_cost = 0.0;
  for (std::size_t f = 0; f < trial.frame_count(); f += 2) {
    std::vector<double> start(ref.coordinates(f), ref.coordinates(f) + n);
    for (int k = 0; k < n; ++k)
      start[k] += model.is_translation(k) ? 10.0 * noise(rng) : 0.05 * noise(rng);
    std::vector<double> qa = start, qc = start;
    const double* mf = m.data() + f * 3 * model.marker_count();
    const gom::FrameSummary a = gom::solve_frame(model, d, mf, qa.data(), tight());
    const gom::FrameSummary c = gom::solve_frame_ceres(model, d, mf, qc.data(), co);
    REQUIRE(a.status == gom::SolveStatus::Converged);
    REQUIRE(c.status == gom::SolveStatus::Converged);
    CAPTURE(f, a.iterations, c.iterations);
    for (int k = 0; k < n; ++k) {
      const double e = std::abs(qa[k] - qc[k]);
      if (model.is_translation(k))
        worst_mm = std::max(worst_mm, e);
      else if (ref.coordinate_names[k].find("ankle_inv") != std::string::npos)
        worst_inversion = std::max(worst_inversion, e * kDeg);
      else
        worst_angle = std::max(worst_angle, e * kDeg);
    }
    worst_cost = std::max(worst_cost, std::abs(a.cost - c.cost) / c.cost);
  }
  CHECK(worst_angle < 1e-6);
  // Ankle inversion is poorly observed (heel and toe only): 1e-6 deg of it changes the cost by
  // ~5e-13 mm^2, the rounding of a ~1000 mm^2 cost, so no cost-based stopping rule (Ceres's or
  // ours) places it closer; seen: up to 1.3e-6 deg on `cluster`.
  CHECK(worst_inversion < 1e-5);
  CHECK(worst_mm < 1e-6);
  CHECK(worst_cost < 1e-12);
}

// ---- missing markers ------------------------------------------------------------

TEST_CASE("NaN markers drop their residuals and the rest still recover the truth",
          "[gom][missing]") {
  const gom::Model model = gom::hinge_knee_model();
  const std::size_t frames = 60;
  const std::vector<double> q = generated_coordinates(model, frames, 5);
  std::vector<double> m = markers_of(model, q, frames);
  const std::size_t stride = 3 * model.marker_count();
  const int lthi = model.find_marker("LTHI"), rpsi = model.find_marker("RPSI");
  for (std::size_t f = 10; f < 30; ++f) {
    m[f * stride + 3 * lthi + 1] = kNaN;  // one coordinate NaN drops the whole marker
    for (int a = 0; a < 3; ++a) m[f * stride + 3 * rpsi + a] = kNaN;
  }
  gom::BatchOptions opt;
  opt.solver = tight();
  const gom::TrialResult r = gom::solve_frames(model, m, opt);
  double worst = 0.0;
  for (std::size_t f = 0; f < frames; ++f) {
    REQUIRE(r.frames[f].status == gom::SolveStatus::Converged);
    CHECK(r.frames[f].markers_used == (f >= 10 && f < 30 ? 14 : 16));
    for (int k = 0; k < model.dof_count(); ++k)
      worst = std::max(worst, std::abs(r.coordinates(f)[k] - q[f * model.dof_count() + k]));
    CHECK(std::isfinite(r.frames[f].rms_mm));
  }
  CHECK(worst < 1e-9);
}

TEST_CASE("too few markers: NaN coordinates and poses, status, and the next frame recovers",
          "[gom][missing]") {
  const gom::Model model = gom::hinge_knee_model();
  const std::size_t frames = 30;
  const std::vector<double> q = generated_coordinates(model, frames, 9);
  std::vector<double> m = markers_of(model, q, frames);
  const std::size_t stride = 3 * model.marker_count();
  // frame 5: the left foot loses both markers (its ankle has nothing to fit);
  // frame 6: only 5 markers in all (15 residuals < 18 coordinates); frame 7: nothing at all.
  for (const char* name : {"LHEE", "LTOE"})
    for (int a = 0; a < 3; ++a) m[5 * stride + 3 * model.find_marker(name) + a] = kNaN;
  for (std::size_t k = 5; k < model.marker_count(); ++k)
    for (int a = 0; a < 3; ++a) m[6 * stride + 3 * k + a] = kNaN;
  for (std::size_t k = 0; k < stride; ++k) m[7 * stride + k] = kNaN;
  gom::BatchOptions opt;
  opt.solver = tight();
  for (gom::Method method : {gom::Method::Analytic, gom::Method::Ceres}) {
    opt.method = method;
    const gom::TrialResult r = gom::solve_frames(model, m, opt);
    for (std::size_t f : {5, 6, 7}) {
      CAPTURE(f);
      CHECK(r.frames[f].status == gom::SolveStatus::TooFewMarkers);
      CHECK(std::isnan(r.frames[f].cost));
      for (int k = 0; k < model.dof_count(); ++k) CHECK(std::isnan(r.coordinates(f)[k]));
      CHECK_FALSE(r.pose(f, 0).valid());
    }
    for (std::size_t f : {4, 8, 9}) {
      CAPTURE(f);
      REQUIRE(r.frames[f].status == gom::SolveStatus::Converged);
      for (int k = 0; k < model.dof_count(); ++k)
        CHECK(std::abs(r.coordinates(f)[k] - q[f * model.dof_count() + k]) < 1e-7);
    }
  }
}

// ---- batch ---------------------------------------------------------------------------

TEST_CASE("solve_frames refuses markers that are not whole frames of the model's markers",
          "[gom][batch]") {
  // It once took a raw pointer and a frame count, and read past the end of a short buffer.
  const gom::Model model = gom::lower_body_model(JointType::Hinge, JointType::Universal);
  const std::size_t per_frame = 3 * model.marker_count();
  CHECK_THROWS_WITH(gom::solve_frames(model, std::vector<double>(2 * per_frame - 1, 0.0)),
                    Catch::Contains("a multiple of " + std::to_string(per_frame)));
  const gom::TrialResult none = gom::solve_frames(model, std::vector<double>());
  CHECK(none.frame_count == 0);
  CHECK(none.q.empty());
}

TEST_CASE("batch results are bit-identical for 1 and 2 threads", "[gom][threads]") {
  const gom::Model model = io::read_model_json(kDir + "noisy/model.json");
  const Trial trial = first_frames(io::read_csv(kDir + "noisy/markers.csv"), kFrames);
  gom::BatchOptions opt;
  opt.chunk_frames = 16;
  opt.threads = 1;
  const gom::TrialResult one = gom::solve_trial(model, trial, opt);
  opt.threads = 2;
  const gom::TrialResult two = gom::solve_trial(model, trial, opt);
  REQUIRE(one.q.size() == two.q.size());
  CHECK(std::memcmp(one.q.data(), two.q.data(), one.q.size() * sizeof(double)) == 0);
  for (std::size_t f = 0; f < one.frame_count; ++f) {
    CHECK(one.frames[f].iterations == two.frames[f].iterations);
    CHECK(std::memcmp(&one.frames[f].cost, &two.frames[f].cost, sizeof(double)) == 0);
    for (std::size_t s = 0; s < one.segment_count; ++s)
      CHECK(one.pose(f, s).R_lab_seg == two.pose(f, s).R_lab_seg);
  }
}

TEST_CASE("progress counts every frame once, and a progress that throws stops the solve",
          "[gom][threads]") {
  const gom::Model model = io::read_model_json(kDir + "noisy/model.json");
  const Trial trial = first_frames(io::read_csv(kDir + "noisy/markers.csv"), kFrames);
  REQUIRE(trial.frame_count() > 3 * 16);
  gom::BatchOptions opt;
  opt.chunk_frames = 16;
  for (int threads : {1, 2}) {
    opt.threads = threads;
    std::vector<std::size_t> seen;
    opt.progress = [&](std::size_t done, std::size_t total) {
      CHECK(total == trial.frame_count());
      seen.push_back(done);
    };
    gom::solve_trial(model, trial, opt);
    const std::size_t chunks = (trial.frame_count() + 15) / 16;
    REQUIRE(seen.size() == chunks);
    CHECK(std::is_sorted(seen.begin(), seen.end()));
    CHECK(seen.back() == trial.frame_count());
  }
  // Stopping: the callback's exception comes out of solve_trial, and with one thread no chunk
  // after the second one is solved.
  struct Stop {};
  opt.threads = 1;
  int calls = 0;
  opt.progress = [&](std::size_t, std::size_t) {
    if (++calls == 2) throw Stop{};
  };
  CHECK_THROWS_AS(gom::solve_trial(model, trial, opt), Stop);
  CHECK(calls == 2);
  calls = 0;
  opt.threads = 2;
  CHECK_THROWS_AS(gom::solve_trial(model, trial, opt), Stop);
  CHECK(calls >= 2);
  CHECK(calls < static_cast<int>((trial.frame_count() + 15) / 16));
}

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
TEST_CASE("threads the system refuses are skipped: the calling thread solves every frame",
          "[gom][threads]") {
  // Before, a std::thread constructor that threw left the threads already made joinable when
  // the pool was destroyed: std::terminate. Here every new thread asks for a 128 TiB stack (the
  // whole user address space), so the system refuses each one (glibc's default attributes;
  // the sanitizers intercept thread creation, hence not under them).
  const gom::Model model = io::read_model_json(kDir + "noisy/model.json");
  const Trial trial = first_frames(io::read_csv(kDir + "noisy/markers.csv"), kFrames);
  gom::BatchOptions opt;
  opt.chunk_frames = 16;
  const gom::TrialResult one = gom::solve_trial(model, trial, opt);
  pthread_attr_t old_attr, huge;
  REQUIRE(pthread_getattr_default_np(&old_attr) == 0);
  REQUIRE(pthread_attr_init(&huge) == 0);
  REQUIRE(pthread_attr_setstacksize(&huge, std::size_t{1} << 47) == 0);
  REQUIRE(pthread_setattr_default_np(&huge) == 0);
  bool refused = false;
  try {
    std::thread probe([] {});
    probe.join();
  } catch (const std::system_error&) {
    refused = true;
  }
  opt.threads = 4;
  gom::TrialResult four;
  bool threw = false;
  try {
    four = gom::solve_trial(model, trial, opt);
  } catch (...) {
    threw = true;
  }
  pthread_setattr_default_np(&old_attr);
  pthread_attr_destroy(&huge);
  pthread_attr_destroy(&old_attr);
  REQUIRE(refused);  // the setup really refuses threads
  REQUIRE_FALSE(threw);
  REQUIRE(four.q.size() == one.q.size());
  CHECK(std::memcmp(one.q.data(), four.q.data(), one.q.size() * sizeof(double)) == 0);
}
#endif

TEST_CASE("coordinate_table: <joint>_<coordinate> columns in degrees and mm", "[gom][batch]") {
  const gom::Model model = io::read_model_json(kDir + "clean/model.json");
  const Trial trial = first_frames(io::read_csv(kDir + "clean/markers.csv"), 5);
  const Table truth = io::read_csv_table(kDir + "clean/truth.csv");
  const Table t = gom::coordinate_table(model, gom::solve_trial(model, trial), trial);
  REQUIRE(t.names.size() == 2 + 18);
  CHECK(t.names[2] == "pelvis_tx");
  CHECK(t.names[19] == "Rankle_inv");
  CHECK(t.column("frame")[4] == 4.0);
  CHECK(t.column("Lknee_flex")[3] == Approx(truth.column("Lknee_flex")[3]).margin(1e-4));
}

// ---- the baseline -------------------------------------------------------------------

TEST_CASE("fit_rigid recovers an exact pose and refuses degenerate points", "[gom][baseline]") {
  const Eigen::Matrix3d R = rotation_from_euler(Eigen::Vector3d(0.3, -0.7, 1.9), Sequence::ZXY);
  const Eigen::Vector3d t(100, -20, 950);
  Eigen::Vector3d ps[4] = {{0, 0, 0}, {100, 0, 0}, {0, 50, 0}, {10, 20, 30}}, pl[4];
  const double w[4] = {1, 2, 1, 0.5};
  for (int k = 0; k < 4; ++k) pl[k] = R * ps[k] + t;
  const SegmentFramed f = gom::fit_rigid(ps, pl, w, 4);
  CHECK((f.R_lab_seg - R).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((f.p_lab_origin - t).cwiseAbs().maxCoeff() < 1e-9);
  CHECK_FALSE(gom::fit_rigid(ps, pl, w, 2).valid());
  Eigen::Vector3d line[3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  CHECK_FALSE(gom::fit_rigid(line, line, w, 3).valid());
}

TEST_CASE("the baseline borrows the joint centre for two-marker segments", "[gom][baseline]") {
  const gom::Model model = gom::hinge_knee_model();
  const std::vector<double> q = generated_coordinates(model, 1, 11);
  const std::vector<double> m = markers_of(model, q, 1);
  std::vector<SegmentFramed> poses(model.segment_count());
  std::vector<double> qb(model.dof_count());
  const gom::BaselineSummary s = gom::baseline_frame(model, m.data(), poses.data(), qb.data());
  CHECK(s.segments_fitted == 7);
  CHECK(s.borrowed_joint_centres == 6);
  // noise-free markers on a model-consistent pose: the baseline is exact too
  for (int k = 0; k < model.dof_count(); ++k) CHECK(qb[k] == Approx(q[k]).margin(1e-8));
}

// ---- the Ceres path's extras -----------------------------------------------------

TEST_CASE("Ceres path: a robust loss resists an outlier, bounds hold", "[gom][ceres]") {
  const gom::Model model = gom::hinge_knee_model();
  const std::vector<double> q = generated_coordinates(model, 1, 21);
  std::vector<double> m = markers_of(model, q, 1);
  m[3 * model.find_marker("LTHI")] += 60.0;  // a 60 mm outlier
  gom::Data d(model);
  auto error = [&](const std::vector<double>& x) {
    double e = 0.0;
    for (int k = 6; k < model.dof_count(); ++k) e = std::max(e, std::abs(x[k] - q[k]) * kDeg);
    return e;
  };
  gom::CeresOptions plain;
  plain.solver = tight();
  std::vector<double> qp = q;
  gom::solve_frame_ceres(model, d, m.data(), qp.data(), plain);
  for (gom::RobustLoss loss : {gom::RobustLoss::Huber, gom::RobustLoss::Cauchy}) {
    gom::CeresOptions robust = plain;
    robust.loss = loss;
    robust.loss_scale_mm = 5.0;
    std::vector<double> qr = q;
    REQUIRE(gom::solve_frame_ceres(model, d, m.data(), qr.data(), robust).status ==
            gom::SolveStatus::Converged);
    CHECK(error(qr) < 0.5 * error(qp));
  }
  // a bound below the true knee flexion: the solution sits on it
  const int knee = model.find_segment("Lshank");
  const int k = model.segment(knee).first_dof;
  gom::CeresOptions bounded = plain;
  bounded.upper.assign(model.dof_count(), std::numeric_limits<double>::infinity());
  bounded.upper[k] = q[k] - 0.1;
  std::vector<double> qb = q;
  qb[k] = q[k] - 0.2;  // Ceres needs a feasible start
  gom::solve_frame_ceres(model, d, markers_of(model, q, 1).data(), qb.data(), bounded);
  CHECK(qb[k] == Approx(q[k] - 0.1).margin(1e-12));
}

TEST_CASE("the per-frame solve allocates nothing on the heap", "[gom][allocation]") {
  const gom::Model model = io::read_model_json(kDir + "noisy/model.json");
  const Trial trial = first_frames(io::read_csv(kDir + "noisy/markers.csv"), 100);
  std::vector<double> m = gom::trial_markers(model, trial);
  m[3 * 20 * model.marker_count() + 4] = kNaN;  // a missing marker in frame 20
  for (std::size_t k = 0; k < 3 * model.marker_count(); ++k)
    m[3 * 40 * model.marker_count() + k] = kNaN;  // frame 40: nothing
  gom::Data d(model);
  std::vector<double> q(model.dof_count());
  int converged = 0;
  const long allocations = gaitkin::test::count_allocations([&] {
    for (std::size_t f = 0; f < trial.frame_count(); ++f) {
      const double* mf = m.data() + 3 * f * model.marker_count();
      if (f == 0 || f == 41) gom::cold_start(model, d, mf, q.data());
      converged += gom::solve_frame(model, d, mf, q.data()).status == gom::SolveStatus::Converged;
    }
  });
  CHECK(allocations == 0);
  CHECK(converged == 99);
}
