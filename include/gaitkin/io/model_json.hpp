/// @file io/model_json.hpp
/// Global-optimisation models (gom::Model) as JSON. The layout is the shared synthetic data
/// set's model.json, read as it is, with optional keys that state the joint parameterisation
/// explicitly (docs/gom.md):
///
///     { "units": "m",                                   required: "m" or "mm"
///       "segments": [                                   parents before children
///         { "name": "pelvis", "parent": null, "joint": "free",
///           "offset": [0, 0, 0],                         joint centre in the parent frame
///           "markers": { "LASI": [0, 0, -0.125], ... } },
///         { "name": "Lshank", "parent": "Lthigh", "joint": "hinge", "joint_name": "Lknee",
///           "offset": [0, -0.42, 0],
///           "axes": ["Z"], "signs": [-1],                optional: rotation sequence and signs
///           "coordinates": ["flex"],                     optional: coordinate names
///           "markers": { "LTIB": [0.02, -0.2, -0.06],
///                        "LANK": { "position": [0, -0.41, -0.035], "weight": 2 } } } ] }
///
/// Joint types: free, ball, universal, hinge, fixed; defaults for axes, signs and names as
/// gom::default_axes() and gom::default_coordinates() (those of the synthetic generator).
/// Lengths are converted to mm on reading; the writer writes mm and every key explicitly.
/// Other keys ("description", "conventions") are ignored. This header includes gom/model.hpp,
/// which needs only Eigen (no Ceres).
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "gaitkin/gom/model.hpp"
#include "gaitkin/io/detail/json.hpp"
#include "gaitkin/io/detail/text.hpp"
#include "gaitkin/io/subject_json.hpp"

namespace gaitkin::io {

namespace detail {

/// A JSON array of three finite numbers, scaled; FormatError otherwise.
inline Eigen::Vector3d model_json_vector(const nlohmann::ordered_json& v, double scale,
                                         const std::string& source, std::string_view text,
                                         const std::string& key, const std::string& what) {
  if (!v.is_array() || v.size() != 3)
    throw_at_line(source, line_of_key(text, key), what + ": expected an array of 3 numbers");
  Eigen::Vector3d p;
  for (int a = 0; a < 3; ++a) {
    if (!v[a].is_number() || !std::isfinite(v[a].get<double>()))
      throw_at_line(source, line_of_key(text, key), what + ": expected finite numbers");
    p[a] = v[a].get<double>() * scale;
  }
  return p;
}

/// The line on which the string value `"value"` first appears (1 when not found).
inline std::size_t line_of_value(std::string_view text, const std::string& value) {
  const std::size_t at = text.find("\"" + value + "\"");
  return at == std::string_view::npos ? 1 : line_of_offset(text, at);
}

/// Parses model JSON text; `source` names it in errors.
inline gom::Model parse_model_json(std::string_view text, const std::string& source) {
  using json = nlohmann::ordered_json;
  json j = parse_json<json>(text, source);
  if (!j.is_object()) throw_at_line(source, 1, "expected a JSON object with units and segments");
  if (!j.contains("units") || !j["units"].is_string())
    throw_at_line(source, 1, "expected \"units\": \"m\" or \"mm\" (the unit of every length)");
  const std::string units = j["units"].get<std::string>();
  if (units != "m" && units != "mm")
    throw_at_line(source, line_of_key(text, "units"),
                  "units: expected \"m\" or \"mm\", got \"" + units + "\"");
  const double scale = units == "m" ? 1000.0 : 1.0;
  if (!j.contains("segments") || !j["segments"].is_array() || j["segments"].empty())
    throw_at_line(source, 1, "expected \"segments\": a non-empty array");
  std::vector<gom::Segment> segments;
  std::vector<gom::Marker> markers;
  for (const json& js : j["segments"]) {
    gom::Segment s;
    if (!js.is_object() || !js.contains("name") || !js["name"].is_string())
      throw_at_line(
          source, line_of_key(text, "segments"),
          "segment " + std::to_string(segments.size() + 1) + ": expected an object with a name");
    s.name = js["name"].get<std::string>();
    const std::string what = "segment '" + s.name + "'";
    const std::size_t line = line_of_value(text, s.name);
    auto fail = [&](const std::string& msg) { throw_at_line(source, line, what + ": " + msg); };
    if (!js.contains("parent") || js["parent"].is_null()) {
      s.parent = -1;
    } else if (js["parent"].is_string()) {
      const std::string parent = js["parent"].get<std::string>();
      s.parent = -2;
      for (std::size_t k = 0; k < segments.size(); ++k)
        if (segments[k].name == parent) s.parent = static_cast<int>(k);
      if (s.parent == -2) fail("parent '" + parent + "' is not a segment listed before it");
    } else {
      fail("parent: expected a segment name or null");
    }
    if (!js.contains("joint") || !js["joint"].is_string()) fail("expected a joint type");
    try {
      s.joint = gom::joint_type_from_string(js["joint"].get<std::string>());
    } catch (const InvalidArgument& e) {
      fail(e.what());
    }
    if (js.contains("joint_name")) {
      if (!js["joint_name"].is_string()) fail("joint_name: expected a string");
      s.joint_name = js["joint_name"].get<std::string>();
    }
    if (js.contains("offset"))
      s.offset_mm =
          model_json_vector(js["offset"], scale, source, text, "offset", what + " offset");
    if (js.contains("axes")) {
      if (!js["axes"].is_array()) fail("axes: expected an array of \"X\", \"Y\", \"Z\"");
      for (const json& a : js["axes"]) {
        const std::string name = a.is_string() ? a.get<std::string>() : std::string();
        if (name != "X" && name != "Y" && name != "Z")
          fail("axes: expected \"X\", \"Y\" or \"Z\", got " + json_brief(a));
        s.axes.push_back({static_cast<Axis>(name[0] - 'X'), 1.0});
      }
    }
    if (js.contains("signs")) {
      if (s.axes.empty()) s.axes = gom::default_axes(s.joint);
      if (!js["signs"].is_array() || js["signs"].size() != s.axes.size())
        fail("signs: expected an array of " + std::to_string(s.axes.size()) +
             " numbers (+1 or -1)");
      for (std::size_t k = 0; k < s.axes.size(); ++k) {
        const json& v = js["signs"][k];
        if (!v.is_number() || (v.get<double>() != 1.0 && v.get<double>() != -1.0))
          fail("signs: expected +1 or -1, got " + json_brief(v));
        s.axes[k].sign = v.get<double>();
      }
    }
    if (js.contains("coordinates")) {
      if (!js["coordinates"].is_array()) fail("coordinates: expected an array of names");
      for (const json& c : js["coordinates"]) {
        if (!c.is_string()) fail("coordinates: expected names, got " + json_brief(c));
        s.coordinates.push_back(c.get<std::string>());
      }
    }
    const int seg_index = static_cast<int>(segments.size());
    if (js.contains("markers")) {
      if (!js["markers"].is_object()) fail("markers: expected an object of name -> position");
      for (auto it = js["markers"].begin(); it != js["markers"].end(); ++it) {
        gom::Marker m;
        m.name = it.key();
        m.segment = seg_index;
        const std::string mwhat = "marker '" + m.name + "'";
        if (it->is_object()) {
          if (!it->contains("position"))
            throw_at_line(source, line_of_key(text, m.name), mwhat + ": expected a position");
          m.p_seg_mm = model_json_vector((*it)["position"], scale, source, text, m.name, mwhat);
          if (it->contains("weight")) {
            const json& w = (*it)["weight"];
            if (!w.is_number() || !std::isfinite(w.get<double>()) || w.get<double>() < 0.0)
              throw_at_line(source, line_of_key(text, m.name),
                            mwhat + ": weight: expected a finite number >= 0");
            m.weight = w.get<double>();
          }
        } else {
          m.p_seg_mm = model_json_vector(*it, scale, source, text, m.name, mwhat);
        }
        markers.push_back(m);
      }
    }
    segments.push_back(s);
  }
  try {
    return gom::Model(std::move(segments), std::move(markers));
  } catch (const InvalidArgument& e) {
    throw_at_line(source, 1, e.what());
  }
}

}  // namespace detail

/// Reads a model from a JSON file ("-" is stdin); lengths converted to mm. Throws IoError if
/// it cannot be read, FormatError naming the file and line if the JSON is malformed or the
/// model is not valid (missing units, unknown joint, parent after child, ...).
inline gom::Model read_model_json(const std::string& path) {
  const std::string text = detail::read_text(path, detail::kMaxSubjectFileBytes);
  return detail::parse_model_json(text, path == "-" ? "<stdin>" : path);
}

/// Reads a model from JSON text; `source` names it in errors.
inline gom::Model read_model_json_text(std::string_view text, const std::string& source) {
  return detail::parse_model_json(text, source);
}

/// Writes `model` as JSON in mm with every key explicit (axes, signs, coordinates, weights).
inline void write_model_json(std::ostream& out, const gom::Model& model) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["units"] = "mm";
  j["segments"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < model.segment_count(); ++i) {
    const gom::Segment& s = model.segment(i);
    nlohmann::ordered_json js = nlohmann::ordered_json::object();
    js["name"] = s.name;
    js["parent"] = s.parent < 0 ? nlohmann::ordered_json(nullptr)
                                : nlohmann::ordered_json(model.segment(s.parent).name);
    js["joint"] = gom::to_string(s.joint);
    js["joint_name"] = s.joint_name;
    js["offset"] = {s.offset_mm.x(), s.offset_mm.y(), s.offset_mm.z()};
    js["axes"] = nlohmann::ordered_json::array();
    js["signs"] = nlohmann::ordered_json::array();
    for (const gom::JointAxis& a : s.axes) {
      js["axes"].push_back(std::string(1, static_cast<char>('X' + static_cast<int>(a.axis))));
      js["signs"].push_back(a.sign);
    }
    js["coordinates"] = s.coordinates;
    js["markers"] = nlohmann::ordered_json::object();
    for (const gom::Marker& m : model.markers()) {
      if (m.segment != static_cast<int>(i)) continue;
      js["markers"][m.name] = {{"position", {m.p_seg_mm.x(), m.p_seg_mm.y(), m.p_seg_mm.z()}},
                               {"weight", m.weight}};
    }
    j["segments"].push_back(js);
  }
  out << j.dump(1) << '\n';
}

/// Writes `model` as JSON to `path` ("-" is stdout), atomically.
inline void write_model_json(const std::string& path, const gom::Model& model) {
  detail::write_output(path, [&](std::ostream& out) { write_model_json(out, model); });
}

}  // namespace gaitkin::io
