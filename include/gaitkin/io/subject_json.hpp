/// @file io/subject_json.hpp
/// Subject measurements as JSON: one flat object, the .vsk names as keys, numbers in the
/// .vsk's units (lengths mm, Bodymass kg, StaticPlantFlex/StaticRotOff radians), plus
/// MarkerDiameter (mm) when it is given:
///
///     { "Bodymass": 85, "Height": 1679, "LeftLegLength": 877, "MarkerDiameter": 14, ... }
///
/// `null` means absent. Writing puts every measurement, MarkerDiameter only when it was given,
/// so a write-read round trip keeps marker_diameter_given().
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <ostream>
#include <set>
#include <string>
#include <string_view>

#include "gaitkin/io/detail/json.hpp"
#include "gaitkin/io/detail/text.hpp"
#include "gaitkin/subject.hpp"

namespace gaitkin::io {

namespace detail {

/// The line on which `"key"` first appears in `text` after `occurrence` earlier ones (1 when
/// not found): used to point errors at a key, which nlohmann::json does not locate.
inline std::size_t line_of_key(std::string_view text, const std::string& key,
                               std::size_t occurrence = 0) {
  const std::string quoted = "\"" + key + "\"";
  std::size_t at = text.find(quoted);
  for (std::size_t k = 0; k < occurrence && at != std::string_view::npos; ++k)
    at = text.find(quoted, at + 1);
  return at == std::string_view::npos ? 1 : line_of_offset(text, at);
}

/// Parses subject JSON text; `source` names it in errors.
inline SubjectMeasurements parse_subject_json(std::string_view text, const std::string& source) {
  std::set<std::string> keys;
  std::string duplicate;
  const nlohmann::json::parser_callback_t note_keys =
      [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        if (event == nlohmann::json::parse_event_t::key && depth == 1 && parsed.is_string()) {
          const std::string& k = parsed.get_ref<const std::string&>();
          if (!keys.insert(k).second && duplicate.empty()) duplicate = k;
        }
        return true;
      };
  const nlohmann::json j = parse_json(text, source, note_keys);
  if (!j.is_object())
    throw_at_line(source, 1, "expected a JSON object of measurement name -> number");
  if (!duplicate.empty())
    throw_at_line(source, line_of_key(text, duplicate, 1), "a second entry for " + duplicate);
  SubjectMeasurements m;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& name = it.key();
    if (it->is_null()) continue;
    if (!it->is_number() || !std::isfinite(it->get<double>()))
      throw_at_line(source, line_of_key(text, name),
                    "the value of " + name + " is not a finite number");
    if (name.empty()) throw_at_line(source, line_of_key(text, name), "an entry without a name");
    if (m.has(name))  // same name in another case
      throw_at_line(source, line_of_key(text, name), "a second entry for " + name);
    m.set(name, it->get<double>());
  }
  return m;
}

}  // namespace detail

/// Reads subject measurements from a JSON file ("-" is stdin). Throws IoError if it cannot be
/// read, FormatError naming the file and line if the JSON is malformed, not an object, has a
/// value that is not a number (or null) or repeats a name.
inline SubjectMeasurements read_subject_json(const std::string& path) {
  const std::string text = detail::read_text(path, detail::kMaxSubjectFileBytes);
  return detail::parse_subject_json(text, path == "-" ? "<stdin>" : path);
}

/// Writes the measurements as a JSON object, one entry per line, numbers in round-trip form.
inline void write_subject_json(std::ostream& out, const SubjectMeasurements& m) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, value] : m.all()) j[name] = value;
  out << j.dump(2) << '\n';
}

/// Writes the measurements as JSON to `path` ("-" is stdout), atomically.
inline void write_subject_json(const std::string& path, const SubjectMeasurements& m) {
  detail::write_output(path, [&](std::ostream& out) { write_subject_json(out, m); });
}

}  // namespace gaitkin::io
