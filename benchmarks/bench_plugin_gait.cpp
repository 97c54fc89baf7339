// Throughput of the lower-body Plug-in-Gait on Vicon's Movement_trial.c3d (323 frames), in
// frames per second on one core: the per-frame kernel (pig_compute_frame(), markers looked up
// once), the whole-trial function (lookup, progression, result table), and two in-run
// baselines: a straightforward loop that looks every marker up by name in every frame, and the
// rotation-only cost (ten relative rotations and YXZ decompositions per frame); then the
// kinetics: force plates (against a straightforward per-sample baseline) and the inverse
// dynamics, the kinematics computed beforehand; and the full body (upper-body kernel, whole trial
// with segments and centre of mass) against a per-frame lookup baseline.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/io/force_plates.hpp"
#include "gaitkin/io/vsk.hpp"
#include "gaitkin/pig.hpp"

namespace {

struct Fixture {
  gaitkin::Trial trial;
  gaitkin::PigModel model;
  std::vector<gaitkin::PigMarkers> frames;
  Eigen::Matrix3d R_prog;
  Fixture()
      : trial(gaitkin::io::read_c3d(std::string(GAITKIN_TEST_DATA_DIR) +
                                    "/vicon-pig/Movement_trial.c3d")),
        model(gaitkin::io::read_vsk(std::string(GAITKIN_TEST_DATA_DIR) + "/vicon-pig/Test.vsk")) {
    const gaitkin::PigMarkerIndex ix = gaitkin::pig_find_markers(trial);
    frames.resize(trial.frame_count());
    for (std::size_t f = 0; f < frames.size(); ++f)
      gaitkin::pig_read_markers(trial, ix, f, frames[f]);
    R_prog = gaitkin::pig_progression(trial, ix).R_lab_progression;
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_pig_compute_frame(benchmark::State& state) {
  const Fixture& fx = fixture();
  gaitkin::PigData data;
  std::size_t i = 0;
  for (auto _ : state) {
    gaitkin::pig_compute_frame(fx.model, data, fx.frames[i], fx.R_prog);
    benchmark::DoNotOptimize(data.angles_deg[gaitkin::kRFootProgressAngles]);
    if (++i == fx.frames.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_pig_compute_frame);

void BM_pig_run_trial(benchmark::State& state) {
  const Fixture& fx = fixture();
  for (auto _ : state) {
    gaitkin::PigTrialResult r = gaitkin::pig_run_trial(fx.model, fx.trial);
    benchmark::DoNotOptimize(r.table.columns.back().back());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(fx.trial.frame_count()));
}
BENCHMARK(BM_pig_run_trial);

// Baseline: the same model, every marker looked up by name (Trial::find) in every frame.
void BM_baseline_lookup_per_frame(benchmark::State& state) {
  const Fixture& fx = fixture();
  gaitkin::PigData data;
  gaitkin::PigMarkers mk;
  std::size_t f = 0;
  for (auto _ : state) {
    for (int m = 0; m < gaitkin::kPigMarkerCount; ++m) {
      const auto p = fx.trial.find(gaitkin::kPigMarkerNames[m]);
      if (p)
        mk[m] = fx.trial.point(f, *p);
      else
        mk[m].setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    gaitkin::pig_compute_frame(fx.model, data, mk, fx.R_prog);
    benchmark::DoNotOptimize(data.angles_deg[gaitkin::kRFootProgressAngles]);
    if (++f == fx.frames.size()) f = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_baseline_lookup_per_frame);

// Rotation-only cost: the ten relative rotations and YXZ decompositions of one frame.
void BM_rotation_only_ten_angles(benchmark::State& state) {
  const Fixture& fx = fixture();
  std::vector<gaitkin::PigData> segs(fx.frames.size());
  for (std::size_t f = 0; f < fx.frames.size(); ++f)
    gaitkin::pig_compute_frame(fx.model, segs[f], fx.frames[f], fx.R_prog);
  std::size_t i = 0;
  for (auto _ : state) {
    const gaitkin::PigData& d = segs[i];
    const Eigen::Matrix3d* pairs[10][2] = {{&fx.R_prog, &d.pelvis.R_lab_seg},
                                           {&fx.R_prog, &d.pelvis.R_lab_seg},
                                           {&d.pelvis.R_lab_seg, &d.femur[0].R_lab_seg},
                                           {&d.pelvis.R_lab_seg, &d.femur[1].R_lab_seg},
                                           {&d.femur[0].R_lab_seg, &d.tibia[0].R_lab_seg},
                                           {&d.femur[1].R_lab_seg, &d.tibia[1].R_lab_seg},
                                           {&d.tibia[0].R_lab_seg, &d.foot[0].R_lab_seg},
                                           {&d.tibia[1].R_lab_seg, &d.foot[1].R_lab_seg},
                                           {&fx.R_prog, &d.foot[0].R_lab_seg},
                                           {&fx.R_prog, &d.foot[1].R_lab_seg}};
    for (auto& p : pairs)
      benchmark::DoNotOptimize(
          gaitkin::euler_angles<gaitkin::Sequence::YXZ>(gaitkin::relative_rotation(*p[0], *p[1])));
    if (++i == segs.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_rotation_only_ten_angles);

// ---- full body: the lower and the upper body's kernels, then the whole trial --------------

struct FullFixture {
  std::vector<gaitkin::PigUpperMarkers> frames;
  Eigen::Matrix3d R_up;
  FullFixture() {
    const Fixture& fx = fixture();
    const gaitkin::PigUpperMarkerIndex ix = gaitkin::pig_find_upper_markers(fx.trial);
    frames.resize(fx.trial.frame_count());
    for (std::size_t f = 0; f < frames.size(); ++f)
      gaitkin::pig_read_upper_markers(fx.trial, ix, f, frames[f]);
    R_up = gaitkin::pig_upper_progression(fx.trial, ix, gaitkin::LabAxis{}).R_lab_progression;
  }
};

const FullFixture& full_fixture() {
  static const FullFixture f;
  return f;
}

// The full-body kinematics of one frame: pig_compute_frame() then pig_compute_upper_frame().
void BM_pig_full_body_frame(benchmark::State& state) {
  const Fixture& fx = fixture();
  const FullFixture& ux = full_fixture();
  gaitkin::PigData data;
  gaitkin::PigUpperData up;
  std::size_t i = 0;
  for (auto _ : state) {
    gaitkin::pig_compute_frame(fx.model, data, fx.frames[i], fx.R_prog);
    gaitkin::pig_compute_upper_frame(fx.model, up, ux.frames[i], ux.R_up, data.pelvis.R_lab_seg);
    benchmark::DoNotOptimize(data.angles_deg[gaitkin::kRFootProgressAngles]);
    benchmark::DoNotOptimize(up.angles_deg[gaitkin::kRWristAngles]);
    if (++i == fx.frames.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_pig_full_body_frame);

// The whole trial, full body, with and without the segments (and the centre of mass).
void BM_pig_run_trial_full(benchmark::State& state) {
  const Fixture& fx = fixture();
  gaitkin::PigTrialOptions o;
  o.body = gaitkin::PigBody::Full;
  o.segments = state.range(0) != 0;
  for (auto _ : state) {
    gaitkin::PigTrialResult r = gaitkin::pig_run_trial(fx.model, fx.trial, o);
    benchmark::DoNotOptimize(r.table.columns.back().back());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(fx.trial.frame_count()));
}
BENCHMARK(BM_pig_run_trial_full)->Arg(0)->Arg(1)->ArgName("segments");

// The same into one reused result (pig_run_trial's PigTrialResult& overload), as a loop over
// an archive would run it: the columns are allocated once.
void BM_pig_run_trial_full_reused(benchmark::State& state) {
  const Fixture& fx = fixture();
  gaitkin::PigTrialOptions o;
  o.body = gaitkin::PigBody::Full;
  o.segments = state.range(0) != 0;
  gaitkin::PigTrialResult r;
  for (auto _ : state) {
    gaitkin::pig_run_trial(fx.model, fx.trial, o, r);
    benchmark::DoNotOptimize(r.table.columns.back().back());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(fx.trial.frame_count()));
}
BENCHMARK(BM_pig_run_trial_full_reused)->Arg(0)->Arg(1)->ArgName("segments");

// Baseline: the full body with every marker looked up by name in every frame.
void BM_baseline_full_body_lookup_per_frame(benchmark::State& state) {
  const Fixture& fx = fixture();
  const FullFixture& ux = full_fixture();
  gaitkin::PigData data;
  gaitkin::PigUpperData up;
  gaitkin::PigMarkers mk;
  gaitkin::PigUpperMarkers umk;
  std::size_t f = 0;
  const auto get = [&](const char* name) -> Eigen::Vector3d {
    const auto p = fx.trial.find(name);
    return p ? Eigen::Vector3d(fx.trial.point(f, *p))
             : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  };
  for (auto _ : state) {
    for (int m = 0; m < gaitkin::kPigMarkerCount; ++m) mk[m] = get(gaitkin::kPigMarkerNames[m]);
    for (int m = 0; m < gaitkin::kPigUpperMarkerCount; ++m)
      umk[m] = get(gaitkin::kPigUpperMarkerNames[m]);
    gaitkin::pig_compute_frame(fx.model, data, mk, fx.R_prog);
    gaitkin::pig_compute_upper_frame(fx.model, up, umk, ux.R_up, data.pelvis.R_lab_seg);
    benchmark::DoNotOptimize(up.angles_deg[gaitkin::kRWristAngles]);
    if (++f == fx.frames.size()) f = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_baseline_full_body_lookup_per_frame);

}  // namespace

// ---- kinetics: force plates and inverse dynamics, the kinematics computed beforehand ------

namespace {

struct KineticsFixture {
  std::vector<gaitkin::PigData> frames;
  std::vector<gaitkin::ForcePlate> plates;
  gaitkin::AnkleTracks ankles;
  gaitkin::PigKineticsSettings settings;
  KineticsFixture() {
    const Fixture& fx = fixture();
    frames.resize(fx.frames.size());
    for (std::size_t f = 0; f < frames.size(); ++f)
      gaitkin::pig_compute_frame(fx.model, frames[f], fx.frames[f], fx.R_prog);
    plates = gaitkin::io::read_force_plates(fx.trial);
    for (int s = 0; s < 2; ++s)
      for (const gaitkin::PigData& d : frames)
        ankles[static_cast<std::size_t>(s)].push_back(d.centres[gaitkin::kLAJC + s]);
    settings.rate_hz = fx.trial.rate;
    settings.body_mass_kg = 85;
    settings.foot_length_mm = {229.048, 236.403};
  }
};

const KineticsFixture& kinetics_fixture() {
  static const KineticsFixture f;
  return f;
}

// The four plates of the trial: every analog sample (9 per frame) to a lab wrench, then the
// centred per-frame means.
void BM_force_plates(benchmark::State& state) {
  const Fixture& fx = fixture();
  const KineticsFixture& k = kinetics_fixture();
  gaitkin::TrialPlates tp;
  tp.plates = k.plates;
  for (auto _ : state) {
    gaitkin::trial_plate_wrenches(fx.trial, tp);
    benchmark::DoNotOptimize(tp.per_frame.back().back().force);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(fx.trial.frame_count()));
}
BENCHMARK(BM_force_plates);

// Baseline: the same per-sample wrenches written straightforwardly, the plate's axes rebuilt
// from its corners for every sample (what a first implementation does).
void BM_force_plates_baseline(benchmark::State& state) {
  const Fixture& fx = fixture();
  const KineticsFixture& k = kinetics_fixture();
  const Eigen::MatrixXd& a = fx.trial.analog.samples;
  for (auto _ : state) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const gaitkin::ForcePlate& p : k.plates)
      for (Eigen::Index s = 0; s < a.rows(); ++s) {
        const Eigen::Matrix3d R = *gaitkin::force_plate_axes(p.corners);
        const Eigen::Vector3d F(a(s, p.channels[0]), a(s, p.channels[1]), a(s, p.channels[2]));
        const Eigen::Vector3d M(a(s, p.channels[3]), a(s, p.channels[4]), a(s, p.channels[5]));
        sum += R * F + R * (M - p.origin.cross(F));
      }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(fx.trial.frame_count()));
}
BENCHMARK(BM_force_plates_baseline);

// Force plates, contacts, the feet's loads and the inverse dynamics of both legs, storage
// reused from trial to trial: the goal of issue 15 (500,000 frames/s on one core, kinematics
// excluded).
void BM_kinetics(benchmark::State& state) {
  const Fixture& fx = fixture();
  const KineticsFixture& k = kinetics_fixture();
  const std::size_t n = k.frames.size();
  gaitkin::TrialPlates tp;
  tp.plates = k.plates;
  std::array<std::vector<gaitkin::FootLoad>, 2> loads;
  gaitkin::PigJointKinetics j;
  gaitkin::PigKineticsWorkspace ws;
  for (auto _ : state) {
    gaitkin::trial_plate_wrenches(fx.trial, tp);
    const std::vector<gaitkin::PlateContact> contacts =
        gaitkin::plate_contacts(fx.trial, tp, {}, k.ankles);
    gaitkin::pig_foot_loads(tp, contacts, gaitkin::GrfWindow::Nexus, n, loads);
    gaitkin::pig_inverse_dynamics(k.frames, loads, k.settings, j, ws);
    benchmark::DoNotOptimize(j.values[1][gaitkin::kHipPower][n / 2]);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_kinetics);

// The inverse dynamics alone.
void BM_inverse_dynamics(benchmark::State& state) {
  const KineticsFixture& k = kinetics_fixture();
  const std::size_t n = k.frames.size();
  const std::array<std::vector<gaitkin::FootLoad>, 2> loads = {std::vector<gaitkin::FootLoad>(n),
                                                               std::vector<gaitkin::FootLoad>(n)};
  gaitkin::PigJointKinetics j;
  gaitkin::PigKineticsWorkspace ws;
  for (auto _ : state) {
    gaitkin::pig_inverse_dynamics(k.frames, loads, k.settings, j, ws);
    benchmark::DoNotOptimize(j.values[1][gaitkin::kHipPower][n / 2]);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_inverse_dynamics);

}  // namespace
