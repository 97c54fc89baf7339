/// @file io/pgm.hpp
/// Binary PGM ("P5", Netpbm) images, 8- and 16-bit: 16-bit samples are big-endian as the
/// format requires, maxval up to 65535. Comments (# to the end of a line) are allowed in the
/// header. Used for the Kinect recording's IR and depth frames (maxval 65535).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/io/detail/file.hpp"
#include "gaitkin/io/detail/text.hpp"
#include "gaitkin/kinect/image.hpp"

namespace gaitkin::io {

namespace detail {

/// Parses a binary PGM held in memory; `source` names it in errors (byte offsets).
inline ImageU16 parse_pgm(const std::vector<std::uint8_t>& b, const std::string& source,
                          int* maxval_out = nullptr) {
  std::size_t i = 0;
  const auto fail = [&](const std::string& what) -> ImageU16 {
    throw FormatError(source, i, what);
  };
  if (b.size() < 2 || b[0] != 'P' || b[1] != '5') return fail("expected a binary PGM ('P5')");
  i = 2;
  const auto skip_space = [&] {
    while (i < b.size()) {
      if (b[i] == '#') {
        while (i < b.size() && b[i] != '\n') ++i;
      } else if (b[i] == ' ' || b[i] == '\t' || b[i] == '\n' || b[i] == '\r') {
        ++i;
      } else {
        break;
      }
    }
  };
  const auto number = [&](const char* what) -> long {
    skip_space();
    if (i >= b.size() || b[i] < '0' || b[i] > '9')
      throw FormatError(source, i, std::string("expected the ") + what);
    long v = 0;
    while (i < b.size() && b[i] >= '0' && b[i] <= '9') {
      v = v * 10 + (b[i] - '0');
      if (v > 1000000) throw FormatError(source, i, std::string("the ") + what + " is too large");
      ++i;
    }
    return v;
  };
  const long w = number("width"), h = number("height"), maxval = number("maxval");
  if (w < 1 || h < 1) return fail("width and height must be positive");
  if (maxval < 1 || maxval > 65535) return fail("maxval must be 1 to 65535");
  if (i >= b.size()) return fail("expected one blank after maxval, got the end of the file");
  ++i;  // the single whitespace before the raster
  const std::size_t bytes_per = maxval > 255 ? 2 : 1;
  const std::size_t need = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * bytes_per;
  if (b.size() - i < need)
    return fail("expected " + std::to_string(need) + " bytes of pixels, got " +
                std::to_string(b.size() - i));
  ImageU16 im(static_cast<int>(w), static_cast<int>(h));
  const std::uint8_t* p = b.data() + i;
  for (long v = 0; v < h; ++v)
    for (long u = 0; u < w; ++u) {
      std::uint16_t x = bytes_per == 2 ? static_cast<std::uint16_t>((p[0] << 8) | p[1]) : p[0];
      if (x > maxval) {
        i = static_cast<std::size_t>(p - b.data());
        return fail("a sample above maxval");
      }
      im(static_cast<int>(u), static_cast<int>(v)) = x;
      p += bytes_per;
    }
  if (maxval_out) *maxval_out = static_cast<int>(maxval);
  return im;
}

}  // namespace detail

/// Reads a binary PGM (8- or 16-bit) into a 16-bit image (samples as stored, not rescaled).
/// Throws IoError if it cannot be read, FormatError naming the file and byte offset if it is
/// not a valid P5 file. `maxval` (optional) receives the file's maxval.
inline ImageU16 read_pgm(const std::string& path, int* maxval = nullptr) {
  return detail::parse_pgm(detail::read_file_bytes(path, 1ull << 31), path, maxval);
}

/// Writes a 16-bit binary PGM (maxval 65535, big-endian samples).
inline void write_pgm(std::ostream& out, const ImageU16& im) {
  const std::string header =
      "P5\n" + std::to_string(im.width()) + " " + std::to_string(im.height()) + "\n65535\n";
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  std::vector<char> row(static_cast<std::size_t>(im.width()) * 2);
  for (int v = 0; v < im.height(); ++v) {
    for (int u = 0; u < im.width(); ++u) {
      row[2 * static_cast<std::size_t>(u)] = static_cast<char>(im(u, v) >> 8);
      row[2 * static_cast<std::size_t>(u) + 1] = static_cast<char>(im(u, v) & 0xff);
    }
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
}

/// Writes a 16-bit binary PGM to `path`, atomically; throws IoError on failure.
inline void write_pgm(const std::string& path, const ImageU16& im) {
  if (im.width() < 1 || im.height() < 1)
    gaitkin::detail::throw_expected("write_pgm image size", "at least 1x1",
                                    gaitkin::detail::concat(im.width(), "x", im.height()));
  detail::AtomicFile f(path);
  write_pgm(f.stream(), im);
  f.commit();
}

}  // namespace gaitkin::io
