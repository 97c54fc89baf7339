// Tests of subject measurements (include/gaitkin/subject.hpp) and their files: Vicon .vsk
// (io/vsk.hpp) and subject JSON (io/subject_json.hpp).
//
// Expected values are read by hand off tests/data/vicon-pig/Test.vsk (the XML) and off the
// PROCESSING group of Movement_trial.c3d (inspected with a separate script), or come from
// hand-written snippets and write-read round trips.
#include <catch2/catch.hpp>

#include <cstdint>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "gaitkin/io/c3d_reader.hpp"
#include "gaitkin/io/subject_json.hpp"
#include "gaitkin/io/vsk.hpp"
#include "gaitkin/parameters.hpp"
#include "gaitkin/subject.hpp"
#include "support/corrupt.hpp"

using Catch::Matchers::Contains;
using gaitkin::FormatError;
using gaitkin::SubjectMeasurements;

namespace {

std::string write_temp(const std::string& name, const std::string& content) {
  const std::string path = std::string(GAITKIN_BINARY_DIR) + "/subject_" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  return path;
}

template <typename F>
void require_format_error(F&& f, const std::string& file, std::uint64_t line) {
  try {
    f();
  } catch (const FormatError& e) {
    CHECK(e.file() == file);
    CHECK(e.offset() == line);
    CHECK_THAT(e.what(), Contains(file));
    return;
  }
  FAIL("expected a FormatError for " << file << " line " << line);
}

gaitkin::Parameter scalar(const std::string& name, double value) {
  gaitkin::Parameter p;
  p.name = name;
  p.type = gaitkin::ParameterType::Float;
  p.dimensions = {1};
  p.numbers = {value};
  return p;
}

}  // namespace

TEST_CASE("SubjectMeasurements: names, absence and the marker diameter", "[subject]") {
  SubjectMeasurements m;
  CHECK(m.empty());
  CHECK(m.marker_diameter() == 14.0);  // Plug-in-Gait's default
  CHECK_FALSE(m.marker_diameter_given());
  m.set("LeftKneeWidth", 105.0);
  CHECK(m.get("LeftKneeWidth") == 105.0);
  CHECK(m.get("leftkneewidth") == 105.0);  // case-insensitive
  CHECK_FALSE(m.get("RightKneeWidth").has_value());
  CHECK(m.require("LeftKneeWidth") == 105.0);
  CHECK_THROWS_WITH(m.require("RightKneeWidth"), Contains("'RightKneeWidth' is missing"));
  CHECK_THROWS_AS(m.require("RightKneeWidth"), gaitkin::InvalidArgument);
  CHECK_THROWS_AS(m.set("Height", std::numeric_limits<double>::quiet_NaN()),
                  gaitkin::InvalidArgument);
  CHECK_THROWS_AS(m.set("", 1.0), gaitkin::InvalidArgument);
  m.set(gaitkin::measurement::kMarkerDiameter, 25.0);
  CHECK(m.marker_diameter() == 25.0);
  CHECK(m.marker_diameter_given());
  m.erase("MarkerDiameter");
  CHECK_FALSE(m.marker_diameter_given());
}

TEST_CASE("VSK: Test.vsk, values read off the XML by hand", "[subject][vsk]") {
  const SubjectMeasurements m =
      gaitkin::io::read_vsk(std::string(GAITKIN_TEST_DATA_DIR) + "/vicon-pig/Test.vsk");
  // 34 StaticParameter and 103 Parameter entries, 4 of them without a VALUE.
  CHECK(m.size() == 133);
  CHECK(m.require("Bodymass") == 85);
  CHECK(m.require("Height") == 1679);
  CHECK(m.require("InterAsisDistance") == 306);
  CHECK(m.require("LeftLegLength") == 877);
  CHECK(m.require("RightLegLength") == 866);
  CHECK(m.require("LeftAsisTrocanterDistance") == 64.397598266601563);
  CHECK(m.require("RightAsisTrocanterDistance") == 62.980800628662109);
  CHECK(m.require("LeftKneeWidth") == 144);
  CHECK(m.require("RightKneeWidth") == 139);
  CHECK(m.require("LeftAnkleWidth") == 85);
  CHECK(m.require("RightAnkleWidth") == 89);
  CHECK(m.require("LeftThighRotation") == 0);
  CHECK(m.require("LeftStaticPlantFlex") == 0.25269871950149536);  // radians
  CHECK(m.require("RightStaticPlantFlex") == 0.23960816860198975);
  CHECK(m.require("LeftStaticRotOff") == -0.056018531322479248);
  CHECK(m.require("RightStaticRotOff") == -0.05020267516374588);
  CHECK(m.require("HipWidth") == 123.81272125244141);  // a <Parameter>, not a StaticParameter
  CHECK(m.require("RSHN_R_Tibia_Z") == -16.961273193359375);
  // Entries without a VALUE are absent, not zero.
  CHECK_FALSE(m.has("LeftTibialTorsion"));
  CHECK_FALSE(m.has("RightTibialTorsion"));
  CHECK_FALSE(m.has("LeftSoleDelta"));
  CHECK_FALSE(m.has("RightSoleDelta"));
  CHECK_THROWS_WITH(m.require("LeftTibialTorsion"), Contains("LeftTibialTorsion"));
  // No MarkerDiameter in this file (the <Marker RADIUS> are display sizes).
  CHECK_FALSE(m.marker_diameter_given());
  CHECK(m.marker_diameter() == 14.0);
}

TEST_CASE("VSK: hand-written files", "[subject][vsk]") {
  const auto p = write_temp("hand.vsk",
                            "<?xml version=\"1.0\"?>\n"
                            "<KinematicModel MODEL=\"x\">\n"
                            "  <Parameters>\n"
                            "    <StaticParameter NAME=\"MarkerDiameter\" VALUE=\"25\"/>\n"
                            "    <StaticParameter NAME=\"LeftLegLength\" VALUE=\" 9.5e2 \"/>\n"
                            "    <StaticParameter NAME=\"LeftKneeWidth\" VALUE=\"\"/>\n"
                            "    <Parameter NAME=\"HipWidth\" VALUE=\"-1.25\" PRIOR=\"3\"/>\n"
                            "    <Other NAME=\"Ignored\" VALUE=\"7\"/>\n"
                            "  </Parameters>\n"
                            "</KinematicModel>\n");
  const SubjectMeasurements m = gaitkin::io::read_vsk(p);
  CHECK(m.size() == 3);
  CHECK(m.marker_diameter_given());
  CHECK(m.marker_diameter() == 25);
  CHECK(m.require("LeftLegLength") == 950);
  CHECK_FALSE(m.has("LeftKneeWidth"));  // an empty VALUE is no value
  CHECK(m.require("HipWidth") == -1.25);
}

TEST_CASE("VSK: malformed files name the file and line", "[subject][vsk][errors]") {
  using gaitkin::io::read_vsk;
  const auto check = [](const std::string& name, const std::string& content, std::uint64_t line) {
    const auto p = write_temp(name, content);
    require_format_error([&] { read_vsk(p); }, p, line);
  };
  check("empty.vsk", "", 1);
  check("broken.vsk",
        "<KinematicModel>\n<Parameters>\n<StaticParameter NAME=\"A\" VALUE=\"1\">\n"
        "</Parameters>\n</KinematicModel>\n",
        4);
  check("root.vsk", "<?xml version=\"1.0\"?>\n<Model/>\n", 2);
  check("noname.vsk",
        "<KinematicModel>\n<Parameters>\n<StaticParameter VALUE=\"1\"/>\n"
        "</Parameters></KinematicModel>\n",
        3);
  check("text.vsk",
        "<KinematicModel>\n<Parameters>\n\n<Parameter NAME=\"A\" VALUE=\"1mm\"/>\n"
        "</Parameters></KinematicModel>\n",
        4);
  check("twice.vsk",
        "<KinematicModel><Parameters>\n<Parameter NAME=\"A\" VALUE=\"1\"/>\n"
        "<StaticParameter NAME=\"A\" VALUE=\"2\"/>\n</Parameters></KinematicModel>\n",
        3);
  CHECK_THROWS_AS(read_vsk(std::string(GAITKIN_BINARY_DIR) + "/no/such.vsk"), gaitkin::IoError);
}

TEST_CASE("subject JSON: a hand-written file", "[subject][json]") {
  const auto p = write_temp("hand.json",
                            "{\n"
                            "  \"Bodymass\": 85,\n"
                            "  \"LeftLegLength\": 877.5,\n"
                            "  \"LeftStaticPlantFlex\": 0.25269871950149536,\n"
                            "  \"LeftTibialTorsion\": null,\n"
                            "  \"MarkerDiameter\": 16\n"
                            "}\n");
  const SubjectMeasurements m = gaitkin::io::read_subject_json(p);
  CHECK(m.size() == 4);
  CHECK(m.require("Bodymass") == 85);
  CHECK(m.require("LeftLegLength") == 877.5);
  CHECK(m.require("LeftStaticPlantFlex") == 0.25269871950149536);
  CHECK_FALSE(m.has("LeftTibialTorsion"));  // null: absent
  CHECK(m.marker_diameter_given());
  CHECK(m.marker_diameter() == 16);
}

TEST_CASE("subject JSON: write then read is exact, the marker diameter flag kept",
          "[subject][json]") {
  SubjectMeasurements m =
      gaitkin::io::read_vsk(std::string(GAITKIN_TEST_DATA_DIR) + "/vicon-pig/Test.vsk");
  const std::string p = std::string(GAITKIN_BINARY_DIR) + "/subject_roundtrip.json";
  gaitkin::io::write_subject_json(p, m);
  SubjectMeasurements back = gaitkin::io::read_subject_json(p);
  CHECK(back.all() == m.all());
  CHECK_FALSE(back.marker_diameter_given());

  m.set("MarkerDiameter", 14.0);
  std::ostringstream out;
  gaitkin::io::write_subject_json(out, m);
  CHECK_THAT(out.str(), Contains("\"MarkerDiameter\": 14.0"));
  CHECK_THAT(out.str(), Contains("\"LeftAsisTrocanterDistance\": 64.39759826660156"));
  gaitkin::io::write_subject_json(p, m);
  back = gaitkin::io::read_subject_json(p);
  CHECK(back.marker_diameter_given());
  CHECK(back.all() == m.all());
}

TEST_CASE("subject JSON: malformed files name the file and line", "[subject][json][errors]") {
  using gaitkin::io::read_subject_json;
  const auto check = [](const std::string& name, const std::string& content, std::uint64_t line) {
    const auto p = write_temp(name, content);
    require_format_error([&] { read_subject_json(p); }, p, line);
  };
  check("empty.json", "", 1);
  check("broken.json", "{\n  \"Bodymass\": 85,\n  \"Height\" 1679\n}\n", 3);
  check("array.json", "[1, 2]\n", 1);
  check("string.json", "{\n  \"Bodymass\": 85,\n  \"Height\": \"tall\"\n}\n", 3);
  check("twice.json", "{\n  \"Height\": 1,\n  \"Height\": 2\n}\n", 3);
  check("case.json", "{\n  \"Height\": 1,\n  \"HEIGHT\": 2\n}\n", 2);
}

TEST_CASE("subject from a C3D PROCESSING group: Vicon's short names mapped to .vsk names",
          "[subject][c3d]") {
  gaitkin::ParameterSet set;
  CHECK(gaitkin::subject_from_parameters(set).empty());  // no PROCESSING group

  gaitkin::ParameterGroup g;
  g.name = "PROCESSING";
  // Values as Movement_trial.c3d stores them (float32).
  g.parameters.push_back(scalar("Bodymass", 85.0));
  g.parameters.push_back(scalar("InterAsisDistance", 306.0));
  g.parameters.push_back(scalar("LLegLength", 877.0));
  g.parameters.push_back(scalar("RLegLength", 866.0));
  g.parameters.push_back(scalar("LAsisTrocanterDistance", 64.39759826660156));
  g.parameters.push_back(scalar("RKneeWidth", 139.0));
  g.parameters.push_back(scalar("LAnkleWidth", 85.0));
  g.parameters.push_back(scalar("LTibialTorsion", 0.0));
  g.parameters.push_back(scalar("LStaticPlantFlex", 0.25269871950149536));
  g.parameters.push_back(scalar("RStaticRotOff", -0.05020267516374588));
  g.parameters.push_back(scalar("LThighRotation", 0.0));
  g.parameters.push_back(scalar("LIHAND_Length", 82.25321960449219));  // not side-prefixed
  g.parameters.push_back(scalar("RANKLEWIDTH", 89.0));                 // as an upper-casing writer
  gaitkin::Parameter text;
  text.name = "LSubjectName";
  text.type = gaitkin::ParameterType::Char;
  text.strings = {"Test"};
  g.parameters.push_back(text);
  gaitkin::Parameter array = scalar("LKneeWidth", 1.0);
  array.dimensions = {2};
  array.numbers = {1.0, 2.0};
  g.parameters.push_back(array);
  set.groups.push_back(g);

  const SubjectMeasurements m = gaitkin::subject_from_parameters(set);
  CHECK(m.require("Bodymass") == 85);
  CHECK(m.require("InterAsisDistance") == 306);
  CHECK(m.require("LeftLegLength") == 877);
  CHECK(m.require("RightLegLength") == 866);
  CHECK(m.require("LeftAsisTrocanterDistance") == 64.39759826660156);
  CHECK(m.require("RightKneeWidth") == 139);
  CHECK(m.require("LeftAnkleWidth") == 85);
  CHECK(m.require("RightAnkleWidth") == 89);
  CHECK(m.require("LeftTibialTorsion") == 0);  // the C3D stores 0 where the .vsk had no value
  CHECK(m.require("LeftStaticPlantFlex") == 0.25269871950149536);
  CHECK(m.require("RightStaticRotOff") == -0.05020267516374588);
  CHECK(m.require("LeftThighRotation") == 0);
  CHECK(m.require("LIHAND_Length") == 82.25321960449219);
  CHECK_FALSE(m.has("LLegLength"));
  CHECK_FALSE(m.has("LSubjectName"));   // text: skipped
  CHECK_FALSE(m.has("LeftKneeWidth"));  // an array: skipped
  CHECK(m.size() == 13);
  CHECK_FALSE(m.marker_diameter_given());

  // Both spellings: the .vsk one wins.
  set.groups[0].parameters.push_back(scalar("LeftLegLength", 880.0));
  CHECK(gaitkin::subject_from_parameters(set).require("LeftLegLength") == 880);
  CHECK(gaitkin::vsk_name_of_processing("LStaticRotOff") == "LeftStaticRotOff");
  CHECK(gaitkin::vsk_name_of_processing("RHandWidth") == "RightHandWidth");
  CHECK(gaitkin::vsk_name_of_processing("LKNE_L_Femur_X") == "LKNE_L_Femur_X");
  CHECK(gaitkin::vsk_name_of_processing("Height") == "Height");
}

TEST_CASE("subject readers: corrupted files parse or throw a gaitkin::Error", "[subject][errors]") {
  const std::string vsk =
      "<?xml version=\"1.0\"?>\n<KinematicModel>\n <Parameters>\n"
      "  <StaticParameter NAME=\"LeftLegLength\" VALUE=\"877\"/>\n"
      "  <Parameter NAME=\"HipWidth\" VALUE=\"123.8\"/>\n </Parameters>\n</KinematicModel>\n";
  const std::string json =
      "{\n  \"Bodymass\": 85,\n  \"LeftLegLength\": 877.5,\n  \"X\": null\n}\n";
  const std::string alphabet = "<>/=\"' {}[]:,0123456789.e-+naAZ\n";
  std::mt19937 rng(7);
  int parsed = 0, rejected = 0;
  for (int iteration = 0; iteration < 2000; ++iteration) {
    const std::string text =
        gaitkin::test::corrupt(iteration % 2 ? vsk : json, rng, alphabet, 3, 6, false);
    try {
      if (iteration % 2)
        gaitkin::io::detail::parse_vsk(text, "fuzz.vsk");
      else
        gaitkin::io::detail::parse_subject_json(text, "fuzz.json");
      ++parsed;
    } catch (const gaitkin::Error&) {
      ++rejected;
    } catch (const std::exception& e) {
      FAIL("not a gaitkin::Error: " << e.what() << "\ninput:\n" << text);
    }
  }
  CHECK(parsed > 0);
  CHECK(rejected > 0);
}

TEST_CASE("PROCESSING of Movement_trial.c3d holds Test.vsk under the short names",
          "[subject][c3d][vsk]") {
  const std::string dir = std::string(GAITKIN_TEST_DATA_DIR) + "/vicon-pig/";
  const SubjectMeasurements vsk = gaitkin::io::read_vsk(dir + "Test.vsk");
  const SubjectMeasurements c3d = gaitkin::subject_from_parameters(
      gaitkin::io::read_c3d(dir + "Movement_trial.c3d").parameters);
  // Every .vsk entry but HeadOffset (which Nexus does not put in PROCESSING), the four without
  // a value included (stored as 0 in the C3D).
  CHECK(c3d.size() == 137 - 1);
  CHECK_FALSE(c3d.has("HeadOffset"));
  for (const auto& [name, value] : vsk.all()) {
    INFO(name);
    if (name == "HeadOffset") continue;
    REQUIRE(c3d.has(name));
    CHECK(static_cast<float>(c3d.require(name)) == static_cast<float>(value));  // float32 in C3D
  }
  for (const char* absent :
       {"LeftTibialTorsion", "RightTibialTorsion", "LeftSoleDelta", "RightSoleDelta"}) {
    CHECK_FALSE(vsk.has(absent));
    CHECK(c3d.get(absent) == 0.0);
  }
}
