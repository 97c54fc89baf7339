/// @file detail/ascii.hpp
/// ASCII case folding, the one implementation behind every case-insensitive name in gaitkin
/// (C3D groups and parameters, measurements, sequences, event contexts, file extensions).
/// Only A-Z and a-z fold: bytes outside ASCII compare as they are, whatever the locale.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace gaitkin::detail {

/// `c` in upper case when it is a-z, else `c`.
constexpr char ascii_upper(char c) noexcept {
  return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c;
}
/// `c` in lower case when it is A-Z, else `c`.
constexpr char ascii_lower(char c) noexcept {
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}
/// `s` with A-Z folded to a-z.
inline std::string ascii_lower(std::string s) {
  for (char& c : s) c = ascii_lower(c);
  return s;
}
/// `s` with a-z folded to A-Z.
inline std::string ascii_upper(std::string s) {
  for (char& c : s) c = ascii_upper(c);
  return s;
}
/// Case-insensitive ASCII equality of two names.
constexpr bool iequals(std::string_view a, std::string_view b) noexcept {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (ascii_upper(a[i]) != ascii_upper(b[i])) return false;
  return true;
}
/// Case-insensitive ASCII ordering, so "bodymass" finds "Bodymass" in a std::map.
struct CaseInsensitiveLess {
  bool operator()(std::string_view a, std::string_view b) const noexcept {
    const std::size_t n = a.size() < b.size() ? a.size() : b.size();
    for (std::size_t i = 0; i < n; ++i) {
      const char x = ascii_upper(a[i]), y = ascii_upper(b[i]);
      if (x != y) return x < y;
    }
    return a.size() < b.size();
  }
};

}  // namespace gaitkin::detail
