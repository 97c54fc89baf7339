/// @file kinect/ir_tracking.hpp
/// Retroreflective markers tracked with a single Kinect v2 (thesis chapters 3-4): IR blobs in
/// skeleton-guided search domains, depth sampled around them (skipping the invalid zero depth
/// a time-of-flight sensor returns on a retroreflector, with a ring fallback), virtual markers
/// at the midpoint of two adjacent markers with the depth of the skin between them, and
/// frame-to-frame labelling that loses a marker (NaN) rather than swapping labels.
///
/// Search domains are data (MarkerSet, readable from DOMAINS.csv by io/kinect_recording.hpp):
/// each landmark's centre is a linear expression in the skeleton joints' depth-image pixels,
/// e.g. the thesis's RASI centre (x_HPR, (y_HPR + y_SPM) / 2) is u = "u(HipRight)",
/// v = "0.5*v(HipRight)+0.5*v(SpineMid)". Presets: the thesis's human and humanoid domains
/// (4.2.2, 4.2.3) and gaitkin's default human set (domains sized in millimetres and converted
/// by depth, offset toward the marker's side, and prediction from each landmark's own history
/// first). docs/kinect.md explains the choices and the figures behind them.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/kinect/camera.hpp"
#include "gaitkin/kinect/image.hpp"
#include "gaitkin/kinect/skeleton.hpp"

namespace gaitkin {

// ---- depth sampling ----------------------------------------------------------------------

/// Where a marker's depth comes from (thesis 3.2.1, 4.2.3).
struct DepthSampling {
  double disk_radius_px = 3.0;  ///< mean of the valid depth pixels within this radius
  double ring_width_px = 2.0;   ///< fallback: the ring just outside the blob, this wide
};

/// Mean of the valid (non-zero) depth pixels whose centres lie within `disk_radius_px` of
/// `centre`; when there is none, the mean over the ring of pixels between `blob_radius_px` + 1
/// and `blob_radius_px` + 1 + `ring_width_px` (the skin just outside a marker whose own depth
/// is invalid). NaN when both are empty. Depth in the image's unit (mm for the Kinect).
inline double sample_depth(const ImageU16& depth, const Eigen::Vector2d& centre,
                           double blob_radius_px, const DepthSampling& s = {}) {
  if (!centre.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  const auto mean_in = [&](double r_in, double r_out) {
    const int u0 = static_cast<int>(std::floor(centre.x() - r_out));
    const int u1 = static_cast<int>(std::ceil(centre.x() + r_out));
    const int v0 = static_cast<int>(std::floor(centre.y() - r_out));
    const int v1 = static_cast<int>(std::ceil(centre.y() + r_out));
    double sum = 0.0;
    int n = 0;
    for (int v = std::max(v0, 0); v <= std::min(v1, depth.height() - 1); ++v)
      for (int u = std::max(u0, 0); u <= std::min(u1, depth.width() - 1); ++u) {
        const double du = u - centre.x(), dv = v - centre.y();
        const double r2 = du * du + dv * dv;
        if (r2 > r_out * r_out || r2 <= r_in * r_in) continue;
        const std::uint16_t d = depth(u, v);
        if (d == 0) continue;
        sum += d;
        ++n;
      }
    return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
  };
  const double disk = mean_in(-1.0, s.disk_radius_px);
  if (std::isfinite(disk)) return disk;
  const double r0 = blob_radius_px + 1.0;
  return mean_in(r0, r0 + s.ring_width_px);
}

// ---- search domains as data --------------------------------------------------------------

/// A linear expression in skeleton pixels: constant + sum of coef * u(joint) or coef * v(joint).
struct PixelExpr {
  struct Term {
    KinectJoint joint = KinectJoint::SpineBase;
    int axis = 0;  ///< 0: u (column), 1: v (row)
    double coef = 1.0;
  };
  std::vector<Term> terms;
  double constant = 0.0;

  /// Value on a skeleton frame; NaN when a joint it uses is not tracked or NaN.
  double eval(const KinectSkeletonFrame& f) const {
    double x = constant;
    for (const Term& t : terms) {
      if (f.joint_state(t.joint) == TrackingState::NotTracked)
        return std::numeric_limits<double>::quiet_NaN();
      x += t.coef * f.pixel(t.joint)[t.axis];
    }
    return x;
  }
  /// The expression in the syntax parse_pixel_expr() reads.
  std::string to_string() const {
    std::string s;
    for (const Term& t : terms) {
      if (!s.empty()) s += t.coef < 0 ? "-" : "+";
      if (s.empty() && t.coef < 0) s += "-";
      const double a = std::abs(t.coef);
      if (a != 1.0) s += detail::concat(a, "*");
      s += std::string(t.axis ? "v(" : "u(") + gaitkin::to_string(t.joint) + ")";
    }
    if (constant != 0.0 || s.empty())
      s += (s.empty() || constant < 0) ? detail::concat(constant) : detail::concat("+", constant);
    return s;
  }
};

/// Parses "0.5*v(HipRight)+0.5*v(SpineMid)", "u(HandTipRight)-u(ShoulderLeft)+u(ShoulderRight)",
/// "v(FootRight)+12": terms separated by + or -, each `[number*]u(Joint)`, `[number*]v(Joint)`
/// or a number; blanks ignored. Throws InvalidArgument naming the problem.
inline PixelExpr parse_pixel_expr(const std::string& text) {
  std::string s;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) s.push_back(c);
  const auto fail = [&](const std::string& why) -> PixelExpr {
    throw InvalidArgument("search-domain expression '" + text + "': " + why);
  };
  if (s.empty()) return fail("expected terms like 0.5*v(HipRight), got nothing");
  PixelExpr e;
  std::size_t i = 0;
  while (i < s.size()) {
    double sign = 1.0;
    if (s[i] == '+' || s[i] == '-') {
      sign = s[i] == '-' ? -1.0 : 1.0;
      ++i;
    } else if (i != 0) {
      return fail("expected + or - between terms");
    }
    double coef = 1.0;
    bool have_number = false;
    if (i < s.size() && (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.')) {
      const char* begin = s.c_str() + i;
      char* end = nullptr;
      coef = std::strtod(begin, &end);
      if (end == begin) return fail("a malformed number");
      i += static_cast<std::size_t>(end - begin);
      have_number = true;
    }
    if (have_number && (i >= s.size() || s[i] == '+' || s[i] == '-')) {
      e.constant += sign * coef;
      continue;
    }
    if (have_number) {
      if (s[i] != '*') return fail("expected * after a coefficient");
      ++i;
    }
    if (i + 2 > s.size() || (s[i] != 'u' && s[i] != 'v') || s[i + 1] != '(')
      return fail("expected u(Joint) or v(Joint)");
    const int axis = s[i] == 'v' ? 1 : 0;
    const auto close = s.find(')', i + 2);
    if (close == std::string::npos) return fail("a missing ')'");
    PixelExpr::Term t;
    t.axis = axis;
    t.coef = sign * coef;
    t.joint = kinect_joint_from_string(s.substr(i + 2, close - i - 2));
    e.terms.push_back(t);
    i = close + 1;
  }
  return e;
}

/// Shape of a search domain.
enum class DomainShape {
  Circle,     ///< a disk
  LowerHalf,  ///< the lower half-disk (rows v >= the centre's), the thesis's toe domain
};

/// One landmark's search domain and how it is measured.
struct LandmarkDomain {
  std::string name;       ///< output label, e.g. "RASI"
  bool pair = true;       ///< true: a virtual marker between two adjacent markers; false: one
  PixelExpr u, v;         ///< centre from the skeleton (depth-image pixels)
  double radius_px = 0;   ///< radius in pixels (used when radius_mm is 0)
  double radius_mm = 0;   ///< radius in mm, converted by the depth of `depth_joint` (wins if > 0)
  double lateral_mm = 0;  ///< centre offset toward the subject's left (negative: right), mm
  DomainShape shape = DomainShape::Circle;
  KinectJoint depth_joint = KinectJoint::SpineBase;  ///< depth for mm -> px conversions
  /// An anatomical order (empty: none): this landmark lies at least `in_front_mm` anterior
  /// of the landmark named here (the toe of its own side's ankle). With the subject walking
  /// toward the sensor "anterior" is nearer (smaller depth), walking away farther
  /// (TrackerOptions::walking). The tracker never reports the two in the other order: an
  /// assignment that would is re-solved for the two together, else the landmark is lost.
  std::string in_front_of;
  double in_front_mm = 0;
};

/// A named list of landmark domains.
struct MarkerSet {
  std::string name;
  std::vector<LandmarkDomain> landmarks;
};

namespace detail {
inline LandmarkDomain domain(const char* name, bool pair, const char* u, const char* v,
                             double radius_px, double radius_mm, double lateral_mm,
                             DomainShape shape, KinectJoint depth_joint) {
  LandmarkDomain d;
  d.name = name;
  d.pair = pair;
  d.u = parse_pixel_expr(u);
  d.v = parse_pixel_expr(v);
  d.radius_px = radius_px;
  d.radius_mm = radius_mm;
  d.lateral_mm = lateral_mm;
  d.shape = shape;
  d.depth_joint = depth_joint;
  return d;
}
// The thesis's human domains (4.2.2) for one side, "Right" or "Left"; `mm` selects gaitkin's
// millimetre radii and lateral offsets instead of the thesis's pixel radii.
inline void human_side(MarkerSet& m, bool right, bool mm) {
  const std::string S = right ? "Right" : "Left";
  const std::string P = right ? "R" : "L";
  const double side = right ? -1.0 : 1.0;  // lateral = toward the subject's own side
  const auto j = [&](const char* a, const std::string& joint) {
    return std::string(a) + "(" + joint + ")";
  };
  const std::string hip = "Hip" + S, knee = "Knee" + S, ankle = "Ankle" + S, foot = "Foot" + S;
  struct Row {
    const char* name;
    std::string u, v;
    double r_px, r_mm, lat_mm;
    DomainShape shape;
    std::string depth_joint;
  };
  const Row rows[] = {
      {"ASI", j("u", hip), "0.5*" + j("v", hip) + "+0.5*v(SpineMid)", 20, 80, 20,
       DomainShape::Circle, hip},
      {"THI", j("u", knee), "0.5*" + j("v", knee) + "+0.5*" + j("v", hip), 20, 90, 70,
       DomainShape::Circle, knee},
      {"KNE", j("u", knee), j("v", knee), 15, 70, 55, DomainShape::Circle, knee},
      {"TIB", j("u", ankle), "0.5*" + j("v", ankle) + "+0.5*" + j("v", knee), 15, 90, 50,
       DomainShape::Circle, ankle},
      {"ANK", j("u", ankle), j("v", ankle), 10, 90, 35, DomainShape::Circle, ankle},
      {"TOE", j("u", foot), j("v", foot), 15, 90, 0, DomainShape::LowerHalf, foot},
  };
  const std::size_t first = m.landmarks.size();
  for (const Row& r : rows) {
    // gaitkin's ASIS centre: 0.7 hip + 0.3 SpineMid rows, about 80-90 mm above the hip joint
    // where the ASIS is, instead of the thesis's midway (about 150 mm above).
    const std::string v =
        mm && std::string(r.name) == "ASI" ? "0.7*" + j("v", hip) + "+0.3*v(SpineMid)" : r.v;
    LandmarkDomain d =
        domain((P + r.name).c_str(), true, r.u.c_str(), v.c_str(), r.r_px, mm ? r.r_mm : 0.0,
               mm ? side * r.lat_mm : 0.0,
               mm && r.shape == DomainShape::LowerHalf ? DomainShape::Circle : r.shape,
               kinect_joint_from_string(r.depth_joint));
    m.landmarks.push_back(d);
  }
  // gaitkin's set: the toe pair lies in front of the ankle pair (the renderer's and a real
  // foot's: about 140 mm at foot flat, 70 mm at toe off with the foot 60 deg down), so the
  // two are never reported the other way round when the skeleton's foot joint is off by
  // more than their spacing (docs/kinect.md, "Larger skeleton errors").
  if (mm) {
    LandmarkDomain& toe = m.landmarks[first + 5];
    toe.in_front_of = P + "ANK";
    toe.in_front_mm = 40.0;
  }
}
}  // namespace detail

/// The thesis's human search domains (4.2.2), exactly: circles around (x_HPR, (y_HPR +
/// y_SPM)/2) radius 20 px for RASI, (x_KR, (y_KR + y_HPR)/2) 20 px for RTHI, (x_KR, y_KR) 15 px
/// for RKNE, (x_AR, (y_AR + y_KR)/2) 15 px for RTIB, (x_AR, y_AR) 10 px for RANK, the lower
/// half-circle of 15 px at (x_FR, y_FR) for RTOE; mirrored for the left side. All pairs.
inline MarkerSet thesis_human_marker_set() {
  MarkerSet m;
  m.name = "thesis-human";
  detail::human_side(m, true, false);
  detail::human_side(m, false, false);
  return m;
}

/// gaitkin's default human set: the thesis's centres, but radii in millimetres converted by
/// the depth of the nearest joint (ASI 80, THI 90, KNE 70, TIB 90, ANK 90, TOE 90 mm, the toe
/// a full circle) and centres moved toward the side the marker sits on (ASI 20, THI 70,
/// KNE 55, TIB 50, ANK 35 mm lateral), and each toe at least 40 mm in front of its ankle
/// (LandmarkDomain::in_front_of). Used with prediction (TrackerOptions::predict).
inline MarkerSet gaitkin_human_marker_set() {
  MarkerSet m;
  m.name = "human";
  detail::human_side(m, true, true);
  detail::human_side(m, false, true);
  return m;
}

/// The thesis's humanoid domains (4.2.3): ten single markers placed from the skeleton of a
/// person standing beside the robot, with L1 = x_SHL - x_SHR, L2 = x_SHL - x_SPM,
/// L3 = x_HPL - x_HPR; radii 20 (upper body), 10 (left leg) and 8 px (left foot). Names:
/// UB1-UB3 (u1-u3), LHIP, LTHI, LKNE, LTIB, LANK (u4-u8), LFT1, LFT2 (u9, u10). The thesis's
/// pixels are the SDK's mirrored ones: its x differences change sign in gaitkin's pixels, so
/// u10's row y_FR - L3 becomes v(FootRight) + u(HipLeft) - u(HipRight) (docs/kinect.md).
inline MarkerSet thesis_humanoid_marker_set() {
  using detail::domain;
  const auto C = DomainShape::Circle;
  const KinectJoint SB = KinectJoint::SpineBase;
  MarkerSet m;
  m.name = "humanoid";
  m.landmarks = {
      domain("UB1", false, "u(HandTipRight)-u(ShoulderLeft)+u(ShoulderRight)", "v(ShoulderRight)",
             20, 0, 0, C, SB),
      domain("UB2", false, "u(HandTipRight)", "v(ShoulderLeft)", 20, 0, 0, C, SB),
      domain("UB3", false, "u(HandTipRight)-u(ShoulderLeft)+u(SpineMid)", "v(SpineMid)", 20, 0, 0,
             C, SB),
      domain("LHIP", false, "u(HandTipRight)", "v(HipRight)", 10, 0, 0, C, SB),
      domain("LTHI", false, "u(HandTipRight)", "0.5*v(KneeRight)+0.5*v(HipRight)", 10, 0, 0, C, SB),
      domain("LKNE", false, "u(HandTipRight)", "v(KneeRight)", 10, 0, 0, C, SB),
      domain("LTIB", false, "u(HandTipRight)", "0.5*v(AnkleRight)+0.5*v(KneeRight)", 10, 0, 0, C,
             SB),
      domain("LANK", false, "u(HandTipRight)", "v(AnkleRight)", 10, 0, 0, C, SB),
      domain("LFT1", false, "u(HandTipRight)", "v(FootRight)", 8, 0, 0, C, SB),
      domain("LFT2", false, "u(HandTipRight)", "v(FootRight)+u(HipLeft)-u(HipRight)", 8, 0, 0, C,
             SB),
  };
  return m;
}

// ---- tracking ----------------------------------------------------------------------------

/// How the binary image is cleaned before components are labelled.
enum class Morphology {
  /// No erosion: specks are removed by the blob filter's minimum area instead, so that a
  /// 12.7 mm marker 2-3 px wide at 2-3 m survives. gaitkin's default.
  SizeAware,
  /// The thesis's 3x3 erosion then dilation (opening); erases markers narrower than 3 px.
  Opening3x3,
};

/// Where blobs are looked for.
enum class SearchMode {
  Domains,     ///< only inside the search domains (the thesis's speed-up)
  WholeImage,  ///< the whole image, then blobs are assigned to domains
};

/// What must lie inside a pair landmark's search domain.
enum class DomainTest {
  Midpoint,  ///< the midpoint of the pair (the landmark): the radius bounds the landmark
  Markers,   ///< both markers (the thesis: "every two adjacent markers" in the domain)
};

/// Options of IrTracker.
struct TrackerOptions {
  DomainTest domain_test = DomainTest::Midpoint;
  float alpha = 0.5f;      ///< threshold on the normalised IR image (thesis: alpha > 0.5)
  float white = 65535.0f;  ///< raw IR value of full brightness
  Morphology morphology = Morphology::SizeAware;
  BlobFilter blob_filter{1, 400, 0.0};
  SearchMode search = SearchMode::Domains;
  DepthSampling depth;
  double pair_spacing_mm = 50.0;    ///< centre distance of a landmark's two markers
  double pair_tolerance = 0.45;     ///< accepted: spacing (1 +/- tolerance)
  bool predict = true;              ///< search first around the prediction from own history
  bool use_velocity = true;         ///< constant-velocity prediction (else the last position)
  double predict_radius_mm = 40.0;  ///< radius of the prediction domain
  double max_jump_mm = 80.0;  ///< largest accepted distance from the prediction / last position
  int max_coast_frames = 3;   ///< frames a landmark may be lost and still be predicted
  /// Depth agreement with the skeleton: a candidate's cost grows by |Z - Z_joint| / this
  /// (0: unused), where Z_joint is the depth of the joints of the domain's row expression,
  /// weighted as there (else of its `depth_joint`); it tells apart
  /// landmarks that overlap in the image but not in depth (an ankle and the toe in front).
  double skeleton_depth_scale_mm = 100.0;
  /// Candidates farther than this from the skeleton joint's depth are rejected (0: no test).
  double max_skeleton_depth_mm = 150.0;
  double depth_offset_mm = 0.0;  ///< added to the sampled depth (e.g. the marker radius)
  Undistortion undistortion = Undistortion::Exact;
  /// The subject's walking direction: which way "anterior" points for the landmark order
  /// of LandmarkDomain::in_front_of (toward: nearer the sensor).
  WalkingDirection walking = WalkingDirection::TowardCamera;

  /// The thesis's method: 3x3 opening, its pixel domains every frame, nearest previous
  /// position within the maximum jump, no prediction.
  static TrackerOptions thesis() {
    TrackerOptions o;
    o.morphology = Morphology::Opening3x3;
    o.domain_test = DomainTest::Markers;
    o.skeleton_depth_scale_mm = 0.0;
    o.max_skeleton_depth_mm = 0.0;
    o.predict = false;
    o.use_velocity = false;
    return o;
  }
};

/// One landmark in one frame.
struct TrackedLandmark {
  bool seen = false;       ///< found (both markers of a pair) with a valid depth
  bool predicted = false;  ///< found in its prediction domain (else in the skeleton's)
  Eigen::Vector2d uv = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d p_cam = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double depth_mm = std::numeric_limits<double>::quiet_NaN();
};

/// Tracks a marker set frame by frame (workspace reused; per frame only the blob and candidate
/// lists grow, and they keep their capacity).
class IrTracker {
 public:
  /// A tracker for `set` seen by `camera`. Throws InvalidArgument for an empty set.
  IrTracker(const Camera& camera, MarkerSet set, TrackerOptions options = {})
      : camera_(camera), set_(std::move(set)), opt_(options) {
    if (set_.landmarks.empty())
      detail::throw_expected("IrTracker marker set", "at least one landmark", "none");
    history_.resize(set_.landmarks.size());
    out_.resize(set_.landmarks.size());
    for (std::size_t i = 0; i < set_.landmarks.size(); ++i) {
      const LandmarkDomain& L = set_.landmarks[i];
      if (L.in_front_of.empty()) continue;
      std::size_t rear = set_.landmarks.size();
      for (std::size_t j = 0; j < set_.landmarks.size(); ++j)
        if (j != i && set_.landmarks[j].name == L.in_front_of) rear = j;
      if (rear == set_.landmarks.size())
        detail::throw_expected("IrTracker landmark " + L.name + " in_front_of",
                               "another landmark of the set", "'" + L.in_front_of + "'");
      if (!(L.in_front_mm >= 0))
        detail::throw_expected("IrTracker landmark " + L.name + " in_front_mm", "a distance >= 0",
                               detail::concat(L.in_front_mm));
      orders_.push_back({i, rear, L.in_front_mm});
    }
  }

  /// The marker set.
  const MarkerSet& marker_set() const noexcept { return set_; }
  /// The options.
  const TrackerOptions& options() const noexcept { return opt_; }
  /// Forgets every landmark's history.
  void reset() {
    for (auto& h : history_) h = History{};
    frame_ = -1;
  }
  /// Blobs found in the last frame.
  const std::vector<Blob>& blobs() const noexcept { return blobs_; }

  /// Tracks one frame: IR and depth images (same size as the camera's) and the skeleton.
  /// Returns one entry per landmark, in the marker set's order.
  const std::vector<TrackedLandmark>& track(const ImageU16& ir, const ImageU16& depth,
                                            const KinectSkeletonFrame& skeleton) {
    const CameraIntrinsics& K = camera_.intrinsics();
    detail::check_size("IrTracker IR image width", K.width, ir.width());
    detail::check_size("IrTracker IR image height", K.height, ir.height());
    detail::check_size("IrTracker depth image width", K.width, depth.width());
    detail::check_size("IrTracker depth image height", K.height, depth.height());
    ++frame_;
    depth_ = &depth;
    const std::size_t n = set_.landmarks.size();
    norm_.resize(ir.width(), ir.height());
    mask_.resize(ir.width(), ir.height());
    tmp_.resize(ir.width(), ir.height());
    pred_.assign(n, Domain{});
    skel_.assign(n, Domain{});
    // Image direction of the subject's left (from the hips), for lateral offsets.
    Eigen::Vector2d left =
        skeleton.pixel(KinectJoint::HipLeft) - skeleton.pixel(KinectJoint::HipRight);
    left = left.allFinite() && left.norm() > 0 ? Eigen::Vector2d(left.normalized())
                                               : Eigen::Vector2d(1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const LandmarkDomain& L = set_.landmarks[i];
      skel_[i] = skeleton_domain(L, skeleton, left);
      if (opt_.predict) pred_[i] = prediction_domain(i);
      pred_[i].expected_z = skel_[i].expected_z;
    }
    // Blobs: in the union of the domains' boxes (merged where they overlap), or everywhere.
    blobs_.clear();
    rects_.clear();
    if (opt_.search == SearchMode::WholeImage) {
      rects_.push_back(full_rect(ir));
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        add_rect(pred_[i]);
        add_rect(skel_[i]);
      }
      merge_rects();
    }
    for (const PixelRect& r : rects_) process_rect(ir, r);
    // Candidates, then a greedy exclusive assignment by cost: predictions first, then the
    // skeleton's domains for the landmarks still unassigned.
    used_.assign(blobs_.size(), 0);
    for (std::size_t i = 0; i < n; ++i) out_[i] = TrackedLandmark{};
    assign(pred_, true);
    assign(skel_, false);
    for (std::size_t i = 0; i < n; ++i) {
      if (!out_[i].seen) continue;
      History& h = history_[i];
      h.p0 = h.p1;
      h.f0 = h.f1;
      h.p1 = out_[i].p_cam;
      h.f1 = frame_;
    }
    return out_;
  }

 private:
  struct Domain {
    bool valid = false;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double radius = 0.0;
    DomainShape shape = DomainShape::Circle;
    double depth_mm = 0.0;      // for mm -> px conversions
    Eigen::Vector3d reference;  // expected 3-D position for the jump test (NaN: none)
    double expected_z = std::numeric_limits<double>::quiet_NaN();  // skeleton joint depth
  };
  struct History {
    Eigen::Vector3d p0 = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    Eigen::Vector3d p1 = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    long f0 = -1000000, f1 = -1000000;
  };
  struct Candidate {
    double cost;
    std::size_t landmark;
    int a, b;  // blob indices (b = -1 for a single marker)
    TrackedLandmark result;
  };

  double px_per_mm(double depth_mm) const { return camera_.intrinsics().fx / depth_mm; }

  Domain skeleton_domain(const LandmarkDomain& L, const KinectSkeletonFrame& f,
                         const Eigen::Vector2d& left) const {
    Domain d;
    d.centre = Eigen::Vector2d(L.u.eval(f), L.v.eval(f));
    const double z = f.position(L.depth_joint).z();
    const bool need_depth = L.radius_mm > 0 || L.lateral_mm != 0;
    if (!d.centre.allFinite() || (need_depth && !(z > 0))) return d;
    d.depth_mm = z > 0 ? z : 2000.0;
    // Expected depth: the joints of the row expression, weighted as there (the tibia domain
    // between ankle and knee expects their mean depth); else the depth joint's.
    double wz = 0.0, w = 0.0;
    for (const PixelExpr::Term& t : L.v.terms)
      if (t.coef > 0) {
        wz += t.coef * f.position(t.joint).z();
        w += t.coef;
      }
    d.expected_z = w > 0 && std::isfinite(wz / w) ? wz / w : z > 0 ? z : d.expected_z;
    d.radius = L.radius_mm > 0 ? L.radius_mm * px_per_mm(z) : L.radius_px;
    if (L.lateral_mm != 0) d.centre += left * (L.lateral_mm * px_per_mm(z));
    d.shape = L.shape;
    d.reference = reference_position(history_[&L - set_.landmarks.data()], true);
    d.valid = d.radius > 0;
    return d;
  }

  // The expected position from the landmark's own history (NaN when it has none recent).
  // `strict` (the jump test of a skeleton-domain recovery): only a constant-velocity
  // prediction one frame ahead counts, so that a stale position never blocks a recovery.
  Eigen::Vector3d reference_position(const History& h, bool strict = false) const {
    const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    const long gap = frame_ - h.f1;
    if (gap > opt_.max_coast_frames + 1 || !h.p1.allFinite()) return nan;
    if (!opt_.use_velocity) return gap == 1 ? h.p1 : nan;
    const bool velocity = h.f1 - h.f0 <= 2 && h.p0.allFinite();
    if (strict && !(velocity && gap == 1)) return nan;
    if (velocity) return h.p1 + (h.p1 - h.p0) * (double(gap) / double(h.f1 - h.f0));
    return h.p1;
  }

  Domain prediction_domain(std::size_t i) const {
    Domain d;
    const Eigen::Vector3d p = reference_position(history_[i]);
    if (!p.allFinite() || !(p.z() > 0)) return d;
    d.centre = camera_.project(p);
    if (!d.centre.allFinite()) return d;
    d.depth_mm = p.z();
    d.radius = opt_.predict_radius_mm * px_per_mm(p.z());
    d.reference = p;
    d.valid = true;
    return d;
  }

  void add_rect(const Domain& d) {
    if (!d.valid) return;
    const int pad = 2;  // markers straddling the border are still whole
    PixelRect r{static_cast<int>(std::floor(d.centre.x() - d.radius)) - pad,
                static_cast<int>(
                    std::floor(d.centre.y() - (d.shape == DomainShape::LowerHalf ? 0 : d.radius))) -
                    pad,
                static_cast<int>(std::ceil(d.centre.x() + d.radius)) + pad + 1,
                static_cast<int>(std::ceil(d.centre.y() + d.radius)) + pad + 1};
    r = r.clipped(mask_.width(), mask_.height());
    if (!r.empty()) rects_.push_back(r);
  }

  void merge_rects() {
    bool merged = true;
    while (merged) {
      merged = false;
      for (std::size_t a = 0; a < rects_.size() && !merged; ++a)
        for (std::size_t b = a + 1; b < rects_.size(); ++b)
          if (rects_[a].overlaps(rects_[b])) {
            rects_[a] = rects_[a].united(rects_[b]);
            rects_.erase(rects_.begin() + static_cast<long>(b));
            merged = true;
            break;
          }
    }
  }

  void process_rect(const ImageU16& ir, const PixelRect& r) {
    normalize_ir(ir, norm_, r, opt_.white);
    threshold(norm_, opt_.alpha, mask_, r);
    if (opt_.morphology == Morphology::Opening3x3) {
      erode3x3(mask_, tmp_, r);
      dilate3x3(tmp_, mask_, r);
    }
    detector_.find(mask_, norm_, r, opt_.blob_filter, blobs_);
  }

  static bool inside(const Domain& d, const Eigen::Vector2d& p) {
    const Eigen::Vector2d q = p - d.centre;
    if (q.squaredNorm() > d.radius * d.radius) return false;
    return d.shape != DomainShape::LowerHalf || q.y() >= 0.0;
  }

  // Measures a candidate: pixel, depth and 3-D point; false when it fails a test.
  bool measure(const Domain& d, bool pair, int a, int b, TrackedLandmark& t) const {
    const Blob& A = blobs_[static_cast<std::size_t>(a)];
    Eigen::Vector2d uv = A.centroid_weighted;
    double blob_r = A.equivalent_radius();
    Eigen::Vector2d xy;
    if (pair) {
      const Blob& B = blobs_[static_cast<std::size_t>(b)];
      const double sep = (A.centroid_weighted - B.centroid_weighted).norm();
      const double expected = opt_.pair_spacing_mm * px_per_mm(d.depth_mm);
      if (sep < (1.0 - opt_.pair_tolerance) * expected ||
          sep > (1.0 + opt_.pair_tolerance) * expected)
        return false;
      uv = 0.5 * (A.centroid_weighted + B.centroid_weighted);
      blob_r = 0.5 * sep + std::max(A.equivalent_radius(), B.equivalent_radius());
      // The midpoint of the two markers' rays, each undistorted exactly.
      xy = 0.5 * (camera_.undistort(A.centroid_weighted, opt_.undistortion) +
                  camera_.undistort(B.centroid_weighted, opt_.undistortion));
    } else {
      xy = camera_.undistort(uv, opt_.undistortion);
    }
    if (!xy.allFinite()) return false;
    const double z = sample_depth(*depth_, uv, pair ? 0.0 : blob_r, opt_.depth);
    if (!(z > 0)) return false;
    const double zc = z + opt_.depth_offset_mm;
    t.uv = uv;
    t.depth_mm = zc;
    t.p_cam = Eigen::Vector3d(zc * xy.x(), zc * xy.y(), zc);
    if (d.reference.allFinite() && (t.p_cam - d.reference).norm() > opt_.max_jump_mm) return false;
    if (opt_.max_skeleton_depth_mm > 0 && std::isfinite(d.expected_z) &&
        std::abs(zc - d.expected_z) > opt_.max_skeleton_depth_mm)
      return false;
    t.seen = true;
    return true;
  }

  double depth_cost(const Domain& d, const TrackedLandmark& t) const {
    if (!(opt_.skeleton_depth_scale_mm > 0) || !std::isfinite(d.expected_z)) return 0.0;
    return std::abs(t.depth_mm - d.expected_z) / opt_.skeleton_depth_scale_mm;
  }

  void assign(const std::vector<Domain>& domains, bool predicted) {
    cands_.clear();
    for (std::size_t i = 0; i < domains.size(); ++i) {
      const Domain& d = domains[i];
      if (!d.valid || out_[i].seen) continue;
      const bool pair = set_.landmarks[i].pair;
      inside_.clear();
      // Blobs that may belong: inside the domain, or (midpoint test) near enough that the
      // midpoint of a pair can be.
      Domain reach = d;
      if (pair && opt_.domain_test == DomainTest::Midpoint) {
        reach.radius +=
            0.5 * (1.0 + opt_.pair_tolerance) * opt_.pair_spacing_mm * px_per_mm(d.depth_mm);
        reach.shape = DomainShape::Circle;
      }
      for (std::size_t k = 0; k < blobs_.size(); ++k)
        if (!used_[k] && inside(reach, blobs_[k].centroid_weighted)) inside_.push_back(int(k));
      for (std::size_t x = 0; x < inside_.size(); ++x) {
        if (!pair) {
          Candidate c{0, i, inside_[x], -1, {}};
          if (!measure(d, false, c.a, -1, c.result) || !fits_order(i, c.result)) continue;
          c.cost = (c.result.uv - d.centre).norm() / d.radius + depth_cost(d, c.result);
          cands_.push_back(c);
          continue;
        }
        for (std::size_t y = x + 1; y < inside_.size(); ++y) {
          Candidate c{0, i, inside_[x], inside_[y], {}};
          if (!measure(d, true, c.a, c.b, c.result) || !fits_order(i, c.result)) continue;
          if (opt_.domain_test == DomainTest::Midpoint && !inside(d, c.result.uv)) continue;
          // Distance from the centre, and how far the spacing is from the expected one.
          const Blob& A = blobs_[static_cast<std::size_t>(c.a)];
          const Blob& B = blobs_[static_cast<std::size_t>(c.b)];
          const double expected = opt_.pair_spacing_mm * px_per_mm(c.result.depth_mm);
          const double sep = (A.centroid_weighted - B.centroid_weighted).norm();
          c.cost = (c.result.uv - d.centre).norm() / d.radius +
                   2.0 * std::abs(sep - expected) / expected + depth_cost(d, c.result);
          cands_.push_back(c);
        }
      }
    }
    std::sort(cands_.begin(), cands_.end(),
              [](const Candidate& p, const Candidate& q) { return p.cost < q.cost; });
    // Greedy: cheapest candidates first, each blob used once.
    chosen_.assign(domains.size(), -1);
    for (std::size_t k = 0; k < cands_.size(); ++k) {
      const Candidate& c = cands_[k];
      if (out_[c.landmark].seen || chosen_[c.landmark] >= 0) continue;
      if (used_[static_cast<std::size_t>(c.a)]) continue;
      if (c.b >= 0 && used_[static_cast<std::size_t>(c.b)]) continue;
      chosen_[c.landmark] = static_cast<int>(k);
      used_[static_cast<std::size_t>(c.a)] = 1;
      if (c.b >= 0) used_[static_cast<std::size_t>(c.b)] = 1;
    }
    // Landmark orders (a toe in front of its ankle): a pair the greedy pass left in the wrong
    // order, or with one of the two unassigned, is solved again for the two together.
    for (const Order& o : orders_) resolve_order(o);
    // Exchanges: two landmarks whose domains both hold both choices (an ankle and the toe in
    // front of it) swap when that lowers their summed cost and keeps the orders; repeated
    // until none does.
    for (int round = 0; round < 4; ++round) {
      bool improved = false;
      for (std::size_t i = 0; i < domains.size(); ++i)
        for (std::size_t j = i + 1; j < domains.size(); ++j) {
          if (chosen_[i] < 0 || chosen_[j] < 0) continue;
          const Candidate& ci = cands_[static_cast<std::size_t>(chosen_[i])];
          const Candidate& cj = cands_[static_cast<std::size_t>(chosen_[j])];
          const int xi = find_candidate(i, cj), xj = find_candidate(j, ci);
          if (xi < 0 || xj < 0) continue;
          if (cands_[static_cast<std::size_t>(xi)].cost +
                  cands_[static_cast<std::size_t>(xj)].cost <
              ci.cost + cj.cost - 1e-12) {
            const int old_i = chosen_[i], old_j = chosen_[j];
            chosen_[i] = xi;
            chosen_[j] = xj;
            if (!orders_hold(i) || !orders_hold(j)) {
              chosen_[i] = old_i;
              chosen_[j] = old_j;
              continue;
            }
            improved = true;
          }
        }
      if (!improved) break;
    }
    for (std::size_t i = 0; i < domains.size(); ++i) {
      if (chosen_[i] < 0) continue;
      out_[i] = cands_[static_cast<std::size_t>(chosen_[i])].result;
      out_[i].predicted = predicted;
    }
  }

  // ---- landmark orders (LandmarkDomain::in_front_of) ----

  struct Order {
    std::size_t front, rear;
    double min_mm;
  };

  // Whether a landmark at depth `front_z` is at least `min_mm` anterior of one at `rear_z`.
  bool in_order(double front_z, double rear_z, double min_mm) const {
    return opt_.walking == WalkingDirection::TowardCamera ? front_z <= rear_z - min_mm
                                                          : front_z >= rear_z + min_mm;
  }

  // The current position of landmark `i` in this frame: found in an earlier pass, or the
  // candidate chosen in this one; null when it has none.
  const TrackedLandmark* current(std::size_t i) const {
    if (out_[i].seen) return &out_[i];
    if (chosen_.size() == out_.size() && chosen_[i] >= 0)
      return &cands_[static_cast<std::size_t>(chosen_[i])].result;
    return nullptr;
  }

  // A candidate `t` of landmark `i` against the partners already found in an earlier pass.
  bool fits_order(std::size_t i, const TrackedLandmark& t) const {
    for (const Order& o : orders_) {
      if (o.front == i && out_[o.rear].seen &&
          !in_order(t.p_cam.z(), out_[o.rear].p_cam.z(), o.min_mm))
        return false;
      if (o.rear == i && out_[o.front].seen &&
          !in_order(out_[o.front].p_cam.z(), t.p_cam.z(), o.min_mm))
        return false;
    }
    return true;
  }

  // Whether every order involving landmark `i` holds for the current choices.
  bool orders_hold(std::size_t i) const {
    for (const Order& o : orders_) {
      if (o.front != i && o.rear != i) continue;
      const TrackedLandmark* f = current(o.front);
      const TrackedLandmark* r = current(o.rear);
      if (f && r && !in_order(f->p_cam.z(), r->p_cam.z(), o.min_mm)) return false;
    }
    return true;
  }

  // Chooses the two landmarks of an order together: among their candidates (blobs not taken
  // by another landmark), the most landmarks found, then the least summed cost, in order; a
  // landmark without a recent history is found only with its partner.
  void resolve_order(const Order& o) {
    if (out_[o.front].seen || out_[o.rear].seen) return;  // fits_order() filtered them
    const int cf = chosen_[o.front], cr = chosen_[o.rear];
    if (cf >= 0 && cr >= 0 && orders_hold(o.front)) return;
    const auto release = [&](int k, std::uint8_t value) {
      if (k < 0) return;
      const Candidate& c = cands_[static_cast<std::size_t>(k)];
      used_[static_cast<std::size_t>(c.a)] = value;
      if (c.b >= 0) used_[static_cast<std::size_t>(c.b)] = value;
    };
    release(cf, 0);
    release(cr, 0);
    const auto free_blobs = [&](const Candidate& c) {
      return !used_[static_cast<std::size_t>(c.a)] &&
             (c.b < 0 || !used_[static_cast<std::size_t>(c.b)]);
    };
    const auto disjoint = [](const Candidate& p, const Candidate& q) {
      return p.a != q.a && p.a != q.b && (p.b < 0 || (p.b != q.a && p.b != q.b));
    };
    int best_f = -1, best_r = -1, best_n = 0;
    double best_cost = std::numeric_limits<double>::infinity();
    // Alone, a landmark only continues its own track: a new one (no recent history) starts
    // only beside its partner, in order, so that a foot joint off by more than the toe-ankle
    // spacing cannot start the toe's track on the ankle's markers.
    const bool f_alone = reference_position(history_[o.front]).allFinite();
    const bool r_alone = reference_position(history_[o.rear]).allFinite();
    const auto consider = [&](int f, int r, double cost) {
      const int count = (f >= 0) + (r >= 0);
      if (count == 1 && !(f >= 0 ? f_alone : r_alone)) return;
      if (count > best_n || (count == best_n && cost < best_cost)) {
        best_f = f;
        best_r = r;
        best_n = count;
        best_cost = cost;
      }
    };
    for (std::size_t k = 0; k < cands_.size(); ++k) {
      const Candidate& p = cands_[k];
      if (!free_blobs(p)) continue;
      if (p.landmark == o.front) {
        consider(static_cast<int>(k), -1, p.cost);
        for (std::size_t m = 0; m < cands_.size(); ++m) {
          const Candidate& q = cands_[m];
          if (q.landmark != o.rear || !free_blobs(q) || !disjoint(p, q)) continue;
          if (in_order(p.result.p_cam.z(), q.result.p_cam.z(), o.min_mm))
            consider(static_cast<int>(k), static_cast<int>(m), p.cost + q.cost);
        }
      } else if (p.landmark == o.rear) {
        consider(-1, static_cast<int>(k), p.cost);
      }
    }
    chosen_[o.front] = best_f;
    chosen_[o.rear] = best_r;
    release(best_f, 1);
    release(best_r, 1);
  }

  // The candidate of landmark `i` made of the same blobs as `c`, or -1.
  int find_candidate(std::size_t i, const Candidate& c) const {
    for (std::size_t k = 0; k < cands_.size(); ++k) {
      const Candidate& x = cands_[k];
      if (x.landmark != i) continue;
      if ((x.a == c.a && x.b == c.b) || (x.a == c.b && x.b == c.a)) return static_cast<int>(k);
    }
    return -1;
  }

  Camera camera_;
  MarkerSet set_;
  TrackerOptions opt_;
  long frame_ = -1;
  std::vector<History> history_;
  std::vector<TrackedLandmark> out_;
  std::vector<Domain> pred_, skel_;
  std::vector<PixelRect> rects_;
  std::vector<Blob> blobs_;
  std::vector<Candidate> cands_;
  std::vector<int> inside_;
  std::vector<std::uint8_t> used_;
  std::vector<int> chosen_;
  std::vector<Order> orders_;
  ImageF norm_;
  Mask mask_, tmp_;
  const ImageU16* depth_ = nullptr;  // the frame being tracked
  BlobDetector detector_;
};

}  // namespace gaitkin
