// Tests of error.hpp: exception messages are printable whatever bytes a file put in a name.
#include <catch2/catch.hpp>

#include <string>

#include "gaitkin/error.hpp"
#include "gaitkin/trial.hpp"

using gaitkin::detail::printable;

namespace {
bool has_control_byte(const std::string& s) {
  for (char c : s) {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x20 || b == 0x7f) return true;
  }
  return false;
}
}  // namespace

TEST_CASE("printable escapes control bytes and invalid UTF-8, keeps valid UTF-8", "[error]") {
  CHECK(printable("LASI") == "LASI");
  CHECK(printable("a\x1b[2Jb") == "a\\x1b[2Jb");
  CHECK(printable(std::string("x\0y", 3)) == "x\\x00y");
  CHECK(printable("tab\there\nline\x7f") == "tab\\x09here\\x0aline\\x7f");
  // Valid two-, three- and four-byte UTF-8 stays: "Müller", "€", U+1F600.
  CHECK(printable("M\xc3\xbcller") == "M\xc3\xbcller");
  CHECK(printable("\xe2\x82\xac") == "\xe2\x82\xac");
  CHECK(printable("\xf0\x9f\x98\x80") == "\xf0\x9f\x98\x80");
  // Not UTF-8: a lone continuation byte, a truncated sequence, an overlong '/', a surrogate,
  // a C1 control (U+009B, the 8-bit CSI), a byte never valid (0xff).
  CHECK(printable("\x80") == "\\x80");
  CHECK(printable("\xc3") == "\\xc3");
  CHECK(printable("\xc0\xaf") == "\\xc0\\xaf");
  CHECK(printable("\xed\xa0\x80") == "\\xed\\xa0\\x80");
  CHECK(printable("\xc2\x9b") == "\\xc2\\x9b");
  CHECK(printable("\xff") == "\\xff");
}

TEST_CASE("every gaitkin exception's message is printable", "[error]") {
  const std::string evil = "RANK\x1b]0;owned\x07\x9b";
  CHECK_FALSE(
      has_control_byte(gaitkin::FormatError(evil + ".c3d", 12, "label '" + evil + "'").what()));
  CHECK_FALSE(has_control_byte(gaitkin::IoError(evil, "cannot open").what()));
  CHECK_FALSE(has_control_byte(gaitkin::InvalidArgument(evil).what()));
  // The accessor keeps the file name as given, for programs that open it.
  CHECK(gaitkin::IoError(evil, "x").file() == evil);
  // A library message quoting a label from a file: Trial::index_of on a missing point.
  gaitkin::Trial t;
  t.labels = {"A"};
  t.positions.assign(3, 0.0);
  t.rate = 100;
  try {
    (void)t.index_of(evil);
    FAIL("index_of found a point that is not there");
  } catch (const gaitkin::InvalidArgument& e) {
    const std::string what = e.what();
    CHECK_FALSE(has_control_byte(what));
    CHECK(what.find("RANK\\x1b]0;owned\\x07") != std::string::npos);
  }
}
