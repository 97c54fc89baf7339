// gom_synthetic: global optimisation with joint constraints (Lu & O'Connor 1999) on a trial CSV
// with a model JSON, e.g. the shared synthetic data set (tests/data/synthetic/<set>/). Writes
// the joint coordinates as CSV (`frame,time,<joint>_<coordinate>,...`, degrees and mm) and
// prints on stderr
//
//     solve: N frames in T s (F frames/s, I iterations/frame, C mean cost)
//
// It shows the gom path end to end: io::read_model_json, io::read_csv, gom::solve_trial
// (analytic solver, threads, warm starts), gom::coordinate_table, io::write_csv. With --truth
// it also compares with a truth.csv of the same columns and exits non-zero when an RMS error
// exceeds --max-rmse (degrees or mm), which is how ctest runs it.
//
// usage: gom_synthetic MARKERS.csv MODEL.json [-o OUT.csv] [--threads N] [--ceres]
//                      [--truth TRUTH.csv --max-rmse X]
#include <gaitkin/gom/batch.hpp>
#include <gaitkin/gom/residuals.hpp>  // --ceres
#include <gaitkin/io/csv.hpp>
#include <gaitkin/io/model_json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  std::string markers, model_path, out = "-", truth_path;
  int threads = 1;
  double max_rmse = -1.0;
  bool ceres = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "-o" && has_value)
      out = argv[++i];
    else if (a == "--threads" && has_value)
      threads = std::atoi(argv[++i]);
    else if (a == "--truth" && has_value)
      truth_path = argv[++i];
    else if (a == "--max-rmse" && has_value)
      max_rmse = std::atof(argv[++i]);
    else if (a == "--ceres")
      ceres = true;
    else if (markers.empty() && a[0] != '-')
      markers = a;
    else if (model_path.empty() && a[0] != '-')
      model_path = a;
    else {
      std::fprintf(stderr,
                   "usage: gom_synthetic MARKERS.csv MODEL.json [-o OUT.csv] [--threads N] "
                   "[--ceres] [--truth TRUTH.csv --max-rmse X]\n");
      return 2;
    }
  }
  if (markers.empty() || model_path.empty()) {
    std::fprintf(stderr, "gom_synthetic: expected MARKERS.csv and MODEL.json\n");
    return 2;
  }
  try {
    const gaitkin::gom::Model model = gaitkin::io::read_model_json(model_path);
    const gaitkin::Trial trial = gaitkin::io::read_csv(markers);
    gaitkin::gom::BatchOptions opt;
    opt.threads = threads;
    opt.method = ceres ? gaitkin::gom::Method::Ceres : gaitkin::gom::Method::Analytic;
    const auto t0 = std::chrono::steady_clock::now();
    const gaitkin::gom::TrialResult r = gaitkin::gom::solve_trial(model, trial, opt);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const gaitkin::Table table = gaitkin::gom::coordinate_table(model, r, trial);
    gaitkin::io::write_csv(out, table);
    const double frames = static_cast<double>(r.frame_count);
    std::fprintf(stderr,
                 "solve: %zu frames in %.3f s (%.0f frames/s, %.2f iterations/frame, %.4g mean "
                 "cost)\n",
                 r.frame_count, secs, frames / secs,
                 static_cast<double>(r.total_iterations()) / frames, r.mean_cost());
    if (truth_path.empty()) return 0;
    const gaitkin::Table truth = gaitkin::io::read_csv_table(truth_path);
    int bad = 0;
    for (std::size_t c = 2; c < table.column_count(); ++c) {
      const std::string& name = table.names[c];
      const std::vector<double>& t = truth.column(name);
      double se = 0.0;
      for (std::size_t f = 0; f < table.row_count(); ++f)
        se += std::pow(table.columns[c][f] - t[f], 2);
      const double rmse = std::sqrt(se / static_cast<double>(table.row_count()));
      std::fprintf(stderr, "rmse %-14s %.3g\n", name.c_str(), rmse);
      if (max_rmse >= 0.0 && !(rmse <= max_rmse)) ++bad;
    }
    if (bad) {
      std::fprintf(stderr, "gom_synthetic: %d coordinates above --max-rmse %g\n", bad, max_rmse);
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gom_synthetic: %s\n", e.what());
    return 1;
  }
}
