/// @file io/mot.hpp
/// OpenSim motion files (.mot, storage version 1), as gaitkin writes joint angles:
///
///     walk_angles
///     version=1
///     nRows=323
///     nColumns=7
///     inDegrees=yes
///     endheader
///     time  LHipAngles_X  LHipAngles_Y  LHipAngles_Z  ...   (tab-separated)
///     0     21.5          -3.25         nan           ...
///
/// nColumns counts the time column. A missing value is written `nan`. The reader takes the
/// same files (and OpenSim's own .mot/.sto with extra key=value header lines, which it
/// ignores): tab-separated when the column-label line holds a tab, otherwise separated by
/// runs of blanks; `nan` or an empty cell is NaN.
#pragma once

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "gaitkin/io/detail/text.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::io {

/// A .mot file in memory.
struct MotFile {
  std::string name;                ///< the first header line (OpenSim's name of the motion)
  std::optional<bool> in_degrees;  ///< inDegrees=yes/no; nullopt when the header does not say
  Table table;                     ///< `time` first, then the data columns
};

namespace detail {

/// Splits a .mot line at tabs, or at runs of blanks when `tabs` is false.
inline std::vector<std::string> split_mot(const Line& l, bool tabs, const std::string& source) {
  if (tabs) return split_cells(l, '\t', false, source);
  std::vector<std::string> cells;
  std::string_view s = trim(l.text);
  while (!s.empty()) {
    std::size_t end = 0;
    while (end < s.size() && s[end] != ' ' && s[end] != '\t') ++end;
    cells.emplace_back(s.substr(0, end));
    s = trim(s.substr(end));
  }
  return cells;
}

/// Parses a whole .mot text; see read_mot().
inline MotFile parse_mot(std::string_view text, const std::string& source) {
  const auto lines = split_lines(text);
  if (lines.empty()) throw_at_line(source, 1, "empty file: expected a .mot header");
  MotFile mot;
  std::optional<long long> rows_said, columns_said;
  std::size_t i = 0;
  bool ended = false;
  for (; i < lines.size(); ++i) {
    const Line& l = lines[i];
    const std::string_view t = trim(l.text);
    if (t == "endheader") {
      ended = true;
      ++i;
      break;
    }
    const auto eq = t.find('=');
    if (eq == std::string_view::npos) {
      if (i == 0) mot.name = std::string(t);
      continue;
    }
    const std::string key(trim(t.substr(0, eq)));
    const std::string_view value = trim(t.substr(eq + 1));
    if (key == "nRows") {
      rows_said = parse_integer(value, source, l.number, "nRows", 0, LLONG_MAX / 2);
    } else if (key == "nColumns") {
      columns_said = parse_integer(value, source, l.number, "nColumns", 1, INT_MAX);
    } else if (key == "inDegrees") {
      if (value != "yes" && value != "no")
        throw_at_line(
            source, l.number,
            "inDegrees: expected yes or no, got '" + std::string(value.substr(0, 40)) + "'");
      mot.in_degrees = value == "yes";
    }
  }
  if (!ended) throw_at_line(source, lines.back().number, "no 'endheader' line");
  if (!rows_said) throw_at_line(source, 1, "the header has no nRows=");
  if (!columns_said) throw_at_line(source, 1, "the header has no nColumns=");
  while (i < lines.size() && trim(lines[i].text).empty()) ++i;
  if (i >= lines.size())
    throw_at_line(source, lines.back().number + 1, "the file ends before the column labels");
  const Line& labels_line = lines[i++];
  const bool tabs = labels_line.text.find('\t') != std::string_view::npos;
  for (const std::string& raw : split_mot(labels_line, tabs, source)) {
    const std::string name(trim(raw));
    if (name.empty()) continue;  // trailing tabs
    if (mot.table.find(name))
      throw_at_line(source, labels_line.number, "two columns are called '" + name + "'");
    mot.table.names.push_back(name);
  }
  const std::size_t n = mot.table.names.size();
  if (n == 0 || mot.table.names[0] != "time")
    throw_at_line(source, labels_line.number, "expected the first column label to be 'time'");
  if (static_cast<long long>(n) != *columns_said)
    throw_at_line(source, labels_line.number,
                  "nColumns says " + std::to_string(*columns_said) + ", the labels line has " +
                      std::to_string(n) + " columns");
  mot.table.columns.resize(n);
  std::size_t rows = 0, last_line = labels_line.number;
  for (; i < lines.size(); ++i) {
    const Line& l = lines[i];
    if (trim(l.text).empty()) continue;
    last_line = l.number;
    const auto cells = split_mot(l, tabs, source);
    bool extra = cells.size() < n;
    for (std::size_t c = n; c < cells.size() && !extra; ++c) extra = !trim(cells[c]).empty();
    if (extra)
      throw_at_line(source, l.number,
                    "expected " + std::to_string(n) + " cells, as the labels line has, got " +
                        std::to_string(cells.size()));
    for (std::size_t c = 0; c < n; ++c)
      mot.table.columns[c].push_back(
          parse_cell(cells[c], source, l.number, "column '" + mot.table.names[c] + "'"));
    if (std::isnan(mot.table.columns[0].back()))
      throw_at_line(source, l.number, "the time cell is empty or nan");
    ++rows;
  }
  if (static_cast<long long>(rows) != *rows_said)
    throw_at_line(source, last_line,
                  "nRows says " + std::to_string(*rows_said) + ", the file has " +
                      std::to_string(rows) + " rows");
  return mot;
}

/// A .mot cell name: no tab, blank or line break (OpenSim splits labels at blanks).
inline const std::string& mot_name(const std::string& name) {
  if (name.empty() || name.find_first_of(" \t\r\n") != std::string::npos)
    throw InvalidArgument("MOT column name: expected a name without blanks, got '" + name + "'");
  return name;
}

}  // namespace detail

/// Reads an OpenSim .mot file from a stream; `source` names it in errors.
inline MotFile read_mot(std::istream& in, const std::string& source) {
  const std::string text = detail::read_stream_text(in, source);
  return detail::parse_mot(text, source);
}

/// Reads an OpenSim .mot file ("-" is stdin). Throws IoError if it cannot be read,
/// FormatError naming the file and line if it is malformed (no endheader, nRows/nColumns that
/// disagree with the data, ragged rows, non-numeric cells, a first column other than time).
inline MotFile read_mot(const std::string& path) {
  const std::string text = detail::read_text(path);
  return detail::parse_mot(text, path == "-" ? "<stdin>" : path);
}

/// Writes `table` as a .mot named `name`; its first column must be `time` (seconds).
/// Throws InvalidArgument if it is not, if the table is invalid or a name holds a blank.
inline void write_mot(std::ostream& out, const Table& table, const std::string& name,
                      bool in_degrees = true) {
  table.validate();
  if (table.column_count() == 0 || table.names[0] != "time")
    gaitkin::detail::throw_expected(
        "write_mot first column", "'time'",
        table.column_count() == 0 ? std::string("no column") : table.names[0]);
  if (name.find_first_of("\r\n") != std::string::npos || name.find('=') != std::string::npos ||
      detail::trim(name) == "endheader")
    throw InvalidArgument("write_mot name: expected one line without '=', got '" + name + "'");
  std::string line = (name.empty() ? std::string("gaitkin") : name) +
                     "\nversion=1\nnRows=" + std::to_string(table.row_count()) +
                     "\nnColumns=" + std::to_string(table.column_count()) +
                     "\ninDegrees=" + (in_degrees ? "yes" : "no") + "\nendheader\n";
  for (std::size_t c = 0; c < table.column_count(); ++c) {
    if (c) line.push_back('\t');
    line += detail::mot_name(table.names[c]);
  }
  line.push_back('\n');
  out << line;
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    line.clear();
    for (std::size_t c = 0; c < table.column_count(); ++c) {
      if (c) line.push_back('\t');
      detail::append_number(line, table.columns[c][r], "nan");
    }
    line.push_back('\n');
    out << line;
  }
}

/// Writes `table` as a .mot to `path` ("-" is stdout), atomically; named after the file.
inline void write_mot(const std::string& path, const Table& table, bool in_degrees = true) {
  table.validate();
  const std::string name = path == "-" ? std::string() : detail::file_stem_of(path);
  detail::write_output(path, [&](std::ostream& out) { write_mot(out, table, name, in_degrees); });
}

/// Writes the trial's Angle points (degrees) as a .mot: time, then NAME_X, NAME_Y, NAME_Z per
/// angle, names without their subject prefix (duplicate and empty labels renamed by
/// output_point_names()); returns the angles written under another name.
inline std::vector<PointRename> write_mot(std::ostream& out, const Trial& trial,
                                          const std::string& name) {
  OutputPointNames names = output_point_names(trial, PointFilter::Angles);
  write_mot(out, table_from_trial(trial, names, FrameColumns::TimeOnly), name, true);
  return std::move(names.renames);
}

/// Writes the trial's Angle points as a .mot to `path` ("-" is stdout), atomically; returns
/// the renamed angles.
inline std::vector<PointRename> write_mot(const std::string& path, const Trial& trial) {
  OutputPointNames names = output_point_names(trial, PointFilter::Angles);
  write_mot(path, table_from_trial(trial, names, FrameColumns::TimeOnly), true);
  return std::move(names.renames);
}

}  // namespace gaitkin::io
