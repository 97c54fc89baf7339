/// @file io/norms.hpp
/// Normative data files (docs/report.md, "Normative data"):
/// - gaitkin's JSON (read and written): {"format": "gaitkin-norms", "version": 1, "points",
///   "source", "subjects", "trials", "cycles", "variables": {"KneeAngles_X": {"unit", "mean":
///   [...], "sd": [...], "n": [...]}, ...}, "spatiotemporal": {"walking_speed_mm_per_s":
///   {"mean", "sd", "n"}, ...}}; null for NaN;
/// - Vicon's normal-data .gcd text (read): a line "!Name" starts a variable, the lines after it
///   hold its mean and SD, one point per line (whitespace-separated); the names map to
///   Plug-in-Gait's (gcd_variable_name());
/// - a plain CSV (read): header `variable,percent,mean,sd`, one row per variable and point,
///   the points of a variable in increasing percent, every variable with the same count.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "gaitkin/detail/ascii.hpp"
#include "gaitkin/io/detail/file.hpp"
#include "gaitkin/io/detail/json.hpp"
#include "gaitkin/io/detail/text.hpp"
#include "gaitkin/stats/norms.hpp"

namespace gaitkin::io {

namespace detail {
inline nlohmann::ordered_json json_number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}
inline double number_of(const nlohmann::json& j, const std::string& source, const char* what) {
  if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!j.is_number())
    throw FormatError(source, 1, std::string(what) + ": expected a number", "line");
  return j.get<double>();
}

/// `sd`, or FormatError at `line` when it is negative (NaN stands for a missing SD).
inline double checked_sd(double sd, const std::string& source, std::size_t line) {
  if (sd < 0.0)
    throw FormatError(source, line, "an SD of " + std::to_string(sd) + ": expected >= 0", "line");
  return sd;
}

/// A count (a whole number >= 0) of norms JSON, or FormatError naming `what`.
inline std::size_t count_of(const nlohmann::json& j, const std::string& source, const char* what) {
  if (j.is_number_unsigned()) return j.get<std::size_t>();
  // 51.0 too: Python's json writes a float count so
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (v >= 0 && v <= 9007199254740992.0 && v == std::floor(v)) return static_cast<std::size_t>(v);
  }
  throw FormatError(source, 1, std::string(what) + ": expected a whole number >= 0", "line");
}

/// The most points a norms curve may have (0-100 % of the cycle in steps of 0.01 %).
constexpr std::size_t kMaxNormPoints = 10001;

/// `points`, or FormatError at `line` when it is not 2 to kMaxNormPoints (every reader and
/// import: what one writes, the JSON reader must read).
inline std::size_t checked_points(std::size_t points, const std::string& source, std::size_t line) {
  if (points < 2 || points > kMaxNormPoints)
    throw FormatError(source, line,
                      "points: expected 2 to " + std::to_string(kMaxNormPoints) +
                          " per curve, got " + std::to_string(points),
                      "line");
  return points;
}
}  // namespace detail

/// Writes norms as gaitkin's JSON.
inline void write_norms_json(std::ostream& out, const Norms& n) {
  nlohmann::ordered_json j;
  j["format"] = "gaitkin-norms";
  j["version"] = 1;
  j["points"] = n.points;
  j["source"] = n.source;
  j["subjects"] = n.subjects;
  j["trials"] = n.trials;
  j["cycles"] = n.cycles;
  nlohmann::ordered_json vars = nlohmann::ordered_json::object();
  for (const auto& [name, c] : n.variables) {
    nlohmann::ordered_json v;
    v["unit"] = c.unit;
    for (const char* key : {"mean", "sd"}) {
      nlohmann::ordered_json a = nlohmann::ordered_json::array();
      for (double x : key[0] == 'm' ? c.mean : c.sd) a.push_back(detail::json_number(x));
      v[key] = a;
    }
    v["n"] = c.n;
    vars[name] = v;
  }
  j["variables"] = vars;
  nlohmann::ordered_json st = nlohmann::ordered_json::object();
  for (const auto& [name, v] : n.spatiotemporal)
    st[name] = {
        {"mean", detail::json_number(v.mean)}, {"sd", detail::json_number(v.sd)}, {"n", v.n}};
  j["spatiotemporal"] = st;
  out << j.dump(1) << "\n";
}

inline void write_norms_json(const std::string& path, const Norms& n) {
  detail::write_output(path, [&](std::ostream& os) { write_norms_json(os, n); });
}

/// Parses gaitkin's norms JSON; `source` names it in errors (FormatError).
inline Norms parse_norms_json(std::string_view text, const std::string& source) {
  const nlohmann::json j = detail::parse_json(text, source);
  const auto fail = [&](const std::string& why) { throw FormatError(source, 1, why, "line"); };
  if (!j.is_object() || !j.contains("format") || j["format"] != "gaitkin-norms")
    fail("expected gaitkin norms (\"format\": \"gaitkin-norms\")");
  if (!j.contains("version") || j["version"] != 1)
    fail("norms version " +
         (j.contains("version") ? detail::json_brief(j["version"]) : std::string("(none)")) +
         ": this gaitkin reads version 1");
  Norms n;
  try {  // a key of the wrong type is a FormatError too (nlohmann's type_error)
    n.points =
        detail::checked_points(detail::count_of(j.at("points"), source, "points"), source, 1);
    n.source = j.value("source", "");
    const auto count = [&](const nlohmann::json& o, const char* key) {
      return o.contains(key) ? detail::count_of(o.at(key), source, key) : std::size_t{0};
    };
    n.subjects = count(j, "subjects");
    n.trials = count(j, "trials");
    n.cycles = count(j, "cycles");
    for (const auto& [name, v] : j.at("variables").items()) {
      NormCurve c;
      c.unit = v.value("unit", "");
      for (const auto& x : v.at("mean")) c.mean.push_back(detail::number_of(x, source, "mean"));
      for (const auto& x : v.at("sd"))
        c.sd.push_back(detail::checked_sd(detail::number_of(x, source, "sd"), source, 1));
      if (v.contains("n"))
        for (const auto& x : v.at("n")) c.n.push_back(detail::count_of(x, source, "n"));
      if (c.mean.size() != n.points || c.sd.size() != n.points ||
          (!c.n.empty() && c.n.size() != n.points))
        fail("variable " + name + ": expected " + std::to_string(n.points) +
             " points in mean, sd and n");
      n.variables[name] = std::move(c);
    }
    if (j.contains("spatiotemporal"))
      for (const auto& [name, v] : j.at("spatiotemporal").items())
        n.spatiotemporal[name] =
            NormValue{detail::number_of(v.at("mean"), source, "mean"),
                      detail::checked_sd(detail::number_of(v.at("sd"), source, "sd"), source, 1),
                      count(v, "n")};
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("unexpected content: ") + e.what());
  }
  return n;
}

inline Norms read_norms_json(const std::string& path) {
  return parse_norms_json(detail::read_file_text(path), path);
}

/// The Plug-in-Gait variable of a .gcd name ("KneeFlexExt" -> "KneeAngles_X"), with a side
/// prefix Left/Right dropped; empty when gaitkin has no equivalent. Moments in a .gcd are in
/// N.m/kg (`*scale` is set to 1000 for them, to N.mm/kg), the rest keep their units.
inline std::string gcd_variable_name(std::string name, double* scale = nullptr) {
  if (scale) *scale = 1.0;
  for (const char* side : {"Left", "Right"})
    if (name.rfind(side, 0) == 0) name = name.substr(std::string(side).size());
  static const std::map<std::string, std::string> kAngles = {
      {"PelvicTilt", "PelvisAngles_X"},     {"PelvicObliquity", "PelvisAngles_Y"},
      {"PelvicRotation", "PelvisAngles_Z"}, {"HipFlexExt", "HipAngles_X"},
      {"HipAbAdduct", "HipAngles_Y"},       {"HipRotation", "HipAngles_Z"},
      {"KneeFlexExt", "KneeAngles_X"},      {"KneeValgVar", "KneeAngles_Y"},
      {"KneeRotation", "KneeAngles_Z"},     {"DorsiPlanFlex", "AnkleAngles_X"},
      {"FootRotation", "AnkleAngles_Z"},    {"FootProgression", "FootProgressAngles_Z"},
      {"HipPower", "HipPower_Z"},           {"KneePower", "KneePower_Z"},
      {"AnklePower", "AnklePower_Z"}};
  static const std::map<std::string, std::string> kMoments = {
      {"HipFlexExtMoment", "HipMoment_X"},     {"HipAbAdductMoment", "HipMoment_Y"},
      {"HipRotationMoment", "HipMoment_Z"},    {"KneeFlexExtMoment", "KneeMoment_X"},
      {"KneeValgVarMoment", "KneeMoment_Y"},   {"KneeRotationMoment", "KneeMoment_Z"},
      {"DorsiPlanFlexMoment", "AnkleMoment_X"}};
  if (auto it = kAngles.find(name); it != kAngles.end()) return it->second;
  if (auto it = kMoments.find(name); it != kMoments.end()) {
    if (scale) *scale = 1000.0;
    return it->second;
  }
  return {};
}

/// What import read: the norms and the names it did not know (left out).
struct NormsImport {
  Norms norms;
  std::vector<std::string> skipped;
};

/// Reads Vicon's normal-data .gcd text (see the file comment). Variables of one value per line
/// (the SD missing) and names gaitkin does not know are skipped and listed; the point count
/// is the first variable's, and a variable of another count is a FormatError.
inline NormsImport parse_gcd(std::string_view text, const std::string& source) {
  NormsImport out;
  out.norms.points = 0;
  out.norms.source = "Vicon .gcd: " + source;
  std::string name;
  std::size_t name_line = 0;
  std::vector<double> mean, sd;
  bool has_sd = true;
  const auto finish = [&] {
    if (name.empty()) return;
    double scale = 1;
    const std::string var = gcd_variable_name(name, &scale);
    if (var.empty() || !has_sd || mean.empty()) {
      out.skipped.push_back(name);
    } else {
      if (out.norms.points == 0)
        out.norms.points = detail::checked_points(mean.size(), source, name_line);
      if (mean.size() != out.norms.points)
        throw FormatError(source, name_line,
                          "!" + name + " has " + std::to_string(mean.size()) + " points, " +
                              "expected " + std::to_string(out.norms.points),
                          "line");
      NormCurve c;
      c.unit = pig_output_unit(var);
      for (double& m : mean) m *= scale;
      for (double& s : sd) s *= scale;
      c.mean = mean;
      c.sd = sd;
      out.norms.variables[var] = std::move(c);
    }
    name.clear();
    mean.clear();
    sd.clear();
    has_sd = true;
  };
  for (const detail::Line& line : detail::split_lines(text)) {
    const std::string_view t = detail::trim(line.text);
    if (t.empty()) continue;
    if (t[0] == '!') {
      finish();
      std::string_view rest = t.substr(1);
      const std::size_t space = rest.find_first_of(" \t");
      name = std::string(rest.substr(0, space));
      name_line = line.number;
      // "!Name value..." on one line (a header field such as !FIRST_NAME): not a curve.
      if (space != std::string_view::npos && !detail::trim(rest.substr(space)).empty())
        has_sd = false;
      continue;
    }
    if (name.empty()) continue;  // a preamble before the first variable
    std::vector<double> cells;
    std::size_t i = 0;
    while (i < t.size()) {
      while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == ',')) ++i;
      std::size_t j = i;
      while (j < t.size() && t[j] != ' ' && t[j] != '\t' && t[j] != ',') ++j;
      if (j > i) {
        const auto v = detail::parse_number(t.substr(i, j - i));
        if (!v)
          throw FormatError(
              source, line.number,
              "expected numbers under !" + name + ", got '" + std::string(t.substr(i, j - i)) + "'",
              "line");
        cells.push_back(*v);
      }
      i = j;
    }
    if (cells.size() < 2) {
      has_sd = false;
      continue;
    }
    mean.push_back(cells[0]);
    sd.push_back(detail::checked_sd(cells[1], source, line.number));
  }
  finish();
  if (out.norms.variables.empty())
    throw FormatError(source, 1, "no variable with mean and SD columns that gaitkin knows", "line");
  return out;
}

/// Reads the plain CSV form `variable,percent,mean,sd` (see the file comment).
inline NormsImport parse_norms_csv(std::string_view text, const std::string& source) {
  NormsImport out;
  out.norms.source = "CSV: " + source;
  out.norms.points = 0;
  bool header = true;
  std::map<std::string, std::vector<double>> last_percent;
  for (const detail::Line& line : detail::split_lines(text)) {
    if (detail::is_blank(line.text, ',')) continue;
    std::vector<std::string> cells = detail::split_cells(line, ',', true, source);
    for (std::string& c : cells) c = std::string(detail::trim(c));
    if (header) {
      if (cells.size() < 4 || cells[0] != "variable" || cells[1] != "percent" ||
          cells[2] != "mean" || cells[3] != "sd")
        throw FormatError(source, line.number, "expected the header variable,percent,mean,sd",
                          "line");
      header = false;
      continue;
    }
    if (cells.size() < 4) throw FormatError(source, line.number, "expected 4 cells", "line");
    const double pct = detail::parse_cell(cells[1], source, line.number, "percent");
    NormCurve& c = out.norms.variables[cells[0]];
    std::vector<double>& seen = last_percent[cells[0]];
    if (!seen.empty() && !(pct > seen.back()))
      throw FormatError(source, line.number, cells[0] + ": percent must increase within a variable",
                        "line");
    seen.push_back(pct);
    c.unit = pig_output_unit(cells[0]);
    c.mean.push_back(detail::parse_cell(cells[2], source, line.number, "mean"));
    c.sd.push_back(detail::checked_sd(detail::parse_cell(cells[3], source, line.number, "sd"),
                                      source, line.number));
  }
  for (const auto& [name, c] : out.norms.variables) {
    if (out.norms.points == 0) out.norms.points = detail::checked_points(c.mean.size(), source, 1);
    if (c.mean.size() != out.norms.points)
      throw FormatError(source, 1,
                        name + " has " + std::to_string(c.mean.size()) + " points, another " +
                            std::to_string(out.norms.points),
                        "line");
  }
  if (out.norms.variables.empty()) throw FormatError(source, 1, "no rows", "line");
  return out;
}

/// Imports a .gcd or a .csv file by its extension (InvalidArgument for another).
inline NormsImport import_norms(const std::string& path) {
  const std::string text = detail::read_file_text(path);
  const std::string lower = gaitkin::detail::ascii_lower(path);
  if (detail::ends_with(lower, ".gcd")) return parse_gcd(text, path);
  if (detail::ends_with(lower, ".csv")) return parse_norms_csv(text, path);
  throw InvalidArgument("'" + path + "': expected a .gcd or .csv file of normative data");
}

}  // namespace gaitkin::io
