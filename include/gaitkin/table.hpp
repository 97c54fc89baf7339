/// @file table.hpp
/// A table of named columns of doubles (NaN where a cell is empty): what gaitkin's commands
/// write when their output is not a trial (joint angles `LHipAngles_X,...`, agreement
/// statistics), and the form a trial takes in gaitkin's CSV layout
/// (`frame,time,LASI_X,LASI_Y,LASI_Z,...`). io/csv.hpp and io/mot.hpp read and write it.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin {

/// Named columns of equal length; NaN marks a missing value.
struct Table {
  std::vector<std::string> names;            ///< one per column, unique
  std::vector<std::vector<double>> columns;  ///< columns[c][row]

  /// Number of columns.
  std::size_t column_count() const noexcept { return names.size(); }
  /// Number of rows (0 for a table without columns).
  std::size_t row_count() const noexcept { return columns.empty() ? 0 : columns.front().size(); }

  /// Index of the column called `name` (exact match), or nullopt.
  std::optional<std::size_t> find(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return i;
    return std::nullopt;
  }
  /// Like find(), but throws InvalidArgument naming the column when it is absent.
  std::size_t index_of(const std::string& name) const {
    if (auto i = find(name)) return *i;
    throw InvalidArgument("table has no column called '" + name + "'");
  }
  /// The column called `name`; throws InvalidArgument when it is absent.
  const std::vector<double>& column(const std::string& name) const {
    return columns[index_of(name)];
  }
  /// The column called `name`, writable; throws InvalidArgument when it is absent.
  std::vector<double>& column(const std::string& name) { return columns[index_of(name)]; }

  /// Appends a column; returns its index. Throws InvalidArgument if the name is empty or
  /// taken, or if the length differs from the other columns'.
  std::size_t add_column(const std::string& name, std::vector<double> values) {
    if (name.empty()) throw InvalidArgument("Table::add_column: expected a column name, got ''");
    if (find(name)) throw InvalidArgument("Table::add_column: a column '" + name + "' exists");
    if (!columns.empty()) detail::check_size("Table::add_column rows", row_count(), values.size());
    names.push_back(name);
    columns.push_back(std::move(values));
    return names.size() - 1;
  }

  /// Checks the invariants (one column per name, equal lengths, unique non-empty names);
  /// throws InvalidArgument otherwise.
  void validate() const {
    detail::check_size("Table columns", names.size(), columns.size());
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (names[c].empty()) detail::throw_expected("Table column name", "a non-empty name", "''");
      for (std::size_t d = 0; d < c; ++d)
        if (names[d] == names[c])
          throw InvalidArgument("Table: two columns called '" + names[c] + "'");
      detail::check_size("Table column '" + names[c] + "' rows", row_count(), columns[c].size());
    }
  }
};

/// A table of the two leading columns of gaitkin's layout for `frames` frames of `trial`:
/// `frame` (Trial::first_frame + index) and `time` (index / rate, seconds).
inline Table frame_time_table(const Trial& trial, std::size_t frames) {
  std::vector<double> frame(frames), time(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    frame[f] = trial.frame_number(f);
    time[f] = trial.time_since_first_frame(f);
  }
  Table t;
  t.add_column("frame", std::move(frame));
  t.add_column("time", std::move(time));
  return t;
}

/// Which points table_from_trial() takes.
enum class PointFilter {
  All,      ///< every point
  Markers,  ///< points of kind PointKind::Marker
  Angles,   ///< points of kind PointKind::Angle
};

/// Which leading columns table_from_trial() writes.
enum class FrameColumns {
  FrameAndTime,  ///< `frame` (Trial::first_frame + index) then `time` (index / rate, seconds)
  TimeOnly,      ///< `time` only (OpenSim .mot)
  None,          ///< points only
};

/// A trial in gaitkin's column layout: the leading columns chosen by `leading`, then three
/// columns `NAME_X,NAME_Y,NAME_Z` per point chosen by `which`, NAME being the label without its
/// subject prefix ("Test:LASI" -> LASI_X). Throws InvalidArgument if the trial is invalid or
/// two labels are the same without their prefixes.
inline Table table_from_trial(const Trial& trial, PointFilter which = PointFilter::All,
                              FrameColumns leading = FrameColumns::FrameAndTime) {
  trial.validate();
  const std::size_t frames = trial.frame_count();
  Table table;
  if (leading == FrameColumns::FrameAndTime) table = frame_time_table(trial, frames);
  if (leading == FrameColumns::TimeOnly) {
    std::vector<double> time(frames);
    for (std::size_t i = 0; i < frames; ++i) time[i] = trial.time_since_first_frame(i);
    table.add_column("time", std::move(time));
  }
  static const char* const kAxes[3] = {"_X", "_Y", "_Z"};
  for (std::size_t p = 0; p < trial.point_count(); ++p) {
    if (which == PointFilter::Markers && trial.kinds[p] != PointKind::Marker) continue;
    if (which == PointFilter::Angles && trial.kinds[p] != PointKind::Angle) continue;
    const std::string name = Trial::strip_subject_prefix(trial.labels[p]);
    for (int a = 0; a < 3; ++a) {
      if (table.find(name + kAxes[a]))
        throw InvalidArgument("table_from_trial: two points are called '" + name +
                              "' once their subject prefixes are dropped");
      std::vector<double> values(frames);
      for (std::size_t f = 0; f < frames; ++f) values[f] = trial.point(f, p)[a];
      table.add_column(name + kAxes[a], std::move(values));
    }
  }
  return table;
}

}  // namespace gaitkin
