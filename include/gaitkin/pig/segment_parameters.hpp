/// @file pig/segment_parameters.hpp
/// Plug-in-Gait's body-segment parameters: each segment's mass as a fraction of body mass, the
/// position of its centre of mass along the segment (a fraction of its length from the
/// proximal end) and its radius of gyration (a fraction of its length), after Dempster (1955)
/// as Plug-in-Gait uses them. One table for the inverse dynamics (pig/kinetics.hpp) and the
/// whole-body centre of mass (pig/segments.hpp); the fifteen segments' mass fractions sum to 1.
///
/// The values, and that the radii are Dempster's about the proximal joint but used about the
/// centre of mass, were fitted to Vicon Nexus 2.6's own kinetics of Movement_trial (fits agree
/// to 5 digits; docs/analysis/kinetics/inverse_dynamics_method.md); pyCGM2's table
/// (pyCGM2/Model/bodySegmentParameters.py) has the same numbers.
#pragma once

namespace gaitkin {

/// One segment's parameters. The inertia tensor in the segment's frame is
/// diag(m (k L)^2, m (k L)^2, 0): the same about the two transverse axes, none about the long
/// (proximal, Z) axis, as Plug-in-Gait computes it.
struct PigSegmentParameters {
  double mass_fraction;      ///< segment mass / body mass
  double com_fraction;       ///< centre of mass from the proximal end / segment length
  double gyration_fraction;  ///< radius of gyration / segment length
};

/// The foot: proximal end the ankle joint centre, length the foot length (along the corrected
/// foot's long axis, toward the toe).
inline constexpr PigSegmentParameters kPigFootParameters{0.0145, 0.5, 0.690};
/// The shank (tibia): knee joint centre to ankle joint centre.
inline constexpr PigSegmentParameters kPigShankParameters{0.0465, 0.433, 0.528};
/// The thigh (femur): hip joint centre to knee joint centre.
inline constexpr PigSegmentParameters kPigThighParameters{0.100, 0.433, 0.540};

/// The pelvis: proximal end L5 (the hip-centre midpoint + 0.925 inter-HJC distance along the
/// pelvis Z), distal end the hip-centre midpoint, length 0.925 inter-HJC distance; its centre
/// of mass 0.895 of the length above the hip-centre midpoint (Vicon's table gives 0.895 from
/// the distal end: pyCGM2 quotes Vicon's pelvis code with the 0.925; reproduced in
/// docs/analysis/segments_com/method.md Q2). Its inertia is isotropic, m (k L)^2 about all
/// three axes.
inline constexpr PigSegmentParameters kPigPelvisParameters{0.142, 1.0 - 0.895, 0.31};
/// The humerus: shoulder joint centre to elbow joint centre (0.564 from the distal end).
inline constexpr PigSegmentParameters kPigHumerusParameters{0.028, 1.0 - 0.564, 0.542};
/// The radius (forearm): elbow joint centre to wrist joint centre (0.57 from the distal end).
inline constexpr PigSegmentParameters kPigRadiusParameters{0.016, 1.0 - 0.57, 0.526};
/// The hand: wrist joint centre to the hand segment's far end (the HN origin, twice the wrist
/// to hand-centre distance); its centre of mass at 0.3795 = 0.75 x 0.506 (Dempster's wrist to
/// knuckle-II centre of mass, knuckle II at 0.75 of the length; pyCGM2's
/// "Knuckle_II_Proportion"), 0.6205 from the distal end as Vicon's table gives it.
inline constexpr PigSegmentParameters kPigHandParameters{0.006, 1.0 - 0.6205, 0.440};
/// The thorax: C7 to L5, both as trial means in the thorax frame (pig/segments.hpp); centre of
/// mass 0.63 of the way from C7.
inline constexpr PigSegmentParameters kPigThoraxParameters{0.355, 0.63, 0.31};
/// The head: centre of mass 0.52 head sizes in front of the head segment's origin, along its
/// X (fitted to Vicon: 80.667 mm = 0.52 x 155.128; pyCGM2's head has the same 0.52).
inline constexpr PigSegmentParameters kPigHeadParameters{0.081, 0.52, 1.116};

/// Standard gravity as Plug-in-Gait and pyCGM2 use it (m/s^2): 9.81 reproduces Vicon's
/// NormalisedGRF (9.80665 leaves 0.047 %BW; docs/kinetics.md).
inline constexpr double kPigGravity = 9.81;

}  // namespace gaitkin
