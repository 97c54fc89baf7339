/// @file error.hpp
/// gaitkin's exception types and the argument checks that throw them.
///
/// Policy (docs/architecture.md): a bad argument at an API boundary throws InvalidArgument
/// with "expected ..., got ..."; a malformed file throws FormatError naming the file and the
/// byte offset; a file that cannot be opened or written throws IoError. Data legitimately
/// missing in a frame (an occluded marker) is NaN, never an exception.
#pragma once

#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace gaitkin {

namespace detail {
/// `text` safe to print on a terminal: control bytes (0x00-0x1F, 0x7F), C1 controls
/// (U+0080-U+009F) and bytes that are not valid UTF-8 become "\xNN" (one per byte); valid
/// UTF-8 (a "Müller" in a path or label) and everything else stay as they are. Every gaitkin
/// exception message passes through it, so a corrupt file cannot send escape sequences to the
/// terminal through a label or parameter name it quotes.
inline std::string printable(const std::string& text) {
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  const auto escape = [&](unsigned char b) {
    out += "\\x";
    out += kHex[b >> 4];
    out += kHex[b & 15];
  };
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b < 0x20 || b == 0x7f) {
      escape(b);
      ++i;
      continue;
    }
    if (b < 0x80) {
      out += static_cast<char>(b);
      ++i;
      continue;
    }
    // A UTF-8 sequence: its length from the lead byte, then continuation bytes 10xxxxxx, no
    // overlong form, no surrogate, at most U+10FFFF.
    const std::size_t len = b >= 0xc2 && b <= 0xdf   ? 2
                            : b >= 0xe0 && b <= 0xef ? 3
                            : b >= 0xf0 && b <= 0xf4 ? 4
                                                     : 0;
    bool ok = len != 0 && i + len <= n;
    std::uint32_t cp = len == 2 ? (b & 0x1fu) : len == 3 ? (b & 0x0fu) : (b & 0x07u);
    for (std::size_t k = 1; ok && k < len; ++k) {
      const auto c = static_cast<unsigned char>(text[i + k]);
      ok = (c & 0xc0) == 0x80;
      cp = (cp << 6) | (c & 0x3fu);
    }
    if (ok) {
      ok = !(len == 3 && cp < 0x800) && !(len == 4 && cp < 0x10000) && cp <= 0x10ffff &&
           !(cp >= 0xd800 && cp <= 0xdfff) && !(cp >= 0x80 && cp <= 0x9f);
    }
    if (!ok) {
      escape(b);
      ++i;
      continue;
    }
    out.append(text, i, len);
    i += len;
  }
  return out;
}
}  // namespace detail

/// Base class of every exception gaitkin throws. The message is made printable
/// (detail::printable()): names quoted from a file cannot carry terminal control bytes.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(detail::printable(what)) {}
};

/// A function was called with an argument it cannot accept (wrong size, impossible option).
class InvalidArgument : public Error {
 public:
  explicit InvalidArgument(const std::string& what) : Error(what) {}
};

/// A file could not be opened, read or written (the operating system said no).
class IoError : public Error {
 public:
  IoError(std::string file, const std::string& what)
      : Error(file + ": " + what), file_(std::move(file)) {}
  /// The file the error is about.
  const std::string& file() const noexcept { return file_; }

 private:
  std::string file_;
};

/// A file's content is not what its format allows; names the file and the byte offset
/// (or line, for text formats) where the reader stopped.
class FormatError : public Error {
 public:
  /// `offset` is a byte offset for binary files; `unit` says what it counts ("byte", "line").
  FormatError(std::string file, std::uint64_t offset, const std::string& what,
              const char* unit = "byte")
      : Error(file + ": " + unit + " " + std::to_string(offset) + ": " + what),
        file_(std::move(file)),
        offset_(offset) {}
  /// The file the error is about.
  const std::string& file() const noexcept { return file_; }
  /// Byte offset (or line number) at which the problem was found.
  std::uint64_t offset() const noexcept { return offset_; }

 private:
  std::string file_;
  std::uint64_t offset_;
};

namespace detail {

/// Builds a message from stream-able pieces.
template <typename... Parts>
std::string concat(const Parts&... parts) {
  std::ostringstream os;
  (os << ... << parts);
  return os.str();
}

/// Throws InvalidArgument "`what`: expected `expected`, got `got`".
template <typename Expected, typename Got>
[[noreturn]] void throw_expected(const std::string& what, const Expected& expected,
                                 const Got& got) {
  throw InvalidArgument(concat(what, ": expected ", expected, ", got ", got));
}

/// Checks a size argument: throws "`what`: expected N, got M" when they differ.
template <typename Size>
void check_size(const std::string& what, Size expected, Size got) {
  if (expected != got) throw_expected(what, expected, got);
}

}  // namespace detail
}  // namespace gaitkin
