// Helpers of the global optimisation tests (test_gom.cpp, test_gom_smooth.cpp).
#pragma once

#include <algorithm>
#include <cstddef>

#include "gaitkin/gom/solve.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::test {

/// Tight stopping rules, for comparisons at the 1e-9 level (allowed: tighter than Ceres's).
inline gom::SolverOptions tight() {
  gom::SolverOptions o;
  o.function_tolerance = 1e-16;
  o.gradient_tolerance = 1e-14;
  o.parameter_tolerance = 1e-15;
  o.max_iterations = 100;
  return o;
}

/// The first `frames` frames of a trial.
inline Trial first_frames(Trial t, std::size_t frames) {
  frames = std::min(frames, t.frame_count());
  t.positions.resize(frames * t.point_count() * 3);
  return t;
}

}  // namespace gaitkin::test
