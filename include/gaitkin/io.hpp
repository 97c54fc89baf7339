/// @file io.hpp
/// Umbrella header for file formats (gaitkin/io/, target gaitkin::io): C3D, TRC, CSV (gaitkin's
/// and Vicon Nexus exports), MOT, .vsk and JSON subjects, model and camera JSON, PGM images,
/// Kinect recordings and SVG plots. The only part of gaitkin that touches files.
#pragma once

#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/io/c3d_writer.hpp"
#include "gaitkin/io/camera_json.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/force_plates.hpp"
#include "gaitkin/io/kinect_recording.hpp"
#include "gaitkin/io/model_json.hpp"
#include "gaitkin/io/mot.hpp"
#include "gaitkin/io/norms.hpp"
#include "gaitkin/io/pgm.hpp"
#include "gaitkin/io/report.hpp"
#include "gaitkin/io/subject_file.hpp"
#include "gaitkin/io/subject_json.hpp"
#include "gaitkin/io/svg.hpp"
#include "gaitkin/io/trc.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/io/vicon_csv.hpp"
#include "gaitkin/io/vsk.hpp"
