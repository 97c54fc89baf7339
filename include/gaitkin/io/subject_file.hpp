/// @file io/subject_file.hpp
/// Subject measurements from whichever file holds them: a Vicon .vsk, gaitkin's subject JSON,
/// or a C3D's PROCESSING group (where Vicon Nexus stores them with each trial).
#pragma once

#include <string>

#include "gaitkin/detail/ascii.hpp"
#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/io/subject_json.hpp"
#include "gaitkin/io/vsk.hpp"
#include "gaitkin/subject.hpp"

namespace gaitkin::io {

/// Reads subject measurements from a .vsk, .json or .c3d file (by extension, case-insensitive);
/// throws InvalidArgument naming the file for any other extension.
inline SubjectMeasurements read_subject(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext =
      gaitkin::detail::ascii_lower(dot == std::string::npos ? std::string() : path.substr(dot + 1));
  if (ext == "vsk") return read_vsk(path);
  if (ext == "json") return read_subject_json(path);
  if (ext == "c3d") return subject_from_parameters(read_c3d(path).parameters);
  throw InvalidArgument(
      "'" + path +
      "': expected subject measurements in a .vsk, .json or .c3d file, got the extension '" + ext +
      "'");
}

}  // namespace gaitkin::io
