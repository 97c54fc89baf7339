/// @file stats/measures.hpp
/// Agreement statistics between a reference and a test system, as the thesis's accuracy
/// analysis uses them: Pearson r, Lin's concordance correlation coefficient, ICC(A,1) and
/// ICC(C,1) (McGraw and Wong 1996), RMSE and Bland-Altman limits, with 95 % (or any)
/// confidence intervals.
///
/// Missing data: every function takes paired series and drops each pair with a NaN in either
/// member first; `n` counts the pairs left. Series of different lengths are an
/// InvalidArgument. Where a statistic is undefined (fewer pairs than it needs, a constant
/// series) it is NaN, never a number that looks valid; the limits of each case are in
/// docs/stats.md.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/stats/detail/distributions.hpp"

namespace gaitkin::stats {

/// A point estimate with its confidence interval.
struct Estimate {
  double value = std::numeric_limits<double>::quiet_NaN();
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
};

/// Mean squares of the two-way ANOVA (subjects x raters) behind the ICCs.
struct TwoWayAnova {
  std::size_t n = 0;  ///< subjects (rows): here, the paired samples
  std::size_t k = 0;  ///< raters (columns): here, the two systems
  double msr = std::numeric_limits<double>::quiet_NaN();  ///< between rows
  double msc = std::numeric_limits<double>::quiet_NaN();  ///< between columns
  double mse = std::numeric_limits<double>::quiet_NaN();  ///< residual
};

/// Bland-Altman: bias = mean(test - reference), limits bias +/- z SD (SD with n - 1).
struct BlandAltman {
  std::size_t n = 0;
  double bias = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();
  double loa_lo = std::numeric_limits<double>::quiet_NaN();
  double loa_hi = std::numeric_limits<double>::quiet_NaN();
};

/// Everything `gaitkin agree` reports for one pair of series.
struct Agreement {
  std::size_t n = 0;
  Estimate pearson, ccc, icc_agreement, icc_consistency;
  TwoWayAnova anova;
  double rmse = std::numeric_limits<double>::quiet_NaN();
  BlandAltman bland_altman;
};

namespace detail {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The pairs of (reference, test) where both are finite.
inline void complete_pairs(const Eigen::Ref<const Eigen::VectorXd>& ref,
                           const Eigen::Ref<const Eigen::VectorXd>& test, Eigen::VectorXd& x,
                           Eigen::VectorXd& y) {
  if (ref.size() != test.size())
    gaitkin::detail::throw_expected("paired series length", ref.size(), test.size());
  std::size_t n = 0;
  for (Eigen::Index i = 0; i < ref.size(); ++i)
    n += std::isfinite(ref[i]) && std::isfinite(test[i]);
  x.resize(static_cast<Eigen::Index>(n));
  y.resize(static_cast<Eigen::Index>(n));
  Eigen::Index j = 0;
  for (Eigen::Index i = 0; i < ref.size(); ++i)
    if (std::isfinite(ref[i]) && std::isfinite(test[i])) {
      x[j] = ref[i];
      y[j] = test[i];
      ++j;
    }
}

/// Two-sided normal quantile for a confidence level (0.95 -> 1.959963984540054).
inline double z_for(double confidence) {
  if (!(confidence > 0 && confidence < 1))
    gaitkin::detail::throw_expected("confidence level", "a value in (0, 1)", confidence);
  return gaitkin::detail::normal_quantile(0.5 + confidence / 2);
}

/// The mean of `v`, summed in order (NaN when empty). The statistics
/// here are written as loops, not Eigen reductions: the same formulas (rounded in a different
/// order than Eigen's vectorised sums), and a translation unit
/// that includes this header does not instantiate Eigen's dynamic-size reduction kernels
/// (docs/performance.md, "Header compile cost").
inline double mean(const Eigen::Ref<const Eigen::VectorXd>& v) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) sum += v[i];
  return sum / static_cast<double>(v.size());
}

/// Sums of the complete pairs: count, means, and sums of squared and cross deviations.
struct PairedSums {
  Eigen::Index n = 0;
  double mean_x = kNaN, mean_y = kNaN, sxx = kNaN, syy = kNaN, sxy = kNaN;
};
inline PairedSums paired_sums(const Eigen::Ref<const Eigen::VectorXd>& reference,
                              const Eigen::Ref<const Eigen::VectorXd>& test) {
  Eigen::VectorXd x, y;
  complete_pairs(reference, test, x, y);
  PairedSums s;
  s.n = x.size();
  if (s.n == 0) return s;
  s.mean_x = mean(x);
  s.mean_y = mean(y);
  s.sxx = s.syy = s.sxy = 0.0;
  for (Eigen::Index i = 0; i < s.n; ++i) {
    const double dx = x[i] - s.mean_x, dy = y[i] - s.mean_y;
    s.sxx += dx * dx;
    s.syy += dy * dy;
    s.sxy += dx * dy;
  }
  return s;
}

/// (F - 1) / (F + k - 1), written so that F = +inf gives 1.
inline double icc_from_f(double F, double k) { return 1.0 - k / (F + k - 1.0); }
}  // namespace detail

/// Pearson's r with the Fisher z interval tanh(atanh r +/- z / sqrt(n - 3)). NaN for n < 3 or
/// a constant series; interval NaN for n < 4.
inline Estimate pearson(const Eigen::Ref<const Eigen::VectorXd>& reference,
                        const Eigen::Ref<const Eigen::VectorXd>& test, double confidence = 0.95) {
  const detail::PairedSums m = detail::paired_sums(reference, test);
  const double z = detail::z_for(confidence);
  Estimate e;
  const Eigen::Index n = m.n;
  if (n < 3) return e;
  if (!(m.sxx > 0 && m.syy > 0)) return e;
  e.value = std::max(-1.0, std::min(1.0, m.sxy / std::sqrt(m.sxx * m.syy)));
  if (n >= 4) {
    const double zr = std::atanh(e.value), se = 1.0 / std::sqrt(static_cast<double>(n - 3));
    e.lo = std::tanh(zr - z * se);
    e.hi = std::tanh(zr + z * se);
  }
  return e;
}

/// Lin's (1989) concordance correlation coefficient, moments with n (as Lin defines them),
/// with its z-transform interval (Lin 1989, Eq. 9; epiR's "z-transform" interval). NaN for
/// n < 3 or when both series are constant; interval NaN when r is 0 or +/-1 makes the
/// standard error undefined (|CCC| = 1 gives the degenerate interval [CCC, CCC]).
inline Estimate ccc(const Eigen::Ref<const Eigen::VectorXd>& reference,
                    const Eigen::Ref<const Eigen::VectorXd>& test, double confidence = 0.95) {
  const detail::PairedSums m = detail::paired_sums(reference, test);
  const double z = detail::z_for(confidence);
  Estimate e;
  const Eigen::Index n = m.n;
  if (n < 3) return e;
  const double nn = static_cast<double>(n);
  const double mx = m.mean_x, my = m.mean_y;
  const double sx2 = m.sxx / nn, sy2 = m.syy / nn, sxy = m.sxy / nn;
  const double denom = sx2 + sy2 + (mx - my) * (mx - my);
  if (!(denom > 0)) return e;
  const double p = 2 * sxy / denom;
  e.value = p;
  if (std::abs(p) >= 1.0) {
    e.lo = e.hi = p;
    return e;
  }
  if (!(sx2 > 0 && sy2 > 0)) return e;
  const double r = sxy / std::sqrt(sx2 * sy2);
  if (r == 0.0) return e;
  const double u = (my - mx) / std::pow(sx2 * sy2, 0.25);
  const double var_p =
      ((1 - r * r) * p * p * (1 - p * p) / (r * r) + 2 * p * p * p * (1 - p) * u * u / r -
       p * p * p * p * u * u * u * u / (2 * r * r)) /
      (nn - 2);
  if (!(var_p >= 0)) return e;
  const double zt = std::atanh(p), se = std::sqrt(var_p) / (1 - p * p);
  e.lo = std::tanh(zt - z * se);
  e.hi = std::tanh(zt + z * se);
  return e;
}

/// Mean squares of the two-way ANOVA of an n x k table (rows: subjects or samples, columns:
/// raters or systems). NaN members when n < 2 or k < 2.
inline TwoWayAnova two_way_anova(const Eigen::Ref<const Eigen::MatrixXd>& table) {
  TwoWayAnova a;
  a.n = static_cast<std::size_t>(table.rows());
  a.k = static_cast<std::size_t>(table.cols());
  if (a.n < 2 || a.k < 2) return a;
  const Eigen::Index rows = table.rows(), cols = table.cols();
  double sum = 0.0;
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) {
      if (!std::isfinite(table(i, j))) return a;
      sum += table(i, j);
    }
  const double n = static_cast<double>(a.n), k = static_cast<double>(a.k);
  const double grand = sum / (n * k);
  double ss_rows = 0.0, ss_cols = 0.0, ss_total = 0.0;
  for (Eigen::Index i = 0; i < rows; ++i) {
    double row = 0.0;
    for (Eigen::Index j = 0; j < cols; ++j) row += table(i, j);
    ss_rows += (row / k - grand) * (row / k - grand);
  }
  for (Eigen::Index j = 0; j < cols; ++j) {
    double col = 0.0;
    for (Eigen::Index i = 0; i < rows; ++i) {
      col += table(i, j);
      ss_total += (table(i, j) - grand) * (table(i, j) - grand);
    }
    ss_cols += (col / n - grand) * (col / n - grand);
  }
  ss_rows *= k;
  ss_cols *= n;
  const double ss_err = std::max(0.0, ss_total - ss_rows - ss_cols);
  a.msr = ss_rows / (n - 1);
  a.msc = ss_cols / (k - 1);
  a.mse = ss_err / ((n - 1) * (k - 1));
  return a;
}

/// ICC(C,1), consistency, single measurement, two-way model (McGraw and Wong 1996, case 3;
/// Shrout and Fleiss's ICC(3,1)): (MSR - MSE) / (MSR + (k - 1) MSE), with the F interval
/// (McGraw and Wong 1996, Table 7). NaN when MSR + (k-1) MSE is 0 (all values equal).
inline Estimate icc_consistency(const TwoWayAnova& a, double confidence = 0.95) {
  Estimate e;
  const double n = static_cast<double>(a.n), k = static_cast<double>(a.k);
  if (a.n < 2 || a.k < 2 || !(a.msr + (k - 1) * a.mse > 0)) return e;
  const double alpha = 1 - confidence;
  if (!(alpha > 0 && alpha < 1))
    gaitkin::detail::throw_expected("confidence level", "a value in (0, 1)", confidence);
  e.value = (a.msr - a.mse) / (a.msr + (k - 1) * a.mse);
  const double F = a.msr / a.mse;  // +inf when MSE = 0: the interval degenerates to [1, 1]
  const double df1 = n - 1, df2 = (n - 1) * (k - 1);
  const double FL = F / gaitkin::detail::f_quantile(1 - alpha / 2, df1, df2);
  const double FU = F * gaitkin::detail::f_quantile(1 - alpha / 2, df2, df1);
  e.lo = detail::icc_from_f(FL, k);
  e.hi = detail::icc_from_f(FU, k);
  return e;
}

/// ICC(A,1), absolute agreement, single measurement, two-way model (McGraw and Wong 1996,
/// case 3A; the thesis's "ICC3"): (MSR - MSE) / (MSR + (k-1) MSE + k (MSC - MSE) / n), with
/// McGraw and Wong's interval on Satterthwaite's degrees of freedom (their Table 7, as R's
/// psych::ICC computes it).
inline Estimate icc_agreement(const TwoWayAnova& a, double confidence = 0.95) {
  Estimate e;
  const double n = static_cast<double>(a.n), k = static_cast<double>(a.k);
  const double denom = a.msr + (k - 1) * a.mse + k * (a.msc - a.mse) / n;
  if (a.n < 2 || a.k < 2 || !(denom > 0)) return e;
  const double alpha = 1 - confidence;
  if (!(alpha > 0 && alpha < 1))
    gaitkin::detail::throw_expected("confidence level", "a value in (0, 1)", confidence);
  const double rho = (a.msr - a.mse) / denom;
  e.value = rho;
  if (rho >= 1.0) {  // MSE = MSC = 0: identical series
    e.lo = e.hi = 1.0;
    return e;
  }
  const double ca = k * rho / (n * (1 - rho));
  const double cb = 1 + k * rho * (n - 1) / (n * (1 - rho));
  const double v =
      (ca * a.msc + cb * a.mse) * (ca * a.msc + cb * a.mse) /
      ((ca * a.msc) * (ca * a.msc) / (k - 1) + (cb * a.mse) * (cb * a.mse) / ((n - 1) * (k - 1)));
  const double Fs = gaitkin::detail::f_quantile(1 - alpha / 2, n - 1, v);
  const double Fss = gaitkin::detail::f_quantile(1 - alpha / 2, v, n - 1);
  const double common = k * a.msc + (k * n - k - n) * a.mse;
  e.lo = n * (a.msr - Fs * a.mse) / (Fs * common + n * a.msr);
  e.hi = n * (Fss * a.msr - a.mse) / (common + n * Fss * a.msr);
  return e;
}

/// The n x 2 table (reference, test) of the complete pairs, for two_way_anova().
inline Eigen::MatrixXd paired_table(const Eigen::Ref<const Eigen::VectorXd>& reference,
                                    const Eigen::Ref<const Eigen::VectorXd>& test) {
  Eigen::VectorXd x, y;
  detail::complete_pairs(reference, test, x, y);
  Eigen::MatrixXd t(x.size(), 2);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    t(i, 0) = x[i];
    t(i, 1) = y[i];
  }
  return t;
}

/// Root-mean-square difference sqrt(mean((test - reference)^2)); NaN with no pair.
inline double rmse(const Eigen::Ref<const Eigen::VectorXd>& reference,
                   const Eigen::Ref<const Eigen::VectorXd>& test) {
  Eigen::VectorXd x, y;
  detail::complete_pairs(reference, test, x, y);
  if (x.size() == 0) return detail::kNaN;
  double ss = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) ss += (y[i] - x[i]) * (y[i] - x[i]);
  return std::sqrt(ss / static_cast<double>(x.size()));
}

/// Bland and Altman (1986): bias = mean(test - reference), SD with n - 1, limits bias +/- z SD
/// (z = 1.959963984540054 for 95 %). NaN members for n < 2.
inline BlandAltman bland_altman(const Eigen::Ref<const Eigen::VectorXd>& reference,
                                const Eigen::Ref<const Eigen::VectorXd>& test,
                                double confidence = 0.95) {
  Eigen::VectorXd x, y;
  detail::complete_pairs(reference, test, x, y);
  const double z = detail::z_for(confidence);
  BlandAltman b;
  b.n = static_cast<std::size_t>(x.size());
  if (b.n < 2) return b;
  double sum = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) sum += y[i] - x[i];
  b.bias = sum / static_cast<double>(b.n);
  double ss = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) ss += (y[i] - x[i] - b.bias) * (y[i] - x[i] - b.bias);
  b.sd = std::sqrt(ss / static_cast<double>(b.n - 1));
  b.loa_lo = b.bias - z * b.sd;
  b.loa_hi = b.bias + z * b.sd;
  return b;
}

/// All agreement statistics of one pair of series (the row `gaitkin agree` prints).
inline Agreement agreement(const Eigen::Ref<const Eigen::VectorXd>& reference,
                           const Eigen::Ref<const Eigen::VectorXd>& test,
                           double confidence = 0.95) {
  Agreement out;
  const Eigen::MatrixXd table = paired_table(reference, test);
  out.n = static_cast<std::size_t>(table.rows());
  out.pearson = pearson(table.col(0), table.col(1), confidence);
  out.ccc = ccc(table.col(0), table.col(1), confidence);
  out.anova = two_way_anova(table);
  out.icc_agreement = icc_agreement(out.anova, confidence);
  out.icc_consistency = icc_consistency(out.anova, confidence);
  out.rmse = rmse(table.col(0), table.col(1));
  out.bland_altman = bland_altman(table.col(0), table.col(1), confidence);
  return out;
}

/// Mean and sample SD (n - 1) of values, ignoring NaN: the thesis's "mean r +/- SD" across
/// trials. NaN mean with no value, NaN SD with fewer than two.
struct MeanSd {
  std::size_t n = 0;
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();
};
/// Mean and SD of the finite entries of `values`.
inline MeanSd mean_sd(const std::vector<double>& values) {
  MeanSd m;
  double sum = 0;
  for (double v : values)
    if (std::isfinite(v)) {
      sum += v;
      ++m.n;
    }
  if (m.n == 0) return m;
  m.mean = sum / static_cast<double>(m.n);
  if (m.n < 2) return m;
  double ss = 0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(ss / static_cast<double>(m.n - 1));
  return m;
}

}  // namespace gaitkin::stats
