/// @file gom.hpp
/// Umbrella header for global optimisation (gaitkin/gom/, target gaitkin::gom, needs Ceres):
/// chain models, the per-frame workspace, the solvers, Ceres residuals, the per-segment
/// baseline, the batch over threads and the Plug-in-Gait lower body as a chain model.
#pragma once

#include "gaitkin/gom/baseline.hpp"
#include "gaitkin/gom/batch.hpp"
#include "gaitkin/gom/data.hpp"
#include "gaitkin/gom/model.hpp"
#include "gaitkin/gom/plugin_gait_model.hpp"
#include "gaitkin/gom/residuals.hpp"
#include "gaitkin/gom/smooth.hpp"
#include "gaitkin/gom/solve.hpp"
