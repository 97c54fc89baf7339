/// @file stats/detail/distributions.hpp
/// Quantiles of the normal and F distributions, for the confidence intervals of stats.hpp.
/// Double precision only; accurate to a few units in the last place (tests compare with scipy).
#pragma once

#include <cmath>
#include <limits>

namespace gaitkin::detail {

/// Standard normal CDF.
inline double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

/// Standard normal quantile: the x with normal_cdf(x) = p, for p in (0, 1); NaN outside.
/// Acklam's (2003) rational approximation as the start, then Newton steps on erfc to full
/// double precision.
inline double normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) {
    if (p == 0.0) return -std::numeric_limits<double>::infinity();
    if (p == 1.0) return std::numeric_limits<double>::infinity();
    return std::numeric_limits<double>::quiet_NaN();
  }
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double p_low = 0.02425;
  double x;
  if (p < p_low || p > 1 - p_low) {
    const double q = std::sqrt(-2 * std::log(p < p_low ? p : 1 - p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    if (p > 1 - p_low) x = -x;
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  // Newton on the tail that keeps the most digits: 1 - Phi(x) = erfc(x / sqrt 2) / 2.
  for (int it = 0; it < 3; ++it) {
    const double density = std::exp(-0.5 * x * x) / std::sqrt(2 * M_PI);
    const double err = p < 0.5 ? normal_cdf(x) - p : (1 - p) - 0.5 * std::erfc(x / std::sqrt(2.0));
    x -= err / density;  // both forms of err grow with x
  }
  return x;
}

/// Continued fraction of the incomplete beta function (modified Lentz's method).
inline double incomplete_beta_cf(double a, double b, double x) {
  const double tiny = 1e-300, eps = 1e-16;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < eps) break;
  }
  return h;
}

/// Regularised incomplete beta function I_x(a, b), a, b > 0, x in [0, 1].
inline double incomplete_beta(double a, double b, double x) {
  if (!(a > 0 && b > 0) || !(x >= 0 && x <= 1)) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0 || x == 1.0) return x;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1) / (a + b + 2)) return std::exp(log_front) * incomplete_beta_cf(a, b, x) / a;
  return 1.0 - std::exp(log_front) * incomplete_beta_cf(b, a, 1 - x) / b;
}

/// The x in (0, 1) with I_x(a, b) = p: safeguarded Newton inside a shrinking bracket.
inline double incomplete_beta_inverse(double a, double b, double p) {
  if (!(a > 0 && b > 0) || !(p >= 0 && p <= 1)) return std::numeric_limits<double>::quiet_NaN();
  if (p == 0.0 || p == 1.0) return p;
  double lo = 0.0, hi = 1.0, x = 0.5;
  const double log_beta = std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b);
  for (int it = 0; it < 400; ++it) {
    const double f = incomplete_beta(a, b, x) - p;
    if (f == 0.0) return x;
    if (f < 0)
      lo = x;
    else
      hi = x;
    const double density = std::exp((a - 1) * std::log(x) + (b - 1) * std::log1p(-x) - log_beta);
    double next = x - f / density;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-16 * std::max(x, 1e-300) || hi - lo <= 1e-17) return next;
    x = next;
  }
  return x;
}

/// Quantile of the F distribution with d1, d2 > 0 degrees of freedom (real-valued), p in (0, 1).
inline double f_quantile(double p, double d1, double d2) {
  if (!(d1 > 0 && d2 > 0) || !(p > 0 && p < 1)) return std::numeric_limits<double>::quiet_NaN();
  // F = d2 x / (d1 (1 - x)) with x ~ Beta(d1/2, d2/2). For the upper half solve for
  // y = 1 - x ~ Beta(d2/2, d1/2) instead, which keeps the digits of 1 - x.
  if (p <= 0.5) {
    const double x = incomplete_beta_inverse(d1 / 2, d2 / 2, p);
    return d2 * x / (d1 * (1 - x));
  }
  const double y = incomplete_beta_inverse(d2 / 2, d1 / 2, 1 - p);
  return d2 * (1 - y) / (d1 * y);
}

}  // namespace gaitkin::detail
