/// @file io/trc.hpp
/// OpenSim marker files (.trc, PathFileType 4, tab-separated):
///
///     PathFileType  4  (X/Y/Z)  walk.trc
///     DataRate  CameraRate  NumFrames  NumMarkers  Units  OrigDataRate  OrigDataStartFrame
///     OrigNumFrames 120       120         323        39          mm     120           695 323
///     Frame#  Time  LASI        RASI ...
///                   X1  Y1  Z1  X2  Y2  Z2 ...
///     (blank line)
///     695     0     -246.6  252.4  789.9 ...
///
/// Reading converts positions to mm (Units m, cm or mm; Trial::source_units keeps what the
/// file said) and takes Trial::first_frame from the first Frame#; the Time column is checked
/// to be a number but not used (times are (frame - first frame) / DataRate). A gap is an
/// empty cell or NaN. Writing puts the trial's Marker points only, in mm, labels without their
/// subject prefix (duplicate and empty labels renamed by output_point_names(), table.hpp),
/// gaps as empty cells, numbers in shortest round-trip form. A name is read as the label it
/// says: PersonA:PELV reads back as the point PersonA:PELV.
#pragma once

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <istream>
#include <limits>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "gaitkin/io/detail/text.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::io {

namespace detail {

/// Parses a whole .trc text; see read_trc().
inline Trial parse_trc(std::string_view text, const std::string& source) {
  const auto lines = split_lines(text);
  if (lines.empty()) throw_at_line(source, 1, "empty file: expected a TRC header");
  const auto header_line = [&](std::size_t k, const char* what) -> const Line& {
    if (k >= lines.size())
      throw_at_line(source, k + 1, std::string("the file ends before the ") + what + " line");
    return lines[k];
  };
  {
    const auto cells = split_cells(lines[0], '\t', false, source);
    if (trim(cells[0]) != "PathFileType")
      throw_at_line(source, 1, "not a TRC file: expected 'PathFileType' first on line 1");
  }
  const Line& keys_line = header_line(1, "DataRate/NumFrames/... keys");
  const Line& values_line = header_line(2, "header values");
  const auto keys = split_cells(keys_line, '\t', false, source);
  const auto values = split_cells(values_line, '\t', false, source);
  const auto value_of = [&](const char* key, bool required) -> std::string {
    for (std::size_t k = 0; k < keys.size(); ++k) {
      if (trim(keys[k]) != key) continue;
      if (k >= values.size() || trim(values[k]).empty())
        throw_at_line(source, 3, std::string("no value under ") + key);
      return std::string(trim(values[k]));
    }
    if (required) throw_at_line(source, 2, std::string("the header has no ") + key);
    return {};
  };
  const auto rate = parse_number(value_of("DataRate", true));
  if (!rate || !(*rate > 0.0))
    throw_at_line(source, 3,
                  "DataRate: expected a positive number, got '" + value_of("DataRate", true) + "'");
  const long long frames =
      parse_integer(value_of("NumFrames", true), source, 3, "NumFrames", 0, LLONG_MAX / 2);
  const long long markers =
      parse_integer(value_of("NumMarkers", true), source, 3, "NumMarkers", 0, INT_MAX);
  const std::string units = value_of("Units", true);
  const auto mm = millimetres_per(units);
  if (!mm) throw_at_line(source, 3, "Units: expected mm, cm or m, got '" + units + "'");

  Trial trial;
  trial.rate = *rate;
  trial.source_units = units;
  {
    const Line& l = header_line(3, "marker names (Frame# Time NAME ...)");
    const auto cells = split_cells(l, '\t', false, source);
    if (cells.size() < 2 || trim(cells[0]) != "Frame#" || trim(cells[1]) != "Time")
      throw_at_line(source, l.number, "expected the marker names row 'Frame#<tab>Time<tab>...'");
    for (std::size_t c = 2; c < cells.size(); ++c) {
      const std::string name(trim(cells[c]));
      if (name.empty()) continue;
      if (std::find(trial.labels.begin(), trial.labels.end(), name) != trial.labels.end())
        throw_at_line(source, l.number, "a second marker called '" + name + "'");
      trial.labels.push_back(name);
      trial.descriptions.emplace_back();
      trial.kinds.push_back(PointKind::Marker);
    }
    if (static_cast<long long>(trial.labels.size()) != markers)
      throw_at_line(source, l.number,
                    "NumMarkers says " + std::to_string(markers) + ", the names row has " +
                        std::to_string(trial.labels.size()) + " names");
  }
  {
    const Line& l = header_line(4, "X1 Y1 Z1 ...");
    std::size_t count = 0;
    for (const auto& c : split_cells(l, '\t', false, source))
      if (!trim(c).empty()) ++count;
    if (static_cast<long long>(count) != 3 * markers)
      throw_at_line(source, l.number,
                    "expected " + std::to_string(3 * markers) +
                        " coordinate labels (X1 Y1 Z1 ...), "
                        "got " +
                        std::to_string(count));
  }
  const std::size_t points = trial.labels.size();
  const std::size_t expected_cells = 2 + 3 * points;
  std::size_t rows = 0, last_line = 5;
  for (std::size_t i = 5; i < lines.size(); ++i) {
    const Line& l = lines[i];
    if (is_blank(l.text, '\t')) continue;
    last_line = l.number;
    const auto cells = split_cells(l, '\t', false, source);
    if (cells.size() < expected_cells)
      throw_at_line(source, l.number,
                    "expected " + std::to_string(expected_cells) + " cells (Frame#, Time, 3 per " +
                        "marker), got " + std::to_string(cells.size()));
    for (std::size_t c = expected_cells; c < cells.size(); ++c)
      if (!trim(cells[c]).empty())
        throw_at_line(source, l.number,
                      "cell " + std::to_string(c + 1) + " lies beyond the " +
                          std::to_string(expected_cells) + " the header announces");
    const long long frame = parse_integer(cells[0], source, l.number, "Frame#",
                                          -static_cast<long long>(INT_MAX), INT_MAX);
    if (rows == 0) {
      trial.first_frame = static_cast<int>(frame);
    } else if (frame != static_cast<long long>(trial.first_frame) + static_cast<long long>(rows)) {
      throw_at_line(source, l.number,
                    "Frame# " + std::to_string(frame) + " does not follow frame " +
                        std::to_string(trial.first_frame + static_cast<long long>(rows) - 1) +
                        " (frames must be consecutive)");
    }
    const auto time = parse_number(cells[1]);
    if (!time || std::isnan(*time))
      throw_at_line(source, l.number,
                    "expected a number in the Time column, got '" +
                        std::string(trim(cells[1]).substr(0, 40)) + "'");
    for (std::size_t p = 0; p < points; ++p)
      for (std::size_t a = 0; a < 3; ++a)
        trial.positions.push_back(parse_cell(cells[2 + 3 * p + a], source, l.number,
                                             "the " + std::string(1, static_cast<char>('X' + a)) +
                                                 " column of " + trial.labels[p]) *
                                  *mm);
    ++rows;
  }
  if (static_cast<long long>(rows) != frames)
    throw_at_line(source, last_line,
                  "NumFrames says " + std::to_string(frames) + ", the file has " +
                      std::to_string(rows) + " data rows");
  if (points == 0) trial.frames_without_points = rows;  // frames without markers (analog only)
  if (rows == 0) {
    const std::string start = value_of("OrigDataStartFrame", false);
    if (const auto f = parse_number(start); f && *f == std::floor(*f) && std::abs(*f) < INT_MAX)
      trial.first_frame = static_cast<int>(*f);
  }
  return trial;
}

/// A name as a TRC cell: no tab or line break allowed.
inline const std::string& trc_name(const std::string& name) {
  if (name.find_first_of("\t\r\n") != std::string::npos)
    throw InvalidArgument("TRC marker name: expected no tab or line break, got '" + name + "'");
  return name;
}

}  // namespace detail

/// Reads an OpenSim .trc marker file from a stream; `source` names it in errors.
inline Trial read_trc(std::istream& in, const std::string& source) {
  const std::string text = detail::read_stream_text(in, source);
  return detail::parse_trc(text, source);
}

/// Reads an OpenSim .trc marker file ("-" is stdin); positions in mm. Throws IoError if it
/// cannot be read, FormatError naming the file and line if it is malformed (missing header
/// lines, NumFrames/NumMarkers that disagree with the data, ragged rows, non-numeric cells).
inline Trial read_trc(const std::string& path) {
  const std::string text = detail::read_text(path);
  return detail::parse_trc(text, path == "-" ? "<stdin>" : path);
}

/// Writes the trial's Marker points as a .trc (mm), named as output_point_names() of the
/// markers gives; `file_name` goes on the first line. Returns the markers written under another
/// name than their label without prefix. Throws InvalidArgument if the trial is invalid.
inline std::vector<PointRename> write_trc(std::ostream& out, const Trial& trial,
                                          const std::string& file_name = {}) {
  OutputPointNames names = output_point_names(trial, PointFilter::Markers);
  const Table table = table_from_trial(trial, names, FrameColumns::FrameAndTime);
  const std::size_t markers = (table.column_count() - 2) / 3;
  const std::size_t frames = table.row_count();
  const std::string rate = detail::format_number(trial.rate);
  std::string line = "PathFileType\t4\t(X/Y/Z)\t" + detail::trc_name(file_name) + "\n";
  line +=
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame"
      "\tOrigNumFrames\n";
  line += rate + "\t" + rate + "\t" + std::to_string(frames) + "\t" + std::to_string(markers) +
          "\tmm\t" + rate + "\t" + std::to_string(trial.first_frame) + "\t" +
          std::to_string(frames) + "\n";
  line += "Frame#\tTime";
  for (std::size_t m = 0; m < markers; ++m) {
    const std::string& x = table.names[2 + 3 * m];
    line += "\t" + detail::trc_name(x.substr(0, x.size() - 2)) + "\t\t";
  }
  line += "\n\t";
  for (std::size_t m = 1; m <= markers; ++m) {
    const std::string k = std::to_string(m);
    line += "\tX" + k + "\tY" + k + "\tZ" + k;
  }
  line += "\n\n";
  out << line;
  for (std::size_t r = 0; r < frames; ++r) {
    line.clear();
    line += std::to_string(trial.first_frame + static_cast<long long>(r));
    for (std::size_t c = 1; c < table.column_count(); ++c) {
      line.push_back('\t');
      detail::append_number(line, table.columns[c][r]);
    }
    line.push_back('\n');
    out << line;
  }
  return std::move(names.renames);
}

/// Writes the trial's Marker points as a .trc to `path` ("-" is stdout), atomically; returns
/// the renamed markers as write_trc(std::ostream&, ...) does.
inline std::vector<PointRename> write_trc(const std::string& path, const Trial& trial) {
  const std::string name = path == "-" ? std::string() : detail::file_name_of(path);
  std::vector<PointRename> renames;
  detail::write_output(path, [&](std::ostream& out) { renames = write_trc(out, trial, name); });
  return renames;
}

}  // namespace gaitkin::io
