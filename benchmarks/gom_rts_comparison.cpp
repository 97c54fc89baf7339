// The comparison issue 20 asks for: the smoother of gom/smooth.hpp (penalised least squares on
// the second differences, solved by Gauss-Newton on the band system) against a
// Rauch-Tung-Striebel smoother on an extended Kalman filter, on the synthetic trials with truth.
// Prints the Markdown of docs/gom.md "Against a Kalman smoother"; about a minute.
//
// The Kalman smoother, written here for the comparison only (dense, straightforward):
// - state: per coordinate its value and velocity (constant velocity, white acceleration of
//   spectral density qa_k) or value, velocity and acceleration (constant acceleration, white
//   jerk qj_k), for all 18 coordinates: 36 or 54 states;
// - measurement: every valid marker, weighted as in the smoother, white noise sigma;
// - update: the iterated EKF (Gauss-Newton on the frame's posterior, `iterations` times from the
//   prediction; 1 is the plain EKF) in information form; prediction, then the RTS pass on the
//   means. Frames without markers are predicted only.
// - tuning, from the same data the smoother uses: sigma is the smoother's noise model's;
//   qa_k = s_k^2 / T^3, where s_k^2 = sigma^2 / lambda_k is the smoother's estimate of the
//   variance of coordinate k's second differences: white acceleration of density qa has the
//   prior energy 1/2 integral a^2 / qa dt ~ 1/2 sum (second difference)^2 / (qa T^3), the
//   smoother's own penalty (the variance of a second difference, 2/3 qa T^3, would give 1.5x
//   that: it smooths less, measured); qj_k = 20/11
//   s3_k^2 / T^5 from the mean squared third difference s3_k^2 of the per-frame coordinate
//   low-passed at 5 Hz (Var(third difference) = 11/20 qj T^5 for white jerk). Then each is also
//   scaled by the factor alpha in {1/16 .. 16} that gives the lowest RMSE against the truth: an
//   oracle the smoother never gets, so that the Kalman smoother is shown at its best.
//
// usage: gom_rts_comparison [DATA_DIR]   (default: the source tree's tests/data)
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gaitkin/gom/smooth.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/model_json.hpp"
#include "gaitkin/signal/filter.hpp"
#include "support/smooth_baselines.hpp"

using namespace gaitkin;

namespace {

struct KalmanOptions {
  int order = 2;                // 2: constant velocity; 3: constant acceleration
  std::vector<double> density;  // per coordinate: qa (order 2) or qj (order 3)
  double sigma = 1.0;           // marker noise (mm)
  int iterations = 1;           // of the iterated EKF update
};

// The smoothed coordinates (frames x n) of the RTS smoother on the (iterated) EKF.
std::vector<double> kalman_smooth(const gom::Model& model, const std::vector<double>& markers,
                                  double rate, const std::vector<double>& q_first,
                                  const KalmanOptions& o) {
  const int n = model.dof_count(), N = o.order * n;
  const std::size_t stride = 3 * model.marker_count();
  const std::size_t F = markers.size() / stride;
  const double T = 1.0 / rate;
  using Mat = Eigen::MatrixXd;
  using Vec = Eigen::VectorXd;
  // Transition and process noise (blocks [value; velocity; acceleration] of n coordinates).
  Mat A = Mat::Identity(N, N), Q = Mat::Zero(N, N);
  for (int k = 0; k < n; ++k) {
    A(k, n + k) = T;
    if (o.order == 3) A(k, 2 * n + k) = 0.5 * T * T, A(n + k, 2 * n + k) = T;
    const double q = o.density[static_cast<std::size_t>(k)];
    if (o.order == 2) {
      const double c[2][2] = {{T * T * T / 3, T * T / 2}, {T * T / 2, T}};
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) Q(i * n + k, j * n + k) = q * c[i][j];
    } else {
      const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
      const double c[3][3] = {
          {T5 / 20, T4 / 8, T3 / 6}, {T4 / 8, T3 / 3, T2 / 2}, {T3 / 6, T2 / 2, T}};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) Q(i * n + k, j * n + k) = q * c[i][j];
    }
  }
  std::vector<Vec> x_post(F), x_pred(F);
  std::vector<Mat> P_post(F), info_pred(F);
  Vec x = Vec::Zero(N);
  for (int k = 0; k < n; ++k) x[k] = q_first[static_cast<std::size_t>(k)];
  Mat P = Mat::Zero(N, N);
  for (int k = 0; k < n; ++k) {  // a vague start: 10 mm or 0.1 rad, 1 m/s or 10 rad/s, ...
    const double s = model.is_translation(k) ? 10.0 : 0.1;
    for (int i = 0; i < o.order; ++i) P(i * n + k, i * n + k) = std::pow(100.0, 2.0 * i) * s * s;
  }
  gom::Data d(model);
  const double inv_s2 = 1.0 / (o.sigma * o.sigma);
  for (std::size_t f = 0; f < F; ++f) {
    if (f > 0) {
      x = A * x;
      P = A * P * A.transpose() + Q;
    }
    x_pred[f] = x;
    const Mat info = P.llt().solve(Mat::Identity(N, N));
    info_pred[f] = info;
    const int used = gom::set_measured_markers(model, d, markers.data() + f * stride);
    if (used == 0) {
      x_post[f] = x;
      P_post[f] = P;
      continue;
    }
    Vec xi = x;
    Mat L;
    for (int it = 0; it < o.iterations; ++it) {
      gom::detail::evaluate(model, d, xi.data(), d.poses.data(), d.dof_axis.data(),
                            d.dof_point.data(), d.marker_lab.data());
      gom::detail::normal_equations(model, d);
      L = info;
      Vec g = info * (xi - x);
      for (int j = 0; j < n; ++j) {
        g[j] += inv_s2 * d.g[j];
        for (int i = 0; i <= j; ++i) {
          L(i, j) += inv_s2 * d.H(i, j);
          if (i != j) L(j, i) += inv_s2 * d.H(i, j);
        }
      }
      xi -= L.llt().solve(g);
    }
    x = xi;
    P = L.llt().solve(Mat::Identity(N, N));
    x_post[f] = x;
    P_post[f] = P;
  }
  // RTS on the means: x_s(f) = x(f) + P(f) A^T P_pred(f+1)^-1 (x_s(f+1) - x_pred(f+1)).
  std::vector<double> q(F * static_cast<std::size_t>(n));
  Vec xs = x_post[F - 1];
  for (std::size_t f = F; f-- > 0;) {
    if (f + 1 < F)
      xs = x_post[f] + P_post[f] * (A.transpose() * (info_pred[f + 1] * (xs - x_pred[f + 1])));
    for (int k = 0; k < n; ++k) q[f * static_cast<std::size_t>(n) + k] = xs[k];
  }
  return q;
}

// Mean squared third difference of each coordinate of q (frames x n), low-passed at 5 Hz.
std::vector<double> third_difference_power(const std::vector<double>& q, int n, double rate) {
  const std::size_t F = q.size() / static_cast<std::size_t>(n);
  const SecondOrderSections sos = butterworth_sos(2, 5.0, rate, FilterType::LowPass);
  std::vector<double> out(static_cast<std::size_t>(n), 0.0), x(F);
  for (int k = 0; k < n; ++k) {
    for (std::size_t f = 0; f < F; ++f) x[f] = q[f * static_cast<std::size_t>(n) + k];
    const std::vector<double> y = filter_runs(sos, x, ShortRunPolicy::Drop);
    double s = 0.0, c = 0.0;
    for (std::size_t f = 3; f < F; ++f) {
      const double d3 = y[f] - 3 * y[f - 1] + 3 * y[f - 2] - y[f - 3];
      if (std::isfinite(d3)) s += d3 * d3, c += 1.0;
    }
    out[static_cast<std::size_t>(k)] = c > 0 ? s / c : 0.0;
  }
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir =
      (argc > 1 ? std::string(argv[1]) : std::string(GAITKIN_TEST_DATA_DIR)) + "/synthetic/";
  auto every = [](std::size_t) { return true; };
  std::printf(
      "| trial | per-frame | smoother: data / best alpha | RTS, constant velocity: data / best "
      "alpha"
      " | RTS, constant acceleration: data / best alpha | iterated EKF (3), constant "
      "velocity, data |\n|---|---|---|---|---|---|\n");
  double t_smooth = 0.0, t_kalman = 0.0, t_iterated = 0.0, t_passes = 0.0;
  std::size_t frames_timed = 0;
  for (const char* set : {"noisy", "noisy_light", "cluster"}) {
    const gom::Model model = io::read_model_json(dir + set + "/model.json");
    const Trial trial = io::read_csv(dir + set + "/markers.csv");
    const Table truth = io::read_csv_table(dir + set + "/truth.csv");
    const int n = model.dof_count();
    const double T = 1.0 / trial.rate;
    auto t0 = std::chrono::steady_clock::now();
    const gom::SmoothResult s = gom::smooth_trial(model, trial);
    t_smooth += seconds_since(t0);
    frames_timed += trial.frame_count();
    const std::vector<double> markers = gom::trial_markers(model, trial);
    const std::vector<double> q_first(s.per_frame.q.begin(), s.per_frame.q.begin() + n);
    const std::vector<double> s3 = third_difference_power(s.per_frame.q, n, trial.rate);
    KalmanOptions cv, ca;
    cv.sigma = ca.sigma = s.noise_mm;
    ca.order = 3;
    for (int k = 0; k < n; ++k) {
      const double lambda = s.lambda[static_cast<std::size_t>(k)];
      const double s2 = lambda > 0 ? s.noise_mm * s.noise_mm / lambda : 1e6;
      cv.density.push_back(s2 / (T * T * T));
      ca.density.push_back(20.0 / 11.0 * s3[static_cast<std::size_t>(k)] / std::pow(T, 5));
    }
    const auto rmse = [&](const std::vector<double>& q) {
      return test::angle_rmse(model, q, truth, every);
    };
    const auto scaled = [](KalmanOptions o, double a) {
      for (double& v : o.density) v *= a;
      return o;
    };
    double cv_data = 0, ca_data = 0, cv_best = 1e300, ca_best = 1e300, cv_a = 0, ca_a = 0;
    for (double a : {1.0 / 16, 1.0 / 4, 1.0, 4.0, 16.0}) {
      t0 = std::chrono::steady_clock::now();
      const double e_cv = rmse(kalman_smooth(model, markers, trial.rate, q_first, scaled(cv, a)));
      if (a == 1.0) t_kalman += seconds_since(t0);
      const double e_ca = rmse(kalman_smooth(model, markers, trial.rate, q_first, scaled(ca, a)));
      if (a == 1.0) cv_data = e_cv, ca_data = e_ca;
      if (e_cv < cv_best) cv_best = e_cv, cv_a = a;
      if (e_ca < ca_best) ca_best = e_ca, ca_a = a;
    }
    // The smoother with the same oracle: its automatic weights scaled by alpha.
    double sm_best = 1e300, sm_a = 0;
    for (double a : {1.0 / 16, 1.0 / 4, 1.0, 4.0, 16.0}) {
      gom::SmoothOptions so;
      for (double w : s.weights) so.weights.push_back(a * w);
      const double e = rmse(gom::smooth_trial(model, trial, so).trial.q);
      if (e < sm_best) sm_best = e, sm_a = a;
    }
    // The smoother's own passes, without the per-frame solve and noise model: given weights,
    // less the per-frame solve it starts from.
    {
      gom::SmoothOptions so;
      so.weights = s.weights;
      t0 = std::chrono::steady_clock::now();
      (void)gom::smooth_trial(model, trial, so);
      const double with = seconds_since(t0);
      t0 = std::chrono::steady_clock::now();
      (void)gom::solve_trial(model, trial);
      t_passes += with - seconds_since(t0);
    }
    KalmanOptions it3 = cv;
    it3.iterations = 3;
    t0 = std::chrono::steady_clock::now();
    const double e_it = rmse(kalman_smooth(model, markers, trial.rate, q_first, it3));
    t_iterated += seconds_since(t0);
    std::printf(
        "| %s | %.3f | **%.3f** / %.3f (alpha %g) | %.3f / %.3f (alpha %g) | %.3f / %.3f (alpha "
        "%g) | %.3f |\n",
        set, rmse(s.per_frame.q), rmse(s.trial.q), sm_best, sm_a, cv_data, cv_best, cv_a, ca_data,
        ca_best, ca_a, e_it);
  }
  const double nf = static_cast<double>(frames_timed);
  std::printf(
      "\nJoint-angle RMSE against the truth (deg, pooled over the 15 angles).\n\n"
      "Time (one thread, the three trials, %zu frames): the smoother %.1f k frames/s "
      "(per-frame solve, noise model and solve), its Gauss-Newton passes alone %.1f k "
      "frames/s; the RTS smoother on the EKF %.1f k frames/s, on the iterated EKF (3) "
      "%.1f k frames/s (the Kalman passes alone, without the per-frame solve and noise "
      "model they were tuned with).\n",
      frames_timed, nf / t_smooth / 1e3, nf / t_passes / 1e3, nf / t_kalman / 1e3,
      nf / t_iterated / 1e3);
  return 0;
}
