/// @file stats/scores.hpp
/// The Gait Variable Score, the Gait Profile Score and the Movement Analysis Profile (Baker R,
/// McGinley JL, Schwartz MH, et al. The Gait Profile Score and Movement Analysis Profile. Gait
/// Posture 2009;30:265-269):
/// - GVS of a variable: the RMS difference, over the cycle's points, between the subject's mean
///   curve and the normative mean curve;
/// - GPS of a side: the RMS of that side's nine GVS (pelvic tilt, obliquity, rotation; hip
///   flexion, abduction, rotation; knee flexion; ankle dorsiflexion; foot progression);
/// - overall GPS: the RMS of fifteen GVS, the pelvis's three counted once, from the left side,
///   and each side's six others;
/// - MAP: the GVS of each variable and side, with the GPS (a bar chart in the report).
/// The Gait Deviation Index is left out: it needs a feature basis from a large normative
/// database, which no shared data provides (docs/report.md).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/stats/norms.hpp"

namespace gaitkin {

/// The nine GPS variables (side-free Plug-in-Gait column names) and their clinical names.
inline constexpr std::size_t kGpsVariableCount = 9;
inline constexpr const char* kGpsVariables[kGpsVariableCount] = {
    "PelvisAngles_X", "PelvisAngles_Y", "PelvisAngles_Z", "HipAngles_X",         "HipAngles_Y",
    "HipAngles_Z",    "KneeAngles_X",   "AnkleAngles_X",  "FootProgressAngles_Z"};
inline constexpr const char* kGpsVariableNames[kGpsVariableCount] = {
    "Pelvic tilt",  "Pelvic obliquity", "Pelvic rotation",    "Hip flexion",     "Hip abduction",
    "Hip rotation", "Knee flexion",     "Ankle dorsiflexion", "Foot progression"};

/// The GVS of one variable: the RMS over the points of (subject - norm); NaN when a point of
/// either is NaN. InvalidArgument when their lengths differ or are zero.
inline double gait_variable_score(const std::vector<double>& subject_mean,
                                  const std::vector<double>& norm_mean) {
  detail::check_size("gait_variable_score points", norm_mean.size(), subject_mean.size());
  if (norm_mean.empty()) detail::throw_expected("gait_variable_score points", "at least 1", 0);
  double ss = 0;
  for (std::size_t t = 0; t < norm_mean.size(); ++t) {
    const double d = subject_mean[t] - norm_mean[t];
    ss += d * d;  // NaN propagates
  }
  return std::sqrt(ss / static_cast<double>(norm_mean.size()));
}

/// The scores of one subject's mean curves against norms.
struct GaitProfile {
  /// [side 0 left, 1 right][variable, kGpsVariables order]
  std::array<std::array<double, kGpsVariableCount>, 2> gvs{};
  std::array<double, 2> gps_side{};  ///< [left, right], over the side's nine GVS
  double gps = std::numeric_limits<double>::quiet_NaN();  ///< overall, fifteen GVS
};

/// The GVS, the GPS per side and the overall GPS of `subject_means` (column name with its side,
/// "LKneeAngles_X", to the subject's mean curve at norms.points points) against `norms`. A
/// variable missing from either, or NaN at a point, makes its GVS NaN, and with it the GPS
/// that counts it (a score of fewer variables would not compare with others).
inline GaitProfile gait_profile(const std::map<std::string, std::vector<double>>& subject_means,
                                const Norms& norms) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  GaitProfile p;
  for (int s = 0; s < 2; ++s) {
    const std::string prefix = s == 0 ? "L" : "R";
    double ss = 0;
    for (std::size_t v = 0; v < kGpsVariableCount; ++v) {
      const auto subject = subject_means.find(prefix + kGpsVariables[v]);
      const NormCurve* norm = norms.find(kGpsVariables[v]);
      double g = nan;
      if (subject != subject_means.end() && norm)
        g = gait_variable_score(subject->second, norm->mean);
      p.gvs[static_cast<std::size_t>(s)][v] = g;
      ss += g * g;
    }
    p.gps_side[static_cast<std::size_t>(s)] = std::sqrt(ss / kGpsVariableCount);
  }
  // Overall: the left pelvis once, then both sides' hip, knee, ankle and foot progression.
  double ss = 0;
  for (std::size_t v = 0; v < 3; ++v) ss += p.gvs[0][v] * p.gvs[0][v];
  for (int s = 0; s < 2; ++s)
    for (std::size_t v = 3; v < kGpsVariableCount; ++v)
      ss += p.gvs[static_cast<std::size_t>(s)][v] * p.gvs[static_cast<std::size_t>(s)][v];
  p.gps = std::sqrt(ss / 15.0);
  return p;
}

}  // namespace gaitkin
