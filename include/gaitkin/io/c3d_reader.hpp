/// @file io/c3d_reader.hpp
/// C3D reader, written from "The C3D File Format User Guide" (c3d.org): the header, every
/// parameter group (kept in Trial::parameters), POINT and ANALOG data, all three processor
/// types (Intel, DEC/VAX, MIPS big-endian), integer and float storage. Marker positions come
/// back in millimetres (POINT:UNITS "m" x1000, "cm" x10, ...); the points POINT:ANGLES, FORCES,
/// MOMENTS, POWERS, SCALARS and REACTIONS list keep their own units and get the matching
/// PointKind. A sample whose residual word is negative, or with an infinite or NaN coordinate,
/// is NaN. Analog channels are in physical
/// units: (raw - OFFSET) * SCALE * GEN_SCALE. See docs/io.md for the full policy.
///
/// Bad input throws gaitkin::FormatError naming the file, the byte offset and what was wrong;
/// every count is checked against the bytes that remain before anything is allocated.
#pragma once

#include <Eigen/Core>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "gaitkin/detail/ascii.hpp"
#include "gaitkin/error.hpp"
#include "gaitkin/io/detail/c3d_bytes.hpp"
#include "gaitkin/io/detail/c3d_parameters.hpp"
#include "gaitkin/io/detail/file.hpp"
#include "gaitkin/lab_axes.hpp"
#include "gaitkin/parameters.hpp"
#include "gaitkin/trial.hpp"
#include "gaitkin/version.hpp"

namespace gaitkin::io {

/// Options of read_c3d() and read_c3d_bytes().
struct C3dReadOptions {
  /// A marker sample at exactly (0, 0, 0) with a valid residual is read as a gap and counted in
  /// Trial::warnings (docs/io.md, "NaN policy"); false reads it as a position at the lab's
  /// origin, as ezc3d, BTK and the other readers do.
  bool zero_markers_are_gaps = true;
  /// false: the analog samples are neither read into the trial nor converted (for a pipeline
  /// that uses no analog data: no force plates, EMG or other channels). Trial::analog keeps
  /// the channels' labels, descriptions, units and rate; its `samples` is 0 x 0, so force
  /// plates cannot be read from such a trial (io::read_force_plates() says so).
  bool analog = true;
  /// false: the points the file lists as model outputs (POINT:ANGLES, FORCES, MOMENTS, POWERS,
  /// SCALARS, REACTIONS: Vicon's stored Plug-in-Gait results, say) are left out of the trial
  /// (labels, kinds and samples), for a pipeline that computes its own. Markers and points of
  /// no listed kind are kept.
  bool model_outputs = true;
};

namespace detail {

/// The POINT list parameter that names the points of each non-marker kind.
inline const char* c3d_kind_list_name(PointKind kind) noexcept {
  switch (kind) {
    case PointKind::Angle:
      return "ANGLES";
    case PointKind::Force:
      return "FORCES";
    case PointKind::Moment:
      return "MOMENTS";
    case PointKind::Power:
      return "POWERS";
    case PointKind::Scalar:
      return "SCALARS";
    case PointKind::Reaction:
      return "REACTIONS";
    default:
      return nullptr;
  }
}
inline constexpr PointKind c3d_listed_kinds[] = {PointKind::Angle,  PointKind::Force,
                                                 PointKind::Moment, PointKind::Power,
                                                 PointKind::Scalar, PointKind::Reaction};

/// `base`, `base`2, `base`3 ...: the name of the k-th (0-based) parameter of a split list.
inline std::string c3d_continuation_name(const std::string& base, std::size_t k) {
  return k == 0 ? base : base + std::to_string(k + 1);
}

/// The strings of GROUP:BASE, BASE2, BASE3 ... concatenated (C3D splits lists longer than
/// 255 entries that way); empty when the group or BASE is absent.
inline std::vector<std::string> c3d_string_list(const ParameterGroup* g, const std::string& base) {
  std::vector<std::string> out;
  if (!g) return out;
  for (std::size_t k = 0;; ++k) {
    const Parameter* p = g->find(c3d_continuation_name(base, k));
    if (!p || p->type != ParameterType::Char) break;
    out.insert(out.end(), p->strings.begin(), p->strings.end());
  }
  return out;
}
/// The numbers of GROUP:BASE, BASE2, BASE3 ... concatenated.
inline std::vector<double> c3d_number_list(const ParameterGroup* g, const std::string& base) {
  std::vector<double> out;
  if (!g) return out;
  for (std::size_t k = 0;; ++k) {
    const Parameter* p = g->find(c3d_continuation_name(base, k));
    if (!p || p->type == ParameterType::Char) break;
    out.insert(out.end(), p->numbers.begin(), p->numbers.end());
  }
  return out;
}

/// The residual word of a float file: the C3D specification converts it to a signed integer
/// (camera mask in the high byte, residual in the low byte) and marks the sample invalid when
/// that integer is negative. Only a negative value marks a gap: -0.0 and -0.5 convert to 0
/// (valid), and so does every positive value, however large (a vendor writes the residual and
/// mask words as raw bytes, giving floats such as 1.7e38: measured samples). NaN, which is no
/// number, is invalid. Valid exactly when r > -1.
inline bool c3d_float_residual_valid(float r) noexcept { return r > -1.0f; }

/// A double as the float a C3D file stores; finite values beyond the float range become
/// infinities (a plain cast would be undefined behaviour).
inline float c3d_to_float(double v) noexcept {
  constexpr double hi = std::numeric_limits<float>::max();
  if (v > hi) return std::numeric_limits<float>::infinity();
  if (v < -hi) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(v);
}

/// Unit of POINT:UNITS -> factor to millimetres; 0 when the unit is not known.
inline double c3d_unit_to_mm(const std::string& unit) {
  std::string u;
  for (char c : unit)
    if (c != ' ') u.push_back(gaitkin::detail::ascii_lower(c));
  if (u.empty() || u == "mm" || u == "millimeter" || u == "millimeters" || u == "millimetre" ||
      u == "millimetres")
    return 1.0;
  if (u == "m" || u == "meter" || u == "meters" || u == "metre" || u == "metres") return 1000.0;
  if (u == "cm") return 10.0;
  if (u == "dm") return 100.0;
  return 0.0;
}

/// Decodes one value of the data section for a processor known at compile time.
template <C3dProcessor P>
struct C3dData {
  static std::uint16_t u16(const std::uint8_t* p) noexcept {
    if constexpr (P == C3dProcessor::Mips)
      return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
    else
      return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
  }
  static std::int16_t i16(const std::uint8_t* p) noexcept {
    return static_cast<std::int16_t>(u16(p));
  }
  static float f32(const std::uint8_t* p) noexcept {
    std::uint32_t b;
    std::memcpy(&b, p, 4);
    if constexpr (P == C3dProcessor::Mips) {
      b = (b >> 24) | ((b >> 8) & 0xff00u) | ((b << 8) & 0xff0000u) | (b << 24);
      // the memcpy read host order; the shuffle above assumes a little-endian host
    }
    if constexpr (P == C3dProcessor::Dec) return dec_to_float(b);
    return c3d_bits_to_float(b);
  }
};

/// Asks the kernel to map the pages of a fresh allocation in one call (Linux
/// MADV_POPULATE_WRITE) instead of one page fault per 4 KiB on first touch, which dominates
/// whole-file reading time on virtual machines where faults are expensive. A hint only: any
/// failure (older kernel, other system) is ignored.
inline void c3d_prefault(void* p, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t page = 4096;
  const std::uintptr_t lo = (a + page - 1) & ~(page - 1), hi = (a + bytes) & ~(page - 1);
  if (bytes >= (64u << 10) && hi > lo)
    (void)::madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_POPULATE_WRITE);
#else
  (void)p;
  (void)bytes;
#endif
}

/// True when the host stores integers little-endian (the data loops memcpy 4 bytes).
inline bool c3d_host_little_endian() noexcept {
  const std::uint16_t one = 1;
  std::uint8_t b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

/// Everything the data loops need, resolved from the header and parameters.
struct C3dLayout {
  C3dProcessor processor = C3dProcessor::Intel;
  std::uint64_t data_offset = 0;
  std::uint64_t frames = 0;
  std::uint64_t frame_bytes = 0;
  std::size_t points = 0;       ///< points stored per frame
  std::size_t kept_points = 0;  ///< points read into the trial (C3dReadOptions::model_outputs)
  std::vector<std::ptrdiff_t> point_dest;  ///< per stored point: its index in the trial, or -1
  std::size_t channels = 0;
  bool convert_analog = true;  ///< C3dReadOptions::analog
  std::size_t samples_per_frame = 0;
  bool float_storage = false;
  bool analog_unsigned = false;
  std::vector<double> point_factor;  ///< per point: raw -> output (scale x unit factor)
  /// per point: 1 when a sample at exactly (0, 0, 0) is read as a gap (markers), else 0
  std::vector<unsigned char> zero_is_gap;
  std::vector<double> analog_offset, analog_factor;  ///< per channel
};

/// The bulk conversion of the data section: one pass over the frames, no allocation.
/// `frames` holds `count` whole frames, the first being frame index `first` of the trial.
template <C3dProcessor P, bool Float>
void c3d_convert_frames(const std::uint8_t* frames, std::uint64_t first, std::uint64_t count,
                        const C3dLayout& L, double* positions, Eigen::MatrixXd& analog,
                        std::uint64_t* zero_samples) {
  using D = C3dData<P>;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  constexpr std::size_t word = Float ? 4 : 2;
  const std::size_t spf = L.samples_per_frame;
  for (std::uint64_t k = 0; k < count; ++k) {
    const std::uint64_t f = first + k;
    const std::uint8_t* p = frames + k * L.frame_bytes;
    double* row = positions + f * L.kept_points * 3;
    for (std::size_t i = 0; i < L.points; ++i, p += 4 * word) {
      const std::ptrdiff_t d = L.point_dest[i];
      if (d < 0) continue;
      double* out = row + 3 * d;
      const double m = L.point_factor[i];
      if constexpr (Float) {
        const float r = D::f32(p + 12);
        if (c3d_float_residual_valid(r)) {
          out[0] = static_cast<double>(D::f32(p)) * m;
          out[1] = static_cast<double>(D::f32(p + 4)) * m;
          out[2] = static_cast<double>(D::f32(p + 8)) * m;
          // an infinite or NaN coordinate is no position: the sample is missing
          if (!std::isfinite(out[0] + out[1] + out[2])) out[0] = out[1] = out[2] = nan;
        } else {
          out[0] = out[1] = out[2] = nan;
        }
      } else {
        if (D::i16(p + 6) >= 0) {
          out[0] = D::i16(p) * m;
          out[1] = D::i16(p + 2) * m;
          out[2] = D::i16(p + 4) * m;
        } else {
          out[0] = out[1] = out[2] = nan;
        }
      }
      // A marker at exactly the lab origin with a valid residual is a writer's gap.
      if (out[0] == 0.0 && out[1] == 0.0 && out[2] == 0.0 && L.zero_is_gap[i]) {
        out[0] = out[1] = out[2] = nan;
        ++zero_samples[d];
      }
    }
    if (!L.convert_analog) continue;
    for (std::size_t s = 0; s < spf; ++s) {
      const Eigen::Index row = static_cast<Eigen::Index>(f * spf + s);
      for (std::size_t c = 0; c < L.channels; ++c, p += word) {
        double raw;
        if constexpr (Float)
          raw = D::f32(p);
        else
          raw = L.analog_unsigned ? static_cast<double>(D::u16(p)) : D::i16(p);
        analog(row, static_cast<Eigen::Index>(c)) = (raw - L.analog_offset[c]) * L.analog_factor[c];
      }
    }
  }
}

/// Converts `count` whole frames starting at trial frame index `first` into `t`, counting
/// per point the samples at (0, 0, 0) read as gaps into `zero_samples` (one per point of the
/// trial).
inline void c3d_convert(const std::uint8_t* frames, std::uint64_t first, std::uint64_t count,
                        const C3dLayout& L, Trial& t, std::uint64_t* zero_samples) {
  double* pos = t.positions.data();
  Eigen::MatrixXd& an = t.analog.samples;
  switch (L.processor) {
    case C3dProcessor::Intel:
      if (L.float_storage)
        c3d_convert_frames<C3dProcessor::Intel, true>(frames, first, count, L, pos, an,
                                                      zero_samples);
      else
        c3d_convert_frames<C3dProcessor::Intel, false>(frames, first, count, L, pos, an,
                                                       zero_samples);
      break;
    case C3dProcessor::Dec:
      if (L.float_storage)
        c3d_convert_frames<C3dProcessor::Dec, true>(frames, first, count, L, pos, an, zero_samples);
      else
        c3d_convert_frames<C3dProcessor::Dec, false>(frames, first, count, L, pos, an,
                                                     zero_samples);
      break;
    case C3dProcessor::Mips:
      if (L.float_storage)
        c3d_convert_frames<C3dProcessor::Mips, true>(frames, first, count, L, pos, an,
                                                     zero_samples);
      else
        c3d_convert_frames<C3dProcessor::Mips, false>(frames, first, count, L, pos, an,
                                                      zero_samples);
      break;
  }
}

/// The furthest the parameter records of a file of `size` bytes may reach: the end of the
/// section as its header counts it (`blocks` from `parameter_offset`, the section's first
/// byte), or header word 9's data start when that is further (a block count too small), or,
/// when neither says more than the section header, the end of the file; the records
/// themselves say where they end.
inline std::uint64_t c3d_parameter_walk_end(std::uint64_t parameter_offset, unsigned blocks,
                                            std::uint64_t header_data_block, std::uint64_t size) {
  std::uint64_t end = parameter_offset + std::uint64_t{blocks} * 512;
  const std::uint64_t data_at = header_data_block >= 2 ? (header_data_block - 1) * 512 : 0;
  if (data_at > end) end = data_at;
  if (end <= parameter_offset + 4) end = size;
  return std::min(end, size);
}

/// Says in `t.warnings` how many marker samples at (0, 0, 0) were read as gaps, per point.
inline void c3d_report_zero_samples(Trial& t, const std::vector<std::uint64_t>& zero_samples) {
  std::uint64_t total = 0;
  std::string which;
  for (std::size_t i = 0; i < zero_samples.size(); ++i)
    if (zero_samples[i] > 0) {
      total += zero_samples[i];
      which += concat(which.empty() ? "" : ", ", t.labels[i], " ", zero_samples[i]);
    }
  if (total > 0)
    t.warnings.push_back(concat(total,
                                " marker samples at exactly (0, 0, 0) with a valid residual were "
                                "read as gaps (a missing sample some writers store as zeros): ",
                                which));
}

}  // namespace detail

namespace detail {

/// Parses the header and the parameter section held in `f` (the file's first bytes, up to at
/// least the end of the parameter section when the file is that long) of a file of
/// `file_size` bytes; fills every field of `t` but the data and allocates it. Returns the
/// layout of the data section, checked against `file_size`.
inline C3dLayout c3d_read_head(const C3dBytes& f, std::uint64_t file_size, Trial& t,
                               const C3dReadOptions& options = {}) {
  const std::uint8_t* data = f.data();
  const std::uint64_t size = file_size;
  f.need(0, 512, "C3D header (512 bytes)");
  const unsigned parameter_block = data[0];
  if (data[1] != 0x50)
    f.fail(1,
           concat("not a C3D file: header byte 2 is ", unsigned{data[1]}, ", expected 80 (0x50)"));
  if (parameter_block < 2)
    f.fail(0, concat("parameter section pointer is block ", parameter_block,
                     ", expected 2 or more (block 1 is the header)"));
  const std::uint64_t poff = (std::uint64_t{parameter_block} - 1) * 512;
  f.need(poff, 4, "parameter section header (pointed to by header byte 1)");
  const unsigned proc = data[poff + 3];
  if (proc < 84 || proc > 86)
    f.fail(poff + 3, concat("processor type ", proc,
                            " is none of 84 (Intel), 85 (DEC), 86 (MIPS); wrong parameter "
                            "section pointer?"));
  const C3dDecoder dec{static_cast<C3dProcessor>(proc)};
  const unsigned blocks = data[poff + 2];
  const std::uint64_t declared_end = poff + std::uint64_t{blocks} * 512;
  const std::uint64_t header_data_block = dec.u16(data + 16);
  const std::uint64_t walk_end = c3d_parameter_walk_end(poff, blocks, header_data_block, size);
  auto warn = [&](std::string text) { t.warnings.push_back(std::move(text)); };

  std::vector<C3dParameterLocation> where;
  C3dParameterWalk walk;
  t.parameters = parse_c3d_parameters(f, poff + 4, walk_end, dec, &where, &walk);
  for (std::string& w : walk.warnings) warn(std::move(w));
  if (blocks == 0)
    warn(concat("the parameter section header (byte ", poff + 2,
                ") says 0 blocks: its records were read up to the terminating one (byte ",
                walk.records_end, ")"));
  else if (declared_end > size)
    warn(concat("the parameter section header (byte ", poff + 2, ") says ", blocks,
                " blocks, which end at byte ", declared_end, ", past the end of the file (", size,
                " bytes): its records were read up to the terminating one"));
  else if (walk.records_end > declared_end)
    warn(concat("the parameter section header (byte ", poff + 2, ") says ", blocks,
                " blocks (to byte ", declared_end, "), but its records run on to byte ",
                walk.records_end, ": all were read"));
  const ParameterSet& ps = t.parameters;
  t.up = lab_up_from_parameters(ps);
  const ParameterGroup* point = ps.group("POINT");
  const ParameterGroup* analog = ps.group("ANALOG");
  auto location = [&](const ParameterGroup* g, const std::string& name) -> std::uint64_t {
    if (g)
      for (const C3dParameterLocation& l : where)
        if (l.group_id == g->id && gaitkin::detail::iequals(l.name, name)) return l.data_offset;
    return poff;
  };
  // A scalar number parameter (its first value), or nullopt when absent or empty.
  auto number = [&](const ParameterGroup* g, const char* name) -> std::optional<double> {
    const Parameter* p = g ? g->find(name) : nullptr;
    if (!p || p->type == ParameterType::Char || p->numbers.empty()) return std::nullopt;
    return p->numbers[0];
  };
  // A count stored as int16: values above 32767 appear negative, read them as unsigned.
  auto count = [&](const ParameterGroup* g, const char* name) -> std::optional<std::uint64_t> {
    const auto v = number(g, name);
    if (!v) return std::nullopt;
    const Parameter* p = g->find(name);
    double x = *v;
    if (p->type == ParameterType::Int16 && x < 0) x += 65536.0;
    if (!(x >= 0 && x < 4294967296.0))
      f.fail(location(g, name), concat(g->name, ":", name, " is ", *v, ", not a count"));
    return static_cast<std::uint64_t>(x);
  };

  // ---- header words (1-based word n at byte 2(n-1)), in the processor's byte order ------
  const std::uint64_t header_points = dec.u16(data + 2);
  const std::uint64_t header_analog = dec.u16(data + 4);
  std::uint64_t first = dec.u16(data + 6);
  std::uint64_t last = dec.u16(data + 8);
  const double header_scale = dec.f32(data + 12);
  const std::uint64_t header_spf = dec.u16(data + 18);
  const double header_rate = dec.f32(data + 20);

  C3dLayout L;
  L.processor = dec.processor;

  const double scale = number(point, "SCALE").value_or(header_scale);
  if (!std::isfinite(scale))
    f.fail(point && point->find("SCALE") ? location(point, "SCALE") : 12,
           concat("POINT:SCALE is ", scale, ", expected a finite number"));
  L.float_storage = scale < 0;

  t.rate = number(point, "RATE").value_or(header_rate);
  if (!(t.rate > 0) || !std::isfinite(t.rate))
    f.fail(point && point->find("RATE") ? location(point, "RATE") : 20,
           concat("point rate is ", t.rate, ", expected a positive finite number"));
  const auto analog_rate = number(analog, "RATE");

  // ---- the data start: POINT:DATA_START (the specification's rule), else header word 9 ----
  // Either must lie after the parameter records and inside the file.
  auto data_start_ok = [&](std::uint64_t block) {
    return block >= 2 && (block - 1) * 512 >= walk.records_end && (block - 1) * 512 <= size;
  };
  const std::optional<std::uint64_t> param_data_block = count(point, "DATA_START");
  std::uint64_t data_block = header_data_block;
  if (param_data_block && *param_data_block != header_data_block) {
    if (data_start_ok(*param_data_block)) {
      data_block = *param_data_block;
      warn(concat("header word 9 says the data start at block ", header_data_block,
                  ", POINT:DATA_START at block ", *param_data_block, ": read from block ",
                  *param_data_block, " (the parameter)"));
    } else if (data_start_ok(header_data_block)) {
      warn(concat("POINT:DATA_START says the data start at block ", *param_data_block,
                  ", which is not after the parameters and inside the file: read from header "
                  "word 9's block ",
                  header_data_block));
    }
  }
  if (data_block < 2)
    f.fail(16, concat("data section pointer is block ", data_block, ", expected 2 or more"));
  if (!data_start_ok(data_block))
    f.fail(16,
           concat("data section starts at block ", data_block, " (byte ", (data_block - 1) * 512,
                  "), inside the parameter section (its records run from block ", parameter_block,
                  " to byte ", walk.records_end, ") or past the end of the file"));
  L.data_offset = (data_block - 1) * 512;

  // ---- samples per frame and channels: ANALOG:RATE / POINT:RATE when it is a whole number,
  // else header word 10; channels from ANALOG:USED, else header word 3 / samples per frame.
  std::uint64_t spf = header_spf;
  bool ratio_whole = false;
  if (analog_rate && *analog_rate > 0 && std::isfinite(*analog_rate)) {
    const double ratio = *analog_rate / t.rate;
    const double whole = std::round(ratio);
    ratio_whole = whole >= 1 && whole <= 65535 && std::abs(ratio - whole) <= 1e-6 * ratio;
    if (ratio_whole && static_cast<std::uint64_t>(whole) != header_spf) {
      spf = static_cast<std::uint64_t>(whole);
      if (header_analog > 0 || header_spf > 1)
        warn(concat("header word 10 says ", header_spf,
                    " analog samples per frame, ANALOG:RATE / POINT:RATE = ", *analog_rate, " / ",
                    t.rate, " = ", spf, ": read ", spf));
    }
  }
  // Candidates for the layout: the parameters' values first, the header's as the fallback;
  // the first combination whose data the file holds wins.
  struct Analog {
    std::uint64_t channels, values;
  };
  std::vector<Analog> analog_candidates;
  const std::optional<std::uint64_t> analog_used = count(analog, "USED");
  if (analog_used && spf > 0) analog_candidates.push_back({*analog_used, *analog_used * spf});
  if (analog_used && *analog_used == 0) analog_candidates.push_back({0, 0});
  if (header_spf > 0 && header_analog % header_spf == 0)
    analog_candidates.push_back({header_analog / header_spf, header_analog});
  else if (header_analog == 0)
    analog_candidates.push_back({0, 0});
  if (analog_candidates.empty()) {
    if (header_spf == 0)
      f.fail(18, concat("header says ", header_analog,
                        " analog values per frame but 0 analog samples per frame"));
    f.fail(4,
           concat("header says ", header_analog, " analog values per frame, not a multiple of the ",
                  header_spf, " samples per frame, and the file has no ANALOG:USED"));
  }
  std::vector<std::uint64_t> point_candidates;
  const std::optional<std::uint64_t> point_used = count(point, "USED");
  if (point_used) point_candidates.push_back(*point_used);
  point_candidates.push_back(header_points);

  // Frames: TRIAL:ACTUAL_START_FIELD / END_FIELD hold 32-bit frame numbers as (low word, high
  // word) for trials of more than 65535 frames; else the header's range, checked against
  // POINT:FRAMES (int16 read as unsigned, or float), which wins when the two disagree.
  const ParameterGroup* trial_group = ps.group("TRIAL");
  auto field = [&](const char* name) -> std::optional<std::uint64_t> {
    const Parameter* p = trial_group ? trial_group->find(name) : nullptr;
    if (!p || p->type != ParameterType::Int16 || p->numbers.size() < 2) return std::nullopt;
    const auto lo = static_cast<std::uint64_t>(static_cast<int>(p->numbers[0]) & 0xffff);
    const auto hi = static_cast<std::uint64_t>(static_cast<int>(p->numbers[1]) & 0xffff);
    return lo | (hi << 16);
  };
  const auto trial_first = field("ACTUAL_START_FIELD");
  const auto trial_last = field("ACTUAL_END_FIELD");
  const bool from_trial = trial_first && trial_last;
  if (from_trial) {
    first = *trial_first;
    last = *trial_last;
  }
  if (first > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
    f.fail(6, concat("first frame ", first, " is out of range"));
  std::vector<std::uint64_t> frame_candidates;
  std::optional<std::uint64_t> param_frames;
  if (!from_trial) {
    if (const Parameter* pf = point ? point->find("FRAMES") : nullptr;
        pf && pf->type != ParameterType::Char && !pf->numbers.empty()) {
      double v = pf->numbers[0];
      if (pf->type == ParameterType::Int16 && v < 0) v += 65536.0;
      const bool int_stored = pf->type != ParameterType::Float;
      if (v >= 0 && v < 4294967296.0 && v == std::floor(v) && !(int_stored && v == 65535))
        param_frames = static_cast<std::uint64_t>(v);
    }
    if (param_frames) frame_candidates.push_back(*param_frames);
  }
  if (last + 1 >= first) frame_candidates.push_back(last + 1 - first);
  if (frame_candidates.empty())
    f.fail(8, concat("last frame ", last, " is before first frame ", first,
                     " and POINT:FRAMES gives no frame count"));

  const std::uint64_t word = L.float_storage ? 4 : 2;
  const std::uint64_t available = L.data_offset < size ? size - L.data_offset : 0;
  auto fits = [&](std::uint64_t points, std::uint64_t values, std::uint64_t frames) {
    const std::uint64_t bytes = (points * 4 + values) * word;
    return frames == 0 || bytes == 0 || available / bytes >= frames;
  };
  std::uint64_t points = point_candidates.front(), frames = frame_candidates.front();
  Analog an = analog_candidates.front();
  [&] {
    for (std::uint64_t p : point_candidates)
      for (const Analog& a : analog_candidates)
        for (std::uint64_t n : frame_candidates)
          if (fits(p, a.values, n)) {
            points = p;
            an = a;
            frames = n;
            return;
          }
  }();
  if (point_used && *point_used != header_points)
    warn(concat("header word 2 says ", header_points, " points, POINT:USED says ", *point_used,
                ": read ", points,
                points == *point_used
                    ? " (the parameter)"
                    : " (the header; the file is too short for the parameter's)"));
  if (an.values != header_analog)
    warn(concat("header word 3 says ", header_analog,
                " analog values per frame, ANALOG:USED x samples per frame = ",
                analog_used ? *analog_used : 0, " x ", spf, " = ",
                analog_used ? *analog_used * spf : 0, ": read ", an.channels, " channels of ",
                an.channels == 0 ? 0 : an.values / an.channels, " samples"));
  else if (analog_used && an.channels != *analog_used)
    warn(concat(
        "ANALOG:USED says ", *analog_used, " channels, the header ", an.channels, " (",
        header_analog, " values per frame / ", spf,
        " samples per frame): read the header's (the file is too short for the parameter's)"));
  if (param_frames && last + 1 < first)
    warn(concat("the header's frames ", first, " to ", last,
                " are not a range: read POINT:FRAMES's ", frames, " frames from frame ", first));
  if (param_frames && frame_candidates.size() > 1 && frame_candidates[0] != frame_candidates[1])
    warn(concat("the header's frames ", first, " to ", last, " make ", last + 1 - first,
                " frames, POINT:FRAMES says ", *param_frames, ": read ", frames,
                frames == *param_frames
                    ? " (the parameter)"
                    : " (the header; the file is too short for the parameter's)"));
  if (!ratio_whole && analog_rate && an.channels > 0)
    warn(concat("ANALOG:RATE (", *analog_rate, " Hz) is not a whole multiple of POINT:RATE (",
                t.rate, " Hz): read ", an.values / an.channels,
                " samples per frame (header word 10), analog rate kept at ", *analog_rate, " Hz"));
  L.points = static_cast<std::size_t>(points);
  L.channels = static_cast<std::size_t>(an.channels);
  L.samples_per_frame = an.channels == 0 ? 0 : static_cast<std::size_t>(an.values / an.channels);
  L.frames = frames;
  t.first_frame = static_cast<int>(first);
  if (!L.float_storage && scale == 0 && L.points > 0)
    f.fail(point && point->find("SCALE") ? location(point, "SCALE") : 12,
           "POINT:SCALE is 0 with integer storage: every position would read as 0");
  L.frame_bytes = (std::uint64_t{L.points} * 4 + an.values) * word;
  if (L.frames > 0 && L.frame_bytes > 0 && available / L.frame_bytes < L.frames)
    f.fail(L.data_offset + (available / L.frame_bytes) * L.frame_bytes,
           concat("data section ends inside frame ", available / L.frame_bytes + 1, " of ",
                  L.frames, " (", L.frame_bytes, " bytes per frame, the file has ", size,
                  " bytes): truncated file?"));
  if (L.points == 0) t.frames_without_points = static_cast<std::size_t>(L.frames);

  // ---- point labels, kinds, units ---------------------------------------------------------
  std::vector<std::string> labels = c3d_string_list(point, "LABELS");
  std::vector<std::string> descriptions = c3d_string_list(point, "DESCRIPTIONS");
  t.labels.resize(L.points);
  t.descriptions.resize(L.points);
  t.kinds.assign(L.points, PointKind::Marker);
  for (std::size_t i = 0; i < L.points; ++i) {
    t.labels[i] = i < labels.size() ? labels[i] : "*" + std::to_string(i + 1);
    if (i < descriptions.size()) t.descriptions[i] = descriptions[i];
  }
  for (PointKind kind : c3d_listed_kinds) {
    const std::vector<std::string> listed = c3d_string_list(point, c3d_kind_list_name(kind));
    for (const std::string& name : listed) {
      if (name.empty()) continue;
      bool exact = false;
      for (std::size_t i = 0; i < L.points; ++i)
        if (t.labels[i] == name) {
          t.kinds[i] = kind;
          exact = true;
        }
      if (exact) continue;
      const std::string bare = Trial::strip_subject_prefix(name);
      for (std::size_t i = 0; i < L.points; ++i)
        if (Trial::strip_subject_prefix(t.labels[i]) == bare) t.kinds[i] = kind;
    }
  }
  const Parameter* units = point ? point->find("UNITS") : nullptr;
  t.source_units = "mm";
  if (units && units->type == ParameterType::Char && !units->strings.empty() &&
      !units->strings[0].empty())
    t.source_units = units->strings[0];
  const double unit_factor = c3d_unit_to_mm(t.source_units);
  if (unit_factor == 0)
    f.fail(location(point, "UNITS"), concat("POINT:UNITS '", t.source_units,
                                            "' is not a length unit gaitkin knows (mm, cm, m)"));
  L.point_factor.resize(L.points);
  L.zero_is_gap.resize(L.points);
  for (std::size_t i = 0; i < L.points; ++i) {
    L.point_factor[i] =
        (L.float_storage ? 1.0 : scale) * (t.kinds[i] == PointKind::Marker ? unit_factor : 1.0);
    L.zero_is_gap[i] = options.zero_markers_are_gaps && t.kinds[i] == PointKind::Marker;
  }
  // The points read into the trial: all, or (model_outputs = false) all but the listed
  // model outputs, kept in file order.
  L.point_dest.assign(L.points, -1);
  L.kept_points = 0;
  for (std::size_t i = 0; i < L.points; ++i) {
    const bool output = t.kinds[i] != PointKind::Marker;  // the reader sets listed kinds only
    if (!options.model_outputs && output) continue;
    const std::size_t d = L.kept_points++;
    L.point_dest[i] = static_cast<std::ptrdiff_t>(d);
    if (d == i) continue;
    t.labels[d] = std::move(t.labels[i]);
    t.descriptions[d] = std::move(t.descriptions[i]);
    t.kinds[d] = t.kinds[i];
  }
  t.labels.resize(L.kept_points);
  t.descriptions.resize(L.kept_points);
  t.kinds.resize(L.kept_points);
  if (L.kept_points == 0) t.frames_without_points = static_cast<std::size_t>(L.frames);

  // ---- analog -----------------------------------------------------------------------------
  t.analog.labels = c3d_string_list(analog, "LABELS");
  t.analog.descriptions = c3d_string_list(analog, "DESCRIPTIONS");
  t.analog.units = c3d_string_list(analog, "UNITS");
  t.analog.labels.resize(L.channels);
  for (std::size_t c = 0; c < L.channels; ++c)
    if (t.analog.labels[c].empty()) t.analog.labels[c] = "Analog" + std::to_string(c + 1);
  t.analog.descriptions.resize(L.channels);
  t.analog.units.resize(L.channels);
  t.analog.rate =
      number(analog, "RATE").value_or(t.rate * static_cast<double>(L.samples_per_frame));
  if (!std::isfinite(t.analog.rate) || t.analog.rate < 0 || (L.channels > 0 && t.analog.rate == 0))
    f.fail(location(analog, "RATE"),
           concat("ANALOG:RATE is ", t.analog.rate, ", expected a positive finite number"));
  {
    const std::vector<double> scales = c3d_number_list(analog, "SCALE");
    const std::vector<double> offsets = c3d_number_list(analog, "OFFSET");
    const double gen_scale = number(analog, "GEN_SCALE").value_or(1.0);
    if (!std::isfinite(gen_scale))
      f.fail(location(analog, "GEN_SCALE"),
             concat("ANALOG:GEN_SCALE is ", gen_scale, ", expected a finite number"));
    const Parameter* format = analog ? analog->find("FORMAT") : nullptr;
    L.analog_unsigned = format && format->type == ParameterType::Char && !format->strings.empty() &&
                        gaitkin::detail::iequals(format->strings[0], "UNSIGNED");
    if (gen_scale == 0.0 && L.channels > 0)
      t.warnings.push_back("ANALOG:GEN_SCALE is 0: every analog sample reads as 0");
    L.analog_offset.assign(L.channels, 0.0);
    L.analog_factor.assign(L.channels, gen_scale);
    for (std::size_t c = 0; c < L.channels; ++c) {
      if (c < scales.size()) {
        if (!std::isfinite(scales[c]))
          f.fail(location(analog, "SCALE"), concat("ANALOG:SCALE of channel ", c + 1, " is ",
                                                   scales[c], ", expected a finite number"));
        L.analog_factor[c] = scales[c] * gen_scale;
        if (scales[c] == 0.0 && gen_scale != 0.0)
          t.warnings.push_back(concat("ANALOG:SCALE of channel ", c + 1, " (", t.analog.labels[c],
                                      ") is 0: its samples read as 0"));
      }
      if (c < offsets.size()) {
        double off = offsets[c];
        if (L.analog_unsigned && off < 0) off += 65536.0;  // unsigned offsets stored as int16
        L.analog_offset[c] = off;
      }
    }
  }

  // ---- the data section, in bulk --------------------------------------------------------
  // Sizes are bounded by the data section checked above (at most 3x and 4x its bytes).
  const auto values = static_cast<std::size_t>(L.frames * L.kept_points * 3);
  t.positions.reserve(values);
  c3d_prefault(t.positions.data(), values * sizeof(double));
  t.positions.resize(values);
  L.convert_analog = options.analog;
  if (L.channels > 0 && L.convert_analog) {
    t.analog.samples.resize(static_cast<Eigen::Index>(L.frames * L.samples_per_frame),
                            static_cast<Eigen::Index>(L.channels));
    c3d_prefault(t.analog.samples.data(),
                 static_cast<std::size_t>(t.analog.samples.size()) * sizeof(double));
  }
  // ---- events -------------------------------------------------------------------------
  if (const ParameterGroup* ev = ps.group("EVENT")) {
    const std::vector<double> times = c3d_number_list(ev, "TIMES");
    std::uint64_t n = times.size() / 2;
    if (const auto used = count(ev, "USED")) {
      if (*used > times.size() / 2)
        f.fail(location(ev, "TIMES"),
               concat("EVENT:TIMES holds ", times.size(), " values, EVENT:USED says ", *used,
                      " events (2 values each)"));
      n = *used;
    }
    const auto contexts = c3d_string_list(ev, "CONTEXTS");
    const auto ev_labels = c3d_string_list(ev, "LABELS");
    const auto ev_descriptions = c3d_string_list(ev, "DESCRIPTIONS");
    const auto subjects = c3d_string_list(ev, "SUBJECTS");
    const auto icons = c3d_number_list(ev, "ICON_IDS");
    t.events.resize(static_cast<std::size_t>(n));
    for (std::size_t e = 0; e < n; ++e) {
      Event& event = t.events[e];
      const double minutes = times[2 * e], seconds = times[2 * e + 1];
      if (!std::isfinite(minutes) || !std::isfinite(seconds))
        f.fail(location(ev, "TIMES") + 8 * e,
               concat("EVENT:TIMES of event ", e + 1, " is not finite"));
      event.time_s = 60.0 * minutes + seconds;
      if (e < contexts.size()) event.context = contexts[e];
      if (e < ev_labels.size()) event.label = ev_labels[e];
      if (e < ev_descriptions.size()) event.description = ev_descriptions[e];
      if (e < subjects.size()) event.subject = subjects[e];
      if (e < icons.size() && std::abs(icons[e]) < 65536.0)  // NaN fails too: no UB cast
        event.icon_id = static_cast<int>(icons[e]);
    }
  }
  if (L.frames > 0 && L.frame_bytes > 0 && !c3d_host_little_endian())
    throw Error("gaitkin's C3D reader supports little-endian hosts only");
  return L;
}

}  // namespace detail

/// Reads a C3D file held in memory; `name_for_errors` names it in FormatError messages.
/// Throws FormatError for anything the format does not allow (see docs/io.md).
inline Trial read_c3d_bytes(const std::uint8_t* data, std::size_t size,
                            const std::string& name_for_errors,
                            const C3dReadOptions& options = {}) {
  const detail::C3dBytes f(data, size, name_for_errors);
  Trial t;
  const detail::C3dLayout L = detail::c3d_read_head(f, size, t, options);
  std::vector<std::uint64_t> zero_samples(L.kept_points, 0);
  if (L.frames > 0 && L.frame_bytes > 0)
    detail::c3d_convert(data + L.data_offset, 0, L.frames, L, t, zero_samples.data());
  detail::c3d_report_zero_samples(t, zero_samples);
  return t;
}

/// Reads a C3D file. Throws IoError when it cannot be read, FormatError when it is not valid.
/// The header and parameters are read first, then the data section in blocks of about 256 KiB
/// converted straight into the trial (no copy of the whole file is held).
inline Trial read_c3d(const std::string& path, const C3dReadOptions& options = {}) {
  struct File {
    std::FILE* f;
    ~File() { std::fclose(f); }
  };
  std::FILE* raw = std::fopen(path.c_str(), "rb");
  if (!raw) throw IoError(path, std::string("cannot open for reading: ") + std::strerror(errno));
  const File file{raw};
  if (std::fseek(raw, 0, SEEK_END) != 0) throw IoError(path, "cannot seek");
  const long end = std::ftell(raw);
  if (end < 0) throw IoError(path, "cannot determine the file size");
  const auto size = static_cast<std::uint64_t>(end);
  auto read_at = [&](std::uint64_t offset, std::uint8_t* to, std::uint64_t n) {
    if (std::fseek(raw, static_cast<long>(offset), SEEK_SET) != 0 ||
        std::fread(to, 1, static_cast<std::size_t>(n), raw) != n)
      throw IoError(path, "short read at byte " + std::to_string(offset));
  };
  // Scratch buffers kept per thread between calls (at most a few hundred KiB each; released
  // after an unusually large file), so reading many files does not churn the allocator.
  struct Scratch {
    std::vector<std::uint8_t> head, chunk;
  };
  static thread_local Scratch scratch;
  struct Release {
    ~Release() {
      for (std::vector<std::uint8_t>* v : {&scratch.head, &scratch.chunk})
        if (v->capacity() > (4u << 20)) std::vector<std::uint8_t>().swap(*v);
    }
  } release;
  // The head: header block, then the parameter section as far as its own header says.
  std::vector<std::uint8_t>& head = scratch.head;
  head.resize(static_cast<std::size_t>(std::min<std::uint64_t>(size, 512)));
  read_at(0, head.data(), head.size());
  auto grow = [&](std::uint64_t to) {
    to = std::min(to, size);
    if (to <= head.size()) return;
    const std::size_t old = head.size();
    head.resize(static_cast<std::size_t>(to));
    read_at(old, head.data() + old, to - old);
  };
  if (head.size() == 512 && head[0] >= 2) {
    const std::uint64_t poff = (std::uint64_t{head[0]} - 1) * 512;
    grow(poff + 4);
    if (head.size() == poff + 4) {
      // Header word 9 in the processor's byte order (MIPS: big-endian).
      const std::uint64_t data_block =
          head[poff + 3] == 86 ? (std::uint64_t{head[16]} << 8) | head[17]
                               : std::uint64_t{head[16]} | (std::uint64_t{head[17]} << 8);
      grow(detail::c3d_parameter_walk_end(poff, head[poff + 2], data_block, size));
    }
  }
  Trial t;
  const detail::C3dLayout L =
      detail::c3d_read_head(detail::C3dBytes(head.data(), head.size(), path), size, t, options);
  std::vector<std::uint64_t> zero_samples(L.kept_points, 0);
  if (L.frames == 0 || L.frame_bytes == 0) return t;
  const std::uint64_t per_chunk = std::max<std::uint64_t>(1, (256u << 10) / L.frame_bytes);
  std::vector<std::uint8_t>& chunk = scratch.chunk;
  chunk.resize(static_cast<std::size_t>(std::min(per_chunk, L.frames) * L.frame_bytes));
  for (std::uint64_t first = 0; first < L.frames; first += per_chunk) {
    const std::uint64_t n = std::min(per_chunk, L.frames - first);
    read_at(L.data_offset + first * L.frame_bytes, chunk.data(), n * L.frame_bytes);
    detail::c3d_convert(chunk.data(), first, n, L, t, zero_samples.data());
  }
  detail::c3d_report_zero_samples(t, zero_samples);
  return t;
}

/// Labels of the points of one C3D type list ("ANGLES", "FORCES", "MOMENTS", "POWERS",
/// "SCALARS", "REACTIONS": from Trial::kinds, labels exactly as in Trial::labels), or, for any
/// other name ("MODELED_MARKERS" ...), the strings of POINT:<name> (+ <name>2 ...) as stored.
inline std::vector<std::string> point_group_list(const Trial& trial, const std::string& name) {
  std::vector<std::string> out;
  for (PointKind kind : detail::c3d_listed_kinds) {
    if (!gaitkin::detail::iequals(name, detail::c3d_kind_list_name(kind))) continue;
    for (std::size_t i = 0; i < trial.labels.size() && i < trial.kinds.size(); ++i)
      if (trial.kinds[i] == kind) out.push_back(trial.labels[i]);
    return out;
  }
  return detail::c3d_string_list(trial.parameters.group("POINT"), name);
}

/// Labels of the points of one kind, in point order.
inline std::vector<std::string> points_of_kind(const Trial& trial, PointKind kind) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < trial.labels.size() && i < trial.kinds.size(); ++i)
    if (trial.kinds[i] == kind) out.push_back(trial.labels[i]);
  return out;
}

/// Subject names of a C3D trial (SUBJECTS:NAMES), empty when the file has none.
inline std::vector<std::string> c3d_subject_names(const Trial& trial) {
  return detail::c3d_string_list(trial.parameters.group("SUBJECTS"), "NAMES");
}

/// Label prefixes of a C3D trial's subjects (SUBJECTS:LABEL_PREFIXES, e.g. "A22:"), empty
/// when the file has none or does not use prefixes (SUBJECTS:USES_PREFIXES = 0).
inline std::vector<std::string> c3d_subject_prefixes(const Trial& trial) {
  const ParameterGroup* g = trial.parameters.group("SUBJECTS");
  if (!g) return {};
  if (const Parameter* uses = g->find("USES_PREFIXES");
      uses && uses->type != ParameterType::Char && !uses->numbers.empty() && uses->numbers[0] == 0)
    return {};
  return detail::c3d_string_list(g, "LABEL_PREFIXES");
}

}  // namespace gaitkin::io
