// How far the thesis's one-step Eq. 3.2 "correction" is from the exact inverse of the lens
// distortion, across the Kinect v2 IR sensor with the thesis's intrinsics (Table 3.1).
//
// For every pixel centre of the 512 x 424 image, both methods back-project the pixel; the
// difference of the normalised undistorted points is printed in undistorted pixels (times fx)
// and in millimetres at 2 m depth, binned by the distance from the principal point. Pixels
// beyond the distortion fold-over have no exact inverse and are counted separately. The table
// is the one in docs/kinect.md.
//
//   camera_eq32_error [--markdown]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "gaitkin/kinect/camera.hpp"

int main(int argc, char** argv) {
  const bool markdown = argc > 1 && std::strcmp(argv[1], "--markdown") == 0;
  const gaitkin::Camera cam(gaitkin::kinect_v2_ir_intrinsics());
  const auto& c = cam.intrinsics();
  const double edges[] = {0, 50, 100, 150, 200, 250, 285, 1e9};
  const int bins = 7;
  std::vector<double> sum(bins, 0.0), worst(bins, 0.0);
  std::vector<long> count(bins, 0), invalid(bins, 0);
  double all_sum = 0.0, all_worst = 0.0;
  long all_count = 0, all_invalid = 0;
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      const Eigen::Vector2d uv(u, v);
      const double r_px = std::hypot(u - c.cx, v - c.cy);
      int b = 0;
      while (b + 1 < bins && r_px >= edges[b + 1]) ++b;
      const Eigen::Vector2d exact = cam.undistort(uv);
      if (!exact.allFinite()) {
        ++invalid[b];
        ++all_invalid;
        continue;
      }
      const Eigen::Vector2d eq32 = cam.undistort(uv, gaitkin::Undistortion::ThesisEq32);
      const double e = (eq32 - exact).norm();
      sum[b] += e;
      worst[b] = std::max(worst[b], e);
      ++count[b];
      all_sum += e;
      all_worst = std::max(all_worst, e);
      ++all_count;
    }
  const char* fmt = markdown ? "| %-14s | %7ld | %7ld | %6.2f | %6.2f | %6.1f | %6.1f |\n"
                             : "%-16s %8ld %8ld %8.2f %8.2f %8.1f %8.1f\n";
  if (markdown) {
    std::printf(
        "| radius (px) | pixels | no inverse | mean px | max px | mean mm at 2 m | max mm at 2 m "
        "|\n");
    std::printf("|---|---|---|---|---|---|---|\n");
  } else {
    std::printf("%-16s %8s %8s %8s %8s %8s %8s\n", "radius_px", "pixels", "invalid", "mean_px",
                "max_px", "mean_mm", "max_mm");
  }
  char label[32];
  for (int b = 0; b < bins; ++b) {
    if (count[b] + invalid[b] == 0) continue;
    if (b + 1 < bins)
      std::snprintf(label, sizeof label, "%g-%g", edges[b], edges[b + 1]);
    else
      std::snprintf(label, sizeof label, ">= %g", edges[b]);
    if (count[b] == 0) {
      std::printf(markdown ? "| %-14s | %7ld | %7ld | - | - | - | - |\n"
                           : "%-16s %8ld %8ld %8s %8s %8s %8s\n",
                  label, invalid[b], invalid[b], "-", "-", "-", "-");
      continue;
    }
    const double mean = sum[b] / count[b];
    std::printf(fmt, label, count[b] + invalid[b], invalid[b], mean * c.fx, worst[b] * c.fx,
                mean * 2000.0, worst[b] * 2000.0);
  }
  std::printf(fmt, "whole image", all_count + all_invalid, all_invalid, all_sum / all_count * c.fx,
              all_worst * c.fx, all_sum / all_count * 2000.0, all_worst * 2000.0);
  return 0;
}
