// The thesis's static wand test (3.3.1, Table 3.2) on a simulated Kinect v2: a wand with two
// 12.7 mm retroreflective markers 240 mm apart, parallel to the sensor, at 1.0 to 4.0 m in
// 0.5 m steps, ten repeats each. Each repeat renders one IR and one depth frame through the
// thesis's intrinsics (with distortion), finds the two markers (threshold 0.5, 8-connected
// blobs, intensity-weighted centroids), takes each marker's depth from the wand surface around
// it (the marker itself reads 0 on a time-of-flight sensor) plus the marker radius, and
// back-projects exactly. Errors as the thesis's Eq. 3.4, true - Kinect:
//   depth error    = true marker Z - measured Z (mean of the two markers)
//   relative error = 240 mm - measured distance between the two markers
// printed as mean +/- SD over the repeats in Table 3.2's layout. The simulated sensor has
// only random depth noise (1 + 1.5 (Z / 3 m)^2 mm per pixel) and no systematic
// time-of-flight bias, so the figures show what the method itself adds, not the thesis's
// sensor. `--eq32` uses the thesis's one-step Eq. 3.2 instead of the exact inverse.
//
//   kinect_wand_test [--eq32] [--repeats N]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "gaitkin/kinect/camera.hpp"
#include "gaitkin/kinect/image.hpp"
#include "gaitkin/kinect/ir_tracking.hpp"

namespace {

struct Stats {
  double sum = 0, sum2 = 0;
  int n = 0;
  void add(double x) {
    sum += x;
    sum2 += x * x;
    ++n;
  }
  double mean() const { return n ? sum / n : NAN; }
  double sd() const {
    return n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : NAN;
  }
};

}  // namespace

int main(int argc, char** argv) {
  bool eq32 = false;
  int repeats = 10;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--eq32") == 0)
      eq32 = true;
    else if (std::strcmp(argv[i], "--repeats") == 0 && i + 1 < argc)
      repeats = std::max(2, std::atoi(argv[++i]));
    else {
      std::fprintf(stderr, "usage: kinect_wand_test [--eq32] [--repeats N]\n");
      return 2;
    }
  }
  const gaitkin::Camera cam(gaitkin::kinect_v2_ir_intrinsics());
  const auto& K = cam.intrinsics();
  const gaitkin::Undistortion und =
      eq32 ? gaitkin::Undistortion::ThesisEq32 : gaitkin::Undistortion::Exact;
  const double R = 12.7 / 2, L = 240.0;
  std::mt19937 rng(2024);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> jitter(-20.0, 20.0);
  gaitkin::BlobDetector detector;
  // The viewing ray of every pixel (NaN beyond the fold-over), computed once.
  std::vector<Eigen::Vector2d> rays(static_cast<std::size_t>(K.width) * K.height);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u)
      rays[static_cast<std::size_t>(v) * K.width + u] = cam.undistort(Eigen::Vector2d(u, v));
  std::printf(
      "Simulated static wand test (thesis Table 3.2 layout), %s back-projection, %d repeats\n",
      eq32 ? "Eq. 3.2" : "exact", repeats);
  std::printf("%-26s %-22s %-22s\n", "Distance from Kinect (cm)", "mu_depth +/- SD (mm)",
              "mu_relative +/- SD (mm)");
  int failures = 0;
  for (int cm = 100; cm <= 400; cm += 50) {
    Stats depth_err, rel_err;
    for (int r = 0; r < repeats; ++r) {
      // Kinect 600 mm above the floor, tilt 0; the wand at the sensor's height, parallel to it,
      // placed by tape to within a few centimetres sideways.
      const double Z = 10.0 * cm;
      const Eigen::Vector3d mid(jitter(rng), jitter(rng), Z);
      const Eigen::Vector3d m[2] = {mid - Eigen::Vector3d(L / 2, 0, 0),
                                    mid + Eigen::Vector3d(L / 2, 0, 0)};
      gaitkin::ImageU16 ir(K.width, K.height), depth(K.width, K.height);
      for (int v = 0; v < K.height; ++v)
        for (int u = 0; u < K.width; ++u) {
          const double bg = 0.08 + 0.015 * gauss(rng);
          ir(u, v) = static_cast<std::uint16_t>(std::clamp(bg, 0.0, 1.0) * 65535);
          depth(u, v) = 4500;  // the wall
        }
      // The wand: an 80 mm tall board behind the markers (its front at marker Z + R), tall
      // enough that the 3 px depth disk stays on it at 4 m.
      const double front = Z + R;
      for (int v = 0; v < K.height; ++v)
        for (int u = 0; u < K.width; ++u) {
          const Eigen::Vector2d& xy = rays[static_cast<std::size_t>(v) * K.width + u];
          if (!xy.allFinite()) continue;
          const Eigen::Vector3d p = front * Eigen::Vector3d(xy.x(), xy.y(), 1.0);
          if (std::abs(p.x() - mid.x()) > L / 2 + 60 || std::abs(p.y() - mid.y()) > 40) continue;
          const double sigma = 1.0 + 1.5 * (front / 3000.0) * (front / 3000.0);
          depth(u, v) = static_cast<std::uint16_t>(std::lround(front + sigma * gauss(rng)));
        }
      // The markers: bright bloomed disks, no depth.
      for (const Eigen::Vector3d& p : m) {
        const Eigen::Vector2d c = cam.project(p);
        const double rad = R * K.fx / p.z() + 0.6;
        for (int v = int(c.y() - rad - 1); v <= int(c.y() + rad + 1); ++v)
          for (int u = int(c.x() - rad - 1); u <= int(c.x() + rad + 1); ++u) {
            if (!ir.contains(u, v)) continue;
            int in = 0;
            for (int a = 0; a < 4; ++a)
              for (int b = 0; b < 4; ++b) {
                const double du = u - 0.375 + 0.25 * a - c.x(), dv = v - 0.375 + 0.25 * b - c.y();
                in += du * du + dv * dv <= rad * rad;
              }
            if (!in) continue;
            const double cov = in / 16.0, old = ir(u, v) / 65535.0;
            ir(u, v) = static_cast<std::uint16_t>(std::lround((old * (1 - cov) + cov) * 65535));
            depth(u, v) = 0;
          }
      }
      // Detection (chapter 3): threshold, blobs, depth around each, back-projection.
      gaitkin::ImageF n(K.width, K.height);
      gaitkin::Mask mask(K.width, K.height);
      gaitkin::normalize_ir(ir, n, gaitkin::full_rect(ir));
      gaitkin::threshold(n, 0.5f, mask, gaitkin::full_rect(mask));
      std::vector<gaitkin::Blob> blobs;
      detector.find(mask, n, gaitkin::full_rect(mask), gaitkin::BlobFilter{}, blobs);
      if (blobs.size() != 2) {
        ++failures;
        continue;
      }
      std::sort(blobs.begin(), blobs.end(), [](const gaitkin::Blob& a, const gaitkin::Blob& b) {
        return a.centroid_weighted.x() < b.centroid_weighted.x();
      });
      Eigen::Vector3d P[2];
      for (int k = 0; k < 2; ++k) {
        const double z =
            gaitkin::sample_depth(depth, blobs[k].centroid_weighted, blobs[k].equivalent_radius()) -
            R;
        P[k] = cam.back_project(blobs[k].centroid_weighted, z, und);
      }
      if (!P[0].allFinite() || !P[1].allFinite()) {
        ++failures;
        continue;
      }
      depth_err.add(Z - 0.5 * (P[0].z() + P[1].z()));
      rel_err.add(L - (P[1] - P[0]).norm());
    }
    char a[32], b[32];
    std::snprintf(a, sizeof a, "%.1f +/- %.1f", depth_err.mean(), depth_err.sd());
    std::snprintf(b, sizeof b, "%.1f +/- %.1f", rel_err.mean(), rel_err.sd());
    std::printf("%-26d %-22s %-22s\n", cm, a, b);
  }
  // Exit status 1 when a repeat did not find both markers with a depth (the ctest check).
  if (failures) std::printf("(%d repeats without two markers or a depth)\n", failures);
  return failures ? 1 : 0;
}
