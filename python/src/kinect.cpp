// gaitkin.kinect: Kinect v2 recordings (docs/kinect.md): the skeleton, its chapter-2 angles, and
// the IR marker tracking of io/kinect_recording.hpp, with the `gaitkin kinect` command's
// options.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "gaitkin/io/camera_json.hpp"
#include "gaitkin/io/kinect_recording.hpp"
#include "gaitkin/kinect/camera.hpp"
#include "gaitkin/kinect/ir_tracking.hpp"
#include "gaitkin/kinect/skeleton.hpp"

namespace gaitkin_python {
namespace {

gaitkin::WalkingDirection walking_of(const std::string& w) {
  if (w == "toward") return gaitkin::WalkingDirection::TowardCamera;
  if (w == "away") return gaitkin::WalkingDirection::AwayFromCamera;
  throw gaitkin::InvalidArgument("walking: expected 'toward' or 'away', got '" + w + "'");
}

std::vector<gaitkin::KinectSkeletonFrame> read_skeleton_file(py::handle path) {
  const std::string p = path_of(path);
  require_file(p);
  return gaitkin::io::read_kinect_skeleton_csv(p);
}

}  // namespace

void bind_kinect(py::module_& m) {
  m.attr("joint_names") = [] {
    std::vector<std::string> v(gaitkin::kKinectJointNames,
                               gaitkin::kKinectJointNames + gaitkin::kKinectJointCount);
    return v;
  }();
  m.def(
      "read_skeleton",
      [](py::handle path) {
        const std::vector<gaitkin::KinectSkeletonFrame> frames = read_skeleton_file(path);
        const std::size_t n = frames.size(), J = gaitkin::kKinectJointCount;
        py::array_t<double> time(n), positions({n, J, std::size_t{3}}),
            pixels({n, J, std::size_t{2}});
        py::array_t<int> state({n, J});
        auto p = positions.mutable_unchecked<3>();
        auto uv = pixels.mutable_unchecked<3>();
        auto s = state.mutable_unchecked<2>();
        for (std::size_t f = 0; f < n; ++f) {
          time.mutable_at(f) = frames[f].timestamp_s;
          for (std::size_t j = 0; j < J; ++j) {
            for (int a = 0; a < 3; ++a) p(f, j, a) = frames[f].p_cam[j][a];
            for (int a = 0; a < 2; ++a) uv(f, j, a) = frames[f].uv[j][a];
            s(f, j) = static_cast<int>(frames[f].state[j]);
          }
        }
        py::dict d;
        d["time"] = time;
        d["joint_names"] =
            py::module_::import("gaitkin._gaitkin").attr("kinect").attr("joint_names");
        d["positions"] = positions;
        d["pixels"] = pixels;
        d["state"] = state;
        return d;
      },
      py::arg("path"),
      "a recording's skeleton.csv: time (s), positions (frames, 25, 3; mm, camera frame), "
      "pixels (frames, 25, 2; depth image), state (0 not tracked, 1 inferred, 2 tracked)");
  m.def(
      "skeleton_angles",
      [](py::handle path, const std::string& walking, const std::string& min_state) {
        gaitkin::MinimumState ms;
        if (min_state == "inferred")
          ms = gaitkin::MinimumState::Inferred;
        else if (min_state == "tracked")
          ms = gaitkin::MinimumState::Tracked;
        else
          throw gaitkin::InvalidArgument("min_state: expected 'inferred' or 'tracked', got '" +
                                         min_state + "'");
        const auto frames = read_skeleton_file(path);
        return table_to_dict(gaitkin::kinect_angle_table(
            frames, gaitkin::gait_frame_in_camera(walking_of(walking)), ms));
      },
      py::arg("path"), py::arg("walking") = "toward", py::arg("min_state") = "inferred",
      "the thesis's chapter-2 angles of a skeleton.csv (deg), as `gaitkin angles "
      "--kinect-skeleton`: LPelvisAngles ... RAnkleAngles as (frames, 3) arrays");
  m.def(
      "track",
      [](py::handle folder, const std::string& markers, py::handle intrinsics,
         const std::string& method, const std::string& frame, const std::string& undistortion,
         const std::string& sacrum, const std::string& walking) {
        const std::string dir = path_of(folder);
        require_file(dir);
        const std::string intr = path_of(intrinsics);
        gaitkin::io::RecordingOptions opt;
        if (method == "thesis")
          opt.tracker = gaitkin::TrackerOptions::thesis();
        else if (method != "gaitkin")
          throw gaitkin::InvalidArgument("method: expected 'gaitkin' or 'thesis', got '" + method +
                                         "'");
        const std::string set_name =
            markers.empty() ? (method == "thesis" ? "thesis-human" : "human") : markers;
        gaitkin::MarkerSet set;
        if (set_name == "human") {
          set = gaitkin::gaitkin_human_marker_set();
        } else if (set_name == "thesis-human") {
          set = gaitkin::thesis_human_marker_set();
        } else if (set_name == "humanoid") {
          set = gaitkin::thesis_humanoid_marker_set();
        } else {
          require_file(set_name);
          set = gaitkin::io::read_domains_csv(set_name);
        }
        if (undistortion == "eq32")
          opt.tracker.undistortion = gaitkin::Undistortion::ThesisEq32;
        else if (undistortion != "exact")
          throw gaitkin::InvalidArgument("undistortion: expected 'exact' or 'eq32', got '" +
                                         undistortion + "'");
        if (frame == "gait")
          opt.gait_frame = true;
        else if (frame != "camera")
          throw gaitkin::InvalidArgument("frame: expected 'camera' or 'gait', got '" + frame + "'");
        if (sacrum == "thesis")
          opt.sacrum = gaitkin::SacrumEstimate::ThesisLiteral;
        else if (sacrum != "behind-above")
          throw gaitkin::InvalidArgument("sacrum: expected 'behind-above' or 'thesis', got '" +
                                         sacrum + "'");
        opt.tracker.walking = walking_of(walking);
        gaitkin::CameraIntrinsics ci;
        if (intr == "kinect-v2") {
          ci = gaitkin::kinect_v2_ir_intrinsics();
        } else {
          require_file(intr);
          ci = gaitkin::io::read_camera_json(intr);
        }
        const gaitkin::Camera camera(ci);
        std::vector<gaitkin::io::LandmarkReport> report;
        PyTrial t;
        {
          py::gil_scoped_release release;
          t.trial = gaitkin::io::track_recording(dir, camera, set, opt, &report);
        }
        py::dict seen;
        for (const gaitkin::io::LandmarkReport& r : report) seen[py::str(r.name)] = r.frames_seen;
        return py::make_tuple(std::move(t), seen);
      },
      py::arg("recording"), py::arg("markers") = "", py::arg("intrinsics") = "kinect-v2",
      py::arg("method") = "gaitkin", py::arg("frame") = "camera", py::arg("undistortion") = "exact",
      py::arg("sacrum") = "behind-above", py::arg("walking") = "toward",
      "tracks the IR markers of a recording folder (ir_NNNNNN.pgm, depth_NNNNNN.pgm, frames.csv, "
      "skeleton.csv; "
      "docs/kinect.md), as `gaitkin kinect`: (Trial of landmark trajectories in mm, "
      "{landmark: frames seen})");
}

}  // namespace gaitkin_python
