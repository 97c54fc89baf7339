/// @file gom/result.hpp
/// What the gom solvers return: SolveStatus and FrameSummary (one frame: solve.hpp's
/// solve_frame(), the Ceres and per-segment paths) and TrialResult (a trial: batch.hpp's
/// solve_frames() and solve_trial()). Apart from the solvers so that code which only reads
/// results (gom/plugin_gait_model.hpp's pig_gom_table()) does not compile them.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "gaitkin/segment_frame.hpp"

namespace gaitkin::gom {

/// How a frame's solve ended.
enum class SolveStatus {
  Converged,      ///< a tolerance was met
  MaxIterations,  ///< stopped at max_iterations
  TooFewMarkers,  ///< fewer residuals than coordinates, or a joint no measured marker depends on
  Failed          ///< non-finite cost or a solver failure
};

/// "converged", "max_iterations", "too_few_markers", "failed".
inline std::string to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged:
      return "converged";
    case SolveStatus::MaxIterations:
      return "max_iterations";
    case SolveStatus::TooFewMarkers:
      return "too_few_markers";
    case SolveStatus::Failed:
      return "failed";
  }
  return "failed";
}

/// What a frame's solve gives besides q and the poses (in gom::Data).
struct FrameSummary {
  double cost = std::numeric_limits<double>::quiet_NaN();    ///< final cost, mm^2
  double rms_mm = std::numeric_limits<double>::quiet_NaN();  ///< RMS model-measured distance
  int iterations = 0;    ///< trust-region iterations (successful and not)
  int markers_used = 0;  ///< measured markers with weight > 0
  SolveStatus status = SolveStatus::Failed;
};

/// Per-frame results of a trial.
struct TrialResult {
  std::vector<std::string> coordinate_names;  ///< Model::coordinate_names()
  std::size_t frame_count = 0, dof_count = 0, segment_count = 0;
  std::vector<double> q;             ///< frames x dofs, row-major: mm and radians, NaN if unsolved
  std::vector<SegmentFramed> poses;  ///< frames x segments: lab poses (NaN if unsolved)
  std::vector<FrameSummary> frames;  ///< per frame: cost, RMS, iterations, status
  /// frames x markers: distance (mm) from each model marker to its measurement at the solution,
  /// NaN where the marker is missing or the frame unsolved
  std::vector<double> marker_residuals_mm;
  std::size_t marker_count = 0;

  /// Coordinates of frame `f` (dof_count values).
  const double* coordinates(std::size_t f) const { return q.data() + f * dof_count; }
  /// Residual distance (mm) of marker `m` in frame `f`.
  double marker_residual(std::size_t f, std::size_t m) const {
    return marker_residuals_mm[f * marker_count + m];
  }
  /// Lab pose of segment `s` in frame `f`.
  const SegmentFramed& pose(std::size_t f, std::size_t s) const {
    return poses[f * segment_count + s];
  }
  /// Sum of the iterations over all frames.
  long total_iterations() const {
    long n = 0;
    for (const FrameSummary& s : frames) n += s.iterations;
    return n;
  }
  /// Mean final cost over the frames that have one.
  double mean_cost() const {
    double sum = 0.0;
    std::size_t n = 0;
    for (const FrameSummary& s : frames)
      if (std::isfinite(s.cost)) sum += s.cost, ++n;
    return n ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
  }
};

}  // namespace gaitkin::gom
