/// @file gaitkin.hpp
/// Umbrella header for gaitkin's core (Eigen only): the foundation headers and the pig/,
/// signal/, stats/ and kinect/ umbrellas; not io/ (files) or gom/ (Ceres). A program that needs
/// one domain compiles faster with that domain's umbrella (gaitkin/pig.hpp, ...) alone.
#pragma once

#include "gaitkin/error.hpp"
#include "gaitkin/kinect.hpp"
#include "gaitkin/parameters.hpp"
#include "gaitkin/pig.hpp"
#include "gaitkin/rigid_fit.hpp"
#include "gaitkin/rotation.hpp"
#include "gaitkin/segment_frame.hpp"
#include "gaitkin/side.hpp"
#include "gaitkin/signal.hpp"
#include "gaitkin/stats.hpp"
#include "gaitkin/subject.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/travel_direction.hpp"
#include "gaitkin/trial.hpp"
#include "gaitkin/version.hpp"
