/// @file subject.hpp
/// A subject's anthropometric measurements, under the names a Vicon .vsk gives them
/// (LeftLegLength, InterAsisDistance, RightKneeWidth, LeftStaticPlantFlex, Bodymass, ...), in
/// the units Vicon stores them: lengths in mm, Bodymass in kg, the static offsets
/// (Left/RightStaticPlantFlex, Left/RightStaticRotOff) in radians, the other angles
/// (TibialTorsion, ThighRotation, ...) as the .vsk holds them. Every measurement a file holds
/// is kept, those gaitkin does not use too.
///
/// subject_from_parameters() reads them from a C3D's PROCESSING group (Vicon writes them
/// there with short names: LLegLength, RKneeWidth, ...). Files: io/vsk.hpp, io/subject_json.hpp.
#pragma once

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "gaitkin/detail/ascii.hpp"
#include "gaitkin/error.hpp"
#include "gaitkin/parameters.hpp"

namespace gaitkin {

/// Plug-in-Gait's marker diameter (mm) when the subject's measurements do not give one.
inline constexpr double kDefaultMarkerDiameter = 14.0;

/// The measurement names gaitkin's models use, spelled as in a Vicon .vsk.
namespace measurement {
inline constexpr const char* kBodymass = "Bodymass";                                      ///< kg
inline constexpr const char* kHeight = "Height";                                          ///< mm
inline constexpr const char* kMarkerDiameter = "MarkerDiameter";                          ///< mm
inline constexpr const char* kInterAsisDistance = "InterAsisDistance";                    ///< mm
inline constexpr const char* kLeftLegLength = "LeftLegLength";                            ///< mm
inline constexpr const char* kRightLegLength = "RightLegLength";                          ///< mm
inline constexpr const char* kLeftAsisTrocanterDistance = "LeftAsisTrocanterDistance";    ///< mm
inline constexpr const char* kRightAsisTrocanterDistance = "RightAsisTrocanterDistance";  ///< mm
inline constexpr const char* kLeftKneeWidth = "LeftKneeWidth";                            ///< mm
inline constexpr const char* kRightKneeWidth = "RightKneeWidth";                          ///< mm
inline constexpr const char* kLeftAnkleWidth = "LeftAnkleWidth";                          ///< mm
inline constexpr const char* kRightAnkleWidth = "RightAnkleWidth";                        ///< mm
inline constexpr const char* kLeftTibialTorsion = "LeftTibialTorsion";    ///< as the .vsk holds it
inline constexpr const char* kRightTibialTorsion = "RightTibialTorsion";  ///< as the .vsk holds it
inline constexpr const char* kLeftThighRotation = "LeftThighRotation";
inline constexpr const char* kRightThighRotation = "RightThighRotation";
inline constexpr const char* kLeftShankRotation = "LeftShankRotation";
inline constexpr const char* kRightShankRotation = "RightShankRotation";
inline constexpr const char* kLeftStaticPlantFlex = "LeftStaticPlantFlex";    ///< radians
inline constexpr const char* kRightStaticPlantFlex = "RightStaticPlantFlex";  ///< radians
inline constexpr const char* kLeftStaticRotOff = "LeftStaticRotOff";          ///< radians
inline constexpr const char* kRightStaticRotOff = "RightStaticRotOff";        ///< radians
inline constexpr const char* kLeftShoulderOffset = "LeftShoulderOffset";      ///< mm
inline constexpr const char* kRightShoulderOffset = "RightShoulderOffset";    ///< mm
inline constexpr const char* kLeftElbowWidth = "LeftElbowWidth";              ///< mm
inline constexpr const char* kRightElbowWidth = "RightElbowWidth";            ///< mm
inline constexpr const char* kLeftWristWidth = "LeftWristWidth";              ///< mm
inline constexpr const char* kRightWristWidth = "RightWristWidth";            ///< mm
inline constexpr const char* kLeftHandThickness = "LeftHandThickness";        ///< mm
inline constexpr const char* kRightHandThickness = "RightHandThickness";      ///< mm
inline constexpr const char* kHeadOffset = "HeadOffset";                      ///< radians
}  // namespace measurement

/// Measurements by name (case-insensitive, spelled as in a .vsk); a measurement a file does
/// not give is absent, never zero.
class SubjectMeasurements {
 public:
  using Map = std::map<std::string, double, detail::CaseInsensitiveLess>;

  /// Sets (or replaces) measurement `name`; throws InvalidArgument for an empty name or a
  /// value that is not finite.
  void set(const std::string& name, double value) {
    if (name.empty()) throw InvalidArgument("subject measurement: expected a name, got ''");
    if (!std::isfinite(value))
      detail::throw_expected("subject measurement '" + name + "'", "a finite number", value);
    values_[name] = value;
  }
  /// Removes measurement `name` if present.
  void erase(const std::string& name) { values_.erase(name); }
  /// True when measurement `name` is present.
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  /// Measurement `name`, or nullopt when absent.
  std::optional<double> get(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
  }
  /// Measurement `name`; throws InvalidArgument naming it when it is absent.
  double require(const std::string& name) const {
    if (auto v = get(name)) return *v;
    throw InvalidArgument("subject measurement '" + name +
                          "' is missing (give it in the .vsk, the subject JSON or the C3D's "
                          "PROCESSING group)");
  }
  /// The marker diameter in mm: MarkerDiameter if given, else Plug-in-Gait's 14 mm.
  double marker_diameter() const {
    return get(measurement::kMarkerDiameter).value_or(kDefaultMarkerDiameter);
  }
  /// True when MarkerDiameter was given (marker_diameter() is not the default).
  bool marker_diameter_given() const { return has(measurement::kMarkerDiameter); }
  /// Every measurement, ordered by name.
  const Map& all() const noexcept { return values_; }
  /// Number of measurements.
  std::size_t size() const noexcept { return values_.size(); }
  /// True when there is none.
  bool empty() const noexcept { return values_.empty(); }

 private:
  Map values_;
};

namespace detail {
/// The C3D PROCESSING names that differ from the .vsk names: "L" + suffix -> "Left" + suffix
/// and "R" + suffix -> "Right" + suffix for these suffixes. Every other name is the same in
/// both (Bodymass, Height, InterAsisDistance, HipWidth, LIHAND_Length, MarkerDiameter, ...).
inline constexpr const char* kProcessingSidedSuffixes[] = {
    "LegLength",  "AsisTrocanterDistance", "KneeWidth",     "AnkleWidth",      "TibialTorsion",
    "SoleDelta",  "ThighRotation",         "ShankRotation", "StaticPlantFlex", "StaticRotOff",
    "AnkleAbAdd", "ShoulderOffset",        "ElbowWidth",    "WristWidth",      "HandThickness",
    "HandWidth",
};
}  // namespace detail

/// The .vsk name of a C3D PROCESSING parameter ("LLegLength" -> "LeftLegLength",
/// "RStaticRotOff" -> "RightStaticRotOff"); names outside the table are returned unchanged.
inline std::string vsk_name_of_processing(const std::string& name) {
  if (name.size() > 1 && (name[0] == 'L' || name[0] == 'R')) {
    const std::string suffix = name.substr(1);
    for (const char* s : detail::kProcessingSidedSuffixes)
      if (detail::iequals(suffix, s)) return (name[0] == 'L' ? "Left" : "Right") + std::string(s);
  }
  return name;
}

/// Measurements from a C3D's PROCESSING group, renamed to the .vsk names
/// (vsk_name_of_processing()). Only numeric scalar parameters are taken (a Char parameter,
/// an array or a non-finite value is skipped); values are kept as stored. When both spellings
/// are present (LLegLength and LeftLegLength), the .vsk spelling wins. No PROCESSING group
/// gives an empty set. Note that Vicon writes 0 into PROCESSING for a .vsk entry without a
/// value, so such a measurement is present (0) here although read_vsk() leaves it absent.
inline SubjectMeasurements subject_from_parameters(const ParameterSet& parameters) {
  SubjectMeasurements m;
  const ParameterGroup* group = parameters.group("PROCESSING");
  if (!group) return m;
  for (int pass = 0; pass < 2; ++pass) {  // renamed names first, so .vsk spellings win
    for (const Parameter& p : group->parameters) {
      if (p.type == ParameterType::Char || p.numbers.size() != 1 || p.element_count() != 1)
        continue;
      if (!std::isfinite(p.numbers[0])) continue;
      const std::string name = vsk_name_of_processing(p.name);
      const bool renamed = name != p.name;
      if ((pass == 0) == renamed) m.set(name, p.numbers[0]);
    }
  }
  return m;
}

}  // namespace gaitkin
