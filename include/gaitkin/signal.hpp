/// @file signal.hpp
/// Umbrella header for signal processing of trajectories (gaitkin/signal/): Butterworth
/// filtering, splines, gap filling, gait events and gait cycles.
#pragma once

#include "gaitkin/signal/cycle_types.hpp"
#include "gaitkin/signal/cycles.hpp"
#include "gaitkin/signal/events.hpp"
#include "gaitkin/signal/filter.hpp"
#include "gaitkin/signal/gap_fill.hpp"
#include "gaitkin/signal/spline.hpp"
