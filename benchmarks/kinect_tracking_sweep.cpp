// kinect_tracking_sweep: the IR tracker's figures over seeds and skeleton errors on rendered
// walks (gaitkin/kinect/render.hpp), for the table in docs/kinect.md ("Larger skeleton errors").
//
//   kinect_tracking_sweep [--errors 20,30,40] [--seeds N] [--frames N]
//
// Built with the benchmarks (-DGAITKIN_BUILD_BENCHMARKS=ON, e.g. build/bench of
// scripts/bench.sh): cmake --build build/bench --target kinect_tracking_sweep.
//
// Per skeleton error and seed, gaitkin's default tracker on a walk with LANK hidden in frames
// 8-10: landmark-frames tracked (within 25 mm of the truth) of those visible, mean and largest
// 3-D error, swaps (an estimate nearer another landmark's truth than its own), estimates
// beyond 25 mm, and NaN while occluded; then one summary line per error. Exit status 1 when
// any run misses the acceptance (95 % tracked, no swap, mean within 3 mm, NaN while
// occluded), 2 on a usage error.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "gaitkin/kinect/ir_tracking.hpp"
#include "gaitkin/kinect/render.hpp"

namespace {

using Figures = gaitkin::KinectTrackingScore;

Figures run(double error_mm, unsigned seed, int frames) {
  gaitkin::KinectWalkOptions o;
  o.frames = frames;
  o.seed = seed;
  o.skeleton_error_mm = error_mm;
  o.occl_from = 8;
  o.occl_to = 11;
  const gaitkin::Camera cam(gaitkin::kinect_v2_ir_intrinsics());
  gaitkin::KinectWalkRenderer renderer(cam, o);
  const gaitkin::MarkerSet set = gaitkin::gaitkin_human_marker_set();
  gaitkin::IrTracker tracker(cam, set);
  Figures g;
  for (int i = 0; i < frames; ++i) {
    const gaitkin::RenderedKinectFrame f = renderer.render(i);
    const auto& out = tracker.track(f.ir, f.depth, f.skeleton);
    for (std::size_t l = 0; l < out.size(); ++l) {
      std::size_t k = 0;
      while (set.landmarks[l].name != gaitkin::kKinectWalkLandmarks[k]) ++k;
      g.add(f, k, out[l].seen, out[l].p_cam);
    }
  }
  return g;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> errors = {20, 30, 40};
  int seeds = 8, frames = 30;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--errors") && has_value) {
      errors.clear();
      std::string s = argv[++i];
      for (std::size_t p = 0; p <= s.size();) {
        const std::size_t q = std::min(s.find(',', p), s.size());
        char* end = nullptr;
        const double v = std::strtod(s.c_str() + p, &end);
        if (end != s.c_str() + q || !(v >= 0 && v <= 200)) {
          std::fprintf(stderr, "kinect_tracking_sweep: --errors: expected mm from 0 to 200\n");
          return 2;
        }
        errors.push_back(v);
        p = q + 1;
      }
    } else if (!std::strcmp(argv[i], "--seeds") && has_value) {
      seeds = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--frames") && has_value) {
      frames = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: kinect_tracking_sweep [--errors 20,30,40] [--seeds N] [--frames N]\n");
      return 2;
    }
  }
  if (seeds < 1 || seeds > 1000 || frames < 12 || frames > 1000) {
    std::fprintf(stderr, "kinect_tracking_sweep: expected 1-1000 seeds and 12-1000 frames\n");
    return 2;
  }
  bool all_pass = true;
  std::printf("error_mm,seed,tracked_pct,mean_mm,max_mm,swaps,beyond_25mm,nan_while_occluded\n");
  std::vector<std::string> summary;
  for (double err : errors) {
    double lo = 100, mean_hi = 0, max_hi = 0;
    int swaps = 0, failed = 0;
    for (int s = 1; s <= seeds; ++s) {
      const Figures g = run(err, static_cast<unsigned>(s), frames);
      const double rate = 100.0 * g.rate();
      const double mean = g.tracked ? g.mean_mm() : 0.0;
      std::printf("%g,%d,%.1f,%.2f,%.2f,%d,%d,%d/%d\n", err, s, rate, mean, g.err_max_mm, g.swaps,
                  g.beyond, g.occluded_nan, g.occluded);
      const bool pass = g.meets_acceptance();
      failed += !pass;
      lo = std::min(lo, rate);
      mean_hi = std::max(mean_hi, mean);
      max_hi = std::max(max_hi, g.err_max_mm);
      swaps += g.swaps;
    }
    all_pass = all_pass && failed == 0;
    char line[256];
    std::snprintf(line, sizeof line,
                  "%g mm: %d seeds, tracked >= %.1f %%, mean <= %.2f mm, max %.2f mm, %d swaps, "
                  "%d failing the acceptance",
                  err, seeds, lo, mean_hi, max_hi, swaps, failed);
    summary.push_back(line);
  }
  for (const std::string& l : summary) std::fprintf(stderr, "%s\n", l.c_str());
  return all_pass ? 0 : 1;
}
