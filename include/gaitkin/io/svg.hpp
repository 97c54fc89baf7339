/// @file io/svg.hpp
/// Small line plots written as SVG (no plotting library): a figure of panels in a grid, each
/// with axes, "nice" ticks, axis labels, a title and lines with optional shaded bands (mean
/// +/- SD), and one legend for the figure. Used by `gaitkin cycles` and `gaitkin agree`.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/io/detail/text.hpp"

namespace gaitkin::io {

/// One line of a panel; NaN points break the line (and the band).
struct SvgSeries {
  std::string label;               ///< legend text (series with the same label share an entry)
  std::string colour = "#000000";  ///< any SVG colour
  std::vector<double> x, y;
  std::vector<double> band_low, band_high;  ///< optional shaded band, same length as x
  bool dashed = false;
  bool points = false;  ///< draw each (x, y) as a dot instead of a line (scatter plots)
  double width = 1.8;   ///< line width (px): thin for single cycles, thick for a mean
};

/// One panel: its own axes.
struct SvgPanel {
  std::string title;
  std::string x_label, y_label;  ///< include units: "Gait cycle (%)", "Angle (deg)"
  std::vector<SvgSeries> series;
  /// Fixed x range; when x_min >= x_max the range is taken from the data.
  double x_min = 0, x_max = 0;
  bool zero_line = true;  ///< a light line at y = 0 when 0 is inside the range
};

/// A figure: panels in a grid of `columns`, a title and one legend on top.
struct SvgFigure {
  std::string title;
  std::vector<SvgPanel> panels;
  std::size_t columns = 3;
  double panel_width = 340, panel_height = 250;  ///< pixels, margins included
};

namespace detail {

inline std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o.push_back(c);
    }
  }
  return o;
}

/// Ticks at 1, 2 or 5 x 10^k covering [lo, hi], about `target` of them.
inline std::vector<double> nice_ticks(double lo, double hi, int target = 5) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

inline std::string tick_text(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

inline std::string num(double v) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(2);
  os << v;
  return os.str();
}

}  // namespace detail

/// The figure as an SVG document.
inline std::string svg_string(const SvgFigure& fig) {
  using detail::num;
  using detail::xml_escape;
  const std::size_t cols = std::max<std::size_t>(1, std::min(fig.columns, fig.panels.size()));
  const std::size_t rows = (fig.panels.size() + cols - 1) / cols;
  // Legend entries: first occurrence of each label.
  std::vector<const SvgSeries*> legend;
  for (const auto& p : fig.panels)
    for (const auto& s : p.series) {
      if (s.label.empty()) continue;
      bool seen = false;
      for (const auto* l : legend) seen = seen || l->label == s.label;
      if (!seen) legend.push_back(&s);
    }
  const double top = 34 + (legend.empty() ? 0 : 26);
  const double W = fig.panel_width * static_cast<double>(cols);
  const double H = top + fig.panel_height * static_cast<double>(rows) + 6;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(W) << "\" height=\"" << num(H)
    << "\" viewBox=\"0 0 " << num(W) << ' ' << num(H)
    << "\" font-family=\"Helvetica, Arial, sans-serif\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << num(W / 2) << "\" y=\"22\" text-anchor=\"middle\" font-size=\"16\" "
    << "font-weight=\"bold\">" << xml_escape(fig.title) << "</text>\n";
  // Legend, centred under the title.
  if (!legend.empty()) {
    const double entry = 200;
    double x = W / 2 - entry * static_cast<double>(legend.size()) / 2;
    for (const auto* s : legend) {
      o << "<rect x=\"" << num(x) << "\" y=\"" << num(top - 24) << "\" width=\"26\" height=\"12\" "
        << "fill=\"" << s->colour << "\" fill-opacity=\"0.2\"/>";
      o << "<line x1=\"" << num(x) << "\" y1=\"" << num(top - 18) << "\" x2=\"" << num(x + 26)
        << "\" y2=\"" << num(top - 18) << "\" stroke=\"" << s->colour << "\" stroke-width=\"2\""
        << (s->dashed ? " stroke-dasharray=\"5,3\"" : "") << "/>";
      o << "<text x=\"" << num(x + 32) << "\" y=\"" << num(top - 13) << "\" font-size=\"12\">"
        << xml_escape(s->label) << "</text>\n";
      x += entry;
    }
  }
  for (std::size_t k = 0; k < fig.panels.size(); ++k) {
    const SvgPanel& p = fig.panels[k];
    const double ox = fig.panel_width * static_cast<double>(k % cols);
    const double oy = top + fig.panel_height * static_cast<double>(k / cols);
    const double left = ox + 58, right = ox + fig.panel_width - 14;
    const double ptop = oy + 24, bottom = oy + fig.panel_height - 42;
    // Data ranges.
    double xlo = p.x_min, xhi = p.x_max, ylo = INFINITY, yhi = -INFINITY;
    const bool auto_x = !(xhi > xlo);
    if (auto_x) {
      xlo = INFINITY;
      xhi = -INFINITY;
    }
    for (const auto& s : p.series)
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (auto_x && std::isfinite(s.x[i])) {
          xlo = std::min(xlo, s.x[i]);
          xhi = std::max(xhi, s.x[i]);
        }
        for (const auto* v : {&s.y, &s.band_low, &s.band_high})
          if (i < v->size() && std::isfinite((*v)[i])) {
            ylo = std::min(ylo, (*v)[i]);
            yhi = std::max(yhi, (*v)[i]);
          }
      }
    if (!std::isfinite(xlo) || !(xhi > xlo)) {
      xlo = 0;
      xhi = 1;
    }
    if (!std::isfinite(ylo)) {
      ylo = -1;
      yhi = 1;
    }
    if (!(yhi > ylo)) {
      ylo -= 1;
      yhi += 1;
    }
    const auto yt = detail::nice_ticks(ylo, yhi);
    const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
    ylo = std::min(ylo, std::floor(ylo / ystep) * ystep);
    yhi = std::max(yhi, std::ceil(yhi / ystep) * ystep);
    auto X = [&](double v) { return left + (v - xlo) / (xhi - xlo) * (right - left); };
    auto Y = [&](double v) { return bottom - (v - ylo) / (yhi - ylo) * (bottom - ptop); };
    o << "<g>\n<text x=\"" << num((left + right) / 2) << "\" y=\"" << num(oy + 16)
      << "\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">" << xml_escape(p.title)
      << "</text>\n";
    // Grid and ticks.
    for (double v : detail::nice_ticks(ylo, yhi)) {
      o << "<line x1=\"" << num(left) << "\" y1=\"" << num(Y(v)) << "\" x2=\"" << num(right)
        << "\" y2=\"" << num(Y(v)) << "\" stroke=\"#e4e4e4\"/>"
        << "<text x=\"" << num(left - 5) << "\" y=\"" << num(Y(v) + 4)
        << "\" text-anchor=\"end\" font-size=\"10\">" << detail::tick_text(v) << "</text>\n";
    }
    for (double v : detail::nice_ticks(xlo, xhi)) {
      o << "<line x1=\"" << num(X(v)) << "\" y1=\"" << num(ptop) << "\" x2=\"" << num(X(v))
        << "\" y2=\"" << num(bottom) << "\" stroke=\"#f0f0f0\"/>"
        << "<text x=\"" << num(X(v)) << "\" y=\"" << num(bottom + 14)
        << "\" text-anchor=\"middle\" font-size=\"10\">" << detail::tick_text(v) << "</text>\n";
    }
    if (p.zero_line && ylo < 0 && yhi > 0)
      o << "<line x1=\"" << num(left) << "\" y1=\"" << num(Y(0)) << "\" x2=\"" << num(right)
        << "\" y2=\"" << num(Y(0)) << "\" stroke=\"#999999\" stroke-width=\"0.8\"/>\n";
    o << "<rect x=\"" << num(left) << "\" y=\"" << num(ptop) << "\" width=\"" << num(right - left)
      << "\" height=\"" << num(bottom - ptop) << "\" fill=\"none\" stroke=\"#444444\"/>\n";
    o << "<text x=\"" << num((left + right) / 2) << "\" y=\"" << num(bottom + 32)
      << "\" text-anchor=\"middle\" font-size=\"11\">" << xml_escape(p.x_label) << "</text>\n";
    o << "<text transform=\"translate(" << num(ox + 16) << ',' << num((ptop + bottom) / 2)
      << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"11\">" << xml_escape(p.y_label)
      << "</text>\n";
    // Bands, then lines, each split at NaN.
    for (const auto& s : p.series) {
      if (s.band_low.size() != s.x.size() || s.band_high.size() != s.x.size()) continue;
      std::size_t i = 0;
      while (i < s.x.size()) {
        auto ok = [&](std::size_t j) {
          return std::isfinite(s.x[j]) && std::isfinite(s.band_low[j]) &&
                 std::isfinite(s.band_high[j]);
        };
        if (!ok(i)) {
          ++i;
          continue;
        }
        std::size_t j = i;
        while (j < s.x.size() && ok(j)) ++j;
        o << "<polygon fill=\"" << s.colour << "\" fill-opacity=\"0.2\" stroke=\"none\" points=\"";
        for (std::size_t m = i; m < j; ++m)
          o << num(X(s.x[m])) << ',' << num(Y(s.band_high[m])) << ' ';
        for (std::size_t m = j; m-- > i;)
          o << num(X(s.x[m])) << ',' << num(Y(s.band_low[m])) << ' ';
        o << "\"/>\n";
        i = j;
      }
    }
    for (const auto& s : p.series) {
      std::size_t i = 0;
      const std::size_t n = std::min(s.x.size(), s.y.size());
      while (i < n) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          ++i;
          continue;
        }
        if (s.points) {
          o << "<circle cx=\"" << num(X(s.x[i])) << "\" cy=\"" << num(Y(s.y[i]))
            << "\" r=\"2\" fill=\"" << s.colour << "\" fill-opacity=\"0.6\"/>\n";
          ++i;
          continue;
        }
        std::size_t j = i;
        while (j < n && std::isfinite(s.x[j]) && std::isfinite(s.y[j])) ++j;
        o << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"" << num(s.width)
          << "\"" << (s.dashed ? " stroke-dasharray=\"5,3\"" : "") << " points=\"";
        for (std::size_t m = i; m < j; ++m) o << num(X(s.x[m])) << ',' << num(Y(s.y[m])) << ' ';
        o << "\"/>\n";
        i = j;
      }
    }
    o << "</g>\n";
  }
  o << "</svg>\n";
  return o.str();
}

/// Writes the figure to `path` ("-" is standard output), atomically; IoError on failure.
inline void write_svg(const std::string& path, const SvgFigure& fig) {
  const std::string text = svg_string(fig);
  detail::write_output(path, [&](std::ostream& out) { out << text; });
}

}  // namespace gaitkin::io
