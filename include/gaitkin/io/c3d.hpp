/// @file io/c3d.hpp
/// C3D files: the reader (io/c3d_reader.hpp) and the writer (io/c3d_writer.hpp), written from
/// "The C3D File Format User Guide" (c3d.org). A program that only reads includes the reader.
#pragma once

#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/io/c3d_writer.hpp"
