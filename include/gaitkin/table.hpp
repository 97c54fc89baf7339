/// @file table.hpp
/// A table of named columns of doubles (NaN where a cell is empty): what gaitkin's commands
/// write when their output is not a trial (joint angles `LHipAngles_X,...`, agreement
/// statistics), and the form a trial takes in gaitkin's CSV layout
/// (`frame,time,LASI_X,LASI_Y,LASI_Z,...`). io/csv.hpp and io/mot.hpp read and write it;
/// output_point_names() names the points of CSV, MOT and TRC files (duplicate and empty labels).
#pragma once

#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <set>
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

/// Why output_point_names() writes a point under a name other than its label without the
/// subject prefix.
enum class PointRenameReason {
  SubjectPrefixKept,  ///< another written point has the same name without its prefix
  RepeatedLabel,      ///< the 2nd, 3rd ... written point with this label: NAME_2, NAME_3 ...
  EmptyLabel,         ///< an empty or blank label (or a prefix only): POINT<n>
};

/// A point that output_point_names() writes under another name than its label without prefix.
struct PointRename {
  std::size_t point = 0;  ///< index in Trial::labels (0-based; message() counts from 1)
  std::string label;      ///< the label as the trial holds it
  std::string name;       ///< the name written (columns name_X, name_Y, name_Z)
  PointRenameReason reason = PointRenameReason::RepeatedLabel;
  /// RepeatedLabel: the written points with this label; SubjectPrefixKept: the written labels
  /// with this name once their prefixes are dropped; EmptyLabel: 0.
  std::size_t count = 0;
  /// RepeatedLabel, EmptyLabel: the name the rule gives first (RANK_2, POINT5) when another
  /// point had it already, so a later suffix was taken; empty otherwise.
  std::string taken;

  /// One line for the user: "point 12 'RANK' written as 'RANK_2' (the label occurs twice)".
  std::string message() const {
    std::string why;
    switch (reason) {
      case PointRenameReason::SubjectPrefixKept:
        why = std::to_string(count) + " labels are '" + Trial::strip_subject_prefix(label) +
              "' without their subject prefix";
        break;
      case PointRenameReason::RepeatedLabel:
        why = "the label occurs " +
              (count == 2 ? std::string("twice") : std::to_string(count) + " times");
        break;
      case PointRenameReason::EmptyLabel:
        why = "empty label";
        break;
    }
    if (!taken.empty()) why += "; '" + taken + "' is taken";
    return detail::printable("point " + std::to_string(point + 1) + " '" + label +
                             "' written as '" + name + "' (" + why + ")");
  }
};

/// The names a trial's points are written under in gaitkin's column layout and in TRC
/// (output_point_names()).
struct OutputPointNames {
  std::vector<std::size_t> points;   ///< the points written, indices in Trial::labels, file order
  std::vector<std::string> names;    ///< one per entry of `points`, all different
  std::vector<PointRename> renames;  ///< the points not written as their bare name, file order
};

namespace detail {

/// Whether `p` is one of the points `which` takes.
inline bool point_is_taken(const Trial& trial, std::size_t p, PointFilter which) {
  if (which == PointFilter::Markers) return trial.kinds[p] == PointKind::Marker;
  if (which == PointFilter::Angles) return trial.kinds[p] == PointKind::Angle;
  return true;
}

}  // namespace detail

/// The output names of the points `which` takes (CSV, MOT and TRC columns), unique, decided
/// among the points written only, in four steps:
/// 1. a point is written under its label without subject prefix ("Test:LASI" -> LASI);
/// 2. when written points of different labels share that name ("PersonA:PELV",
///    "PersonB:PELV", or "PELV" and "A:PELV"), each of them is written under its full label;
/// 3. the 2nd, 3rd ... written point with the same label (file order) gets `_2`, `_3` ...
///    after the name steps 1-2 give (RANK, RANK_2), the first keeps it;
/// 4. a label that is empty or blank after its prefix is written as `POINT<n>`, n its 1-based
///    index in Trial::labels.
/// The names of steps 1-2 (the first point of each name) are reserved first; the generated
/// ones (steps 3-4) are then given in file order, skipping a name already taken: a repeat
/// takes the next free suffix, never below the previous repeat's + 1 (with a real RANK_2 the
/// second RANK is RANK_3, the third RANK_4), and a taken POINT<n> becomes POINT<n>_2, _3 ...
/// Every point not written as its bare name is listed in `renames`. Names compare exactly
/// (case-sensitive, as Table::find). Throws InvalidArgument if the trial is invalid.
inline OutputPointNames output_point_names(const Trial& trial,
                                           PointFilter which = PointFilter::All) {
  trial.validate();
  OutputPointNames out;
  for (std::size_t p = 0; p < trial.point_count(); ++p)
    if (detail::point_is_taken(trial, p, which)) out.points.push_back(p);
  const std::size_t n = out.points.size();
  const auto is_blank = [](const std::string& s) {
    return s.find_first_not_of(" \t") == std::string::npos;
  };
  // Step 1-2: the base name of each point ("" for an empty label); the distinct labels per
  // bare name, and the written points per label.
  std::vector<std::string> bare(n), base(n);
  std::map<std::string, std::set<std::string>> labels_of_bare;
  std::map<std::string, std::size_t> count_of_label;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& label = trial.labels[out.points[i]];
    bare[i] = Trial::strip_subject_prefix(label);
    if (is_blank(bare[i])) continue;
    labels_of_bare[bare[i]].insert(label);
    ++count_of_label[label];
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!is_blank(bare[i]))
      base[i] = labels_of_bare[bare[i]].size() > 1 ? trial.labels[out.points[i]] : bare[i];
  // The first point of each base name keeps it: reserved before any name is generated.
  out.names.resize(n);
  std::set<std::string> taken;
  std::vector<bool> generated(n, true);
  for (std::size_t i = 0; i < n; ++i)
    if (!base[i].empty() && taken.insert(base[i]).second) {
      out.names[i] = base[i];
      generated[i] = false;
    }
  // Steps 3-4 in file order.
  std::map<std::string, std::size_t> next_suffix, occurrence;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t p = out.points[i];
    PointRename r;
    r.point = p;
    r.label = trial.labels[p];
    if (!generated[i]) {
      if (base[i] == bare[i]) continue;
      r.reason = PointRenameReason::SubjectPrefixKept;
      r.count = labels_of_bare[bare[i]].size();
    } else if (base[i].empty()) {
      r.reason = PointRenameReason::EmptyLabel;
      const std::string first = "POINT" + std::to_string(p + 1);
      out.names[i] = first;
      for (std::size_t k = 2; taken.count(out.names[i]); ++k)
        out.names[i] = first + "_" + std::to_string(k);
      if (out.names[i] != first) r.taken = first;
    } else {
      r.reason = PointRenameReason::RepeatedLabel;
      r.count = count_of_label[r.label];
      const std::size_t k = (occurrence[base[i]] += 1) + 1;  // 2 for the second point
      std::size_t& next = next_suffix[base[i]];
      std::size_t suffix = next < k ? k : next;
      while (taken.count(base[i] + "_" + std::to_string(suffix))) ++suffix;
      next = suffix + 1;
      out.names[i] = base[i] + "_" + std::to_string(suffix);
      if (suffix != k) r.taken = base[i] + "_" + std::to_string(k);
    }
    taken.insert(out.names[i]);
    r.name = out.names[i];
    out.renames.push_back(std::move(r));
  }
  return out;
}

/// A trial in gaitkin's column layout with the point names `names` (output_point_names() of
/// this trial): the leading columns chosen by `leading`, then three columns `NAME_X,NAME_Y,
/// NAME_Z` per point of `names`. Throws InvalidArgument if the trial is invalid, or `names`
/// does not fit it (sizes, point indices, a name repeated).
inline Table table_from_trial(const Trial& trial, const OutputPointNames& names,
                              FrameColumns leading = FrameColumns::FrameAndTime) {
  trial.validate();
  detail::check_size("table_from_trial names", names.points.size(), names.names.size());
  const std::size_t frames = trial.frame_count();
  Table table;
  if (leading == FrameColumns::FrameAndTime) table = frame_time_table(trial, frames);
  if (leading == FrameColumns::TimeOnly) {
    std::vector<double> time(frames);
    for (std::size_t i = 0; i < frames; ++i) time[i] = trial.time_since_first_frame(i);
    table.add_column("time", std::move(time));
  }
  static const char* const kAxes[3] = {"_X", "_Y", "_Z"};
  for (std::size_t i = 0; i < names.points.size(); ++i) {
    const std::size_t p = names.points[i];
    if (p >= trial.point_count())
      detail::throw_expected("table_from_trial point index",
                             "below " + std::to_string(trial.point_count()), p);
    for (int a = 0; a < 3; ++a) {
      std::vector<double> values(frames);
      for (std::size_t f = 0; f < frames; ++f) values[f] = trial.point(f, p)[a];
      table.add_column(names.names[i] + kAxes[a], std::move(values));
    }
  }
  return table;
}

/// A trial in gaitkin's column layout: the leading columns chosen by `leading`, then three
/// columns `NAME_X,NAME_Y,NAME_Z` per point chosen by `which`, NAME being the label without its
/// subject prefix ("Test:LASI" -> LASI_X), or the name output_point_names() gives a duplicate
/// or empty label (PersonA:PELV_X, RANK_2_X, POINT5_X). Throws InvalidArgument if the trial is
/// invalid.
inline Table table_from_trial(const Trial& trial, PointFilter which = PointFilter::All,
                              FrameColumns leading = FrameColumns::FrameAndTime) {
  return table_from_trial(trial, output_point_names(trial, which), leading);
}

}  // namespace gaitkin
