/// @file gom/model.hpp
/// The immutable kinematic chain of global optimisation (Lu & O'Connor 1999): segments in a
/// tree, each attached to its parent by a joint (free, ball, universal, hinge or fixed) whose
/// centre is fixed in the parent, and markers fixed in the segments. Forward kinematics is
/// templated on the scalar so that `ceres::Jet` passes through.
///
/// Joint parameterisation (docs/gom.md). A segment's origin is its joint centre; `offset` is
/// that centre in the parent frame (for the root, in the lab). A joint's coordinates q are, in
/// order, the translation (free joint only: 3 values in mm along the parent's axes, added to
/// the offset) and the rotation angles (radians), applied as an intrinsic sequence:
///
///     R_parent_child = R_a0(s0 q0) R_a1(s1 q1) R_a2(s2 q2),  p_parent_origin = offset + t
///
/// with axes a_k and signs s_k stated per joint (defaults below). Lengths in mm, angles in
/// radians. This header does not need Ceres: io/model_json.hpp reads and writes models.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/rotation.hpp"
#include "gaitkin/segment_frame.hpp"

namespace gaitkin::gom {

/// How a segment is attached to its parent.
enum class JointType {
  Free,       ///< 3 translations (mm) + 3 rotations: the root (pelvis)
  Ball,       ///< 3 rotations (spherical joint)
  Universal,  ///< 2 rotations about two axes (the second one carried by the first)
  Hinge,      ///< 1 rotation (revolute joint)
  Fixed       ///< no coordinate: rigidly attached
};

/// "free", "ball", "universal", "hinge" or "fixed".
inline std::string to_string(JointType t) {
  switch (t) {
    case JointType::Free:
      return "free";
    case JointType::Ball:
      return "ball";
    case JointType::Universal:
      return "universal";
    case JointType::Hinge:
      return "hinge";
    case JointType::Fixed:
      return "fixed";
  }
  return "fixed";
}

/// Parses a joint type name; throws InvalidArgument for anything else.
inline JointType joint_type_from_string(const std::string& name) {
  for (JointType t :
       {JointType::Free, JointType::Ball, JointType::Universal, JointType::Hinge, JointType::Fixed})
    if (to_string(t) == name) return t;
  gaitkin::detail::throw_expected("joint type", "one of free, ball, universal, hinge, fixed",
                                  "'" + name + "'");
}

/// Number of rotation angles of a joint type (3, 3, 2, 1, 0).
constexpr int rotation_count(JointType t) {
  return t == JointType::Free || t == JointType::Ball ? 3
         : t == JointType::Universal                  ? 2
         : t == JointType::Hinge                      ? 1
                                                      : 0;
}
/// Number of translations of a joint type (3 for free, else 0).
constexpr int translation_count(JointType t) { return t == JointType::Free ? 3 : 0; }

/// One rotation of a joint: `sign` * q about coordinate axis `axis` of the frame reached so far.
struct JointAxis {
  Axis axis = Axis::Z;
  double sign = 1.0;  ///< +1 or -1 (the synthetic hinge knee is Rz(-flexion))
};

/// A segment and the joint that attaches it to its parent.
struct Segment {
  std::string name;  ///< "Lthigh"
  int parent = -1;   ///< index of the parent segment, -1 for the root
  JointType joint = JointType::Fixed;
  std::string
      joint_name;  ///< prefix of its coordinates' names ("Lhip"); the segment's name if empty
  Eigen::Vector3d offset_mm = Eigen::Vector3d::Zero();  ///< joint centre in the parent frame
  std::vector<JointAxis> axes;           ///< rotation sequence, rotation_count(joint) entries
  std::vector<std::string> coordinates;  ///< names, translations first ("tx", ..., "flex")
  int first_dof = 0;                     ///< index of its first coordinate in q (set by Model)

  /// Number of coordinates of this joint.
  int dof_count() const { return translation_count(joint) + rotation_count(joint); }
};

/// A marker fixed in a segment.
struct Marker {
  std::string name;                                    ///< label in the trial ("LASI")
  int segment = 0;                                     ///< index of the segment it is fixed in
  Eigen::Vector3d p_seg_mm = Eigen::Vector3d::Zero();  ///< position in the segment frame
  double weight = 1.0;                                 ///< weight of its squared distance
};

/// Default rotation axes of a joint type, as the synthetic generator's model.json states them
/// (ISB axes: X anterior, Y up, Z right): free and ball ZXY with signs + (flexion about Z,
/// ab/adduction about the floating X, axial rotation about Y), universal ZX (+, +), hinge
/// -Z (R = Rz(-flex), so that a knee's flexion is positive).
inline std::vector<JointAxis> default_axes(JointType t) {
  switch (t) {
    case JointType::Free:
    case JointType::Ball:
      return {{Axis::Z, 1.0}, {Axis::X, 1.0}, {Axis::Y, 1.0}};
    case JointType::Universal:
      return {{Axis::Z, 1.0}, {Axis::X, 1.0}};
    case JointType::Hinge:
      return {{Axis::Z, -1.0}};
    case JointType::Fixed:
      return {};
  }
  return {};
}

/// Default coordinate names of a joint type: free tx ty tz tilt obliq rot, ball flex add rot,
/// universal dorsi inv, hinge flex (the synthetic data set's truth.csv columns).
inline std::vector<std::string> default_coordinates(JointType t) {
  switch (t) {
    case JointType::Free:
      return {"tx", "ty", "tz", "tilt", "obliq", "rot"};
    case JointType::Ball:
      return {"flex", "add", "rot"};
    case JointType::Universal:
      return {"dorsi", "inv"};
    case JointType::Hinge:
      return {"flex"};
    case JointType::Fixed:
      return {};
  }
  return {};
}

/// The immutable chain: segments (parents before children), markers, and what the solvers
/// precompute from them (each segment's ancestor coordinates). Build it once, share it
/// between threads; per-frame state lives in gom::Data.
class Model {
 public:
  Model() = default;

  /// Checks and indexes the chain. Throws InvalidArgument when a parent does not come before
  /// its child, the first segment is not the only root, axes or coordinate names do not match
  /// the joint type, two consecutive axes are the same, a sign is not +/-1, a marker names no
  /// segment, or a name repeats.
  /// Empty `axes`/`coordinates` take default_axes()/default_coordinates().
  Model(std::vector<Segment> segments, std::vector<Marker> markers)
      : segments_(std::move(segments)), markers_(std::move(markers)) {
    if (segments_.empty())
      gaitkin::detail::throw_expected("gom::Model", "at least one segment", "none");
    int dof = 0;
    for (std::size_t i = 0; i < segments_.size(); ++i) {
      Segment& s = segments_[i];
      const std::string what = "gom::Model segment '" + s.name + "'";
      if (s.name.empty())
        gaitkin::detail::throw_expected("gom::Model segment name", "a name", "''");
      if (i == 0 && s.parent != -1)
        gaitkin::detail::throw_expected(what, "the root (parent -1) first", s.parent);
      if (i > 0 && (s.parent < 0 || s.parent >= static_cast<int>(i)))
        gaitkin::detail::throw_expected(
            what + " parent", gaitkin::detail::concat("an index in [0, ", i, ")"), s.parent);
      for (std::size_t k = 0; k < i; ++k)
        if (segments_[k].name == s.name)
          gaitkin::detail::throw_expected(what, "a unique name", "a repeat");
      if (s.joint_name.empty()) s.joint_name = s.name;
      if (s.axes.empty()) s.axes = default_axes(s.joint);
      if (s.coordinates.empty()) s.coordinates = default_coordinates(s.joint);
      gaitkin::detail::check_size(what + " rotation axes",
                                  static_cast<std::size_t>(rotation_count(s.joint)), s.axes.size());
      gaitkin::detail::check_size(what + " coordinate names",
                                  static_cast<std::size_t>(s.dof_count()), s.coordinates.size());
      for (std::size_t k = 1; k < s.axes.size(); ++k)
        if (s.axes[k].axis == s.axes[k - 1].axis)
          gaitkin::detail::throw_expected(what + " rotation axes", "consecutive axes that differ",
                                          "a repeated axis");
      for (const JointAxis& a : s.axes)
        if (a.sign != 1.0 && a.sign != -1.0)
          gaitkin::detail::throw_expected(what + " axis sign", "+1 or -1", a.sign);
      if (!s.offset_mm.allFinite())
        gaitkin::detail::throw_expected(what + " offset", "finite", "NaN");
      s.first_dof = dof;
      dof += s.dof_count();
    }
    dof_count_ = dof;
    for (const Marker& m : markers_) {
      if (m.segment < 0 || m.segment >= static_cast<int>(segments_.size()))
        gaitkin::detail::throw_expected(
            "gom::Model marker '" + m.name + "' segment",
            gaitkin::detail::concat("an index in [0, ", segments_.size(), ")"), m.segment);
      if (!m.p_seg_mm.allFinite() || !(m.weight >= 0.0) || !std::isfinite(m.weight))
        gaitkin::detail::throw_expected("gom::Model marker '" + m.name + "'",
                                        "finite coordinates and a finite weight >= 0",
                                        "something else");
    }
    for (std::size_t i = 0; i < markers_.size(); ++i)
      for (std::size_t k = 0; k < i; ++k)
        if (markers_[k].name == markers_[i].name)
          gaitkin::detail::throw_expected("gom::Model marker '" + markers_[i].name + "'",
                                          "a unique name", "a repeat");
    // Ancestor coordinates of each segment, root first: a marker depends on these only.
    chain_dofs_.resize(segments_.size());
    for (std::size_t i = 0; i < segments_.size(); ++i) {
      std::vector<int> chain;
      for (int s = static_cast<int>(i); s >= 0; s = segments_[s].parent) {
        const Segment& seg = segments_[s];
        for (int k = seg.dof_count() - 1; k >= 0; --k) chain.push_back(seg.first_dof + k);
      }
      chain_dofs_[i].assign(chain.rbegin(), chain.rend());
    }
    dof_segment_.resize(dof_count_);
    for (std::size_t i = 0; i < segments_.size(); ++i)
      for (int k = 0; k < segments_[i].dof_count(); ++k)
        dof_segment_[segments_[i].first_dof + k] = static_cast<int>(i);
  }

  /// The segments, parents before children.
  const std::vector<Segment>& segments() const { return segments_; }
  /// The markers.
  const std::vector<Marker>& markers() const { return markers_; }
  /// Segment `i`.
  const Segment& segment(std::size_t i) const { return segments_.at(i); }
  /// Number of segments.
  std::size_t segment_count() const { return segments_.size(); }
  /// Number of markers.
  std::size_t marker_count() const { return markers_.size(); }
  /// Number of generalised coordinates (length of q).
  int dof_count() const { return dof_count_; }
  /// Coordinates that move segment `i` (its ancestors' and its own), in increasing order.
  const std::vector<int>& chain_dofs(std::size_t i) const { return chain_dofs_[i]; }
  /// The segment whose joint coordinate `k` belongs to.
  int dof_segment(int k) const { return dof_segment_[k]; }

  /// Index of the segment called `name`, -1 if none.
  int find_segment(const std::string& name) const {
    for (std::size_t i = 0; i < segments_.size(); ++i)
      if (segments_[i].name == name) return static_cast<int>(i);
    return -1;
  }
  /// Index of the marker called `name`, -1 if none.
  int find_marker(const std::string& name) const {
    for (std::size_t i = 0; i < markers_.size(); ++i)
      if (markers_[i].name == name) return static_cast<int>(i);
    return -1;
  }
  /// Names of the coordinates of q, "<joint>_<coordinate>" ("pelvis_tx", "Lhip_flex", ...).
  std::vector<std::string> coordinate_names() const {
    std::vector<std::string> names;
    for (const Segment& s : segments_)
      for (const std::string& c : s.coordinates) names.push_back(s.joint_name + "_" + c);
    return names;
  }
  /// True when coordinate `k` is a translation (mm), false for an angle (radians).
  bool is_translation(int k) const {
    const Segment& s = segments_[dof_segment_[k]];
    return k - s.first_dof < translation_count(s.joint);
  }

 private:
  std::vector<Segment> segments_;
  std::vector<Marker> markers_;
  std::vector<std::vector<int>> chain_dofs_;
  std::vector<int> dof_segment_;
  int dof_count_ = 0;
};

/// R <- R * R_axis(angle) given c = cos(angle), s = sin(angle): rotates two columns in place
/// (the columns of R are the frame's axes; turning the frame about its own axis `axis`).
template <typename Scalar>
void rotate_about_own_axis(Eigen::Matrix<Scalar, 3, 3>& R, Axis axis, const Scalar& c,
                           const Scalar& s) {
  const int a = static_cast<int>(axis), b = (a + 1) % 3, d = (a + 2) % 3;
  const Eigen::Matrix<Scalar, 3, 1> cb = R.col(b), cd = R.col(d);
  R.col(b) = c * cb + s * cd;
  R.col(d) = c * cd - s * cb;
}

namespace detail {
/// No record of the coordinate axes (forward kinematics only).
struct NoAxisRecord {
  template <typename V, typename P>
  void operator()(int, const V&, const P&) const noexcept {}
};
}  // namespace detail

/// One joint of the chain, the step every forward kinematics here is made of: on entry (R, o)
/// is the parent's pose (the lab for the root), on return the pose of segment `seg`, with
/// p_origin = o + R (offset + t) and R <- R R_a0(s0 q0) R_a1(s1 q1) ... for the joint's
/// coordinates `q_joint` (translations first, then angles). `record(dof, axis, point)` is
/// called for each coordinate with its unit axis in the frame (R, o) is expressed in and a
/// point on it, what an analytic Jacobian needs.
template <typename Scalar, typename Record = detail::NoAxisRecord>
void apply_joint(const Segment& seg, const Scalar* q_joint, Eigen::Matrix<Scalar, 3, 3>& R,
                 Eigen::Matrix<Scalar, 3, 1>& o, Record&& record = {}) {
  using std::cos;
  using std::sin;
  Eigen::Matrix<Scalar, 3, 1> local = seg.offset_mm.template cast<Scalar>();
  const int nt = translation_count(seg.joint);
  for (int k = 0; k < nt; ++k) {
    local[k] += q_joint[k];
    record(seg.first_dof + k, R.col(k), o);
  }
  o += R * local;
  for (std::size_t k = 0; k < seg.axes.size(); ++k) {
    const int dof = nt + static_cast<int>(k);
    const Scalar sign(seg.axes[k].sign);
    record(seg.first_dof + dof, sign * R.col(static_cast<int>(seg.axes[k].axis)), o);
    const Scalar angle = sign * q_joint[dof];
    rotate_about_own_axis(R, seg.axes[k].axis, Scalar(cos(angle)), Scalar(sin(angle)));
  }
}

/// The pose of segment `seg`'s joint in its parent: R_parent_child and the child origin in the
/// parent frame, from the joint's coordinates `q_joint` (translations first, then angles).
template <typename Scalar>
SegmentFrame<Scalar> joint_pose(const Segment& seg, const Scalar* q_joint) {
  SegmentFrame<Scalar> f;
  f.p_lab_origin.setZero();
  apply_joint(seg, q_joint, f.R_lab_seg, f.p_lab_origin);
  return f;
}

/// Forward kinematics: the lab pose of every segment from the generalised coordinates `q`
/// (length model.dof_count()) into `poses` (model.segment_count() frames, preallocated);
/// `record` as for apply_joint(), in the lab frame.
template <typename Scalar, typename Record = detail::NoAxisRecord>
void forward_kinematics(const Model& model, const Scalar* q, SegmentFrame<Scalar>* poses,
                        Record&& record = {}) {
  for (std::size_t i = 0; i < model.segment_count(); ++i) {
    const Segment& s = model.segment(i);
    Eigen::Matrix<Scalar, 3, 3> R = Eigen::Matrix<Scalar, 3, 3>::Identity();
    Eigen::Matrix<Scalar, 3, 1> o = Eigen::Matrix<Scalar, 3, 1>::Zero();
    if (s.parent >= 0) {
      R = poses[s.parent].R_lab_seg;
      o = poses[s.parent].p_lab_origin;
    }
    apply_joint(s, q + s.first_dof, R, o, record);
    poses[i].R_lab_seg = R;
    poses[i].p_lab_origin = o;
  }
}

/// Forward kinematics of one segment's chain only (root to `segment`): its lab pose.
template <typename Scalar>
SegmentFrame<Scalar> segment_pose(const Model& model, const Scalar* q, int segment) {
  const Segment& s = model.segment(static_cast<std::size_t>(segment));
  SegmentFrame<Scalar> f;
  if (s.parent < 0) {
    f.p_lab_origin.setZero();
  } else {
    f = segment_pose(model, q, s.parent);
  }
  apply_joint(s, q + s.first_dof, f.R_lab_seg, f.p_lab_origin);
  return f;
}

/// Lab positions of every marker (model.marker_count() x 3, row-major, mm) for coordinates q.
template <typename Scalar>
void marker_positions(const Model& model, const Scalar* q, Scalar* p_lab) {
  std::vector<SegmentFrame<Scalar>> poses(model.segment_count());
  forward_kinematics(model, q, poses.data());
  for (std::size_t m = 0; m < model.marker_count(); ++m) {
    const Marker& mk = model.markers()[m];
    const Eigen::Matrix<Scalar, 3, 1> p =
        poses[mk.segment].to_lab(mk.p_seg_mm.template cast<Scalar>());
    for (int a = 0; a < 3; ++a) p_lab[3 * m + a] = p[a];
  }
}

/// The intrinsic sequence whose axes are a joint's rotation axes: its own for three axes; for
/// two axes (a, b) the sequence (a, b, c) with c the remaining axis; for one axis a the
/// Tait-Bryan sequence starting with a (a, a+1, a+2 cyclically).
inline Sequence joint_sequence(const Segment& seg) {
  int ax[3] = {0, 1, 2};
  const std::size_t n = seg.axes.size();
  if (n == 0) return Sequence::XYZ;
  ax[0] = static_cast<int>(seg.axes[0].axis);
  if (n == 1) {
    ax[1] = (ax[0] + 1) % 3;
    ax[2] = (ax[0] + 2) % 3;
  } else {
    ax[1] = static_cast<int>(seg.axes[1].axis);
    ax[2] = n == 3 ? static_cast<int>(seg.axes[2].axis) : 3 - ax[0] - ax[1];
  }
  for (Sequence q : kAllSequences) {
    const auto a = gaitkin::detail::sequence_axes(q);
    if (a.i == ax[0] && a.j == ax[1] && a.k == ax[2]) return q;
  }
  gaitkin::detail::throw_expected("joint '" + seg.joint_name + "' axes",
                                  "consecutive axes that differ (an Euler/Cardan sequence)",
                                  "a repeated axis");
}

/// Inverse of forward_kinematics() for poses that may violate the joints: the coordinates q
/// (length model.dof_count()) whose joint rotations are closest in the Euler sense to the
/// relative rotations R_parent_child = R_lab_parent^T R_lab_child (euler_angles() with
/// joint_sequence(), angles divided by the axis signs; a joint with fewer than three axes keeps
/// the first angles of its sequence and ignores the rest: a projection). A free joint's
/// translation is the child origin in the parent frame minus the offset. A NaN pose gives NaN
/// coordinates for its joint and its children's joints.
inline void joint_coordinates(const Model& model, const SegmentFramed* poses, double* q) {
  for (std::size_t i = 0; i < model.segment_count(); ++i) {
    const Segment& s = model.segment(i);
    SegmentFramed rel = poses[i];
    if (s.parent >= 0) rel = relative_frame(poses[s.parent], poses[i]);
    double* qj = q + s.first_dof;
    const int nt = translation_count(s.joint);
    for (int k = 0; k < nt; ++k) qj[k] = rel.p_lab_origin[k] - s.offset_mm[k];
    if (s.axes.empty()) continue;
    const Eigen::Vector3d a = rel.valid() ? euler_angles(rel.R_lab_seg, joint_sequence(s))
                                          : Eigen::Vector3d::Constant(std::nan(""));
    for (std::size_t k = 0; k < s.axes.size(); ++k)
      qj[nt + static_cast<int>(k)] = a[static_cast<int>(k)] * s.axes[k].sign;
  }
}

/// Segment lengths and marker positions of the built-in lower body, in mm and ISB axes
/// (X anterior, Y up, Z right; left = negative Z). Defaults are those of the shared synthetic
/// data set's model.json (tests/data/synthetic).
struct LowerBodyGeometry {
  double asis_half_width = 125.0;  ///< LASI/RASI at z = -/+ this, at the pelvis origin
  Eigen::Vector3d hip_centre{-55.0, -75.0,
                             85.0};  ///< right hip centre in the pelvis (left: z negated)
  double thigh_length = 420.0;       ///< hip to knee centre, along -Y
  double shank_length = 410.0;       ///< knee to ankle centre, along -Y
};

/// The lower body of Lu & O'Connor (1999): pelvis (free joint, R = Rz(tilt) Rx(obliq)
/// Ry(rot)), thighs on ball hips (ZXY: flex, add, rot), shanks on `knee` joints and feet on
/// `ankle` joints, with the 16 Plug-in-Gait lower-body markers (LASI RASI LPSI RPSI, per side
/// THI KNE TIB ANK HEE TOE), unit weights. A hinge knee is Rz(-flex) (positive = flexion); a
/// ball knee is Rz(-flex) Rx(add) Ry(rot); a universal ankle Rz(dorsi) Rx(inv); a ball ankle
/// Rz(dorsi) Rx(inv) Ry(rot). Segment order: pelvis, Lthigh, Lshank, Lfoot, Rthigh, Rshank, Rfoot.
inline Model lower_body_model(JointType knee = JointType::Hinge,
                              JointType ankle = JointType::Universal,
                              const LowerBodyGeometry& g = {}) {
  if (knee != JointType::Hinge && knee != JointType::Ball && knee != JointType::Universal)
    gaitkin::detail::throw_expected("lower_body_model knee", "hinge, universal or ball",
                                    to_string(knee));
  if (ankle != JointType::Hinge && ankle != JointType::Ball && ankle != JointType::Universal)
    gaitkin::detail::throw_expected("lower_body_model ankle", "hinge, universal or ball",
                                    to_string(ankle));
  std::vector<Segment> segs;
  std::vector<Marker> marks;
  auto add_segment = [&](const std::string& name, int parent, JointType joint,
                         const std::string& joint_name, const Eigen::Vector3d& offset,
                         std::vector<JointAxis> axes, std::vector<std::string> coords) {
    Segment s;
    s.name = name;
    s.parent = parent;
    s.joint = joint;
    s.joint_name = joint_name;
    s.offset_mm = offset;
    s.axes = std::move(axes);
    s.coordinates = std::move(coords);
    segs.push_back(s);
    return static_cast<int>(segs.size()) - 1;
  };
  auto add_marker = [&](const std::string& name, int seg, const Eigen::Vector3d& p) {
    marks.push_back({name, seg, p, 1.0});
  };
  const int pelvis =
      add_segment("pelvis", -1, JointType::Free, "pelvis", Eigen::Vector3d::Zero(), {}, {});
  add_marker("LASI", pelvis, {0, 0, -g.asis_half_width});
  add_marker("RASI", pelvis, {0, 0, g.asis_half_width});
  add_marker("LPSI", pelvis, {-160, 20, -45});
  add_marker("RPSI", pelvis, {-160, 20, 45});
  std::vector<JointAxis> knee_axes;
  std::vector<std::string> knee_coords;
  if (knee == JointType::Hinge) {
    knee_axes = {{Axis::Z, -1.0}};
    knee_coords = {"flex"};
  } else if (knee == JointType::Universal) {
    knee_axes = {{Axis::Z, -1.0}, {Axis::X, 1.0}};
    knee_coords = {"flex", "add"};
  } else {
    knee_axes = {{Axis::Z, -1.0}, {Axis::X, 1.0}, {Axis::Y, 1.0}};
    knee_coords = {"flex", "add", "rot"};
  }
  for (const char* side : {"L", "R"}) {
    const std::string S = side;
    const double z = S == "L" ? -1.0 : 1.0;  // right is +Z
    const Eigen::Vector3d hip(g.hip_centre.x(), g.hip_centre.y(), z * std::abs(g.hip_centre.z()));
    const int thigh = add_segment(S + "thigh", pelvis, JointType::Ball, S + "hip", hip, {}, {});
    add_marker(S + "THI", thigh, {20, -0.5 * g.thigh_length, z * 75});
    add_marker(S + "KNE", thigh, {0, -g.thigh_length, z * 50});
    const int shank = add_segment(S + "shank", thigh, knee, S + "knee", {0, -g.thigh_length, 0},
                                  knee_axes, knee_coords);
    add_marker(S + "TIB", shank, {20, -200.0 / 410.0 * g.shank_length, z * 60});
    add_marker(S + "ANK", shank, {0, -g.shank_length, z * 35});
    const int foot =
        add_segment(S + "foot", shank, ankle, S + "ankle", {0, -g.shank_length, 0}, {},
                    ankle == JointType::Ball    ? std::vector<std::string>{"dorsi", "inv", "rot"}
                    : ankle == JointType::Hinge ? std::vector<std::string>{"dorsi"}
                                                : std::vector<std::string>{"dorsi", "inv"});
    add_marker(S + "HEE", foot, {-55, -45, 0});
    add_marker(S + "TOE", foot, {145, -35, 0});
  }
  return Model(std::move(segs), std::move(marks));
}

/// Lu & O'Connor's (1999) lower body with ball hips, knees and ankles (24 coordinates).
inline Model lu_oconnor_ball_model(const LowerBodyGeometry& g = {}) {
  return lower_body_model(JointType::Ball, JointType::Ball, g);
}

/// The hinge-knee, universal-ankle variant (18 coordinates): the synthetic data set's model.
inline Model hinge_knee_model(const LowerBodyGeometry& g = {}) {
  return lower_body_model(JointType::Hinge, JointType::Universal, g);
}

}  // namespace gaitkin::gom
