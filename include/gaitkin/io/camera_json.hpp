/// @file io/camera_json.hpp
/// Camera intrinsics as JSON: one flat object with every key of gaitkin::CameraIntrinsics,
/// all required (pixels for fx, fy, cx, cy, skew; unitless distortion; integer image size):
///
///     { "fx": 377.5511, "fy": 377.6204, "cx": 258.6627, "cy": 203.2391, "skew": 0,
///       "k1": 0.2093, "k2": -0.4019, "k3": -0.1426, "p1": 0, "p2": 0,
///       "width": 512, "height": 424 }
///
/// Pixel convention: (0, 0) is the centre of the top-left pixel (OpenCV's). A MATLAB
/// calibration counts from 1: subtract 1 from its principal point.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <ostream>
#include <string>
#include <string_view>

#include "gaitkin/io/detail/json.hpp"
#include "gaitkin/io/detail/text.hpp"
#include "gaitkin/io/subject_json.hpp"
#include "gaitkin/kinect/camera.hpp"

namespace gaitkin::io {

namespace detail {

/// Parses intrinsics JSON text; `source` names it in errors.
inline CameraIntrinsics parse_camera_json(std::string_view text, const std::string& source) {
  const nlohmann::json j = parse_json(text, source);
  if (!j.is_object()) throw_at_line(source, 1, "expected a JSON object of camera intrinsics");
  const auto number = [&](const char* key) {
    const auto it = j.find(key);
    if (it == j.end()) throw_at_line(source, 1, std::string("missing the key \"") + key + "\"");
    if (!it->is_number() || !std::isfinite(it->get<double>()))
      throw_at_line(source, line_of_key(text, key),
                    std::string("the value of ") + key + " is not a finite number");
    return it->get<double>();
  };
  const auto integer = [&](const char* key) {
    const double v = number(key);
    if (v != std::floor(v) || v < 1 || v > 1e6)
      throw_at_line(source, line_of_key(text, key),
                    std::string("the value of ") + key + " is not a positive integer");
    return static_cast<int>(v);
  };
  CameraIntrinsics c;
  c.fx = number("fx");
  c.fy = number("fy");
  c.cx = number("cx");
  c.cy = number("cy");
  c.skew = number("skew");
  c.k1 = number("k1");
  c.k2 = number("k2");
  c.k3 = number("k3");
  c.p1 = number("p1");
  c.p2 = number("p2");
  c.width = integer("width");
  c.height = integer("height");
  try {
    c.validate();
  } catch (const InvalidArgument& e) {
    throw_at_line(source, 1, e.what());
  }
  return c;
}

}  // namespace detail

/// Reads camera intrinsics from a JSON file ("-" is stdin). Throws IoError if it cannot be
/// read, FormatError naming the file and line for malformed JSON, a missing key, a value that
/// is not a finite number (or not a positive integer for width and height) or intrinsics that
/// CameraIntrinsics::validate() rejects.
inline CameraIntrinsics read_camera_json(const std::string& path) {
  const std::string text = detail::read_text(path, detail::kMaxSubjectFileBytes);
  return detail::parse_camera_json(text, path == "-" ? "<stdin>" : path);
}

/// Writes the intrinsics as a JSON object, numbers in round-trip form.
inline void write_camera_json(std::ostream& out, const CameraIntrinsics& c) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["fx"] = c.fx;
  j["fy"] = c.fy;
  j["cx"] = c.cx;
  j["cy"] = c.cy;
  j["skew"] = c.skew;
  j["k1"] = c.k1;
  j["k2"] = c.k2;
  j["k3"] = c.k3;
  j["p1"] = c.p1;
  j["p2"] = c.p2;
  j["width"] = c.width;
  j["height"] = c.height;
  out << j.dump(2) << '\n';
}

/// Writes the intrinsics as JSON to `path` ("-" is stdout), atomically.
inline void write_camera_json(const std::string& path, const CameraIntrinsics& c) {
  detail::write_output(path, [&](std::ostream& out) { write_camera_json(out, c); });
}

}  // namespace gaitkin::io
