/// @file pig.hpp
/// Umbrella header for Plug-in-Gait: joint centres, the lower-body model and its per-frame
/// kernel, the whole-trial runner, the static calibration and force plates (gaitkin/pig/).
#pragma once

#include "gaitkin/pig/force_plates.hpp"
#include "gaitkin/pig/joint_centres.hpp"
#include "gaitkin/pig/kinetics.hpp"
#include "gaitkin/pig/lower_body.hpp"
#include "gaitkin/pig/plate_contacts.hpp"
#include "gaitkin/pig/segment_parameters.hpp"
#include "gaitkin/pig/static_calibration.hpp"
#include "gaitkin/pig/trial_runner.hpp"
#include "gaitkin/pig/upper_body.hpp"
