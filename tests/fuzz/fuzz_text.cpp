// libFuzzer target of the text and small binary readers (their in-memory parsers, which the
// file readers call): the first byte of an input picks the parser (its value modulo the number
// of parsers), the rest is the file. Any input must give a result or a gaitkin::Error; a crash,
// hang, leak, sanitizer report or any other exception is a bug. A trial or table that parses is
// also written and parsed again: the writer must accept whatever the reader returns, and keep
// its size.
// Built by tests/fuzz/CMakeLists.txt (-DGAITKIN_BUILD_FUZZERS=ON, clang); run by scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "gaitkin/io/camera_json.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/model_json.hpp"
#include "gaitkin/io/mot.hpp"
#include "gaitkin/io/norms.hpp"
#include "gaitkin/io/pgm.hpp"
#include "gaitkin/io/subject_json.hpp"
#include "gaitkin/io/trc.hpp"
#include "gaitkin/io/vicon_csv.hpp"
#include "gaitkin/io/vsk.hpp"

namespace {

/// Writes what a parser returned and parses it again: the writer may refuse it (InvalidArgument,
/// e.g. a column name with a line break, which the CSV writer cannot quote), but what it writes
/// must parse, with the same size. Anything else traps.
template <typename T, typename Write, typename Parse, typename Same>
void round_trip(const T& value, Write&& write, Parse&& parse, Same&& same) {
  std::ostringstream out;
  try {
    write(out, value);
  } catch (const gaitkin::InvalidArgument&) {
    return;
  }
  try {
    if (!same(value, parse(out.str()))) __builtin_trap();  // the writer lost data
  } catch (const gaitkin::Error&) {
    __builtin_trap();  // the reader refuses what the writer wrote
  }
}

bool same_size(const gaitkin::Trial& a, const gaitkin::Trial& b) {
  return a.point_count() == b.point_count() && a.frame_count() == b.frame_count();
}

void trc(std::string_view text) {
  round_trip(
      gaitkin::io::detail::parse_trc(text, "fuzz.trc"),
      [](std::ostream& o, const gaitkin::Trial& t) { gaitkin::io::write_trc(o, t); },
      [](const std::string& s) { return gaitkin::io::detail::parse_trc(s, "fuzz-rewritten.trc"); },
      same_size);
}

void csv_trial(std::string_view text) {
  round_trip(
      gaitkin::io::read_csv_text(text, "fuzz.csv", 100.0),
      [](std::ostream& o, const gaitkin::Trial& t) { gaitkin::io::write_csv(o, t); },
      [](const std::string& s) {
        return gaitkin::io::read_csv_text(s, "fuzz-rewritten.csv", 100.0);
      },
      same_size);
}

void csv_table(std::string_view text) {
  round_trip(
      gaitkin::io::detail::parse_csv_table(text, "fuzz.csv"),
      [](std::ostream& o, const gaitkin::Table& t) { gaitkin::io::write_csv(o, t); },
      [](const std::string& s) {
        return gaitkin::io::detail::parse_csv_table(s, "fuzz-rewritten.csv");
      },
      [](const gaitkin::Table& a, const gaitkin::Table& b) {
        return a.column_count() == b.column_count() && a.row_count() == b.row_count();
      });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 13) {
      case 0:
        trc(text);
        break;
      case 1:
        csv_trial(text);
        break;
      case 2:
        csv_table(text);
        break;
      case 3:
        gaitkin::io::detail::parse_vicon_csv(text, "fuzz.csv");
        break;
      case 4:
        gaitkin::io::detail::parse_mot(text, "fuzz.mot");
        break;
      case 5:
        gaitkin::io::detail::parse_vsk(text, "fuzz.vsk");
        break;
      case 6:
        gaitkin::io::detail::parse_model_json(text, "fuzz.json");
        break;
      case 7:
        gaitkin::io::parse_norms_json(text, "fuzz.json");
        break;
      case 8:
        gaitkin::io::parse_gcd(text, "fuzz.gcd");
        break;
      case 9:
        gaitkin::io::parse_norms_csv(text, "fuzz.csv");
        break;
      case 10:
        gaitkin::io::detail::parse_subject_json(text, "fuzz.json");
        break;
      case 11:
        gaitkin::io::detail::parse_camera_json(text, "fuzz.json");
        break;
      case 12:
        gaitkin::io::detail::parse_pgm(std::vector<std::uint8_t>(data + 1, data + size),
                                       "fuzz.pgm");
        break;
    }
  } catch (const gaitkin::Error&) {
  }
  return 0;
}
