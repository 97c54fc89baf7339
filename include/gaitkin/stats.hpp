/// @file stats.hpp
/// Umbrella header for statistics (gaitkin/stats/): agreement measures (Pearson, CCC, ICC, RMSE,
/// Bland-Altman) and the column-by-column comparison of two systems' tables.
#pragma once

#include "gaitkin/stats/agreement.hpp"
#include "gaitkin/stats/measures.hpp"
