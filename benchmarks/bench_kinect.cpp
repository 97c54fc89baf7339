// Kinect IR tracking speed: frames per second for one 512 x 424 frame (synthetic walk of
// include/gaitkin/kinect/render.hpp, twelve marker pairs), with search domains (the thesis's
// speed-up, and gaitkin's default with prediction) against whole-image search, plus the parts:
// the exact back-projection of one pixel and the thesis's Eq. 3.2. Figures in
// docs/performance.md ("Kinect IR tracking").
#include <benchmark/benchmark.h>

#include "gaitkin/kinect/ir_tracking.hpp"
#include "gaitkin/kinect/render.hpp"

namespace {

struct Scene {
  gaitkin::Camera cam{gaitkin::kinect_v2_ir_intrinsics()};
  std::vector<gaitkin::RenderedKinectFrame> frames;
  Scene() {
    gaitkin::KinectWalkOptions ro;
    gaitkin::KinectWalkRenderer r(cam, ro);
    for (int i = 0; i < 8; ++i) frames.push_back(r.render(i));
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

void run(benchmark::State& state, const gaitkin::MarkerSet& set, gaitkin::TrackerOptions opt) {
  const Scene& s = scene();
  gaitkin::IrTracker tracker(s.cam, set, opt);
  std::size_t i = 0, seen = 0, n = 0;
  for (auto _ : state) {
    const auto& f = s.frames[i % s.frames.size()];
    if (i % s.frames.size() == 0) tracker.reset();  // the walk restarts: no stale history
    const auto& out = tracker.track(f.ir, f.depth, f.skeleton);
    for (const auto& l : out) seen += l.seen;
    n += out.size();
    benchmark::DoNotOptimize(out.data());
    ++i;
  }
  state.counters["frames/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["seen"] = n ? double(seen) / double(n) : 0.0;
}

void BM_TrackDomains(benchmark::State& state) {
  run(state, gaitkin::gaitkin_human_marker_set(), {});
}
void BM_TrackWholeImage(benchmark::State& state) {
  gaitkin::TrackerOptions o;
  o.search = gaitkin::SearchMode::WholeImage;
  run(state, gaitkin::gaitkin_human_marker_set(), o);
}
void BM_TrackThesisDomains(benchmark::State& state) {
  run(state, gaitkin::thesis_human_marker_set(), gaitkin::TrackerOptions::thesis());
}
void BM_TrackThesisWholeImage(benchmark::State& state) {
  gaitkin::TrackerOptions o = gaitkin::TrackerOptions::thesis();
  o.search = gaitkin::SearchMode::WholeImage;
  run(state, gaitkin::thesis_human_marker_set(), o);
}

void BM_BackProjectExact(benchmark::State& state) {
  const gaitkin::Camera& cam = scene().cam;
  Eigen::Vector2d uv(400.3, 320.7);
  for (auto _ : state) {
    benchmark::DoNotOptimize(uv);
    benchmark::DoNotOptimize(cam.back_project(uv, 2000.0));
  }
}
void BM_BackProjectEq32(benchmark::State& state) {
  const gaitkin::Camera& cam = scene().cam;
  Eigen::Vector2d uv(400.3, 320.7);
  for (auto _ : state) {
    benchmark::DoNotOptimize(uv);
    benchmark::DoNotOptimize(cam.back_project(uv, 2000.0, gaitkin::Undistortion::ThesisEq32));
  }
}

}  // namespace

BENCHMARK(BM_TrackDomains)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrackWholeImage)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrackThesisDomains)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrackThesisWholeImage)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BackProjectExact);
BENCHMARK(BM_BackProjectEq32);
