/// @file stats.hpp
/// Umbrella header for statistics (gaitkin/stats/): agreement measures (Pearson, CCC, ICC, RMSE,
/// Bland-Altman), the column-by-column comparison of two systems' tables, normative data and
/// the Gait Profile Score.
#pragma once

#include "gaitkin/stats/agreement.hpp"
#include "gaitkin/stats/measures.hpp"
#include "gaitkin/stats/norms.hpp"
#include "gaitkin/stats/scores.hpp"
