// Throughput (samples per second) of the signal kernels: zero-phase Butterworth filtering
// (sosfiltfilt, filter_runs on a gappy signal), cubic-spline resampling and cycle
// normalisation, and the spline gap fill. Baselines in the same run: one causal pass of the
// same second-order sections (half the work of the forward-backward filter, no padding) for
// the filters, and linear interpolation onto the same times for the splines.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "gaitkin/signal/filter.hpp"
#include "gaitkin/signal/gap_fill.hpp"
#include "gaitkin/signal/spline.hpp"

namespace {
// A marker coordinate at 120 Hz: walking components plus 1 mm noise.
std::vector<double> signal(std::size_t n) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / 120.0;
    x[i] = 800 + 100 * std::sin(2 * M_PI * t) + 30 * std::sin(2 * M_PI * 2.1 * t) + noise(rng);
  }
  return x;
}

void BM_baseline_causal_sos(benchmark::State& state) {
  const auto sos = gaitkin::butterworth_sos(static_cast<int>(state.range(1)), 6, 120);
  const auto x = signal(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    std::vector<double> y(x);
    for (const auto& s : sos.sections)
      gaitkin::detail::lfilter_inplace({s[0], s[1], s[2]}, {s[3], s[4], s[5]}, y, {0.0, 0.0});
    benchmark::DoNotOptimize(y.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_baseline_causal_sos)->Args({1200, 2})->Args({12000, 2})->Args({12000, 4});

void BM_sosfiltfilt(benchmark::State& state) {
  const auto sos = gaitkin::butterworth_sos(static_cast<int>(state.range(1)), 6, 120);
  const auto x = signal(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(gaitkin::sosfiltfilt(sos, x).data());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_sosfiltfilt)->Args({1200, 2})->Args({12000, 2})->Args({12000, 4});

void BM_filtfilt_tf(benchmark::State& state) {
  const auto tf = gaitkin::butterworth(2, 6, 120);
  const auto x = signal(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(gaitkin::filtfilt(tf, x).data());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_filtfilt_tf)->Arg(12000);

// filter_runs on a signal with a 12-frame gap every 200 frames.
void BM_filter_runs_gappy(benchmark::State& state) {
  const auto sos = gaitkin::butterworth_sos(2, 6, 120);
  auto x = signal(static_cast<std::size_t>(state.range(0)));
  for (std::size_t i = 100; i + 12 < x.size(); i += 200)
    std::fill(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(i + 12),
              std::numeric_limits<double>::quiet_NaN());
  for (auto _ : state) benchmark::DoNotOptimize(gaitkin::filter_runs(sos, x).data());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_filter_runs_gappy)->Arg(12000);

// Resampling a 120 Hz signal onto the same span at 100 Hz (output samples counted).
std::vector<double> times(std::size_t n, double rate) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) / rate;
  return t;
}

void BM_baseline_linear_resample(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto t = times(n, 120), y = signal(n);
  const auto out = times(n * 100 / 120, 100);
  for (auto _ : state) {
    std::vector<double> v(out.size());
    for (std::size_t k = 0; k < out.size(); ++k) {
      const auto it = std::upper_bound(t.begin(), t.end(), out[k]);
      const std::size_t i = std::min<std::size_t>(
          n - 2, static_cast<std::size_t>(std::max<long>(0, it - t.begin() - 1)));
      const double w = (out[k] - t[i]) / (t[i + 1] - t[i]);
      v[k] = (1 - w) * y[i] + w * y[i + 1];
    }
    benchmark::DoNotOptimize(v.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(out.size()));
}
BENCHMARK(BM_baseline_linear_resample)->Arg(1200)->Arg(12000);

void BM_spline_resample(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto t = times(n, 120), y = signal(n);
  const auto out = times(n * 100 / 120, 100);
  for (auto _ : state) benchmark::DoNotOptimize(gaitkin::resample(t, y, out).data());
  state.SetItemsProcessed(state.iterations() * static_cast<long>(out.size()));
}
BENCHMARK(BM_spline_resample)->Arg(1200)->Arg(12000);

// One 1.1 s cycle at 120 Hz normalised onto 101 points (output points counted).
void BM_normalise_cycle(benchmark::State& state) {
  const auto t = times(140, 120), y = signal(140);
  for (auto _ : state)
    benchmark::DoNotOptimize(gaitkin::normalise_cycle(t, y, 0.05, 1.15, 101).data());
  state.SetItemsProcessed(state.iterations() * 101);
}
BENCHMARK(BM_normalise_cycle);

// Spline gap fill: a 12 000-frame signal with a 6-frame gap every 100 frames (input samples
// counted).
void BM_spline_fill(benchmark::State& state) {
  auto x = signal(12000);
  for (std::size_t i = 50; i + 6 < x.size(); i += 100)
    std::fill(x.begin() + static_cast<long>(i), x.begin() + static_cast<long>(i + 6),
              std::numeric_limits<double>::quiet_NaN());
  for (auto _ : state) {
    std::vector<double> y(x);
    benchmark::DoNotOptimize(gaitkin::spline_fill(y).data());
  }
  state.SetItemsProcessed(state.iterations() * 12000);
}
BENCHMARK(BM_spline_fill);

}  // namespace
