// The settings of `gaitkin angles`, as plain data: filled by the CLI11 definitions of
// cmd_angles.cpp, and read by the gom path (cmd_angles_gom.cpp) for --method gom|segment.
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::cli {

struct AnglesOptions {
  std::string trial;            ///< TRIAL
  std::string subject;          ///< --subject, empty: TRIAL's PROCESSING group
  std::string static_path;      ///< --static
  std::string out = "-";        ///< -o, --out
  std::string prefix;           ///< --prefix
  std::string up;               ///< --up, empty: the file's or the data's vertical
  std::string kinect_skeleton;  ///< --kinect-skeleton
  std::string walking = "toward";
  std::string method = "pig";
  std::string model;  ///< --model MODEL.json
  std::string poses;  ///< --poses
  std::string knee = "ball";
  std::string ankle = "universal";  ///< already "ball" when --knee is not ball and --ankle absent
  bool stats = false, summary = false, static_trial = false, no_heel = false;
  bool kinetics = false;             ///< --kinetics
  std::string body = "lower";        ///< --body lower|full
  bool segments = false;             ///< --segments
  std::string plate_feet;            ///< --plate-feet, empty: every plate Auto
  std::string grf_window = "nexus";  ///< --grf-window nexus|contact
  int threads = 1;
  std::string smooth;               ///< --smooth auto|WEIGHT, empty: per-frame gom
  double cutoff_hz = 0;             ///< --cutoff, 0: no low-pass filter of the markers
  int order = 2;                    ///< --order (design order of the Butterworth filter)
  long fill_gaps = 0;               ///< --fill-gaps, 0: no gap filling
  std::set<std::string> given;      ///< long names given on the command line ("--knee")
  std::set<std::string> from_file;  ///< long names whose value came from --config
  bool has(const std::string& name) const {
    return given.count(name) != 0 || from_file.count(name) != 0;
  }
};

/// Global optimisation of the Plug-in-Gait lower body on one trial, as `gaitkin report
/// --method gom` shows it: the angles by Plug-in-Gait's names, and per model marker the RMS of
/// its residual distance (mm) over the frames where it was seen and the frame solved.
struct GomPigAngles {
  Table table;
  std::vector<std::pair<std::string, double>> marker_rms_mm;
  std::size_t unsolved_frames = 0;
  /// With AnglesOptions::smooth: how it was smoothed (one line, for the report); else empty.
  std::string smoothing;
};

}  // namespace gaitkin::cli
