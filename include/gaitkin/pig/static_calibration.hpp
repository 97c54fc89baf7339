/// @file pig/static_calibration.hpp
/// Plug-in-Gait's static calibration (docs/plugin_gait_method.md section 7): StaticPlantFlex
/// and StaticRotOff of each foot from a static trial.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "gaitkin/error.hpp"
#include "gaitkin/pig/lower_body.hpp"
#include "gaitkin/pig/trial_runner.hpp"
#include "gaitkin/side.hpp"
#include "gaitkin/subject.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin {

/// Whether `static_trial` has both heel markers (LHEE and RHEE, after `prefix`), which the
/// static calibration's HEE-TOE foot axis needs. A static trial without them (a Kinect's
/// twelve front landmarks) can still calibrate the global optimisation's foot without heels
/// (gom::PigGomOptions::heel false), the feet keeping the subject's static offsets.
inline bool pig_static_has_heels(const Trial& static_trial, const std::string& prefix = {}) {
  return static_trial.find(prefix + "LHEE") && static_trial.find(prefix + "RHEE");
}

/// StaticPlantFlex and StaticRotOff (radians) from a static trial (section 7).
struct PigStaticCalibration {
  std::array<double, 2> static_plant_flex{};  ///< Left, Right (rad)
  std::array<double, 2> static_rot_off{};     ///< Left, Right (rad)
  std::array<std::size_t, 2> frames_used{};   ///< frames where that side's markers were valid
  /// Standard deviation of the per-frame values behind each mean (rad): how steady the feet
  /// were; a few hundredths of a degree for a subject standing still.
  std::array<double, 2> static_plant_flex_sd{};
  std::array<double, 2> static_rot_off_sd{};
  /// How far the pelvis (ASIS midpoint) moved: its largest distance from its mean position
  /// over the trial's frames (mm). Sway of a subject standing still is a few mm.
  double pelvis_travel_mm = 0.0;

  /// `m` with Left/RightStaticPlantFlex and Left/RightStaticRotOff replaced by these values.
  SubjectMeasurements applied_to(SubjectMeasurements m) const {
    namespace n = measurement;
    m.set(n::kLeftStaticPlantFlex, static_plant_flex[0]);
    m.set(n::kRightStaticPlantFlex, static_plant_flex[1]);
    m.set(n::kLeftStaticRotOff, static_rot_off[0]);
    m.set(n::kRightStaticRotOff, static_rot_off[1]);
    return m;
  }
};

/// Static calibration (section 7): on every frame of `static_trial` where a side's segments are
/// valid, q = R_uncorrected^T Z_static (the HEE-TOE foot axis in uncorrected-foot coordinates),
/// pf = atan(-q_x / q_z), rot = atan(q_y / sqrt(q_x^2 + q_z^2)); StaticPlantFlex = mean pf,
/// StaticRotOff = s mean rot (s = +1 left, -1 right). The model's own static offsets are not
/// used. A side without any valid frame gets NaN. `prefix` as for pig_find_markers().
///
/// The trial must be static: when the pelvis moved more than `max_pelvis_travel_mm` from its
/// mean position (a walking trial given as the static one), it throws InvalidArgument with the
/// distance, instead of returning offsets that would bias every ankle and foot angle.
inline PigStaticCalibration pig_static_calibration(const PigModel& model, const Trial& static_trial,
                                                   const std::string& prefix = {},
                                                   double max_pelvis_travel_mm = 100.0) {
  static_trial.validate();
  const PigMarkerIndex ix = pig_find_markers(static_trial, prefix, PigFoot::Static);
  PigStaticCalibration cal;
  cal.pelvis_travel_mm =
      pig_check_static_pelvis(static_trial, static_cast<std::size_t>(ix.index[kLASI]),
                              static_cast<std::size_t>(ix.index[kRASI]), max_pelvis_travel_mm);
  double sum_pf[2] = {0, 0}, sum_rot[2] = {0, 0}, sq_pf[2] = {0, 0}, sq_rot[2] = {0, 0};
  PigMarkers mk;
  PigData data;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  for (std::size_t f = 0; f < static_trial.frame_count(); ++f) {
    pig_read_markers(static_trial, ix, f, mk);
    pig_compute_frame(model, data, mk, I, PigFoot::Static);
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d q =
          data.foot_uncorrected[i].R_lab_seg.transpose() * data.foot_static[i].R_lab_seg.col(2);
      if (!q.allFinite()) continue;
      const double pf = std::atan(-q.x() / q.z());
      const double rot = std::atan(q.y() / std::sqrt(q.x() * q.x() + q.z() * q.z()));
      sum_pf[i] += pf;
      sum_rot[i] += rot;
      sq_pf[i] += pf * pf;
      sq_rot[i] += rot * rot;
      ++cal.frames_used[i];
    }
  }
  for (int i = 0; i < 2; ++i) {
    const double n = static_cast<double>(cal.frames_used[i]);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    cal.static_plant_flex[i] = n > 0 ? sum_pf[i] / n : nan;
    cal.static_rot_off[i] =
        n > 0 ? side_sign(i == 0 ? Side::Left : Side::Right) * sum_rot[i] / n : nan;
    const auto sd = [&](double sum, double sq) {
      return n > 1 ? std::sqrt(std::max(0.0, (sq - sum * sum / n) / (n - 1))) : nan;
    };
    cal.static_plant_flex_sd[i] = sd(sum_pf[i], sq_pf[i]);
    cal.static_rot_off_sd[i] = sd(sum_rot[i], sq_rot[i]);
  }
  return cal;
}

}  // namespace gaitkin
