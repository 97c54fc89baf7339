/// @file io/trial_io.hpp
/// Reading and writing a trial in the format its file name says: .c3d, .trc, .csv (gaitkin's
/// layout or a Vicon Nexus export, recognised by content); .mot is written for angles.
#pragma once

#include <string>
#include <vector>

#include "gaitkin/detail/ascii.hpp"
#include "gaitkin/error.hpp"
#include "gaitkin/io/c3d.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/mot.hpp"
#include "gaitkin/io/trc.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::io {

/// File formats gaitkin reads or writes trials in.
enum class TrialFormat { C3d, Trc, Csv, Mot };

/// The format a file name's extension names (case-insensitive); "-" (standard output or input)
/// is CSV. Throws InvalidArgument naming the file for any other extension.
inline TrialFormat format_from_path(const std::string& path) {
  if (path == "-") return TrialFormat::Csv;
  const auto dot = path.rfind('.');
  const std::string ext =
      gaitkin::detail::ascii_lower(dot == std::string::npos ? std::string() : path.substr(dot + 1));
  if (ext == "c3d") return TrialFormat::C3d;
  if (ext == "trc") return TrialFormat::Trc;
  if (ext == "csv") return TrialFormat::Csv;
  if (ext == "mot") return TrialFormat::Mot;
  throw InvalidArgument("'" + path +
                        "': expected a .c3d, .trc, .csv or .mot file name, got the extension '" +
                        ext + "'");
}

/// Reads a trial from a .c3d, .trc or .csv file.
inline Trial read_trial(const std::string& path) {
  switch (format_from_path(path)) {
    case TrialFormat::C3d:
      return read_c3d(path);
    case TrialFormat::Trc:
      return read_trc(path);
    case TrialFormat::Csv:
      return read_csv(path);
    case TrialFormat::Mot:
      break;
  }
  throw InvalidArgument("'" + path +
                        "': gaitkin writes .mot files but does not read trials from them");
}

/// Writes a trial in the format of `path` ("-" writes CSV to standard output). Every writer
/// writes a temporary file and renames it, so a failure leaves an existing file as it was.
/// `command_line` goes into a C3D's GAITKIN group. Returns the points a CSV, TRC or MOT file
/// names otherwise than their label without prefix (duplicate or empty labels,
/// output_point_names()); a C3D keeps every label as it is (none).
inline std::vector<PointRename> write_trial(const Trial& trial, const std::string& path,
                                            const std::string& command_line = {}) {
  switch (format_from_path(path)) {
    case TrialFormat::C3d: {
      C3dWriteOptions o;
      o.command_line = command_line;
      write_c3d(trial, path, o);
      return {};
    }
    case TrialFormat::Trc:
      return write_trc(path, trial);
    case TrialFormat::Csv:
      return write_csv(path, trial);
    case TrialFormat::Mot:
      return write_mot(path, trial);
  }
  return {};
}

}  // namespace gaitkin::io
