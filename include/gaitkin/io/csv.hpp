/// @file io/csv.hpp
/// gaitkin's CSV layout, shared by every gaitkin command that writes frames:
///
///     frame,time,LASI_X,LASI_Y,LASI_Z,...,LHipAngles_X,...
///     695,0,-246.621,252.406,789.858,...
///     696,0.008333333333333333,,,,...        (an empty cell is a gap)
///
/// `frame` is Trial::first_frame + index, `time` is (frame - first frame) / rate in seconds,
/// then three columns per point named after its label without the subject prefix
/// ("Test:LASI" -> LASI_X, LASI_Y, LASI_Z), markers in mm, model outputs in their own units.
/// Duplicate and empty labels are written as output_point_names() renames them
/// (PersonA:PELV_X, RANK_2_X, POINT5_X); reading takes each triple's name as the label, so
/// PersonA:PELV_X reads back as the point PersonA:PELV.
/// Numbers are written in the shortest form that reads back to the same double.
///
/// A generic column table (gaitkin::Table: a header row of names, rows of numbers, empty for
/// NaN) is read and written by the same functions; read_csv() reads Vicon Nexus CSV exports
/// too, recognised by their content (io/vicon_csv.hpp).
#pragma once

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
#include "gaitkin/io/vicon_csv.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::io {

namespace detail {

/// Parses a gaitkin CSV table: a header row of unique, non-empty names, then rows of exactly
/// as many cells (empty or "nan" = NaN). Trailing blank lines are ignored; a blank line with
/// rows after it is an error (in a one-column table every line is a row, a blank one NaN).
inline Table parse_csv_table(std::string_view text, const std::string& source) {
  const auto lines = split_lines(text);
  if (lines.empty()) throw_at_line(source, 1, "empty file: expected a header row of column names");
  Table table;
  for (const std::string& raw : split_cells(lines[0], ',', true, source)) {
    const std::string name(trim(raw));
    if (name.empty())
      throw_at_line(source, 1, "column " + std::to_string(table.names.size() + 1) + " has no name");
    if (table.find(name)) throw_at_line(source, 1, "two columns are called '" + name + "'");
    table.names.push_back(name);
  }
  const std::size_t n = table.names.size();
  table.columns.resize(n);
  std::size_t blank_line = 0;  // first blank line seen, 0 for none
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const Line& l = lines[i];
    if (n > 1 && is_blank(l.text, ',')) {
      if (blank_line == 0) blank_line = l.number;
      continue;
    }
    if (blank_line != 0)
      throw_at_line(source, blank_line, "blank line inside the data (rows follow it)");
    const auto cells = split_cells(l, ',', true, source);
    if (cells.size() != n)
      throw_at_line(source, l.number,
                    "expected " + std::to_string(n) + " cells, as the header has, got " +
                        std::to_string(cells.size()));
    for (std::size_t c = 0; c < n; ++c)
      table.columns[c].push_back(
          parse_cell(cells[c], source, l.number, "column '" + table.names[c] + "'"));
  }
  return table;
}

/// The spacing of the decimal grid the times were printed on: 10^-d for the smallest d <= 9
/// that makes every time a whole number of 10^-d (to 1e-6 of a step), or 0 when none does
/// (times printed in full).
inline double time_print_resolution(const std::vector<double>& time) {
  double step = 1.0;
  for (int d = 0; d <= 9; ++d, step /= 10.0) {
    bool on_grid = true;
    for (std::size_t i = 0; i < time.size() && on_grid; ++i) {
      const double k = time[i] / step;
      on_grid = std::abs(k - std::round(k)) <= 1e-6;
    }
    if (on_grid) return step;
  }
  return 0.0;
}

/// The rate a time column was written with, or 0 when it cannot tell (fewer than 2 rows).
/// Row i sits on line i + 2 of `source` (for errors). See read_csv() for the rules.
inline double rate_from_time_column(const std::vector<double>& time, const std::string& source) {
  const std::size_t n = time.size();
  for (std::size_t i = 0; i < n; ++i)
    if (std::isnan(time[i])) throw_at_line(source, i + 2, "the time cell is empty");
  if (n < 2) return 0.0;
  const double t0 = time.front();
  const double span = time.back() - t0;
  const double estimate = static_cast<double>(n - 1) / span;
  if (!(span > 0.0) || !std::isfinite(estimate))
    throw_at_line(source, n + 1, "the time column does not increase");
  // 1. A time column gaitkin wrote holds exactly i / rate (Trial::time_of): find that rate
  //    back among the estimate rounded to an integer, to 12 or 15 significant digits, and the
  //    estimate give or take two units in the last place.
  if (t0 == 0.0) {
    std::vector<double> candidates = {std::round(estimate),
                                      parse_number(format_significant(estimate, 12)).value_or(0.0),
                                      parse_number(format_significant(estimate, 15)).value_or(0.0)};
    double below = estimate, above = estimate;
    candidates.push_back(estimate);
    for (int k = 0; k < 2; ++k) {
      below = std::nextafter(below, 0.0);
      above = std::nextafter(above, std::numeric_limits<double>::infinity());
      candidates.push_back(below);
      candidates.push_back(above);
    }
    for (double candidate : candidates) {
      if (!(candidate > 0.0)) continue;
      bool exact = true;
      for (std::size_t i = 0; i < n && exact; ++i)
        exact = time[i] == static_cast<double>(i) / candidate;
      if (exact) return candidate;
    }
  }
  // 2. Times printed with few decimals: an integer rate if it explains every time to half a
  //    step of the decimal grid they were printed on.
  const double integer = std::round(estimate);
  const double resolution = time_print_resolution(time);
  if (integer > 0.0 && resolution > 0.0) {
    bool fits = true;
    for (std::size_t i = 0; i < n && fits; ++i)
      fits = std::abs(time[i] - t0 - static_cast<double>(i) / integer) <= 0.5 * resolution + 1e-12;
    if (fits) return integer;
  }
  // 3. Otherwise the estimate, provided the rows are evenly spaced (to a quarter frame).
  for (std::size_t i = 0; i < n; ++i)
    if (std::abs(time[i] - t0 - static_cast<double>(i) / estimate) > 0.25 / estimate)
      throw_at_line(source, i + 2,
                    "time " + format_number(time[i]) + " is off the even spacing of " +
                        format_number(1.0 / estimate) + " s the first and last rows give");
  return estimate;
}

/// A gaitkin-layout table as a trial (see read_csv()).
inline Trial trial_from_csv_table(const Table& table, const std::string& source,
                                  double fallback_rate) {
  Trial trial;
  const std::size_t rows = table.row_count();
  const auto frame_column = table.find("frame");
  const auto time_column = table.find("time");
  std::vector<std::size_t> point_columns;
  for (std::size_t c = 0; c < table.column_count(); ++c)
    if (c != frame_column && c != time_column) point_columns.push_back(c);
  if (point_columns.size() % 3 != 0)
    throw_at_line(source, 1,
                  std::to_string(point_columns.size()) +
                      " point columns is not a multiple of 3 (NAME_X,NAME_Y,NAME_Z per point)");
  for (std::size_t k = 0; k < point_columns.size(); k += 3) {
    const std::string& x = table.names[point_columns[k]];
    const std::string base = ends_with(x, "_X") ? x.substr(0, x.size() - 2) : std::string();
    if (base.empty() || table.names[point_columns[k + 1]] != base + "_Y" ||
        table.names[point_columns[k + 2]] != base + "_Z")
      throw_at_line(source, 1,
                    "expected columns NAME_X,NAME_Y,NAME_Z side by side, got " + x + "," +
                        table.names[point_columns[k + 1]] + "," +
                        table.names[point_columns[k + 2]]);
    trial.labels.push_back(base);
    trial.descriptions.emplace_back();
    trial.kinds.push_back(point_kind_from_name(base, PointKind::Marker));
  }
  trial.first_frame = 0;  // a table without frame numbers counts from 0
  if (frame_column) {
    const auto& frame = table.columns[*frame_column];
    for (std::size_t i = 0; i < rows; ++i) {
      const double f = frame[i];
      if (std::isnan(f) || f != std::floor(f) || std::abs(f) > static_cast<double>(INT_MAX))
        throw_at_line(source, i + 2, "expected an integer frame number");
      if (i == 0) trial.first_frame = static_cast<int>(f);
      if (f != static_cast<double>(trial.first_frame) + static_cast<double>(i))
        throw_at_line(source, i + 2,
                      "frame " + format_number(f) + " does not follow frame " +
                          format_number(frame[i - 1]) + " (frames must be consecutive)");
    }
  }
  trial.rate = time_column ? rate_from_time_column(table.columns[*time_column], source) : 0.0;
  if (trial.rate == 0.0) {
    if (!(fallback_rate > 0.0) || !std::isfinite(fallback_rate))
      throw_at_line(source, 1,
                    time_column ? "cannot infer the rate from fewer than two rows; pass a rate"
                                : "no time column to infer the rate from; pass a rate");
    trial.rate = fallback_rate;
  }
  const std::size_t points = trial.labels.size();
  if (points == 0) trial.frames_without_points = rows;  // frame and time only (analog-only data)
  trial.positions.resize(rows * points * 3);
  for (std::size_t p = 0; p < points; ++p)
    for (std::size_t a = 0; a < 3; ++a) {
      const auto& column = table.columns[point_columns[3 * p + a]];
      for (std::size_t f = 0; f < rows; ++f) trial.positions[3 * (f * points + p) + a] = column[f];
    }
  return trial;
}

/// A column name as a CSV cell, quoted when it holds a comma, a quote or edge blanks.
inline std::string csv_cell(const std::string& name) {
  if (name.find_first_of("\r\n") != std::string::npos)
    throw InvalidArgument("CSV column name: expected no line break, got '" + name + "'");
  const bool quote = name.find_first_of(",\"") != std::string::npos ||
                     (!name.empty() && (name.front() == ' ' || name.back() == ' ' ||
                                        name.front() == '\t' || name.back() == '\t'));
  if (!quote) return name;
  std::string out = "\"";
  for (char c : name) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

}  // namespace detail

/// Writes `table` as CSV: the header row, then one row per table row, NaN as an empty cell and
/// numbers in their shortest round-trip form. A row of only NaN starts with a quoted empty cell
/// (`"",,`), so that it is not a blank line, which this reader, pandas and R skip (the row would
/// be lost). Throws InvalidArgument if the table is invalid.
inline void write_csv(std::ostream& out, const Table& table) {
  table.validate();
  std::string line;
  for (std::size_t c = 0; c < table.column_count(); ++c) {
    if (c) line.push_back(',');
    line += detail::csv_cell(table.names[c]);
  }
  line.push_back('\n');
  out << line;
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    line.clear();
    for (std::size_t c = 0; c < table.column_count(); ++c) {
      if (c) line.push_back(',');
      detail::append_number(line, table.columns[c][r]);
    }
    if (line.find_first_not_of(',') == std::string::npos) line.insert(0, "\"\"");
    line.push_back('\n');
    out << line;
  }
}

/// Writes `table` as CSV to `path` ("-" is stdout), atomically; throws IoError on failure.
inline void write_csv(const std::string& path, const Table& table) {
  table.validate();
  detail::write_output(path, [&](std::ostream& out) { write_csv(out, table); });
}

/// Writes `trial` in gaitkin's CSV layout (frame, time, NAME_X, NAME_Y, NAME_Z per point, the
/// names of output_point_names()); returns the points written under another name than their
/// label without prefix (duplicate or empty labels). Throws InvalidArgument if the trial is
/// invalid.
inline std::vector<PointRename> write_csv(std::ostream& out, const Trial& trial) {
  OutputPointNames names = output_point_names(trial);
  write_csv(out, table_from_trial(trial, names));
  return std::move(names.renames);
}

/// Writes `trial` in gaitkin's CSV layout to `path` ("-" is stdout), atomically; returns the
/// renamed points as write_csv(std::ostream&, const Trial&) does.
inline std::vector<PointRename> write_csv(const std::string& path, const Trial& trial) {
  OutputPointNames names = output_point_names(trial);
  write_csv(path, table_from_trial(trial, names));
  return std::move(names.renames);
}

/// Reads a CSV table from a stream; `source` names it in errors. A Vicon Nexus export is read
/// as a trial and returned in gaitkin's layout (table_from_trial()).
inline Table read_csv_table(std::istream& in, const std::string& source) {
  const std::string text = detail::read_stream_text(in, source);
  if (is_vicon_csv(text)) return table_from_trial(detail::parse_vicon_csv(text, source));
  return detail::parse_csv_table(text, source);
}

/// Reads a CSV table ("-" is stdin). Throws IoError if the file cannot be read, FormatError
/// naming the file and line if it is malformed (ragged rows, a non-numeric cell, ...).
inline Table read_csv_table(const std::string& path) {
  const std::string text = detail::read_text(path);
  const std::string source = path == "-" ? "<stdin>" : path;
  if (is_vicon_csv(text)) return table_from_trial(detail::parse_vicon_csv(text, source));
  return detail::parse_csv_table(text, source);
}

/// Reads a trial from CSV text; `source` names it in errors. See read_csv(path).
inline Trial read_csv_text(std::string_view text, const std::string& source,
                           double fallback_rate = 0.0) {
  if (is_vicon_csv(text)) return detail::parse_vicon_csv(text, source);
  return detail::trial_from_csv_table(detail::parse_csv_table(text, source), source, fallback_rate);
}

/// Reads a trial from a CSV file ("-" is stdin): a Vicon Nexus export (recognised by its
/// first lines, see io/vicon_csv.hpp) or gaitkin's layout. In gaitkin's layout:
/// - `frame` (optional) gives Trial::first_frame and must count up by one; without it the
///   first frame is 0;
/// - `time` gives the rate: when the times are exactly i / r (what gaitkin writes), that r
///   (tried: the estimate below rounded to an integer, to 12 or 15 digits, or give or take two
///   ulps); else an integer r that explains every time to half a step of the decimal grid the
///   times were printed on (0.0083 at 120 Hz); else (rows - 1) / (last - first time), the rows
///   being evenly spaced to a quarter frame. With no time column or fewer than two rows,
///   `fallback_rate` is used (FormatError when it is not positive);
/// - the other columns come in triples NAME_X,NAME_Y,NAME_Z, each a point NAME whose kind is
///   guessed from the name (Angle for *Angles, ..., else Marker).
inline Trial read_csv(const std::string& path, double fallback_rate = 0.0) {
  const std::string text = detail::read_text(path);
  return read_csv_text(text, path == "-" ? "<stdin>" : path, fallback_rate);
}

/// Reads a trial from a CSV stream; `source` names it in errors. See read_csv(path).
inline Trial read_csv(std::istream& in, const std::string& source, double fallback_rate = 0.0) {
  const std::string text = detail::read_stream_text(in, source);
  return read_csv_text(text, source, fallback_rate);
}

}  // namespace gaitkin::io
