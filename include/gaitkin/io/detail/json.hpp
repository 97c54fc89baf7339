/// @file io/detail/json.hpp
/// Parsing JSON text for the readers of io/ (subject, camera, model and norms JSON): one place
/// that turns every error nlohmann::json can raise while parsing into gaitkin's FormatError.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>

#include "gaitkin/io/detail/text.hpp"

namespace gaitkin::io::detail {

/// Parses `text` into a `Json` (nlohmann::json or nlohmann::ordered_json), calling `callback`
/// as nlohmann's parse() does. Malformed text, and a number beyond double's range (which
/// nlohmann reports as out_of_range, not parse_error), throw FormatError naming `source` and
/// the line; no nlohmann exception escapes.
template <typename Json = nlohmann::json>
Json parse_json(std::string_view text, const std::string& source,
                typename Json::parser_callback_t callback = nullptr) {
  try {
    return Json::parse(text.begin(), text.end(), callback);
  } catch (const nlohmann::json::parse_error& e) {
    throw_at_line(source, line_of_offset(text, e.byte == 0 ? 0 : e.byte - 1),
                  std::string("malformed JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    // out_of_range 406 names the number ("number overflow parsing '2e424'"), not its offset
    const std::string what = e.what();
    const std::size_t q = what.find('\'');
    const std::size_t r = q == std::string::npos ? q : what.find('\'', q + 1);
    std::size_t line = 1;
    if (r != std::string::npos && r > q + 1) {
      // the first place the number stands as a value: after ':', ',' or '[' (not in a string)
      const std::string number = what.substr(q + 1, r - q - 1);
      for (std::size_t at = text.find(number); at != std::string_view::npos;
           at = text.find(number, at + 1)) {
        std::size_t b = at;
        while (b > 0 && (text[b - 1] == ' ' || text[b - 1] == '\t' || text[b - 1] == '\r' ||
                         text[b - 1] == '\n'))
          --b;
        if (b == 0 || text[b - 1] == ':' || text[b - 1] == ',' || text[b - 1] == '[') {
          line = line_of_offset(text, at);
          break;
        }
      }
    }
    throw_at_line(source, line, "malformed JSON: " + what);
  }
}

/// A JSON value for an error message: a number, boolean or null as written, a string quoted
/// (its first 40 characters), an array or object by its kind only. (dump() recurses: on a value
/// nested a hundred thousand deep it would overflow the stack.)
template <typename Json>
std::string json_brief(const Json& v) {
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  if (v.is_string()) {
    const std::string& s = v.template get_ref<const std::string&>();
    return "\"" + s.substr(0, 40) + (s.size() > 40 ? "...\"" : "\"");
  }
  return v.dump();
}

}  // namespace gaitkin::io::detail
