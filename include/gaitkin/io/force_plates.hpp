/// @file io/force_plates.hpp
/// The C3D FORCE_PLATFORM group of a trial read into ForcePlate descriptions
/// (gaitkin/pig/force_plates.hpp): TYPE, CHANNEL, CORNERS, ORIGIN (with its sign convention
/// resolved), CAL_MATRIX, the ZERO baseline, the units of the moment channels and the analog
/// converter's saturation limits. A plate gaitkin cannot use gets its reason in
/// ForcePlate::problem and the other plates are read as usual. docs/kinetics.md has the rules
/// and the files they were checked on.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "gaitkin/detail/ascii.hpp"
#include "gaitkin/error.hpp"
#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/parameters.hpp"
#include "gaitkin/pig/force_plates.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin::io {

/// How read_force_plates() treats FORCE_PLATFORM:ZERO.
enum class PlateBaseline {
  Zero,  ///< subtract each channel's mean over the ZERO frames when they are valid (default)
  None,  ///< never subtract a baseline (the channels as stored)
};

/// Options of read_force_plates().
struct ForcePlateReadOptions {
  PlateBaseline baseline = PlateBaseline::Zero;
};

namespace detail {

inline double number_at(const std::vector<double>& v, std::size_t i) {
  return i < v.size() ? v[i] : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace detail

/// The trial's force plates, in FORCE_PLATFORM order (empty when the trial has no
/// FORCE_PLATFORM group or its USED is not 1 to 64). Per plate:
/// - TYPE 1, 2, 3 or 4; CHANNEL (1-based ANALOG channels, checked against the channels the
///   trial has); CORNERS and ORIGIN in POINT:UNITS, converted to mm like the markers;
///   CAL_MATRIX (6, 6, USED) for type 4, stored column by column (C3D manual);
/// - ORIGIN's sign: the C3D manual's ORIGIN points from the plate's measurement origin to the
///   centre of its working surface, so its z is negative (the surface is above the origin, the
///   plate's z points down). Vicon Nexus and older AMTI set-ups store the opposite vector
///   (z > 0): such a vector is negated (types 2 and 4; types 1 and 3 only z), and a note says
///   so. The evidence (Movement_trial's moments, the centre of pressure under the foot) is in
///   docs/kinetics.md;
/// - moment channels in N x POINT:UNITS (N.mm in a millimetre file), whatever ANALOG:UNITS
///   says: the C3D manual asks for one length unit throughout, and sample_03's files label
///   their moment channels "Nm" while their values are N.mm (read as N.m, the centre of
///   pressure lands tens of metres from the plate); type 1's Px, Py in POINT:UNITS;
/// - ZERO = (first, last): frames counted from the trial's first stored frame (1 = the first
///   frame in the file, whatever its number: gait-pig-nz.c3d starts at frame 300 and says 1..10);
///   0 means 1 (C3D manual); (0, 0) means no baseline; a range that is empty (first > last, as
///   Nexus writes (1, 0)) or outside the trial is not used, with a note;
/// - saturation: in a file with integer samples, a channel at the int16 (or unsigned) limit is
///   a saturated converter: that sample's wrench is NaN.
/// Throws nothing for a bad plate: ForcePlate::problem says why it is unusable; throws
/// InvalidArgument for a trial read without its analog samples (C3dReadOptions::analog).
inline std::vector<ForcePlate> read_force_plates(const Trial& trial,
                                                 const ForcePlateReadOptions& options = {}) {
  std::vector<ForcePlate> plates;
  const ParameterGroup* fp = trial.parameters.group("FORCE_PLATFORM");
  if (!fp) return plates;
  const Parameter* used = fp->find("USED");
  if (!used || used->numbers.empty()) return plates;
  const double used_value = used->numbers.front();
  if (!(used_value >= 1) || !(used_value <= 64)) return plates;
  const auto n = static_cast<std::size_t>(used_value);
  // A trial read without its analog samples (C3dReadOptions::analog = false) keeps the
  // channels' names but not their samples: its plates cannot be read, and saying so beats
  // plates that are silently unusable.
  if (!trial.analog.labels.empty() && trial.analog.samples.size() == 0 && trial.frame_count() > 0)
    throw InvalidArgument("the trial's " + std::to_string(n) +
                          " force plates cannot be read: it was read without its analog samples "
                          "(C3dReadOptions::analog = false)");

  const std::vector<double> types = detail::c3d_number_list(fp, "TYPE");
  const Parameter* channel = fp->find("CHANNEL");
  const std::vector<double> corners = detail::c3d_number_list(fp, "CORNERS");
  const std::vector<double> origins = detail::c3d_number_list(fp, "ORIGIN");
  const Parameter* cal = fp->find("CAL_MATRIX");
  const ParameterGroup* point = trial.parameters.group("POINT");
  const Parameter* punits = point ? point->find("UNITS") : nullptr;
  double length = 1.0;
  if (punits && !punits->strings.empty()) length = detail::c3d_unit_to_mm(punits->strings[0]);
  if (length == 0) length = 1.0;  // the reader refused other units for markers already
  const auto channels = static_cast<Eigen::Index>(trial.analog.samples.cols());

  // Saturation: integer samples (POINT:SCALE > 0) have a raw range the converter cannot exceed.
  const ParameterGroup* analog = trial.parameters.group("ANALOG");
  const Parameter* pscale = point ? point->find("SCALE") : nullptr;
  const bool integer_samples = pscale && !pscale->numbers.empty() && pscale->numbers[0] > 0;
  const Parameter* aformat = analog ? analog->find("FORMAT") : nullptr;
  const bool unsigned_samples = aformat && !aformat->strings.empty() &&
                                gaitkin::detail::iequals(aformat->strings[0], "UNSIGNED");
  const std::vector<double> ascale = detail::c3d_number_list(analog, "SCALE");
  const std::vector<double> aoffset = detail::c3d_number_list(analog, "OFFSET");
  const Parameter* gen = analog ? analog->find("GEN_SCALE") : nullptr;
  const double gen_scale = gen && !gen->numbers.empty() ? gen->numbers[0] : 1.0;

  // ZERO: one range for every plate.
  std::size_t zero_first = 1, zero_last = 0;  // frame indices (0-based), empty by default
  std::string zero_note;
  if (options.baseline == PlateBaseline::Zero) {
    const std::vector<double> zero = detail::c3d_number_list(fp, "ZERO");
    if (zero.size() >= 2 && std::isfinite(zero[0]) && std::isfinite(zero[1]) &&
        !(zero[0] == 0 && zero[1] == 0)) {
      const double a = std::max(1.0, zero[0]), b = zero[1];
      const double frames = static_cast<double>(trial.frame_count());
      if (a > b)
        zero_note = gaitkin::detail::concat("FORCE_PLATFORM:ZERO is (", zero[0], ", ", zero[1],
                                            "), an empty range: no baseline removed");
      else if (b > frames)
        zero_note = gaitkin::detail::concat("FORCE_PLATFORM:ZERO (", zero[0], ", ", zero[1],
                                            ") reaches past the ", frames,
                                            " frames of the trial: no baseline removed");
      else {
        zero_first = static_cast<std::size_t>(a) - 1;
        zero_last = static_cast<std::size_t>(b) - 1;
      }
    }
  }

  for (std::size_t p = 0; p < n; ++p) {
    ForcePlate plate;
    plate.number = static_cast<int>(p + 1);
    const double type = detail::number_at(types, p);
    plate.type = std::isfinite(type) ? static_cast<int>(type) : 0;
    if (!std::isfinite(type)) plate.problem = "FORCE_PLATFORM:TYPE has no entry for this plate";
    const int needed = force_plate_channel_count(plate.type);

    // CHANNEL (k, USED): the first `needed` entries of column p.
    if (plate.problem.empty() && needed > 0) {
      const int rows = channel && !channel->dimensions.empty() ? channel->dimensions[0]
                       : channel                               ? 1
                                                               : 0;
      if (!channel || rows < needed ||
          channel->numbers.size() < static_cast<std::size_t>(rows) * (p + 1)) {
        plate.problem = gaitkin::detail::concat("FORCE_PLATFORM:CHANNEL does not list the ", needed,
                                                " channels a type ", plate.type, " plate needs");
      } else {
        for (int k = 0; k < needed; ++k) {
          const double c = channel->numbers[static_cast<std::size_t>(rows) * p + k];
          if (!(c >= 1) || !(c <= static_cast<double>(channels)) || c != std::floor(c)) {
            plate.problem = gaitkin::detail::concat("FORCE_PLATFORM:CHANNEL names analog channel ",
                                                    c, ", outside the trial's ", channels,
                                                    " channels (ANALOG:USED)");
            break;
          }
          plate.channels.push_back(static_cast<Eigen::Index>(c) - 1);
        }
      }
    }
    // CORNERS (3, 4, USED) and ORIGIN (3, USED).
    if (corners.size() < 12 * (p + 1)) {
      if (plate.problem.empty()) plate.problem = "FORCE_PLATFORM:CORNERS has no entry for it";
    } else {
      for (int k = 0; k < 4; ++k)
        for (int a = 0; a < 3; ++a)
          plate.corners[static_cast<std::size_t>(k)][a] = corners[12 * p + 3 * k + a] * length;
    }
    if (origins.size() < 3 * (p + 1)) {
      if (plate.problem.empty()) plate.problem = "FORCE_PLATFORM:ORIGIN has no entry for it";
    } else {
      Eigen::Vector3d o(origins[3 * p], origins[3 * p + 1], origins[3 * p + 2]);
      o *= length;
      if (plate.type == 1) o.head<2>().setZero();  // ignored for type 1 (C3D manual)
      if (o.z() > 0) {
        plate.notes.push_back(gaitkin::detail::concat(
            "FORCE_PLATFORM:ORIGIN z is ", origins[3 * p + 2],
            " > 0: read as the vector from the working surface to the measurement origin (the "
            "convention of Vicon and older AMTI set-ups) and reversed to the C3D manual's"));
        if (plate.type == 2 || plate.type == 4)
          o = -o;
        else
          o.z() = -o.z();
      }
      plate.origin = o;
    }
    // CAL_MATRIX for type 4: (6, 6, USED), column order.
    if (plate.type == 4 && plate.problem.empty()) {
      const std::size_t need = 36 * (p + 1);
      if (!cal || cal->numbers.size() < need ||
          (cal->dimensions.size() >= 2 && (cal->dimensions[0] != 6 || cal->dimensions[1] != 6))) {
        plate.problem = gaitkin::detail::concat(
            "type 4 needs a 6 x 6 FORCE_PLATFORM:CAL_MATRIX for plate ", p + 1, "; the file has ",
            cal ? cal->numbers.size() : std::size_t{0}, " values");
      } else {
        for (int c = 0; c < 6; ++c)
          for (int r = 0; r < 6; ++r) plate.calibration(r, c) = cal->numbers[36 * p + r + 6 * c];
      }
    }
    finish_force_plate(plate);
    if (!plate.usable()) {
      plates.push_back(std::move(plate));
      continue;
    }

    // Units: moment channels (types 1 and 2: Tz, Mx..Mz; type 4's calibrated rows) and type 1's
    // Px, Py in N x POINT:UNITS and POINT:UNITS, whatever ANALOG:UNITS says (see above).
    std::vector<double> unit(plate.channels.size(), 1.0);
    if (plate.type == 1 || plate.type == 2)
      for (std::size_t k = 3; k < 6; ++k) unit[k] = length;
    else if (plate.type == 4)
      plate.calibration.bottomRows<3>() *= length;
    // Type 3's a, b, az0 are in POINT:UNITS and were converted with ORIGIN.
    bool scaled = false;
    for (double u : unit) scaled = scaled || u != 1.0;

    // Saturation limits in physical units.
    if (integer_samples) {
      const double lo_raw = unsigned_samples ? 0.0 : -32768.0;
      const double hi_raw = unsigned_samples ? 65535.0 : 32767.0;
      for (Eigen::Index c : plate.channels) {
        const auto i = static_cast<std::size_t>(c);
        const double s = (i < ascale.size() ? ascale[i] : 1.0) * gen_scale;
        double off = i < aoffset.size() ? aoffset[i] : 0.0;
        if (unsigned_samples && off < 0) off += 65536.0;
        const double a = (lo_raw - off) * s, b = (hi_raw - off) * s;
        plate.saturation_low.push_back(s == 0 ? -std::numeric_limits<double>::infinity()
                                              : std::min(a, b));
        plate.saturation_high.push_back(s == 0 ? std::numeric_limits<double>::infinity()
                                               : std::max(a, b));
      }
    }

    // Baseline over the ZERO frames: the mean of each channel.
    if (zero_first <= zero_last) {
      const std::size_t spf =
          trial.frame_count() > 0
              ? static_cast<std::size_t>(trial.analog.samples.rows()) / trial.frame_count()
              : 0;
      const std::size_t s0 = zero_first * spf, s1 = (zero_last + 1) * spf;
      if (spf > 0 && s1 <= static_cast<std::size_t>(trial.analog.samples.rows())) {
        bool finite = true;
        for (std::size_t k = 0; k < plate.channels.size(); ++k) {
          double sum = 0;
          for (std::size_t s = s0; s < s1; ++s)
            sum += trial.analog.samples(static_cast<Eigen::Index>(s), plate.channels[k]);
          plate.baseline[k] = sum / static_cast<double>(s1 - s0);
          finite = finite && std::isfinite(plate.baseline[k]);
        }
        if (!finite) {
          std::fill(plate.baseline.begin(), plate.baseline.end(), 0.0);
          plate.notes.push_back(
              "the ZERO frames hold missing or non-finite samples: no baseline "
              "removed");
        }
      }
    } else if (!zero_note.empty()) {
      plate.notes.push_back(zero_note);
    }
    if (scaled) plate.channel_scale = unit;
    plates.push_back(std::move(plate));
  }
  return plates;
}

}  // namespace gaitkin::io
