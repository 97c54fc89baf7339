/// @file kinect/render.hpp
/// Synthetic Kinect v2 recordings with their ground truth, for validating the IR tracker and
/// the thesis's pipeline without a sensor (tests, benchmarks, examples/kinect_render and the
/// demo): a subject walking toward the sensor (by default 2.6 m to 1.7 m, the thesis's
/// set-up) with two 12.7 mm markers 50 mm apart around each front Plug-in-Gait landmark,
/// rendered through the camera model (with its distortion) into 512 x 424 IR frames (bloomed
/// bright disks, textured background, noise) and depth frames (the body as capsules, a skin
/// patch under each landmark, invalid zero depth on the markers, noise growing with distance),
/// plus a 25-joint skeleton with a chosen joint error. With KinectWalkOptions::standing the
/// subject stands still at the start distance instead (hips, knees and ankles at 0, the feet
/// flat): the static trial the global optimisation is calibrated on. io::write_rendered_recording()
/// writes the recording format of docs/kinect.md; kinect_walk_truth() and kinect_walk_subject()
/// give the truth as markers and the subject's measurements.
///
/// Ground truth: a landmark is the skin point between its two markers (the depth a
/// time-of-flight sensor sees there); the markers' centres sit one marker radius in front.
/// Rendered data is not a real Kinect: no flying pixels, grazing angles, or occlusion by the
/// other leg (docs/kinect.md).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "gaitkin/kinect/camera.hpp"
#include "gaitkin/kinect/image.hpp"
#include "gaitkin/kinect/skeleton.hpp"
#include "gaitkin/subject.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin {

/// What KinectWalkRenderer renders: the walk, the sensor's noise, the skeleton's error and an
/// occlusion.
struct KinectWalkOptions {
  int frames = 30;                        ///< frames over which the pelvis covers the distance
  double rate = 30.0;                     ///< frames per second (the Kinect v2's 30)
  double start_mm = 2600, end_mm = 1700;  ///< pelvis distance from the sensor, first and last
  double stride_s = 1.1;                  ///< duration of one gait cycle
  double camera_height_mm = 750;          ///< sensor above the floor
  double marker_diameter_mm = 12.7;
  double pair_spacing_mm = 50;    ///< centre distance of a landmark's two markers
  double bloom_px = 0.6;          ///< added to the projected marker radius
  double skeleton_error_mm = 20;  ///< Gaussian, per axis, per joint, per frame
  double ir_noise = 0.015;        ///< Gaussian, of the normalised IR
  unsigned seed = 1;              ///< of every random draw (noise, skeleton error)
  /// Occlusion: landmark `occluded` has no visible markers in frames [occl_from, occl_to).
  std::string occluded = "LANK";
  int occl_from = -1, occl_to = -1;
  bool occlude_one = false;  ///< hide only the first marker of the pair (the landmark is unseen)
  /// Stand still at start_mm (a static trial) instead of walking: every joint at 0, the feet
  /// flat, the pelvis at a constant height; end_mm and stride_s are not used.
  bool standing = false;
};

/// The twelve front landmarks, in the order of gaitkin's human marker set.
inline const std::array<const char*, 12> kKinectWalkLandmarks = {
    "RASI", "RTHI", "RKNE", "RTIB", "RANK", "RTOE", "LASI", "LTHI", "LKNE", "LTIB", "LANK", "LTOE"};

/// One rendered frame and its truth (camera frame, mm).
struct RenderedKinectFrame {
  ImageU16 ir, depth;
  KinectSkeletonFrame skeleton;              ///< with the options' joint error
  std::array<Eigen::Vector3d, 12> landmark;  ///< truth: the skin point between the two markers
  std::array<bool, 12> visible{};            ///< false while occluded
  std::array<Eigen::Vector3d, 12> marker_a, marker_b;  ///< marker centres
  /// The sacrum the tracker's estimate from SpineBase assumes (kThesisSacrumOffsetMm behind
  /// and above the true SpineBase): its tracked error is the skeleton's.
  Eigen::Vector3d sacrum;
};

/// Renders a subject walking toward the sensor (see the file comment).
class KinectWalkRenderer {
 public:
  /// A renderer for `cam` (its distortion included) with the options `o`.
  KinectWalkRenderer(const Camera& cam, KinectWalkOptions o) : cam_(cam), o_(o), rng_(o.seed) {
    const auto& K = cam_.intrinsics();
    rays_.resize(static_cast<std::size_t>(K.width) * K.height);
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u) {
        Eigen::Vector2d xy = cam_.undistort(Eigen::Vector2d(u, v));
        if (!xy.allFinite()) {
          // Beyond the fold-over: any ray outward will do for rendering the background.
          xy = normalized_from_pixel(K, Eigen::Vector2d(u, v));
        }
        rays_[static_cast<std::size_t>(v) * K.width + u] = Eigen::Vector3d(xy.x(), xy.y(), 1.0);
      }
  }

  /// The options.
  const KinectWalkOptions& options() const noexcept { return o_; }

  /// Gait-frame point (x forward toward the sensor, y left, z up; floor at z = 0, the pelvis's
  /// start at x = 0) to the camera frame.
  Eigen::Vector3d to_camera(const Eigen::Vector3d& g) const {
    const Eigen::Vector3d cam_pos(o_.start_mm, 0.0, o_.camera_height_mm);
    return gait_frame_in_camera() * (g - cam_pos);
  }

  /// Renders frame `i` (0 <= i < frames); the noise follows the calls, so render frames in
  /// order for a reproducible recording.
  RenderedKinectFrame render(int i) {
    const auto& K = cam_.intrinsics();
    RenderedKinectFrame f;
    const double t = i / o_.rate;
    const double T = o_.stride_s;
    const double progress = o_.frames > 1 && !o_.standing ? double(i) / (o_.frames - 1) : 0.0;
    const double xp = (o_.start_mm - o_.end_mm) * progress;
    const double phase = 2 * kPi * t / T;
    const double zp = o_.standing ? 950 : 950 + 10 * std::sin(2 * phase);
    const double gait = o_.standing ? 0.0 : 1.0;  // scales the joint angles
    // Per side (0 right, 1 left): hip, knee, ankle, foot direction in the gait frame.
    struct Leg {
      Eigen::Vector3d hip, knee, ankle, foot_dir, thigh, shank;
    } leg[2];
    for (int s = 0; s < 2; ++s) {
      const double ph = phase + (s ? kPi : 0.0);
      const double th = gait * rad(10 + 25 * std::sin(ph));
      const double tk = gait * rad(5 + 27.5 * (1 - std::cos(ph + 0.5)));
      const double ta = gait * rad(5 * std::sin(ph + 1));
      const double y = s ? 85.0 : -85.0;
      Leg& L = leg[s];
      L.hip = Eigen::Vector3d(xp, y, zp);
      L.thigh = Eigen::Vector3d(std::sin(th), 0, -std::cos(th));
      L.knee = L.hip + 420 * L.thigh;
      L.shank = Eigen::Vector3d(std::sin(th - tk), 0, -std::cos(th - tk));
      L.ankle = L.knee + 400 * L.shank;
      const Eigen::Vector3d up = -L.shank;
      const Eigen::Vector3d w(std::cos(th - tk), 0, std::sin(th - tk));
      L.foot_dir = std::sin(ta) * up + std::cos(ta) * w;
    }
    // Landmarks (gait frame) and the direction their two markers lie along.
    Eigen::Vector3d lm_g[12], dir_g[12];
    for (int s = 0; s < 2; ++s) {
      const Leg& L = leg[s];
      const double lat = s ? 1.0 : -1.0;
      const Eigen::Vector3d Y(0, lat, 0);
      const int b = s * 6;
      lm_g[b + 0] = L.hip + Eigen::Vector3d(60, 0, 90) + 35 * Y;
      dir_g[b + 0] = Eigen::Vector3d(0, 1, 0);
      lm_g[b + 1] = L.hip + 210 * L.thigh + 70 * Y + Eigen::Vector3d(30, 0, 0);
      dir_g[b + 1] = L.thigh;
      lm_g[b + 2] = L.knee + 55 * Y + Eigen::Vector3d(10, 0, 0);
      dir_g[b + 2] = Eigen::Vector3d(0, 1, 0);
      lm_g[b + 3] = L.knee + 200 * L.shank + 50 * Y + Eigen::Vector3d(20, 0, 0);
      dir_g[b + 3] = L.shank;
      lm_g[b + 4] = L.ankle + 35 * Y;
      dir_g[b + 4] = Eigen::Vector3d(0, 1, 0);
      lm_g[b + 5] = L.ankle + 140 * L.foot_dir + Eigen::Vector3d(0, 0, -45);
      dir_g[b + 5] = Eigen::Vector3d(0, 1, 0);
    }
    // Body capsules (camera frame).
    struct Capsule {
      Eigen::Vector3d a, b;
      double r;
    };
    std::vector<Capsule> caps;
    const auto C = [&](const Eigen::Vector3d& g) { return to_camera(g); };
    caps.push_back({C(leg[0].hip + Eigen::Vector3d(0, 0, 60)),
                    C(leg[1].hip + Eigen::Vector3d(0, 0, 60)), 110});
    caps.push_back(
        {C(Eigen::Vector3d(xp - 20, 0, zp + 150)), C(Eigen::Vector3d(xp - 20, 0, zp + 550)), 150});
    for (int s = 0; s < 2; ++s) {
      caps.push_back({C(leg[s].hip), C(leg[s].knee), 65});
      caps.push_back({C(leg[s].knee), C(leg[s].ankle), 45});
      caps.push_back({C(leg[s].ankle), C(leg[s].ankle + 170 * leg[s].foot_dir), 35});
    }
    // Depth and IR base images.
    f.ir = ImageU16(K.width, K.height);
    f.depth = ImageU16(K.width, K.height);
    ImageF irf(K.width, K.height);
    std::vector<double> zbuf(rays_.size());
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u) {
        const std::size_t k = static_cast<std::size_t>(v) * K.width + u;
        const Eigen::Vector3d& d = rays_[k];
        double z = 4500.0;  // the wall
        bool body = false;
        for (const Capsule& c : caps) {
          const double tz = ray_capsule(d, c.a, c.b, c.r);
          if (tz > 0 && tz < z) {
            z = tz;
            body = true;
          }
        }
        zbuf[k] = z;
        irf(u, v) =
            static_cast<float>(body ? 0.2 : 0.08 + 0.04 * std::sin(0.11 * u) * std::cos(0.07 * v));
      }
    // Landmarks: skin patch, markers.
    const double R = 0.5 * o_.marker_diameter_mm;
    for (int l = 0; l < 12; ++l) {
      const Eigen::Vector3d p = C(lm_g[l]);
      f.landmark[l] = p;
      const bool occluded =
          kKinectWalkLandmarks[l] == o_.occluded && i >= o_.occl_from && i < o_.occl_to;
      f.visible[l] = !occluded;
      // The pair direction in camera coordinates, perpendicular to the viewing ray.
      Eigen::Vector3d t = gait_frame_in_camera() * dir_g[l];
      const Eigen::Vector3d ray = p.normalized();
      t = (t - ray * ray.dot(t)).normalized();
      f.marker_a[l] = p + 0.5 * o_.pair_spacing_mm * t - R * ray;
      f.marker_b[l] = p - 0.5 * o_.pair_spacing_mm * t - R * ray;
      paint_patch(zbuf, p, 25.0);
    }
    for (int l = 0; l < 12; ++l) {
      if (!f.visible[l] && !o_.occlude_one) continue;
      if (f.visible[l]) paint_marker(irf, zbuf, f.marker_a[l], R);
      paint_marker(irf, zbuf, f.marker_b[l], R);
    }
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u) {
        const std::size_t k = static_cast<std::size_t>(v) * K.width + u;
        const double ir = std::clamp(irf(u, v) + o_.ir_noise * gauss(rng_), 0.0, 1.0);
        f.ir(u, v) = static_cast<std::uint16_t>(std::lround(ir * 65535.0));
        const double z = zbuf[k];
        if (z <= 0) {
          f.depth(u, v) = 0;
          continue;
        }
        const double sigma = 1.0 + 1.5 * (z / 3000.0) * (z / 3000.0);
        f.depth(u, v) = static_cast<std::uint16_t>(
            std::clamp<long>(std::lround(z + sigma * gauss(rng_)), 1, 65535));
      }
    // Skeleton.
    f.skeleton.timestamp_s = t;
    f.skeleton.state.fill(TrackingState::Tracked);
    using J = KinectJoint;
    const auto set = [&](J j, const Eigen::Vector3d& g) {
      Eigen::Vector3d p = C(g);
      for (int a = 0; a < 3; ++a) p[a] += o_.skeleton_error_mm * gauss(rng_);
      f.skeleton.position(j) = p;
      f.skeleton.pixel(j) = cam_.project(p);
    };
    const Eigen::Vector3d spine_base(xp - 10, 0, zp + 40);
    f.sacrum = C(spine_base + Eigen::Vector3d(-kThesisSacrumOffsetMm, 0, kThesisSacrumOffsetMm));
    set(J::SpineBase, spine_base);
    set(J::SpineMid, Eigen::Vector3d(xp - 20, 0, zp + 300));
    set(J::SpineShoulder, Eigen::Vector3d(xp - 20, 0, zp + 520));
    set(J::Neck, Eigen::Vector3d(xp - 20, 0, zp + 580));
    set(J::Head, Eigen::Vector3d(xp - 10, 0, zp + 700));
    for (int s = 0; s < 2; ++s) {
      const double y = s ? 1.0 : -1.0;
      const bool left = s == 1;
      set(left ? J::ShoulderLeft : J::ShoulderRight, Eigen::Vector3d(xp - 20, 180 * y, zp + 500));
      set(left ? J::ElbowLeft : J::ElbowRight, Eigen::Vector3d(xp - 20, 200 * y, zp + 220));
      set(left ? J::WristLeft : J::WristRight, Eigen::Vector3d(xp + 20, 210 * y, zp - 20));
      set(left ? J::HandLeft : J::HandRight, Eigen::Vector3d(xp + 30, 210 * y, zp - 80));
      set(left ? J::HandTipLeft : J::HandTipRight, Eigen::Vector3d(xp + 40, 210 * y, zp - 150));
      set(left ? J::ThumbLeft : J::ThumbRight, Eigen::Vector3d(xp + 60, 190 * y, zp - 90));
      set(left ? J::HipLeft : J::HipRight, leg[s].hip);
      set(left ? J::KneeLeft : J::KneeRight, leg[s].knee);
      set(left ? J::AnkleLeft : J::AnkleRight, leg[s].ankle);
      set(left ? J::FootLeft : J::FootRight, leg[s].ankle + 100 * leg[s].foot_dir);
    }
    return f;
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;
  static double rad(double d) { return d * kPi / 180.0; }

  // Distance along the ray (which has z = 1, so the parameter is Z) to a capsule; -1 if none.
  static double ray_capsule(const Eigen::Vector3d& rd, const Eigen::Vector3d& pa,
                            const Eigen::Vector3d& pb, double r) {
    // Inigo Quilez's ray-capsule intersection, origin at the camera.
    const Eigen::Vector3d ba = pb - pa, oa = -pa;
    const double baba = ba.dot(ba), bard = ba.dot(rd), baoa = ba.dot(oa);
    const double rdoa = rd.dot(oa), oaoa = oa.dot(oa), rdrd = rd.dot(rd);
    const double a = baba * rdrd - bard * bard;
    const double b = baba * rdoa - baoa * bard;
    const double c = baba * oaoa - baoa * baoa - r * r * baba;
    double h = b * b - a * c;
    if (h >= 0.0 && a > 0) {
      const double t = (-b - std::sqrt(h)) / a;
      const double y = baoa + t * bard;
      if (y > 0.0 && y < baba) return t;
      const Eigen::Vector3d oc = y <= 0.0 ? oa : Eigen::Vector3d(-pb);
      const double bb = rd.dot(oc), cc = oc.dot(oc) - r * r;
      h = bb * bb - rdrd * cc;
      if (h > 0.0) return (-bb - std::sqrt(h)) / rdrd;
    }
    return -1.0;
  }

  Eigen::Vector2d pixel(const Eigen::Vector3d& p) const { return cam_.project(p); }

  void paint_patch(std::vector<double>& zbuf, const Eigen::Vector3d& p, double radius) const {
    const auto& K = cam_.intrinsics();
    const Eigen::Vector2d c = pixel(p);
    const double rp = radius * K.fx / p.z() + 2;
    for (int v = int(c.y() - rp); v <= int(c.y() + rp); ++v)
      for (int u = int(c.x() - rp); u <= int(c.x() + rp); ++u) {
        if (u < 0 || v < 0 || u >= K.width || v >= K.height) continue;
        const std::size_t k = static_cast<std::size_t>(v) * K.width + u;
        const Eigen::Vector3d q = rays_[k] * p.z();
        if ((q.head<2>() - p.head<2>()).norm() <= radius) zbuf[k] = p.z();
      }
  }

  void paint_marker(ImageF& ir, std::vector<double>& zbuf, const Eigen::Vector3d& m,
                    double R) const {
    const auto& K = cam_.intrinsics();
    const Eigen::Vector2d c = pixel(m);
    if (!c.allFinite()) return;
    const double r = R * K.fx / m.z() + o_.bloom_px;
    for (int v = int(std::floor(c.y() - r - 1)); v <= int(std::ceil(c.y() + r + 1)); ++v)
      for (int u = int(std::floor(c.x() - r - 1)); u <= int(std::ceil(c.x() + r + 1)); ++u) {
        if (u < 0 || v < 0 || u >= K.width || v >= K.height) continue;
        // Coverage by 4 x 4 supersampling.
        int in = 0;
        for (int a = 0; a < 4; ++a)
          for (int b = 0; b < 4; ++b) {
            const double du = u - 0.375 + 0.25 * a - c.x(), dv = v - 0.375 + 0.25 * b - c.y();
            if (du * du + dv * dv <= r * r) ++in;
          }
        if (!in) continue;
        const float cov = in / 16.0f;
        ir(u, v) = ir(u, v) * (1 - cov) + 1.0f * cov;
        zbuf[static_cast<std::size_t>(v) * K.width + u] = 0.0;  // no depth on a retroreflector
      }
  }

  Camera cam_;
  KinectWalkOptions o_;
  std::mt19937 rng_;
  std::vector<Eigen::Vector3d> rays_;
};

/// The truth of rendered frames as a trial at `rate`: the twelve landmarks and SACR (the
/// sacrum of RenderedKinectFrame), NaN while occluded, in mm in the camera frame, or in the
/// gait frame (R_cam_gait^T p, as `gaitkin kinect --frame gait` writes) when `gait_frame`.
inline Trial kinect_walk_truth(const std::vector<RenderedKinectFrame>& frames, double rate,
                               bool gait_frame = false) {
  Trial t;
  const std::size_t n = frames.size();
  for (const char* name : kKinectWalkLandmarks) t.add_point(name, PointKind::Marker, n);
  t.add_point("SACR", PointKind::Marker, n);
  t.rate = rate;
  t.first_frame = 0;
  const Eigen::Matrix3d G = gait_frame_in_camera();
  const auto out = [&](const Eigen::Vector3d& p) {
    return gait_frame ? Eigen::Vector3d(G.transpose() * p) : p;
  };
  for (std::size_t f = 0; f < n; ++f) {
    for (std::size_t l = 0; l < kKinectWalkLandmarks.size(); ++l)
      t.point(f, l) = frames[f].visible[l]
                          ? out(frames[f].landmark[l])
                          : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    t.point(f, kKinectWalkLandmarks.size()) = out(frames[f].sacrum);
  }
  return t;
}

/// A tracking run scored against the renderer's truth, landmark-frame by landmark-frame: the
/// figures of docs/kinect.md and the acceptance of issue 20.
struct KinectTrackingScore {
  int visible = 0;          ///< landmark-frames visible in the rendering
  int tracked = 0;          ///< of those, estimated within 25 mm of their truth
  int beyond = 0;           ///< estimated beyond 25 mm of their truth (false positives)
  int swaps = 0;            ///< estimated nearer another landmark's truth than their own
  int occluded = 0;         ///< landmark-frames hidden in the rendering
  int occluded_nan = 0;     ///< of those, left NaN (not seen) by the tracker
  double err_sum_mm = 0.0;  ///< 3-D error summed over the tracked ones
  double err_max_mm = 0.0;  ///< and its largest value
  /// Tracked of the visible ones (0 without a visible one).
  double rate() const { return visible ? double(tracked) / visible : 0.0; }
  /// Mean 3-D error of the tracked ones (mm; NaN without one).
  double mean_mm() const {
    return tracked ? err_sum_mm / tracked : std::numeric_limits<double>::quiet_NaN();
  }
  /// Scores landmark `k` (kKinectWalkLandmarks order) of one frame: `seen`, at `p` (camera
  /// frame, mm), against the frame's truth.
  void add(const RenderedKinectFrame& truth, std::size_t k, bool seen, const Eigen::Vector3d& p) {
    if (!truth.visible[k]) {
      ++occluded;
      occluded_nan += !seen;
      return;
    }
    ++visible;
    if (!seen) return;
    const double e = (p - truth.landmark[k]).norm();
    for (std::size_t j = 0; j < truth.landmark.size(); ++j)
      if (j != k && (p - truth.landmark[j]).norm() < e) {
        ++swaps;
        break;
      }
    if (e > 25.0) {
      ++beyond;
      return;
    }
    ++tracked;
    err_sum_mm += e;
    err_max_mm = std::max(err_max_mm, e);
  }
  /// Issue 20's acceptance: at least 95 % tracked, mean error within 3 mm, no swap, NaN in
  /// every occluded landmark-frame; and no estimate beyond 25 mm of its truth.
  bool meets_acceptance() const {
    return rate() >= 0.95 && mean_mm() <= 3.0 && swaps == 0 && beyond == 0 &&
           occluded_nan == occluded;
  }
};

/// The rendered subject's Plug-in-Gait measurements (mm): leg length 910 (ASIS 1040 mm above
/// the floor at mid-stance, malleolus 130), inter-ASIS 240, knee width 110 and ankle width 70
/// (the KNE and ANK landmarks sit 55 and 35 mm lateral of the joint centres), marker diameter
/// 0 (the landmarks are skin points, not marker centres), body mass 70 kg, height 1750.
inline SubjectMeasurements kinect_walk_subject() {
  SubjectMeasurements m;
  namespace M = measurement;
  for (const char* k : {M::kLeftLegLength, M::kRightLegLength}) m.set(k, 910.0);
  for (const char* k : {M::kLeftKneeWidth, M::kRightKneeWidth}) m.set(k, 110.0);
  for (const char* k : {M::kLeftAnkleWidth, M::kRightAnkleWidth}) m.set(k, 70.0);
  m.set(M::kInterAsisDistance, 240.0);
  m.set(M::kMarkerDiameter, 0.0);
  m.set(M::kBodymass, 70.0);
  m.set(M::kHeight, 1750.0);
  return m;
}

}  // namespace gaitkin
