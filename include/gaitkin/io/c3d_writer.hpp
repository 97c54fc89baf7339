/// @file io/c3d_writer.hpp
/// C3D writer: Intel, float storage, millimetres, analog with scale 1 and offset 0, the EVENT
/// group from Trial::events, every other parameter of Trial::parameters as it was, and a
/// GAITKIN group (VERSION, COMMAND_LINE). See docs/io.md for the full policy. The file is
/// written through a temporary beside it and renamed, so a failed write leaves an existing
/// file untouched.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "gaitkin/detail/ascii.hpp"
#include "gaitkin/error.hpp"
#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/io/detail/c3d_bytes.hpp"
#include "gaitkin/io/detail/c3d_parameters.hpp"
#include "gaitkin/io/detail/file.hpp"
#include "gaitkin/lab_axes.hpp"
#include "gaitkin/parameters.hpp"
#include "gaitkin/trial.hpp"
#include "gaitkin/version.hpp"

namespace gaitkin::io {

/// Options of write_c3d().
struct C3dWriteOptions {
  /// Stored in GAITKIN:COMMAND_LINE (the command that produced the file), may be empty; longer
  /// than 255 characters it is stored as rows of at most 255 (join them to read it back).
  std::string command_line;
};

namespace detail {

/// Sets GROUP:NAME to `p` (keeping the old description and position), appending when absent.
inline void c3d_put(ParameterGroup& g, Parameter p) {
  if (Parameter* old = g.find(p.name)) {
    if (p.description.empty()) p.description = old->description;
    p.name = old->name;
    *old = std::move(p);
  } else {
    g.parameters.push_back(std::move(p));
  }
}
/// Removes GROUP:NAME if present.
inline void c3d_remove(ParameterGroup& g, const std::string& name) {
  g.parameters.erase(
      std::remove_if(g.parameters.begin(), g.parameters.end(),
                     [&](const Parameter& p) { return gaitkin::detail::iequals(p.name, name); }),
      g.parameters.end());
}
inline Parameter c3d_number(const std::string& name, ParameterType type, std::vector<double> v,
                            std::vector<int> dims) {
  Parameter p;
  p.name = name;
  p.type = type;
  p.numbers = std::move(v);
  p.dimensions = std::move(dims);
  return p;
}
inline Parameter c3d_scalar(const std::string& name, ParameterType type, double v) {
  return c3d_number(name, type, {v}, {});
}
inline Parameter c3d_string(const std::string& name, const std::string& s) {
  Parameter p;
  p.name = name;
  p.type = ParameterType::Char;
  p.strings = {s};
  p.dimensions = {static_cast<int>(std::max<std::size_t>(s.size(), 1))};
  return p;
}
/// A text of any length as a 2-D character parameter: rows of at most 255 characters (the
/// largest C3D dimension), each cut after a non-space so that trimming the rows' padding and
/// joining them gives the text back; at most 120 rows (30600 characters: a parameter record
/// holds at most 32767 bytes), the rest dropped.
inline Parameter c3d_text(const std::string& name, const std::string& s) {
  if (s.size() <= 255) return c3d_string(name, s);
  Parameter p;
  p.name = name;
  p.type = ParameterType::Char;
  std::size_t at = 0;
  while (at < s.size() && p.strings.size() < 120) {
    std::size_t n = std::min<std::size_t>(255, s.size() - at);
    if (at + n < s.size())
      while (n > 1 && s[at + n - 1] == ' ') --n;  // never end a row on a space
    p.strings.push_back(s.substr(at, n));
    at += n;
  }
  p.dimensions = {255, static_cast<int>(p.strings.size())};
  return p;
}
/// An int16 count: values above 32767 are stored with the sign bit set (read back unsigned).
inline double c3d_int16_count(std::size_t n) {
  return n > 32767 ? static_cast<double>(n) - 65536.0 : static_cast<double>(n);
}

/// Writes `list` as GROUP:BASE, BASE2, ... (255 entries each, the largest C3D dimension);
/// removes stale continuations. An empty list is one BASE of dimensions [width, 0].
inline void c3d_put_strings(ParameterGroup& g, const std::string& base,
                            const std::vector<std::string>& list, std::size_t min_width = 1) {
  const std::size_t chunks = list.empty() ? 1 : (list.size() + 254) / 255;
  for (std::size_t k = 0; k < chunks; ++k) {
    Parameter p;
    p.name = c3d_continuation_name(base, k);
    p.type = ParameterType::Char;
    const std::size_t from = k * 255, to = std::min(list.size(), from + 255);
    std::size_t width = min_width;
    for (std::size_t i = from; i < to; ++i) width = std::max(width, list[i].size());
    if (width > 255)
      throw InvalidArgument(concat("C3D ", g.name, ":", base, ": a string of ", width,
                                   " characters, at most 255 can be stored"));
    p.strings.assign(list.begin() + static_cast<std::ptrdiff_t>(from),
                     list.begin() + static_cast<std::ptrdiff_t>(to));
    p.dimensions = {static_cast<int>(width), static_cast<int>(to - from)};
    c3d_put(g, std::move(p));
  }
  for (std::size_t k = chunks;; ++k) {
    const std::string name = c3d_continuation_name(base, k);
    if (!g.find(name)) break;
    c3d_remove(g, name);
  }
}
/// Writes numbers as GROUP:BASE, BASE2, ... (255 each), removing stale continuations.
inline void c3d_put_numbers(ParameterGroup& g, const std::string& base, ParameterType type,
                            const std::vector<double>& list) {
  const std::size_t chunks = list.empty() ? 1 : (list.size() + 254) / 255;
  for (std::size_t k = 0; k < chunks; ++k) {
    const std::size_t from = k * 255, to = std::min(list.size(), from + 255);
    c3d_put(g, c3d_number(c3d_continuation_name(base, k), type,
                          std::vector<double>(list.begin() + static_cast<std::ptrdiff_t>(from),
                                              list.begin() + static_cast<std::ptrdiff_t>(to)),
                          {static_cast<int>(to - from)}));
  }
  for (std::size_t k = chunks;; ++k) {
    const std::string name = c3d_continuation_name(base, k);
    if (!g.find(name)) break;
    c3d_remove(g, name);
  }
}
/// Removes GROUP:BASE, BASE2, ...
inline void c3d_remove_list(ParameterGroup& g, const std::string& base) {
  for (std::size_t k = 0;; ++k) {
    const std::string name = c3d_continuation_name(base, k);
    if (!g.find(name)) break;
    c3d_remove(g, name);
  }
}
/// The group called `name`, appended (with no id yet) when absent.
inline ParameterGroup& c3d_group(ParameterSet& ps, const std::string& name,
                                 const std::string& description) {
  if (ParameterGroup* g = ps.group(name)) return *g;
  ParameterGroup g;
  g.name = name;
  g.description = description;
  ps.groups.push_back(std::move(g));
  return ps.groups.back();
}

}  // namespace detail

/// Encodes a trial as the bytes of a C3D file (what write_c3d() writes). The analog samples
/// per frame (header word 10) are the analog rows / the frame count, and ANALOG:RATE is the
/// trial's analog rate as it is: for a source whose analog rate is not a whole multiple of its
/// point rate (1000 Hz analog with 60 Hz points, from one vendor) the file keeps the source's
/// samples and rate, and reads back the same (with the reader's warning); for a trial without
/// frames or points the samples per frame are analog rate / point rate, which must then be a
/// whole number. Throws InvalidArgument when the trial cannot be stored (inconsistent sizes,
/// analog rows that are no whole number per frame, more than 65535 points, strings over 255
/// chars ...).
inline std::string write_c3d_bytes(const Trial& trial, const C3dWriteOptions& options = {}) {
  using namespace detail;
  trial.validate();
  const std::size_t points = trial.point_count();
  // C3D stores 32-bit floats: a value beyond their range would become an infinity (which no
  // reader takes for a position), so it is refused rather than changed.
  constexpr double float_max = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < trial.positions.size(); ++i)
    if (std::abs(trial.positions[i]) > float_max) {
      const std::size_t point = (i / 3) % points, frame = i / 3 / points;
      throw_expected("C3D point coordinate ('" + trial.labels[point] + "', frame index " +
                         std::to_string(frame) + ")",
                     "a value within 32-bit float range (+-3.4e38; NaN for a gap)",
                     trial.positions[i]);
    }
  for (Eigen::Index c = 0; c < trial.analog.samples.cols(); ++c)
    for (Eigen::Index r = 0; r < trial.analog.samples.rows(); ++r)
      if (std::abs(trial.analog.samples(r, c)) > float_max)
        throw_expected("C3D analog sample ('" +
                           (static_cast<std::size_t>(c) < trial.analog.labels.size()
                                ? trial.analog.labels[static_cast<std::size_t>(c)]
                                : std::string()) +
                           "', sample index " + std::to_string(r) + ")",
                       "a value within 32-bit float range (+-3.4e38)", trial.analog.samples(r, c));
  const Eigen::Index channels = trial.analog.samples.cols();
  std::size_t spf = 0;
  std::size_t frames = trial.frame_count();
  if (channels > 0) {
    if (!(trial.analog.rate > 0) || !std::isfinite(trial.analog.rate))
      throw_expected("C3D analog rate", "a positive finite number", trial.analog.rate);
    const double ratio = trial.analog.rate / trial.rate;
    const auto rows = static_cast<std::size_t>(trial.analog.samples.rows());
    if (frames > 0) {
      spf = rows / frames;
      if (spf == 0 || rows != frames * spf)
        throw_expected(
            "C3D analog sample count",
            "a whole number of samples per frame (" + std::to_string(frames) + " frames)", rows);
    } else {
      if (!(ratio >= 0.5 && ratio <= 65535.0))
        throw_expected("C3D analog rate / point rate", "a whole number from 1 to 65535", ratio);
      spf = static_cast<std::size_t>(std::llround(ratio));
      if (spf == 0 || std::abs(ratio - static_cast<double>(spf)) > 1e-9 * ratio)
        throw_expected("C3D analog rate / point rate (a trial without frames)", "a whole number",
                       ratio);
      if (points == 0) frames = rows / spf;
      if (rows != frames * spf)
        throw_expected("C3D analog sample count (frames x samples per frame)", frames * spf, rows);
    }
    if (!trial.analog.labels.empty())
      check_size("C3D analog labels", static_cast<std::size_t>(channels),
                 trial.analog.labels.size());
  }
  if (points > 65535) throw_expected("C3D point count", "at most 65535", points);
  if (static_cast<std::size_t>(channels) * spf > 65535)
    throw_expected("C3D analog values per frame", "at most 65535",
                   static_cast<std::size_t>(channels) * spf);
  if (trial.first_frame < 0) throw_expected("C3D first frame", "0 or more", trial.first_frame);
  // No frames: last = first - 1 (the reader counts last - first + 1 frames), first at least 1.
  const std::uint64_t first =
      std::max<std::uint64_t>(static_cast<std::uint64_t>(trial.first_frame), frames == 0 ? 1 : 0);
  const std::uint64_t last = first + frames - 1;
  if (last > 0xffffffffull) throw_expected("C3D last frame", "at most 2^32 - 1", last);

  // The largest coordinate, as stored (float), sets the magnitude of POINT:SCALE
  // (c3d.org: "maximum coordinate value / 32000"); the sign says "float storage".
  float largest = 0.0f;
  for (double v : trial.positions) {
    const float x = c3d_to_float(v);
    if (std::isfinite(x)) largest = std::max(largest, std::abs(x));
  }
  const float scale = largest > 0.0f ? -(largest / 32000.0f) : -1.0f;

  // ---- parameters: the trial's groups, with the ones gaitkin owns rebuilt --------------
  ParameterSet ps = trial.parameters;
  ParameterGroup& point = c3d_group(ps, "POINT", "3-D point parameters");
  c3d_put(point, c3d_scalar("USED", ParameterType::Int16, c3d_int16_count(points)));
  if (frames <= 65535)
    c3d_put(point, c3d_scalar("FRAMES", ParameterType::Int16, c3d_int16_count(frames)));
  else
    c3d_put(point, c3d_scalar("FRAMES", ParameterType::Float, static_cast<double>(frames)));
  c3d_put(point, c3d_scalar("DATA_START", ParameterType::Int16, 0));  // patched below
  c3d_put(point, c3d_scalar("SCALE", ParameterType::Float, scale));
  c3d_put(point, c3d_scalar("RATE", ParameterType::Float, c3d_to_float(trial.rate)));
  c3d_put(point, c3d_string("UNITS", "mm"));
  // The vertical, as the C3D specification's front view (Y_SCREEN up). Trial::up is what the
  // trial says; screen axes copied from a source it no longer matches are not written.
  if (trial.up) {
    c3d_put(point, c3d_string("X_SCREEN", lab_screen_x_for(*trial.up, trial.parameters).name()));
    c3d_put(point, c3d_string("Y_SCREEN", trial.up->name()));
  } else {
    c3d_remove(point, "X_SCREEN");
    c3d_remove(point, "Y_SCREEN");
  }
  c3d_put_strings(point, "LABELS", trial.labels, 4);
  c3d_put_strings(point, "DESCRIPTIONS", trial.descriptions, 1);
  for (PointKind kind : c3d_listed_kinds) {
    const std::vector<std::string> listed = points_of_kind(trial, kind);
    if (listed.empty())
      c3d_remove_list(point, c3d_kind_list_name(kind));
    else
      c3d_put_strings(point, c3d_kind_list_name(kind), listed, 4);
  }

  ParameterGroup& an = c3d_group(ps, "ANALOG", "Analog data parameters");
  {
    const auto n = static_cast<std::size_t>(channels);
    std::vector<std::string> labels = trial.analog.labels, descriptions = trial.analog.descriptions,
                             units = trial.analog.units;
    labels.resize(n);
    for (std::size_t c = 0; c < n; ++c)
      if (labels[c].empty()) labels[c] = "Analog" + std::to_string(c + 1);
    descriptions.resize(n);
    units.resize(n);
    c3d_put(an, c3d_scalar("USED", ParameterType::Int16, c3d_int16_count(n)));
    c3d_put_strings(an, "LABELS", labels, 4);
    c3d_put_strings(an, "DESCRIPTIONS", descriptions, 1);
    c3d_put_strings(an, "UNITS", units, 1);
    c3d_put_numbers(an, "SCALE", ParameterType::Float, std::vector<double>(n, 1.0));
    c3d_put_numbers(an, "OFFSET", ParameterType::Int16, std::vector<double>(n, 0.0));
    c3d_put(an, c3d_scalar("GEN_SCALE", ParameterType::Float, 1.0));
    c3d_put(an, c3d_scalar("RATE", ParameterType::Float, c3d_to_float(trial.analog.rate)));
    c3d_remove(an, "FORMAT");  // float storage: the integer format does not apply
  }

  if (!trial.events.empty() || ps.group("EVENT")) {
    ParameterGroup& ev = c3d_group(ps, "EVENT", "Event parameters");
    const std::size_t n = trial.events.size();
    std::vector<std::string> contexts, labels, descriptions, subjects;
    std::vector<double> times, icons;
    for (const Event& e : trial.events) {
      if (!std::isfinite(e.time_s)) throw_expected("C3D event time", "a finite number", e.time_s);
      contexts.push_back(e.context);
      labels.push_back(e.label);
      descriptions.push_back(e.description);
      subjects.push_back(e.subject);
      times.push_back(0.0);  // minutes: Vicon's convention stores the whole time in seconds
      times.push_back(c3d_to_float(e.time_s));
      icons.push_back(e.icon_id);
    }
    if (n > 255) throw_expected("C3D event count", "at most 255", n);
    c3d_put(ev, c3d_scalar("USED", ParameterType::Int16, static_cast<double>(n)));
    c3d_put_strings(ev, "CONTEXTS", contexts, 1);
    c3d_put_strings(ev, "LABELS", labels, 1);
    c3d_put_strings(ev, "DESCRIPTIONS", descriptions, 1);
    c3d_put_strings(ev, "SUBJECTS", subjects, 1);
    c3d_put(ev, c3d_number("TIMES", ParameterType::Float, times, {2, static_cast<int>(n)}));
    c3d_put(ev, c3d_number("ICON_IDS", ParameterType::Int16, icons, {static_cast<int>(n)}));
    const Parameter* flags = ev.find("GENERIC_FLAGS");
    if (!flags || flags->type != ParameterType::Byte || flags->numbers.size() != n)
      c3d_put(ev, c3d_number("GENERIC_FLAGS", ParameterType::Byte, std::vector<double>(n, 0.0),
                             {static_cast<int>(n)}));
  }

  ParameterGroup& tr = c3d_group(ps, "TRIAL", "Trial parameters");
  auto split = [](std::uint64_t v) {
    const auto lo = static_cast<double>(static_cast<std::int16_t>(v & 0xffffu));
    const auto hi = static_cast<double>(static_cast<std::int16_t>((v >> 16) & 0xffffu));
    return std::vector<double>{lo, hi};
  };
  c3d_put(tr, c3d_number("ACTUAL_START_FIELD", ParameterType::Int16, split(first), {2}));
  c3d_put(tr, c3d_number("ACTUAL_END_FIELD", ParameterType::Int16, split(last), {2}));

  if (ParameterGroup* old = ps.group("GAITKIN")) old->parameters.clear();
  ParameterGroup& gk = c3d_group(ps, "GAITKIN", "Written by gaitkin");
  c3d_put(gk, c3d_string("VERSION", version_string()));
  c3d_put(gk, c3d_text("COMMAND_LINE", options.command_line));

  std::string parameters = serialize_c3d_parameters(ps);
  const std::size_t data_block = 2 + parameters.size() / 512;
  if (data_block > 65535) throw_expected("C3D data start block", "at most 65535", data_block);
  c3d_put(*ps.group("POINT"),
          c3d_scalar("DATA_START", ParameterType::Int16, c3d_int16_count(data_block)));
  parameters = serialize_c3d_parameters(ps);

  // ---- header -------------------------------------------------------------------------
  std::string out(512, '\0');
  out[0] = 2;
  out[1] = 0x50;
  set_u16_le(out, 2, static_cast<std::uint16_t>(points));
  set_u16_le(out, 4, static_cast<std::uint16_t>(static_cast<std::size_t>(channels) * spf));
  set_u16_le(out, 6, static_cast<std::uint16_t>(std::min<std::uint64_t>(first, 65535)));
  set_u16_le(out, 8, static_cast<std::uint16_t>(std::min<std::uint64_t>(last, 65535)));
  set_f32_le(out, 12, scale);
  set_u16_le(out, 16, static_cast<std::uint16_t>(data_block));
  set_u16_le(out, 18, static_cast<std::uint16_t>(spf));
  set_f32_le(out, 20, c3d_to_float(trial.rate));
  set_u16_le(out, 298, 12345);  // word 150: 4-character event labels (none in the header)
  out += parameters;

  // ---- data: frames x (points x [x y z residual] + samples x channels), float ---------
  const std::size_t per_frame = points * 4 + static_cast<std::size_t>(channels) * spf;
  const std::size_t data_at = out.size();
  out.resize(data_at + frames * per_frame * 4);
  std::size_t pos = data_at;
  for (std::size_t fr = 0; fr < frames; ++fr) {
    for (std::size_t i = 0; i < points; ++i, pos += 16) {
      const double* v = trial.positions.data() + 3 * (fr * points + i);
      if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2])) {
        set_f32_le(out, pos, 0.0f);
        set_f32_le(out, pos + 4, 0.0f);
        set_f32_le(out, pos + 8, 0.0f);
        set_f32_le(out, pos + 12, -1.0f);
      } else {
        set_f32_le(out, pos, c3d_to_float(v[0]));
        set_f32_le(out, pos + 4, c3d_to_float(v[1]));
        set_f32_le(out, pos + 8, c3d_to_float(v[2]));
        set_f32_le(out, pos + 12, 0.0f);
      }
    }
    for (std::size_t s = 0; s < spf; ++s)
      for (Eigen::Index c = 0; c < channels; ++c, pos += 4)
        set_f32_le(out, pos,
                   c3d_to_float(trial.analog.samples(static_cast<Eigen::Index>(fr * spf + s), c)));
  }
  out.resize((out.size() + 511) / 512 * 512, '\0');
  return out;
}

/// Writes a trial as a C3D file (Intel, float storage) through a temporary file renamed onto
/// `path`, so a failed write leaves any existing file untouched.
inline void write_c3d(const Trial& trial, const std::string& path,
                      const C3dWriteOptions& options = {}) {
  const std::string bytes = write_c3d_bytes(trial, options);
  detail::AtomicFile file(path);
  file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.commit();
}

}  // namespace gaitkin::io
