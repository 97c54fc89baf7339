/// @file io/detail/c3d_parameters.hpp
/// The C3D parameter section: parsing every group and parameter of a file into a ParameterSet
/// (every type: char, byte, int16, float; up to 7 dimensions) and serialising a ParameterSet
/// back, Intel format.
///
/// Record layout ("The C3D File Format User Guide", c3d.org, "Parameter section"):
///   int8 name length (negative = locked, 0 = end of section), int8 group id (negative for a
///   group record, the owning group's id for a parameter), the name, an int16 offset from this
///   offset word to the next record (0 = last record), then
///   - group:     uint8 description length, description;
///   - parameter: int8 type (-1 char, 1 byte, 2 int16, 4 float), uint8 dimension count (0..7),
///                uint8 dimensions (first varies fastest), the data, uint8 description length,
///                description.
/// Every count is checked against the bytes that remain before anything is allocated.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/io/detail/c3d_bytes.hpp"
#include "gaitkin/parameters.hpp"

namespace gaitkin::io::detail {

/// "mm  " -> "mm": removes trailing blanks and NULs (C3D pads char data with blanks).
inline std::string c3d_trim_right(const char* p, std::size_t n) {
  while (n > 0 && (p[n - 1] == ' ' || p[n - 1] == '\0')) --n;
  return std::string(p, n);
}

/// Where a parameter's data starts in the file, so later checks on its values (a NaN scale,
/// a count that does not match) can name the offset.
struct C3dParameterLocation {
  int group_id = 0;
  std::string name;
  std::uint64_t data_offset = 0;
};

/// How the walk through the parameter records went.
struct C3dParameterWalk {
  std::uint64_t records_end = 0;      ///< the byte after the last record read
  std::vector<std::string> warnings;  ///< the offset words that had to be ignored
};

/// Parses the parameter records from `begin` (just after the 4-byte section header), record by
/// record, until the terminating record (name length 0, or a record whose offset word is 0),
/// never past `end` (the furthest the section may reach: see c3d_parameter_walk_end()). An
/// offset word pointing outside [the record's end, `end`] is ignored and the next record read
/// where this one ends, with a warning (some writers store it in the wrong byte order, and
/// c3d.org ships such a file as a test that readers recover), as BTK and C3D.jl do. Throws
/// FormatError naming the offset of the first record or field that is not valid. `locations`,
/// if given, receives the data offset of every parameter; `walk` where the records ended.
inline ParameterSet parse_c3d_parameters(const C3dBytes& f, std::uint64_t begin, std::uint64_t end,
                                         const C3dDecoder& dec,
                                         std::vector<C3dParameterLocation>* locations = nullptr,
                                         C3dParameterWalk* walk = nullptr) {
  struct PendingParameter {
    int group_id;
    Parameter parameter;
  };
  ParameterSet set;
  std::vector<PendingParameter> pending;
  auto within = [&](std::uint64_t offset, std::uint64_t count, const char* what) {
    if (offset > end || count > end - offset)
      f.fail(offset,
             detail::concat(what, " runs past the end of the parameter section (byte ", end, ")"));
    f.need(offset, count, what);
    return f.data() + offset;
  };

  std::uint64_t pos = begin;
  std::uint64_t records_end = begin;
  while (pos + 2 <= end) {
    const std::uint64_t record = pos;
    const int name_length = f.i8(pos, "parameter record name length");
    if (name_length == 0) break;  // the end-of-section marker
    const int id = f.i8(pos + 1, "parameter record group id");
    if (id == 0) f.fail(pos + 1, "parameter record with group id 0");
    const std::size_t n = static_cast<std::size_t>(std::abs(name_length));
    const char* name_chars =
        reinterpret_cast<const char*>(within(pos + 2, n, "parameter record name"));
    std::string name = c3d_trim_right(name_chars, n);
    const std::uint64_t pointer_at = pos + 2 + n;
    const std::uint8_t* pointer_bytes = within(pointer_at, 2, "parameter record offset word");
    const int pointer = dec.i16(pointer_bytes);
    std::uint64_t q = pointer_at + 2;
    std::uint64_t record_end = 0;

    if (id < 0) {
      const std::size_t desc_length = *within(q, 1, "group description length");
      const char* desc =
          reinterpret_cast<const char*>(within(q + 1, desc_length, "group description"));
      record_end = q + 1 + desc_length;
      const int gid = -id;
      ParameterGroup* existing = nullptr;
      for (ParameterGroup& g : set.groups)
        if (g.id == gid) existing = &g;
      if (!existing) {
        ParameterGroup g;
        g.name = std::move(name);
        g.description = c3d_trim_right(desc, desc_length);
        g.id = gid;
        g.locked = name_length < 0;
        set.groups.push_back(std::move(g));
      }
    } else {
      Parameter p;
      p.name = std::move(name);
      p.locked = name_length < 0;
      const int type = static_cast<std::int8_t>(*within(q, 1, "parameter type"));
      if (type != -1 && type != 1 && type != 2 && type != 4)
        f.fail(q, detail::concat("parameter ", p.name, ": type ", type,
                                 " is none of -1 (char), 1 (byte), 2 (int16), 4 (float)"));
      p.type = static_cast<ParameterType>(type);
      const std::size_t ndims = *within(q + 1, 1, "parameter dimension count");
      if (ndims > 7)
        f.fail(q + 1,
               detail::concat("parameter ", p.name, ": ", ndims, " dimensions, at most 7 allowed"));
      const std::uint8_t* dims = within(q + 2, ndims, "parameter dimensions");
      std::uint64_t count = 1;
      for (std::size_t k = 0; k < ndims; ++k) {
        p.dimensions.push_back(dims[k]);
        count *= dims[k];  // at most 255^7: no overflow in 64 bits
      }
      const std::uint64_t data_at = q + 2 + ndims;
      if (locations) locations->push_back({id, p.name, data_at});
      const std::uint64_t bytes = count * static_cast<std::uint64_t>(std::abs(type));
      const std::uint8_t* data = within(data_at, bytes, "parameter data");
      if (p.type == ParameterType::Char) {
        const std::size_t width = ndims == 0 ? 1 : p.dimensions[0];
        std::uint64_t strings = 1;
        for (std::size_t k = 1; k < ndims; ++k) strings *= dims[k];
        // A zero string width with a huge column count holds no bytes at all: bound it by the
        // section size so no allocation is sized by an unchecked count.
        if (strings > end - begin)
          f.fail(q + 1, detail::concat("parameter ", p.name, ": ", strings,
                                       " strings cannot fit in the parameter section"));
        p.strings.reserve(static_cast<std::size_t>(strings));
        for (std::uint64_t s = 0; s < strings; ++s)
          p.strings.push_back(
              c3d_trim_right(reinterpret_cast<const char*>(data) + s * width, width));
      } else {
        p.numbers.resize(static_cast<std::size_t>(count));
        for (std::size_t k = 0; k < count; ++k) {
          switch (p.type) {
            case ParameterType::Byte:
              p.numbers[k] = data[k];
              break;
            case ParameterType::Int16:
              p.numbers[k] = dec.i16(data + 2 * k);
              break;
            default:
              p.numbers[k] = dec.f32(data + 4 * k);
              break;
          }
        }
      }
      const std::uint64_t desc_at = data_at + bytes;
      const std::size_t desc_length = *within(desc_at, 1, "parameter description length");
      const char* desc =
          reinterpret_cast<const char*>(within(desc_at + 1, desc_length, "parameter description"));
      p.description = c3d_trim_right(desc, desc_length);
      record_end = desc_at + 1 + desc_length;
      pending.push_back({id, std::move(p)});
    }
    records_end = record_end;

    if (pointer == 0) break;  // the last record
    std::uint64_t next = 0;
    if (pointer > 0) next = pointer_at + static_cast<std::uint64_t>(pointer);
    if (pointer < 0 || next < record_end || next > end) {
      // Some SGI files (c3d.org's sample_02 sgi_*.c3d) hold one offset word in Intel order:
      // that is silent when the swapped value is exactly this record's own length.
      const std::uint64_t swapped = static_cast<std::uint64_t>(
          (pointer_bytes[dec.big_endian() ? 1 : 0] << 8) | pointer_bytes[dec.big_endian() ? 0 : 1]);
      if (pointer_at + swapped != record_end && walk)
        walk->warnings.push_back(detail::concat(
            "parameter record at byte ", record, ": its offset word (", pointer,
            ") points to byte ", pointer < 0 ? 0 : next, ", outside the parameter section [",
            record_end, ", ", end, "]; the next record was read where this one ends (byte ",
            record_end, ")"));
      next = record_end;
    }
    pos = next;
  }
  if (walk) walk->records_end = records_end;

  // Attach parameters to their groups, in file order; a parameter whose group record is
  // missing gets a placeholder group so nothing is dropped.
  for (PendingParameter& pp : pending) {
    ParameterGroup* owner = nullptr;
    for (ParameterGroup& g : set.groups)
      if (g.id == pp.group_id) owner = &g;
    if (!owner) {
      ParameterGroup g;
      g.name = "GROUP_" + std::to_string(pp.group_id);
      g.id = pp.group_id;
      set.groups.push_back(std::move(g));
      owner = &set.groups.back();
    }
    owner->parameters.push_back(std::move(pp.parameter));
  }
  return set;
}

/// Checks that a number fits the parameter type it is written as; throws InvalidArgument.
inline void c3d_check_number(const Parameter& p, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi))
    throw InvalidArgument(detail::concat("C3D parameter ", p.name, ": value ", v,
                                         " does not fit its type (expected ", lo, " to ", hi, ")"));
}

/// Appends one parameter record (without knowing the next record: the offset word is
/// patched by the caller) and returns the position of its offset word.
inline std::size_t put_c3d_parameter(std::string& out, const Parameter& p, int group_id) {
  if (p.name.empty() || p.name.size() > 127)
    throw InvalidArgument(
        detail::concat("C3D parameter name '", p.name, "': expected 1 to 127 characters"));
  if (p.description.size() > 255)
    throw InvalidArgument(
        detail::concat("C3D parameter ", p.name, ": description longer than 255 characters"));
  std::vector<int> dims = p.dimensions;
  std::string data;
  if (p.type == ParameterType::Char) {
    std::size_t strings = 1;
    for (std::size_t k = 1; k < dims.size(); ++k) strings *= static_cast<std::size_t>(dims[k]);
    std::size_t width = dims.empty() ? 1 : static_cast<std::size_t>(dims[0]);
    std::size_t longest = 0;
    for (const std::string& s : p.strings) longest = std::max(longest, s.size());
    const std::size_t have = p.strings.size();
    const bool fits =
        (dims.size() <= 1 ? have <= 1 : have == strings) && longest <= width && dims.size() <= 7;
    if (!fits) {  // the strings changed: store them as a 2-D array (or a 1-D string)
      width = std::max<std::size_t>(longest, 1);
      if (have <= 1)
        dims = {static_cast<int>(width)};
      else
        dims = {static_cast<int>(width), static_cast<int>(have)};
      strings = have <= 1 ? 1 : have;
    }
    for (std::size_t s = 0; s < strings; ++s) {
      std::string v = s < have ? p.strings[s] : std::string();
      v.resize(width, ' ');
      data += v;
    }
  } else {
    const std::size_t count = p.numbers.size();
    std::size_t expected = 1;
    for (int d : dims) expected *= static_cast<std::size_t>(d < 0 ? 0 : d);
    if (expected != count || dims.size() > 7) dims = {static_cast<int>(count)};
    for (double v : p.numbers) {
      switch (p.type) {
        case ParameterType::Byte:
          c3d_check_number(p, v, -128, 255);
          data.push_back(static_cast<char>(static_cast<std::uint8_t>(static_cast<int>(v))));
          break;
        case ParameterType::Int16:
          c3d_check_number(p, v, -32768, 65535);
          put_u16_le(data, static_cast<std::uint16_t>(static_cast<int>(v) & 0xffff));
          break;
        default:
          if (std::isfinite(v))
            c3d_check_number(p, v, -std::numeric_limits<float>::max(),
                             std::numeric_limits<float>::max());
          put_f32_le(data, static_cast<float>(v));
          break;
      }
    }
  }
  for (int d : dims)
    if (d < 0 || d > 255)
      throw InvalidArgument(detail::concat("C3D parameter ", p.name, ": dimension ", d,
                                           " outside 0..255 (split it, e.g. LABELS2)"));
  const std::size_t length = 2 + 1 + 1 + dims.size() + data.size() + 1 + p.description.size();
  if (length > 32767)
    throw InvalidArgument(detail::concat("C3D parameter ", p.name, ": ", length,
                                         " bytes, a record holds at most 32767"));
  const int name_length = static_cast<int>(p.name.size());
  out.push_back(static_cast<char>(p.locked ? -name_length : name_length));
  out.push_back(static_cast<char>(group_id));
  out += p.name;
  const std::size_t pointer_at = out.size();
  put_u16_le(out, static_cast<std::uint16_t>(length));
  out.push_back(static_cast<char>(static_cast<std::int8_t>(p.type)));
  out.push_back(static_cast<char>(dims.size()));
  for (int d : dims) out.push_back(static_cast<char>(d));
  out += data;
  out.push_back(static_cast<char>(p.description.size()));
  out += p.description;
  return pointer_at;
}

/// Serialises a parameter set as a complete Intel parameter section (4-byte header, group and
/// parameter records, an end marker, zero padding to whole 512-byte blocks). Group ids are
/// kept when valid and unique, otherwise the smallest free id is used.
inline std::string serialize_c3d_parameters(const ParameterSet& set) {
  std::vector<int> ids(set.groups.size(), 0);
  std::vector<bool> used(128, false);
  for (std::size_t i = 0; i < set.groups.size(); ++i) {
    const int id = set.groups[i].id;
    if (id >= 1 && id <= 127 && !used[static_cast<std::size_t>(id)]) {
      ids[i] = id;
      used[static_cast<std::size_t>(id)] = true;
    }
  }
  int next_free = 1;
  for (std::size_t i = 0; i < set.groups.size(); ++i) {
    if (ids[i] != 0) continue;
    while (next_free <= 127 && used[static_cast<std::size_t>(next_free)]) ++next_free;
    if (next_free > 127)
      throw InvalidArgument("C3D parameters: more than 127 groups cannot be written");
    ids[i] = next_free;
    used[static_cast<std::size_t>(next_free)] = true;
  }

  std::string out;
  out.push_back(1);
  out.push_back(0x50);
  out.push_back(0);  // block count, patched below
  out.push_back(static_cast<char>(C3dProcessor::Intel));
  for (std::size_t i = 0; i < set.groups.size(); ++i) {
    const ParameterGroup& g = set.groups[i];
    if (g.name.empty() || g.name.size() > 127)
      throw InvalidArgument(
          detail::concat("C3D group name '", g.name, "': expected 1 to 127 characters"));
    if (g.description.size() > 255)
      throw InvalidArgument(
          detail::concat("C3D group ", g.name, ": description longer than 255 characters"));
    const int name_length = static_cast<int>(g.name.size());
    out.push_back(static_cast<char>(g.locked ? -name_length : name_length));
    out.push_back(static_cast<char>(-ids[i]));
    out += g.name;
    put_u16_le(out, static_cast<std::uint16_t>(3 + g.description.size()));
    out.push_back(static_cast<char>(g.description.size()));
    out += g.description;
    for (const Parameter& p : g.parameters) put_c3d_parameter(out, p, ids[i]);
  }
  out.push_back(0);  // end marker: a record with an empty name
  out.push_back(0);
  const std::size_t blocks = (out.size() + 511) / 512;
  if (blocks > 255)
    throw InvalidArgument(detail::concat("C3D parameters: ", out.size(),
                                         " bytes, more than the 255 blocks a file can hold"));
  out.resize(blocks * 512, '\0');
  out[2] = static_cast<char>(blocks);
  return out;
}

}  // namespace gaitkin::io::detail
