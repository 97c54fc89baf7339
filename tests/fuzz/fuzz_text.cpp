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

void same_size_or_trap(const gaitkin::Trial& a, const gaitkin::Trial& b) {
  if (a.point_count() != b.point_count() || a.frame_count() != b.frame_count())
    __builtin_trap();  // the writer lost data the reader accepted
}

void trc(std::string_view text) {
  const gaitkin::Trial t = gaitkin::io::detail::parse_trc(text, "fuzz.trc");
  std::ostringstream out;
  gaitkin::io::write_trc(out, t);
  same_size_or_trap(t, gaitkin::io::detail::parse_trc(out.str(), "fuzz-rewritten.trc"));
}

void csv_trial(std::string_view text) {
  const gaitkin::Trial t = gaitkin::io::read_csv_text(text, "fuzz.csv", 100.0);
  std::ostringstream out;
  gaitkin::io::write_csv(out, t);
  same_size_or_trap(t, gaitkin::io::read_csv_text(out.str(), "fuzz-rewritten.csv", 100.0));
}

void csv_table(std::string_view text) {
  const gaitkin::Table t = gaitkin::io::detail::parse_csv_table(text, "fuzz.csv");
  std::ostringstream out;
  gaitkin::io::write_csv(out, t);
  const gaitkin::Table back = gaitkin::io::detail::parse_csv_table(out.str(), "fuzz-rewritten.csv");
  if (back.column_count() != t.column_count() || back.row_count() != t.row_count())
    __builtin_trap();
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
