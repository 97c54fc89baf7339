/// @file side.hpp
/// The body side, shared by Plug-in-Gait, events, cycles and the Kinect skeleton.
#pragma once

namespace gaitkin {

/// Body side. Plug-in-Gait's side sign s is +1 for Left and -1 for Right.
enum class Side : int { Left = 0, Right = 1 };

/// +1 for Side::Left, -1 for Side::Right (the sign s of the Plug-in-Gait formulas).
constexpr double side_sign(Side side) noexcept { return side == Side::Left ? 1.0 : -1.0; }

/// "Left" / "Right", as Vicon writes the event context.
inline const char* side_name(Side s) { return s == Side::Left ? "Left" : "Right"; }

/// The other side.
constexpr Side opposite(Side s) noexcept { return s == Side::Left ? Side::Right : Side::Left; }

}  // namespace gaitkin
