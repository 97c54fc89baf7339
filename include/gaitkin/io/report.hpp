/// @file io/report.hpp
/// The clinical gait report as one self-contained HTML page (docs/report.md, "The report"):
/// inline SVG and CSS only (no script, font or image from anywhere else), readable on a laptop
/// screen and printable to A4 (print CSS, a page break before each section). Sections: the
/// kinematics in the clinical layout (rows pelvis, hip, knee, ankle, foot progression; columns
/// sagittal, frontal, transverse; left red, right green; each cycle thin, the side's mean thick;
/// the normative band grey; each side's mean foot off as a dashed vertical line), the kinetics
/// and the upper body when a trial has them, the spatiotemporal parameters against the norms
/// (flagged outside 2 SD), the Gait Profile Score and the Movement Analysis Profile, the
/// events, and the data quality.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "gaitkin/io/detail/text.hpp"
#include "gaitkin/io/svg.hpp"
#include "gaitkin/signal/cycle_types.hpp"
#include "gaitkin/signal/spline.hpp"
#include "gaitkin/stats/norms.hpp"
#include "gaitkin/stats/scores.hpp"

namespace gaitkin::io {

/// One trial of a report, as the caller computed it.
struct ReportTrial {
  std::string name;  ///< file name shown
  std::size_t frames = 0;
  double rate = 0;
  int first_frame = 1;
  std::string events_source;  ///< "stored" or "detected"
  std::vector<GaitEvent> events;
  std::vector<std::string> columns;  ///< the columns cut into cycles, with their side letter
  std::array<SideCycles, 2> cycles;  ///< cut_cycles() of `columns` at the report's points
  Spatiotemporal spatiotemporal;
  /// Markers with missing frames before any gap filling: (label, frames missing, frames filled)
  std::vector<std::tuple<std::string, std::size_t, std::size_t>> gaps;
  std::size_t frames_without_angles = 0;  ///< frames where a lower-body angle is NaN
  std::vector<std::string> notes;         ///< what was left out of this trial and why
  /// With global optimisation: per model marker, the RMS of its residual distance (mm)
  std::vector<std::pair<std::string, double>> marker_residual_rms_mm;
};

/// How the cycles of a side are drawn.
enum class ReportCurves {
  Cycles,  ///< every cycle thin, the visit's mean thick
  MeanSd,  ///< the visit's mean thick and a band of +/- 1 SD in the side's colour
};

/// What a report shows.
struct ReportData {
  std::string title = "Gait analysis report";
  std::string subject;       ///< subject file or name
  std::string generated_by;  ///< "gaitkin 0.1.0, 2026-12-21"
  std::string command_line;  ///< the exact command line (empty: not shown)
  bool anonymised = false;   ///< the subject's name and file paths were left out
  ReportCurves curves = ReportCurves::Cycles;
  std::string method = "Plug-in-Gait";  ///< how the angles were computed (named in the header)
  std::size_t points = 51;
  std::vector<ReportTrial> trials;
  std::optional<Norms> norms;
  std::optional<GaitProfile> scores;  ///< the visit's mean curves against the norms
};

namespace detail {

struct ClinicalPanel {
  const char* variable;  ///< side-free column name
  const char* title;
  const char* axis;  ///< the positive direction in clinical words
};

// The clinical layout, row by row (docs/conventions.md: Plug-in-Gait's signs).
inline const std::array<ClinicalPanel, 13>& clinical_panels() {
  static const std::array<ClinicalPanel, 13> p = {{
      {"PelvisAngles_X", "Pelvic tilt", "Anterior (+) / posterior (-) (deg)"},
      {"PelvisAngles_Y", "Pelvic obliquity", "Up (+) / down (-) (deg)"},
      {"PelvisAngles_Z", "Pelvic rotation", "Internal (+) / external (-) (deg)"},
      {"HipAngles_X", "Hip flexion", "Flexion (+) / extension (-) (deg)"},
      {"HipAngles_Y", "Hip adduction", "Adduction (+) / abduction (-) (deg)"},
      {"HipAngles_Z", "Hip rotation", "Internal (+) / external (-) (deg)"},
      {"KneeAngles_X", "Knee flexion", "Flexion (+) / extension (-) (deg)"},
      {"KneeAngles_Y", "Knee varus", "Varus (+) / valgus (-) (deg)"},
      {"KneeAngles_Z", "Knee rotation", "Internal (+) / external (-) (deg)"},
      {"AnkleAngles_X", "Ankle dorsiflexion", "Dorsi (+) / plantar (-) flexion (deg)"},
      {"AnkleAngles_Y", "Ankle inversion", "Inversion (+) / eversion (-) (deg)"},
      {"AnkleAngles_Z", "Ankle rotation", "Internal (+) / external (-) (deg)"},
      {"FootProgressAngles_Z", "Foot progression", "Internal (+) / external (-) (deg)"},
  }};
  return p;
}

// The kinetic panels (Plug-in-Gait's internal moments of the proximal segment on the distal,
// in the distal segment, per kg; the joint's total power in Z), row by row: hip, knee, ankle;
// columns sagittal moment, frontal moment, power. The sign words follow Vicon's data
// (docs/report.md, "Kinetics").
inline const std::array<ClinicalPanel, 9>& kinetic_panels() {
  static const std::array<ClinicalPanel, 9> p = {{
      {"HipMoment_X", "Hip moment, sagittal", "Extensor (+) / flexor (-) (N.mm/kg)"},
      {"HipMoment_Y", "Hip moment, frontal", "Abductor (+) / adductor (-) (N.mm/kg)"},
      {"HipPower_Z", "Hip power", "Generation (+) / absorption (-) (W/kg)"},
      {"KneeMoment_X", "Knee moment, sagittal", "Extensor (+) / flexor (-) (N.mm/kg)"},
      {"KneeMoment_Y", "Knee moment, frontal", "Abductor (+) / adductor (-) (N.mm/kg)"},
      {"KneePower_Z", "Knee power", "Generation (+) / absorption (-) (W/kg)"},
      {"AnkleMoment_X", "Ankle moment, sagittal", "Plantarflexor (+) / dorsiflexor (-) (N.mm/kg)"},
      {"AnkleMoment_Y", "Ankle moment, frontal", "Plug-in-Gait Y (N.mm/kg)"},
      {"AnklePower_Z", "Ankle power", "Generation (+) / absorption (-) (W/kg)"},
  }};
  return p;
}

// The upper-body panels (Plug-in-Gait's full body; signs as docs/conventions.md tabulates
// them), row by row: head, thorax, spine, shoulder, elbow and wrist.
inline const std::array<ClinicalPanel, 14>& upper_body_panels() {
  static const std::array<ClinicalPanel, 14> p = {{
      {"HeadAngles_X", "Head tilt", "Nose up (+) / down (-) (deg)"},
      {"HeadAngles_Y", "Head obliquity", "Plug-in-Gait Y (deg)"},
      {"HeadAngles_Z", "Head rotation", "Plug-in-Gait Z (deg)"},
      {"ThoraxAngles_X", "Thorax tilt", "Forward (+) / backward (-) (deg)"},
      {"ThoraxAngles_Y", "Thorax obliquity", "Plug-in-Gait Y (deg)"},
      {"ThoraxAngles_Z", "Thorax rotation", "Plug-in-Gait Z (deg)"},
      {"SpineAngles_X", "Spine flexion", "Plug-in-Gait X (deg)"},
      {"SpineAngles_Y", "Spine lateral flexion", "Plug-in-Gait Y (deg)"},
      {"SpineAngles_Z", "Spine rotation", "Plug-in-Gait Z (deg)"},
      {"ShoulderAngles_X", "Shoulder flexion", "Flexion (+) / extension (-) (deg)"},
      {"ShoulderAngles_Y", "Shoulder abduction", "Plug-in-Gait Y (deg)"},
      {"ShoulderAngles_Z", "Shoulder rotation", "Plug-in-Gait Z (deg)"},
      {"ElbowAngles_X", "Elbow flexion", "Flexion (+) / extension (-) (deg)"},
      {"WristAngles_X", "Wrist flexion", "Plug-in-Gait X (deg)"},
  }};
  return p;
}

inline const char* const kSideColour[2] = {"#d62728", "#2ca02c"};  // Vicon: left red, right green

inline std::string html_escape(const std::string& s) { return xml_escape(s); }

inline std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "&ndash;";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// Each side's mean foot off (% of the cycle) over the trials' cycles that have one.
inline std::array<double, 2> mean_foot_off(const ReportData& d) {
  std::array<double, 2> out{};
  for (int s = 0; s < 2; ++s) {
    double sum = 0;
    int n = 0;
    for (const ReportTrial& t : d.trials)
      for (const GaitCycle& c : t.cycles[static_cast<std::size_t>(s)].cycles)
        if (std::isfinite(c.foot_off_frame) && c.end_frame > c.start_frame) {
          sum += 100.0 * (c.foot_off_frame - c.start_frame) / (c.end_frame - c.start_frame);
          ++n;
        }
    out[static_cast<std::size_t>(s)] = n ? sum / n : std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

// The panel of one clinical variable: every cycle of every trial thin and the visit's mean
// thick (or the mean and a +/- 1 SD band), the norm band; empty (no series) when no trial has
// a value.
inline SvgPanel clinical_panel(const ReportData& d, const ClinicalPanel& cp,
                               const std::array<double, 2>& foot_off) {
  SvgPanel p;
  p.title = cp.title;
  p.x_label = "Gait cycle (%)";
  p.y_label = cp.axis;
  p.x_min = 0;
  p.x_max = 100;
  const std::vector<double> pct = linspace(0, 100, d.points);
  double lo = INFINITY, hi = -INFINITY;
  bool any = false;
  if (d.norms) {
    if (const NormCurve* n = d.norms->find(cp.variable)) {
      SvgSeries band;
      band.label = "Normal (mean \u00b1 1 SD)";
      band.colour = "#7f7f7f";
      band.x = pct;
      for (std::size_t k = 0; k < n->mean.size() && k < pct.size(); ++k) {
        band.band_low.push_back(n->mean[k] - n->sd[k]);
        band.band_high.push_back(n->mean[k] + n->sd[k]);
      }
      band.band_low.resize(pct.size(), std::numeric_limits<double>::quiet_NaN());
      band.band_high.resize(pct.size(), std::numeric_limits<double>::quiet_NaN());
      p.series.push_back(band);
    }
  }
  for (int s = 0; s < 2; ++s) {
    const std::string column = std::string(s == 0 ? "L" : "R") + cp.variable;
    std::vector<std::vector<double>> all;
    for (const ReportTrial& t : d.trials) {
      const auto it = std::find(t.columns.begin(), t.columns.end(), column);
      if (it == t.columns.end()) continue;
      const std::size_t k = static_cast<std::size_t>(it - t.columns.begin());
      for (const auto& cyc : t.cycles[static_cast<std::size_t>(s)].curves) {
        bool finite = false;
        for (double v : cyc[k]) finite = finite || std::isfinite(v);
        if (!finite) continue;  // e.g. a cycle's moments without a plate
        all.push_back(cyc[k]);
        for (double v : cyc[k])
          if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            any = true;
          }
        if (d.curves == ReportCurves::MeanSd) continue;
        SvgSeries line;
        line.colour = kSideColour[s];
        line.width = 0.7;
        line.x = pct;
        line.y = cyc[k];
        p.series.push_back(line);
      }
    }
    if (all.empty()) continue;
    const CurveStats st = curve_stats(all);
    SvgSeries mean;
    mean.colour = kSideColour[s];
    mean.width = 2.6;
    mean.x = pct;
    mean.y = st.mean;
    if (d.curves == ReportCurves::MeanSd) {
      mean.label = s == 0 ? "Left (mean \u00b1 1 SD)" : "Right (mean \u00b1 1 SD)";
      for (std::size_t k = 0; k < st.mean.size(); ++k) {
        const double sd = std::isfinite(st.sd[k]) ? st.sd[k] : 0.0;
        mean.band_low.push_back(st.mean[k] - sd);
        mean.band_high.push_back(st.mean[k] + sd);
        if (std::isfinite(st.mean[k])) {
          lo = std::min(lo, st.mean[k] - sd);
          hi = std::max(hi, st.mean[k] + sd);
        }
      }
    } else {
      mean.label = s == 0 ? "Left (cycles, mean)" : "Right (cycles, mean)";
    }
    p.series.push_back(mean);
  }
  if (!any) {
    p.series.clear();
    return p;
  }
  for (int s = 0; s < 2; ++s)
    if (std::isfinite(foot_off[static_cast<std::size_t>(s)])) {
      SvgSeries fo;
      fo.colour = kSideColour[s];
      fo.dashed = true;
      fo.width = 1.0;
      fo.x = {foot_off[static_cast<std::size_t>(s)], foot_off[static_cast<std::size_t>(s)]};
      fo.y = {lo, hi};
      p.series.push_back(fo);
    }
  return p;
}

// The non-empty panels of `list` as one figure's SVG (empty when every panel is empty).
template <std::size_t N>
inline std::string panels_svg(const ReportData& d, const std::array<ClinicalPanel, N>& list,
                              const std::array<double, 2>& foot_off, const std::string& title) {
  SvgFigure fig;
  fig.title = title;
  fig.columns = 3;
  for (const ClinicalPanel& cp : list) {
    SvgPanel p = clinical_panel(d, cp, foot_off);
    if (!p.series.empty()) fig.panels.push_back(std::move(p));
  }
  return fig.panels.empty() ? std::string() : svg_string(fig);
}

inline const char* curves_words(ReportCurves c) {
  return c == ReportCurves::MeanSd ? "the visit's mean thick with a band of \u00b1 1 SD"
                                   : "each cycle thin, the mean over the visit thick";
}

// The Movement Analysis Profile: per variable the left and right GVS as bars, then the GPS.
inline std::string map_svg(const GaitProfile& g) {
  const double W = 720, row = 26, left = 170, top = 30;
  double vmax = 1;
  for (int s = 0; s < 2; ++s) {
    for (double v : g.gvs[static_cast<std::size_t>(s)])
      if (std::isfinite(v)) vmax = std::max(vmax, v);
    if (std::isfinite(g.gps_side[static_cast<std::size_t>(s)]))
      vmax = std::max(vmax, g.gps_side[static_cast<std::size_t>(s)]);
  }
  if (std::isfinite(g.gps)) vmax = std::max(vmax, g.gps);
  const std::size_t rows = kGpsVariableCount + 1;
  const double H = top + row * static_cast<double>(rows) + 30;
  const auto X = [&](double v) { return left + v / vmax * (W - left - 60); };
  std::ostringstream o;
  o << "<svg class=\"map\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\""
    << H << "\" viewBox=\"0 0 " << W << ' ' << H
    << "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << W / 2
    << "\" y=\"18\" text-anchor=\"middle\" font-weight=\"bold\">Movement Analysis Profile "
       "(GVS, deg)</text>\n";
  for (std::size_t r = 0; r < rows; ++r) {
    const double y = top + row * static_cast<double>(r);
    const std::string name = r < kGpsVariableCount ? kGpsVariableNames[r] : "GPS";
    o << "<text x=\"" << left - 8 << "\" y=\"" << y + 16 << "\" text-anchor=\"end\">"
      << html_escape(name) << "</text>\n";
    for (int s = 0; s < 2; ++s) {
      const double v = r < kGpsVariableCount ? g.gvs[static_cast<std::size_t>(s)][r]
                                             : g.gps_side[static_cast<std::size_t>(s)];
      const double by = y + 3 + 10 * s;
      if (std::isfinite(v))
        o << "<rect class=\"bar\" x=\"" << left << "\" y=\"" << by << "\" width=\"" << X(v) - left
          << "\" height=\"9\" fill=\"" << kSideColour[s] << "\"/><text x=\"" << X(v) + 4
          << "\" y=\"" << by + 8 << "\" font-size=\"9\">" << fixed(v, 1) << "</text>\n";
    }
  }
  o << "<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left << "\" y2=\""
    << top + row * static_cast<double>(rows) << "\" stroke=\"#444\"/>\n";
  o << "<text x=\"" << left << "\" y=\"" << H - 8 << "\">Overall GPS " << fixed(g.gps, 1)
    << " deg (left red, right green)</text>\n</svg>\n";
  return o.str();
}

}  // namespace detail

/// The report's HTML (see the file comment).
inline std::string report_html(const ReportData& d) {
  using detail::fixed;
  using detail::html_escape;
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<title>" << html_escape(d.title) << "</title>\n<style>\n"
    << "body { font-family: Helvetica, Arial, sans-serif; margin: 24px auto; max-width: "
       "1060px; color: #222; }\n"
    << "h1 { font-size: 22px; } h2 { font-size: 18px; border-bottom: 1px solid #bbb; }\n"
    << "table { border-collapse: collapse; margin: 8px 0 16px; font-size: 13px; }\n"
    << "th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: right; }\n"
    << "th:first-child, td:first-child { text-align: left; }\n"
    << "td.flag { background: #fde0dc; font-weight: bold; }\n"
    << "svg { max-width: 100%; height: auto; display: block; }\n"
    << ".foot { margin-left: 66.6%; width: 33.4%; }\n"
    << "@media print { @page { size: A4; margin: 12mm; } body { margin: 0; max-width: none; }\n"
    << "  section { page-break-before: always; } section.first { page-break-before: auto; } }\n"
    << "</style>\n</head>\n<body>\n";
  o << "<header><h1>" << html_escape(d.title)
    << "</h1>\n<p>Subject: " << html_escape(d.subject.empty() ? "(not given)" : d.subject)
    << ". Trials: " << d.trials.size() << " (";
  for (std::size_t i = 0; i < d.trials.size(); ++i)
    o << (i ? ", " : "") << html_escape(d.trials[i].name);
  o << "). Angles: " << html_escape(d.method) << ". Normative data: "
    << (d.norms ? html_escape(d.norms->source) + " (" + std::to_string(d.norms->cycles) +
                      " cycles of " + std::to_string(d.norms->subjects) + " subjects)"
                : std::string("none given"))
    << ". " << html_escape(d.generated_by) << ".</p>\n";
  if (d.anonymised)
    o << "<p>Anonymised (--anonymise): the subject's name, the file names and the command line "
         "are left out.</p>\n";
  else if (!d.command_line.empty())
    o << "<p>Command: <code>" << html_escape(d.command_line) << "</code></p>\n";
  o << "</header>\n";

  // Kinematics.
  const std::array<double, 2> fo = detail::mean_foot_off(d);
  SvgFigure fig;
  fig.title = "Kinematics (" + std::to_string(d.points) + " points per cycle)";
  fig.columns = 3;
  const auto& panels = detail::clinical_panels();
  for (std::size_t i = 0; i + 1 < panels.size(); ++i) {
    SvgPanel p = detail::clinical_panel(d, panels[i], fo);
    if (!p.series.empty()) fig.panels.push_back(std::move(p));
  }
  o << "<section id=\"kinematics\" class=\"first\">\n<h2>Kinematics</h2>\n"
    << "<p>Rows pelvis, hip, knee, ankle, foot progression; columns sagittal, frontal, "
       "transverse. Left red, right green; "
    << detail::curves_words(d.curves)
    << "; dashed: mean foot off; grey: normal mean \u00b1 1 SD.</p>\n";
  if (!fig.panels.empty()) o << "<div class=\"panels\">" << svg_string(fig) << "</div>\n";
  SvgPanel foot = detail::clinical_panel(d, panels.back(), fo);
  if (!foot.series.empty()) {
    for (SvgSeries& ser : foot.series) ser.label.clear();  // the legend above serves it
    SvgFigure ff;
    ff.title = "";
    ff.columns = 1;
    ff.panels.push_back(std::move(foot));
    o << "<div class=\"foot\">" << svg_string(ff) << "</div>\n";
  }
  o << "</section>\n";

  // Kinetics and the upper body, when a trial has them (no empty panels, no empty section).
  const std::string kinetics =
      detail::panels_svg(d, detail::kinetic_panels(), fo,
                         "Kinetics (" + std::to_string(d.points) + " points per cycle)");
  if (!kinetics.empty())
    o << "<section id=\"kinetics\">\n<h2>Kinetics</h2>\n<p>Rows hip, knee, ankle; columns "
         "sagittal moment, frontal moment, power (Plug-in-Gait's internal joint moments per kg "
         "of body mass, the joint's total power). Cycles whose foot struck no force plate have "
         "no kinetics and are left out. Left red, right green; "
      << detail::curves_words(d.curves) << ".</p>\n<div class=\"panels\">" << kinetics
      << "</div>\n</section>\n";
  const std::string upper =
      detail::panels_svg(d, detail::upper_body_panels(), fo,
                         "Upper body (" + std::to_string(d.points) + " points per cycle)");
  if (!upper.empty())
    o << "<section id=\"upper-body\">\n<h2>Upper body</h2>\n<p>Rows head, thorax, spine, "
         "shoulder, elbow and wrist (Plug-in-Gait's full body; signs in docs/conventions.md). "
         "Left red, right green; "
      << detail::curves_words(d.curves) << ".</p>\n<div class=\"panels\">" << upper
      << "</div>\n</section>\n";

  // Spatiotemporal parameters: each side's mean over the visit's cycles.
  o << "<section id=\"spatiotemporal\">\n<h2>Spatiotemporal parameters</h2>\n<table>\n"
    << "<tr><th>parameter</th><th>left</th><th>right</th><th>normal mean</th><th>normal "
       "SD</th></tr>\n";
  for (const auto& [name, member] : spatiotemporal_parameters()) {
    std::array<double, 2> v{};
    for (int s = 0; s < 2; ++s) {
      double sum = 0;
      int n = 0;
      for (const ReportTrial& t : d.trials)
        for (const SpatiotemporalCycle& c :
             (s == 0 ? t.spatiotemporal.left : t.spatiotemporal.right).cycles)
          if (std::isfinite(c.*member)) {
            sum += c.*member;
            ++n;
          }
      v[static_cast<std::size_t>(s)] = n ? sum / n : std::numeric_limits<double>::quiet_NaN();
    }
    std::optional<NormValue> nv;
    if (d.norms) {
      const auto it = d.norms->spatiotemporal.find(name);
      if (it != d.norms->spatiotemporal.end()) nv = it->second;
    }
    o << "<tr><td>" << name << "</td>";
    for (double x : v) {
      const bool flag =
          nv && std::isfinite(nv->sd) && std::isfinite(x) && std::fabs(x - nv->mean) > 2 * nv->sd;
      o << "<td" << (flag ? " class=\"flag\" title=\"outside 2 SD of normal\"" : "") << ">"
        << fixed(x, 2) << (flag ? " !" : "") << "</td>";
    }
    o << "<td>" << (nv ? fixed(nv->mean, 2) : "&ndash;") << "</td><td>"
      << (nv ? fixed(nv->sd, 2) : "&ndash;") << "</td></tr>\n";
  }
  o << "</table>\n<p>Flagged (!): more than 2 SD from the normal mean.</p>\n</section>\n";

  // Scores.
  o << "<section id=\"scores\">\n<h2>Gait Profile Score</h2>\n";
  if (d.scores) {
    const GaitProfile& g = *d.scores;
    o << "<p>GPS " << fixed(g.gps, 2) << " deg (left " << fixed(g.gps_side[0], 2) << ", right "
      << fixed(g.gps_side[1], 2)
      << "): the RMS of the Gait Variable Scores, each the RMS difference between the visit's "
         "mean curve and the normal mean (Baker et al. 2009).</p>\n"
      << detail::map_svg(g)
      << "<table>\n<tr><th>variable</th><th>GVS left</th><th>GVS "
         "right</th></tr>\n";
    for (std::size_t v = 0; v < kGpsVariableCount; ++v)
      o << "<tr><td>" << kGpsVariableNames[v] << "</td><td>" << fixed(g.gvs[0][v], 2) << "</td><td>"
        << fixed(g.gvs[1][v], 2) << "</td></tr>\n";
    o << "<tr><td>GPS</td><td>" << fixed(g.gps_side[0], 2) << "</td><td>" << fixed(g.gps_side[1], 2)
      << "</td></tr>\n</table>\n";
  } else {
    o << "<p>No normative data given (gaitkin report --norms): no scores.</p>\n";
  }
  o << "</section>\n";

  // Events.
  o << "<section id=\"events\">\n<h2>Events</h2>\n";
  for (const ReportTrial& t : d.trials) {
    o << "<h3>" << html_escape(t.name) << " (" << html_escape(t.events_source) << ")</h3>\n"
      << "<table>\n<tr><th>side</th><th>event</th><th>frame</th><th>time (s)</th>"
         "<th>from</th></tr>\n";
    for (const GaitEvent& e : t.events)
      o << "<tr><td>" << side_name(e.side) << "</td><td>" << event_label(e.type) << "</td><td>"
        << fixed(e.frame, 1) << "</td><td>"
        << fixed(t.rate > 0 ? (e.frame - t.first_frame) / t.rate : NAN, 3) << "</td><td>"
        << event_source_name(e.source) << "</td></tr>\n";
    o << "</table>\n";
  }
  o << "</section>\n";

  // Data quality.
  o << "<section id=\"quality\">\n<h2>Data quality</h2>\n<table>\n<tr><th>trial</th><th>frames"
       "</th><th>cycles (L/R)</th><th>frames without angles</th><th>markers with gaps</th>";
  bool residuals = false;
  for (const ReportTrial& t : d.trials) residuals = residuals || !t.marker_residual_rms_mm.empty();
  if (residuals) o << "<th>marker residuals, RMS (mm)</th>";
  o << "<th>notes</th></tr>\n";
  for (const ReportTrial& t : d.trials) {
    std::string gaps;
    for (const auto& [label, missing, filled] : t.gaps)
      gaps += html_escape(label) + " " + std::to_string(missing) + " (" + std::to_string(filled) +
              " filled); ";
    o << "<tr><td>" << html_escape(t.name) << "</td><td>" << t.frames << "</td><td>"
      << t.cycles[0].cycles.size() << " / " << t.cycles[1].cycles.size() << "</td><td>"
      << t.frames_without_angles << "</td><td>" << (gaps.empty() ? "none" : gaps) << "</td><td>";
    if (residuals) {
      for (const auto& [marker, rms] : t.marker_residual_rms_mm)
        o << html_escape(marker) << " " << fixed(rms, 1) << "; ";
      o << "</td><td>";
    }
    for (const std::string& n : t.notes) o << html_escape(n) << "; ";
    o << "</td></tr>\n";
  }
  o << "</table>\n</section>\n</body>\n</html>\n";
  return o.str();
}

inline void write_report_html(const std::string& path, const ReportData& d) {
  const std::string html = report_html(d);
  detail::write_output(path, [&](std::ostream& os) { os << html; });
}

}  // namespace gaitkin::io
