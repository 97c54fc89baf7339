/// @file io/kinect_recording.hpp
/// The Kinect recording folder (docs/kinect.md):
///
///     ir_000000.pgm, ...      16-bit binary PGM, maxval 65535, un-mirrored
///     depth_000000.pgm, ...   16-bit, millimetres along the optical axis, 0 = invalid
///     frames.csv              index,timestamp_s
///     skeleton.csv            frame,timestamp_s, then per joint in JointType order
///                             <Joint>_x,<Joint>_y,<Joint>_z (m), <Joint>_u,<Joint>_v (px),
///                             <Joint>_state (0 not tracked, 1 inferred, 2 tracked)
///
/// in gaitkin's camera frame (X right, Y down, Z forward; u column, v row, (0, 0) the centre
/// of the top-left pixel). Also DOMAINS.csv (search domains as data) and track_recording(),
/// which runs the IR tracker over a recording and returns the landmarks as a Trial.
#pragma once

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/detail/text.hpp"
#include "gaitkin/io/pgm.hpp"
#include "gaitkin/kinect/camera.hpp"
#include "gaitkin/kinect/ir_tracking.hpp"
#include "gaitkin/kinect/render.hpp"
#include "gaitkin/kinect/skeleton.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::io {

/// Path of frame `i`'s IR image in `folder`: folder/ir_000042.pgm.
inline std::string kinect_ir_path(const std::string& folder, std::size_t i) {
  char name[32];
  std::snprintf(name, sizeof name, "/ir_%06zu.pgm", i);
  return folder + name;
}
/// Path of frame `i`'s depth image in `folder`: folder/depth_000042.pgm.
inline std::string kinect_depth_path(const std::string& folder, std::size_t i) {
  char name[32];
  std::snprintf(name, sizeof name, "/depth_%06zu.pgm", i);
  return folder + name;
}

/// The header of skeleton.csv: frame, timestamp_s, then six columns per joint.
inline std::vector<std::string> kinect_skeleton_columns() {
  std::vector<std::string> names = {"frame", "timestamp_s"};
  for (const char* j : kKinectJointNames)
    for (const char* s : {"_x", "_y", "_z", "_u", "_v", "_state"})
      names.push_back(std::string(j) + s);
  return names;
}

/// Writes skeleton.csv (positions converted from mm to the file's metres).
inline void write_kinect_skeleton_csv(const std::string& path,
                                      const std::vector<KinectSkeletonFrame>& frames) {
  Table t;
  const auto names = kinect_skeleton_columns();
  const std::size_t n = frames.size();
  std::vector<std::vector<double>> cols(names.size(), std::vector<double>(n));
  for (std::size_t f = 0; f < n; ++f) {
    cols[0][f] = static_cast<double>(f);
    cols[1][f] = frames[f].timestamp_s;
    for (int j = 0; j < kKinectJointCount; ++j) {
      const std::size_t c = 2 + 6 * static_cast<std::size_t>(j);
      for (int a = 0; a < 3; ++a) cols[c + a][f] = frames[f].p_cam[j][a] / 1000.0;
      cols[c + 3][f] = frames[f].uv[j].x();
      cols[c + 4][f] = frames[f].uv[j].y();
      cols[c + 5][f] = static_cast<double>(static_cast<int>(frames[f].state[j]));
    }
  }
  for (std::size_t c = 0; c < names.size(); ++c) t.add_column(names[c], std::move(cols[c]));
  write_csv(path, t);
}

/// Writes frames.csv (index,timestamp_s).
inline void write_kinect_frames_csv(const std::string& path, const std::vector<double>& times) {
  Table t;
  std::vector<double> index(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) index[i] = static_cast<double>(i);
  t.add_column("index", index);
  t.add_column("timestamp_s", times);
  write_csv(path, t);
}

/// Reads skeleton.csv: every column of kinect_skeleton_columns() must be present (others are
/// ignored); positions are converted to mm, an empty cell is NaN, a state must be 0, 1 or 2.
/// Throws FormatError naming the file for a missing column or a bad state.
inline std::vector<KinectSkeletonFrame> read_kinect_skeleton_csv(const std::string& path) {
  const Table t = read_csv_table(path);
  const auto names = kinect_skeleton_columns();
  std::vector<const std::vector<double>*> cols;
  for (const std::string& n : names) {
    const auto c = t.find(n);
    if (!c) detail::throw_at_line(path, 1, "expected a column '" + n + "' (docs/kinect.md)");
    cols.push_back(&t.columns[*c]);
  }
  std::vector<KinectSkeletonFrame> frames(t.row_count());
  for (std::size_t f = 0; f < frames.size(); ++f) {
    KinectSkeletonFrame& k = frames[f];
    k.timestamp_s = (*cols[1])[f];
    for (int j = 0; j < kKinectJointCount; ++j) {
      const std::size_t c = 2 + 6 * static_cast<std::size_t>(j);
      for (int a = 0; a < 3; ++a) k.p_cam[j][a] = (*cols[c + a])[f] * 1000.0;
      k.uv[j] = Eigen::Vector2d((*cols[c + 3])[f], (*cols[c + 4])[f]);
      const double s = (*cols[c + 5])[f];
      if (!(s == 0.0 || s == 1.0 || s == 2.0))
        detail::throw_at_line(path, f + 2,
                              "expected 0, 1 or 2 in " + names[c + 5] + ", got " +
                                  detail::format_number(s, "an empty cell"));
      k.state[j] = static_cast<TrackingState>(static_cast<int>(s));
      if (k.state[j] == TrackingState::NotTracked) {
        k.p_cam[j].setConstant(std::numeric_limits<double>::quiet_NaN());
        k.uv[j].setConstant(std::numeric_limits<double>::quiet_NaN());
      }
    }
  }
  return frames;
}

/// Reads frames.csv: the timestamps (s), in index order 0, 1, 2, ...
inline std::vector<double> read_kinect_frames_csv(const std::string& path) {
  const Table t = read_csv_table(path);
  const auto& index = t.column("index");
  for (std::size_t i = 0; i < index.size(); ++i)
    if (index[i] != static_cast<double>(i))
      detail::throw_at_line(path, i + 2,
                            "expected index " + std::to_string(i) + ", got " +
                                detail::format_number(index[i], "an empty cell"));
  return t.column("timestamp_s");
}

/// Renders every frame of `r` into the recording folder `dir` (which must exist), in the
/// format above at the renderer's rate, and returns the frames with their images dropped (their
/// truth and skeletons).
inline std::vector<RenderedKinectFrame> write_rendered_recording(KinectWalkRenderer& r,
                                                                 const std::string& dir) {
  const int frames = r.options().frames;
  const double rate = r.options().rate;
  std::vector<RenderedKinectFrame> truth;
  std::vector<KinectSkeletonFrame> skel;
  std::vector<double> times;
  for (int i = 0; i < frames; ++i) {
    RenderedKinectFrame f = r.render(i);
    write_pgm(kinect_ir_path(dir, static_cast<std::size_t>(i)), f.ir);
    write_pgm(kinect_depth_path(dir, static_cast<std::size_t>(i)), f.depth);
    skel.push_back(f.skeleton);
    times.push_back(i / rate);
    f.ir = ImageU16();
    f.depth = ImageU16();
    truth.push_back(std::move(f));
  }
  write_kinect_frames_csv(dir + "/frames.csv", times);
  write_kinect_skeleton_csv(dir + "/skeleton.csv", skel);
  return truth;
}

// ---- DOMAINS.csv -------------------------------------------------------------------------

/// The header of DOMAINS.csv.
inline constexpr const char* kDomainsHeader =
    "landmark,type,u,v,radius_px,radius_mm,lateral_mm,shape,depth_joint,in_front_of,in_front_mm";
/// The header of DOMAINS.csv before the landmark order (its last two columns) was added; such
/// files are read with no order.
inline constexpr const char* kDomainsHeaderV1 =
    "landmark,type,u,v,radius_px,radius_mm,lateral_mm,shape,depth_joint";

/// Writes a marker set as DOMAINS.csv: one row per landmark; type "pair" or "single"; u and v
/// as parse_pixel_expr() reads them; shape "circle" or "lower_half"; in_front_of empty when
/// the landmark has no order (in_front_mm then 0).
inline void write_domains_csv(std::ostream& out, const MarkerSet& m) {
  out << kDomainsHeader << '\n';
  for (const LandmarkDomain& d : m.landmarks)
    out << d.name << ',' << (d.pair ? "pair" : "single") << ',' << d.u.to_string() << ','
        << d.v.to_string() << ',' << detail::format_number(d.radius_px) << ','
        << detail::format_number(d.radius_mm) << ',' << detail::format_number(d.lateral_mm) << ','
        << (d.shape == DomainShape::Circle ? "circle" : "lower_half") << ','
        << to_string(d.depth_joint) << ',' << d.in_front_of << ','
        << detail::format_number(d.in_front_mm) << '\n';
}

/// Reads DOMAINS.csv (see write_domains_csv(); blank lines and lines starting with # are
/// skipped). Throws FormatError naming the file and line for a wrong header, a bad expression,
/// type, shape, joint or number, a duplicate landmark or no landmark at all.
inline MarkerSet read_domains_csv(const std::string& path) {
  const std::string text = detail::read_text(path, detail::kMaxSubjectFileBytes);
  const auto lines = detail::split_lines(text);
  MarkerSet m;
  m.name = detail::file_stem_of(path);
  bool header = false;
  std::size_t columns = 0;
  std::vector<std::size_t> row_lines;  // each landmark's line, for the order check
  for (const detail::Line& l : lines) {
    if (detail::trim(l.text).empty() || detail::trim(l.text).front() == '#') continue;
    const auto cells = detail::split_cells(l, ',', true, path);
    if (!header) {
      std::string joined;
      for (std::size_t i = 0; i < cells.size(); ++i)
        joined += (i ? "," : "") + std::string(detail::trim(cells[i]));
      if (joined != kDomainsHeader && joined != kDomainsHeaderV1)
        detail::throw_at_line(path, l.number, std::string("expected the header ") + kDomainsHeader);
      columns = cells.size();
      header = true;
      continue;
    }
    if (cells.size() != columns)
      detail::throw_at_line(
          path, l.number,
          "expected " + std::to_string(columns) + " cells, got " + std::to_string(cells.size()));
    const auto cell = [&](int i) {
      return std::string(detail::trim(cells[static_cast<std::size_t>(i)]));
    };
    const auto num = [&](int i, const char* what) {
      const auto v = detail::parse_number(cell(i));
      if (!v || std::isnan(*v))
        detail::throw_at_line(
            path, l.number,
            std::string("expected a number in ") + what + ", got '" + cell(i) + "'");
      return *v;
    };
    LandmarkDomain d;
    d.name = cell(0);
    if (d.name.empty()) detail::throw_at_line(path, l.number, "a landmark without a name");
    for (const LandmarkDomain& o : m.landmarks)
      if (o.name == d.name) detail::throw_at_line(path, l.number, "a second row for " + d.name);
    if (cell(1) == "pair")
      d.pair = true;
    else if (cell(1) == "single")
      d.pair = false;
    else
      detail::throw_at_line(path, l.number, "expected type pair or single, got '" + cell(1) + "'");
    try {
      d.u = parse_pixel_expr(cell(2));
      d.v = parse_pixel_expr(cell(3));
      d.depth_joint = kinect_joint_from_string(cell(8));
    } catch (const InvalidArgument& e) {
      detail::throw_at_line(path, l.number, e.what());
    }
    d.radius_px = num(4, "radius_px");
    d.radius_mm = num(5, "radius_mm");
    d.lateral_mm = num(6, "lateral_mm");
    if (!(d.radius_px > 0) && !(d.radius_mm > 0))
      detail::throw_at_line(path, l.number, "expected radius_px or radius_mm above 0");
    if (cell(7) == "circle")
      d.shape = DomainShape::Circle;
    else if (cell(7) == "lower_half")
      d.shape = DomainShape::LowerHalf;
    else
      detail::throw_at_line(path, l.number,
                            "expected shape circle or lower_half, got '" + cell(7) + "'");
    if (columns > 9) {
      d.in_front_of = cell(9);
      d.in_front_mm = num(10, "in_front_mm");
      if (d.in_front_mm < 0 || (d.in_front_of.empty() && d.in_front_mm != 0))
        detail::throw_at_line(path, l.number,
                              "expected in_front_mm >= 0, and 0 when in_front_of is empty");
    }
    m.landmarks.push_back(std::move(d));
    row_lines.push_back(l.number);
  }
  if (m.landmarks.empty()) detail::throw_at_line(path, 1, "expected at least one landmark row");
  for (std::size_t i = 0; i < m.landmarks.size(); ++i) {
    const LandmarkDomain& d = m.landmarks[i];
    if (d.in_front_of.empty()) continue;
    bool found = false;
    for (const LandmarkDomain& o : m.landmarks) found |= &o != &d && o.name == d.in_front_of;
    if (!found)
      detail::throw_at_line(
          path, row_lines[i],
          "in_front_of names '" + d.in_front_of + "', which is not another landmark of the file");
  }
  return m;
}

// ---- tracking a recording ----------------------------------------------------------------

/// What track_recording() adds and how it reports.
struct RecordingOptions {
  TrackerOptions tracker;
  bool add_sacrum = true;  ///< add SACR from SpineBase (human sets: those with RASI and LASI)
  double sacrum_offset_mm = kThesisSacrumOffsetMm;
  SacrumEstimate sacrum = SacrumEstimate::BehindAndAbove;
  /// Output in the gait frame (R_cam_gait^T p, for the tracker's `walking` direction) instead
  /// of the camera's.
  bool gait_frame = false;
};

/// Per-landmark result of track_recording().
struct LandmarkReport {
  std::string name;
  std::size_t frames_seen = 0;
};

/// Runs the IR tracker over every frame of a recording and returns one point per landmark
/// (mm; camera frame, or gait frame with RecordingOptions::gait_frame), NaN where it was not
/// seen, plus SACR from SpineBase for a set holding RASI and LASI. The rate is the mean frame
/// rate of frames.csv. `report` (optional) receives the frames seen per landmark.
inline Trial track_recording(const std::string& folder, const Camera& camera, const MarkerSet& set,
                             const RecordingOptions& opt = {},
                             std::vector<LandmarkReport>* report = nullptr) {
  const std::vector<double> times = read_kinect_frames_csv(folder + "/frames.csv");
  const std::vector<KinectSkeletonFrame> skel = read_kinect_skeleton_csv(folder + "/skeleton.csv");
  if (skel.size() != times.size())
    throw FormatError(folder + "/skeleton.csv", skel.size() + 1,
                      "expected " + std::to_string(times.size()) +
                          " frames as in frames.csv, got " + std::to_string(skel.size()),
                      "line");
  if (times.empty()) throw FormatError(folder + "/frames.csv", 1, "no frames", "line");
  IrTracker tracker(camera, set, opt.tracker);
  const std::size_t n = times.size(), L = set.landmarks.size();
  bool sacrum = false;
  if (opt.add_sacrum) {
    bool r = false, l = false;
    for (const auto& d : set.landmarks) {
      r = r || d.name == "RASI";
      l = l || d.name == "LASI";
    }
    sacrum = r && l;
  }
  Trial trial;
  for (const auto& d : set.landmarks) trial.add_point(d.name, PointKind::Marker, n);
  if (sacrum) trial.add_point("SACR", PointKind::Marker, n);
  trial.rate = n > 1 && times.back() > times.front()
                   ? static_cast<double>(n - 1) / (times.back() - times.front())
                   : 30.0;
  trial.first_frame = 0;
  const Eigen::Matrix3d G = gait_frame_in_camera(opt.tracker.walking);
  std::vector<LandmarkReport> rep(L + (sacrum ? 1 : 0));
  for (std::size_t i = 0; i < L; ++i) rep[i].name = set.landmarks[i].name;
  if (sacrum) rep[L].name = "SACR";
  for (std::size_t f = 0; f < n; ++f) {
    const ImageU16 ir = read_pgm(kinect_ir_path(folder, f));
    const ImageU16 depth = read_pgm(kinect_depth_path(folder, f));
    const auto& out = tracker.track(ir, depth, skel[f]);
    for (std::size_t i = 0; i < L; ++i) {
      if (!out[i].seen) continue;
      trial.point(f, i) =
          opt.gait_frame ? Eigen::Vector3d(G.transpose() * out[i].p_cam) : out[i].p_cam;
      ++rep[i].frames_seen;
    }
    if (sacrum) {
      const KinectSkeletonFrame& k = skel[f];
      if (k.joint_state(KinectJoint::SpineBase) == TrackingState::NotTracked) continue;
      const Eigen::Vector3d s = sacrum_from_spine_base(k.position(KinectJoint::SpineBase), G,
                                                       opt.sacrum_offset_mm, opt.sacrum);
      if (!s.allFinite()) continue;
      trial.point(f, L) = opt.gait_frame ? Eigen::Vector3d(G.transpose() * s) : s;
      ++rep[L].frames_seen;
    }
  }
  if (report) *report = rep;
  return trial;
}

}  // namespace gaitkin::io
