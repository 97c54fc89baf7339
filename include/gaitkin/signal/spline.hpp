/// @file signal/spline.hpp
/// Cubic interpolating splines equal to scipy.interpolate.CubicSpline with the not-a-knot and
/// natural boundary conditions, resampling onto arbitrary times, and the time normalisation
/// of a gait cycle onto N evenly spaced points (0..100 %).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "gaitkin/error.hpp"

namespace gaitkin {

/// End conditions of a cubic spline.
enum class SplineBoundary {
  NotAKnot,  ///< third derivative continuous at the second and second-last knots (scipy's default)
  Natural    ///< zero second derivative at both ends
};

/// A C2 cubic spline through (t_i, y_i), t strictly increasing. Outside [t_0, t_n-1] it
/// extrapolates with the end pieces, as scipy does by default.
class CubicSpline {
 public:
  /// Builds the spline; throws InvalidArgument for fewer than two knots, sizes that differ,
  /// non-finite values or times that do not strictly increase.
  CubicSpline(std::vector<double> t, std::vector<double> y,
              SplineBoundary boundary = SplineBoundary::NotAKnot)
      : t_(std::move(t)), y_(std::move(y)) {
    detail::check_size("CubicSpline values", t_.size(), y_.size());
    const std::size_t n = t_.size();
    if (n < 2) detail::throw_expected("CubicSpline knots", "at least 2", n);
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(t_[i]) || !std::isfinite(y_[i]))
        detail::throw_expected("CubicSpline input", "finite times and values", "NaN or infinity");
      if (i > 0 && !(t_[i] > t_[i - 1]))
        detail::throw_expected("CubicSpline times", "strictly increasing",
                               detail::concat("t[", i, "] = ", t_[i], " after ", t_[i - 1]));
    }
    std::vector<double> h(n - 1), d(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      h[i] = t_[i + 1] - t_[i];
      d[i] = (y_[i + 1] - y_[i]) / h[i];
    }
    std::vector<double> s(n);  // slopes at the knots
    if (n == 2) {
      s[0] = s[1] = d[0];
    } else if (n == 3 && boundary == SplineBoundary::NotAKnot) {
      // Not-a-knot with three knots is the parabola through them (as scipy).
      const double c2 = (d[1] - d[0]) / (t_[2] - t_[0]);
      s[0] = d[0] - c2 * h[0];
      s[1] = d[0] + c2 * h[0];
      s[2] = d[1] + c2 * h[1];
    } else {
      // Tridiagonal system for the slopes: sub (lo), main (mid), super (up), right side (r).
      std::vector<double> lo(n, 0), mid(n, 0), up(n, 0), r(n, 0);
      for (std::size_t i = 1; i + 1 < n; ++i) {
        lo[i] = h[i];
        mid[i] = 2 * (h[i - 1] + h[i]);
        up[i] = h[i - 1];
        r[i] = 3 * (h[i] * d[i - 1] + h[i - 1] * d[i]);
      }
      if (boundary == SplineBoundary::Natural) {
        mid[0] = 2;
        up[0] = 1;
        r[0] = 3 * d[0];
        lo[n - 1] = 1;
        mid[n - 1] = 2;
        r[n - 1] = 3 * d[n - 2];
      } else {
        mid[0] = h[1];
        up[0] = h[0] + h[1];
        r[0] = ((h[0] + 2 * (h[0] + h[1])) * h[1] * d[0] + h[0] * h[0] * d[1]) / (h[0] + h[1]);
        const std::size_t m = n - 1;
        lo[m] = h[m - 1] + h[m - 2];
        mid[m] = h[m - 2];
        r[m] = (h[m - 1] * h[m - 1] * d[m - 2] +
                (2 * (h[m - 2] + h[m - 1]) + h[m - 1]) * h[m - 2] * d[m - 1]) /
               (h[m - 2] + h[m - 1]);
      }
      // Thomas algorithm (the matrices here are diagonally dominant but for the two
      // not-a-knot rows, which stay well-conditioned for increasing knots).
      for (std::size_t i = 1; i < n; ++i) {
        const double w = lo[i] / mid[i - 1];
        mid[i] -= w * up[i - 1];
        r[i] -= w * r[i - 1];
      }
      s[n - 1] = r[n - 1] / mid[n - 1];
      for (std::size_t i = n - 1; i-- > 0;) s[i] = (r[i] - up[i] * s[i + 1]) / mid[i];
    }
    c2_.resize(n - 1);
    c3_.resize(n - 1);
    s_ = s;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      c2_[i] = (3 * d[i] - 2 * s[i] - s[i + 1]) / h[i];
      c3_[i] = (s[i] + s[i + 1] - 2 * d[i]) / (h[i] * h[i]);
    }
  }

  /// The spline's value at `t`; NaN for a NaN time.
  double operator()(double t) const {
    if (std::isnan(t)) return std::numeric_limits<double>::quiet_NaN();
    const std::size_t i = piece(t);
    const double x = t - t_[i];
    return y_[i] + x * (s_[i] + x * (c2_[i] + x * c3_[i]));
  }
  /// First derivative at `t`.
  double derivative(double t) const {
    const std::size_t i = piece(t);
    const double x = t - t_[i];
    return s_[i] + x * (2 * c2_[i] + 3 * x * c3_[i]);
  }
  /// Values at many times.
  std::vector<double> operator()(const std::vector<double>& times) const {
    std::vector<double> out;
    out.reserve(times.size());
    for (double t : times) out.push_back((*this)(t));
    return out;
  }
  /// First and last knot.
  double t_min() const { return t_.front(); }
  double t_max() const { return t_.back(); }

 private:
  std::size_t piece(double t) const {
    const auto it = std::upper_bound(t_.begin(), t_.end(), t);
    std::size_t i = it == t_.begin() ? 0 : static_cast<std::size_t>(it - t_.begin()) - 1;
    return std::min(i, t_.size() - 2);
  }
  std::vector<double> t_, y_, s_, c2_, c3_;
};

/// `n` evenly spaced times from `t0` to `t1` inclusive (n >= 2).
inline std::vector<double> linspace(double t0, double t1, std::size_t n) {
  if (n < 2) detail::throw_expected("linspace points", "at least 2", n);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(n - 1);
  out.back() = t1;
  return out;
}

/// Resamples (t, y) onto `times` with a cubic spline. NaN samples split the data into runs:
/// a requested time inside a run (or a gap) gets the run's spline value (or NaN); a run of a
/// single sample gives NaN, so a gap is never bridged.
inline std::vector<double> resample(const std::vector<double>& t, const std::vector<double>& y,
                                    const std::vector<double>& times,
                                    SplineBoundary boundary = SplineBoundary::NotAKnot) {
  detail::check_size("resample values", t.size(), y.size());
  std::vector<double> out(times.size(), std::numeric_limits<double>::quiet_NaN());
  std::size_t i = 0;
  while (i < t.size()) {
    if (!std::isfinite(y[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < t.size() && std::isfinite(y[j])) ++j;
    if (j - i >= 2) {
      const CubicSpline s(
          std::vector<double>(t.begin() + static_cast<long>(i), t.begin() + static_cast<long>(j)),
          std::vector<double>(y.begin() + static_cast<long>(i), y.begin() + static_cast<long>(j)),
          boundary);
      for (std::size_t k = 0; k < times.size(); ++k)
        if (times[k] >= t[i] && times[k] <= t[j - 1]) out[k] = s(times[k]);
    }
    i = j;
  }
  return out;
}

/// Time normalisation of one cycle: the spline through (t, y) evaluated at `points` evenly
/// spaced times from `t_start` to `t_end` (0..100 % of the cycle; 51 points = the thesis's 2 %
/// steps, 101 = 1 %). Samples outside the cycle may be passed: they shape the spline's ends.
inline std::vector<double> normalise_cycle(const std::vector<double>& t,
                                           const std::vector<double>& y, double t_start,
                                           double t_end, std::size_t points = 101,
                                           SplineBoundary boundary = SplineBoundary::NotAKnot) {
  if (!(t_end > t_start))
    detail::throw_expected("cycle end", detail::concat("after ", t_start), t_end);
  return resample(t, y, linspace(t_start, t_end, points), boundary);
}

}  // namespace gaitkin
