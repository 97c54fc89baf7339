/// @file signal/filter.hpp
/// Butterworth filters designed by the bilinear transform with pre-warping, as a transfer
/// function (b, a) and as second-order sections, and zero-phase (forward-backward) filtering
/// that equals scipy.signal.filtfilt / sosfiltfilt with their defaults.
///
/// Orders: the design order, as in scipy.signal.butter. Filtering forward and backward
/// doubles it: the usual gait "4th-order zero-lag Butterworth" is design order 2. Above
/// order 4 use the second-order sections (the (b, a) form is ill-conditioned there).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"

namespace gaitkin {

/// Which band a filter passes.
enum class FilterType { LowPass, HighPass };

/// A digital filter as a ratio of polynomials in z^-1: b (numerator), a (denominator, a[0] = 1).
struct TransferFunction {
  std::vector<double> b, a;
};

/// A cascade of second-order sections, each {b0, b1, b2, 1, a1, a2} as in scipy's `sos`.
struct SecondOrderSections {
  std::vector<std::array<double, 6>> sections;
};

namespace detail {

/// Zeros, poles and gain of a digital Butterworth filter: analog prototype poles
/// exp(i pi (2k + N - 1) / 2N), frequency scaled to the pre-warped cut-off 4 tan(pi Wn / 2)
/// (scipy's fs = 2 convention), transformed by the bilinear map z = (4 + s) / (4 - s).
struct Zpk {
  std::vector<std::complex<double>> zeros, poles;
  double gain = 1;
};

inline Zpk butterworth_zpk(int order, double cutoff_hz, double rate_hz, FilterType type) {
  if (order < 1 || order > 20) throw_expected("Butterworth order", "1..20", order);
  if (!(rate_hz > 0) || !std::isfinite(rate_hz))
    throw_expected("sampling rate", "a positive number of Hz", rate_hz);
  const double nyquist = rate_hz / 2;
  if (!(cutoff_hz > 0 && cutoff_hz < nyquist))
    throw_expected("cut-off frequency",
                   concat("a value in (0, ", nyquist, ") Hz, below the Nyquist frequency"),
                   concat(cutoff_hz, " Hz"));
  const double wn = cutoff_hz / nyquist;
  const double fs = 2.0;
  const double warped = 2 * fs * std::tan(M_PI * wn / fs);
  const int n = order;
  Zpk z;
  // Analog prototype (unit cut-off): poles on the left unit half-circle, no zeros, gain 1.
  std::vector<std::complex<double>> p;
  for (int k = -n + 1; k < n; k += 2)
    p.push_back(-std::exp(std::complex<double>(0, M_PI * k / (2.0 * n))));
  std::vector<std::complex<double>> za;  // analog zeros
  double ka = 1.0;
  if (type == FilterType::LowPass) {
    for (auto& q : p) q *= warped;
    ka = std::pow(warped, n);
  } else {
    // s -> warped / s: poles invert, n zeros at the origin; gain real(prod(-z) / prod(-p)) = 1
    // for the Butterworth prototype (prod(-p) = 1).
    std::complex<double> prod_minus_p = 1;
    for (auto& q : p) prod_minus_p *= -q;
    for (auto& q : p) q = warped / q;
    za.assign(static_cast<std::size_t>(n), std::complex<double>(0, 0));
    ka = (1.0 / prod_minus_p).real();
  }
  // Bilinear transform with fs = 2: s -> 2 fs (z - 1) / (z + 1).
  const double fs2 = 2 * fs;
  std::complex<double> num = 1, den = 1;
  for (const auto& q : za) {
    z.zeros.push_back((fs2 + q) / (fs2 - q));
    num *= fs2 - q;
  }
  for (const auto& q : p) {
    z.poles.push_back((fs2 + q) / (fs2 - q));
    den *= fs2 - q;
  }
  // Zeros at infinity move to z = -1.
  while (z.zeros.size() < z.poles.size()) z.zeros.emplace_back(-1.0, 0.0);
  z.gain = ka * (num / den).real();
  return z;
}

/// Real coefficients of prod (1 - r_i z^-1) for roots closed under conjugation.
inline std::vector<double> poly_from_roots(const std::vector<std::complex<double>>& roots) {
  std::vector<std::complex<double>> c{1.0};
  for (const auto& r : roots) {
    c.push_back(0.0);
    for (std::size_t i = c.size() - 1; i > 0; --i) c[i] -= r * c[i - 1];
  }
  std::vector<double> out;
  for (const auto& v : c) out.push_back(v.real());
  return out;
}

}  // namespace detail

/// Butterworth filter of design order `order` as a transfer function (scipy.signal.butter
/// with output='ba'). Cut-off in Hz, strictly between 0 and the Nyquist frequency rate/2;
/// anything else is an InvalidArgument.
inline TransferFunction butterworth(int order, double cutoff_hz, double rate_hz,
                                    FilterType type = FilterType::LowPass) {
  const detail::Zpk z = detail::butterworth_zpk(order, cutoff_hz, rate_hz, type);
  TransferFunction tf;
  tf.b = detail::poly_from_roots(z.zeros);
  for (double& v : tf.b) v *= z.gain;
  tf.a = detail::poly_from_roots(z.poles);
  return tf;
}

/// The same filter as second-order sections (one first-order section last for odd orders):
/// each conjugate pole pair with its two zeros; the gain goes to the first section.
inline SecondOrderSections butterworth_sos(int order, double cutoff_hz, double rate_hz,
                                           FilterType type = FilterType::LowPass) {
  const detail::Zpk z = detail::butterworth_zpk(order, cutoff_hz, rate_hz, type);
  // Pair poles with positive imaginary part with their conjugates, nearest the unit circle
  // last (scipy's ordering); the real pole of an odd order gets its own section.
  std::vector<std::complex<double>> upper;
  std::vector<std::complex<double>> real_poles;
  for (const auto& p : z.poles) {
    if (std::abs(p.imag()) < 1e-14 * std::max(1.0, std::abs(p)))
      real_poles.emplace_back(p.real(), 0.0);
    else if (p.imag() > 0)
      upper.push_back(p);
  }
  std::sort(upper.begin(), upper.end(),
            [](const auto& x, const auto& y) { return std::abs(x) < std::abs(y); });
  const double zero = z.zeros.empty() ? -1.0 : z.zeros.front().real();  // all equal: -1 or +1
  SecondOrderSections s;
  for (const auto& rp : real_poles) s.sections.push_back({1.0, -zero, 0.0, 1.0, -rp.real(), 0.0});
  for (const auto& p : upper)
    s.sections.push_back({1.0, -2 * zero, zero * zero, 1.0, -2 * p.real(), std::norm(p)});
  s.sections.front()[0] *= z.gain;
  s.sections.front()[1] *= z.gain;
  s.sections.front()[2] *= z.gain;
  // At a cut-off a tiny fraction of the rate the poles sit within rounding of z = 1: a section's
  // 1 + a1 + a2 (its DC denominator) cancels, and the filter returns NaN or values outside the
  // data. Refused when that sum's rounding error may exceed a fraction `tol` of it: 1e-6 for a
  // low-pass, whose pass band (DC) it sets (cut-offs below about 4.7e-6 of the rate for orders
  // of 2 and more: 0.6 mHz at 120 Hz), 1e-2 for a high-pass, whose stop band it only shapes
  // (below about 5e-8 of the rate: 0.1 mHz at 2 kHz). NaN came out at 8e-10 of the rate.
  const double tol = type == FilterType::LowPass ? 1e-6 : 1e-2;
  for (const auto& c : s.sections) {
    const double sum = c[3] + c[4] + c[5];
    const double rounding =
        std::numeric_limits<double>::epsilon() * (std::abs(c[3]) + std::abs(c[4]) + std::abs(c[5]));
    if (!(rounding <= tol * std::abs(sum)))
      detail::throw_expected(
          "Butterworth cut-off",
          detail::concat("a larger fraction of the ", rate_hz,
                         " Hz rate (a pole within rounding of z = 1 cannot be filtered in double "
                         "precision; order ",
                         order, type == FilterType::LowPass ? ", low-pass)" : ", high-pass)"),
          detail::concat(cutoff_hz, " Hz"));
  }
  return s;
}

namespace detail {

/// Initial state of a direct-form-II-transposed filter for a unit step (scipy's lfilter_zi):
/// the solution of (I - A^T) zi = B, B = b[1:] - a[1:] b[0], A the companion matrix of a
/// (a[0] = 1 after normalising). Row i of that system reads a[i+1] z0 + z_i - z_{i+1} = B_i
/// (the last row without z_{i+1}), so every z_i = p_i z0 + q_i with p_0 = 1, q_0 = 0,
/// p_{i+1} = p_i + a[i+1], q_{i+1} = q_i - B_i, and the last row gives
/// z0 = (B_{m-1} - q_{m-1}) / sum(a): the system solved by substitution instead of a general
/// LU (same solution; sum(a) = 0 only for a pole at z = 1, which no stable filter has, and
/// then the state is NaN).
inline std::vector<double> lfilter_zi(std::vector<double> b, std::vector<double> a) {
  const double a0 = a.front();
  for (double& v : b) v /= a0;
  for (double& v : a) v /= a0;
  const std::size_t n = std::max(a.size(), b.size());
  a.resize(n, 0.0);
  b.resize(n, 0.0);
  if (n < 2) return {};
  const std::size_t m = n - 1;
  std::vector<double> q(m, 0.0);  // z_i = p_i z0 + q_i
  double sum_a = 0.0;
  for (double v : a) sum_a += v;
  for (std::size_t i = 0; i + 1 < m; ++i) q[i + 1] = q[i] - (b[i + 1] - a[i + 1] * b[0]);
  const double z0 = ((b[m] - a[m] * b[0]) - q[m - 1]) / sum_a;
  std::vector<double> zi(m);
  double p = 1.0;
  for (std::size_t i = 0; i < m; ++i) {
    zi[i] = p * z0 + q[i];
    p += a[i + 1];
  }
  return zi;
}

/// Runs a direct-form-II-transposed filter in place over x with state z (length n - 1).
inline void lfilter_inplace(const std::vector<double>& b, const std::vector<double>& a,
                            std::vector<double>& x, std::vector<double> z) {
  const std::size_t n = std::max(a.size(), b.size());
  std::vector<double> bb(b), aa(a);
  const double a0 = aa.front();
  for (double& v : bb) v /= a0;
  for (double& v : aa) v /= a0;
  bb.resize(n, 0.0);
  aa.resize(n, 0.0);
  z.resize(n - 1, 0.0);
  for (double& xi : x) {
    const double in = xi;
    const double y = bb[0] * in + (n > 1 ? z[0] : 0.0);
    for (std::size_t i = 0; i + 1 < n - 1; ++i) z[i] = bb[i + 1] * in + z[i + 1] - aa[i + 1] * y;
    if (n > 1) z[n - 2] = bb[n - 1] * in - aa[n - 1] * y;
    xi = y;
  }
}

/// Odd extension by `pad` samples at both ends: 2 x[0] - x[pad..1], x, 2 x[-1] - x[-2..-pad-1].
inline std::vector<double> odd_extend(const std::vector<double>& x, std::size_t pad) {
  const std::size_t n = x.size();
  std::vector<double> e;
  e.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) e.push_back(2 * x[0] - x[i]);
  e.insert(e.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= pad; ++i) e.push_back(2 * x[n - 1] - x[n - 1 - i]);
  return e;
}

inline void check_length(std::size_t n, std::size_t pad) {
  if (n <= pad)
    throw_expected("signal length for zero-phase filtering",
                   concat("more than the padding of ", pad, " samples"), concat(n, " samples"));
}

}  // namespace detail

/// scipy's default padding for filtfilt: 3 * max(len(a), len(b)).
inline std::size_t default_padlen(const TransferFunction& tf) {
  return 3 * std::max(tf.a.size(), tf.b.size());
}
/// scipy's default padding for sosfiltfilt: 3 * (2 * sections + 1 - trailing-zero sections).
inline std::size_t default_padlen(const SecondOrderSections& sos) {
  std::size_t zb = 0, za = 0;
  for (const auto& s : sos.sections) {
    zb += s[2] == 0.0;
    za += s[5] == 0.0;
  }
  return 3 * (2 * sos.sections.size() + 1 - std::min(zb, za));
}

/// Zero-phase filtering equal to scipy.signal.filtfilt(b, a, x) with its defaults: odd
/// extension by `padlen` samples (default 3 * max(len(a), len(b))), initial states
/// lfilter_zi scaled by the first sample of each pass. The signal must be longer than the
/// padding and free of NaN (InvalidArgument otherwise; see filtfilt_runs for gaps).
inline std::vector<double> filtfilt(const TransferFunction& tf, const std::vector<double>& x,
                                    long padlen = -1) {
  if (tf.a.empty() || tf.b.empty() || tf.a.front() == 0.0)
    detail::throw_expected("transfer function", "non-empty b and a with a[0] != 0",
                           "an empty or singular filter");
  const std::size_t pad = padlen < 0 ? default_padlen(tf) : static_cast<std::size_t>(padlen);
  detail::check_length(x.size(), pad);
  for (double v : x)
    if (!std::isfinite(v))
      detail::throw_expected("filtfilt input", "finite samples (filter gaps run by run)", "NaN");
  std::vector<double> e = detail::odd_extend(x, pad);
  const std::vector<double> zi = detail::lfilter_zi(tf.b, tf.a);
  auto scaled = [&](double s) {
    std::vector<double> z(zi);
    for (double& v : z) v *= s;
    return z;
  };
  detail::lfilter_inplace(tf.b, tf.a, e, scaled(e.front()));
  std::reverse(e.begin(), e.end());
  detail::lfilter_inplace(tf.b, tf.a, e, scaled(e.front()));
  std::reverse(e.begin(), e.end());
  return std::vector<double>(e.begin() + static_cast<long>(pad), e.end() - static_cast<long>(pad));
}

/// Zero-phase filtering with second-order sections, equal to scipy.signal.sosfiltfilt(sos, x)
/// with its defaults (odd extension, padlen from default_padlen(sos), sosfilt_zi states).
inline std::vector<double> sosfiltfilt(const SecondOrderSections& sos, const std::vector<double>& x,
                                       long padlen = -1) {
  if (sos.sections.empty())
    detail::throw_expected("second-order sections", "at least one section", "none");
  const std::size_t pad = padlen < 0 ? default_padlen(sos) : static_cast<std::size_t>(padlen);
  detail::check_length(x.size(), pad);
  for (double v : x)
    if (!std::isfinite(v))
      detail::throw_expected("sosfiltfilt input", "finite samples (filter gaps run by run)", "NaN");
  // sosfilt_zi: each section's step-response state, scaled by the DC gain of those before it.
  std::vector<std::vector<double>> zi;
  double dc = 1.0;
  for (const auto& s : sos.sections) {
    const std::vector<double> b{s[0], s[1], s[2]}, a{s[3], s[4], s[5]};
    std::vector<double> z = detail::lfilter_zi(b, a);
    for (double& v : z) v *= dc;
    zi.push_back(z);
    dc *= (s[0] + s[1] + s[2]) / (s[3] + s[4] + s[5]);
  }
  auto pass = [&](std::vector<double>& e) {
    const double x0 = e.front();
    for (std::size_t k = 0; k < sos.sections.size(); ++k) {
      const auto& s = sos.sections[k];
      std::vector<double> z = zi[k];
      for (double& v : z) v *= x0;
      detail::lfilter_inplace({s[0], s[1], s[2]}, {s[3], s[4], s[5]}, e, z);
    }
  };
  std::vector<double> e = detail::odd_extend(x, pad);
  pass(e);
  std::reverse(e.begin(), e.end());
  pass(e);
  std::reverse(e.begin(), e.end());
  return std::vector<double>(e.begin() + static_cast<long>(pad), e.end() - static_cast<long>(pad));
}

/// What filter_runs() does with a run of valid samples too short for the padding.
enum class ShortRunPolicy {
  Keep,  ///< leave its samples as they were (raw, unfiltered), and count them in the report
  Drop   ///< set them to NaN
};

/// What filter_runs() did.
struct RunFilterReport {
  std::size_t runs = 0;               ///< runs of finite samples found
  std::size_t filtered_runs = 0;      ///< runs long enough to filter
  std::size_t short_run_samples = 0;  ///< samples in runs too short for the padding
};

/// Zero-phase filtering of a signal with gaps (NaN): each run of finite samples is filtered on
/// its own with sosfiltfilt(), so no NaN is smeared into valid samples and no valid sample
/// leaks into a gap; gaps stay NaN. A run no longer than the padding (default_padlen(sos)) is
/// kept raw or dropped as `policy` says, and counted in the report.
inline std::vector<double> filter_runs(const SecondOrderSections& sos, const std::vector<double>& x,
                                       ShortRunPolicy policy = ShortRunPolicy::Keep,
                                       RunFilterReport* report = nullptr) {
  const std::size_t pad = default_padlen(sos);
  std::vector<double> y(x);
  RunFilterReport r;
  std::size_t i = 0;
  while (i < x.size()) {
    if (!std::isfinite(x[i])) {
      y[i] = std::numeric_limits<double>::quiet_NaN();
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < x.size() && std::isfinite(x[j])) ++j;
    ++r.runs;
    if (j - i > pad) {
      const std::vector<double> run(x.begin() + static_cast<long>(i),
                                    x.begin() + static_cast<long>(j));
      const std::vector<double> f = sosfiltfilt(sos, run);
      std::copy(f.begin(), f.end(), y.begin() + static_cast<long>(i));
      ++r.filtered_runs;
    } else {
      r.short_run_samples += j - i;
      if (policy == ShortRunPolicy::Drop)
        std::fill(y.begin() + static_cast<long>(i), y.begin() + static_cast<long>(j),
                  std::numeric_limits<double>::quiet_NaN());
    }
    i = j;
  }
  if (report) *report = r;
  return y;
}

/// Options of residual_analysis().
struct ResidualAnalysisOptions {
  int order = 2;              ///< design order of the zero-lag Butterworth (2: "4th-order")
  double step_hz = 0.1;       ///< spacing of the candidate cut-offs, from step_hz up
  double max_fraction = 0.4;  ///< highest candidate: this fraction of the Nyquist frequency
  /// The straight line is fitted to R(fc) over the candidates above this fraction of the
  /// highest one (where the residual is mostly noise).
  double line_from = 0.5;
};

/// What residual_analysis() found.
struct ResidualAnalysis {
  double cutoff_hz = 0.0;  ///< the chosen cut-off
  double noise_rms = 0.0;  ///< a: the fitted line at fc = 0 (the noise's RMS estimate)
};

/// The cut-off Winter's residual analysis chooses for `x` sampled at `rate_hz` (Winter,
/// Biomechanics and Motor Control of Human Movement, 4th ed. 2009, section 3.4.4.3): the
/// residual R(fc) = sqrt(mean((x - filtered_fc(x))^2)) over candidate cut-offs; a straight line
/// fitted to R at high cut-offs, where the residual is mostly noise, meets fc = 0 at a, the
/// noise's RMS estimate; the choice is the lowest candidate with R(fc) <= a. Samples that are
/// NaN are left out (filter_runs()). Throws InvalidArgument for a rate <= 0, impossible options,
/// or too few finite samples for the filter.
inline ResidualAnalysis residual_analysis(const std::vector<double>& x, double rate_hz,
                                          const ResidualAnalysisOptions& opt = {}) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    detail::throw_expected("residual analysis rate (Hz)", "> 0", rate_hz);
  const double top = opt.max_fraction * rate_hz / 2.0;
  if (!(opt.step_hz > 0.0) || !(opt.max_fraction > 0.0 && opt.max_fraction < 1.0) ||
      !(opt.line_from > 0.0 && opt.line_from < 1.0) || top < 4.0 * opt.step_hz)
    detail::throw_expected(
        "residual analysis options",
        "step_hz > 0, 0 < max_fraction < 1, 0 < line_from < 1, and at least "
        "four candidates",
        "step " + std::to_string(opt.step_hz) + " Hz up to " + std::to_string(top) + " Hz");
  std::vector<double> fc, R;
  for (double f = opt.step_hz; f <= top + 1e-9; f += opt.step_hz) {
    const std::vector<double> y = filter_runs(
        butterworth_sos(opt.order, f, rate_hz, FilterType::LowPass), x, ShortRunPolicy::Drop);
    double sq = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (std::isfinite(y[i])) sq += (x[i] - y[i]) * (x[i] - y[i]), ++count;
    if (count == 0)
      detail::throw_expected("residual analysis signal",
                             "a run of finite samples longer than "
                             "the filter's padding",
                             "none");
    fc.push_back(f);
    R.push_back(std::sqrt(sq / static_cast<double>(count)));
  }
  // Least-squares line R = a + b fc over the noise region.
  double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < fc.size(); ++i)
    if (fc[i] >= opt.line_from * top) {
      n += 1.0, sx += fc[i], sy += R[i], sxx += fc[i] * fc[i], sxy += fc[i] * R[i];
    }
  const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double a = (sy - b * sx) / n;
  ResidualAnalysis out{fc.back(), a};
  for (std::size_t i = 0; i < fc.size(); ++i)
    if (R[i] <= a) {
      out.cutoff_hz = fc[i];
      break;
    }
  return out;
}

}  // namespace gaitkin
