// The settings of `gaitkin angles`, as plain data: filled by the CLI11 definitions of
// cmd_angles.cpp and handed to the gom module (cmd_angles_gom.cpp, loaded with dlopen) for
// --method gom|segment. Both sides are built from this header by the same build.
#pragma once

#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"
#include "gaitkin/version.hpp"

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

/// The gom module's entry point, `gaitkin_cli_gom_run`: 0 on success, else 1 (an error) or 2
/// (a usage error) with the message in *error; it never throws.
using GomModuleRun = int (*)(const AnglesOptions* options, const Trial* trial,
                             const std::string* command_line, std::string* error);
/// The gom module's `gaitkin_cli_gom_abi`: its gom_module_abi().
using GomModuleAbi = const char* (*)();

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
/// The gom module's `gaitkin_cli_gom_pig`: fills *out; 0, 1 or 2 as GomModuleRun.
using GomModulePig = int (*)(const AnglesOptions* options, const Trial* trial, GomPigAngles* out,
                             std::string* error);

/// What the executable and the gom module must agree on before one calls the other.
inline std::string gom_module_abi() {
  char buf[128];
  std::snprintf(buf, sizeof buf,
                "gaitkin %s options %zu trial %zu string %zu table %zu gom-pig %zu",
                version_string(), sizeof(AnglesOptions), sizeof(Trial), sizeof(std::string),
                sizeof(Table), sizeof(GomPigAngles));
  return buf;
}

}  // namespace gaitkin::cli
