/// @file kinect.hpp
/// Umbrella header for the thesis's single-camera Kinect v2 capture (gaitkin/kinect/): the
/// camera model, IR images, IR marker tracking and the 25-joint skeleton model.
#pragma once

#include "gaitkin/kinect/camera.hpp"
#include "gaitkin/kinect/image.hpp"
#include "gaitkin/kinect/ir_tracking.hpp"
#include "gaitkin/kinect/render.hpp"
#include "gaitkin/kinect/skeleton.hpp"
