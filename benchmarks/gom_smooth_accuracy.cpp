// Accuracy, not speed: the tables of docs/gom.md "Smoothing". On the synthetic trials with
// truth (tests/data/synthetic: noisy, noisy_light, cluster) and on `noisy` with gaps, the RMSE
// against the truth of each joint coordinate for: per-frame GOM on the raw markers, on markers
// low-passed at 6 Hz (zero lag, design order 2), per-frame GOM followed by the same filter on
// the coordinates, or by each coordinate's own cut-off from Winter's residual analysis, and the
// smoother with its automatic weights (gom::smooth_trial). Then the sensitivity of the
// automatic weights to their two constants. Prints Markdown; about 20 s.
//
// usage: gom_smooth_accuracy [DATA_DIR]   (default: the source tree's tests/data)
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gaitkin/gom/smooth.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/model_json.hpp"
#include "support/smooth_baselines.hpp"

using namespace gaitkin;

namespace {

const char* const kNames[] = {"per-frame", "markers 6 Hz", "angles 6 Hz", "angles Winter",
                              "smoothed"};

struct Row {
  std::vector<double> q[5];  // per method, frames x n
};

Row solve_all(const gom::Model& model, const Trial& trial, const gom::SmoothOptions& opt) {
  Row r;
  const std::size_t n = static_cast<std::size_t>(model.dof_count());
  const gom::SmoothResult s = gom::smooth_trial(model, trial, opt);
  r.q[0] = s.per_frame.q;
  r.q[1] = gom::solve_trial(model, test::lowpass_markers(trial, 6.0)).q;
  r.q[2] = test::lowpass_coordinates(s.per_frame.q, n, trial.rate, 6.0);
  r.q[3] = test::lowpass_coordinates(s.per_frame.q, n, trial.rate, 0.0);
  r.q[4] = s.trial.q;
  return r;
}

template <typename Use>
void print_table(const std::string& title, const gom::Model& model, const Row& r,
                 const Table& truth, Use use) {
  std::printf("\n**%s** (RMSE against the truth: degrees; pelvis translations mm)\n\n",
              title.c_str());
  std::printf("| coordinate |");
  for (const char* name : kNames) std::printf(" %s |", name);
  std::printf("\n|---|---|---|---|---|---|\n");
  for (int k = 0; k < model.dof_count(); ++k) {
    std::printf("| %s |", model.coordinate_names()[k].c_str());
    for (const std::vector<double>& q : r.q)
      std::printf(" %.2f |", test::coordinate_rmse(model, q, k, truth, use));
    std::printf("\n");
  }
  double best = 1e300;
  std::printf("| **all angles** |");
  for (int m = 0; m < 5; ++m) {
    const double e = test::angle_rmse(model, r.q[m], truth, use);
    if (m < 3) best = std::min(best, e);
    std::printf(" **%.3f** |", e);
  }
  const double smooth = test::angle_rmse(model, r.q[4], truth, use);
  const double winter = test::angle_rmse(model, r.q[3], truth, use);
  if (std::isfinite(best))
    std::printf(
        "\n\nSmoothed: %.1f %% below the best of the first three, %.1f %% below Winter's.\n",
        100.0 * (1.0 - smooth / best), 100.0 * (1.0 - smooth / winter));
  else
    std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir =
      (argc > 1 ? std::string(argv[1]) : std::string(GAITKIN_TEST_DATA_DIR)) + "/synthetic/";
  auto every = [](std::size_t) { return true; };
  for (const char* set : {"noisy", "noisy_light", "cluster"}) {
    const gom::Model model = io::read_model_json(dir + set + "/model.json");
    const Trial trial = io::read_csv(dir + set + "/markers.csv");
    const Table truth = io::read_csv_table(dir + set + "/truth.csv");
    print_table(set, model, solve_all(model, trial, {}), truth, every);
  }
  // Gaps: the test's (tests/test_gom_smooth.cpp), feet without markers for 0.1-0.5 s.
  {
    const gom::Model model = io::read_model_json(dir + "noisy/model.json");
    const std::vector<test::MarkerGap> gaps = {
        {"LHEE", 100, 110}, {"LTOE", 100, 110}, {"RHEE", 250, 280}, {"RTOE", 250, 280},
        {"LHEE", 260, 300}, {"LTOE", 260, 300}, {"LTHI", 250, 300}, {"LHEE", 500, 550},
        {"LTOE", 500, 550}, {"*", 700, 710},    {"RHEE", 850, 900}, {"RTOE", 850, 900}};
    const Trial trial = test::with_gaps(io::read_csv(dir + "noisy/markers.csv"), gaps);
    const Table truth = io::read_csv_table(dir + "noisy/truth.csv");
    std::vector<unsigned char> in_gap(trial.frame_count(), 0);
    for (const test::MarkerGap& g : gaps)
      if (g.marker != "LTHI")
        for (std::size_t f = g.from; f < g.to; ++f) in_gap[f] = 1;
    const Row r = solve_all(model, trial, {});
    print_table("noisy with gaps, frames outside the gaps", model, r, truth,
                [&](std::size_t f) { return !in_gap[f]; });
    print_table("noisy with gaps, frames inside the gaps (only the smoother has angles there)",
                model, r, truth, [&](std::size_t f) { return in_gap[f] != 0; });
  }
  // Sensitivity of the automatic weights to their constants.
  std::printf("\n**Automatic weights: their two constants** (all angles, RMSE in degrees)\n\n");
  std::printf("| signal_cutoff_hz | signal_floor | noisy | noisy_light | cluster |\n");
  std::printf("|---|---|---|---|---|\n");
  for (double cutoff : {4.0, 5.0, 6.0, 8.0})
    for (double floor : {0.01, 0.02, 0.05}) {
      std::printf("| %.0f | %.2f |", cutoff, floor);
      for (const char* set : {"noisy", "noisy_light", "cluster"}) {
        const gom::Model model = io::read_model_json(dir + set + "/model.json");
        const Trial trial = io::read_csv(dir + set + "/markers.csv");
        const Table truth = io::read_csv_table(dir + set + "/truth.csv");
        gom::SmoothOptions opt;
        opt.signal_cutoff_hz = cutoff;
        opt.signal_floor = floor;
        std::printf(" %.3f |", test::angle_rmse(model, gom::smooth_trial(model, trial, opt).trial.q,
                                                truth, every));
      }
      std::printf("\n");
    }
  return 0;
}
