// gaitkin cycles ANGLES.csv --trial TRIAL.c3d [--points 101] --out cycles.csv
// [--plot cycles.svg] [--summary summary.json]: joint angles cut into gait cycles and
// normalised onto 0..100 %, with mean and SD per side, a plot and the spatiotemporal
// parameters.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>

#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/norms.hpp"
#include "gaitkin/io/svg.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/signal/cycles.hpp"
#include "gaitkin/stats/scores.hpp"

namespace gaitkin::cli {
namespace {

// The name without its side letter: "LHipAngles_X" -> "HipAngles_X".
std::string base_name(const std::string& name) {
  return column_side(name) == ColumnSide::Both ? name : name.substr(1);
}

// "HipAngles_X" -> "Hip angles X (sagittal)" for Plug-in-Gait angle names.
std::string panel_title(const std::string& base) {
  std::string t = base;
  const auto us = t.rfind('_');
  std::string axis = us == std::string::npos ? std::string() : t.substr(us + 1);
  if (us != std::string::npos) t = t.substr(0, us);
  const auto pos = t.find("Angles");
  if (pos != std::string::npos && pos > 0) t = t.substr(0, pos) + " angles";
  const char* plane = axis == "X"   ? " (sagittal)"
                      : axis == "Y" ? " (frontal)"
                      : axis == "Z" ? " (transverse)"
                                    : "";
  return t + (axis.empty() ? "" : " " + axis) +
         (base.find("Angle") != std::string::npos ? plane : "");
}

struct CyclesOptions {
  std::string angles, trial, out, plot, summary, up, norms;
  long points = 101;
};

// --norms: the GVS, the GPS per side and overall (stats/scores.hpp) of the subject's mean
// curves at the norms' points, reported on stderr too.
nlohmann::ordered_json scores_json(const std::string& norms_path, const Table& table, int first,
                                   const std::vector<GaitEvent>& events) {
  const Norms norms = io::read_norms_json(norms_path);
  const GaitProfile p = trial_gait_profile(table, first, events, norms);
  nlohmann::ordered_json j;
  j["norms"] = norms_path;
  j["points"] = norms.points;
  j["method"] = "Baker et al. 2009: GVS = RMS(subject mean - norm mean) over the points";
  nlohmann::ordered_json gvs, gps;
  for (int s = 0; s < 2; ++s) {
    nlohmann::ordered_json side;
    for (std::size_t v = 0; v < kGpsVariableCount; ++v)
      side[kGpsVariables[v]] = io::detail::json_number(p.gvs[static_cast<std::size_t>(s)][v]);
    gvs[s == 0 ? "left" : "right"] = side;
    gps[s == 0 ? "left" : "right"] =
        io::detail::json_number(p.gps_side[static_cast<std::size_t>(s)]);
  }
  gps["overall"] = io::detail::json_number(p.gps);
  j["gvs"] = gvs;
  j["gps"] = gps;
  std::fprintf(stderr, "cycles: GPS %.2f deg (left %.2f, right %.2f) against %s\n", p.gps,
               p.gps_side[0], p.gps_side[1], norms_path.c_str());
  return j;
}

int run_cycles(const CyclesOptions& a) {
  if (!a.norms.empty() && a.summary.empty())
    throw UsageError("--norms goes with --summary (the scores are written there)");
  const auto points = static_cast<std::size_t>(a.points);
  const std::string& angles_path = a.angles;
  const std::string& trial_path = a.trial;
  const std::string& out = a.out;
  const std::string outputs[] = {out, a.plot, a.summary};
  for (std::size_t i = 0; i < 3; ++i) {
    if (outputs[i].empty()) continue;
    if (outputs[i] != "-" &&
        (same_file(outputs[i], angles_path) || same_file(outputs[i], trial_path)))
      throw UsageError("an output is one of the inputs; gaitkin never overwrites its input");
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].empty() && same_file(outputs[i], outputs[j]))
        throw UsageError("--out, --plot and --summary name the same file '" + outputs[i] +
                         "': each output needs its own");
  }

  const Table table = io::read_csv_table(angles_path);
  const Trial trial = read_input(trial_path);
  // Frame numbers of the table's rows.
  const std::size_t rows = table.row_count();
  std::vector<double> frame(rows);
  if (auto fc = table.find("frame")) {
    frame = table.columns[*fc];
  } else if (auto tc = table.find("time")) {
    for (std::size_t r = 0; r < rows; ++r)
      frame[r] = trial.first_frame + std::round(table.columns[*tc][r] * trial.rate);
  } else {
    throw InvalidArgument(angles_path + ": expected a 'frame' or 'time' column");
  }
  if (rows == 0) throw InvalidArgument(angles_path + ": no rows");
  for (std::size_t r = 1; r < rows; ++r)
    if (frame[r] != frame[0] + static_cast<double>(r))
      throw InvalidArgument(angles_path + ": frames must be consecutive (row " +
                            std::to_string(r + 2) + ")");
  // The table must be the trial's: its frames overlapping the trial's and, with a time column
  // too, its clock at the trial's rate (within 1 %, and half a frame for rounded times).
  // Another trial's angles would be cut at this trial's events into curves that look plausible.
  const auto whole = [](double f) { return std::to_string(static_cast<long long>(f)); };
  const double trial_last = trial.first_frame + static_cast<double>(trial.frame_count()) - 1.0;
  if (frame.back() < trial.first_frame || frame.front() > trial_last)
    throw InvalidArgument(angles_path + ": its frames " + whole(frame.front()) + " to " +
                          whole(frame.back()) + " do not overlap " + trial_path + "'s (" +
                          whole(trial.first_frame) + " to " + whole(trial_last) +
                          "): the angles of another trial?");
  if (table.find("frame") && table.find("time") && rows > 1) {
    const std::vector<double>& time = table.column("time");
    const double span = time.back() - time.front();
    const double frames = frame.back() - frame.front();
    if (std::isfinite(span) && std::abs(span * trial.rate - frames) > 0.5 + 0.01 * frames)
      throw InvalidArgument(angles_path + ": its time column runs at " +
                            short_decimal(frames / span, 2) + " Hz, " + trial_path + " at " +
                            short_decimal(trial.rate, 2) + " Hz: the angles of another trial?");
  }
  const int first = static_cast<int>(frame[0]);
  // The angle columns: those whose name holds "Angle" when there are any (a whole trial's
  // CSV also holds markers), else every column but frame and time.
  std::vector<std::size_t> columns;
  bool any_angle = false;
  for (const std::string& n : table.names)
    any_angle = any_angle || n.find("Angle") != std::string::npos;
  for (std::size_t c = 0; c < table.column_count(); ++c)
    if (table.names[c] != "frame" && table.names[c] != "time" &&
        (!any_angle || table.names[c].find("Angle") != std::string::npos))
      columns.push_back(c);

  // Events: stored, else detected.
  EventDetectionOptions detection;
  detection.up = stated_up(a.up);
  const TrialEvents ev = trial_gait_events(trial, detection);
  if (ev.vertical) report_vertical(*ev.vertical);
  const std::vector<GaitEvent>& events = ev.events;
  const bool detected = ev.detected;
  const std::array<SideCycles, 2> curves = cut_cycles(table, columns, first, events, points);
  const std::array<std::vector<GaitCycle>, 2> cycles = {curves[0].cycles, curves[1].cycles};
  const std::vector<double> percent = linspace(0, 100, points);

  io::detail::write_output(out, [&](std::ostream& os) {
    os << "side,cycle,percent";
    for (std::size_t c : columns) os << ',' << io::detail::csv_cell(table.names[c]);
    os << '\n';
    std::string line;
    for (int s = 0; s < 2; ++s) {
      const char* side = s == 0 ? "Left" : "Right";
      auto row = [&](const std::string& cycle, std::size_t k, auto value) {
        line = std::string(side) + ',' + cycle + ',';
        io::detail::append_number(line, percent[k]);
        for (std::size_t c = 0; c < columns.size(); ++c) {
          line.push_back(',');
          io::detail::append_number(line, value(c));
        }
        os << line << '\n';
      };
      for (std::size_t n = 0; n < curves[s].curves.size(); ++n)
        for (std::size_t k = 0; k < points; ++k)
          row(std::to_string(n + 1), k, [&](std::size_t c) { return curves[s].curves[n][c][k]; });
      if (curves[s].cycles.empty()) continue;
      for (std::size_t k = 0; k < points; ++k)
        row("mean", k, [&](std::size_t c) { return curves[s].stats[c].mean[k]; });
      for (std::size_t k = 0; k < points; ++k)
        row("sd", k, [&](std::size_t c) { return curves[s].stats[c].sd[k]; });
    }
  });

  if (!a.plot.empty()) {
    io::SvgFigure fig;
    fig.title = "Gait cycles: " + io::detail::file_name_of(angles_path) + " (" +
                std::to_string(cycles[0].size()) + " left, " + std::to_string(cycles[1].size()) +
                " right cycles; mean and \u00b11 SD)";
    std::vector<std::string> bases;
    for (std::size_t c : columns) {
      const std::string b = base_name(table.names[c]);
      if (std::find(bases.begin(), bases.end(), b) == bases.end()) bases.push_back(b);
    }
    // The clinical rows first (pelvis, hip, knee, ankle, foot progression; X, Y, Z within
    // each), then the rest in the file's order.
    const auto rank = [](const std::string& b) {
      static const char* const rows[] = {"PelvisAngles", "HipAngles", "KneeAngles", "AnkleAngles",
                                         "FootProgressAngles"};
      for (int r = 0; r < 5; ++r)
        if (b.rfind(rows[r], 0) == 0 && b.size() == std::strlen(rows[r]) + 2) return r;
      return 5;
    };
    std::stable_sort(bases.begin(), bases.end(),
                     [&](const std::string& x, const std::string& y) { return rank(x) < rank(y); });
    for (const std::string& b : bases) {
      io::SvgPanel p;
      p.title = panel_title(b);
      p.x_label = "Gait cycle (%)";
      p.y_label = b.find("Angle") != std::string::npos ? "Angle (deg)" : "Value";
      p.x_min = 0;
      p.x_max = 100;
      for (int s = 0; s < 2; ++s) {
        if (curves[s].cycles.empty()) continue;
        for (std::size_t k = 0; k < columns.size(); ++k) {
          const std::string& name = table.names[columns[k]];
          const ColumnSide cs = column_side(name);
          if (base_name(name) != b ||
              !(cs == ColumnSide::Both || (cs == ColumnSide::Left) == (s == 0)))
            continue;
          io::SvgSeries ser;
          ser.label = s == 0 ? "Left (mean \u00b1 1 SD)" : "Right (mean \u00b1 1 SD)";
          ser.colour = s == 0 ? "#d62728" : "#2ca02c";
          ser.x = percent;
          ser.y = curves[s].stats[k].mean;
          for (std::size_t i = 0; i < points; ++i) {
            const double sd =
                std::isfinite(curves[s].stats[k].sd[i]) ? curves[s].stats[k].sd[i] : 0.0;
            ser.band_low.push_back(ser.y[i] - sd);
            ser.band_high.push_back(ser.y[i] + sd);
          }
          p.series.push_back(ser);
        }
      }
      // No flat panels: a variable constant over every cycle of both sides (Plug-in-Gait's
      // AbsAnkleAngle Y and Z are 0 by definition) says nothing.
      bool varies = false;
      for (const io::SvgSeries& ser : p.series) {
        double lo = INFINITY, hi = -INFINITY;
        for (double v : ser.y)
          if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
          }
        varies = varies || (hi - lo > 1e-9 * std::max(1.0, std::fabs(hi)));
      }
      if (varies) fig.panels.push_back(p);
    }
    io::write_svg(a.plot, fig);
  }

  if (!a.summary.empty()) {
    const Spatiotemporal st = spatiotemporal(trial, events, detection);
    auto params = [](const SpatiotemporalCycle& c) {
      nlohmann::ordered_json j;
      auto put = [&](const char* k, double v) {
        if (std::isfinite(v))
          j[k] = v;
        else
          j[k] = nullptr;
      };
      put("start_frame", c.start_frame);
      put("end_frame", c.end_frame);
      for (const auto& [name, member] : spatiotemporal_parameters()) put(name, c.*member);
      return j;
    };
    nlohmann::ordered_json j;
    j["trial"] = trial_path;
    j["angles"] = angles_path;
    j["events"] = detected ? "detected (Zeni et al. 2008)" : "stored (C3D EVENT group)";
    j["progression"] = {st.progression.x(), st.progression.y(), st.progression.z()};
    j["points_per_cycle"] = points;
    for (int s = 0; s < 2; ++s) {
      const SpatiotemporalSide& side = s == 0 ? st.left : st.right;
      nlohmann::ordered_json sj;
      sj["foot_marker"] = s == 0 ? st.left_marker : st.right_marker;
      sj["cycles"] = nlohmann::ordered_json::array();
      for (const auto& c : side.cycles) sj["cycles"].push_back(params(c));
      nlohmann::ordered_json m = params(side.mean);
      m.erase("start_frame");
      m.erase("end_frame");
      sj["mean"] = m;
      j[s == 0 ? "left" : "right"] = sj;
    }
    if (!a.norms.empty()) j["scores"] = scores_json(a.norms, table, first, events);
    const std::string text = j.dump(2) + "\n";
    io::detail::write_output(a.summary, [&](std::ostream& os) { os << text; });
  }
  std::fprintf(
      stderr, "cycles: %zu left and %zu right cycles (%s events), %zu columns, %zu points\n",
      cycles[0].size(), cycles[1].size(), detected ? "detected" : "stored", columns.size(), points);
  return 0;
}

}  // namespace

Command add_cycles(CLI::App& app) {
  auto o = std::make_shared<CyclesOptions>();
  CLI::App* sub = add_command(
      app, "cycles",
      "cut angles into gait cycles: normalised curves, mean/SD, plot, spatiotemporal",
      "gaitkin cycles ANGLES.csv --trial TRIAL.c3d [--points 101] -o|--out cycles.csv\n"
      "                      [--plot cycles.svg] [--summary summary.json] [--up AXIS]",
      "Cuts the angle columns (names holding 'Angle' if any, else all) of ANGLES.csv (gaitkin's\n"
      "CSV layout with a frame column, e.g. from gaitkin convert, or a Vicon Nexus export) into\n"
      "the gait cycles of TRIAL (its stored events, or detected ones when it stores none) and\n"
      "normalises each cycle onto --points evenly spaced points. Columns starting with L are\n"
      "cut by left cycles, R by right cycles, others by both.\n");
  add_input(sub, "ANGLES.csv", o->angles, "the angles: a CSV with a frame column");
  sub->add_option("--trial", o->trial, "the trial whose events cut the cycles")
      ->required()
      ->type_name("TRIAL.c3d")
      ->check(existing_file());
  sub->add_option("--points", o->points, "points per cycle (default 101: 1 % steps; 51: 2 %)")
      ->type_name("N")
      ->check(whole_number(2, 100000));
  add_out(sub, o->out, "cycles.csv",
          "long CSV: side,cycle,percent then the angle columns, cycles numbered from 1, then\n"
          "rows whose cycle is 'mean' and 'sd'",
          {}, true)
      ->required();
  sub->add_option("--plot", o->plot,
                  "an SVG, one panel per angle (mean and +/-1 SD band; left red, right green as\n"
                  "Vicon does)")
      ->type_name("cycles.svg")
      ->check(output_path({}, false));
  sub->add_option("--summary", o->summary,
                  "the spatiotemporal parameters per side and cycle and their means, as JSON")
      ->type_name("summary.json")
      ->check(output_path({}, true));
  sub->add_option("--norms", o->norms,
                  "normative data (gaitkin norms): the GVS and GPS (Baker 2009) in --summary")
      ->type_name("norms.json")
      ->check(existing_file());
  add_up(sub, o->up);
  return {sub, [o] { return run_cycles(*o); }};
}

}  // namespace gaitkin::cli
