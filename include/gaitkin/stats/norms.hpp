/// @file stats/norms.hpp
/// Normative data: per variable, the mean and SD curve over every cycle of a lab's control
/// trials at a fixed number of points (51: 2 % steps, or 101), and the spatiotemporal
/// parameters' means and SDs. Both sides' cycles are pooled: a variable is named without its
/// side ("KneeAngles_X" holds the left cycles of LKneeAngles_X and the right cycles of
/// RKneeAngles_X), as labs' normal data and Vicon's .gcd files are. docs/report.md gives the
/// JSON form (io/norms.hpp) and how norms are built.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/signal/cycle_types.hpp"

namespace gaitkin {

/// One variable's normative curve.
struct NormCurve {
  std::string unit;            ///< "deg", "N.mm/kg", ... (empty: unknown)
  std::vector<double> mean;    ///< per point, 0 to 100 % of the cycle
  std::vector<double> sd;      ///< sample SD per point (NaN where fewer than two cycles)
  std::vector<std::size_t> n;  ///< cycles with a value at the point
};

/// One spatiotemporal parameter's norm.
struct NormValue {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();
  std::size_t n = 0;
};

/// Normative data (see the file comment).
struct Norms {
  std::size_t points = 51;
  std::string source;  ///< where they came from (free text)
  std::size_t subjects = 0, trials = 0, cycles = 0;
  std::map<std::string, NormCurve> variables;       ///< side-free names: "KneeAngles_X"
  std::map<std::string, NormValue> spatiotemporal;  ///< "walking_speed_mm_per_s", ...

  /// The norm of a column, with or without its side letter ("LKneeAngles_X" or
  /// "KneeAngles_X"); null when there is none.
  const NormCurve* find(const std::string& column) const {
    const auto it = variables.find(side_free_name(column));
    return it == variables.end() ? nullptr : &it->second;
  }

  /// "LKneeAngles_X" -> "KneeAngles_X"; a name of no side (column_side()) is unchanged.
  static std::string side_free_name(const std::string& column) {
    return column_side(column) == ColumnSide::Both ? column : column.substr(1);
  }
};

/// The unit of a Plug-in-Gait output by its name: deg for angles, N.mm/kg for moments, W/kg for
/// powers, N/kg for forces, mm otherwise.
inline std::string pig_output_unit(const std::string& name) {
  if (name.find("Angle") != std::string::npos) return "deg";
  if (name.find("Moment") != std::string::npos) return "N.mm/kg";
  if (name.find("Power") != std::string::npos) return "W/kg";
  if (name.find("Force") != std::string::npos) return "N/kg";
  return "mm";
}

/// Builds Norms from control trials, one trial at a time: add() takes a trial's columns cut
/// into cycles (cut_cycles() at the norms' points) and its spatiotemporal parameters; norms()
/// pools every cycle added.
class NormsBuilder {
 public:
  explicit NormsBuilder(std::size_t points) : points_(points) {
    if (points < 2) detail::throw_expected("norm points", "at least 2", points);
  }

  /// A trial's cycles: `names` are the columns cut_cycles() was given (in its order), `cycles`
  /// its result at this builder's points; `st` the trial's spatiotemporal parameters.
  void add(const std::vector<std::string>& names, const std::array<SideCycles, 2>& cycles,
           const Spatiotemporal& st) {
    ++trials_;
    for (int s = 0; s < 2; ++s) {
      const SideCycles& side = cycles[static_cast<std::size_t>(s)];
      const ColumnSide mine = s == 0 ? ColumnSide::Left : ColumnSide::Right;
      cycles_ += side.curves.size();
      for (const auto& cycle : side.curves) {
        detail::check_size("NormsBuilder columns", names.size(), cycle.size());
        for (std::size_t k = 0; k < names.size(); ++k) {
          if (column_side(names[k]) != mine) continue;  // sided variables only
          detail::check_size("NormsBuilder points", points_, cycle[k].size());
          curves_[Norms::side_free_name(names[k])].push_back(cycle[k]);
        }
      }
      const SpatiotemporalSide& p = s == 0 ? st.left : st.right;
      for (const SpatiotemporalCycle& c : p.cycles) {
        for (const auto& [name, member] : spatiotemporal_parameters()) add_value(name, c.*member);
      }
    }
  }

  /// The norms of every cycle added, `subjects` as the caller counts them.
  Norms norms(std::size_t subjects, const std::string& source) const {
    Norms n;
    n.points = points_;
    n.source = source;
    n.subjects = subjects;
    n.trials = trials_;
    n.cycles = cycles_;
    for (const auto& [name, curves] : curves_) {
      const CurveStats s = curve_stats(curves);
      n.variables[name] = NormCurve{pig_output_unit(name), s.mean, s.sd, s.n};
    }
    for (const auto& [name, values] : values_) {
      NormValue v;
      double sum = 0;
      for (double x : values) sum += x;
      v.n = values.size();
      if (v.n) v.mean = sum / static_cast<double>(v.n);
      double ss = 0;
      for (double x : values) ss += (x - v.mean) * (x - v.mean);
      if (v.n > 1) v.sd = std::sqrt(ss / static_cast<double>(v.n - 1));
      n.spatiotemporal[name] = v;
    }
    return n;
  }

 private:
  void add_value(const char* name, double v) {
    if (std::isfinite(v)) values_[name].push_back(v);
  }
  std::size_t points_, trials_ = 0, cycles_ = 0;
  std::map<std::string, std::vector<std::vector<double>>> curves_;
  std::map<std::string, std::vector<double>> values_;
};

}  // namespace gaitkin
