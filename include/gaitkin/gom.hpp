/// @file gom.hpp
/// Umbrella header for global optimisation (gaitkin/gom/): chain models, the per-frame
/// workspace, the analytic and per-segment solvers, the batch over threads, the smoother and
/// the Plug-in-Gait lower body as a chain model. Not the Ceres path: a program that solves
/// with Ceres (Method::Ceres, solve_frame_ceres(), a robust loss or bounds) includes
/// "gaitkin/gom/residuals.hpp" as well and links Ceres (target gaitkin::gom); the umbrella
/// needs neither (docs/gom.md, first section).
#pragma once

#include "gaitkin/gom/baseline.hpp"
#include "gaitkin/gom/batch.hpp"
#include "gaitkin/gom/data.hpp"
#include "gaitkin/gom/model.hpp"
#include "gaitkin/gom/plugin_gait_model.hpp"
#include "gaitkin/gom/result.hpp"
#include "gaitkin/gom/smooth.hpp"
#include "gaitkin/gom/solve.hpp"
