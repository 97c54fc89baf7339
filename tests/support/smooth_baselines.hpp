// The baselines the smoother (gom/smooth.hpp) is measured against, shared by its tests and by
// benchmarks/gom_smooth_accuracy.cpp (the tables of docs/gom.md): per-frame global
// optimisation on the raw markers, on markers low-passed first, and followed by a low-pass of
// the coordinates (a fixed cut-off, or each coordinate's own from Winter's residual analysis);
// and trials with markers taken out over chosen frames.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "gaitkin/gom/batch.hpp"
#include "gaitkin/gom/model.hpp"
#include "gaitkin/signal/filter.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::test {

/// Each coordinate of `q` (frames x n) low-passed at `cutoff_hz` (zero lag, design order 2,
/// gaps filtered run by run); cutoff_hz <= 0: each coordinate at the cut-off Winter's residual
/// analysis picks for it.
inline std::vector<double> lowpass_coordinates(std::vector<double> q, std::size_t n, double rate_hz,
                                               double cutoff_hz) {
  const std::size_t frames = n ? q.size() / n : 0;
  std::vector<double> x(frames);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t f = 0; f < frames; ++f) x[f] = q[f * n + k];
    const double fc = cutoff_hz > 0.0 ? cutoff_hz : residual_analysis(x, rate_hz).cutoff_hz;
    x = filter_runs(butterworth_sos(2, fc, rate_hz, FilterType::LowPass), x);
    for (std::size_t f = 0; f < frames; ++f) q[f * n + k] = x[f];
  }
  return q;
}

/// `t` with every marker coordinate low-passed at `cutoff_hz` (zero lag, design order 2).
inline Trial lowpass_markers(Trial t, double cutoff_hz) {
  const SecondOrderSections sos = butterworth_sos(2, cutoff_hz, t.rate, FilterType::LowPass);
  const std::size_t points = t.point_count(), frames = t.frame_count();
  std::vector<double> x(frames);
  for (std::size_t p = 0; p < points; ++p)
    for (int a = 0; a < 3; ++a) {
      for (std::size_t f = 0; f < frames; ++f) x[f] = t.positions[(f * points + p) * 3 + a];
      x = filter_runs(sos, x);
      for (std::size_t f = 0; f < frames; ++f) t.positions[(f * points + p) * 3 + a] = x[f];
    }
  return t;
}

/// A marker taken out over frames [from, to).
struct MarkerGap {
  std::string marker;
  std::size_t from = 0, to = 0;
};

/// `t` with the gaps' markers NaN over their frames ("*" takes out every marker).
inline Trial with_gaps(Trial t, const std::vector<MarkerGap>& gaps) {
  for (const MarkerGap& g : gaps)
    for (std::size_t p = 0; p < t.point_count(); ++p)
      if (g.marker == "*" || t.labels[p] == g.marker)
        for (std::size_t f = g.from; f < g.to && f < t.frame_count(); ++f)
          t.point(f, p).setConstant(std::nan(""));
  return t;
}

/// RMS error against `truth` (degrees and mm, the synthetic set's truth.csv) of coordinate k
/// of `q` (frames x n, model units) over the frames where both are finite and `use(f)`.
template <typename Use>
double coordinate_rmse(const gom::Model& model, const std::vector<double>& q, int k,
                       const Table& truth, Use use) {
  const std::vector<double>& t = truth.column(model.coordinate_names()[k]);
  const std::size_t n = static_cast<std::size_t>(model.dof_count());
  const double scale = model.is_translation(k) ? 1.0 : 180.0 / M_PI;
  double sq = 0.0;
  std::size_t count = 0;
  for (std::size_t f = 0; f < t.size() && f * n < q.size(); ++f) {
    const double e = q[f * n + k] * scale - t[f];
    if (use(f) && std::isfinite(e)) sq += e * e, ++count;
  }
  return count ? std::sqrt(sq / static_cast<double>(count)) : std::nan("");
}

/// The joint-angle RMSE of a trial: the RMS over every angle coordinate (not the pelvis
/// translations) and every used frame, degrees.
template <typename Use>
double angle_rmse(const gom::Model& model, const std::vector<double>& q, const Table& truth,
                  Use use) {
  double sq = 0.0;
  int count = 0;
  for (int k = 0; k < model.dof_count(); ++k)
    if (!model.is_translation(k)) {
      const double e = coordinate_rmse(model, q, k, truth, use);
      sq += e * e, ++count;
    }
  return std::sqrt(sq / count);
}

}  // namespace gaitkin::test
