// Tests of include/gaitkin/kinect/image.hpp, ir_tracking.hpp, io/pgm.hpp and
// io/kinect_recording.hpp: hand-made images (components, centroids, morphology), depth sampling,
// search-domain expressions and presets, DOMAINS.csv and PGM round trips, and end-to-end tracking
// of a synthetic recording (include/gaitkin/kinect/render.hpp) against its ground truth.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/kinect_recording.hpp"
#include "gaitkin/io/pgm.hpp"
#include "gaitkin/kinect/image.hpp"
#include "gaitkin/kinect/ir_tracking.hpp"
#include "gaitkin/kinect/render.hpp"

using gaitkin::Blob;
using gaitkin::ImageF;
using gaitkin::ImageU16;
using gaitkin::KinectJoint;
using gaitkin::Mask;

namespace {

std::string temp_path(const std::string& name) {
  return std::string(GAITKIN_BINARY_DIR) + "/" + name;
}

#ifdef GAITKIN_SANITIZE_BUILD
constexpr int kFrames = 12;
#else
constexpr int kFrames = 30;
#endif
// The end-to-end acceptance figure (>= 95 % tracked) is a property of a 30-frame recording with
// a 4-frame occlusion; a shorter recording weighs the re-acquisition after the occlusion more
// (12 frames: 92.9 %). The test runs in the Release build only (scripts/test.sh's heavy
// end-to-end tests; 25 s under the sanitizers): the tracker runs under them in the tests above,
// and the recording's reader and writer in the DOMAINS.csv and PGM tests.
constexpr int kEndToEndFrames = 30;

// Figures of one tracking run against the renderer's truth.
using Figures = gaitkin::KinectTrackingScore;

// The acceptance for one tracking run: at least 95 % of the visible landmark-frames
// tracked, mean 3-D error within 3 mm, no label swap, no estimate beyond 25 mm of its truth,
// and NaN in each of the `occluded` occluded landmark-frames.
void check_acceptance(const Figures& g, int occluded) {
  CHECK(g.rate() >= 0.95);
  CHECK(g.mean_mm() <= 3.0);
  CHECK(g.swaps == 0);
  CHECK(g.beyond == 0);
  CHECK(g.occluded == occluded);
  CHECK(g.occluded_nan == occluded);
}

// The frames of a synthetic walk, rendered once and shared by the runs below.
std::vector<gaitkin::RenderedKinectFrame> render_walk(const gaitkin::KinectWalkOptions& ro,
                                                      int frames) {
  const gaitkin::Camera cam(gaitkin::kinect_v2_ir_intrinsics());
  gaitkin::KinectWalkRenderer r(cam, ro);
  std::vector<gaitkin::RenderedKinectFrame> out;
  for (int i = 0; i < frames; ++i) out.push_back(r.render(i));
  return out;
}

Figures run(const gaitkin::MarkerSet& set, gaitkin::TrackerOptions opt,
            const std::vector<gaitkin::RenderedKinectFrame>& walk) {
  const gaitkin::Camera cam(gaitkin::kinect_v2_ir_intrinsics());
  gaitkin::IrTracker tracker(cam, set, opt);
  Figures fig;
  for (const gaitkin::RenderedKinectFrame& f : walk) {
    const auto& out = tracker.track(f.ir, f.depth, f.skeleton);
    for (std::size_t l = 0; l < out.size(); ++l) {
      // The renderer's landmark of the same name.
      int k = -1;
      for (int j = 0; j < 12; ++j)
        if (set.landmarks[l].name == gaitkin::kKinectWalkLandmarks[j]) k = j;
      REQUIRE(k >= 0);
      fig.add(f, static_cast<std::size_t>(k), out[l].seen, out[l].p_cam);
    }
  }
  return fig;
}

}  // namespace

TEST_CASE("8-connected components: area, box, centroids, roundness", "[image]") {
  Mask m(12, 8, 0);
  ImageF I(12, 8, 0.0f);
  // A 3x3 square at columns 1-3, rows 1-3, brighter on its right column.
  for (int v = 1; v <= 3; ++v)
    for (int u = 1; u <= 3; ++u) {
      m(u, v) = 1;
      I(u, v) = u == 3 ? 1.0f : 0.5f;
    }
  // A diagonal pair (8-connected, one component) at (7,1) and (8,2).
  m(7, 1) = m(8, 2) = 1;
  I(7, 1) = I(8, 2) = 1.0f;
  // A horizontal bar of 4 pixels on row 6.
  for (int u = 5; u <= 8; ++u) {
    m(u, 6) = 1;
    I(u, 6) = 1.0f;
  }
  gaitkin::BlobDetector det;
  std::vector<Blob> blobs;
  det.find(m, I, gaitkin::full_rect(m), gaitkin::BlobFilter{}, blobs);
  REQUIRE(blobs.size() == 3);
  const Blob& sq = blobs[0];
  CHECK(sq.area == 9);
  CHECK(sq.bbox.u0 == 1);
  CHECK(sq.bbox.u1 == 4);
  CHECK(sq.centroid.isApprox(Eigen::Vector2d(2, 2)));
  // Weighted: columns 1, 2 at 0.5 and column 3 at 1: u = (1*.5 + 2*.5 + 3*1) / 2 = 2.25.
  CHECK(sq.centroid_weighted.x() == Approx(2.25));
  CHECK(sq.centroid_weighted.y() == Approx(2.0));
  CHECK(sq.roundness == Approx(1.0));
  CHECK(blobs[1].area == 2);
  CHECK(blobs[1].centroid.isApprox(Eigen::Vector2d(7.5, 1.5)));
  // The bar: variances (15/12 + 1/12) along u, 1/12 along v -> roundness sqrt(1/16) = 0.25.
  CHECK(blobs[2].area == 4);
  CHECK(blobs[2].roundness == Approx(0.25));
  // Filters.
  blobs.clear();
  det.find(m, I, gaitkin::full_rect(m), gaitkin::BlobFilter{3, 100, 0.5}, blobs);
  REQUIRE(blobs.size() == 1);
  CHECK(blobs[0].area == 9);
  // A roi cuts components at its border.
  blobs.clear();
  det.find(m, I, gaitkin::PixelRect{2, 0, 12, 8}, gaitkin::BlobFilter{}, blobs);
  CHECK(blobs[0].area == 6);
}

TEST_CASE("normalisation, threshold and the 3x3 opening that erases small markers", "[image]") {
  ImageU16 raw(10, 10, 1000);
  // A 2x2 marker and a 4x4 one.
  for (int v = 2; v < 4; ++v)
    for (int u = 2; u < 4; ++u) raw(u, v) = 60000;
  for (int v = 5; v < 9; ++v)
    for (int u = 5; u < 9; ++u) raw(u, v) = 65535;
  ImageF n(10, 10);
  gaitkin::normalize_ir(raw, n, gaitkin::full_rect(raw));
  CHECK(n(0, 0) == Approx(1000.0 / 65535.0));
  CHECK(n(6, 6) == 1.0f);
  Mask m(10, 10), e(10, 10), o(10, 10);
  gaitkin::threshold(n, 0.5f, m, gaitkin::full_rect(m));
  CHECK(m(2, 2) == 1);
  CHECK(m(0, 0) == 0);
  gaitkin::erode3x3(m, e, gaitkin::full_rect(m));
  gaitkin::dilate3x3(e, o, gaitkin::full_rect(m));
  // The opening deletes the 2x2 marker and keeps the 4x4 one whole.
  CHECK(o(2, 2) == 0);
  CHECK(o(3, 3) == 0);
  int big = 0;
  for (int v = 0; v < 10; ++v)
    for (int u = 0; u < 10; ++u) big += o(u, v);
  CHECK(big == 16);
}

TEST_CASE("depth: disk mean skipping zeros, ring fallback, NaN", "[ir]") {
  ImageU16 d(20, 20, 2000);
  // Disk of radius 3 around (10, 10): pixels at distance <= 3.
  CHECK(gaitkin::sample_depth(d, Eigen::Vector2d(10, 10), 1.0) == 2000.0);
  // Zeros (a retroreflector) are skipped: half the disk invalid, the rest 2100.
  for (int v = 0; v < 20; ++v)
    for (int u = 0; u < 20; ++u) d(u, v) = u < 10 ? 0 : 2100;
  CHECK(gaitkin::sample_depth(d, Eigen::Vector2d(10, 10), 1.0) == 2100.0);
  // A whole invalid disk: the ring just outside the blob (radius 4 -> ring (5, 7]).
  ImageU16 r(30, 30, 0);
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 30; ++u) {
      const double q = std::hypot(u - 15.0, v - 15.0);
      if (q > 5.0 && q <= 7.0) r(u, v) = 1800;
      if (q > 7.0) r(u, v) = 9999;
    }
  CHECK(gaitkin::sample_depth(r, Eigen::Vector2d(15, 15), 4.0) == 1800.0);
  // Nothing valid anywhere near: NaN.
  ImageU16 z(30, 30, 0);
  CHECK(std::isnan(gaitkin::sample_depth(z, Eigen::Vector2d(15, 15), 2.0)));
  CHECK(std::isnan(gaitkin::sample_depth(d, Eigen::Vector2d(NAN, 3), 2.0)));
}

TEST_CASE("search-domain expressions and the thesis's presets", "[ir]") {
  gaitkin::KinectSkeletonFrame f;
  f.state.fill(gaitkin::TrackingState::Tracked);
  for (int j = 0; j < gaitkin::kKinectJointCount; ++j) f.uv[j] = Eigen::Vector2d(10 * j, 3 * j);
  const auto px = [&](KinectJoint j) { return f.uv[static_cast<int>(j)]; };
  const gaitkin::PixelExpr e = gaitkin::parse_pixel_expr("0.5*v(HipRight) + 0.5*v(SpineMid)");
  CHECK(e.eval(f) ==
        Approx(0.5 * px(KinectJoint::HipRight).y() + 0.5 * px(KinectJoint::SpineMid).y()));
  CHECK(gaitkin::parse_pixel_expr("u(Head)-2.5+v(Neck)").eval(f) ==
        Approx(px(KinectJoint::Head).x() - 2.5 + px(KinectJoint::Neck).y()));
  CHECK(gaitkin::parse_pixel_expr(e.to_string()).eval(f) == Approx(e.eval(f)));
  CHECK_THROWS_AS(gaitkin::parse_pixel_expr("w(Head)"), gaitkin::InvalidArgument);
  CHECK_THROWS_AS(gaitkin::parse_pixel_expr("u(Pelvis)"), gaitkin::InvalidArgument);
  CHECK_THROWS_AS(gaitkin::parse_pixel_expr("2*u(Head"), gaitkin::InvalidArgument);
  CHECK_THROWS_AS(gaitkin::parse_pixel_expr(""), gaitkin::InvalidArgument);
  // Not tracked -> NaN.
  f.state[static_cast<int>(KinectJoint::SpineMid)] = gaitkin::TrackingState::NotTracked;
  CHECK(std::isnan(e.eval(f)));
  f.state[static_cast<int>(KinectJoint::SpineMid)] = gaitkin::TrackingState::Tracked;

  // The thesis's human domains, as 4.2.2 states them.
  const gaitkin::MarkerSet h = gaitkin::thesis_human_marker_set();
  REQUIRE(h.landmarks.size() == 12);
  const auto& rasi = h.landmarks[0];
  CHECK(rasi.name == "RASI");
  CHECK(rasi.u.eval(f) == px(KinectJoint::HipRight).x());
  CHECK(rasi.v.eval(f) ==
        Approx((px(KinectJoint::HipRight).y() + px(KinectJoint::SpineMid).y()) / 2));
  CHECK(rasi.radius_px == 20);
  CHECK(h.landmarks[1].name == "RTHI");
  CHECK(h.landmarks[1].radius_px == 20);
  CHECK(h.landmarks[1].v.eval(f) ==
        Approx((px(KinectJoint::KneeRight).y() + px(KinectJoint::HipRight).y()) / 2));
  CHECK(h.landmarks[2].radius_px == 15);
  CHECK(h.landmarks[3].radius_px == 15);
  CHECK(h.landmarks[4].radius_px == 10);
  CHECK(h.landmarks[5].name == "RTOE");
  CHECK(h.landmarks[5].radius_px == 15);
  CHECK(h.landmarks[5].shape == gaitkin::DomainShape::LowerHalf);
  CHECK(h.landmarks[10].name == "LANK");
  CHECK(h.landmarks[10].u.eval(f) == px(KinectJoint::AnkleLeft).x());
  for (const auto& d : h.landmarks) {
    CHECK(d.radius_mm == 0);
    CHECK(d.lateral_mm == 0);
    CHECK(d.pair);
  }
  // Humanoid: L1 = x_SHL - x_SHR etc.
  const gaitkin::MarkerSet r = gaitkin::thesis_humanoid_marker_set();
  REQUIRE(r.landmarks.size() == 10);
  const double L1 = px(KinectJoint::ShoulderLeft).x() - px(KinectJoint::ShoulderRight).x();
  CHECK(r.landmarks[0].u.eval(f) == Approx(px(KinectJoint::HandTipRight).x() - L1));
  CHECK(r.landmarks[0].radius_px == 20);
  CHECK(r.landmarks[4].radius_px == 10);
  CHECK(r.landmarks[9].radius_px == 8);
  CHECK_FALSE(r.landmarks[9].pair);
  // gaitkin's default: the same centres, mm radii, lateral offsets toward the marker's side.
  const gaitkin::MarkerSet g = gaitkin::gaitkin_human_marker_set();
  CHECK(g.landmarks[2].name == "RKNE");
  CHECK(g.landmarks[2].lateral_mm < 0);
  CHECK(g.landmarks[8].lateral_mm > 0);
  CHECK(g.landmarks[2].radius_mm > 0);
}

TEST_CASE("DOMAINS.csv round trip and errors", "[ir][io]") {
  const std::string path = temp_path("DOMAINS_test.csv");
  for (const auto& set : {gaitkin::thesis_human_marker_set(), gaitkin::thesis_humanoid_marker_set(),
                          gaitkin::gaitkin_human_marker_set()}) {
    {
      std::ofstream out(path);
      gaitkin::io::write_domains_csv(out, set);
    }
    const gaitkin::MarkerSet back = gaitkin::io::read_domains_csv(path);
    REQUIRE(back.landmarks.size() == set.landmarks.size());
    gaitkin::KinectSkeletonFrame f;
    f.state.fill(gaitkin::TrackingState::Tracked);
    for (int j = 0; j < gaitkin::kKinectJointCount; ++j)
      f.uv[j] = Eigen::Vector2d(7 * j + 1, 5 * j + 2);
    for (std::size_t i = 0; i < set.landmarks.size(); ++i) {
      CHECK(back.landmarks[i].name == set.landmarks[i].name);
      CHECK(back.landmarks[i].pair == set.landmarks[i].pair);
      CHECK(back.landmarks[i].u.eval(f) == Approx(set.landmarks[i].u.eval(f)));
      CHECK(back.landmarks[i].v.eval(f) == Approx(set.landmarks[i].v.eval(f)));
      CHECK(back.landmarks[i].radius_px == set.landmarks[i].radius_px);
      CHECK(back.landmarks[i].radius_mm == set.landmarks[i].radius_mm);
      CHECK(back.landmarks[i].lateral_mm == set.landmarks[i].lateral_mm);
      CHECK(back.landmarks[i].shape == set.landmarks[i].shape);
      CHECK(back.landmarks[i].depth_joint == set.landmarks[i].depth_joint);
      CHECK(back.landmarks[i].in_front_of == set.landmarks[i].in_front_of);
      CHECK(back.landmarks[i].in_front_mm == set.landmarks[i].in_front_mm);
    }
  }
  // gaitkin's set orders each toe in front of its own side's ankle; the thesis's has no order.
  const auto human = gaitkin::gaitkin_human_marker_set();
  int ordered = 0;
  for (const auto& d : human.landmarks)
    if (!d.in_front_of.empty()) {
      ++ordered;
      CHECK(d.name.substr(1) == "TOE");
      CHECK(d.in_front_of == d.name.substr(0, 1) + "ANK");
      CHECK(d.in_front_mm == 40.0);
    }
  CHECK(ordered == 2);
  for (const auto& d : gaitkin::thesis_human_marker_set().landmarks) CHECK(d.in_front_of.empty());
  const auto write = [&](const std::string& text) {
    std::ofstream out(path);
    out << text;
  };
  // The nine-column files written before the landmark order was added read with no order.
  const std::string head = std::string(gaitkin::io::kDomainsHeaderV1) + "\n";
  write(head + "# a comment\nRX,pair,u(KneeRight),v(KneeRight),10,0,0,circle,KneeRight\n");
  CHECK(gaitkin::io::read_domains_csv(path).landmarks.size() == 1);
  write(head + "RX,pair,u(KneeRight),v(Knee),10,0,0,circle,KneeRight\n");
  CHECK_THROWS_WITH(gaitkin::io::read_domains_csv(path), Catch::Contains("line 2"));
  write(head + "RX,triple,u(KneeRight),v(KneeRight),10,0,0,circle,KneeRight\n");
  CHECK_THROWS_WITH(gaitkin::io::read_domains_csv(path), Catch::Contains("pair or single"));
  write(head + "RX,pair,u(KneeRight),v(KneeRight),0,0,0,circle,KneeRight\n");
  CHECK_THROWS_WITH(gaitkin::io::read_domains_csv(path), Catch::Contains("radius"));
  write(head + "RX,pair,u(KneeRight),v(KneeRight),10,0,0,square,KneeRight\n");
  CHECK_THROWS_AS(gaitkin::io::read_domains_csv(path), gaitkin::FormatError);
  write("name,u,v\n");
  CHECK_THROWS_WITH(gaitkin::io::read_domains_csv(path), Catch::Contains("header"));
  write(head);
  CHECK_THROWS_WITH(gaitkin::io::read_domains_csv(path), Catch::Contains("at least one"));
  // The order columns: a landmark in front of another; unknown names and negative distances.
  const std::string head2 = std::string(gaitkin::io::kDomainsHeader) + "\n";
  const std::string ank = "RA,pair,u(AnkleRight),v(AnkleRight),0,90,0,circle,AnkleRight,,0\n";
  write(head2 + ank + "RT,pair,u(FootRight),v(FootRight),0,90,0,circle,FootRight,RA,40\n");
  const gaitkin::MarkerSet ordered_set = gaitkin::io::read_domains_csv(path);
  REQUIRE(ordered_set.landmarks.size() == 2);
  CHECK(ordered_set.landmarks[0].in_front_of.empty());
  CHECK(ordered_set.landmarks[1].in_front_of == "RA");
  CHECK(ordered_set.landmarks[1].in_front_mm == 40.0);
  write(head2 + ank + "RT,pair,u(FootRight),v(FootRight),0,90,0,circle,FootRight,RX,40\n");
  CHECK_THROWS_WITH(gaitkin::io::read_domains_csv(path), Catch::Contains("'RX'"));
  write(head2 + ank + "RT,pair,u(FootRight),v(FootRight),0,90,0,circle,FootRight,RT,40\n");
  CHECK_THROWS_AS(gaitkin::io::read_domains_csv(path), gaitkin::FormatError);
  write(head2 + ank + "RT,pair,u(FootRight),v(FootRight),0,90,0,circle,FootRight,RA,-5\n");
  CHECK_THROWS_WITH(gaitkin::io::read_domains_csv(path), Catch::Contains("in_front_mm"));
  write(head2 + "RT,pair,u(FootRight),v(FootRight),0,90,0,circle,FootRight\n");
  CHECK_THROWS_WITH(gaitkin::io::read_domains_csv(path), Catch::Contains("expected 11 cells"));
  // The tracker refuses an order naming no landmark of its set.
  gaitkin::MarkerSet bad = ordered_set;
  bad.landmarks[1].in_front_of = "LA";
  const gaitkin::Camera cam(gaitkin::kinect_v2_ir_intrinsics());
  CHECK_THROWS_AS(gaitkin::IrTracker(cam, bad), gaitkin::InvalidArgument);
}

TEST_CASE("16-bit PGM: round trip, 8-bit input, corrupt files", "[io][pgm]") {
  const std::string path = temp_path("pgm_test.pgm");
  ImageU16 im(5, 3);
  for (int v = 0; v < 3; ++v)
    for (int u = 0; u < 5; ++u) im(u, v) = static_cast<std::uint16_t>(u * 10000 + v * 257 + 1);
  im(4, 2) = 65535;
  gaitkin::io::write_pgm(path, im);
  int maxval = 0;
  const ImageU16 back = gaitkin::io::read_pgm(path, &maxval);
  CHECK(maxval == 65535);
  REQUIRE(back.width() == 5);
  REQUIRE(back.height() == 3);
  CHECK((back.pixels == im.pixels).all());
  // Big-endian on disk: the first sample 1 is bytes 00 01 after the header.
  {
    std::ifstream in(path, std::ios::binary);
    std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(all.rfind("P5\n5 3\n65535\n", 0) == 0);
    CHECK(all[13] == 0);
    CHECK(all[14] == 1);
  }
  const auto write = [&](const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
  };
  write(std::string("P5 # comment\n2 1\n255\n") + char(7) + char(200));
  const ImageU16 b8 = gaitkin::io::read_pgm(path);
  CHECK(b8(0, 0) == 7);
  CHECK(b8(1, 0) == 200);
  write("P2\n2 1\n255\n1 2\n");
  CHECK_THROWS_WITH(gaitkin::io::read_pgm(path), Catch::Contains("P5"));
  write(std::string("P5\n2 2\n65535\n") + std::string(5, 'a'));
  CHECK_THROWS_WITH(gaitkin::io::read_pgm(path), Catch::Contains("expected 8 bytes"));
  write(std::string("P5\n1 1\n1000\n") + char(0x10) + char(0x00));
  CHECK_THROWS_WITH(gaitkin::io::read_pgm(path), Catch::Contains("above maxval"));
  write("P5\n0 1\n255\n");
  CHECK_THROWS_AS(gaitkin::io::read_pgm(path), gaitkin::FormatError);
  CHECK_THROWS_AS(gaitkin::io::read_pgm(temp_path("no_such.pgm")), gaitkin::IoError);
}

TEST_CASE("tracking a synthetic walk: gaitkin's default against the thesis's method",
          "[ir][tracking]") {
  // The acceptance with 20 mm skeleton error: at least 95 % of the visible
  // landmark-frames tracked, mean 3-D error within 3 mm, no label swaps, NaN while occluded.
  // The renderer's truth is the skin point between the markers, so the expected error is the
  // depth noise averaged over the disk (about 0.5 mm) plus the centroid error (a tenth of a
  // pixel is 0.7 mm at 2.6 m).
  gaitkin::KinectWalkOptions ro;
  ro.frames = kFrames;
  ro.occl_from = 8;
  ro.occl_to = 11;
  const auto walk = render_walk(ro, kFrames);
  const Figures g = run(gaitkin::gaitkin_human_marker_set(), {}, walk);
  INFO("gaitkin: tracked " << g.tracked << "/" << g.visible << ", mean " << g.mean_mm()
                           << " mm, max " << g.err_max_mm << " mm, swaps " << g.swaps << ", wrong "
                           << g.beyond);
  check_acceptance(g, 3);
  // The thesis's method on the same frames: its opening erases 2-3 px markers and its
  // joint-centred pixel domains miss lateral landmarks; it tracks clearly less.
  const Figures t =
      run(gaitkin::thesis_human_marker_set(), gaitkin::TrackerOptions::thesis(), walk);
  INFO("thesis: tracked " << t.tracked << "/" << t.visible << ", mean " << t.mean_mm() << " mm");
  CHECK(t.rate() < g.rate());
  // The thesis's Eq. 3.2 instead of the exact inverse costs millimetres on the same detections.
  gaitkin::TrackerOptions eq32;
  eq32.undistortion = gaitkin::Undistortion::ThesisEq32;
  const Figures e = run(gaitkin::gaitkin_human_marker_set(), eq32, walk);
  INFO("Eq. 3.2: tracked " << e.tracked << "/" << e.visible << ", mean " << e.mean_mm() << " mm");
  CHECK(e.mean_mm() > g.mean_mm() + 3.0);
  // Whole-image search finds the same landmarks.
  gaitkin::TrackerOptions whole;
  whole.search = gaitkin::SearchMode::WholeImage;
  const Figures w = run(gaitkin::gaitkin_human_marker_set(), whole, walk);
  CHECK(w.tracked == g.tracked);
  CHECK(w.mean_mm() == Approx(g.mean_mm()).epsilon(1e-9));
}

#ifndef GAITKIN_SANITIZE_BUILD
// Release only (scripts/test.sh's heavy end-to-end tests): the landmark order's code runs under
// the sanitizers in the tests above, on every frame of their walks.
TEST_CASE("larger skeleton errors: the toe never takes the ankle's markers", "[ir][tracking]") {
  // With 30-40 mm of skeleton error the foot joint can sit behind the ankle; before the toe
  // was ordered in front of the ankle (LandmarkDomain::in_front_of), these seeds started the
  // toe's track on the ankle's markers in the first frame and kept it (30 mm, seed 1: 82 %
  // tracked, 51 swapped landmark-frames; 40 mm, seed 4: 88 %, 18; seed 7: both sides), and
  // with the 70 mm ankle domain 40 mm seed 20 tracked 94.7 %. The acceptance for each:
  // at least 95 % of the visible landmark-frames, no swap, mean within 3 mm, NaN while
  // occluded; docs/kinect.md has the table over 24 seeds per level.
  struct Case {
    double error_mm;
    unsigned seed;
  };
  const std::vector<Case> cases = {{30, 1}, {40, 4}, {40, 7}, {40, 20}};
  for (const Case& c : cases) {
    gaitkin::KinectWalkOptions ro;
    ro.frames = 30;
    ro.seed = c.seed;
    ro.skeleton_error_mm = c.error_mm;
    ro.occl_from = 8;
    ro.occl_to = 11;
    const auto walk = render_walk(ro, ro.frames);
    const Figures g = run(gaitkin::gaitkin_human_marker_set(), {}, walk);
    INFO(c.error_mm << " mm, seed " << c.seed << ": tracked " << g.tracked << "/" << g.visible
                    << ", mean " << g.mean_mm() << " mm, swaps " << g.swaps);
    check_acceptance(g, 3);
    // The order follows the walking direction: told wrongly that the subject walks away,
    // the tracker must put each toe behind its ankle, and the two swap labels (which is why
    // `gaitkin kinect --walking` has to be right).
    if (&c == &cases.front()) {
      gaitkin::TrackerOptions away;
      away.walking = gaitkin::WalkingDirection::AwayFromCamera;
      const Figures a = run(gaitkin::gaitkin_human_marker_set(), away, walk);
      CHECK(a.swaps >= 2 * (ro.frames - 4));
    }
  }
}
#endif

#ifndef GAITKIN_SANITIZE_BUILD
TEST_CASE("gaitkin kinect end to end: a recording on disk, through the command line",
          "[ir][tracking][cli]") {
  // The recording format written to disk (PGM frames, frames.csv, skeleton.csv in metres),
  // read back and tracked: by the `gaitkin kinect` command when it was built, else by
  // io::track_recording(), which the command wraps. Same acceptance as above.
  const std::string dir = temp_path("kinect_recording");
  ::mkdir(dir.c_str(), 0755);
  const gaitkin::Camera cam(gaitkin::kinect_v2_ir_intrinsics());
  gaitkin::KinectWalkOptions ro;
  ro.frames = kEndToEndFrames;
  ro.seed = 5;
  ro.occluded = "RKNE";
  ro.occl_from = 4;
  ro.occl_to = 7;
  gaitkin::KinectWalkRenderer r(cam, ro);
  const auto truth = gaitkin::io::write_rendered_recording(r, dir);
  // The skeleton reads back in mm, in the camera frame.
  const auto skel = gaitkin::io::read_kinect_skeleton_csv(dir + "/skeleton.csv");
  REQUIRE(skel.size() == truth.size());
  CHECK(
      (skel[3].position(KinectJoint::KneeLeft) - truth[3].skeleton.position(KinectJoint::KneeLeft))
          .norm() < 1e-9);
  gaitkin::Trial trial;
  const std::string out = temp_path("kinect_markers.csv");
#ifdef GAITKIN_CLI_PATH
  const std::string cmd = std::string(GAITKIN_CLI_PATH) + " kinect " + dir + " --out " + out +
                          " 2> " + temp_path("kinect_stderr.txt");
  REQUIRE(std::system(cmd.c_str()) == 0);
  trial = gaitkin::io::read_csv(out);
  std::ifstream err(temp_path("kinect_stderr.txt"));
  std::string report((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  CHECK(report.find("RASI") != std::string::npos);
  CHECK(report.find("frames tracked") != std::string::npos);
#else
  trial = gaitkin::io::track_recording(dir, cam, gaitkin::gaitkin_human_marker_set());
#endif
  REQUIRE(trial.frame_count() == truth.size());
  REQUIRE(trial.point_count() == 13);  // twelve landmarks and SACR
  CHECK(trial.rate == Approx(30.0));
  Figures fig;
  for (std::size_t f = 0; f < truth.size(); ++f)
    for (int k = 0; k < 12; ++k) {
      const Eigen::Vector3d p = trial.point(f, trial.index_of(gaitkin::kKinectWalkLandmarks[k]));
      fig.add(truth[f], static_cast<std::size_t>(k), p.allFinite(), p);
    }
  INFO("end to end: tracked " << fig.tracked << "/" << fig.visible << ", mean " << fig.mean_mm()
                              << " mm, max " << fig.err_max_mm << " mm");
  check_acceptance(fig, 3);
  // SACR: D behind and above SpineBase, in every frame with a SpineBase.
  const std::size_t sacr = trial.index_of("SACR");
  for (std::size_t f = 0; f < truth.size(); ++f) {
    const Eigen::Vector3d sb = skel[f].position(KinectJoint::SpineBase);
    CHECK((trial.point(f, sacr) - (sb + Eigen::Vector3d(0, -90, 90))).norm() < 1e-6);
  }
}
#endif

TEST_CASE("one marker of a pair hidden: the landmark is NaN, never a guess", "[ir][tracking]") {
  // Only the first marker of LANK's pair is hidden for most of the walk; the lone second
  // marker must not be paired with a neighbour's (the ankle's toe pair is 10 px away), and
  // every other landmark stays tracked and right.
  gaitkin::KinectWalkOptions ro;
  ro.frames = kFrames;
  ro.seed = 3;
  ro.occluded = "LANK";
  ro.occlude_one = true;
  ro.occl_from = kFrames / 6;
  ro.occl_to = kFrames - kFrames / 3;
  const auto walk = render_walk(ro, kFrames);
  const Figures g = run(gaitkin::gaitkin_human_marker_set(), {}, walk);
  INFO("tracked " << g.tracked << "/" << g.visible << ", occluded " << g.occluded);
  CHECK(g.occluded == ro.occl_to - ro.occl_from);
  CHECK(g.occluded_nan == g.occluded);
  CHECK(g.beyond == 0);
  CHECK(g.swaps == 0);
  CHECK(g.rate() >= 0.95);
}

TEST_CASE("a standing render: every landmark still, tracked, the feet flat", "[ir][tracking]") {
  // The static trial the global optimisation is calibrated on (demo, docs/kinect.md): the
  // subject at the start distance with hips, knees and ankles at 0, the toe 140 mm in front of
  // the ankle and 45 mm below it.
  gaitkin::KinectWalkOptions ro;
  ro.standing = true;
  ro.start_mm = 2200;
  ro.seed = 2;
  const int frames = 4;
  const auto still = render_walk(ro, frames);
  const Eigen::Matrix3d G = gaitkin::gait_frame_in_camera();
  for (int i = 1; i < frames; ++i)
    for (std::size_t l = 0; l < 12; ++l)
      CHECK((still[i].landmark[l] - still[0].landmark[l]).norm() == 0.0);
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d ank = G.transpose() * still[0].landmark[side * 6 + 4];
    const Eigen::Vector3d toe = G.transpose() * still[0].landmark[side * 6 + 5];
    const Eigen::Vector3d kne = G.transpose() * still[0].landmark[side * 6 + 2];
    CHECK(toe.x() - ank.x() == Approx(140.0).margin(1e-9));
    CHECK(toe.z() - ank.z() == Approx(-45.0).margin(1e-9));
    CHECK(kne.x() - ank.x() == Approx(10.0).margin(1e-9));  // straight legs: knee over ankle
  }
  const Figures g = run(gaitkin::gaitkin_human_marker_set(), {}, still);
  CHECK(g.swaps == 0);
  CHECK(g.rate() == 1.0);
}

TEST_CASE("the bundled recording: tracked, it is its truth", "[ir][tracking][io]") {
  // tests/data/kinect/walk (PROVENANCE.md: kinect_render, four frames, seed 1): the recording a
  // user can track without rendering one. Every landmark the tracker reports lies within 3 mm
  // of truth.csv (gait frame); LANK and LTOE are not found in the first frame, where the left
  // foot swings with its toe 150 mm below the ankle (documented there), and are NaN.
  const std::string dir = std::string(GAITKIN_TEST_DATA_DIR) + "/kinect/walk";
  const gaitkin::Camera cam(gaitkin::kinect_v2_ir_intrinsics());
  gaitkin::io::RecordingOptions opt;
  opt.gait_frame = true;
  const gaitkin::Trial tracked =
      gaitkin::io::track_recording(dir, cam, gaitkin::gaitkin_human_marker_set(), opt);
  const gaitkin::Trial truth = gaitkin::io::read_csv(dir + "/truth.csv");
  REQUIRE(tracked.frame_count() == 4);
  REQUIRE(truth.frame_count() == 4);
  CHECK(tracked.rate == Approx(30.0));
  std::size_t seen = 0;
  for (std::size_t f = 0; f < 4; ++f)
    for (const char* name : gaitkin::kKinectWalkLandmarks) {
      const Eigen::Vector3d p = tracked.point(f, tracked.index_of(name));
      const Eigen::Vector3d t = truth.point(f, truth.index_of(name));
      REQUIRE(t.allFinite());
      if (!p.allFinite()) {
        CHECK(f == 0);
        continue;
      }
      ++seen;
      INFO(name << " in frame " << f);
      CHECK((p - t).norm() < 3.0);
    }
  CHECK(seen >= 46);  // a better first-frame assignment may find the two as well
}
