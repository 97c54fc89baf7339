/// @file stats/agreement.hpp
/// Column-by-column agreement of two systems' tables (a reference and a test, e.g. Vicon's
/// angles and a Kinect's): pairing of columns by their normalised name, alignment of two
/// recordings with different rates and start times on common time points, and the statistics
/// of stats.hpp per column with the average row the thesis's tables end with.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/signal/spline.hpp"
#include "gaitkin/stats/measures.hpp"
#include "gaitkin/table.hpp"

namespace gaitkin {

/// How compare_tables() pairs and aligns the two tables.
struct AgreementOptions {
  /// Columns to compare (normalised names such as LHipAngles_X); empty: every column the two
  /// tables share, apart from `frame` and `time`.
  std::vector<std::string> columns;
  /// 0: pair rows one to one (the tables must have as many rows). N >= 2: resample both with
  /// cubic splines onto N evenly spaced times over their common time range.
  std::size_t resample = 0;
  /// Seconds added to the test table's times before aligning (only with resample).
  double offset_s = 0.0;
  /// Confidence level of the intervals.
  double confidence = 0.95;
};

/// The statistics of one column, with the two series as they were paired (after resampling).
struct AgreementRow {
  std::string column;
  stats::Agreement stats;
  std::vector<double> time;       ///< the pairs' times (s): the common times when resampled,
                                  ///< else the reference's `time` column (empty without one)
  std::vector<double> reference;  ///< the reference's values, one per pair (NaN kept)
  std::vector<double> test;       ///< the test's values, one per pair (NaN kept)
};

/// A column name without a subject prefix: "Test:LHipAngles_X" -> "LHipAngles_X".
inline std::string normalised_column_name(const std::string& name) {
  const auto colon = name.rfind(':');
  return colon == std::string::npos ? name : name.substr(colon + 1);
}

namespace detail {
inline std::optional<std::size_t> find_normalised(const Table& t, const std::string& name) {
  for (std::size_t i = 0; i < t.names.size(); ++i)
    if (normalised_column_name(t.names[i]) == name) return i;
  return std::nullopt;
}
inline const std::vector<double>& time_column(const Table& t, const char* which) {
  const auto i = find_normalised(t, "time");
  if (!i)
    throw InvalidArgument(std::string(which) +
                          " has no 'time' column: resampling needs each sample's time");
  return t.columns[*i];
}
}  // namespace detail

/// The times of `n` evenly spaced points over the range both recordings cover, the test's
/// times shifted by `offset_s`. Throws InvalidArgument when the ranges do not overlap.
inline std::vector<double> common_times(const std::vector<double>& t_ref,
                                        const std::vector<double>& t_test, std::size_t n,
                                        double offset_s = 0.0) {
  auto finite_range = [](const std::vector<double>& t) {
    double lo = INFINITY, hi = -INFINITY;
    for (double v : t)
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    return std::pair<double, double>(lo, hi);
  };
  const auto [r0, r1] = finite_range(t_ref);
  const auto [s0, s1] = finite_range(t_test);
  const double lo = std::max(r0, s0 + offset_s), hi = std::min(r1, s1 + offset_s);
  if (!(hi > lo))
    detail::throw_expected("time ranges of the two recordings", "an overlap",
                           detail::concat("reference ", r0, "..", r1, " s, test ", s0 + offset_s,
                                          "..", s1 + offset_s, " s after the offset"));
  return linspace(lo, hi, n);
}

/// Agreement statistics for every paired column of `reference` and `test`. Columns are paired
/// by their normalised names; a requested column missing from either table is an
/// InvalidArgument naming it, as are tables of different lengths without resampling and an
/// offset without resampling.
inline std::vector<AgreementRow> compare_tables(const Table& reference, const Table& test,
                                                const AgreementOptions& options = {}) {
  std::vector<std::string> columns = options.columns;
  if (columns.empty()) {
    for (const std::string& n : reference.names) {
      const std::string c = normalised_column_name(n);
      if (c == "frame" || c == "time") continue;
      if (detail::find_normalised(test, c)) columns.push_back(c);
    }
    if (columns.empty())
      throw InvalidArgument("the reference and test tables share no column to compare");
  }
  if (options.resample == 1) detail::throw_expected("resample points", "0 (off) or at least 2", 1);
  if (options.resample == 0 && options.offset_s != 0.0)
    throw InvalidArgument("an offset needs resampling: give both --offset and --resample N");
  if (options.resample == 0 && reference.row_count() != test.row_count())
    throw InvalidArgument(detail::concat(
        "the reference has ", reference.row_count(), " rows and the test ", test.row_count(),
        ": pairing frame by frame needs equal lengths (resample them onto common times)"));

  std::vector<double> times;
  if (options.resample >= 2)
    times = common_times(detail::time_column(reference, "the reference"),
                         detail::time_column(test, "the test"), options.resample, options.offset_s);
  std::vector<double> test_times;
  if (!times.empty()) {
    test_times = detail::time_column(test, "the test");
    for (double& t : test_times) t += options.offset_s;
  }

  std::vector<AgreementRow> rows;
  for (const std::string& c : columns) {
    const auto ri = detail::find_normalised(reference, c);
    const auto ti = detail::find_normalised(test, c);
    if (!ri) throw InvalidArgument("the reference has no column '" + c + "'");
    if (!ti) throw InvalidArgument("the test has no column '" + c + "'");
    std::vector<double> x = reference.columns[*ri], y = test.columns[*ti];
    if (!times.empty()) {
      x = resample(detail::time_column(reference, "the reference"), x, times);
      y = resample(test_times, y, times);
    }
    const Eigen::Map<const Eigen::VectorXd> xm(x.data(), static_cast<Eigen::Index>(x.size()));
    const Eigen::Map<const Eigen::VectorXd> ym(y.data(), static_cast<Eigen::Index>(y.size()));
    AgreementRow row{c, stats::agreement(xm, ym, options.confidence), {}, x, y};
    if (!times.empty())
      row.time = times;
    else if (const auto tc = detail::find_normalised(reference, "time"))
      row.time = reference.columns[*tc];
    rows.push_back(std::move(row));
  }
  return rows;
}

/// The thesis's closing row: the mean of each statistic over the rows where it is defined.
inline AgreementRow average_row(const std::vector<AgreementRow>& rows) {
  AgreementRow avg;
  avg.column = "average";
  auto mean_of = [&](auto get) {
    std::vector<double> v;
    for (const AgreementRow& r : rows) v.push_back(get(r.stats));
    return stats::mean_sd(v).mean;
  };
  using A = stats::Agreement;
  const double n = mean_of([](const A& a) { return static_cast<double>(a.n); });
  avg.stats.n = std::isfinite(n) ? static_cast<std::size_t>(std::lround(n)) : 0;
  auto mean_estimate = [&](stats::Estimate A::*member) {
    return stats::Estimate{mean_of([&](const A& a) { return (a.*member).value; }),
                           mean_of([&](const A& a) { return (a.*member).lo; }),
                           mean_of([&](const A& a) { return (a.*member).hi; })};
  };
  avg.stats.pearson = mean_estimate(&A::pearson);
  avg.stats.ccc = mean_estimate(&A::ccc);
  avg.stats.icc_agreement = mean_estimate(&A::icc_agreement);
  avg.stats.icc_consistency = mean_estimate(&A::icc_consistency);
  avg.stats.rmse = mean_of([](const A& a) { return a.rmse; });
  avg.stats.bland_altman.bias = mean_of([](const A& a) { return a.bland_altman.bias; });
  avg.stats.bland_altman.sd = mean_of([](const A& a) { return a.bland_altman.sd; });
  avg.stats.bland_altman.loa_lo = mean_of([](const A& a) { return a.bland_altman.loa_lo; });
  avg.stats.bland_altman.loa_hi = mean_of([](const A& a) { return a.bland_altman.loa_hi; });
  return avg;
}

}  // namespace gaitkin
