// Throughput of the lower-body Plug-in-Gait on Vicon's Movement_trial.c3d (323 frames), in
// frames per second on one core: the per-frame kernel (pig_compute_frame(), markers looked up
// once), the whole-trial function (lookup, progression, result table), and two in-run
// baselines: a straightforward loop that looks every marker up by name in every frame, and the
// rotation-only cost (ten relative rotations and YXZ decompositions per frame).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "gaitkin/io/c3d_reader.hpp"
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

}  // namespace
