// Tests of the C3D reader and writer (include/gaitkin/io/c3d_reader.hpp, c3d_writer.hpp).
//
// Expected values come from outside the code under test: the facts c3d.org publishes about its
// sample files (tests/data/c3d-formats/PROVENANCE.md), agreement between the six storage
// variants of one recording, files built byte by byte below (HandC3d, which shares no code
// with the library), values read by hand off Vicon's own CSV export of Movement_trial
// (/work/shared/data/vicon-pig/Movement_trial.csv, 6 significant digits) and round trips.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gaitkin/io/c3d.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/force_plates.hpp"
#include "gaitkin/io/trc.hpp"

using gaitkin::FormatError;
using gaitkin::PointKind;
using gaitkin::Trial;
using gaitkin::io::read_c3d;
using gaitkin::io::read_c3d_bytes;
using gaitkin::io::write_c3d;
using gaitkin::io::write_c3d_bytes;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string data_path(const std::string& rel) {
  return std::string(GAITKIN_TEST_DATA_DIR) + "/" + rel;
}

std::vector<std::uint8_t> load(const std::string& rel) {
  std::ifstream in(data_path(rel), std::ios::binary);
  REQUIRE(in.good());
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
}

Trial read_bytes(const std::vector<std::uint8_t>& b, const std::string& name = "hand.c3d") {
  return read_c3d_bytes(b.data(), b.size(), name);
}
Trial read_bytes(const std::string& b, const std::string& name = "memory.c3d") {
  return read_c3d_bytes(reinterpret_cast<const std::uint8_t*>(b.data()), b.size(), name);
}

/// Same value or both NaN, compared bit for bit otherwise.
bool same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}
bool same_positions(const Trial& a, const Trial& b) {
  if (a.positions.size() != b.positions.size()) return false;
  for (std::size_t i = 0; i < a.positions.size(); ++i)
    if (!same(a.positions[i], b.positions[i])) return false;
  return true;
}
bool same_analog(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!same(a.data()[i], b.data()[i])) return false;
  return true;
}

// ---- hand-made C3D files, written byte by byte ------------------------------------------
// An independent little encoder: IEEE floats for Intel (little-endian) and MIPS (big-endian),
// VAX F-floating for DEC (IEEE bits of 4 x value with the two 16-bit words swapped).
struct HandC3d {
  int processor = 84;
  std::vector<std::uint8_t> b;

  explicit HandC3d(int proc) : processor(proc) { b.assign(512, 0); }

  std::vector<std::uint8_t> enc16(int v) const {
    const auto u = static_cast<std::uint16_t>(v & 0xffff);
    if (processor == 86) return {static_cast<std::uint8_t>(u >> 8), static_cast<std::uint8_t>(u)};
    return {static_cast<std::uint8_t>(u), static_cast<std::uint8_t>(u >> 8)};
  }
  std::vector<std::uint8_t> encf(float v) const {
    float x = processor == 85 ? v * 4.0f : v;
    std::uint32_t u;
    std::memcpy(&u, &x, 4);
    const std::uint8_t le[4] = {static_cast<std::uint8_t>(u), static_cast<std::uint8_t>(u >> 8),
                                static_cast<std::uint8_t>(u >> 16),
                                static_cast<std::uint8_t>(u >> 24)};
    if (processor == 86) return {le[3], le[2], le[1], le[0]};
    if (processor == 85) {
      if (v == 0.0f) return {0, 0, 0, 0};
      return {le[2], le[3], le[0], le[1]};
    }
    return {le[0], le[1], le[2], le[3]};
  }
  void put(const std::vector<std::uint8_t>& v) { b.insert(b.end(), v.begin(), v.end()); }
  void put16(int v) { put(enc16(v)); }
  void putf(float v) { put(encf(v)); }
  void set16(std::size_t at, int v) {
    const auto e = enc16(v);
    std::copy(e.begin(), e.end(), b.begin() + static_cast<std::ptrdiff_t>(at));
  }
  void setf(std::size_t at, float v) {
    const auto e = encf(v);
    std::copy(e.begin(), e.end(), b.begin() + static_cast<std::ptrdiff_t>(at));
  }

  // Parameter records: call begin_parameters(), then group()/param*(), then end_parameters().
  std::size_t section = 0;
  void begin_parameters() {
    section = b.size();
    b[0] = static_cast<std::uint8_t>(section / 512 + 1);
    b[1] = 0x50;
    put({1, 0x50, 0, static_cast<std::uint8_t>(processor)});
  }
  void record(int id, const std::string& name, const std::vector<std::uint8_t>& body) {
    b.push_back(static_cast<std::uint8_t>(name.size()));
    b.push_back(static_cast<std::uint8_t>(static_cast<std::int8_t>(id)));
    b.insert(b.end(), name.begin(), name.end());
    put16(static_cast<int>(2 + body.size()));
    put(body);
  }
  void group(int id, const std::string& name) { record(-id, name, {0}); }
  void param(int gid, const std::string& name, int type, const std::vector<int>& dims,
             const std::vector<std::uint8_t>& data) {
    std::vector<std::uint8_t> body = {static_cast<std::uint8_t>(static_cast<std::int8_t>(type)),
                                      static_cast<std::uint8_t>(dims.size())};
    for (int d : dims) body.push_back(static_cast<std::uint8_t>(d));
    body.insert(body.end(), data.begin(), data.end());
    body.push_back(0);  // no description
    record(gid, name, body);
  }
  void param_i16(int gid, const std::string& name, const std::vector<int>& v,
                 std::vector<int> dims = {}) {
    std::vector<std::uint8_t> data;
    for (int x : v) {
      const auto e = enc16(x);
      data.insert(data.end(), e.begin(), e.end());
    }
    if (dims.empty() && v.size() != 1) dims = {static_cast<int>(v.size())};
    param(gid, name, 2, dims, data);
  }
  void param_f(int gid, const std::string& name, const std::vector<float>& v,
               std::vector<int> dims = {}) {
    std::vector<std::uint8_t> data;
    for (float x : v) {
      const auto e = encf(x);
      data.insert(data.end(), e.begin(), e.end());
    }
    if (dims.empty() && v.size() != 1) dims = {static_cast<int>(v.size())};
    param(gid, name, 4, dims, data);
  }
  void param_str(int gid, const std::string& name, const std::vector<std::string>& v, int width) {
    std::vector<std::uint8_t> data;
    for (std::string s : v) {
      s.resize(static_cast<std::size_t>(width), ' ');
      data.insert(data.end(), s.begin(), s.end());
    }
    param(gid, name, -1, {width, static_cast<int>(v.size())}, data);
  }
  void end_parameters() {
    b.push_back(0);
    b.push_back(0);
    b.resize((b.size() + 511) / 512 * 512, 0);
    b[section + 2] = static_cast<std::uint8_t>((b.size() - section) / 512);
  }
  /// Header words (1-based word n at byte 2(n-1)).
  void header(int points, int analog_values, int first, int last, float scale, int spf,
              float rate) {
    set16(2, points);
    set16(4, analog_values);
    set16(6, first);
    set16(8, last);
    setf(12, scale);
    set16(16, static_cast<int>(b.size() / 512 + 1));  // data starts right here
    set16(18, spf);
    setf(20, rate);
  }
};

/// The "abc" recording, hand-made in any processor and storage: 2 points A, B over frames
/// 10..12 at 100 Hz, B invalid in frame 11; 2 analog channels, 2 samples per frame.
/// Raw positions (x0.5 in integer files): A = (10 + f, -20, 300), B = (1, 2, 3).
/// Raw analog r(f, s, c) = 100 + 10 f + 3 s + c, OFFSET (2, -4), SCALE (0.25, 2), GEN_SCALE 0.5.
std::vector<std::uint8_t> make_abc(int processor, bool real) {
  HandC3d h(processor);
  h.begin_parameters();
  h.group(1, "POINT");
  h.param_i16(1, "USED", {2});
  h.param_f(1, "SCALE", {real ? -0.5f : 0.5f});
  h.param_f(1, "RATE", {100.0f});
  h.param_str(1, "LABELS", {"A", "B"}, 4);
  h.param_str(1, "DESCRIPTIONS", {"first", "second"}, 8);
  h.param(1, "UNITS", -1, {2}, {'m', 'm'});
  h.group(2, "ANALOG");
  h.param_i16(2, "USED", {2});
  h.param_str(2, "LABELS", {"EMG1", "FZ"}, 4);
  h.param_str(2, "UNITS", {"V", "N"}, 2);
  h.param_f(2, "SCALE", {0.25f, 2.0f});
  h.param_i16(2, "OFFSET", {2, -4});
  h.param_f(2, "GEN_SCALE", {0.5f});
  h.param_f(2, "RATE", {200.0f});
  h.end_parameters();
  h.header(2, 4, 10, 12, real ? -0.5f : 0.5f, 2, 100.0f);
  for (int f = 0; f < 3; ++f) {
    const int a[4] = {10 + f, -20, 300, 5};
    const int bb[4] = {1, 2, 3, f == 1 ? -1 : 7};
    for (const int* p : {a, bb})
      for (int k = 0; k < 4; ++k) {
        if (real)
          h.putf(k < 3 ? 0.5f * static_cast<float>(p[k]) : static_cast<float>(p[k]));
        else
          h.put16(p[k]);
      }
    for (int s = 0; s < 2; ++s)
      for (int c = 0; c < 2; ++c) {
        const int r = 100 + 10 * f + 3 * s + c;
        if (real)
          h.putf(static_cast<float>(r));
        else
          h.put16(r);
      }
  }
  return h.b;
}

/// Checks the message of a FormatError: it names the file and a byte offset.
void check_message(const FormatError& e, const std::string& name) {
  const std::string what = e.what();
  CHECK(what.find(name) != std::string::npos);
  CHECK(what.find("byte " + std::to_string(e.offset())) != std::string::npos);
  CHECK(e.file() == name);
}

/// Expects read_c3d_bytes to throw FormatError naming `name` and an offset; returns it.
std::string expect_format_error(const std::vector<std::uint8_t>& b, const std::string& name) {
  try {
    (void)read_c3d_bytes(b.data(), b.size(), name);
  } catch (const FormatError& e) {
    check_message(e, name);
    CHECK(e.offset() <= b.size() + 512);
    return e.what();
  }
  FAIL("no FormatError for " << name);
  return {};
}

/// `b` with `bytes` written over it from offset `at` (a byte edit of a file).
std::vector<std::uint8_t> with_bytes(std::vector<std::uint8_t> b, std::size_t at,
                                     const std::vector<std::uint8_t>& bytes) {
  std::copy(bytes.begin(), bytes.end(), b.begin() + static_cast<std::ptrdiff_t>(at));
  return b;
}
/// A 16-bit word, little-endian (Intel).
std::vector<std::uint8_t> le16(int v) {
  return {static_cast<std::uint8_t>(v & 0xff), static_cast<std::uint8_t>((v >> 8) & 0xff)};
}

/// Data offset of GROUP:PARAM in an Intel file, found by walking the records (test-side code).
std::size_t find_param(const std::vector<std::uint8_t>& b, const std::string& group,
                       const std::string& name) {
  const std::size_t start = (b[0] - 1u) * 512u + 4u;
  int gid = 0;
  for (int pass = 0; pass < 2; ++pass) {
    std::size_t pos = start;
    while (true) {
      const int len = std::abs(static_cast<std::int8_t>(b[pos]));
      const int id = static_cast<std::int8_t>(b[pos + 1]);
      if (len == 0) break;
      const std::string n(reinterpret_cast<const char*>(&b[pos + 2]),
                          static_cast<std::size_t>(len));
      const std::size_t ptr = pos + 2 + static_cast<std::size_t>(len);
      const int off = static_cast<std::int16_t>(b[ptr] | (b[ptr + 1] << 8));
      if (pass == 0 && id < 0 && n == group) gid = -id;
      if (pass == 1 && id == gid && n == name) return ptr + 2;  // the type byte
      if (off == 0) break;
      pos = ptr + static_cast<std::size_t>(off);
    }
  }
  FAIL("no parameter " << group << ":" << name);
  return 0;
}

}  // namespace

// ---- the c3d.org sample files -------------------------------------------------------------

TEST_CASE("the float residual word marks a gap only when it is negative", "[c3d]") {
  // The C3D specification: the residual word converted to a signed integer, negative =
  // invalid. A positive value is a measured sample however large: one vendor writes the
  // residual and camera-mask words as raw bytes, which read as floats such as 1.7e38 (issue
  // 14: those samples once came out as NaN). Before, values of 32768 and more were gaps.
  using gaitkin::io::detail::c3d_float_residual_valid;
  CHECK(c3d_float_residual_valid(0.0f));
  CHECK(c3d_float_residual_valid(-0.0f));  // sign bit of the float set, integer 0
  CHECK(c3d_float_residual_valid(-0.5f));  // converts to integer 0
  CHECK(c3d_float_residual_valid(769.0f));
  CHECK(c3d_float_residual_valid(32767.0f));
  CHECK(c3d_float_residual_valid(32768.0f));
  CHECK(c3d_float_residual_valid(65535.0f));
  CHECK(c3d_float_residual_valid(1.7e38f));
  CHECK(c3d_float_residual_valid(std::numeric_limits<float>::infinity()));
  CHECK_FALSE(c3d_float_residual_valid(-1.0f));
  CHECK_FALSE(c3d_float_residual_valid(-1.7e38f));
  CHECK_FALSE(c3d_float_residual_valid(-std::numeric_limits<float>::infinity()));
  CHECK_FALSE(c3d_float_residual_valid(std::numeric_limits<float>::quiet_NaN()));
}

TEST_CASE("VAX F-floating decodes to the IEEE value", "[c3d]") {
  using gaitkin::io::detail::dec_to_float;
  // 1.0 in VAX F: sign 0, exponent 129, fraction 0 -> stored bytes 80 40 00 00 (word 0x4080).
  CHECK(dec_to_float(0x00004080u) == 1.0f);
  CHECK(dec_to_float(0x0000C140u) == -3.0f);  // -3 = -0.75 x 2^2: exponent 130, fraction .1b
  CHECK(dec_to_float(0x0000C0C0u) == -1.5f);  // exponent 129
  CHECK(dec_to_float(0u) == 0.0f);
  // The smallest VAX magnitude (exponent 1) lands in the IEEE denormals: 2^-128.
  CHECK(dec_to_float(0x00000080u) == std::ldexp(1.0f, -128));
}

TEST_CASE("sample_01: the six storage variants read identically", "[c3d][samples]") {
  const char* names[] = {"Eb015pi", "Eb015vi", "Eb015si", "Eb015pr", "Eb015vr", "Eb015sr"};
  std::vector<Trial> t;
  for (const char* n : names)
    t.push_back(read_c3d(data_path(std::string("c3d-formats/sample_01/") + n + ".c3d")));
  for (const Trial& x : t) {
    // PROVENANCE.md (c3d.org): 450 frames at 50 Hz, 26 points.
    CHECK(x.point_count() == 26);
    CHECK(x.frame_count() == 450);
    CHECK(x.rate == 50.0);
    CHECK(x.first_frame == 1);
    CHECK(x.labels == t[0].labels);
    CHECK(x.analog.samples.cols() == 16);    // ANALOG:USED
    CHECK(x.analog.samples.rows() == 1800);  // 4 samples per frame
    CHECK(x.analog.rate == 200.0);
  }
  CHECK(t[0].labels[0] == "RFT1");
  CHECK(t[0].analog.labels[0] == "FX1");
  // Same storage kind across processor types: bit-identical.
  CHECK(same_positions(t[0], t[1]));
  CHECK(same_positions(t[0], t[2]));
  CHECK(same_positions(t[3], t[4]));
  CHECK(same_positions(t[3], t[5]));
  CHECK(same_analog(t[0].analog.samples, t[1].analog.samples));
  CHECK(same_analog(t[0].analog.samples, t[2].analog.samples));
  CHECK(same_analog(t[3].analog.samples, t[4].analog.samples));
  CHECK(same_analog(t[3].analog.samples, t[5].analog.samples));
  // Integer vs real: the integer file quantises to POINT:SCALE (0.0833 mm), so a coordinate can
  // differ from the real file's by at most half a step; the invalid samples are the same.
  const double step = 0.0833333358168602;
  double worst = 0;
  std::size_t invalid = 0;
  for (std::size_t i = 0; i < t[0].positions.size(); ++i) {
    REQUIRE(std::isnan(t[0].positions[i]) == std::isnan(t[3].positions[i]));
    if (std::isnan(t[0].positions[i])) {
      ++invalid;
      continue;
    }
    worst = std::max(worst, std::abs(t[0].positions[i] - t[3].positions[i]));
  }
  CHECK(worst <= step / 2);
  CHECK(invalid > 0);
  CHECK(invalid % 3 == 0);
}

TEST_CASE("sample_02: the six variants agree, NaN where the residual is negative",
          "[c3d][samples]") {
  const char* names[] = {"pc_int", "sgi_int", "dec_int", "pc_real", "sgi_real", "dec_real"};
  std::vector<Trial> t;
  for (const char* n : names)
    t.push_back(read_c3d(data_path(std::string("c3d-formats/sample_02/") + n + ".c3d")));
  for (const Trial& x : t) {
    // PROVENANCE.md: 89 frames at 50 Hz, 36 points.
    CHECK(x.point_count() == 36);
    CHECK(x.frame_count() == 89);
    CHECK(x.rate == 50.0);
    CHECK(x.labels == t[0].labels);
    // NaN at the same places in all six files.
    for (std::size_t i = 0; i < x.positions.size(); ++i)
      REQUIRE(std::isnan(x.positions[i]) == std::isnan(t[0].positions[i]));
  }
  // RFT1 in frame 1 is stored as (0, 0, 0) with residual -1: NaN, not zero.
  CHECK(std::isnan(t[0].point(0, 0).x()));
  CHECK(std::isnan(t[3].point(0, 0).x()));
  std::size_t invalid_points = 0;
  for (std::size_t f = 0; f < t[0].frame_count(); ++f)
    for (std::size_t p = 0; p < t[0].point_count(); ++p)
      invalid_points += std::isnan(t[0].point(f, p).x());
  // 228 negative residual words, counted by an independent script over pc_int.c3d.
  CHECK(invalid_points == 228);
  CHECK(same_positions(t[0], t[1]));  // pc_int and sgi_int hold the same integers
  CHECK(same_positions(t[3], t[4]));  // the three real files are bit-identical
  CHECK(same_positions(t[3], t[5]));
  // dec_int is not a byte-order copy of pc_int: 154 coordinates / camera masks differ by one
  // integer step (the files were quantised separately), so the bound there is one step.
  const double step = 0.28118187189102173;
  std::size_t beyond_half_step = 0, compared = 0;
  for (std::size_t i = 0; i < t[0].positions.size(); ++i) {
    if (std::isnan(t[0].positions[i])) continue;
    CHECK(std::abs(t[2].positions[i] - t[0].positions[i]) <= step * 1.0000001);
    const double d = std::abs(t[0].positions[i] - t[3].positions[i]);
    // Integer vs real: within one quantisation step, and within half a step for all but a
    // few (59 of 8928) coordinates where the integer file was truncated rather than rounded.
    CHECK(d <= step * 1.0000001);
    beyond_half_step += d > step / 2;
    ++compared;
  }
  CHECK(compared == 36 * 89 * 3 - 3 * invalid_points);
  CHECK(beyond_half_step * 100 < compared);
}

TEST_CASE("Movement_trial.c3d: Vicon Nexus 2.6 Plug-in-Gait trial", "[c3d][vicon]") {
  const Trial t = read_c3d(data_path("vicon-pig/Movement_trial.c3d"));
  CHECK(t.rate == 120.0);
  CHECK(t.frame_count() == 323);
  CHECK(t.first_frame == 695);  // the CSV export's first frame is 695 as well
  CHECK(t.point_count() == 239);
  CHECK(t.source_units == "mm");
  CHECK(t.analog.samples.cols() == 69);
  CHECK(t.analog.rate == 1080.0);
  CHECK(t.analog.samples.rows() == 323 * 9);
  CHECK(t.analog.labels[0] == "Force.Fx1");
  CHECK(t.analog.units[0] == "N");
  // The file stores labels without the subject prefix (SUBJECTS:USES_PREFIXES = 0); the
  // subject is named in SUBJECTS:NAMES, and the CSV's "Test:" names are found all the same.
  CHECK(t.labels[0] == "LBHD");
  CHECK(gaitkin::io::c3d_subject_names(t) == std::vector<std::string>{"Test"});
  CHECK(gaitkin::io::c3d_subject_prefixes(t).empty());
  const std::size_t hip = t.index_of("Test:LHipAngles");
  CHECK(t.labels[hip] == "LHipAngles");
  CHECK(t.kinds[hip] == PointKind::Angle);
  CHECK(t.kinds[t.index_of("LKneeMoment")] == PointKind::Moment);
  CHECK(t.kinds[t.index_of("LAnklePower")] == PointKind::Power);
  CHECK(t.kinds[t.index_of("LGroundReactionForce")] == PointKind::Force);
  CHECK(t.kinds[t.index_of("LASI")] == PointKind::Marker);
  const auto angles = gaitkin::io::point_group_list(t, "ANGLES");
  CHECK(angles.size() == 26);
  CHECK(angles[0] == "LHipAngles");
  CHECK(gaitkin::io::point_group_list(t, "POWERS").size() == 16);
  CHECK(gaitkin::io::point_group_list(t, "MODELED_MARKERS") ==
        std::vector<std::string>{"CentreOfMass", "CentreOfMassFloor"});
  CHECK(t.parameters.find("MANUFACTURER", "SOFTWARE")->strings[0] == "Vicon Nexus");
  CHECK(t.parameters.find("PROCESSING", "Bodymass")->numbers[0] == 85.0);

  // Values read by hand off Vicon's CSV export (6 significant digits: the tolerance is half
  // a unit in the last printed digit).
  struct Row {
    const char* label;
    std::size_t frame;  // index from 695
    double x, y, z, tol_x, tol_y, tol_z;
  };
  const Row rows[] = {
      {"Test:LHipAngles", 0, 38.6478, 1.31937, 36.3043, 5e-5, 5e-6, 5e-5},
      {"Test:LHipAngles", 1, 38.5876, 1.26081, 36.0553, 5e-5, 5e-6, 5e-5},
      {"Test:LHipAngles", 2, 38.5093, 1.18598, 35.7776, 5e-5, 5e-6, 5e-5},
      {"Test:LHipAngles", 322, 30.9085, -3.73713, 35.98, 5e-5, 5e-6, 5e-3},
      // LFEO is the origin of the CSV's LFE segment (TX, TY, TZ).
      {"Test:LFEO", 0, 1007.22, 127.194, 1219.26, 5e-3, 5e-4, 5e-3},
      {"Test:LFEO", 322, -236.583, 119.707, 265.438, 5e-4, 5e-4, 5e-4},
      {"Test:CentreOfMass", 0, 1046.47, 223.332, 1743.44, 5e-3, 5e-4, 5e-3},
  };
  for (const Row& r : rows) {
    INFO(r.label << " frame " << 695 + r.frame);
    const Eigen::Vector3d p = t.point(r.frame, t.index_of(r.label));
    CHECK(p.x() == Approx(r.x).margin(r.tol_x));
    CHECK(p.y() == Approx(r.y).margin(r.tol_y));
    CHECK(p.z() == Approx(r.z).margin(r.tol_z));
  }
  // The CSV leaves LKneeMoment empty in the first frames: invalid samples, NaN.
  CHECK(std::isnan(t.point(0, t.index_of("LKneeMoment")).x()));
  CHECK(t.events.empty());  // EVENT:USED is 0 in this file
}

TEST_CASE("read options: without the analog samples, without the model outputs", "[c3d][vicon]") {
  // What a pipeline that computes its own outputs from the markers reads (gaitkin batch): the
  // same markers, sample for sample, and the same frames, events and parameters.
  const std::string path = data_path("vicon-pig/Movement_trial.c3d");
  const Trial full = read_c3d(path);
  gaitkin::io::C3dReadOptions o;
  o.model_outputs = false;
  o.analog = false;
  const Trial lean = read_c3d(path, o);
  std::size_t markers = 0;
  for (PointKind k : full.kinds) markers += k == PointKind::Marker;
  REQUIRE(markers > 0);
  REQUIRE(markers < full.point_count());  // the file stores model outputs
  REQUIRE(lean.point_count() == markers);
  CHECK(lean.frame_count() == full.frame_count());
  CHECK(lean.rate == full.rate);
  CHECK(lean.first_frame == full.first_frame);
  CHECK(lean.events.size() == full.events.size());
  CHECK(lean.parameters.groups.size() == full.parameters.groups.size());
  CHECK(lean.warnings == full.warnings);
  std::size_t j = 0;
  for (std::size_t i = 0; i < full.point_count(); ++i) {
    if (full.kinds[i] != PointKind::Marker) continue;
    INFO(full.labels[i]);
    REQUIRE(lean.labels[j] == full.labels[i]);
    CHECK(lean.descriptions[j] == full.descriptions[i]);
    CHECK(lean.kinds[j] == PointKind::Marker);
    for (std::size_t f = 0; f < full.frame_count(); ++f) {
      const Eigen::Vector3d a = full.point(f, i), b = lean.point(f, j);
      if (!(a.array().isNaN().any() ? b.array().isNaN().all() : a == b)) {
        CHECK(a == b);
        break;
      }
    }
    ++j;
  }
  // The model outputs are gone: no listed kind is left, and their names are not found.
  CHECK(gaitkin::io::point_group_list(lean, "ANGLES").empty());
  CHECK_FALSE(lean.find("LHipAngles").has_value());
  // The analog channels keep their description, without samples; the plates cannot be read.
  CHECK(lean.analog.labels == full.analog.labels);
  CHECK(lean.analog.units == full.analog.units);
  CHECK(lean.analog.rate == full.analog.rate);
  CHECK(lean.analog.samples.size() == 0);
  CHECK_THROWS_AS(gaitkin::io::read_force_plates(lean), gaitkin::Error);
  // Each option alone; from memory as from the file.
  gaitkin::io::C3dReadOptions only_outputs;
  only_outputs.model_outputs = false;
  const Trial no_outputs = read_c3d(path, only_outputs);
  CHECK(no_outputs.point_count() == markers);
  CHECK(no_outputs.analog.samples == full.analog.samples);
  gaitkin::io::C3dReadOptions only_analog;
  only_analog.analog = false;
  const Trial no_analog = read_c3d(path, only_analog);
  CHECK(no_analog.point_count() == full.point_count());
  CHECK(no_analog.analog.samples.size() == 0);
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  const Trial from_memory = read_c3d_bytes(bytes.data(), bytes.size(), path, o);
  CHECK(from_memory.labels == lean.labels);
  CHECK(from_memory.positions.size() == lean.positions.size());
}

TEST_CASE("sample_03: EVENT groups of Vicon Workstation trials", "[c3d][events]") {
  const Trial nz = read_c3d(data_path("c3d-formats/sample_03/gait-pig-nz.c3d"));
  CHECK(nz.rate == 120.0);  // PROVENANCE.md: 120 Hz, 301 frames
  CHECK(nz.frame_count() == 301);
  REQUIRE(nz.events.size() == 7);
  CHECK(nz.events[0].context == "Right");
  CHECK(nz.events[0].label == "Foot Strike");
  CHECK(nz.events[0].icon_id == 1);
  CHECK(nz.events[1].label == "Foot Off");
  CHECK(nz.events[0].time_s == Approx(3.1333333).margin(1e-6));
  for (const gaitkin::Event& e : nz.events) {
    CHECK((e.label == "Foot Strike" || e.label == "Foot Off"));
    CHECK((e.context == "Left" || e.context == "Right"));
    // Event frames (time x rate + 1) fall inside the recorded frames.
    const double frame = e.time_s * nz.rate + 1;
    CHECK(frame >= nz.first_frame);
    CHECK(frame <= nz.first_frame + static_cast<double>(nz.frame_count()) - 1);
  }

  const Trial dec = read_c3d(data_path("c3d-formats/sample_03/gait-pig.c3d"));  // DEC, 50 Hz
  CHECK(dec.rate == 50.0);
  REQUIRE(dec.events.size() == 9);
  CHECK(dec.events[0].context == "Left");
  CHECK(dec.events[0].subject == "A22");
  CHECK(dec.events[0].time_s == Approx(0.57).margin(1e-6));
  CHECK(dec.events[0].description ==
        "The moment any part of the foot first contacts the floor during a gait cycle.");
  CHECK(gaitkin::io::c3d_subject_prefixes(dec) == std::vector<std::string>{"A22:"});
  CHECK(dec.labels[0] == "A22:RKNE");
  CHECK(dec.find("RKNE") == std::size_t{0});
  CHECK(dec.kinds[dec.index_of("A22:LHipAngles")] == PointKind::Angle);
  CHECK(dec.kinds[dec.index_of("A22:LHipPower")] == PointKind::Power);
}

// ---- hand-made files --------------------------------------------------------------------

TEST_CASE("hand-made files: all processors and storages read the same values", "[c3d][hand]") {
  for (int proc : {84, 85, 86}) {
    for (bool real : {false, true}) {
      INFO("processor " << proc << (real ? " real" : " integer"));
      const Trial t = read_bytes(make_abc(proc, real));
      REQUIRE(t.point_count() == 2);
      REQUIRE(t.frame_count() == 3);
      CHECK(t.labels == std::vector<std::string>{"A", "B"});
      CHECK(t.descriptions == std::vector<std::string>{"first", "second"});
      CHECK(t.first_frame == 10);
      CHECK(t.rate == 100.0);
      for (std::size_t f = 0; f < 3; ++f) {
        CHECK(t.point(f, 0).x() == 0.5 * (10.0 + static_cast<double>(f)));
        CHECK(t.point(f, 0).y() == -10.0);
        CHECK(t.point(f, 0).z() == 150.0);
      }
      CHECK(t.point(0, 1).x() == 0.5);
      CHECK(t.point(2, 1).z() == 1.5);
      CHECK(std::isnan(t.point(1, 1).x()));  // residual -1
      CHECK(std::isnan(t.point(1, 1).z()));
      REQUIRE(t.analog.samples.rows() == 6);
      REQUIRE(t.analog.samples.cols() == 2);
      CHECK(t.analog.rate == 200.0);
      CHECK(t.analog.labels == std::vector<std::string>{"EMG1", "FZ"});
      CHECK(t.analog.units == std::vector<std::string>{"V", "N"});
      const double offset[2] = {2, -4}, scale[2] = {0.25, 2.0};
      for (int f = 0; f < 3; ++f)
        for (int s = 0; s < 2; ++s)
          for (int c = 0; c < 2; ++c) {
            const double raw = 100 + 10 * f + 3 * s + c;
            CHECK(t.analog.samples(2 * f + s, c) == (raw - offset[c]) * scale[c] * 0.5);
          }
    }
  }
}

TEST_CASE("hand-made file: events with minutes and seconds", "[c3d][hand][events]") {
  HandC3d h(84);
  h.begin_parameters();
  h.group(1, "POINT");
  h.param_i16(1, "USED", {0});
  h.param_f(1, "RATE", {50.0f});
  h.group(3, "EVENT");
  h.param_i16(3, "USED", {2});
  h.param_str(3, "CONTEXTS", {"Left", "Right"}, 5);
  h.param_str(3, "LABELS", {"Foot Strike", "Foot Off"}, 11);
  h.param_str(3, "DESCRIPTIONS", {"contact", "lift"}, 8);
  h.param_str(3, "SUBJECTS", {"Bob", ""}, 4);
  h.param_f(3, "TIMES", {1.0f, 2.5f, 0.0f, 0.75f}, {2, 2});
  h.param_i16(3, "ICON_IDS", {1, 2});
  h.end_parameters();
  h.header(0, 0, 1, 10, -1.0f, 0, 50.0f);
  const Trial t = read_bytes(h.b);
  REQUIRE(t.events.size() == 2);
  CHECK(t.events[0].context == "Left");
  CHECK(t.events[0].label == "Foot Strike");
  CHECK(t.events[0].description == "contact");
  CHECK(t.events[0].subject == "Bob");
  CHECK(t.events[0].time_s == 62.5);  // 1 min + 2.5 s
  CHECK(t.events[0].icon_id == 1);
  CHECK(t.events[1].context == "Right");
  CHECK(t.events[1].subject.empty());
  CHECK(t.events[1].time_s == 0.75);
  CHECK(t.events[1].icon_id == 2);
}

TEST_CASE("hand-made file: LABELS2 continues LABELS beyond 255 points", "[c3d][hand]") {
  HandC3d h(84);
  std::vector<std::string> first, second;
  for (int i = 1; i <= 300; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "P%03d", i);
    (i <= 255 ? first : second).push_back(name);
  }
  h.begin_parameters();
  h.group(1, "POINT");
  h.param_i16(1, "USED", {300});
  h.param_f(1, "SCALE", {1.0f});
  h.param_f(1, "RATE", {60.0f});
  h.param_str(1, "LABELS", first, 4);
  h.param_str(1, "LABELS2", second, 4);
  h.param_str(1, "DESCRIPTIONS", {"d1"}, 2);
  h.end_parameters();
  h.header(300, 0, 1, 1, 1.0f, 0, 60.0f);
  for (int i = 0; i < 300; ++i) {
    h.put16(i);
    h.put16(-i);
    h.put16(2 * i);
    h.put16(0);
  }
  const Trial t = read_bytes(h.b);
  REQUIRE(t.point_count() == 300);
  CHECK(t.labels[0] == "P001");
  CHECK(t.labels[254] == "P255");
  CHECK(t.labels[255] == "P256");
  CHECK(t.labels[299] == "P300");
  CHECK(t.descriptions[0] == "d1");
  CHECK(t.descriptions[299].empty());
  CHECK(t.point(0, 299) == Eigen::Vector3d(299, -299, 598));
}

TEST_CASE("hand-made file: POINT:UNITS m scales markers, never the listed model outputs",
          "[c3d][hand]") {
  HandC3d h(84);
  h.begin_parameters();
  h.group(1, "POINT");
  h.param_i16(1, "USED", {3});
  h.param_f(1, "SCALE", {-0.001f});
  h.param_f(1, "RATE", {100.0f});
  h.param_str(1, "LABELS", {"Sub:M1", "Sub:LHipAngles", "Sub:LHipPower"}, 14);
  h.param(1, "UNITS", -1, {1}, {'m'});
  h.param_str(1, "ANGLES", {"LHipAngles"}, 10);  // listed without the prefix
  h.param_str(1, "POWERS", {"Sub:LHipPower"}, 13);
  h.end_parameters();
  h.header(3, 0, 1, 1, -0.001f, 0, 100.0f);
  for (float v : {1.5f, 2.0f, -0.25f, 0.0f, 10.0f, 20.0f, 30.0f, 0.0f, 0.5f, 0.25f, 0.125f, 0.0f})
    h.putf(v);
  const Trial t = read_bytes(h.b);
  CHECK(t.source_units == "m");
  CHECK(t.kinds == std::vector<PointKind>{PointKind::Marker, PointKind::Angle, PointKind::Power});
  CHECK(t.point(0, 0) == Eigen::Vector3d(1500, 2000, -250));
  CHECK(t.point(0, 1) == Eigen::Vector3d(10, 20, 30));
  CHECK(t.point(0, 2) == Eigen::Vector3d(0.5, 0.25, 0.125));
  // Without the model outputs: the marker alone, at the same place.
  gaitkin::io::C3dReadOptions o;
  o.model_outputs = false;
  const Trial m = read_c3d_bytes(h.b.data(), h.b.size(), "hand.c3d", o);
  CHECK(m.labels == std::vector<std::string>{"Sub:M1"});
  CHECK(m.kinds == std::vector<PointKind>{PointKind::Marker});
  CHECK(m.frame_count() == 1);
  CHECK(m.point(0, 0) == Eigen::Vector3d(1500, 2000, -250));
}

TEST_CASE("hand-made file: model outputs only, read without them, keep their frames",
          "[c3d][hand]") {
  HandC3d h(84);
  h.begin_parameters();
  h.group(1, "POINT");
  h.param_i16(1, "USED", {2});
  h.param_f(1, "SCALE", {-1.0f});
  h.param_f(1, "RATE", {100.0f});
  h.param_str(1, "LABELS", {"LHipAngles", "LHipPower"}, 10);
  h.param_str(1, "ANGLES", {"LHipAngles"}, 10);
  h.param_str(1, "POWERS", {"LHipPower"}, 9);
  h.end_parameters();
  h.header(2, 0, 1, 3, -1.0f, 0, 100.0f);
  for (int f = 0; f < 3; ++f)
    for (float v : {1.0f, 2.0f, 3.0f, 0.0f, 4.0f, 5.0f, 6.0f, 0.0f}) h.putf(v + f);
  gaitkin::io::C3dReadOptions o;
  o.model_outputs = false;
  const Trial t = read_c3d_bytes(h.b.data(), h.b.size(), "hand.c3d", o);
  CHECK(t.point_count() == 0);
  CHECK(t.frame_count() == 3);
  CHECK(t.positions.empty());
  CHECK(read_bytes(h.b).point(2, 1) == Eigen::Vector3d(6, 7, 8));
}

TEST_CASE("hand-made file: float residual words decide validity by their sign", "[c3d][hand]") {
  const float residuals[] = {
      0.0f, -0.0f, -0.5f, 769.0f, -1.0f, 1.7e38f, std::numeric_limits<float>::quiet_NaN()};
  const bool valid[] = {true, true, true, true, false, true, false};
  for (int proc : {84, 85, 86}) {
    INFO("processor " << proc);
    HandC3d h(proc);
    h.begin_parameters();
    h.group(1, "POINT");
    h.param_i16(1, "USED", {7});
    h.param_f(1, "SCALE", {-1.0f});
    h.param_f(1, "RATE", {100.0f});
    h.end_parameters();
    h.header(7, 0, 1, 1, -1.0f, 0, 100.0f);
    for (float r : residuals) {
      h.putf(1.0f);
      h.putf(2.0f);
      h.putf(3.0f);
      if (proc == 85 && std::isnan(r))
        h.put({0x00, 0x80, 0x00, 0x00});  // VAX reserved operand: sign 1, exponent 0
      else
        h.putf(r);
    }
    const Trial t = read_bytes(h.b);
    for (std::size_t i = 0; i < 7; ++i) {
      INFO("residual " << residuals[i]);
      CHECK(std::isnan(t.point(0, i).x()) == !valid[i]);
      if (valid[i]) CHECK(t.point(0, i).z() == 3.0);
    }
    CHECK(t.labels[0] == "*1");  // no POINT:LABELS: numbered placeholders
  }
}

TEST_CASE("hand-made file: TRIAL fields give frame numbers beyond 65535", "[c3d][hand]") {
  const int frames = 70000;  // more than the 16-bit header words can count
  const int first = 70001;
  HandC3d h(84);
  h.begin_parameters();
  h.group(1, "POINT");
  h.param_i16(1, "USED", {1});
  h.param_f(1, "SCALE", {1.0f});
  h.param_f(1, "RATE", {1000.0f});
  h.group(2, "TRIAL");
  const int last = first + frames - 1;
  h.param_i16(2, "ACTUAL_START_FIELD", {first & 0xffff, first >> 16});
  h.param_i16(2, "ACTUAL_END_FIELD", {last & 0xffff, last >> 16});
  h.end_parameters();
  h.header(1, 0, 65535, 65535, 1.0f, 0, 1000.0f);
  for (int f = 0; f < frames; ++f) {
    h.put16(f % 1000);
    h.put16(1);
    h.put16(2);
    h.put16(0);
  }
  const Trial t = read_bytes(h.b);
  CHECK(t.first_frame == first);
  REQUIRE(t.frame_count() == static_cast<std::size_t>(frames));
  CHECK(t.point(69999, 0).x() == 999.0);
  // And the writer stores the same frame numbers back.
  const Trial back = read_bytes(write_c3d_bytes(t));
  CHECK(back.first_frame == first);
  CHECK(back.frame_count() == static_cast<std::size_t>(frames));
  CHECK(same_positions(t, back));
}

// ---- writing ----------------------------------------------------------------------------

namespace {
Trial make_trial() {
  Trial t;
  t.rate = 100.0;
  t.first_frame = 7;
  t.add_point("Bob:LASI", PointKind::Marker, 4, "left ASIS");
  t.add_point("Bob:LHipAngles", PointKind::Angle, 4);
  t.add_point("Bob:LHipMoment", PointKind::Moment, 4);
  t.add_point("Bob:LHipPower", PointKind::Power, 4);
  t.add_point("Bob:LHipForce", PointKind::Force, 4);
  for (std::size_t f = 0; f < 4; ++f)
    for (std::size_t p = 0; p < 5; ++p)
      t.point(f, p) = Eigen::Vector3d(0.1 * f + p, -1.0 / 3.0 * p, 1000.0 + std::sqrt(2.0) * f);
  t.point(2, 0) = Eigen::Vector3d(kNaN, kNaN, kNaN);  // an occluded marker
  t.analog.rate = 300.0;
  t.analog.labels = {"EMG", "Fz"};
  t.analog.descriptions = {"muscle", "force"};
  t.analog.units = {"V", "N"};
  t.analog.samples.resize(12, 2);
  for (Eigen::Index i = 0; i < 12; ++i) {
    t.analog.samples(i, 0) = std::sin(0.1 * static_cast<double>(i));
    t.analog.samples(i, 1) = 700.0 + static_cast<double>(i) / 7.0;
  }
  t.events.push_back({"Left", "Foot Strike", 0.07, "contact", "Bob", 1});
  t.events.push_back({"Right", "Foot Off", 0.091, "", "Bob", 2});
  gaitkin::ParameterGroup g;
  g.name = "MYGROUP";
  g.description = "kept";
  gaitkin::Parameter c;
  c.name = "NAMES";
  c.type = gaitkin::ParameterType::Char;
  c.dimensions = {6, 2};
  c.strings = {"alpha", "beta"};
  gaitkin::Parameter b;
  b.name = "FLAGS";
  b.type = gaitkin::ParameterType::Byte;
  b.dimensions = {3};
  b.numbers = {0, 200, 255};
  gaitkin::Parameter i;
  i.name = "COUNTS";
  i.type = gaitkin::ParameterType::Int16;
  i.dimensions = {2};
  i.numbers = {-32768, 32767};
  i.locked = true;
  gaitkin::Parameter m;
  m.name = "MATRIX";
  m.type = gaitkin::ParameterType::Float;
  m.dimensions = {2, 2, 2};
  m.numbers = {1, 2, 3, 4, 5, 6, 7, 0.125};
  m.description = "a 2x2x2 array";
  g.parameters = {c, b, i, m};
  t.parameters.groups.push_back(g);
  gaitkin::ParameterGroup point;
  point.name = "POINT";
  gaitkin::Parameter custom;
  custom.name = "CUSTOM_NOTE";
  custom.type = gaitkin::ParameterType::Char;
  custom.dimensions = {5};
  custom.strings = {"hello"};
  point.parameters = {custom};
  t.parameters.groups.push_back(point);
  return t;
}
}  // namespace

TEST_CASE("write then read gives the trial back at float precision", "[c3d][write]") {
  const Trial t = make_trial();
  const std::string path = std::string(GAITKIN_BINARY_DIR) + "/test_io_c3d_roundtrip.c3d";
  gaitkin::io::C3dWriteOptions options;
  options.command_line = "gaitkin convert in.trc out.c3d";
  write_c3d(t, path, options);
  const Trial r = read_c3d(path);
  std::remove(path.c_str());

  CHECK(r.labels == t.labels);
  CHECK(r.descriptions == t.descriptions);
  CHECK(r.kinds == t.kinds);
  CHECK(r.rate == t.rate);
  CHECK(r.first_frame == 7);
  CHECK(r.source_units == "mm");
  REQUIRE(r.positions.size() == t.positions.size());
  for (std::size_t k = 0; k < t.positions.size(); ++k)
    CHECK(same(r.positions[k], static_cast<double>(static_cast<float>(t.positions[k]))));
  CHECK(std::isnan(r.point(2, 0).y()));
  CHECK(r.point(1, 0).x() == static_cast<double>(0.1f));
  REQUIRE(r.analog.samples.rows() == 12);
  REQUIRE(r.analog.samples.cols() == 2);
  CHECK(r.analog.rate == 300.0);
  CHECK(r.analog.labels == t.analog.labels);
  CHECK(r.analog.descriptions == t.analog.descriptions);
  CHECK(r.analog.units == t.analog.units);
  for (Eigen::Index k = 0; k < t.analog.samples.size(); ++k)
    CHECK(r.analog.samples.data()[k] ==
          static_cast<double>(static_cast<float>(t.analog.samples.data()[k])));
  REQUIRE(r.events.size() == 2);
  for (std::size_t e = 0; e < 2; ++e) {
    CHECK(r.events[e].context == t.events[e].context);
    CHECK(r.events[e].label == t.events[e].label);
    CHECK(r.events[e].description == t.events[e].description);
    CHECK(r.events[e].subject == t.events[e].subject);
    CHECK(r.events[e].icon_id == t.events[e].icon_id);
    CHECK(r.events[e].time_s == static_cast<double>(static_cast<float>(t.events[e].time_s)));
  }
  // Unknown groups and parameters survive, every type.
  const gaitkin::ParameterGroup* g = r.parameters.group("MYGROUP");
  REQUIRE(g != nullptr);
  CHECK(g->description == "kept");
  CHECK(g->find("NAMES")->strings == std::vector<std::string>{"alpha", "beta"});
  CHECK(g->find("NAMES")->dimensions == std::vector<int>{6, 2});
  CHECK(g->find("FLAGS")->numbers == std::vector<double>{0, 200, 255});
  CHECK(g->find("COUNTS")->numbers == std::vector<double>{-32768, 32767});
  CHECK(g->find("COUNTS")->locked);
  CHECK(g->find("MATRIX")->dimensions == std::vector<int>{2, 2, 2});
  CHECK(g->find("MATRIX")->numbers == std::vector<double>{1, 2, 3, 4, 5, 6, 7, 0.125});
  CHECK(g->find("MATRIX")->description == "a 2x2x2 array");
  CHECK(r.parameters.find("POINT", "CUSTOM_NOTE")->strings == std::vector<std::string>{"hello"});
  // The type lists come from Trial::kinds.
  CHECK(r.parameters.find("POINT", "ANGLES")->strings ==
        std::vector<std::string>{"Bob:LHipAngles"});
  CHECK(r.parameters.find("POINT", "MOMENTS")->strings ==
        std::vector<std::string>{"Bob:LHipMoment"});
  CHECK(r.parameters.find("POINT", "POWERS")->strings == std::vector<std::string>{"Bob:LHipPower"});
  CHECK(r.parameters.find("POINT", "FORCES")->strings == std::vector<std::string>{"Bob:LHipForce"});
  // The GAITKIN group.
  CHECK(r.parameters.find("GAITKIN", "VERSION")->strings[0] == gaitkin::version_string());
  CHECK(r.parameters.find("GAITKIN", "COMMAND_LINE")->strings[0] ==
        "gaitkin convert in.trc out.c3d");
}

TEST_CASE("a command line longer than a C3D dimension is stored in rows", "[c3d][write]") {
  // A real failure: gaitkin angles with long paths wrote nothing ("dimension 261 outside
  // 0..255"). Rows of <= 255 characters, never ending on a space, join back to the text.
  const Trial t = make_trial();
  std::string cmd = "gaitkin angles";
  while (cmd.size() < 700) cmd += " /a/rather/long/path/to/a/trial" + std::to_string(cmd.size());
  cmd.replace(250, 10, "          ");  // spaces across the first row boundary
  gaitkin::io::C3dWriteOptions options;
  options.command_line = cmd;
  const std::string path = std::string(GAITKIN_BINARY_DIR) + "/test_io_c3d_long_command.c3d";
  write_c3d(t, path, options);
  const Trial r = read_c3d(path);
  std::remove(path.c_str());
  const gaitkin::Parameter* p = r.parameters.find("GAITKIN", "COMMAND_LINE");
  REQUIRE(p != nullptr);
  CHECK(p->strings.size() == 3);
  std::string joined;
  for (const std::string& row : p->strings) {
    CHECK(row.size() <= 255);
    joined += row;
  }
  CHECK(joined == cmd);
}

TEST_CASE("the vertical is read from POINT:Y_SCREEN and written there", "[c3d][vertical]") {
  CHECK(read_c3d(data_path("vicon-pig/Movement_trial.c3d")).up == gaitkin::LabAxis{2, 1});
  // sample_01 (X_SCREEN +Y, Y_SCREEN +Z, "Lab. axis along Y-screen"): +Z.
  CHECK(read_c3d(data_path("c3d-formats/sample_01/Eb015pi.c3d")).up == gaitkin::LabAxis{2, 1});
  Trial t;
  t.rate = 50;
  t.add_point("A", PointKind::Marker, 1);
  t.point(0, 0) = Eigen::Vector3d(1, 2, 3);
  CHECK_FALSE(read_bytes(write_c3d_bytes(t)).up);  // nothing stated, nothing written
  t.up = gaitkin::LabAxis{1, 1};
  const std::string b = write_c3d_bytes(t);
  // The parameter records as the C3D specification lays them out: name, 2-byte offset to the
  // next record, type -1 (char), 1 dimension of 2, then the characters.
  const auto record = [&](const std::string& name) {
    const std::size_t at = b.find(name);
    REQUIRE(at != std::string::npos);
    const auto* u = reinterpret_cast<const std::uint8_t*>(b.data()) + at + name.size() + 2;
    CHECK(u[0] == 0xff);
    CHECK(u[1] == 1);
    CHECK(u[2] == 2);
    return std::string(reinterpret_cast<const char*>(u + 3), 2);
  };
  CHECK(record("Y_SCREEN") == "+Y");
  CHECK(record("X_SCREEN") == "+X");
  CHECK(read_bytes(b).up == gaitkin::LabAxis{1, 1});
  // A source's screen axes do not outlive a trial that no longer states them.
  Trial r = read_bytes(b);
  r.up.reset();
  CHECK(write_c3d_bytes(r).find("Y_SCREEN") == std::string::npos);
}

TEST_CASE("the writer stores NaN as residual -1 with zero coordinates", "[c3d][write]") {
  Trial t;
  t.rate = 50;
  t.add_point("A", PointKind::Marker, 2);
  t.point(0, 0) = Eigen::Vector3d(1, 2, 3);
  t.point(1, 0) = Eigen::Vector3d(4, kNaN, 6);
  const std::string b = write_c3d_bytes(t);
  const auto* u = reinterpret_cast<const std::uint8_t*>(b.data());
  REQUIRE(u[1] == 0x50);
  const std::size_t data = (static_cast<std::size_t>(u[16] | (u[17] << 8)) - 1) * 512;
  float v[8];
  std::memcpy(v, u + data, sizeof v);  // Intel float: this test runs on little-endian hosts
  CHECK(v[0] == 1.0f);
  CHECK(v[3] == 0.0f);
  CHECK(v[4] == 0.0f);
  CHECK(v[5] == 0.0f);
  CHECK(v[6] == 0.0f);
  CHECK(v[7] == -1.0f);
  CHECK(u[512 + 3] == 84);  // Intel
  const Trial r = read_bytes(b);
  CHECK(std::isnan(r.point(1, 0).x()));
  CHECK(r.point(0, 0) == Eigen::Vector3d(1, 2, 3));
}

TEST_CASE("beyond float range: the writer refuses, and an infinite sample reads as a gap",
          "[c3d][write]") {
  // A CSV coordinate of 1e308 was written as float +inf, which read back as a valid sample that
  // no CSV reader then accepted.
  Trial t;
  t.rate = 50;
  t.add_point("A", PointKind::Marker, 2);
  t.point(0, 0) = Eigen::Vector3d(1, 2, 3);
  t.point(1, 0) = Eigen::Vector3d(4, 1e308, 6);
  CHECK_THROWS_WITH(write_c3d_bytes(t),
                    Catch::Contains("32-bit float range") && Catch::Contains("'A', frame index 1"));
  t.point(1, 0).y() = -std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(write_c3d_bytes(t), gaitkin::InvalidArgument);
  t.point(1, 0).y() = 3.0e38;  // within range: kept
  const Trial back = read_bytes(write_c3d_bytes(t));
  CHECK(std::abs(back.point(1, 0).y() - 3.0e38) < 1e32);
  t.analog.rate = 50;
  t.analog.labels = {"Fz"};
  t.analog.descriptions = {""};
  t.analog.units = {"N"};
  t.analog.samples = Eigen::MatrixXd::Constant(2, 1, std::numeric_limits<double>::infinity());
  CHECK_THROWS_WITH(write_c3d_bytes(t), Catch::Contains("analog sample ('Fz', sample index 0)"));
  // a file that holds an infinite coordinate with a valid residual: the sample is a gap
  t.analog = {};
  t.point(1, 0) = Eigen::Vector3d(4, 5, 6);
  std::string b = write_c3d_bytes(t);
  const auto* u = reinterpret_cast<const std::uint8_t*>(b.data());
  const std::size_t data = (static_cast<std::size_t>(u[16] | (u[17] << 8)) - 1) * 512;
  const float inf = std::numeric_limits<float>::infinity();
  std::memcpy(&b[data + 16 + 4], &inf, 4);  // frame 1, y (Intel float, little-endian host)
  const Trial r = read_bytes(b);
  CHECK(r.point(0, 0) == Eigen::Vector3d(1, 2, 3));
  CHECK(std::isnan(r.point(1, 0).x()));
  CHECK(std::isnan(r.point(1, 0).y()));
}

TEST_CASE("the writer splits more than 255 labels into LABELS2", "[c3d][write]") {
  Trial t;
  t.rate = 10;
  for (int i = 0; i < 300; ++i) t.add_point("M" + std::to_string(i), PointKind::Marker, 1);
  for (std::size_t i = 0; i < t.positions.size(); ++i) t.positions[i] = static_cast<double>(i);
  const Trial r = read_bytes(write_c3d_bytes(t));
  CHECK(r.labels == t.labels);
  CHECK(r.parameters.find("POINT", "LABELS")->strings.size() == 255);
  CHECK(r.parameters.find("POINT", "LABELS2")->strings.size() == 45);
  CHECK(same_positions(r, t));
}

TEST_CASE("a trial with points but no frames round-trips with no frames", "[c3d][write]") {
  Trial t;
  t.rate = 100;
  t.labels = {"A", "B"};
  t.descriptions = {"", ""};
  t.kinds = {PointKind::Marker, PointKind::Angle};
  const Trial r = read_bytes(write_c3d_bytes(t));
  CHECK(r.labels == t.labels);
  CHECK(r.kinds == t.kinds);
  CHECK(r.frame_count() == 0);
  CHECK(r.positions.empty());
}

TEST_CASE("c3d -> c3d -> c3d is bit-exact after the first pass", "[c3d][write]") {
  const char* files[] = {
      "vicon-pig/Movement_trial.c3d",       "c3d-formats/sample_01/Eb015pi.c3d",
      "c3d-formats/sample_01/Eb015vr.c3d",  "c3d-formats/sample_02/sgi_real.c3d",
      "c3d-formats/sample_03/gait-pig.c3d", "c3d-formats/sample_03/gait-pig-nz.c3d"};
  gaitkin::io::C3dWriteOptions options;
  options.command_line = "test";
  for (const char* f : files) {
    INFO(f);
    const Trial original = read_c3d(data_path(f));
    const std::string first = write_c3d_bytes(original, options);
    const Trial once = read_bytes(first);
    const std::string second = write_c3d_bytes(once, options);
    CHECK(first == second);
    const Trial twice = read_bytes(second);
    CHECK(same_positions(once, twice));
    // The first pass keeps the data at float precision and every label, event and group.
    REQUIRE(once.positions.size() == original.positions.size());
    for (std::size_t k = 0; k < original.positions.size(); ++k)
      REQUIRE(
          same(once.positions[k], static_cast<double>(static_cast<float>(original.positions[k]))));
    CHECK(once.labels == original.labels);
    CHECK(once.kinds == original.kinds);
    CHECK(once.first_frame == original.first_frame);
    CHECK(once.events.size() == original.events.size());
    CHECK(once.analog.samples.rows() == original.analog.samples.rows());
    for (Eigen::Index k = 0; k < original.analog.samples.size(); ++k)
      REQUIRE(once.analog.samples.data()[k] ==
              static_cast<double>(static_cast<float>(original.analog.samples.data()[k])));
    for (const gaitkin::ParameterGroup& g : original.parameters.groups) {
      if (g.name == "POINT" || g.name == "ANALOG" || g.name == "EVENT" || g.name == "TRIAL")
        continue;
      const gaitkin::ParameterGroup* kept = once.parameters.group(g.name);
      REQUIRE(kept != nullptr);
      REQUIRE(kept->parameters.size() == g.parameters.size());
      for (std::size_t k = 0; k < g.parameters.size(); ++k) {
        CHECK(kept->parameters[k].name == g.parameters[k].name);
        CHECK(kept->parameters[k].strings == g.parameters[k].strings);
        CHECK(kept->parameters[k].numbers == g.parameters[k].numbers);
      }
    }
    CHECK(once.parameters.find("GAITKIN", "VERSION")->strings[0] == gaitkin::version_string());
    CHECK(once.parameters.find("GAITKIN", "COMMAND_LINE")->strings[0] == "test");
  }
}

TEST_CASE("write_c3d replaces the target atomically and rejects impossible trials",
          "[c3d][write]") {
  const std::string path = std::string(GAITKIN_BINARY_DIR) + "/test_io_c3d_atomic.c3d";
  Trial bad = make_trial();
  // Analog rows that are no whole number per frame (a rate that is no whole multiple of the
  // point rate is written as it is: see the quirk files).
  REQUIRE(bad.analog.samples.rows() > 1);
  bad.analog.samples.conservativeResize(bad.analog.samples.rows() - 1, bad.analog.samples.cols());
  CHECK_THROWS_WITH(write_c3d(bad, path), Catch::Contains("a whole number of samples per frame"));
  CHECK_FALSE(std::ifstream(path).good());
  write_c3d(make_trial(), path);
  CHECK(read_c3d(path).point_count() == 5);
  std::remove(path.c_str());
  CHECK_THROWS_AS(read_c3d(path), gaitkin::IoError);
}

TEST_CASE("an analog scale of 0 reads as 0 with a warning, not silently", "[c3d][analog]") {
  // GEN_SCALE 0 made every plate force 0: "0 contacts above 20 N" and no word why.
  std::vector<std::uint8_t> b = make_abc(84, true);
  const float zero = 0.0f;
  std::memcpy(&b[find_param(b, "ANALOG", "GEN_SCALE") + 2], &zero, 4);
  const Trial t = read_bytes(b);
  CHECK(t.analog.samples.cwiseAbs().maxCoeff() == 0.0);
  REQUIRE_FALSE(t.warnings.empty());
  CHECK(t.warnings.back().find("GEN_SCALE is 0") != std::string::npos);
  std::vector<std::uint8_t> c = make_abc(84, true);
  std::memcpy(&c[find_param(c, "ANALOG", "SCALE") + 3 + 4], &zero, 4);  // channel 2 (FZ)
  const Trial u = read_bytes(c);
  CHECK(u.analog.samples.col(1).cwiseAbs().maxCoeff() == 0.0);
  CHECK(u.analog.samples.col(0).cwiseAbs().maxCoeff() > 0.0);
  REQUIRE_FALSE(u.warnings.empty());
  CHECK(u.warnings.back().find("channel 2 (FZ) is 0") != std::string::npos);
}

// ---- bad input --------------------------------------------------------------------------

TEST_CASE("truncated files throw FormatError naming the file and the offset", "[c3d][corrupt]") {
  const auto full = load("c3d-formats/sample_01/Eb015pi.c3d");
  // Parameters in blocks 2-10, data from byte 5120: 450 frames x 336 bytes, then padding.
  const std::size_t data_end = 5120 + 450 * 336;
  REQUIRE(full.size() >= data_end);
  const std::size_t cuts[] = {0,    1,    100,  511,  512,   515,         700,
                              4000, 5119, 5120, 5121, 60000, data_end - 1};
  for (std::size_t cut : cuts) {
    INFO("cut at " << cut);
    const std::vector<std::uint8_t> b(full.begin(),
                                      full.begin() + static_cast<std::ptrdiff_t>(cut));
    const std::string what = expect_format_error(b, "Eb015pi-cut.c3d");
    if (cut > 5120) CHECK(what.find("truncated") != std::string::npos);
  }
}

TEST_CASE("corrupt header and parameter section: one FormatError per failure mode",
          "[c3d][corrupt]") {
  const auto good = load("c3d-formats/sample_01/Eb015pi.c3d");
  REQUIRE_NOTHROW(read_bytes(good));
  auto patched = [&](std::size_t at, const std::vector<std::uint8_t>& bytes) {
    return with_bytes(good, at, bytes);
  };
  auto ff = [](float v) {
    std::vector<std::uint8_t> o(4);
    std::memcpy(o.data(), &v, 4);
    return o;
  };
  SECTION("not a C3D file") { expect_format_error(patched(1, {0x51}), "key.c3d"); }
  SECTION("parameter block pointer 0") { expect_format_error(patched(0, {0}), "p0.c3d"); }
  SECTION("parameter block pointer past the end") {
    expect_format_error(patched(0, {250}), "p250.c3d");
  }
  SECTION("parameter block pointer into the parameter section") {
    expect_format_error(patched(0, {3}), "p3.c3d");
  }
  SECTION("unknown processor") { expect_format_error(patched(512 + 3, {99}), "proc.c3d"); }
  // The header and the parameters both beyond the data: no source of the count fits the file.
  SECTION("frame count beyond the data in the header and POINT:FRAMES") {
    const auto b =
        with_bytes(patched(8, le16(60000)), find_param(good, "POINT", "FRAMES") + 2, le16(60000));
    const std::string what = expect_format_error(b, "frames.c3d");
    CHECK(what.find("truncated file?") != std::string::npos);
  }
  SECTION("point count beyond the data in the header and POINT:USED") {
    expect_format_error(
        with_bytes(patched(2, le16(65535)), find_param(good, "POINT", "USED") + 2, le16(-1)),
        "npts.c3d");
  }
  SECTION("data start inside the parameters in the header and POINT:DATA_START") {
    const auto b =
        with_bytes(patched(16, le16(3)), find_param(good, "POINT", "DATA_START") + 2, le16(3));
    const std::string what = expect_format_error(b, "ds.c3d");
    CHECK(what.find("inside the parameter section") != std::string::npos);
  }
  SECTION("parameter section longer than the file") {
    auto b = patched(512 + 2, {255});
    b.resize(100000);
    expect_format_error(b, "nb255.c3d");
  }
  SECTION("NaN POINT:SCALE") {
    const std::size_t at = find_param(good, "POINT", "SCALE");
    expect_format_error(patched(at + 2, ff(std::numeric_limits<float>::quiet_NaN())), "scale.c3d");
  }
  SECTION("infinite ANALOG:GEN_SCALE") {
    const std::size_t at = find_param(good, "ANALOG", "GEN_SCALE");
    expect_format_error(patched(at + 2, ff(std::numeric_limits<float>::infinity())), "gen.c3d");
  }
  SECTION("infinite ANALOG:SCALE") {
    const std::size_t at = find_param(good, "ANALOG", "SCALE");
    expect_format_error(patched(at + 3 + 4, ff(-std::numeric_limits<float>::infinity())),
                        "ascale.c3d");
  }
  SECTION("NaN POINT:RATE") {
    const std::size_t at = find_param(good, "POINT", "RATE");
    expect_format_error(patched(at + 2, ff(std::numeric_limits<float>::quiet_NaN())), "rate.c3d");
  }
  SECTION("labels longer than their storage") {
    const std::size_t at = find_param(good, "POINT", "LABELS");  // type -1, 2 dims, [4, 48]
    expect_format_error(patched(at + 2, {200}), "labels.c3d");
  }
  SECTION("labels one character longer than their record") {
    const std::size_t at = find_param(good, "POINT", "LABELS");
    expect_format_error(patched(at + 2, {5}), "labels5.c3d");
  }
  SECTION("huge parameter dimensions") {
    const std::size_t at = find_param(good, "POINT", "DESCRIPTIONS");
    expect_format_error(patched(at + 2, {255, 255}), "dims.c3d");
  }
  SECTION("more than 7 dimensions") {
    const std::size_t at = find_param(good, "POINT", "DESCRIPTIONS");
    expect_format_error(patched(at + 1, {9}), "ndims.c3d");
  }
  SECTION("unknown parameter type") {
    const std::size_t at = find_param(good, "POINT", "UNITS");
    expect_format_error(patched(at, {3}), "type.c3d");
  }
  SECTION("unknown POINT:UNITS") {
    const std::size_t at = find_param(good, "POINT", "UNITS");  // [4] "mm  "
    expect_format_error(patched(at + 3, {'f', 't'}), "units.c3d");
  }
}

TEST_CASE(
    "header and parameters that disagree are read as the established readers do, with a "
    "warning",
    "[c3d][quirks]") {
  // Each quirk is a byte edit of c3d.org's Eb015pi.c3d (Intel, integer) made from the C3D
  // specification's layout (header words, parameter records); the file must read exactly as
  // the unedited one, and a warning must name the quirk. These were refused before issue 14.
  const auto good = load("c3d-formats/sample_01/Eb015pi.c3d");
  const Trial ref = read_bytes(good);
  REQUIRE(ref.warnings.empty());
  REQUIRE(ref.analog.samples.cols() > 0);
  auto patched = [&](std::size_t at, const std::vector<std::uint8_t>& bytes) {
    return with_bytes(good, at, bytes);
  };
  auto reads_as_good = [&](const std::vector<std::uint8_t>& b, const std::string& warning,
                           int first_frame) {
    const Trial t = read_bytes(b);
    CHECK(t.labels == ref.labels);
    CHECK(t.first_frame == first_frame);
    CHECK(t.frame_count() == ref.frame_count());
    CHECK(same_positions(t, ref));
    CHECK(t.analog.samples == ref.analog.samples);
    CHECK(t.analog.rate == ref.analog.rate);
    std::string all;
    for (const std::string& w : t.warnings) all += w + "\n";
    INFO("warnings: " << all);
    CHECK(all.find(warning) != std::string::npos);
  };
  const std::uint64_t header_last = good[8] | (good[9] << 8);
  SECTION("zero parameter blocks") {
    reads_as_good(patched(512 + 2, {0}), "says 0 blocks", ref.first_frame);
  }
  SECTION("a block count smaller than the parameters written") {
    reads_as_good(patched(512 + 2, {1}), "but its records run on to byte", ref.first_frame);
  }
  SECTION("header word 9 inside the parameter section: POINT:DATA_START wins") {
    reads_as_good(patched(16, le16(5)), "header word 9 says the data start at block 5",
                  ref.first_frame);
  }
  SECTION("header word 2 disagrees with POINT:USED: the parameter wins") {
    reads_as_good(patched(2, le16(65535)), "header word 2 says 65535 points, POINT:USED says",
                  ref.first_frame);
  }
  SECTION("POINT:USED too large for the file: the header wins") {
    const std::size_t at = find_param(good, "POINT", "USED");
    reads_as_good(patched(at + 2, le16(-5)), "POINT:USED says 65531: read", ref.first_frame);
  }
  SECTION("header frame range disagrees with POINT:FRAMES: the parameter wins") {
    reads_as_good(patched(8, le16(60000)), "POINT:FRAMES says " + std::to_string(header_last),
                  ref.first_frame);
  }
  SECTION("header frame range backwards: POINT:FRAMES gives the count") {
    reads_as_good(patched(6, le16(500)), "are not a range", 500);
  }
  SECTION("header word 3 not channels x samples per frame: the parameters win") {
    reads_as_good(patched(4, le16(63)), "header word 3 says 63 analog values per frame",
                  ref.first_frame);
  }
  SECTION("ANALOG:USED too large for the file: the header wins") {
    const std::size_t at = find_param(good, "ANALOG", "USED");
    reads_as_good(patched(at + 2, le16(20000)), "ANALOG:USED says 20000 channels", ref.first_frame);
  }
  SECTION("a negative record offset: the next record is read where this one ends") {
    const std::size_t at = find_param(good, "POINT", "UNITS");
    reads_as_good(patched(at - 2, le16(-40)), "its offset word (-40)", ref.first_frame);
  }
  SECTION("a record offset past the parameter section") {
    const std::size_t at = find_param(good, "POINT", "UNITS");
    reads_as_good(patched(at - 2, le16(30000)), "its offset word (30000)", ref.first_frame);
  }
}

TEST_CASE("EVENT:USED larger than EVENT:TIMES is a FormatError", "[c3d][corrupt]") {
  HandC3d h(84);
  h.begin_parameters();
  h.group(1, "POINT");
  h.param_f(1, "RATE", {50.0f});
  h.group(3, "EVENT");
  h.param_i16(3, "USED", {-1});  // 65535 events
  h.param_f(3, "TIMES", {0.0f, 1.0f}, {2, 1});
  h.end_parameters();
  h.header(0, 0, 1, 1, -1.0f, 0, 50.0f);
  expect_format_error(h.b, "events.c3d");
}

TEST_CASE("random bytes and mutated files give a Trial or a FormatError, nothing else",
          "[c3d][corrupt]") {
#ifdef GAITKIN_SANITIZE_BUILD
  const int rounds = 300;
#else
  const int rounds = 2000;
#endif
  std::mt19937 rng(12345);
  const auto seed = load("c3d-formats/sample_02/pc_real.c3d");
  const auto small = make_abc(84, false);
  int format_errors = 0, successes = 0;
  for (int round = 0; round < rounds; ++round) {
    std::vector<std::uint8_t> b;
    const int kind = round % 3;
    if (kind == 0) {  // random bytes with a plausible start
      b.resize(std::uniform_int_distribution<std::size_t>(0, 4096)(rng));
      for (auto& x : b) x = static_cast<std::uint8_t>(rng());
      if (b.size() > 1) {
        b[0] = 2;
        b[1] = 0x50;
      }
      if (b.size() > 515) b[515] = static_cast<std::uint8_t>(84 + rng() % 3);
    } else {  // a real or hand-made file with a few bytes changed
      b = kind == 1 ? seed : small;
      const int flips = 1 + static_cast<int>(rng() % 8);
      for (int k = 0; k < flips; ++k) {
        // mostly the header and parameter section, where the structure is
        const std::size_t limit = rng() % 4 == 0 ? b.size() : std::min<std::size_t>(b.size(), 6144);
        b[rng() % limit] = static_cast<std::uint8_t>(rng());
      }
    }
    try {
      const Trial t = read_c3d_bytes(b.data(), b.size(), "random.c3d");
      CHECK(t.positions.size() == t.frame_count() * t.point_count() * 3);
      ++successes;
    } catch (const FormatError& e) {
      ++format_errors;
      if (std::string(e.what()).find("random.c3d: byte ") != 0) FAIL(e.what());
    }
  }
  CHECK(format_errors > 0);
  CHECK(successes > 0);
  CHECK(format_errors + successes == rounds);
}

// ---- tests/data/c3d-quirks: files made from the C3D specification by make_quirks.py -------

namespace {

// make_quirks.py's values: point p in frame index f, analog channel c in sample s.
Eigen::Vector3d quirk_point(std::size_t p, std::size_t f) {
  const auto pd = static_cast<double>(p), fd = static_cast<double>(f);
  return Eigen::Vector3d(100 * pd + fd + 0.5, 200 + pd - 0.25 * fd, 1000 + 10 * fd);
}
double quirk_analog(std::size_t c, std::size_t s) {
  return static_cast<double>(
      static_cast<float>(0.5 * static_cast<double>(c + 1) + 0.001 * static_cast<double>(s)));
}

std::string all_warnings(const Trial& t) {
  std::string out;
  for (const std::string& w : t.warnings) out += w + "\n";
  return out;
}

// Checks every sample of `t` against make_quirks.py's formula (NaN where `gap(p, f)`).
template <typename Gap>
void check_quirk_values(const Trial& t, std::size_t points, std::size_t frames, Gap gap) {
  REQUIRE(t.point_count() == points);
  REQUIRE(t.frame_count() == frames);
  for (std::size_t f = 0; f < frames; ++f)
    for (std::size_t p = 0; p < points; ++p) {
      INFO("point " << p << " frame " << f);
      if (gap(p, f))
        CHECK(t.point(f, p).array().isNaN().all());
      else
        CHECK(t.point(f, p) == quirk_point(p, f));  // all exact in float
    }
}

// CSV, TRC (markers) and C3D written and read back give the same samples.
void check_round_trips(const Trial& t) {
  std::stringstream csv;
  gaitkin::io::write_csv(csv, t);
  const Trial from_csv = gaitkin::io::read_csv(csv, "quirk.csv", t.rate);
  CHECK(from_csv.frame_count() == t.frame_count());
  CHECK(same_positions(from_csv, t));
  {
    std::stringstream trc;
    gaitkin::io::write_trc(trc, t);
    const Trial from_trc = gaitkin::io::read_trc(trc, "quirk.trc");
    CHECK(from_trc.frame_count() == t.frame_count());
    if (t.point_count() == from_trc.point_count()) CHECK(same_positions(from_trc, t));
  }
  const Trial from_c3d = read_bytes(write_c3d_bytes(t));
  CHECK(from_c3d.frame_count() == t.frame_count());
  CHECK(same_positions(from_c3d, t));
  CHECK(from_c3d.analog.samples == t.analog.samples);
  CHECK(from_c3d.analog.rate == t.analog.rate);
}

}  // namespace

TEST_CASE("quirk files: large positive residual words are measured samples", "[c3d][quirks]") {
  const Trial t = read_c3d(data_path("c3d-quirks/large_residual.c3d"));
  check_quirk_values(t, 2, 4, [](std::size_t p, std::size_t f) { return p == 1 && f == 2; });
  CHECK(t.warnings.empty());
  check_round_trips(t);
}

TEST_CASE("quirk files: parameter sections the header miscounts or misdirects", "[c3d][quirks]") {
  const auto none = [](std::size_t, std::size_t) { return false; };
  struct Case {
    const char* file;
    const char* warning;
  };
  for (const Case c : {Case{"params_undercounted.c3d", "but its records run on to byte"},
                       Case{"params_zero_blocks.c3d", "says 0 blocks"},
                       Case{"param_bad_offset.c3d", "its offset word (32767)"}}) {
    INFO(c.file);
    const Trial t = read_c3d(data_path(std::string("c3d-quirks/") + c.file));
    check_quirk_values(t, 2, 3, none);
    CHECK(t.source_units == "mm");
    CHECK(t.labels == std::vector<std::string>{"A", "B"});
    CHECK_THAT(all_warnings(t), Catch::Contains(c.warning));
    check_round_trips(t);
  }
}

TEST_CASE("quirk files: header words that disagree with the parameters", "[c3d][quirks]") {
  const Trial t = read_c3d(data_path("c3d-quirks/header_disagrees.c3d"));
  check_quirk_values(t, 2, 3, [](std::size_t, std::size_t) { return false; });
  REQUIRE(t.analog.samples.rows() == 6);
  REQUIRE(t.analog.samples.cols() == 2);
  for (std::size_t s = 0; s < 6; ++s)
    for (std::size_t c = 0; c < 2; ++c)
      CHECK(t.analog.samples(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(c)) ==
            quirk_analog(c, s));
  const std::string w = all_warnings(t);
  CHECK_THAT(w, Catch::Contains("header word 2 says 1 points, POINT:USED says 2"));
  CHECK_THAT(w, Catch::Contains("header word 3 says 5 analog values per frame"));
  CHECK_THAT(w, Catch::Contains("header word 9 says the data start at block 2"));
  check_round_trips(t);
}

TEST_CASE("quirk files: an analog-only file keeps its frames", "[c3d][quirks]") {
  const Trial t = read_c3d(data_path("c3d-quirks/analog_only.c3d"));
  CHECK(t.point_count() == 0);
  CHECK(t.frame_count() == 199);  // before: 0, from an empty position array
  REQUIRE(t.analog.samples.rows() == 1990);
  CHECK(t.analog.rate == 1000);
  CHECK(t.analog.samples(1989, 1) == quirk_analog(1, 1989));
  CHECK(t.warnings.empty());
  std::stringstream csv;
  gaitkin::io::write_csv(csv, t);
  std::string header;
  std::getline(csv, header);
  CHECK(header == "frame,time");
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  CHECK(rows == 199);
  check_round_trips(t);
}

TEST_CASE("quirk files: an analog rate that is no whole multiple of the point rate",
          "[c3d][quirks]") {
  const Trial t = read_c3d(data_path("c3d-quirks/analog_rate_not_multiple.c3d"));
  check_quirk_values(t, 1, 3, [](std::size_t, std::size_t) { return false; });
  CHECK(t.analog.rate == 1000);
  REQUIRE(t.analog.samples.rows() == 48);  // 16 samples per frame, header word 10
  CHECK(t.analog.samples(47, 0) == quirk_analog(0, 47));
  CHECK_THAT(all_warnings(t), Catch::Contains("is not a whole multiple of POINT:RATE"));
  // Written back (before: "expected a whole number, got 16.6667"): same samples, same rate,
  // the vendor's group kept.
  const Trial back = read_bytes(write_c3d_bytes(t));
  CHECK(back.analog.samples == t.analog.samples);
  CHECK(back.analog.rate == 1000);
  const gaitkin::Parameter* note = back.parameters.find("VENDOR", "NOTE");
  REQUIRE(note);
  CHECK(note->strings == std::vector<std::string>{"kept"});
  check_round_trips(t);
}

TEST_CASE("quirk files: a marker at exactly (0, 0, 0) is a gap, counted, and a model output is not",
          "[c3d][quirks]") {
  const Trial t = read_c3d(data_path("c3d-quirks/zero_samples.c3d"));
  REQUIRE(t.kinds[1] == PointKind::Angle);
  CHECK(t.point(1, 0).array().isNaN().all());
  CHECK(t.point(0, 1) == Eigen::Vector3d::Zero());  // the angle keeps its zeros
  CHECK(t.point(0, 0) == quirk_point(0, 0));
  CHECK(t.point(2, 1) == quirk_point(1, 2));
  CHECK_THAT(all_warnings(t),
             Catch::Contains("1 marker samples at exactly (0, 0, 0)") && Catch::Contains("A 1"));
  check_round_trips(t);  // the gap is written as a gap, the angle's zeros as zeros
  // The other readers' reading, on request: zeros are positions, nothing counted.
  gaitkin::io::C3dReadOptions as_positions;
  as_positions.zero_markers_are_gaps = false;
  const Trial z = read_c3d(data_path("c3d-quirks/zero_samples.c3d"), as_positions);
  CHECK(z.point(1, 0) == Eigen::Vector3d::Zero());
  CHECK(z.warnings.empty());
  // gait-pig-nz.c3d's unlabelled *5 and *10, (0, 0, 0) in every frame: gaps by default (the
  // one change to a file of tests/data), positions as before with the option.
  const Trial nz = read_c3d(data_path("c3d-formats/sample_03/gait-pig-nz.c3d"));
  const Trial nz_zero = read_c3d(data_path("c3d-formats/sample_03/gait-pig-nz.c3d"), as_positions);
  const std::size_t star5 = nz.index_of("*5");
  CHECK(nz.point(0, star5).array().isNaN().all());
  CHECK(nz_zero.point(0, star5) == Eigen::Vector3d::Zero());
  for (std::size_t p = 0; p < nz.point_count(); ++p)
    if (nz.labels[p] != "*5" && nz.labels[p] != "*10")
      for (std::size_t f = 0; f < nz.frame_count(); ++f) {
        const Eigen::Vector3d a = nz.point(f, p), b = nz_zero.point(f, p);
        CHECK(((a.array().isNaN().all() && b.array().isNaN().all()) || a == b));
      }
}
