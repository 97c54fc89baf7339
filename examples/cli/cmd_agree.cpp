// gaitkin agree REFERENCE TEST: agreement statistics of two systems' angles, column by
// column (Pearson r, Lin's CCC, ICC(A,1), ICC(C,1) with 95 % intervals, RMSE, Bland-Altman),
// with the average row the thesis's tables end with.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/io/c3d.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/detail/file.hpp"
#include "gaitkin/io/svg.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/stats/agreement.hpp"

namespace gaitkin::cli {
namespace {

// A table from a gaitkin CSV, a Vicon Nexus CSV export or a C3D's points.
Table read_angle_table(const std::string& path) {
  if (io::format_from_path(path) == io::TrialFormat::C3d)
    return table_from_trial(io::read_c3d(path));
  if (io::format_from_path(path) == io::TrialFormat::Csv) return io::read_csv_table(path);
  throw InvalidArgument("'" + path + "': expected a .csv or .c3d file of angles");
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

nlohmann::ordered_json number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json row_json(const AgreementRow& r) {
  const stats::Agreement& a = r.stats;
  return {{"column", r.column},
          {"n", a.n},
          {"pearson_r", number(a.pearson.value)},
          {"pearson_lo", number(a.pearson.lo)},
          {"pearson_hi", number(a.pearson.hi)},
          {"ccc", number(a.ccc.value)},
          {"ccc_lo", number(a.ccc.lo)},
          {"ccc_hi", number(a.ccc.hi)},
          {"icc_agreement", number(a.icc_agreement.value)},
          {"icc_agreement_lo", number(a.icc_agreement.lo)},
          {"icc_agreement_hi", number(a.icc_agreement.hi)},
          {"icc_consistency", number(a.icc_consistency.value)},
          {"icc_consistency_lo", number(a.icc_consistency.lo)},
          {"icc_consistency_hi", number(a.icc_consistency.hi)},
          {"rmse", number(a.rmse)},
          {"bias", number(a.bland_altman.bias)},
          {"loa_lo", number(a.bland_altman.loa_lo)},
          {"loa_hi", number(a.bland_altman.loa_hi)}};
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
std::string with_ci(const stats::Estimate& e) {
  if (!std::isfinite(e.value)) return "-";
  return fixed(e.value, 3) + " [" + fixed(e.lo, 3) + ", " + fixed(e.hi, 3) + "]";
}
std::string small(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, std::abs(v) < 0.01 && v != 0.0 ? "%.2e" : "%.3f", v);
  return buf;
}

void print_markdown(std::ostream& out, const std::vector<AgreementRow>& rows,
                    const AgreementRow& avg) {
  out << "| column | N | r [95% CI] | CCC [95% CI] | ICC(A,1) [95% CI] | ICC(C,1) [95% CI] | RMSE "
         "| bias "
         "| limits of agreement |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
  auto line = [&](const AgreementRow& r) {
    const stats::Agreement& a = r.stats;
    out << "| " << r.column << " | " << a.n << " | " << with_ci(a.pearson) << " | "
        << with_ci(a.ccc) << " | " << with_ci(a.icc_agreement) << " | "
        << with_ci(a.icc_consistency) << " | " << small(a.rmse) << " | "
        << small(a.bland_altman.bias) << " | " << small(a.bland_altman.loa_lo) << " to "
        << small(a.bland_altman.loa_hi) << " |\n";
  };
  for (const AgreementRow& r : rows) line(r);
  line(avg);
}

// Writes `panel` alone as the figure `title` of width x height pixels.
void write_one_panel(const std::string& path, const std::string& title, double width, double height,
                     io::SvgPanel panel) {
  io::SvgFigure f;
  f.title = title;
  f.columns = 1;
  f.panel_width = width;
  f.panel_height = height;
  f.panels.push_back(std::move(panel));
  io::write_svg(path, f);
}

// DIR/<column>_overlay.svg (both curves) and DIR/<column>_bland_altman.svg.
void write_plots(const std::string& dir, const AgreementRow& r, const std::string& ref_name,
                 const std::string& test_name) {
  const std::size_t n = r.reference.size();
  std::vector<double> x = r.time;
  std::string x_label = "Time (s)";
  if (x.size() != n) {
    x.resize(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = static_cast<double>(i);
    x_label = "Sample";
  }
  io::SvgPanel p;
  p.title = r.column;
  p.x_label = x_label;
  p.y_label = "Value (deg for angles)";
  p.series.push_back({"reference " + ref_name, "#000000", x, r.reference, {}, {}, false, false});
  p.series.push_back({"test " + test_name, "#d62728", x, r.test, {}, {}, true, false});
  write_one_panel(dir + "/" + r.column + "_overlay.svg", r.column + ": reference and test", 720,
                  320, std::move(p));

  std::vector<double> mean(n), diff(n);
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    mean[i] = 0.5 * (r.reference[i] + r.test[i]);
    diff[i] = r.test[i] - r.reference[i];
    if (std::isfinite(mean[i]) && std::isfinite(diff[i])) {
      lo = std::min(lo, mean[i]);
      hi = std::max(hi, mean[i]);
    }
  }
  io::SvgPanel q;
  q.title = r.column;
  q.x_label = "Mean of reference and test";
  q.y_label = "Test - reference";
  q.series.push_back(
      {"n = " + std::to_string(r.stats.n), "#1f77b4", mean, diff, {}, {}, false, true});
  const stats::BlandAltman& b = r.stats.bland_altman;
  if (std::isfinite(lo) && std::isfinite(b.bias)) {
    const std::vector<double> span{lo, hi};
    q.series.push_back(
        {"bias " + small(b.bias), "#000000", span, {b.bias, b.bias}, {}, {}, false, false});
    q.series.push_back({"95% limits", "#d62728", span, {b.loa_lo, b.loa_lo}, {}, {}, true, false});
    q.series.push_back({"95% limits", "#d62728", span, {b.loa_hi, b.loa_hi}, {}, {}, true, false});
  }
  write_one_panel(dir + "/" + r.column + "_bland_altman.svg", r.column + ": Bland-Altman", 640, 380,
                  std::move(q));
}

struct AgreeOptions {
  std::string reference, test, columns, format = "md", plot;
  long resample = 0;
  double offset_s = 0;
};

int run_agree(const AgreeOptions& a) {
  AgreementOptions o;
  if (!a.columns.empty()) o.columns = split_commas(a.columns);
  if (a.resample > 0) o.resample = static_cast<std::size_t>(a.resample);
  o.offset_s = a.offset_s;

  const Table ref = read_angle_table(a.reference);
  const Table test = read_angle_table(a.test);
  const std::vector<AgreementRow> rows = compare_tables(ref, test, o);
  const AgreementRow avg = average_row(rows);
  if (!a.plot.empty()) {
    const std::string& dir = a.plot;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw IoError(dir, "cannot create the plot folder: " + ec.message());
    const std::string ref_name = std::filesystem::path(a.reference).filename().string();
    const std::string test_name = std::filesystem::path(a.test).filename().string();
    for (const AgreementRow& r : rows) write_plots(dir, r, ref_name, test_name);
  }

  const std::string& format = a.format;
  if (format == "json") {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const AgreementRow& r : rows) out.push_back(row_json(r));
    out.push_back(row_json(avg));
    std::cout << out.dump(2) << "\n";
  } else if (format == "csv") {
    const nlohmann::ordered_json first = row_json(avg);
    std::vector<std::string> keys;
    for (auto it = first.begin(); it != first.end(); ++it) keys.push_back(it.key());
    std::cout << "column";
    for (std::size_t k = 1; k < keys.size(); ++k) std::cout << "," << keys[k];
    std::cout << "\n";
    auto line = [&](const AgreementRow& r) {
      const nlohmann::ordered_json j = row_json(r);
      std::cout << r.column;
      for (std::size_t k = 1; k < keys.size(); ++k) {
        std::cout << ",";
        const auto& v = j[keys[k]];
        if (!v.is_null()) {
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
          std::cout << buf;
        }
      }
      std::cout << "\n";
    };
    for (const AgreementRow& r : rows) line(r);
    line(avg);
  } else {
    print_markdown(std::cout, rows, avg);
  }
  return 0;
}

}  // namespace

Command add_agree(CLI::App& app) {
  auto o = std::make_shared<AgreeOptions>();
  CLI::App* sub = add_command(
      app, "agree", "agreement statistics of two systems' angles (r, CCC, ICC, RMSE, Bland-Altman)",
      "gaitkin agree REFERENCE TEST [--columns LHipAngles_X,...] [--resample N]\n"
      "                     [--offset SECONDS] [--format md|csv|json] [--plot DIR]",
      "Agreement of a test system with a reference, column by column: N, Pearson r, Lin's CCC,\n"
      "ICC(A,1) and ICC(C,1) with 95 % intervals, RMSE, bias (mean TEST - REF) and Bland-Altman\n"
      "limits, then the average over the columns. Inputs: gaitkin CSV, Vicon Nexus CSV export\n"
      "or C3D; columns pair by name without the subject prefix (Test:LHipAngles X is\n"
      "LHipAngles_X). Without --resample the rows pair one to one.\n");
  add_input(sub, "REFERENCE", o->reference, "the reference system's angles: .csv or .c3d");
  add_input(sub, "TEST", o->test, "the test system's angles: .csv or .c3d");
  sub->add_option("--columns", o->columns,
                  "the columns to compare (default: every column both files have but frame and "
                  "time)")
      ->type_name("LHipAngles_X,...");
  sub->add_option("--resample", o->resample,
                  "put both on N evenly spaced times over their common range (cubic splines)")
      ->type_name("N")
      ->check(whole_number(2, 10000000));
  CLI::Option* offset =
      sub->add_option("--offset", o->offset_s, "seconds added to TEST's times (with --resample)")
          ->type_name("SECONDS")
          ->check(finite_number());
  sub->add_option("--format", o->format, "Markdown (default), CSV or JSON")
      ->type_name("md|csv|json")
      ->check(one_of({"md", "csv", "json"}));
  sub->add_option("--plot", o->plot,
                  "write DIR/<column>_overlay.svg and DIR/<column>_bland_altman.svg (DIR is "
                  "created if missing)")
      ->type_name("DIR");
  return {sub, [o, offset] {
            if (offset->count() && o->resample == 0)
              throw UsageError("--offset goes with --resample (rows pair one to one without it)");
            return run_agree(*o);
          }};
}

}  // namespace gaitkin::cli
